#!/usr/bin/env node
// The Khronos glTF-Validator over glTF/GLB files, with penumbra-info beside it: every file the
// validator finds no error in must load in Penumbra (penumbra-info exits 0). The files under an
// --invalid folder (tests/data/bad: inputs the loader must refuse or warn about) must each have
// a validator error, except the valid ones that --valid-invalid lists ("NAME loads|refused
// WHY": what penumbra-info must do with it, e.g. refuse a required extension it does not
// support, as the spec asks). That list must be exact, so it cannot go stale. A valid file may
// also be refused for requiring an extension named by --unsupported-required (one Penumbra does
// not implement on purpose, such as KHR_materials_iridescence): the spec asks a loader to refuse
// a required extension it does not implement. One line per file; exit 1 when a check fails.
//
//   node tests/publishing/validate.mjs --penumbra-info build/bin/penumbra-info \
//       [--invalid tests/data/bad --valid-invalid tests/publishing/valid-in-bad.txt] \
//       [--unsupported-required EXT ...] [--json results.json] [--jobs N] FILE_OR_FOLDER...
//
// penumbra-info runs in N processes at a time (default 2) beside the validator.
//
// External resources (buffers, images) are read next to the asset only: a URI with a scheme,
// an absolute path or one that leaves the asset's folder is refused (the validator reports it
// as an IO error), as Penumbra's loader refuses it.

import { execFile } from 'node:child_process';
import fs from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const toolsFolder = path.resolve(here, '../../tools/publishing');

function usage(message) {
  process.stderr.write(`validate.mjs: ${message}\n`);
  process.exit(2);
}

function parseArgs(argv) {
  const o = { info: '', invalid: [], validInvalid: '', unsupported: [], json: '', jobs: 2, inputs: [] };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    const value = () => {
      if (i + 1 >= argv.length) usage(`${a} needs a value`);
      return argv[++i];
    };
    if (a === '--penumbra-info') o.info = value();
    else if (a === '--invalid') o.invalid.push(path.resolve(value()));
    else if (a === '--valid-invalid') o.validInvalid = value();
    else if (a === '--unsupported-required') o.unsupported.push(value());
    else if (a === '--json') o.json = value();
    else if (a === '--jobs') o.jobs = Math.max(1, parseInt(value(), 10) || 1);
    else if (a.startsWith('--')) usage(`unknown option ${a}`);
    else o.inputs.push(a);
  }
  if (!o.info) usage('give --penumbra-info PATH');
  if (o.inputs.length === 0) usage('give the files or folders to validate');
  return o;
}

// "NAME loads|refused WHY" lines; '#' starts a comment.
function readValidInvalid(file) {
  const list = new Map();
  if (!file) return list;
  fs.readFileSync(file, 'utf8').split('\n').forEach((line, index) => {
    const text = line.replace(/#.*/, '').trim();
    if (!text) return;
    const [name, outcome, ...why] = text.split(/\s+/);
    if (outcome !== 'loads' && outcome !== 'refused')
      usage(`${file}:${index + 1}: expected "NAME loads|refused WHY", got "${text}"`);
    list.set(name, { loads: outcome === 'loads', why: why.join(' ') });
  });
  return list;
}

function gltfFiles(input) {
  if (!fs.existsSync(input)) usage(`${input} does not exist`);
  if (!fs.statSync(input).isDirectory()) return [input];
  const found = [];
  for (const entry of fs.readdirSync(input, { withFileTypes: true })) {
    const full = path.join(input, entry.name);
    if (entry.isDirectory()) found.push(...gltfFiles(full));
    else if (/\.(gltf|glb)$/i.test(entry.name)) found.push(full);
  }
  return found.sort();
}

function isInside(folder, file) {
  const relative = path.relative(folder, file);
  return relative !== '' && !relative.startsWith('..') && !path.isAbsolute(relative);
}

async function validate(validator, file) {
  const folder = path.dirname(path.resolve(file));
  const readBeside = async (uri) => {
    const decoded = decodeURIComponent(uri);
    if (/^[a-z][a-z0-9+.-]*:/i.test(decoded) || path.isAbsolute(decoded))
      throw new Error(`${uri}: not a path relative to the asset`);
    const resolved = path.resolve(folder, decoded);
    if (!isInside(folder, resolved)) throw new Error(`${uri}: outside the asset's folder`);
    return new Uint8Array(await fs.promises.readFile(resolved));
  };
  try {
    const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
      uri: path.basename(file),
      externalResourceFunction: readBeside,
      maxIssues: 0,
    });
    const issues = report.issues;
    const firstError = issues.messages.find((m) => m.severity === 0);
    return {
      errors: issues.numErrors,
      warnings: issues.numWarnings,
      infos: issues.numInfos,
      firstError: firstError
        ? `${firstError.code} ${firstError.pointer ?? ''} ${firstError.message}`.replace(/\s+/g, ' ').trim()
        : '',
    };
  } catch (error) {
    // The validator rejects only what it cannot even recognise as glTF or GLB.
    return { errors: 1, warnings: 0, infos: 0, firstError: `not glTF: ${String(error).split('\n')[0]}` };
  }
}

// penumbra-info over several files in one process (its start-up, with OpenImageIO's libraries,
// costs more than loading a small file): each file that loads prints its path line on stdout,
// each that does not an "error: FILE: ..." line on stderr.
function penumbraInfo(info, files) {
  return new Promise((resolve) => {
    execFile(info, files, { encoding: 'utf8', timeout: 600000, maxBuffer: 1 << 26 }, (error, stdout, stderr) => {
      const loaded = new Set((stdout ?? '').split('\n'));
      const errors = (stderr ?? '').split('\n').filter((l) => l.startsWith('error: '));
      const status = error ? (error.code ?? error.signal) : 0;
      resolve(files.map((file) => {
        if (loaded.has(file)) return { loads: true, status: 0, message: '' };
        const line = errors.find((l) => l.startsWith(`error: ${file}:`));
        return { loads: false, status, message: line ?? `penumbra-info printed nothing for it (exit ${status})` };
      }));
    });
  });
}

async function main() {
  const o = parseArgs(process.argv.slice(2));
  const validatorFolder = path.join(toolsFolder, 'node_modules', 'gltf-validator');
  if (!fs.existsSync(validatorFolder)) {
    process.stderr.write(`validate.mjs: ${validatorFolder} is missing: run \`npm ci\` in ${toolsFolder} ` +
      '(scripts/setup.sh does)\n');
    process.exit(1);
  }
  const validator = createRequire(import.meta.url)(validatorFolder);
  if (!fs.existsSync(o.info)) usage(`${o.info} does not exist: build penumbra-info first`);
  const validInvalid = readValidInvalid(o.validInvalid);
  const listed = new Set();
  const results = [];
  let failures = 0;
  const files = o.inputs.flatMap(gltfFiles);
  const judge = (file, v, p) => {
    const invalid = o.invalid.some((folder) => isInside(folder, path.resolve(file)));
    const name = path.basename(file);
    const counts = `${v.errors} errors, ${v.warnings} warnings, ${v.infos} infos`;
    const listing = invalid ? validInvalid.get(name) : undefined;
    if (listing) listed.add(name);
    const loadVerdict = p.loads ? 'penumbra-info loads it' : `penumbra-info refuses it (${p.message})`;
    let ok = true;
    let verdict;
    if (listing) {
      ok = v.errors === 0 && p.loads === listing.loads;
      verdict = v.errors > 0
        ? `listed as valid in ${o.validInvalid}, but the validator finds ${v.firstError}`
        : `${loadVerdict}; valid glTF, listed: ${listing.loads ? 'loads' : 'refused'} (${listing.why})`;
    } else if (invalid && v.errors === 0) {
      ok = false;
      verdict = `the validator finds no error in this --invalid file and ${o.validInvalid || '--valid-invalid'} does not list it; ${loadVerdict}`;
    } else if (v.errors === 0) {
      const unsupported = o.unsupported.find((e) => p.message.includes(`requires extension ${e}, which Penumbra does not support`));
      ok = p.loads || unsupported !== undefined;
      verdict = p.loads ? loadVerdict
        : unsupported ? `${loadVerdict}: a required extension Penumbra does not implement (--unsupported-required)`
        : `penumbra-info FAILS (exit ${p.status}): ${p.message}`;
    } else {
      verdict = `first error ${v.firstError}; ${loadVerdict}`;
    }
    if (!ok) failures++;
    console.log(`${ok ? 'ok  ' : 'FAIL'} ${file}: ${counts}; ${verdict}`);
    results.push({ file, ...v, loads: p.loads, invalidInput: invalid, ok });
  };
  // penumbra-info in batches, N processes at a time, beside the validator (which runs here).
  const batches = [];
  for (let i = 0; i < files.length; i += 25) batches.push(files.slice(i, i + 25));
  let next = 0;
  const loading = [];
  const worker = async () => {
    while (next < batches.length) {
      const index = next++;
      loading[index] = await penumbraInfo(o.info, batches[index]);
    }
  };
  const loaders = Promise.all(Array.from({ length: o.jobs }, worker));
  const validated = [];
  for (const file of files) validated.push(await validate(validator, file));
  await loaders;
  const loads = loading.flat();
  files.forEach((file, index) => judge(file, validated[index], loads[index]));
  for (const name of validInvalid.keys()) {
    if (!listed.has(name)) {
      failures++;
      console.log(`FAIL ${o.validInvalid}: lists ${name}, which no --invalid folder holds`);
    }
  }
  if (o.json) fs.writeFileSync(o.json, JSON.stringify(results, null, 1) + '\n');
  console.log(`${results.length} files, ${failures} failed`);
  process.exit(failures ? 1 : 0);
}

main();

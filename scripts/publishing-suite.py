#!/usr/bin/env python3
"""The publishing-tools suite: every Khronos sample model through the optimizers a publisher uses
(glTF Transform, gltfpack; pinned in tools/publishing), and Penumbra checked on each output: it
loads, and it draws as the original does, within what three.js measures for the same pair.

  scripts/publishing-suite.py pipeline [--config NAME ...] [-j N]   # the optimized files
  scripts/publishing-suite.py check --config NAME                   # one configuration (a CTest)
  scripts/publishing-suite.py validate                              # glTF-Validator + penumbra-info
  scripts/publishing-suite.py threejs --peers DIR                   # re-measure three.js (writes
                                                                    # tests/publishing/threejs-psnr.csv)
  scripts/publishing-suite.py report                                # all of the above but threejs,
                                                                    # then the table in docs/publishing.md

Common options: --samples DIR (default $PENUMBRA_SAMPLE_ASSETS), --build DIR (default build/):
everything is written under BUILD/publishing, never next to the models. Work whose output is
newer than its input and than the tool versions and flags is skipped. Python 3 standard library
only; see docs/publishing.md.
"""
import argparse
import concurrent.futures
import csv
import json
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
TOOLS = REPO / "tools" / "publishing"
BIN = TOOLS / "node_modules" / ".bin"
THREEJS_CSV = REPO / "tests" / "publishing" / "threejs-psnr.csv"
DOC = REPO / "docs" / "publishing.md"

# name -> (tool, flags). The gltfpack flags the issue asks for are -cc -mi -kn; gltfpack says
# "-kn disables mesh merge (-mm) and mesh instancing (-mi)", so a second configuration drops -kn
# to let -mi instance.
CONFIGS = {
    "meshopt-webp": ("gltf-transform", ["--compress", "meshopt", "--texture-compress", "webp"]),
    "quantize": ("gltf-transform", ["--compress", "quantize"]),
    "draco-webp": ("gltf-transform", ["--compress", "draco", "--texture-compress", "webp"]),
    "gltfpack-cc-mi-kn": ("gltfpack", ["-cc", "-mi", "-kn"]),
    "gltfpack-cc-mi": ("gltfpack", ["-cc", "-mi"]),
}

# Both renderers draw every pair at this size with the three.js harness's camera and sun
# (16:9 as make_equal_scene.py's camera).
WIDTH, HEIGHT = 192, 108
THREEJS_BACKGROUND = "196 203 212"  # the harness's background, 8-bit sRGB

# The bound of a pair: Penumbra's PSNR (original against output, on the model's pixels) must be
# at least min(three.js's PSNR for the pair, CAP_DB) - MARGIN_DB. Why these values: see
# docs/publishing.md ("The bound").
CAP_DB = 40.0
MARGIN_DB = 2.0
# Pairs under their bound today, each with its measured figure (PSNR within 1 px, dB) and the
# issue that owns it. Such a pair fails when it falls more than GAP_SLACK_DB under its figure
# (llvmpipe draws these bit-identically run to run) and also when it reaches its bound, so that
# the entry is dropped and the fix shows.
GAP_SLACK_DB = 0.1
KNOWN_GAPS = {
    # Specular glints on the thin metal stem, moved by the quantized normals and UVs (and WebP):
    # the sharp classic lobe sparkles more than GGX; the second, GGX-fitted lobe is issue 22's.
    # Re-measured once the shade's KHR_materials_transmission drew see-through (it was 36.12 dB
    # for draco-webp, 36.34 for gltfpack): the blended shade follows its triangles' order, which
    # Draco and gltfpack rewrite (the likely cause, not isolated; order-independent
    # transmission is issue 22's too).
    ("LightsPunctualLamp", "meshopt-webp"): (34.73, "issue 22 (smooth metals, transmission)"),
    ("LightsPunctualLamp", "draco-webp"): (32.23, "issue 22 (smooth metals, transmission)"),
    ("LightsPunctualLamp", "gltfpack-cc-mi-kn"): (36.03, "issue 22 (smooth metals, transmission)"),
    ("LightsPunctualLamp", "gltfpack-cc-mi"): (36.03, "issue 22 (smooth metals, transmission)"),
}
# Required extensions Penumbra does not implement on purpose (docs/materials.md): a valid file
# that requires one is refused, as the spec asks, and that counts as right.
UNSUPPORTED_REQUIRED: list[str] = []  # none since KHR_materials_iridescence loads (issue 22)
# three.js figures that say nothing about the file because three.js itself draws the output
# wrong; those pairs are held to the cap alone.
THREEJS_UNUSABLE = {
    ("NegativeScaleTest", "gltfpack-cc-mi"): "three.js r187 draws the mirrored instances gltfpack -mi makes "
    "(EXT_mesh_gpu_instancing with a negative SCALE) inside out: InstancedMesh takes the winding from the node alone",
}
# Outputs the tool got wrong, so that no renderer can draw them as the original; each with what
# Penumbra must draw instead ("nothing": no pixel off the background), so the entry fails once
# the tool changes and can be dropped.
TOOL_DEFECTS = {
    ("MultipleScenes", "gltfpack-cc-mi-kn"): ("nothing", "gltfpack 1.3 with -kn writes the default scene "
                                             "(scene 1) without its node; three.js finds an empty model too"),
}
# A pair whose renders cover fewer pixels than this compares nothing and fails.
MIN_MASK = 100


def fail(message):
    print(f"publishing-suite: {message}", file=sys.stderr)
    sys.exit(1)


def require_tools():
    missing = [t for t in ("gltf-transform", "gltfpack") if not (BIN / t).exists()]
    if not (TOOLS / "node_modules" / "gltf-validator").is_dir():
        missing.append("gltf-validator")
    if missing:
        fail(f"the publishing tools are not installed ({', '.join(missing)} missing under "
             f"{TOOLS / 'node_modules'}): run `npm ci` in tools/publishing (scripts/setup.sh does)")


def tool_versions():
    versions = []
    for package in ("@gltf-transform/cli", "gltfpack", "gltf-validator"):
        manifest = TOOLS / "node_modules" / package / "package.json"
        versions.append(f"{package} {json.loads(manifest.read_text())['version']}")
    return versions


def sample_models(samples):
    """(name, entry file) of every model: glTF/*.gltf, else glTF-Binary/*.glb."""
    models = []
    for folder in sorted((samples / "Models").iterdir()):
        if not folder.is_dir():
            continue
        entry = sorted((folder / "glTF").glob("*.gltf")) or sorted((folder / "glTF-Binary").glob("*.glb"))
        if entry:
            models.append((folder.name, entry[0]))
    return models


def newest_input(entry):
    """The newest change among the model's files (its entry file and everything beside it)."""
    return max(p.stat().st_mtime for p in entry.parent.iterdir() if p.is_file())


def slug(name):
    return re.sub(r"[^A-Za-z0-9_.-]", "_", name)


class Layout:
    def __init__(self, build):
        self.root = build / "publishing"

    def output(self, config, model):
        return self.root / "out" / config / f"{slug(model)}.glb"

    def stamp(self, config):
        return self.root / "out" / config / "tools.stamp"

    def renders(self, config):
        return self.root / "renders" / config

    def results(self, config):
        return self.root / "results" / f"{config}.csv"


def write_stamp(layout, config):
    """The tool versions and flags of a configuration; rewritten (newer) only when they change."""
    tool, flags = CONFIGS[config]
    text = "\n".join(tool_versions() + [f"{tool} {' '.join(flags)}"]) + "\n"
    stamp = layout.stamp(config)
    stamp.parent.mkdir(parents=True, exist_ok=True)
    if not stamp.exists() or stamp.read_text() != text:
        stamp.write_text(text)
    return stamp.stat().st_mtime


def optimize(config, entry, output):
    """Runs the configuration's tool on one model; None or the reason it failed."""
    tool, flags = CONFIGS[config]
    partial = output.with_name(output.stem + ".partial.glb")
    if tool == "gltf-transform":
        command = [str(BIN / tool), "optimize", str(entry), str(partial)] + flags
    else:
        command = [str(BIN / tool), "-i", str(entry), "-o", str(partial)] + flags
    log = output.with_suffix(".log")
    try:
        run = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                             timeout=600, env=dict(os.environ, NO_COLOR="1"))
        log.write_text(" ".join(command) + "\n" + run.stdout)
        ok = run.returncode == 0 and partial.exists()
    except subprocess.TimeoutExpired:
        log.write_text(" ".join(command) + "\ntimed out after 600 s\n")
        ok = False
    if not ok:
        partial.unlink(missing_ok=True)
        output.unlink(missing_ok=True)
        last = [line for line in log.read_text().splitlines() if line.strip()][-1]
        return f"{tool} failed: {last.strip()} (log {log})"
    partial.replace(output)  # atomic: a parallel run never sees half a file
    return None


def run_pipeline(samples, layout, configs, jobs):
    """Makes every (model, config) output that is missing or older than its inputs; returns
    {(model, config): None or the failure}."""
    require_tools()
    models = sample_models(samples)
    todo, results = [], {}
    for config in configs:
        tools_time = write_stamp(layout, config)
        for model, entry in models:
            output = layout.output(config, model)
            failed = output.with_suffix(".failed")
            if output.exists() and output.stat().st_mtime > max(newest_input(entry), tools_time):
                results[(model, config)] = None
            elif failed.exists() and failed.stat().st_mtime > max(newest_input(entry), tools_time):
                results[(model, config)] = failed.read_text().strip()
            else:
                todo.append((model, config, entry, output))
    started = time.monotonic()
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        futures = {pool.submit(optimize, config, entry, output): (model, config, output)
                   for model, config, entry, output in todo}
        for future in concurrent.futures.as_completed(futures):
            model, config, output = futures[future]
            error = future.result()
            failed = output.with_suffix(".failed")
            if error:
                failed.write_text(error + "\n")
                print(f"pipeline: {config} {model}: {error}")
            else:
                failed.unlink(missing_ok=True)
            results[(model, config)] = error
    print(f"pipeline: {len(todo)} run, {len(results) - len(todo)} up to date, "
          f"{sum(1 for e in results.values() if e)} failed, {time.monotonic() - started:.1f} s")
    return results, models


def find_program(args, name, option):
    program = getattr(args, option) or args.build / "bin" / name
    if not Path(program).exists():
        fail(f"{program} is missing: build {name} first (cmake --build --preset default --target {name})")
    return Path(program)


def penumbra_info(info, files):
    """{file: (loads, why not)} from one penumbra-info run over all of them (its start-up costs
    more than loading a small file): a file that loads prints its path line on stdout, one that
    does not an "error: FILE: ..." line on stderr."""
    files = [str(f) for f in files]
    if not files:
        return {}
    try:
        run = subprocess.run([str(info)] + files, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                             timeout=1800)
    except subprocess.TimeoutExpired:
        return {f: (False, "penumbra-info timed out after 1800 s") for f in files}
    loaded = set(run.stdout.splitlines())
    errors = [l for l in run.stderr.splitlines() if l.startswith("error: ")]
    result = {}
    for f in files:
        if f in loaded:
            result[f] = (True, "")
        else:
            why = next((l for l in errors if l.startswith(f"error: {f}:")), None)
            result[f] = (False, why or f"penumbra-info printed nothing for it (exit {run.returncode})")
    return result


def read_threejs():
    """{(model, config): (PSNR within 1 px or None, note)} from tests/publishing/threejs-psnr.csv."""
    figures = {}
    if not THREEJS_CSV.exists():
        return figures
    rows = [l for l in THREEJS_CSV.read_text().splitlines() if l and not l.startswith("#")]
    for row in csv.DictReader(rows):
        value = row["threejs_psnr1px"]
        figures[(row["model"], row["config"])] = (float(value) if value else None, row["note"])
    return figures


def bound_for(threejs_psnr):
    """Penumbra's smallest allowed PSNR for a pair; three.js's figure, at most the cap, minus the
    margin (the cap alone where three.js has no figure)."""
    reference = CAP_DB if threejs_psnr is None else min(threejs_psnr, CAP_DB)
    return reference - MARGIN_DB


def parse_figures(line):
    name, _, rest = line.partition(" ")
    if rest.startswith("error="):
        return name, {"error": rest[len("error="):]}
    return name, dict(field.split("=", 1) for field in rest.split())


def check_config(config, samples, layout, args, info, checker):
    """Loads and draws every output of one configuration; returns its result rows."""
    pipeline, models = run_pipeline(samples, layout, [config], args.jobs)
    threejs = read_threejs()
    rows, pairs = [], []
    originals = penumbra_info(info, [entry for _, entry in models])
    outputs = penumbra_info(info, [layout.output(config, m) for m, _ in models if not pipeline[(m, config)]])
    for model, entry in models:
        row = {"model": model, "config": config, "loads": "no", "psnr": "", "psnr1px": "", "mask": "",
               "threejs_psnr1px": "", "bound": "", "verdict": "FAIL", "note": ""}
        peer, peer_note = threejs.get((model, config), (None, "no three.js figure"))
        row["threejs_psnr1px"] = "" if peer is None else f"{peer:.2f}"
        if (model, config) in THREEJS_UNUSABLE:
            peer, peer_note = None, f"its figure is not used: {THREEJS_UNUSABLE[(model, config)]}"
        row["bound"] = f"{bound_for(peer):.2f}"
        if peer is None:
            row["note"] = f"three.js: {peer_note}"
        output = layout.output(config, model)
        original_loads, original_why = originals[str(entry)]
        if pipeline[(model, config)]:
            row["note"] = pipeline[(model, config)]
        else:
            loads, why = outputs[str(output)]
            row["loads"] = "yes" if loads else "no"
            if loads and original_loads:
                pairs.append((slug(model), entry, output))
            elif original_loads:
                row["note"] = why
            elif not loads and why.replace(str(output), "FILE") == original_why.replace(str(entry), "FILE"):
                row["verdict"] = "pass"
                row["note"] = f"refused like the original: {original_why}"
            elif loads and any(f"requires extension {e}," in original_why for e in UNSUPPORTED_REQUIRED):
                # The tool dropped an extension Penumbra does not implement: nothing to draw against.
                row["verdict"] = "not compared"
                row["note"] = f"the original is refused ({original_why}); the output, without that extension, loads"
            else:
                row["note"] = (f"the original is refused ({original_why}); the output "
                               f"{'loads' if loads else 'is refused otherwise: ' + why}")
        rows.append(row)
    renders = layout.renders(config)
    renders.mkdir(parents=True, exist_ok=True)
    pairs_file = renders / "pairs.tsv"
    pairs_file.write_text("".join(f"{n}\t{e}\t{o}\n" for n, e, o in pairs))
    run = subprocess.run([str(checker), "--width", str(WIDTH), "--height", str(HEIGHT), "--out", str(renders),
                          str(pairs_file)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if run.returncode not in (0, 1):
        fail(f"{checker} exit {run.returncode}: {run.stderr.strip()}")
    figures = dict(parse_figures(l) for l in run.stdout.splitlines() if l.strip())
    measured = {name for name, _, _ in pairs}
    for row in rows:
        if slug(row["model"]) not in measured:
            continue
        f = figures.get(slug(row["model"]))
        if f is None:
            row["note"] = f"{checker.name} printed nothing for it: {run.stderr.strip()}"
        elif "error" in f:
            row["note"] = f["error"]
        else:
            row["psnr"], row["psnr1px"], row["mask"] = f["psnr"], f["psnr1px"], f["mask"]
            psnr = float(f["psnr1px"])  # "inf" reads as infinity
            defect = TOOL_DEFECTS.get((row["model"], config))
            if defect:
                expected, why = defect
                drawn = int(f["drawn"])
                row["verdict"] = "tool defect" if expected == "nothing" and drawn == 0 else "FAIL"
                row["note"] = (f"tool defect: {why}; Penumbra draws {drawn} pixels of the output "
                               f"({f['originalDrawn']} of the original)"
                               + ("" if row["verdict"] == "tool defect" else
                                  f", but TOOL_DEFECTS says it draws {expected}: update the entry"))
            elif int(f["mask"]) < MIN_MASK:
                row["note"] = f"draws {f['mask']} pixels, fewer than {MIN_MASK}: nothing to compare"
            elif (row["model"], config) in KNOWN_GAPS:
                figure, owner = KNOWN_GAPS[(row["model"], config)]
                if psnr >= float(row["bound"]):
                    row["note"] = (f"PSNR within 1 px {psnr:.2f} dB now meets the bound {row['bound']} dB: "
                                   f"drop the pair from KNOWN_GAPS")
                elif psnr < figure - GAP_SLACK_DB:
                    row["note"] = (f"known gap got worse: PSNR within 1 px {psnr:.2f} dB < its figure "
                                   f"{figure:.2f} dB (bound {row['bound']} dB, {owner})")
                else:
                    row["verdict"] = "known gap"
                    row["note"] = f"known gap: {psnr:.2f} dB against the bound {row['bound']} dB, owned by {owner}"
            elif psnr >= float(row["bound"]):
                row["verdict"] = "pass"
            else:
                row["note"] = (row["note"] + "; " if row["note"] else "") + \
                    f"PSNR within 1 px {psnr:.2f} dB < bound {row['bound']} dB (renders {renders}/{slug(row['model'])}.*.png)"
    results = layout.results(config)
    results.parent.mkdir(parents=True, exist_ok=True)
    with results.open("w", newline="") as out:
        writer = csv.DictWriter(out, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    return rows


def print_rows(rows):
    for r in rows:
        figures = (f"PSNR within 1 px {r['psnr1px'] or '-'} dB (three.js {r['threejs_psnr1px'] or '-'}, "
                   f"bound {r['bound']}; plain {r['psnr'] or '-'})")
        print(f"{r['verdict']:4} {r['config']} {r['model']}: loads {r['loads']}, {figures}"
              + (f"; {r['note']}" if r["note"] else ""))


def validate(samples, layout, args, info):
    """glTF-Validator + penumbra-info over tests/data and every pipeline output."""
    if shutil.which("node") is None:
        fail("node is not on PATH: scripts/setup.sh installs Debian's nodejs and npm")
    pipeline, models = run_pipeline(samples, layout, list(CONFIGS), args.jobs)
    outputs = [str(entry) for _, entry in models]  # the originals too: what the tools started from
    for (model, config), error in sorted(pipeline.items()):
        if error:
            print(f"no output to validate: {config} {model}: {error}")
        else:
            outputs.append(str(layout.output(config, model)))
    report = layout.root / "validation.json"
    command = ["node", str(REPO / "tests" / "publishing" / "validate.mjs"), "--penumbra-info", str(info),
               "--invalid", str(REPO / "tests" / "data" / "bad"),
               "--valid-invalid", str(REPO / "tests" / "publishing" / "valid-in-bad.txt"),
               "--json", str(report), "--jobs", str(args.jobs)]
    for extension in UNSUPPORTED_REQUIRED:
        command += ["--unsupported-required", extension]
    command += [str(REPO / "tests" / "data")] + outputs
    return subprocess.run(command).returncode


def threejs_render(peers, scene, png):
    """three.js's picture of one file with the harness's set-up; None or why it failed."""
    log = png.with_suffix(".log")
    command = ["node", "bench.mjs", "--scene", str(scene), "--gl", "llvmpipe", "--width", str(WIDTH),
               "--height", str(HEIGHT), "--frames", "1", "--warmup", "0", "--no-ground",
               "--material", "standard", "--timeout", "300", "--out", str(png)]
    try:
        run = subprocess.run(command, cwd=peers / "threejs", stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             text=True, timeout=360)
        log.write_text(" ".join(command) + "\n" + run.stdout)
        if run.returncode == 0 and png.exists():
            return None
        why = [l for l in run.stdout.splitlines() if "error" in l.lower()] or run.stdout.splitlines() or [""]
        return f"exit {run.returncode}: {why[0].strip()}"
    except subprocess.TimeoutExpired:
        return "timed out after 360 s"


def measure_threejs(samples, layout, args, compare):
    """three.js's PSNR of every output against its original, into tests/publishing/threejs-psnr.csv."""
    peers = args.peers.resolve()
    if not (peers / "threejs" / "node_modules" / "three").is_dir():
        fail(f"{peers}/threejs/node_modules is missing: copy ../shared/peers there and run npm ci in threejs/")
    pipeline, models = run_pipeline(samples, layout, list(CONFIGS), args.jobs)
    folder = layout.root / "threejs"
    jobs = []  # (png, scene)
    for model, entry in models:
        jobs.append((folder / "original" / f"{slug(model)}.png", entry, newest_input(entry)))
        for config in CONFIGS:
            output = layout.output(config, model)
            if not pipeline[(model, config)]:
                jobs.append((folder / config / f"{slug(model)}.png", output, output.stat().st_mtime))
    errors = {}
    todo = []
    for png, scene, changed in jobs:
        png.parent.mkdir(parents=True, exist_ok=True)
        if png.exists() and png.stat().st_mtime > changed:
            continue
        png.unlink(missing_ok=True)
        todo.append((png, scene))
    print(f"threejs: {len(todo)} pictures to draw, {len(jobs) - len(todo)} up to date")
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = {pool.submit(threejs_render, peers, scene, png): png for png, scene in todo}
        for n, future in enumerate(concurrent.futures.as_completed(futures), 1):
            png = futures[future]
            if (why := future.result()):
                errors[png] = why
                print(f"threejs: {png}: {why}")
            if n % 20 == 0:
                print(f"threejs: {n}/{len(todo)}")
    rows = []
    for model, entry in models:
        original = folder / "original" / f"{slug(model)}.png"
        for config in CONFIGS:
            picture = folder / config / f"{slug(model)}.png"
            row = {"model": model, "config": config, "threejs_psnr": "", "threejs_psnr1px": "", "mask": "",
                   "note": ""}
            if pipeline[(model, config)]:
                row["note"] = f"no output ({CONFIGS[config][0]} failed)"
            elif not original.exists():
                row["note"] = f"three.js does not draw the original: {errors.get(original, 'no picture')}"
            elif not picture.exists():
                row["note"] = f"three.js does not draw the output: {errors.get(picture, 'no picture')}"
            else:
                run = subprocess.run([str(compare), str(original), str(picture), "--background"] +
                                     THREEJS_BACKGROUND.split(), stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                     text=True)
                figures = dict(f.split("=", 1) for f in run.stdout.split() if "=" in f)
                if run.returncode != 0 or "psnr1px" not in figures:
                    row["note"] = f"{compare.name}: {run.stdout.strip()}"
                else:
                    row["threejs_psnr"], row["threejs_psnr1px"] = figures["psnr"], figures["psnr1px"]
                    row["mask"] = figures["mask"]
            rows.append(row)
    with THREEJS_CSV.open("w", newline="") as out:
        out.write("# three.js r187 (../shared/peers/threejs, MeshStandardMaterial, Chromium's ANGLE on llvmpipe):\n"
                  f"# PSNR in dB of each optimized output against its original, {WIDTH}x{HEIGHT}, the harness's\n"
                  "# camera and sun framed on each file's own bounds, on the pixels either picture covers\n"
                  "# (penumbra-compare-peer --background 196 203 212): threejs_psnr plain, threejs_psnr1px\n"
                  "# with its one-pixel tolerance (the figure the bounds use). Tools: " + ", ".join(tool_versions()) + ".\n"
                  f"# Made {time.strftime('%Y-%m-%d')} by: scripts/publishing-suite.py threejs --peers DIR\n"
                  "# (DIR: a copy of ../shared/peers with npm ci run in DIR/threejs; Debian's chromium).\n")
        writer = csv.DictWriter(out, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    print(f"threejs: wrote {THREEJS_CSV} ({sum(1 for r in rows if r['threejs_psnr'])} of {len(rows)} pairs measured)")
    return 0


REASONS = [  # (pattern in a failure's note, the short reason the table gives)
    (r"known gap: .*owned by (.*)$", "known gap ({0})"),
    (r"tool defect", "tool defect (TOOL_DEFECTS)"),
    (r"the original is refused .* the output, without that extension, loads", "not compared: the original requires an extension Penumbra does not implement"),
    (r"refused like the original: .*requires extension (\w+)", "refused like the original (requires {0})"),
    (r"requires extension EXT_texture_webp", "WebP textures not supported"),
    (r"requires extension (\w+)", "requires {0}"),
    (r"KHR_draco_mesh_compression .* decoded by two Draco primitives", "Draco: one accessor decoded by two primitives refused"),
    (r"is outside the declared min", "POSITION outside its min/max"),
    (r"(gltf-transform|gltfpack) failed", "{0} failed"),
    (r"PSNR within 1 px [0-9.]+ dB < bound", "draws differently"),
    (r"fewer than \d+", "draws nothing"),
]


def short_reason(note, config):
    for pattern, reason in REASONS:
        if (m := re.search(pattern, note)):
            text = reason.format(*m.groups())
            if text == "POSITION outside its min/max":
                # Draco decodes positions a hair past the bounds; the others declare normalized
                # integers' min/max, which the loader compares with dequantized values.
                text += " (Draco-decoded positions)" if "draco" in config else " (normalized integer min/max)"
            return text
    return note[:80]


def write_table(rows, validation):
    """The results table in docs/publishing.md, between its two marker lines."""
    checked = {Path(v["file"]).resolve(): v for v in validation}
    lines = ["| model | configuration | loads | validator errors / warnings | Penumbra PSNR (1 px) | "
             "three.js PSNR (1 px) | bound | verdict |",
             "|---|---|---|---:|---:|---:|---:|---|"]
    counts = {}
    for r in sorted(rows, key=lambda r: (r["model"], list(CONFIGS).index(r["config"]))):
        v = checked.get(r["output"].resolve())
        validator = f"{v['errors']} / {v['warnings']}" if v else "-"
        reason = short_reason(r["note"], r["config"]) if r["note"] else ""
        if r["verdict"] == "FAIL":
            verdict, kind = f"**fail**: {reason}", f"fail: {reason}"
        elif r["verdict"] == "pass":
            verdict = "pass" + (f": {reason}" if reason.startswith("refused like") else "")
            kind = "pass"
        else:
            verdict, kind = reason, reason
        counts[(r["config"], kind)] = counts.get((r["config"], kind), 0) + 1
        peer = r["threejs_psnr1px"] or "-"
        if (r["model"], r["config"]) in THREEJS_UNUSABLE:
            peer += " (not used)"
        lines.append(f"| {r['model']} | {r['config']} | {r['loads']} | {validator} | {r['psnr1px'] or '-'} | "
                     f"{peer} | {r['bound']} | {verdict} |")
    summary = ["| configuration | pairs | pass | fail | why they fail (pairs) | neither |", "|---|---:|---:|---:|---|---|"]
    for config in CONFIGS:
        mine = {k[1]: n for k, n in counts.items() if k[0] == config}
        fails = {k[len("fail: "):]: n for k, n in mine.items() if k.startswith("fail: ")}
        other = {k: n for k, n in mine.items() if k != "pass" and not k.startswith("fail: ")}
        listing = lambda d: ", ".join(f"{k} ({n})" for k, n in sorted(d.items(), key=lambda x: -x[1])) or "-"
        summary.append(f"| {config} | {sum(mine.values())} | {mine.get('pass', 0)} | {sum(fails.values())} | "
                       f"{listing(fails)} | {listing(other)} |")
    text = DOC.read_text()
    begin, end = "<!-- publishing-table:begin -->", "<!-- publishing-table:end -->"
    if begin not in text or end not in text:
        fail(f"{DOC} has no {begin} ... {end} lines to put the table between")
    head, rest = text.split(begin, 1)
    _, tail = rest.split(end, 1)
    generated = (f"{begin}\n<!-- written by scripts/publishing-suite.py report, {time.strftime('%Y-%m-%d')}; "
                 f"{', '.join(tool_versions())} -->\n\n" + "\n".join(summary) + "\n\n" + "\n".join(lines)
                 + f"\n\n{end}")
    DOC.write_text(head + generated + tail)
    print(f"report: wrote the table of {len(rows)} pairs into {DOC}")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("command", choices=["pipeline", "check", "validate", "threejs", "report"])
    parser.add_argument("--samples", type=Path, default=os.environ.get("PENUMBRA_SAMPLE_ASSETS"))
    parser.add_argument("--build", type=Path, default=REPO / "build")
    parser.add_argument("--config", action="append", choices=list(CONFIGS))
    parser.add_argument("-j", "--jobs", type=int, default=os.cpu_count() or 2)
    parser.add_argument("--penumbra-info", dest="info", help="default BUILD/bin/penumbra-info")
    parser.add_argument("--check-program", dest="checker", help="default BUILD/bin/penumbra-publishing-check")
    parser.add_argument("--compare-program", dest="compare", help="default BUILD/bin/penumbra-compare-peer")
    parser.add_argument("--peers", type=Path, help="threejs: a copy of ../shared/peers with npm ci run in threejs/")
    args = parser.parse_args()
    if not args.samples:
        fail("give --samples DIR or set PENUMBRA_SAMPLE_ASSETS (a glTF-Sample-Assets clone)")
    samples = args.samples.resolve()
    args.build = args.build.resolve()
    layout = Layout(args.build)
    configs = args.config or list(CONFIGS)
    if args.command == "pipeline":
        results, _ = run_pipeline(samples, layout, configs, args.jobs)
        return 1 if any(results.values()) else 0
    if args.command == "check":
        info = find_program(args, "penumbra-info", "info")
        checker = find_program(args, "penumbra-publishing-check", "checker")
        started = time.monotonic()
        rows = []
        for config in configs:
            rows += check_config(config, samples, layout, args, info, checker)
        print_rows(rows)
        failed = sum(1 for r in rows if r["verdict"] == "FAIL")
        passed = sum(1 for r in rows if r["verdict"] == "pass")
        print(f"{passed} pairs pass, {failed} fail, {len(rows) - passed - failed} neither (not compared, "
              f"a listed tool defect or a known gap) ({time.monotonic() - started:.0f} s)")
        return 1 if failed else 0
    if args.command == "validate":
        return validate(samples, layout, args, find_program(args, "penumbra-info", "info"))
    if args.command == "report":
        info = find_program(args, "penumbra-info", "info")
        checker = find_program(args, "penumbra-publishing-check", "checker")
        rows = []
        for config in configs:
            rows += check_config(config, samples, layout, args, info, checker)
        print_rows(rows)
        validate(samples, layout, args, info)
        validation = json.loads((layout.root / "validation.json").read_text())
        for r in rows:
            r["output"] = layout.output(r["config"], r["model"])
        write_table(rows, validation)
        return 0
    if args.command == "threejs":
        if not args.peers:
            fail("threejs: give --peers DIR")
        return measure_threejs(samples, layout, args, find_program(args, "penumbra-compare-peer", "compare"))
    fail(f"{args.command}: not written yet")


if __name__ == "__main__":
    sys.exit(main())

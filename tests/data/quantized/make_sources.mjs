// Writes the float source files of this folder (README.md): plain glTF 2.0 JSON with the buffer
// in a data URI, from node's standard library only, so the bytes never depend on a package.
//
//     node tests/data/quantized/make_sources.mjs tests/data/quantized
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { deflateSync } from 'node:zlib';

const folder = process.argv[2] ?? '.';

// ---- a tiny PNG (8-bit RGB), so the texture coordinates show -------------------------------
function crc32(bytes) {
    let c = ~0;
    for (const b of bytes) {
        c ^= b;
        for (let k = 0; k < 8; ++k) c = (c >>> 1) ^ (0xedb88320 & -(c & 1));
    }
    return ~c >>> 0;
}
function chunk(type, data) {
    const out = Buffer.alloc(12 + data.length);
    out.writeUInt32BE(data.length, 0);
    out.write(type, 4, 'ascii');
    data.copy(out, 8);
    out.writeUInt32BE(crc32(out.subarray(4, 8 + data.length)), 8 + data.length);
    return out;
}
function png(width, height, rgbAt) {
    const rows = Buffer.alloc(height * (1 + 3 * width));
    for (let y = 0; y < height; ++y)
        for (let x = 0; x < width; ++x) rgbAt(x, y).forEach((v, c) => (rows[y * (1 + 3 * width) + 1 + 3 * x + c] = v));
    const header = Buffer.alloc(13);
    header.writeUInt32BE(width, 0);
    header.writeUInt32BE(height, 4);
    header.set([8, 2, 0, 0, 0], 8);
    return Buffer.concat([Buffer.from([137, 80, 78, 71, 13, 10, 26, 10]), chunk('IHDR', header),
        chunk('IDAT', deflateSync(rows, { level: 9 })), chunk('IEND', Buffer.alloc(0))]);
}
const checker = png(8, 8, (x, y) => ((x + y) % 2 ? [235, 235, 235] : [40, 90, 200]));

// ---- flat-shaded meshes from faces (each face's corners in order, any winding) -------------
const sub = (a, b) => a.map((v, i) => v - b[i]);
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const dot = (a, b) => a.reduce((s, v, i) => s + v * b[i], 0);
const unit = (a) => a.map((v) => v / Math.hypot(...a));
// `inside`: a point the normals face away from (default: the corners' mean).
function flatMesh(faces, inside) {
    const centre = inside ?? [0, 1, 2].map((c) => faces.flat().reduce((s, p) => s + p[c], 0) / faces.flat().length);
    const mesh = { positions: [], normals: [], uvs: [], indices: [] };
    for (let corners of faces) {
        let normal = unit(cross(sub(corners[1], corners[0]), sub(corners[2], corners[0])));
        const faceCentre = [0, 1, 2].map((c) => corners.reduce((s, p) => s + p[c], 0) / corners.length);
        if (dot(normal, sub(faceCentre, centre)) < 0) { // outward, counter-clockwise seen from outside
            corners = [...corners].reverse();
            normal = normal.map((v) => -v);
        }
        const base = mesh.positions.length;
        // Texture coordinates: the corners projected on the face's two longest axes, 0..1 per face.
        const axes = [0, 1, 2].filter((c) => Math.abs(normal[c]) < 0.9).slice(0, 2);
        const u = axes.length == 2 ? axes : [0, 2];
        const lo = u.map((c) => Math.min(...corners.map((p) => p[c])));
        const hi = u.map((c) => Math.max(...corners.map((p) => p[c])));
        for (const p of corners) {
            mesh.positions.push(p);
            mesh.normals.push(normal);
            mesh.uvs.push(u.map((c, i) => (p[c] - lo[i]) / (hi[i] - lo[i] || 1)));
        }
        for (let i = 2; i < corners.length; ++i) mesh.indices.push(base, base + i - 1, base + i);
    }
    return mesh;
}
const h = 0.5;
const box = flatMesh([
    [[-h, -h, -h], [h, -h, -h], [h, h, -h], [-h, h, -h]], [[-h, -h, h], [h, -h, h], [h, h, h], [-h, h, h]],
    [[-h, -h, -h], [-h, h, -h], [-h, h, h], [-h, -h, h]], [[h, -h, -h], [h, h, -h], [h, h, h], [h, -h, h]],
    [[-h, -h, -h], [h, -h, -h], [h, -h, h], [-h, -h, h]], [[-h, h, -h], [h, h, -h], [h, h, h], [-h, h, h]]]);
// A ramp: it looks different in a mirror, so a lost negative scale shows.
const A = [-h, 0, -h], B = [h, 0, -h], C = [h, 0, h], D = [-h, 0, h], E = [-h, 1, -h], F = [-h, 1, h];
const ramp = flatMesh([[A, B, C, D], [A, D, F, E], [B, C, F, E], [A, E, B], [D, C, F]]);
const ground = flatMesh([[[-2.5, 0, -1.5], [2.5, 0, -1.5], [2.5, 0, 1.5], [-2.5, 0, 1.5]]], [0, -1, 0]);

// ---- the glTF JSON ---------------------------------------------------------------------------
function gltfFile(meshes, nodes, materials, extra = {}) {
    const parts = [];
    const views = [], accessors = [];
    let length = 0;
    const addView = (bytes, target, byteStride) => {
        while (length % 4) parts.push(Buffer.alloc(1)), ++length;
        views.push({ buffer: 0, byteOffset: length, byteLength: bytes.length, ...(byteStride ? { byteStride } : {}), ...(target ? { target } : {}) });
        parts.push(bytes);
        length += bytes.length;
        return views.length - 1;
    };
    const addAccessor = (values, type, componentType, target, bounds, normalized) => {
        const width = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4 }[type];
        const TypedArray = { 5126: Float32Array, 5123: Uint16Array, 5122: Int16Array, 5120: Int8Array, 5121: Uint8Array }[componentType];
        const flat = TypedArray.from(values.flat());
        // Vertex attributes start every element on 4 bytes (glTF 2.0, 3.6.2.4): pad the small
        // integer types with a byteStride.
        const elementSize = width * TypedArray.BYTES_PER_ELEMENT;
        const stride = target == 34962 && elementSize % 4 ? elementSize + 4 - (elementSize % 4) : 0;
        let bytes = Buffer.from(flat.buffer);
        if (stride) {
            bytes = Buffer.alloc(stride * (flat.length / width));
            for (let e = 0; e < flat.length / width; ++e)
                Buffer.from(flat.buffer, e * elementSize, elementSize).copy(bytes, e * stride);
        }
        const view = addView(bytes, target, stride);
        const a = { bufferView: view, componentType, count: flat.length / width, type };
        if (normalized) a.normalized = true;
        if (bounds) {
            a.min = [...Array(width).keys()].map((c) => Math.min(...Array.from(flat).filter((_, i) => i % width == c)));
            a.max = [...Array(width).keys()].map((c) => Math.max(...Array.from(flat).filter((_, i) => i % width == c)));
        }
        accessors.push(a);
        return accessors.length - 1;
    };
    // m.quantized: the box's attributes as KHR_mesh_quantization integers that decode to exact
    // values: positions +-0.5 stored as +-32767 (+-1, the node halves them), normals as +-127,
    // texture coordinates 0 and 1 as 0 and 255.
    const gltfMeshes = meshes.map((m) => ({
        name: m.name,
        primitives: [{
            attributes: m.quantized ? {
                POSITION: addAccessor(m.positions.map((p) => p.map((v) => v * 2 * 32767)), 'VEC3', 5122, 34962, true, true),
                NORMAL: addAccessor(m.normals.map((n) => n.map((v) => v * 127)), 'VEC3', 5120, 34962, false, true),
                TEXCOORD_0: addAccessor(m.uvs.map((t) => t.map((v) => v * 255)), 'VEC2', 5121, 34962, false, true),
            } : {
                POSITION: addAccessor(m.positions, 'VEC3', 5126, 34962, true),
                NORMAL: addAccessor(m.normals, 'VEC3', 5126, 34962),
                TEXCOORD_0: addAccessor(m.uvs, 'VEC2', 5126, 34962),
                ...(m.twoSets ? { TEXCOORD_1: addAccessor(m.uvs.map(([u, v]) => [1 - u, v]), 'VEC2', 5126, 34962) } : {}),
            },
            indices: addAccessor(m.indices, 'SCALAR', 5123, 34963),
            material: m.material,
        }],
    }));
    const gltfNodes = nodes.map((n) => {
        const out = { ...n };
        if (n.instances) {
            delete out.instances;
            const attributes = {};
            for (const [name, { values, componentType, normalized }] of Object.entries(n.instances))
                attributes[name] = addAccessor(values, name == 'ROTATION' ? 'VEC4' : 'VEC3', componentType, undefined, false, normalized);
            out.extensions = { EXT_mesh_gpu_instancing: { attributes } };
        }
        return out;
    });
    const image = addView(checker);
    const buffer = Buffer.concat(parts);
    return {
        asset: { version: '2.0', generator: 'tests/data/quantized/make_sources.mjs' },
        ...extra,
        scene: 0,
        scenes: [{ nodes: nodes.map((_, i) => i) }],
        nodes: gltfNodes,
        meshes: gltfMeshes,
        materials,
        textures: [{ source: 0, sampler: 0 }],
        samplers: [{ magFilter: 9728, minFilter: 9728 }], // nearest: texel edges show UV errors
        images: [{ bufferView: image, mimeType: 'image/png' }],
        accessors,
        bufferViews: views,
        buffers: [{ byteLength: buffer.length, uri: 'data:application/octet-stream;base64,' + buffer.toString('base64') }],
    };
}
const axisAngle = (axis, degrees) => {
    const r = (degrees * Math.PI) / 360;
    return [...axis.map((v) => v * Math.sin(r)), Math.cos(r)];
};
const textured = (name, rgb) => ({ name, pbrMetallicRoughness: { baseColorFactor: [...rgb, 1], baseColorTexture: { index: 0 }, metallicFactor: 0 } });

// scene.gltf: two boxes sharing mesh and material under differently rotated nodes (glTF
// Transform's optimize joins them under one), a mirrored ramp (negative scale), a ground.
const scene = gltfFile(
    [{ name: 'box', ...box, material: 0 }, { name: 'ramp', ...ramp, material: 1 }, { name: 'ground', ...ground, material: 2 }],
    [{ name: 'BoxA', mesh: 0, translation: [-1.3, 0.5, 0.2], rotation: axisAngle([0, 1, 0], 30) },
     { name: 'BoxB', mesh: 0, translation: [-0.1, 0.35, -0.4], rotation: axisAngle([0, 0, 1], 45), scale: [0.6, 0.6, 0.6] },
     { name: 'Ramp', mesh: 1, translation: [1.2, 0, 0.1], rotation: axisAngle([0, 1, 0], -25), scale: [-1, 0.8, 1] },
     { name: 'Ground', mesh: 2 }],
    [textured('orange', [1, 0.55, 0.2]), textured('green', [0.3, 0.9, 0.4]), textured('grey', [0.7, 0.7, 0.7])]);
writeFileSync(join(folder, 'scene.gltf'), JSON.stringify(scene, null, 1) + '\n');

// pair.gltf: the two boxes alone, so their bounds are the scene's (framing).
const pair = gltfFile([{ name: 'box', ...box, material: 0 }],
    [scene.nodes[0], scene.nodes[1]], [textured('orange', [1, 0.55, 0.2])]);
writeFileSync(join(folder, 'pair.gltf'), JSON.stringify(pair, null, 1) + '\n');

// two-sets.gltf: the scene's boxes, ramp and ground with two texture coordinate sets each and
// plain colour materials (no texture): glTF Transform's palette then draws their colours from a
// palette texture through a third set, TEXCOORD_2.
const plain = (name, rgb) => ({ name, pbrMetallicRoughness: { baseColorFactor: [...rgb, 1], metallicFactor: 0 } });
const twoSets = gltfFile(
    [{ name: 'box', ...box, material: 0, twoSets: true }, { name: 'ramp', ...ramp, material: 1, twoSets: true },
     { name: 'ground', ...ground, material: 2, twoSets: true }],
    scene.nodes.map(({ name, translation, rotation, scale }, mesh) => ({ name, mesh: [0, 0, 1, 2][mesh], translation, rotation, scale })),
    [plain('orange', [1, 0.55, 0.2]), plain('green', [0.3, 0.9, 0.4]), plain('grey', [0.7, 0.7, 0.7])]);
writeFileSync(join(folder, 'two-sets.gltf'), JSON.stringify(twoSets, null, 1) + '\n');

// mirrored.gltf: four ramps placed by nodes, two of them mirrored (an odd number of negative
// scale factors), one turned by two negative factors (a rotation, not a mirror);
// mirrored-instanced.gltf: the same four placements as EXT_mesh_gpu_instancing instances of one
// node, all floats. One draw call has one winding, so the mirrored instances need their own.
const rampPlacements = [
    { translation: [-1.8, 0, 0], rotation: axisAngle([0, 1, 0], 20), scale: [1, 1, 1] },
    { translation: [-0.6, 0, 0], rotation: axisAngle([0, 1, 0], 20), scale: [-1, 1, 1] },
    { translation: [0.6, 0, 0], rotation: axisAngle([0, 1, 0], 20), scale: [1, 1, -0.8] },
    { translation: [1.8, 1, 0], rotation: axisAngle([0, 1, 0], 20), scale: [-1, -1, 1] },
];
const rampMaterial = [textured('green', [0.3, 0.9, 0.4])];
const mirrored = gltfFile([{ name: 'ramp', ...ramp, material: 0 }],
    rampPlacements.map((p, i) => ({ name: 'Ramp' + i, mesh: 0, ...p })), rampMaterial);
writeFileSync(join(folder, 'mirrored.gltf'), JSON.stringify(mirrored, null, 1) + '\n');
const mirroredInstanced = gltfFile([{ name: 'ramp', ...ramp, material: 0 }],
    [{ name: 'Ramps', mesh: 0, instances: {
        TRANSLATION: { values: rampPlacements.map((p) => p.translation), componentType: 5126 },
        ROTATION: { values: rampPlacements.map((p) => p.rotation), componentType: 5126 },
        SCALE: { values: rampPlacements.map((p) => p.scale), componentType: 5126 },
    } }], rampMaterial,
    { extensionsUsed: ['EXT_mesh_gpu_instancing'], extensionsRequired: ['EXT_mesh_gpu_instancing'] });
writeFileSync(join(folder, 'mirrored-instanced.gltf'), JSON.stringify(mirroredInstanced, null, 1) + '\n');

// instanced.gltf: one box drawn by EXT_mesh_gpu_instancing at nine placements on a ground
// (which their shadows fall on), all floats.
// instanced-quantized.gltf: the same boxes with every attribute in the integer types
// KHR_mesh_quantization allows (glTF Transform's quantize leaves instance attributes as
// floats): the mesh as above, under a node scaled by 0.5, so the instances' TRANSLATION
// (shorts) is doubled; ROTATION as normalized shorts, SCALE as normalized unsigned bytes. The
// values decode exactly to the float file's: whole translations, scales n/255, and rotations
// of 0 or 90 degrees about an axis (components 0 and 23170/32767, renormalized on load).
const placements = [];
for (let i = 0; i < 9; ++i) {
    const q = i % 3 == 0 ? [0, 0, 0, 1] : i % 3 == 1 ? [0, 23170 / 32767, 0, 23170 / 32767] : [23170 / 32767, 0, 0, 23170 / 32767];
    placements.push({ t: [(i % 3) * 2 - 2, 0, Math.floor(i / 3) * 2 - 2], r: q, s: [[255, 153, 204], [204, 255, 153], [153, 204, 255]][i % 3] });
}
const instancedScene = (quantized) => gltfFile(
    [{ name: 'box', ...box, material: 0, quantized }, { name: 'ground', ...ground, material: 1 }],
    [quantized ? { name: 'Boxes', mesh: 0, scale: [0.5, 0.5, 0.5], instances: {
        TRANSLATION: { values: placements.map((p) => p.t.map((v) => 2 * v)), componentType: 5122 },
        ROTATION: { values: placements.map((p) => p.r.map((v) => Math.round(v * 32767))), componentType: 5122, normalized: true },
        SCALE: { values: placements.map((p) => p.s), componentType: 5121, normalized: true },
    } } : { name: 'Boxes', mesh: 0, instances: {
        TRANSLATION: { values: placements.map((p) => p.t), componentType: 5126 },
        ROTATION: { values: placements.map((p) => p.r), componentType: 5126 },
        SCALE: { values: placements.map((p) => p.s.map((v) => v / 255)), componentType: 5126 },
    } }].concat([{ name: 'Ground', mesh: 1, translation: [0, -0.5, 0], scale: [1.2, 1, 2] }]),
    [textured('orange', [1, 0.55, 0.2]), textured('grey', [0.7, 0.7, 0.7])],
    quantized ? { extensionsUsed: ['EXT_mesh_gpu_instancing', 'KHR_mesh_quantization'], extensionsRequired: ['EXT_mesh_gpu_instancing', 'KHR_mesh_quantization'] }
              : { extensionsUsed: ['EXT_mesh_gpu_instancing'], extensionsRequired: ['EXT_mesh_gpu_instancing'] });
writeFileSync(join(folder, 'instanced.gltf'), JSON.stringify(instancedScene(false), null, 1) + '\n');
writeFileSync(join(folder, 'instanced-quantized.gltf'), JSON.stringify(instancedScene(true), null, 1) + '\n');

// Writes the deformation test models of this folder (README.md): plain glTF 2.0 JSON with the
// buffer in a data URI, from node's standard library only, so the bytes never depend on a
// package. Every value is a round number, so tests/gl/DeformationModelsGLTest.cpp computes the
// expected vertices by hand from the constants below, not from the file.
//
//     node tests/data/deformation/make_models.mjs tests/data/deformation
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';

const folder = process.argv[2] ?? '.';

// A ribbon in the z = 0 plane facing +z: columns at `xs`, rows at `ys`, two triangles per cell.
function ribbon(xs, ys) {
    const positions = [], indices = [];
    for (const y of ys) for (const x of xs) positions.push([x, y, 0]);
    for (let r = 0; r + 1 < ys.length; ++r)
        for (let c = 0; c + 1 < xs.length; ++c) {
            const a = r * xs.length + c, b = a + 1, d = a + xs.length, e = d + 1;
            indices.push(a, b, e, a, e, d);
        }
    return { positions, normals: positions.map(() => [0, 0, 1]), indices };
}

function gltfFile({ mesh, nodes, skins, animations, extra = {}, rootNodes }) {
    const parts = [], views = [], accessors = [];
    let length = 0;
    const addAccessor = (values, type, componentType, target, bounds) => {
        const width = { SCALAR: 1, VEC3: 3, VEC4: 4, MAT4: 16 }[type];
        const TypedArray = { 5126: Float32Array, 5123: Uint16Array, 5121: Uint8Array }[componentType];
        const flat = TypedArray.from(values.flat());
        while (length % 4) parts.push(Buffer.alloc(1)), ++length;
        const bytes = Buffer.from(flat.buffer);
        views.push({ buffer: 0, byteOffset: length, byteLength: bytes.length, ...(target ? { target } : {}) });
        parts.push(bytes);
        length += bytes.length;
        const a = { bufferView: views.length - 1, componentType, count: flat.length / width, type };
        if (bounds) {
            a.min = [...Array(width).keys()].map((c) => Math.min(...Array.from(flat).filter((_, i) => i % width == c)));
            a.max = [...Array(width).keys()].map((c) => Math.max(...Array.from(flat).filter((_, i) => i % width == c)));
        }
        accessors.push(a);
        return accessors.length - 1;
    };
    const attributes = {
        POSITION: addAccessor(mesh.positions, 'VEC3', 5126, 34962, true),
        NORMAL: addAccessor(mesh.normals, 'VEC3', 5126, 34962),
    };
    if (mesh.joints) {
        attributes.JOINTS_0 = addAccessor(mesh.joints, 'VEC4', 5121, 34962);
        attributes.WEIGHTS_0 = addAccessor(mesh.weights, 'VEC4', 5126, 34962);
    }
    const primitive = { attributes, indices: addAccessor(mesh.indices, 'SCALAR', 5123, 34963), material: 0 };
    if (mesh.targets)
        primitive.targets = mesh.targets.map((d) => ({ POSITION: addAccessor(d, 'VEC3', 5126, 34962, true) }));
    const gltfNodes = nodes.map((n) => {
        const out = { ...n };
        if (n.instances) {
            delete out.instances;
            const instanceAttributes = {};
            for (const [name, values] of Object.entries(n.instances))
                instanceAttributes[name] = addAccessor(values, name == 'ROTATION' ? 'VEC4' : 'VEC3', 5126);
            out.extensions = { EXT_mesh_gpu_instancing: { attributes: instanceAttributes } };
        }
        return out;
    });
    const gltfSkins = (skins ?? []).map((s) => ({ joints: s.joints, skeleton: s.joints[0],
        inverseBindMatrices: addAccessor(s.inverseBind, 'MAT4', 5126) }));
    const gltfAnimations = (animations ?? []).map((a) => ({
        name: a.name,
        samplers: a.channels.map((c) => ({ input: addAccessor(c.times, 'SCALAR', 5126, undefined, true),
            output: addAccessor(c.values, c.path == 'weights' ? 'SCALAR' : c.path == 'rotation' ? 'VEC4' : 'VEC3', 5126),
            interpolation: 'LINEAR' })),
        channels: a.channels.map((c, i) => ({ sampler: i, target: { node: c.node, path: c.path } })),
    }));
    const buffer = Buffer.concat(parts);
    const file = {
        asset: { version: '2.0', generator: 'tests/data/deformation/make_models.mjs' },
        ...extra,
        scene: 0,
        scenes: [{ nodes: rootNodes }],
        nodes: gltfNodes,
        meshes: [{ name: mesh.name, primitives: [primitive], ...(mesh.defaultWeights ? { weights: mesh.defaultWeights } : {}) }],
        materials: [{ name: 'orange', doubleSided: true, pbrMetallicRoughness: { baseColorFactor: [1, 0.55, 0.2, 1], metallicFactor: 0 } }],
        accessors,
        bufferViews: views,
        buffers: [{ byteLength: buffer.length, uri: 'data:application/octet-stream;base64,' + buffer.toString('base64') }],
    };
    if (gltfSkins.length) file.skins = gltfSkins;
    if (gltfAnimations.length) file.animations = gltfAnimations;
    return file;
}
const axisAngle = (axis, degrees) => {
    const r = (degrees * Math.PI) / 360;
    return [...axis.map((v) => v * Math.sin(r)), Math.cos(r)];
};
const write = (name, file) => writeFileSync(join(folder, name), JSON.stringify(file, null, 1) + '\n');

// skinned.gltf: a ribbon 0.4 wide and 2 tall (rows y = 0, 0.5, 1, 1.5, 2) on two joints: Lower at
// the origin (rows 0 and 0.5 wholly), Upper its child at (0, 1, 0) (rows 1.5 and 2 wholly; row 1
// half each). Inverse bind matrices: identity and a translation by (0, -1, 0). Animation "Bend":
// Upper turns about +z from 0 at t = 0 to 90 degrees at t = 1 s (LINEAR), so at t the upper rows
// sit at (0, 1, 0) + Rz(90 t) (x, y - 1, 0).
{
    const mesh = { name: 'ribbon', ...ribbon([-0.2, 0.2], [0, 0.5, 1, 1.5, 2]) };
    // Unused slots name joint 0 with weight 0 (what the validator expects).
    mesh.joints = mesh.positions.map(([, y]) => (y < 1 ? [0, 0, 0, 0] : y > 1 ? [1, 0, 0, 0] : [0, 1, 0, 0]));
    mesh.weights = mesh.positions.map(([, y]) => (y == 1 ? [0.5, 0.5, 0, 0] : [1, 0, 0, 0]));
    write('skinned.gltf', gltfFile({
        mesh,
        nodes: [{ name: 'Lower', children: [1] }, { name: 'Upper', translation: [0, 1, 0] }, { name: 'Ribbon', mesh: 0, skin: 0 }],
        skins: [{ joints: [0, 1], inverseBind: [[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1]] }],
        animations: [{ name: 'Bend', channels: [{ node: 1, path: 'rotation', times: [0, 1], values: [[0, 0, 0, 1], axisAngle([0, 0, 1], 90)] }] }],
        rootNodes: [0, 2],
    }));
}

// morphed.gltf: a ribbon 1 wide and 1 tall (columns x = -0.5, 0, 0.5; rows y = 0, 0.5, 1) with two
// position targets: 0 lifts the top row by (0, 0.6, 0), 1 pushes the right column by
// (0.4, 0, 0.3). The mesh's default weights are (0.25, 0); animation "Morph" takes the node's
// weights from (0, 0) at t = 0 to (1, 0.5) at t = 1 s (LINEAR): (t, t / 2) at t.
{
    const mesh = { name: 'ribbon', ...ribbon([-0.5, 0, 0.5], [0, 0.5, 1]) };
    mesh.targets = [mesh.positions.map(([, y]) => (y == 1 ? [0, 0.6, 0] : [0, 0, 0])),
                    mesh.positions.map(([x]) => (x == 0.5 ? [0.4, 0, 0.3] : [0, 0, 0]))];
    mesh.defaultWeights = [0.25, 0];
    write('morphed.gltf', gltfFile({
        mesh,
        nodes: [{ name: 'Ribbon', mesh: 0 }],
        animations: [{ name: 'Morph', channels: [{ node: 0, path: 'weights', times: [0, 1], values: [0, 0, 1, 0.5] }] }],
        rootNodes: [0],
    }));
}

// instanced.gltf: a unit square ribbon (x -0.5..0.5, y 0..1) drawn by EXT_mesh_gpu_instancing at
// three placements (TRANSLATION, ROTATION, SCALE below) under a node at (0, 0, -1) that animation
// "Slide" moves to (1, 0, -1) over 1 s (LINEAR): world = node x T x R x S.
{
    const mesh = { name: 'square', ...ribbon([-0.5, 0.5], [0, 1]) };
    write('instanced.gltf', gltfFile({
        mesh,
        nodes: [{ name: 'Squares', mesh: 0, translation: [0, 0, -1], instances: {
            TRANSLATION: [[-1.5, 0, 0], [0, 0, 0], [1.5, 0.2, 0]],
            ROTATION: [[0, 0, 0, 1], axisAngle([0, 0, 1], 45), axisAngle([0, 1, 0], 30)],
            SCALE: [[1, 1, 1], [0.5, 0.5, 0.5], [0.8, 1.2, 1]],
        } }],
        animations: [{ name: 'Slide', channels: [{ node: 0, path: 'translation', times: [0, 1], values: [[0, 0, -1], [1, 0, -1]] }] }],
        extra: { extensionsUsed: ['EXT_mesh_gpu_instancing'], extensionsRequired: ['EXT_mesh_gpu_instancing'] },
        rootNodes: [0],
    }));
}

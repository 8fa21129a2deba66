// Writes the material-extension test files of this folder (README.md) with glTF Transform
// (the publishing tools' pinned @gltf-transform/core and /extensions 4.5.1): a UV sphere per
// extension, lit by the three.js harness's sun, so scripts/compare-threejs.sh can put each next
// to three.js, and tests/cpu/MaterialTestFilesTest.cpp checks what the loader reads from them.
//
//     NODE_PATH=/work/main/tools/publishing/node_modules node tests/data/materials/make_models.mjs tests/data/materials
import { createRequire } from 'node:module';
import { join } from 'node:path';

const require = createRequire(import.meta.url);
const modules = process.env.NODE_PATH ?? '/work/main/tools/publishing/node_modules';
const { Document, NodeIO } = require(join(modules, '@gltf-transform/core'));
const ext = require(join(modules, '@gltf-transform/extensions'));

const folder = process.argv[2] ?? '.';

// A UV sphere of radius 1: `slices` around, `stacks` from pole to pole, outward normals.
function sphere(slices = 32, stacks = 16) {
    const positions = [], normals = [], uvs = [], indices = [];
    for (let j = 0; j <= stacks; ++j) {
        const v = j / stacks, theta = v * Math.PI;
        for (let i = 0; i <= slices; ++i) {
            const u = i / slices, phi = u * 2 * Math.PI;
            const n = [Math.sin(theta) * Math.cos(phi), Math.cos(theta), -Math.sin(theta) * Math.sin(phi)];
            positions.push(...n);
            normals.push(...n);
            uvs.push(u, v);
        }
    }
    for (let j = 0; j < stacks; ++j)
        for (let i = 0; i < slices; ++i) {
            const a = j * (slices + 1) + i, b = a + slices + 1;
            indices.push(a, b, a + 1, a + 1, b, b + 1);
        }
    return { positions, normals, uvs, indices };
}

// A quad in the XY plane at depth z facing +Z, side 2 * half.
function quad(half, z) {
    return {
        positions: [-half, -half, z, half, -half, z, half, half, z, -half, half, z],
        normals: [0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1],
        uvs: [0, 1, 1, 1, 1, 0, 0, 0],
        indices: [0, 1, 2, 0, 2, 3],
    };
}

function primitiveOf(doc, buffer, shape, material) {
    const acc = (type, array) => doc.createAccessor().setType(type).setArray(array).setBuffer(buffer);
    return doc
        .createPrimitive()
        .setAttribute('POSITION', acc('VEC3', new Float32Array(shape.positions)))
        .setAttribute('NORMAL', acc('VEC3', new Float32Array(shape.normals)))
        .setAttribute('TEXCOORD_0', acc('VEC2', new Float32Array(shape.uvs)))
        .setIndices(acc('SCALAR', new Uint16Array(shape.indices)))
        .setMaterial(material);
}

// One model: `build(doc, buffer, scene)` adds its meshes; written as NAME.gltf + NAME.bin.
async function write(name, build) {
    const doc = new Document();
    doc.getRoot().getAsset().generator = 'penumbra tests/data/materials/make_models.mjs';
    const buffer = doc.createBuffer(name);
    const scene = doc.createScene(name);
    build(doc, buffer, scene);
    const io = new NodeIO().registerExtensions(ext.KHRONOS_EXTENSIONS);
    await io.write(join(folder, `${name}.gltf`), doc);
}

function addMesh(doc, buffer, scene, shape, material, translation = [0, 0, 0]) {
    const mesh = doc.createMesh().addPrimitive(primitiveOf(doc, buffer, shape, material));
    scene.addChild(doc.createNode().setMesh(mesh).setTranslation(translation));
    return mesh;
}

// Clearcoat: a rough red dielectric under a smooth coat (the coat's highlight is sharp, the
// base's broad).
await write('ClearcoatSphere', (doc, buffer, scene) => {
    const coat = doc.createExtension(ext.KHRMaterialsClearcoat);
    const m = doc.createMaterial('coated').setBaseColorFactor([0.6, 0.05, 0.05, 1])
        .setMetallicFactor(0).setRoughnessFactor(0.7)
        .setExtension('KHR_materials_clearcoat',
            coat.createClearcoat().setClearcoatFactor(1).setClearcoatRoughnessFactor(0.1));
    addMesh(doc, buffer, scene, sphere(), m);
});

// Sheen: dark blue velvet with a pink sheen.
await write('SheenSphere', (doc, buffer, scene) => {
    const sheen = doc.createExtension(ext.KHRMaterialsSheen);
    const m = doc.createMaterial('velvet').setBaseColorFactor([0.05, 0.05, 0.3, 1])
        .setMetallicFactor(0).setRoughnessFactor(0.9)
        .setExtension('KHR_materials_sheen',
            sheen.createSheen().setSheenColorFactor([1, 0.6, 0.8]).setSheenRoughnessFactor(0.5));
    addMesh(doc, buffer, scene, sphere(), m);
});

// Transmission and volume: an amber glass sphere in front of a white backdrop.
await write('TransmissionVolumeSphere', (doc, buffer, scene) => {
    const transmission = doc.createExtension(ext.KHRMaterialsTransmission);
    const volume = doc.createExtension(ext.KHRMaterialsVolume);
    const glass = doc.createMaterial('amber glass').setBaseColorFactor([1, 1, 1, 1])
        .setMetallicFactor(0).setRoughnessFactor(0.1)
        .setExtension('KHR_materials_transmission',
            transmission.createTransmission().setTransmissionFactor(1))
        .setExtension('KHR_materials_volume',
            volume.createVolume().setThicknessFactor(1).setAttenuationDistance(1)
                .setAttenuationColor([0.9, 0.5, 0.2]));
    const backdrop = doc.createMaterial('backdrop').setBaseColorFactor([0.8, 0.8, 0.8, 1])
        .setMetallicFactor(0).setRoughnessFactor(1);
    addMesh(doc, buffer, scene, sphere(), glass);
    addMesh(doc, buffer, scene, quad(2, 0), backdrop, [0, 0, -1.5]);
});

// Diffuse transmission: a thin green leaf-like quad lit by the sun.
await write('DiffuseTransmissionSphere', (doc, buffer, scene) => {
    const dt = doc.createExtension(ext.KHRMaterialsDiffuseTransmission);
    const m = doc.createMaterial('leaf').setBaseColorFactor([0.2, 0.6, 0.1, 1])
        .setMetallicFactor(0).setRoughnessFactor(0.8)
        .setExtension('KHR_materials_diffuse_transmission',
            dt.createDiffuseTransmission().setDiffuseTransmissionFactor(0.5)
                .setDiffuseTransmissionColorFactor([1, 0.9, 0.3]));
    addMesh(doc, buffer, scene, sphere(), m);
});

// Variants: one sphere, its file material grey, variants "red" and "green" (the second maps
// nothing: the file material).
await write('VariantsSphere', (doc, buffer, scene) => {
    const variantsExt = doc.createExtension(ext.KHRMaterialsVariants);
    const grey = doc.createMaterial('grey').setBaseColorFactor([0.5, 0.5, 0.5, 1])
        .setMetallicFactor(0).setRoughnessFactor(0.6);
    const red = doc.createMaterial('red').setBaseColorFactor([0.8, 0.05, 0.05, 1])
        .setMetallicFactor(0).setRoughnessFactor(0.6);
    const blue = doc.createMaterial('blue').setBaseColorFactor([0.05, 0.05, 0.8, 1])
        .setMetallicFactor(0).setRoughnessFactor(0.6);
    const vRed = variantsExt.createVariant('red');
    const vGreen = variantsExt.createVariant('green');
    const vBlue = variantsExt.createVariant('blue');
    const mesh = addMesh(doc, buffer, scene, sphere(), grey);
    const mappings = variantsExt.createMappingList()
        .addMapping(variantsExt.createMapping().setMaterial(red).addVariant(vRed))
        .addMapping(variantsExt.createMapping().setMaterial(blue).addVariant(vBlue));
    mesh.listPrimitives()[0].setExtension('KHR_materials_variants', mappings);
    void vGreen;
});

// The extensions drawn as the base with a warning: iridescence (required, as
// IridescenceSuzanne does), anisotropy and dispersion on one gold-ish sphere.
await write('UnshownLayersSphere', (doc, buffer, scene) => {
    const iridescence = doc.createExtension(ext.KHRMaterialsIridescence).setRequired(true);
    const anisotropy = doc.createExtension(ext.KHRMaterialsAnisotropy);
    const dispersion = doc.createExtension(ext.KHRMaterialsDispersion);
    const m = doc.createMaterial('film').setBaseColorFactor([0.9, 0.7, 0.3, 1])
        .setMetallicFactor(1).setRoughnessFactor(0.3)
        .setExtension('KHR_materials_iridescence',
            iridescence.createIridescence().setIridescenceFactor(1).setIridescenceIOR(1.8)
                .setIridescenceThicknessMinimum(200).setIridescenceThicknessMaximum(600))
        .setExtension('KHR_materials_anisotropy',
            anisotropy.createAnisotropy().setAnisotropyStrength(0.6).setAnisotropyRotation(0.5))
        .setExtension('KHR_materials_dispersion', dispersion.createDispersion().setDispersion(0.2));
    addMesh(doc, buffer, scene, sphere(), m);
});

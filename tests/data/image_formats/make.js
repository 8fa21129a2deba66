// Writes the test images and glTF files of this folder (see README.md):
//     node tests/data/image_formats/make.js
// sharp comes from tools/publishing (`npm ci` there), or from the folder PUBLISHING_TOOLS names.
const path = require('path');
const fs = require('fs');
const {execFileSync} = require('child_process');
const tools = process.env.PUBLISHING_TOOLS || path.join(__dirname, '../../../tools/publishing');
const sharp = require(path.join(tools, 'node_modules/sharp'));

const here = (name) => path.join(__dirname, name);

// 4x2 RGBA, rows top to bottom: red, green, blue, white; a half-transparent orange, a fully
// transparent pixel that keeps its colour, grey, black. ImageFormatsTest.cpp lists them again.
const rgba = [
    255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255,
    200, 100, 50, 128, 10, 20, 30, 0, 128, 128, 128, 255, 0, 0, 0, 255,
];
// 2x1 opaque: the PNG the optional extensions fall back on.
const fallback = [10, 200, 30, 255, 40, 50, 60, 255];
// 2x1, colour already multiplied by alpha: (200, 100, 50) at alpha 128, and white at alpha 64.
const premultiplied = [100, 50, 25, 128, 64, 64, 64, 64];

const raw = (pixels, width, height) =>
    sharp(Buffer.from(pixels), {raw: {width, height, channels: 4}});

// Every byte from `from` on set to 0xFF: the header still reads, the data does not decode.
function corrupt(input, output, from) {
    const bytes = fs.readFileSync(here(input));
    bytes.fill(0xff, from);
    fs.writeFileSync(here(output), bytes);
}

function gltf(name, {required, images, texture}) {
    return writeGltf(name, {required, images: images.map((uri) => ({uri})), texture});
}

function writeGltf(name, {required, images, texture}) {
    const extension = texture.extension;
    const doc = {
        asset: {version: '2.0', generator: 'tests/data/image_formats/make.js'},
        extensionsUsed: [extension],
        ...(required ? {extensionsRequired: [extension]} : {}),
        images,
        textures: [{
            ...(texture.source !== undefined ? {source: texture.source} : {}),
            extensions: {[extension]: {source: texture.extensionSource}},
        }],
        materials: [{pbrMetallicRoughness: {baseColorTexture: {index: 0}}}],
    };
    fs.writeFileSync(here(name), JSON.stringify(doc, null, 1) + '\n');
}

// A GLB (glTF 2.0, 4.4) whose one image is the BIN chunk's bufferView 0.
function writeGlb(name, image, mimeType, extension) {
    const pad = (buffer, byte) => Buffer.concat([buffer, Buffer.alloc((4 - buffer.length % 4) % 4, byte)]);
    const bin = pad(image, 0);
    const json = pad(Buffer.from(JSON.stringify({
        asset: {version: '2.0', generator: 'tests/data/image_formats/make.js'},
        extensionsUsed: [extension],
        extensionsRequired: [extension],
        buffers: [{byteLength: bin.length}],
        bufferViews: [{buffer: 0, byteOffset: 0, byteLength: image.length}],
        images: [{bufferView: 0, mimeType}],
        textures: [{extensions: {[extension]: {source: 0}}}],
        materials: [{pbrMetallicRoughness: {baseColorTexture: {index: 0}}}],
    })), 0x20);
    const chunk = (type, data) => {
        const header = Buffer.alloc(8);
        header.writeUInt32LE(data.length, 0);
        header.write(type, 4, 'latin1');
        return Buffer.concat([header, data]);
    };
    const body = Buffer.concat([chunk('JSON', json), chunk('BIN\0', bin)]);
    const header = Buffer.alloc(12);
    header.write('glTF', 0, 'latin1');
    header.writeUInt32LE(2, 4);
    header.writeUInt32LE(12 + body.length, 8);
    fs.writeFileSync(here(name), Buffer.concat([header, body]));
}

(async () => {
    // exact: keep the colour of the transparent pixel (libwebp drops it by default).
    await raw(rgba, 4, 2).webp({lossless: true, exact: true}).toFile(here('rgba.webp'));
    await raw(rgba, 4, 2).avif({lossless: true}).toFile(here('rgba.avif'));
    await raw(fallback, 2, 1).png().toFile(here('fallback.png'));
    corrupt('rgba.webp', 'corrupt.webp', 26); // past RIFF, VP8L and its 5-byte size header
    const avif = fs.readFileSync(here('rgba.avif'));
    corrupt('rgba.avif', 'corrupt.avif', avif.indexOf('mdat') + 4); // the AV1 data only

    for (const [format, extension] of [['webp', 'EXT_texture_webp'], ['avif', 'EXT_texture_avif']]) {
        gltf(`${format}_required.gltf`, {
            required: true, images: [`rgba.${format}`],
            texture: {extension, extensionSource: 0}});
        gltf(`${format}_optional.gltf`, {
            required: false, images: ['fallback.png', `rgba.${format}`],
            texture: {extension, source: 0, extensionSource: 1}});
        gltf(`${format}_corrupt_optional.gltf`, {
            required: false, images: ['fallback.png', `corrupt.${format}`],
            texture: {extension, source: 0, extensionSource: 1}});
        gltf(`${format}_corrupt_required.gltf`, {
            required: true, images: [`corrupt.${format}`],
            texture: {extension, extensionSource: 0}});
    }
    // The same image as a data URI, and in a GLB (a bufferView with mimeType image/webp).
    writeGltf('webp_data_uri.gltf', {
        required: true,
        images: [{uri: 'data:image/webp;base64,' + fs.readFileSync(here('rgba.webp')).toString('base64')}],
        texture: {extension: 'EXT_texture_webp', extensionSource: 0}});
    writeGlb('webp_required.glb', fs.readFileSync(here('rgba.webp')), 'image/webp',
             'EXT_texture_webp');

    // A premultiplied-alpha AVIF: heif-enc (Debian libheif-examples) only sets the flag, so its
    // input holds premultiplied values already. Lossless needs all three of -L, 4:4:4, RGB.
    await raw(premultiplied, 2, 1).png().toFile(here('premultiplied.png'));
    execFileSync('heif-enc', ['-A', '-L', '-p', 'chroma=444', '--matrix_coefficients=0',
                              '--premultiplied-alpha', here('premultiplied.png'), '-o',
                              here('premultiplied.avif')]);
})();

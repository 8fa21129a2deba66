#!/usr/bin/env python3
"""Writes image-webp.gltf, image-avif.gltf and ktx2-basisu.gltf here: one textured triangle
whose base colour texture (EXT_texture_webp / EXT_texture_avif / KHR_texture_basisu, optional,
PNG-less) is a small image stored in a bufferView with its mimeType, so the payload fuzzer finds
it as a webp, avif or ktx2 slot. The images in images/ were made from a 4x4 RGB PNG with
`cwebp -lossless`, `cwebp -q 80` (Debian's webp) and `heif-enc -A` (libheif-examples), and the
KTX2 ones from an 8x8 RGBA PNG with basisu 1.16.3 (tools/publishing): `-ktx2 -mipmap` (ETC1S),
`-ktx2 -uastc -mipmap` (UASTC, Zstandard) and `-ktx2 -uastc -ktx2_no_zstandard` (UASTC, one
level). The KTX2 container is named so that it sorts after the others: adding it kept the
slot numbers the saved corpus already used. Deterministic; run from anywhere:

    python3 tests/fuzz/payload-containers/make_image_containers.py
"""
import base64
import json
import pathlib
import struct

HERE = pathlib.Path(__file__).resolve().parent


def container(extension, mime, images):
    positions = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
    uvs = struct.pack("<6f", 0, 0, 1, 0, 0, 1)
    data = bytearray(positions + uvs)
    views = [{"buffer": 0, "byteOffset": 0, "byteLength": len(positions)},
             {"buffer": 0, "byteOffset": len(positions), "byteLength": len(uvs)}]
    for image in images:
        while len(data) % 4:
            data.append(0)
        views.append({"buffer": 0, "byteOffset": len(data), "byteLength": len(image)})
        data += image
    doc = {
        "asset": {"version": "2.0",
                  "generator": "tests/fuzz/payload-containers/make_image_containers.py"},
        "extensionsUsed": [extension],
        "buffers": [{"byteLength": len(data),
                     "uri": "data:application/octet-stream;base64," +
                            base64.b64encode(bytes(data)).decode()}],
        "bufferViews": views,
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"}],
        "images": [{"bufferView": 2 + i, "mimeType": mime} for i in range(len(images))],
        "textures": [{"extensions": {extension: {"source": i}}} for i in range(len(images))],
        "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": i}}}
                      for i in range(len(images))],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1},
                                    "material": i} for i in range(len(images))]}],
        "nodes": [{"mesh": 0}],
        "scenes": [{"nodes": [0]}],
        "scene": 0,
    }
    return json.dumps(doc, indent=1, sort_keys=True) + "\n"


def read(name):
    return (HERE / "images" / name).read_bytes()


(HERE / "image-webp.gltf").write_text(container(
    "EXT_texture_webp", "image/webp", [read("tiny-lossless.webp"), read("tiny-lossy.webp")]))
(HERE / "image-avif.gltf").write_text(container(
    "EXT_texture_avif", "image/avif", [read("tiny.avif")]))
(HERE / "ktx2-basisu.gltf").write_text(container(
    "KHR_texture_basisu", "image/ktx2",
    [read("tiny-etc1s.ktx2"), read("tiny-uastc-zstd.ktx2"), read("tiny-uastc.ktx2")]))

#!/usr/bin/env python3
"""Writes the glTF files and corrupt.ktx2 here, and tests/data/bad/ktx2_corrupt_required.gltf
with its image (the other .ktx2 and .png files come from the KTX2 conformance test, see
README.md). Deterministic; run from anywhere:

    python3 tests/data/ktx2/make.py
"""
import base64
import json
import pathlib
import struct

HERE = pathlib.Path(__file__).resolve().parent


def gltf(images, texture, required):
    positions = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
    uvs = struct.pack("<6f", 0, 0, 1, 0, 0, 1)
    data = positions + uvs
    doc = {
        "asset": {"version": "2.0", "generator": "tests/data/ktx2/make.py"},
        "extensionsUsed": ["KHR_texture_basisu"],
        "buffers": [{"byteLength": len(data),
                     "uri": "data:application/octet-stream;base64," +
                            base64.b64encode(data).decode()}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(positions)},
                        {"buffer": 0, "byteOffset": len(positions), "byteLength": len(uvs)}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"}],
        "images": [{"uri": uri, "mimeType": "image/ktx2" if uri.endswith(".ktx2") else
                    "image/png"} for uri in images],
        "textures": [texture],
        "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1},
                                    "material": 0}]}],
        "nodes": [{"mesh": 0}],
        "scenes": [{"nodes": [0]}],
        "scene": 0,
    }
    if required:
        doc["extensionsRequired"] = ["KHR_texture_basisu"]
    return json.dumps(doc, indent=1, sort_keys=True) + "\n"


def basisu(source):
    return {"KHR_texture_basisu": {"source": source}}


# The first 200 bytes: the header and the level index read, the DFD runs past the end.
truncated = (HERE / "uastc-rgb-37x21-zstd.ktx2").read_bytes()[:200]
(HERE / "corrupt.ktx2").write_bytes(truncated)
BAD = HERE.parent / "bad"
(BAD / "ktx2_truncated.ktx2").write_bytes(truncated)
(HERE / "basisu_required.gltf").write_text(
    gltf(["etc1s-rgba-64x64.ktx2"], {"extensions": basisu(0)}, True))
(HERE / "basisu_optional.gltf").write_text(
    gltf(["fallback.png", "uastc-rgb-37x21-zstd.ktx2"], {"source": 0, "extensions": basisu(1)},
         False))
(HERE / "basisu_corrupt_optional.gltf").write_text(
    gltf(["fallback.png", "corrupt.ktx2"], {"source": 0, "extensions": basisu(1)}, False))
# In tests/data/bad: the glTF-Validator does not read KTX2, so it finds no error in the file
# (tests/publishing/valid-in-bad.txt lists it), but Penumbra must refuse it.
(BAD / "ktx2_corrupt_required.gltf").write_text(
    gltf(["ktx2_truncated.ktx2"], {"extensions": basisu(0)}, True))

#!/usr/bin/env python3
"""Writes box_7mm.gltf: one cube 7 mm across (0.007 units, glTF's metres), centred at
(0.003, 0.003, -0.0015) like MetalRoughSpheresNoTextures' 7 mm of spheres, for the tests of
camera-path clip planes that follow the scene's size. Run from this folder: python3 make_box.py
"""
import base64, json, struct

half, centre = 0.0035, (0.003, 0.003, -0.0015)
positions, normals, indices = [], [], []
for axis in range(3):
    for sign in (-1, 1):
        n = [0, 0, 0]
        n[axis] = sign
        u, v = [(a + 1) % 3 for a in (axis, axis + 1)]
        base = len(positions) // 3
        for du, dv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            p = [0.0, 0.0, 0.0]
            p[axis], p[u], p[v] = sign * half, du * half, dv * half
            positions += [p[i] + centre[i] for i in range(3)]
            normals += n
        # Counter-clockwise seen from outside: flip the winding on the negative faces.
        quad = [0, 1, 2, 0, 2, 3] if sign > 0 else [0, 2, 1, 0, 3, 2]
        indices += [base + i for i in quad]

blob = struct.pack("<%df" % len(positions), *positions)
blob += struct.pack("<%df" % len(normals), *normals)
blob += struct.pack("<%dH" % len(indices), *indices)
lo = [min(positions[i::3]) for i in range(3)]
hi = [max(positions[i::3]) for i in range(3)]
count = len(positions) // 3
gltf = {
    "asset": {"version": "2.0", "generator": "tests/data/small_scale/make_box.py"},
    "scene": 0,
    "scenes": [{"nodes": [0]}],
    "nodes": [{"name": "Box7mm", "mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2}]}],
    "buffers": [{"byteLength": len(blob),
                 "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}],
    "bufferViews": [
        {"buffer": 0, "byteOffset": 0, "byteLength": count * 12, "target": 34962},
        {"buffer": 0, "byteOffset": count * 12, "byteLength": count * 12, "target": 34962},
        {"buffer": 0, "byteOffset": count * 24, "byteLength": len(indices) * 2, "target": 34963},
    ],
    "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": count, "type": "VEC3", "min": lo, "max": hi},
        {"bufferView": 1, "componentType": 5126, "count": count, "type": "VEC3"},
        {"bufferView": 2, "componentType": 5123, "count": len(indices), "type": "SCALAR"},
    ],
}
with open("box_7mm.gltf", "w") as out:
    json.dump(gltf, out, indent=1)
    out.write("\n")

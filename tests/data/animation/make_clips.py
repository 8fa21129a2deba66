#!/usr/bin/env python3
"""Writes clips.gltf: three animation clips that move two quads, for the --animation tests.

    node 0 "Left"  quad at x = -1.5     clip 0 "Rise": translation y 0 -> 1 over 0..1 s
    node 1 "Right" quad at x = +1.5     clip 1 "Turn": rotation 0 -> 90 deg about z over 0..2 s
                                        clip 2 "Sink": Left's translation y 0 -> -1 over 0.5..1.5 s
Run from this folder: python3 make_clips.py
"""
import base64, json, math, struct

def floats(values):
    return struct.pack("<%df" % len(values), *values)

quad = floats([-0.5, -0.5, 0, 0.5, -0.5, 0, 0.5, 0.5, 0, -0.5, 0.5, 0])
normals = floats([0, 0, 1] * 4)
indices = struct.pack("<6H", 0, 1, 2, 0, 2, 3)
s = math.sin(math.pi / 4)
parts = [
    ("positions", quad, 34962), ("normals", normals, 34962), ("indices", indices, 34963),
    ("rise_t", floats([0, 1]), None), ("rise_v", floats([-1.5, 0, 0, -1.5, 1, 0]), None),
    ("turn_t", floats([0, 2]), None), ("turn_v", floats([0, 0, 0, 1, 0, 0, s, s]), None),
    ("sink_t", floats([0.5, 1.5]), None), ("sink_v", floats([-1.5, 0, 0, -1.5, -1, 0]), None),
]
blob, views = b"", []
for name, data, target in parts:
    view = {"buffer": 0, "byteOffset": len(blob), "byteLength": len(data)}
    if target:
        view["target"] = target
    views.append(view)
    blob += data
view = {name: i for i, (name, _, _) in enumerate(parts)}

def accessor(name, count, type_, component=5126, **extra):
    return dict(bufferView=view[name], componentType=component, count=count, type=type_, **extra)

accessors = [
    accessor("positions", 4, "VEC3", min=[-0.5, -0.5, 0], max=[0.5, 0.5, 0]),
    accessor("normals", 4, "VEC3"),
    accessor("indices", 6, "SCALAR", 5123),
    accessor("rise_t", 2, "SCALAR", min=[0], max=[1]), accessor("rise_v", 2, "VEC3"),
    accessor("turn_t", 2, "SCALAR", min=[0], max=[2]), accessor("turn_v", 2, "VEC4"),
    accessor("sink_t", 2, "SCALAR", min=[0.5], max=[1.5]), accessor("sink_v", 2, "VEC3"),
]

def clip(name, node, path, times, values):
    return {"name": name, "channels": [{"sampler": 0, "target": {"node": node, "path": path}}],
            "samplers": [{"input": times, "output": values, "interpolation": "LINEAR"}]}

gltf = {
    "asset": {"version": "2.0", "generator": "tests/data/animation/make_clips.py"},
    "scene": 0,
    "scenes": [{"nodes": [0, 1]}],
    "nodes": [{"name": "Left", "mesh": 0, "translation": [-1.5, 0, 0]},
              {"name": "Right", "mesh": 0, "translation": [1.5, 0, 0]}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2}]}],
    "buffers": [{"byteLength": len(blob),
                 "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}],
    "bufferViews": views,
    "accessors": accessors,
    "animations": [clip("Rise", 0, "translation", 3, 4), clip("Turn", 1, "rotation", 5, 6),
                   clip("Sink", 0, "translation", 7, 8)],
}
with open("clips.gltf", "w") as out:
    json.dump(gltf, out, indent=1)
    out.write("\n")

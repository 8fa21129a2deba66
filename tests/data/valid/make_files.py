#!/usr/bin/env python3
"""Writes the hand-made loader test files: tests/data/valid/*.gltf,
tests/data/bad/normalized_outside_bounds.gltf and the inputs tests/data/pipeline/*-input.gltf.

    python3 tests/data/valid/make_files.py tests/data

Each file is self-contained (its buffer in a base64 data URI); tests/data/valid/README.md says
what each holds and what the glTF-Validator reports for it.
"""
import base64, json, struct, sys, os
root = sys.argv[1]
for folder in ("valid", "bad", "pipeline"):
    os.makedirs(os.path.join(root, folder), exist_ok=True)

class Builder:
    def __init__(self):
        self.bin = bytearray(); self.views = []; self.accessors = []
    def view(self, data):
        while len(self.bin) % 4: self.bin.append(0)
        self.views.append({"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)})
        self.bin += data
        return len(self.views) - 1
    def accessor(self, fmt, ctype, type_, values, count, minmax=None, normalized=False, sparse=None, view=True, stride=0):
        a = {"componentType": ctype, "count": count, "type": type_}
        if view and stride:
            comps = len(values) // count
            element = struct.calcsize("<%d%s" % (comps, fmt))
            data = b"".join(struct.pack("<%d%s" % (comps, fmt), *values[e * comps:(e + 1) * comps]) + bytes(stride - element) for e in range(count))
            a["bufferView"] = self.view(data)
            self.views[-1]["byteStride"] = stride
        elif view:
            a["bufferView"] = self.view(struct.pack("<%d%s" % (len(values), fmt), *values))
        if normalized: a["normalized"] = True
        if minmax: a["min"], a["max"] = minmax
        if sparse:
            idx, vals = sparse
            a["sparse"] = {"count": len(idx),
                           "indices": {"bufferView": self.view(struct.pack("<%dH" % len(idx), *idx)), "componentType": 5123},
                           "values": {"bufferView": self.view(struct.pack("<%d%s" % (len(vals), fmt), *vals))}}
        self.accessors.append(a)
        return len(self.accessors) - 1
    def finish(self, doc):
        while len(self.bin) % 4: self.bin.append(0)
        doc["buffers"] = [{"byteLength": len(self.bin),
                           "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(self.bin)).decode()}]
        doc["bufferViews"] = self.views
        doc["accessors"] = self.accessors
        return doc

def asset(what):
    return {"version": "2.0", "generator": "hand-made for Penumbra's loader tests: " + what}

def write(path, doc, text=None):
    with open(os.path.join(root, path), "w") as f:
        f.write(text if text is not None else json.dumps(doc, indent=1) + "\n")

def flat(vs): return [c for v in vs for c in v]
def normals(b, n):  # n normals (0, 0, 1): keeps the loader from making flat normals (which unweld)
    return b.accessor("f", 5126, "VEC3", [0, 0, 1] * n, n)

TRI = [(0, 0, 0), (1, 0, 0), (0, 1, 0)]

# --- valid/integral_floats.gltf: integers written as 3.0, 1.2e1 ---------------------------
b = Builder()
pos = b.accessor("f", 5126, "VEC3", flat(TRI), 3, ([0, 0, 0], [1, 1, 0]))
ind = b.accessor("H", 5123, "SCALAR", [0, 1, 2], 3)
nor = normals(b, 3)
doc = b.finish({"asset": asset("integers written as JSON numbers with a fraction or exponent"),
                "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
                "meshes": [{"primitives": [{"attributes": {"POSITION": pos, "NORMAL": nor}, "indices": ind, "mode": 4}]}]})
text = json.dumps(doc, indent=1)
for a, c in [('"scene": 0', '"scene": 0.0'), ('"mesh": 0', '"mesh": 0.0'), ('"count": 3,', '"count": 3.0,'),
             ('"componentType": 5123', '"componentType": 5.123e3'), ('"mode": 4', '"mode": 4.0'),
             ('"byteLength": 36', '"byteLength": 36.0'), ('"indices": 1', '"indices": 1.0'),
             ('"byteOffset": 36', '"byteOffset": 3.6e1')]:
    assert a in text, a
    text = text.replace(a, c, 1)
text = text.replace('"byteLength": %d,\n   "uri"' % len(b.bin), '"byteLength": %d.0,\n   "uri"' % len(b.bin))
assert '%d.0' % len(b.bin) in text
write("valid/integral_floats.gltf", None, text + "\n")

# --- valid/light_unknown_type.gltf ---------------------------------------------------------
b = Builder()
pos = b.accessor("f", 5126, "VEC3", flat(TRI), 3, ([0, 0, 0], [1, 1, 0]))
doc = b.finish({"asset": asset("a KHR_lights_punctual light of a type the extension does not define"),
                "extensionsUsed": ["KHR_lights_punctual"],
                "extensions": {"KHR_lights_punctual": {"lights": [
                    {"type": "point", "name": "bulb", "intensity": 2.0},
                    {"type": "area", "name": "panel", "intensity": 5.0},
                    {"type": "spot", "name": "torch", "spot": {"outerConeAngle": 0.5}}]}},
                "scene": 0, "scenes": [{"nodes": [0, 1, 2, 3]}],
                "nodes": [{"mesh": 0},
                          {"name": "bulb node", "translation": [0, 0, 1], "extensions": {"KHR_lights_punctual": {"light": 0}}},
                          {"name": "panel node", "extensions": {"KHR_lights_punctual": {"light": 1}}},
                          {"name": "torch node", "extensions": {"KHR_lights_punctual": {"light": 2}}}],
                "meshes": [{"primitives": [{"attributes": {"POSITION": pos}}]}]})
write("valid/light_unknown_type.gltf", doc)

# --- valid/camera_yfov_pi.gltf ---------------------------------------------------------------
b = Builder()
pos = b.accessor("f", 5126, "VEC3", flat(TRI), 3, ([0, 0, 0], [1, 1, 0]))
doc = b.finish({"asset": asset("perspective cameras with yfov of pi and more"),
                "cameras": [{"type": "perspective", "perspective": {"yfov": 3.5, "znear": 0.1}},
                            {"type": "perspective", "perspective": {"yfov": 3.14159265358979, "znear": 0.1, "zfar": 10}},
                            {"type": "perspective", "perspective": {"yfov": 3.1, "znear": 0.1}}],
                "scene": 0, "scenes": [{"nodes": [0, 1, 2, 3]}],
                "nodes": [{"mesh": 0}, {"camera": 0, "translation": [0, 0, 3]}, {"camera": 1}, {"camera": 2}],
                "meshes": [{"primitives": [{"attributes": {"POSITION": pos}}]}]})
write("valid/camera_yfov_pi.gltf", doc)

# --- valid/accessor_unknown_type.gltf ------------------------------------------------------
b = Builder()
pos = b.accessor("f", 5126, "VEC3", flat(TRI), 3, ([0, 0, 0], [1, 1, 0]))
odd = b.accessor("f", 5126, "SCALAR", [1, 2, 3, 4, 5], 1)
b.accessors[odd]["type"] = "VEC5"
odd2 = b.accessor("f", 5126, "SCALAR", [7], 1)
b.accessors[odd2]["componentType"] = 5130  # GL_DOUBLE, not a glTF type
doc = b.finish({"asset": asset("unused accessors of a type and a componentType glTF does not define"),
                "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
                "meshes": [{"primitives": [{"attributes": {"POSITION": pos}}]}]})
write("valid/accessor_unknown_type.gltf", doc)

# --- valid/normalized_bounds.gltf: KHR_mesh_quantization, min/max of the stored integers ----
# Primitive 0: normalized shorts; element 2 lies exactly on max (32767 -> 1.0), element 1 on min.
# Primitive 1: normalized unsigned bytes, element 3 replaced by a sparse value that is the max.
b = Builder()
p0 = b.accessor("h", 5122, "VEC3", [0, 0, 0, -32767, 16384, 0, 32767, -16384, 100, 0, 32767, -100], 4,
                ([-32767, -16384, -100], [32767, 32767, 100]), normalized=True, stride=8)
i0 = b.accessor("H", 5123, "SCALAR", [0, 1, 2, 0, 2, 3], 6)
p1 = b.accessor("B", 5121, "VEC3", [0, 0, 0, 255, 0, 0, 0, 128, 0, 10, 10, 10], 4,
                ([0, 0, 0], [255, 200, 64]), normalized=True, sparse=([3], [51, 200, 64]), stride=4)
n0 = normals(b, 4)
doc = b.finish({"asset": asset("normalized integer positions whose min/max are the stored values"),
                "extensionsUsed": ["KHR_mesh_quantization"], "extensionsRequired": ["KHR_mesh_quantization"],
                "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
                "meshes": [{"primitives": [{"attributes": {"POSITION": p0, "NORMAL": n0}, "indices": i0},
                                           {"attributes": {"POSITION": p1, "NORMAL": n0}, "indices": i0}]}]})
write("valid/normalized_bounds.gltf", doc)

# --- bad/normalized_outside_bounds.gltf: one stored integer one past max ---------------------
b = Builder()
p0 = b.accessor("h", 5122, "VEC3", [0, 0, 0, 16384, 0, 0, 0, 16385, 0], 3,
                ([0, 0, 0], [16384, 16384, 0]), normalized=True, stride=8)
doc = b.finish({"asset": asset("a normalized position whose stored value passes the declared max"),
                "extensionsUsed": ["KHR_mesh_quantization"], "extensionsRequired": ["KHR_mesh_quantization"],
                "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
                "meshes": [{"primitives": [{"attributes": {"POSITION": p0}}]}]})
write("bad/normalized_outside_bounds.gltf", doc)

# --- valid/sparse_everywhere.gltf: sparse morph target, animation output, instancing --------
b = Builder()
quad = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]
pos = b.accessor("f", 5126, "VEC3", flat(quad), 4, ([0, 0, 0], [1, 1, 0]))
ind = b.accessor("H", 5123, "SCALAR", [0, 1, 2, 0, 2, 3], 6)
# morph target 0: no bufferView, vertex 2 moved by (0, 0, 0.5): sparse on zeros
t0 = b.accessor("f", 5126, "VEC3", [], 4, ([0, 0, 0], [0, 0, 0.5]), sparse=([2], [0, 0, 0.5]), view=False)
# morph target 1: a bufferView of zeros, vertex 0 and 3 replaced
t1 = b.accessor("f", 5126, "VEC3", [0] * 12, 4, ([0, -0.25, 0], [0.25, 0, 0]), sparse=([0, 3], [0.25, 0, 0, 0, -0.25, 0]))
times = b.accessor("f", 5126, "SCALAR", [0, 1, 2], 3, ([0], [2]))
# weights output: 3 keys x 2 targets, zeros except key 1 = (1, 0.5) and key 2 = (0, 1) (sparse)
w = b.accessor("f", 5126, "SCALAR", [0] * 6, 6, None, sparse=([2, 3, 5], [1, 0.5, 1]))
# instancing translations: 3 instances, all at x = 2 except instance 1 at (0, 3, 0) (sparse)
it = b.accessor("f", 5126, "VEC3", [2, 0, 0] * 3, 3, None, sparse=([1], [0, 3, 0]))
nor = normals(b, 4)
doc = b.finish({"asset": asset("sparse accessors in a morph target, an animation sampler and instancing"),
                "extensionsUsed": ["EXT_mesh_gpu_instancing"],
                "scene": 0, "scenes": [{"nodes": [0, 1]}],
                "nodes": [{"mesh": 0, "name": "morphed"},
                          {"mesh": 1, "name": "instanced", "extensions": {"EXT_mesh_gpu_instancing": {"attributes": {"TRANSLATION": it}}}}],
                "meshes": [{"weights": [0, 0], "primitives": [{"attributes": {"POSITION": pos, "NORMAL": nor}, "indices": ind, "targets": [{"POSITION": t0}, {"POSITION": t1}]}]},
                           {"primitives": [{"attributes": {"POSITION": pos, "NORMAL": nor}, "indices": ind}]}],
                "animations": [{"channels": [{"sampler": 0, "target": {"node": 0, "path": "weights"}}],
                                "samplers": [{"input": times, "output": w, "interpolation": "LINEAR"}]}]})
write("valid/sparse_everywhere.gltf", doc)

# --- pipeline/draco-input.gltf ---------------------------------------------------------------
b = Builder()
# mesh 0: SimpleSkin's quad: x in {-0.5, 0.5}, y in {0, 2}; a 14-bit grid over range 2 puts
# 0.5 at 8192 steps (0.500061), past the declared max.
skinquad = [(-0.5, 0, 0), (0.5, 0, 0), (0.5, 2, 0), (-0.5, 2, 0)]
p0 = b.accessor("f", 5126, "VEC3", flat(skinquad), 4, ([-0.5, 0, 0], [0.5, 2, 0]))
i0 = b.accessor("H", 5123, "SCALAR", [0, 1, 2, 0, 2, 3], 6)
# mesh 1: one accessor as POSITION and COLOR_0 (BoxVertexColors after glTF Transform's dedup)
cq = [(0.1, 0.2, 0.3), (0.9, 0.2, 0.3), (0.9, 0.7, 0.3), (0.1, 0.7, 0.6)]
p1 = b.accessor("f", 5126, "VEC3", flat(cq), 4, ([0.1, 0.2, 0.3], [0.9, 0.7, 0.6]))
nq = normals(b, 4)
doc = b.finish({"asset": asset("input of tests/data/pipeline/draco.glb"),
                "scene": 0, "scenes": [{"nodes": [0, 1, 2]}],
                "nodes": [{"mesh": 0, "name": "quad"}, {"mesh": 1, "name": "coloured", "translation": [2, 0, 0]},
                          {"mesh": 2, "name": "same quad", "translation": [-2, 0, 0]}],
                # mesh 2: mesh 0's primitive again (the same accessors), a second mesh
                "meshes": [{"name": "quad", "primitives": [{"attributes": {"POSITION": p0, "NORMAL": nq}, "indices": i0}]},
                           {"name": "coloured", "primitives": [{"attributes": {"POSITION": p1, "NORMAL": nq, "COLOR_0": p1}, "indices": i0}]},
                           {"name": "same quad", "primitives": [{"attributes": {"POSITION": p0, "NORMAL": nq}, "indices": i0}]}]})
write("pipeline/draco-input.gltf", doc)

# --- pipeline/morph-input.gltf: a quad with two morph targets --------------------------------
b = Builder()
mq = [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)]
p0 = b.accessor("f", 5126, "VEC3", flat(mq), 4, ([-1, -1, 0], [1, 1, 0]))
i0 = b.accessor("H", 5123, "SCALAR", [0, 1, 2, 0, 2, 3], 6)
t0 = b.accessor("f", 5126, "VEC3", flat([(0, 0, 0), (0, 0, 0), (0, 0.5, 0.3), (0, 0, 0)]), 4, ([0, 0, 0], [0, 0.5, 0.3]))
t1 = b.accessor("f", 5126, "VEC3", flat([(-0.4, 0, 0), (0, 0, 0), (0, 0, 0), (0, 0, -0.2)]), 4, ([-0.4, 0, -0.2], [0, 0, 0]))
nm = normals(b, 4)
doc = b.finish({"asset": asset("input of tests/data/pipeline/quantized-morph.glb"),
                "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0, "name": "morph"}],
                "meshes": [{"name": "morph", "weights": [0.5, 0.25],
                            "primitives": [{"attributes": {"POSITION": p0, "NORMAL": nm}, "indices": i0, "targets": [{"POSITION": t0}, {"POSITION": t1}]}]}]})
write("pipeline/morph-input.gltf", doc)

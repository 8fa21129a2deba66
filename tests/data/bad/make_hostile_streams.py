#!/usr/bin/env python3
"""Writes the hostile compressed-stream files of tests/data/bad/ from the valid files in
tests/data/compressed/ (see README.md here). Each keeps its seed's glTF JSON and patches one
count inside the compressed stream (or the meshopt extension), so a tiny file declares a huge
decode. Run from anywhere; it rewrites the files in place and is deterministic:

    python3 tests/data/bad/make_hostile_streams.py

Draco layout (libdraco 1.5.5, bitstream 2.2): an 11-byte header ("DRACO", major, minor,
geometry type, method, 16-bit flags), then for edgebreaker (method 1) the traversal type byte
and the varints encoded vertices, faces, the attribute-connectivity-set byte, the varints
symbols and split symbols; for sequential (method 0) the varints faces and points.
"""
import base64
import json
import pathlib

HERE = pathlib.Path(__file__).resolve().parent
COMPRESSED = HERE.parent / "compressed"


def varint(value):
    out = bytearray()
    while True:
        byte = value & 0x7F
        value >>= 7
        out.append(byte | (0x80 if value else 0))
        if not value:
            return bytes(out)


def read_varint(data, at):
    value, shift = 0, 0
    while True:
        byte = data[at]
        at += 1
        value |= (byte & 0x7F) << shift
        shift += 7
        if not byte & 0x80:
            return value, at


def load(name):
    doc = json.loads((COMPRESSED / name).read_text())
    uri = doc["buffers"][0]["uri"]
    return doc, bytearray(base64.b64decode(uri.split(",", 1)[1]))


def save(name, doc, buffer, note):
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(
        bytes(buffer)).decode()
    doc["buffers"][0]["byteLength"] = len(buffer)
    doc["asset"]["generator"] = "tests/data/bad/make_hostile_streams.py: " + note
    (HERE / name).write_text(json.dumps(doc, indent=1, sort_keys=True) + "\n")


def draco_stream(doc, buffer):
    view = doc["bufferViews"][
        doc["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]["bufferView"]]
    start = view.get("byteOffset", 0)
    stream = buffer[start:start + view["byteLength"]]
    assert stream[:5] == b"DRACO" and stream[5:7] == b"\x02\x02", "expected bitstream 2.2"
    return view, start, stream


def replace_stream(doc, buffer, view, start, stream):
    # The seeds hold one stream, at the end of buffer 0.
    assert start + view["byteLength"] == len(buffer)
    view["byteLength"] = len(stream)
    return buffer[:start] + stream


def edgebreaker_fields(stream):
    """(offset, value) of encoded vertices, faces, sets (a byte), symbols, split symbols."""
    assert stream[7] == 1 and stream[8] == 1, "expected an edgebreaker mesh"
    at = 12  # header + traversal type
    fields = []
    for kind in ("varint", "varint", "byte", "varint", "varint"):
        if kind == "byte":
            fields.append((at, at + 1, stream[at]))
            at += 1
        else:
            value, end = read_varint(stream, at)
            fields.append((at, end, value))
            at = end
    return fields


def patched(stream, fields, values):
    """The stream with each field replaced by its new value (varints re-encoded)."""
    out = bytearray(stream[:fields[0][0]])
    for (begin, end, _), value, kind in zip(fields, values,
                                            ("varint", "varint", "byte", "varint", "varint")):
        out += bytes([value]) if kind == "byte" else varint(value)
    out += stream[fields[-1][1]:]
    return out


def draco_faces_huge():
    doc, buffer = load("grid-draco.gltf")
    view, start, stream = draco_stream(doc, buffer)
    fields = edgebreaker_fields(stream)
    faces = 0xFFFFFFFF // 3  # libdraco's own ceiling; its corner table would need ~34 GB
    # libdraco's consistency checks: vertices <= 3 faces, vertices^2/2 >= 1.5 faces,
    # faces <= symbols * 4/3, split symbols <= symbols.
    vertices, symbols = 1 << 17, faces
    values = [vertices, faces, fields[2][2], symbols, fields[4][2]]
    buffer = replace_stream(doc, buffer, view, start, patched(stream, fields, values))
    save("draco_faces_huge.gltf", doc, buffer, "edgebreaker face count 1431655765")


def draco_attribute_sets():
    doc, buffer = load("grid-draco.gltf")
    view, start, stream = draco_stream(doc, buffer)
    fields = edgebreaker_fields(stream)
    values = [f[2] for f in fields]
    values[2] = 200  # attribute connectivity sets; the extension maps 3 attributes
    buffer = replace_stream(doc, buffer, view, start, patched(stream, fields, values))
    save("draco_attribute_sets.gltf", doc, buffer, "200 attribute connectivity sets")


def draco_points_huge():
    doc, buffer = load("grid-draco-sequential.gltf")
    view, start, stream = draco_stream(doc, buffer)
    assert stream[7] == 1 and stream[8] == 0, "expected a sequential mesh"
    faces, at = read_varint(stream, 11)
    points, end = read_varint(stream, at)
    assert stream[end] == 1 and points < 256, "expected raw 8-bit indices"
    indices = stream[end + 1:end + 1 + 3 * faces]
    huge = 500_000_000  # each float VEC3 attribute would take 6 GB
    # With 2^21 points or more the raw indices are little-endian uint32: rewrite them so the
    # connectivity still decodes and libdraco goes on to size the attributes.
    wide = b"".join(i.to_bytes(4, "little") for i in indices)
    stream = stream[:at] + varint(huge) + b"\x01" + wide + stream[end + 1 + 3 * faces:]
    buffer = replace_stream(doc, buffer, view, start, stream)
    save("draco_points_huge.gltf", doc, buffer, "sequential point count 500000000")


def meshopt_count_huge():
    doc, buffer = load("grid-meshopt.gltf")
    count = 100_000_000  # 1.2 GB of VEC3 floats, under the 2 GiB decode limit
    view = doc["bufferViews"][0]
    view["byteLength"] = count * 12
    view["extensions"]["EXT_meshopt_compression"]["count"] = count
    doc["buffers"][1]["byteLength"] = max(doc["buffers"][1]["byteLength"], count * 12)
    save("meshopt_count_huge.gltf", doc, buffer, "meshopt count 100000000 on a 103-byte stream")


if __name__ == "__main__":
    draco_faces_huge()
    draco_attribute_sets()
    draco_points_huge()
    meshopt_count_huge()

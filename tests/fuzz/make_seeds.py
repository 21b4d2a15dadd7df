#!/usr/bin/env python3
"""Writes the hand-made part of the fuzz seed corpus (tests/fuzz/corpus/seed-*): small glTF
files that reach every part of the loader (embedded buffers, .glb, strips and fans, COLOR_0,
lights, cameras, hierarchy, materials). Run from the repository root."""
import base64, json, struct, pathlib

out = pathlib.Path("tests/fuzz/corpus")

def buffer(parts):
    data = b"".join(parts)
    return data + b"\0" * (-len(data) % 4)

def floats(values):
    return struct.pack("<%df" % len(values), *values)

positions = floats([0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0])
normals = floats([0, 0, 1] * 4)
colours = bytes([255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255])
indices = struct.pack("<6H", 0, 1, 2, 2, 1, 3)
strip = bytes([0, 1, 2, 3])
blob = buffer([positions, normals, colours, indices, strip])
views = [
    {"buffer": 0, "byteOffset": 0, "byteLength": 48},
    {"buffer": 0, "byteOffset": 48, "byteLength": 48},
    {"buffer": 0, "byteOffset": 96, "byteLength": 16},
    {"buffer": 0, "byteOffset": 112, "byteLength": 12},
    {"buffer": 0, "byteOffset": 124, "byteLength": 4},
]
accessors = [
    {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"},
    {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
    {"bufferView": 2, "componentType": 5121, "normalized": True, "count": 4, "type": "VEC4"},
    {"bufferView": 3, "componentType": 5123, "count": 6, "type": "SCALAR"},
    {"bufferView": 4, "componentType": 5121, "count": 4, "type": "SCALAR"},
]
doc = {
    "asset": {"version": "2.0"},
    "extensionsUsed": ["KHR_lights_punctual"],
    "extensions": {"KHR_lights_punctual": {"lights": [
        {"type": "spot", "color": [1, 0.9, 0.8], "intensity": 20, "range": 10,
         "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.6}},
        {"type": "point", "intensity": 5},
        {"type": "directional", "intensity": 0.5}]}},
    "scene": 0,
    "scenes": [{"name": "main", "nodes": [0, 3]}],
    "nodes": [
        {"name": "root", "children": [1, 2], "translation": [0, 0, -1],
         "rotation": [0, 0.38268343, 0, 0.92387953], "scale": [1, 2, 1]},
        {"name": "quad", "mesh": 0},
        {"name": "lamp", "translation": [0, 2, 2],
         "extensions": {"KHR_lights_punctual": {"light": 0}}},
        {"name": "eye", "camera": 0, "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0.5, 4, 1],
         "extensions": {"KHR_lights_punctual": {"light": 1}}},
    ],
    "cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1}}],
    "materials": [
        {"name": "red", "pbrMetallicRoughness": {"baseColorFactor": [1, 0.2, 0.1, 1],
                                                 "metallicFactor": 0, "roughnessFactor": 0.4}},
        {"name": "glass", "alphaMode": "BLEND", "doubleSided": True, "emissiveFactor": [0.1, 0, 0],
         "pbrMetallicRoughness": {"baseColorFactor": [0.2, 0.4, 1, 0.5]}},
    ],
    "meshes": [{"primitives": [
        {"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 3, "material": 0},
        {"attributes": {"POSITION": 0, "COLOR_0": 2}, "indices": 4, "mode": 5, "material": 1},
        {"attributes": {"POSITION": 0}, "indices": 4, "mode": 6},
    ]}],
    "accessors": accessors,
    "bufferViews": views,
    "buffers": [{"byteLength": len(blob),
                 "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}],
}
(out / "seed-everything.gltf").write_text(json.dumps(doc))

# The same as a .glb with the buffer in the BIN chunk.
glb_doc = dict(doc)
glb_doc["buffers"] = [{"byteLength": len(blob)}]
text = json.dumps(glb_doc).encode()
text += b" " * (-len(text) % 4)
glb = struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(text) + 8 + len(blob))
glb += struct.pack("<II", len(text), 0x4E4F534A) + text + struct.pack("<II", len(blob), 0x004E4942) + blob
(out / "seed-everything.glb").write_bytes(glb)

# Orthographic camera, no scenes (every root node), mirroring scale, MASK.
doc2 = {
    "asset": {"version": "2.0"},
    "nodes": [{"mesh": 0, "scale": [-1, 1, 1], "camera": 0}],
    "cameras": [{"type": "orthographic", "orthographic": {"xmag": 2, "ymag": 2, "znear": 0, "zfar": 10}}],
    "materials": [{"alphaMode": "MASK", "alphaCutoff": 0.4,
                   "pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 0.5]}}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "material": 0}]}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
    "bufferViews": [{"buffer": 0, "byteLength": 36, "byteStride": 12}],
    "buffers": [{"byteLength": 36, "uri": "data:application/gltf-buffer;base64," +
                 base64.b64encode(positions[:36]).decode()}],
}
(out / "seed-orthographic.gltf").write_text(json.dumps(doc2))

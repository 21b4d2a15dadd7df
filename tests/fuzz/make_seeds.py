#!/usr/bin/env python3
"""Writes the hand-made part of the fuzz seed corpus (tests/fuzz/corpus/seed-*): small glTF
files that reach every part of the loader (embedded buffers, .glb, strips and fans, COLOR_0,
lights, cameras, hierarchy, materials, textures with images to decode, samplers, texture
transforms, sparse and quantized accessors, skipped lines). Run from the repository root."""
import base64, io, json, struct, pathlib, zlib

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

# ---- Textures: images that reach the decoder -----------------------------------------------------

def png(width, height, channels, rows):
    """A PNG of 8-bit samples (1 grey, 2 grey + alpha, 3 RGB, 4 RGBA), `rows` a list of bytes."""
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    colour = {1: 0, 2: 4, 3: 2, 4: 6}[channels]
    raw = b"".join(b"\0" + row for row in rows)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, colour, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))

checker = png(4, 4, 4, [b"".join(bytes([255 * ((x + y) % 2), 128, 64, 255 - 40 * x])
                                 for x in range(4)) for y in range(4)])
grey = png(2, 2, 1, [b"\x00\xff", b"\x80\x40"])

def jpeg():
    """A small JPEG, when Pillow is at hand (the seed is optional)."""
    try:
        from PIL import Image
    except ImportError:
        return None
    out = io.BytesIO()
    Image.new("RGB", (8, 8), (200, 100, 50)).save(out, "JPEG", quality=90)
    return out.getvalue()

texcoords = floats([0, 0, 1, 0, 0, 1, 1, 1])
tangents = floats([1, 0, 0, 1] * 4)
quantized = struct.pack("<12H", 0, 0, 0, 2, 0, 0, 0, 2, 0, 2, 2, 0)
sparse_indices = struct.pack("<H", 3) + b"\0\0"
sparse_values = floats([3, 3, 0])
lines = bytes([0, 1, 1, 3])

def textured(images, blob_parts, image_views):
    """The quad with every texture slot, three samplers, a transform, and the given images."""
    parts = [positions, normals, texcoords, tangents, indices, quantized, sparse_indices,
             sparse_values, lines] + blob_parts
    offsets, at = [], 0
    for part in parts:
        offsets.append(at)
        at += len(part) + (-len(part) % 4)
    blob = b"".join(part + b"\0" * (-len(part) % 4) for part in parts)
    views = [{"buffer": 0, "byteOffset": o, "byteLength": len(p)} for o, p in zip(offsets, parts)]
    for image, view in zip(images, image_views):
        if view is not None:
            image["bufferView"] = 9 + view
    doc = {
        "asset": {"version": "2.0"},
        "extensionsUsed": ["KHR_texture_transform", "KHR_mesh_quantization",
                           "KHR_materials_emissive_strength"],
        "scenes": [{"nodes": [0, 1]}],
        "nodes": [{"name": "quad", "mesh": 0}, {"name": "mirror", "mesh": 0, "scale": [-1, 1, 1]}],
        "samplers": [{}, {"magFilter": 9728, "minFilter": 9984, "wrapS": 33071, "wrapT": 33648},
                     {"magFilter": 9729, "minFilter": 9729}],
        "images": images,
        "textures": [{"source": i % len(images), "sampler": i % 3} for i in range(4)],
        "materials": [
            {"name": "all", "alphaMode": "MASK", "alphaCutoff": 0.3, "doubleSided": True,
             "pbrMetallicRoughness": {
                 "baseColorTexture": {"index": 0, "extensions": {"KHR_texture_transform": {
                     "offset": [0.5, 0], "rotation": 0.3, "scale": [2, 2]}}},
                 "metallicRoughnessTexture": {"index": 1}, "baseColorFactor": [1, 0.8, 0.6, 1]},
             "normalTexture": {"index": 2, "scale": 0.5},
             "occlusionTexture": {"index": 3, "strength": 0.7, "texCoord": 1},
             "emissiveTexture": {"index": 0}, "emissiveFactor": [0.5, 0.5, 0.5],
             "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 1.5}}},
            {"name": "blend", "alphaMode": "BLEND",
             "pbrMetallicRoughness": {"baseColorTexture": {"index": 1}}},
        ],
        "meshes": [{"primitives": [
            {"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2, "TEXCOORD_1": 2},
             "indices": 4, "material": 0},
            {"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2, "TANGENT": 3,
                            "COLOR_0": 6}, "indices": 4, "material": 0},
            {"attributes": {"POSITION": 5, "TEXCOORD_0": 2}, "indices": 4, "material": 1},
            {"attributes": {"POSITION": 7, "NORMAL": 1}, "indices": 4},
            {"attributes": {"POSITION": 0}, "indices": 8, "mode": 1},
        ]}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"},
            {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"},
            {"bufferView": 3, "componentType": 5126, "count": 4, "type": "VEC4"},
            {"bufferView": 4, "componentType": 5123, "count": 6, "type": "SCALAR"},
            {"bufferView": 5, "componentType": 5123, "count": 4, "type": "VEC3"},
            {"componentType": 5126, "count": 4, "type": "VEC4"},
            {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
             "sparse": {"count": 1, "indices": {"bufferView": 6, "componentType": 5123},
                        "values": {"bufferView": 7}}},
            {"bufferView": 8, "componentType": 5121, "count": 4, "type": "SCALAR"},
        ],
        "bufferViews": views,
    }
    return doc, blob

# Images as data URIs in a .gltf.
doc, blob = textured([{"uri": "data:image/png;base64," + base64.b64encode(checker).decode()},
                      {"uri": "data:image/png;base64," + base64.b64encode(grey).decode()}], [], [])
doc["buffers"] = [{"byteLength": len(blob),
                   "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}]
(out / "seed-textured.gltf").write_text(json.dumps(doc))

# Images in buffer views of a .glb's BIN chunk, so that mutations reach the image bytes.
extra = [checker, grey] + ([jpeg()] if jpeg() else [])
images = [{"mimeType": "image/png"}, {"mimeType": "image/png"}] + (
    [{"mimeType": "image/jpeg"}] if len(extra) == 3 else [])
doc, blob = textured(images, extra, list(range(len(extra))))
doc["buffers"] = [{"byteLength": len(blob)}]
text = json.dumps(doc).encode()
text += b" " * (-len(text) % 4)
glb = struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(text) + 8 + len(blob))
glb += struct.pack("<II", len(text), 0x4E4F534A) + text + struct.pack("<II", len(blob), 0x004E4942) + blob
(out / "seed-textured.glb").write_bytes(glb)


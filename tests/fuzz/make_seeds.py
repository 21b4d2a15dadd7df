#!/usr/bin/env python3
"""Writes the hand-made part of the fuzz seed corpora: tests/fuzz/corpus/loader/seed-*, small glTF
files that reach every part of the loader (embedded buffers, .glb, strips and fans, COLOR_0,
lights, cameras, hierarchy, materials, textures with images to decode, samplers, texture
transforms, sparse and quantized accessors, skipped lines); tests/fuzz/corpus/scene_models/seed-*,
scene files with their models (scene_models_fuzzer.cpp's format); and
tests/fuzz/corpus/job_file/seed-*, facet_batch job files. Run from the repository root."""
import base64, io, json, struct, pathlib, zlib

out = pathlib.Path("tests/fuzz/corpus/loader")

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


# ---- Scene files with models: "scene --8<-- m0 --8<-- m1" ------------------------------------------

models_out = pathlib.Path("tests/fuzz/corpus/scene_models")
models_out.mkdir(parents=True, exist_ok=True)
cut = b"\n--8<--\n"

def scene(doc):
    return json.dumps(doc).encode()

# A .glb placed twice, moved, its materials replaced, a light on one of its nodes.
(models_out / "seed-glb-placed.txt").write_bytes(cut.join([scene({
    "camera": {"position": [0, 2, 7], "target": [0, 0, 0]},
    "materials": {"green": {"diffuse": [0.2, 0.6, 0.2], "ambient": [0.2, 0.6, 0.2]}},
    "objects": [{"shape": "sphere", "radius": 0.5, "translate": [-2, 0, 0]}],
    "models": [{"name": "a", "file": "m0.glb", "translate": [0.5, 0, -1],
                "override_materials": {"red": "green"}, "method": "phong"},
               {"name": "b", "file": "m0.glb", "scale": [2, 2, 2], "scene": "main",
                "normals": "smooth", "crease_angle": 30, "light_falloff": "gltf", "lights": False,
                "material": {"diffuse": [1, 1, 1]}}],
    "lights": [{"type": "point", "position": [0, 1.2, 0], "attach": {"node": "a/lamp"}}]}),
    glb]))
# A .gltf whose buffer is the second part (m1.bin), and a textured .gltf.
external = dict(doc2)
external["buffers"] = [{"byteLength": 36, "uri": "m1.bin"}]
(models_out / "seed-gltf-external.txt").write_bytes(cut.join([scene({
    "models": [{"file": "m0.gltf", "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}],
    "lights": [{"type": "directional", "direction": [0, -1, -1], "attach": "camera"}]}),
    json.dumps(external).encode(), positions[:36]]))
(models_out / "seed-two-models.txt").write_bytes(cut.join([scene({
    "models": [{"name": "t", "file": "m0.gltf", "rotate": [0, 30, 0]},
               {"name": "e", "file": "m1.gltf", "override_materials": {"glass": {"diffuse": [0, 0, 1]}}}]}),
    (pathlib.Path("tests/fuzz/corpus/loader") / "seed-textured.gltf").read_bytes(),
    (pathlib.Path("tests/fuzz/corpus/loader") / "seed-everything.gltf").read_bytes()]))

# ---- facet_batch job files (job_file_fuzzer.cpp: JSON when the size is even, JSON Lines when odd;
# its folder holds a.json, b.json, c.json and m.gltf) -------------------------------------------------

jobs_out = pathlib.Path("tests/fuzz/corpus/job_file")
jobs_out.mkdir(parents=True, exist_ok=True)

def job_file(name, text, lines):
    data = text.encode()
    if len(data) % 2 != int(lines):
        data += b"\n"
    (jobs_out / name).write_bytes(data)

job_file("seed-sweep.json", json.dumps({
    "defaults": {"scene": "a.json", "size": [64, 48], "png_level": 3},
    "jobs": [
        {"output": "out/{scene}_{method}_{view:03}_{angle}.png", "turntable": {"views": 4, "degrees": 90, "start": 10, "axis": [0, 1, 0]},
         "sweep": {"method": ["flat", "gouraud", "phong"], "size": [[8, 8], 16]}},
        {"scene": "@default", "size": 32, "output": "out/{{x}}{index:05}.jpg", "jpeg_quality": 85},
        {"scene": "b.json", "output": "out/{size}_{format}_{samples}.exr", "format": "float", "samples": 4,
         "camera": {"fov_y": 30, "position": [0, 1, 5]},
         "lights": [{"type": "point", "position": [0, 2, 0], "attach": {"node": "ball"}}]},
        {"scene": "c.json", "output": "out/{width}x{height}.tif", "format": "srgb8",
         "sweep": {"png_filter": ["none", "paeth"], "camera": [{"projection": "orthographic", "ortho_height": 3}, {}]}},
        {"scene": "m.gltf", "output": "out/model_{views}.png", "png_filter": "adaptive"},
    ]}), False)
job_file("seed-array.json", "// comments are accepted\n" + json.dumps([
    {"scene": "b.json", "output": "b/{method}.png", "sweep": {"lights": [[], [{"type": "directional", "direction": [0, 0, -1]}]],
                                                             "scene": ["a.json", "b.json"]}},
    {"scene": "a.json", "output": "a/{index}.png", "method": "phong"}]) + "/* end */", False)
job_file("seed-lines.jsonl", "\n".join([
    json.dumps({"scene": "a.json", "output": "l/{index}.png", "size": [16, 16]}),
    "",
    json.dumps({"scene": "b.json", "output": "l/{scene}_{view}.png", "turntable": {"views": 3}}),
    json.dumps({"scene": "c.json", "output": "l/c.jpg", "method": "gouraud"})]), True)

#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""How real glTF models look: renders each model with `facet MODEL -s 512x512` (the loader's
default camera and headlight, sRGB-encoded output), measures what the look test measures
(tests/gpu/gltf_look_test.cpp: largest share of one colour, distinct colours, saturated white,
mean lightness, mean hue over the object's pixels), and writes a contact sheet: Facet's image next
to the same view through a reference glTF renderer (pyrender, a PBR rasterizer, from PyPI), when
pyrender is installed.

A development tool, not a test dependency: it needs numpy and Pillow, and for the reference
column `pip install pyrender` plus Mesa's OSMesa (`apt-get install libosmesa6`).

usage: scripts/gltf_look.py [--facet build/release/apps/facet/facet] [--out DIR]
                            [--sheet docs/images/gltf_contact_sheet.png] MODEL...
Prints one Markdown table row per model.
"""
import argparse
import colorsys
import math
import os
import subprocess
import sys
import tempfile

import numpy as np
from PIL import Image, ImageDraw

MAGENTA = (255, 0, 255)


def measure(rgb, background=MAGENTA):
    """The look test's figures over the pixels that are not the background."""
    pixels = rgb.reshape(-1, 3).astype(np.int64)
    mask = ~np.all(pixels == np.array(background), axis=1)
    obj = pixels[mask]
    if len(obj) == 0:
        return None
    keys = obj[:, 0] << 16 | obj[:, 1] << 8 | obj[:, 2]
    _, counts = np.unique(keys, return_counts=True)
    high = obj.max(axis=1)
    low = obj.min(axis=1)
    d = (high - low).astype(np.float64)
    hue = np.zeros(len(obj))
    with np.errstate(divide="ignore", invalid="ignore"):
        r, g, b = obj[:, 0], obj[:, 1], obj[:, 2]
        hr = np.mod((g - b) / d, 6.0)
        hg = (b - r) / d + 2.0
        hb = (r - g) / d + 4.0
        hue = np.where(high == r, hr, np.where(high == g, hg, hb))
    hue = np.where(d > 0, hue, 0.0) * math.pi / 3.0
    x = np.sum(np.cos(hue) * d)
    y = np.sum(np.sin(hue) * d)
    return {
        "pixels": int(len(obj)),
        "largest": float(counts.max() / len(obj)),
        "distinct": int(len(counts)),
        "white": float(np.mean(np.all(obj == 255, axis=1))),
        "lightness": float(np.mean((high + low) / 510.0)),
        "hue": float(math.degrees(math.atan2(y, x)) % 360.0),
    }


def passes(m, name):
    if m is None:
        return False
    if name == "Box":
        return True
    return (m["largest"] <= 0.05 and m["distinct"] >= 256 and m["white"] <= 0.05
            and m["lightness"] >= 0.08)


def facet_camera(scene):
    """The loader's framing camera (docs/GLTF.md, "Cameras"), from the scene's world bounds."""
    low, high = scene.bounds
    centre = (low + high) / 2.0
    radius = np.linalg.norm(high - low) / 2.0 or 1.0
    deg = math.pi / 180.0
    distance = radius / math.sin(22.5 * deg) * 1.05
    direction = np.array([math.sin(30 * deg) * math.cos(25 * deg), math.sin(25 * deg),
                          math.cos(30 * deg) * math.cos(25 * deg)])
    eye = centre + direction * distance
    forward = (centre - eye) / np.linalg.norm(centre - eye)
    right = np.cross(forward, [0.0, 1.0, 0.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    pose = np.eye(4)
    pose[:3, 0], pose[:3, 1], pose[:3, 2], pose[:3, 3] = right, up, -forward, eye
    return pose, max(distance - 1.5 * radius, 0.01 * distance), distance + 1.5 * radius


def reference_image(path, size):
    """pyrender's image of the model under the same camera and headlight, or None."""
    os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")
    try:
        import pyrender
        import trimesh
    except Exception:
        return None
    try:
        tm = trimesh.load(path, force="scene")
        scene = pyrender.Scene.from_trimesh_scene(tm, bg_color=[1.0, 0.0, 1.0, 1.0],
                                                  ambient_light=[0.1, 0.1, 0.1])
        pose, znear, zfar = facet_camera(tm)
        camera = pyrender.PerspectiveCamera(yfov=math.radians(45.0), znear=znear, zfar=zfar)
        scene.add(camera, pose=pose)
        # Facet's headlight: a directional light from (0.3, 0.5, 1) in eye space.
        light_dir = np.array([0.3, 0.5, 1.0]) / np.linalg.norm([0.3, 0.5, 1.0])
        z = light_dir
        x = np.cross([0.0, 1.0, 0.0], z)
        x /= np.linalg.norm(x)
        y = np.cross(z, x)
        eye_light = np.eye(4)
        eye_light[:3, 0], eye_light[:3, 1], eye_light[:3, 2] = x, y, z
        scene.add(pyrender.DirectionalLight(color=np.ones(3), intensity=3.0),
                  pose=pose @ eye_light)
        renderer = pyrender.OffscreenRenderer(size, size)
        color, _ = renderer.render(scene)
        renderer.delete()
        return np.asarray(color[:, :, :3])
    except Exception as error:  # a model pyrender cannot draw: say so, keep going
        print(f"note: pyrender: {path}: {error}", file=sys.stderr)
        return None


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--facet", default="build/release/apps/facet/facet")
    parser.add_argument("--out", default=None)
    parser.add_argument("--sheet", default=None)
    parser.add_argument("--size", type=int, default=512)
    parser.add_argument("models", nargs="+")
    args = parser.parse_args()
    out = args.out or tempfile.mkdtemp(prefix="facet-look-")
    os.makedirs(out, exist_ok=True)
    rows = []
    print("| model | object px | largest colour | distinct | white | lightness | hue | ok "
          "| pyrender: largest colour, distinct, white, lightness, hue |")
    print("|---|---:|---:|---:|---:|---:|---:|---|---|")
    failures = 0
    for model in args.models:
        name = os.path.splitext(os.path.basename(model))[0]
        png = os.path.join(out, name + ".png")
        run = subprocess.run([args.facet, model, "-s", f"{args.size}x{args.size}", "-o", png,
                              "--background", "1,0,1"], capture_output=True, text=True)
        if run.returncode != 0:
            # Older builds have no --background: render on black and say so.
            print(f"note: {name}: {run.stderr.strip().splitlines()[-1]}", file=sys.stderr)
            failures += 1
            continue
        rgb = np.asarray(Image.open(png).convert("RGB"))
        m = measure(rgb)
        ok = passes(m, name)
        failures += 0 if ok else 1
        ref = reference_image(model, args.size)
        r = measure(ref) if ref is not None else None
        other = (f"{r['largest']:.3f}, {r['distinct']}, {r['white']:.3f}, {r['lightness']:.3f}, "
                 f"{r['hue']:.0f}" if r else "-")
        if m:
            print(f"| {name} | {m['pixels']} | {m['largest']:.3f} | {m['distinct']} | "
                  f"{m['white']:.3f} | {m['lightness']:.3f} | {m['hue']:.0f} | "
                  f"{'yes' if ok else 'NO'} | {other} |")
        rows.append((name, rgb, ref))
    if args.sheet and rows:
        tile = 192
        sheet = Image.new("RGB", (2 * tile * 3, tile * ((len(rows) + 2) // 3) + 0), (40, 40, 40))
        draw = ImageDraw.Draw(sheet)
        for i, (name, rgb, ref) in enumerate(rows):
            x = (i % 3) * 2 * tile
            y = (i // 3) * tile
            sheet.paste(Image.fromarray(rgb).resize((tile, tile)), (x, y))
            if ref is not None:
                sheet.paste(Image.fromarray(ref).resize((tile, tile)), (x + tile, y))
            draw.text((x + 4, y + 4), name + " (Facet | pyrender)", fill=(255, 255, 255))
        sheet.save(args.sheet, optimize=True)
        print(f"contact sheet: {args.sheet}", file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

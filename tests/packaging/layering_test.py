#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The engine's layers (docs/ARCHITECTURE.md, "Where things are"), checked by #include lines.

Each folder of engine/src may include the public headers (facet/), its own files and the
folders listed for it below, and nothing else: the loaders (gltf/, io/) are never reached from
the renderer, vk/ knows nothing of scenes, scene/ and gltf/ do not include each other, and the
public headers include no internal header at all. The top-level files of engine/src (the
renderer, the pipelines, image I/O) are the layer named "renderer".

    layering_test.py ENGINE_DIR
"""
import os
import re
import sys

ALLOWED = {
    "vk": set(),
    "geometry": set(),
    "scene": set(),
    "scene_rules": {"geometry"},
    "gltf": {"geometry", "scene_rules"},
    "io": {"gltf", "scene", "scene_rules", "geometry"},
    "auto": {"geometry", "scene", "scene_rules"},
    "texture": {"renderer", "vk"},
    "render": {"renderer", "vk", "texture", "geometry", "scene", "scene_rules"},
    "present": {"renderer", "vk"},
    "renderer": {"render", "texture", "vk", "geometry", "scene", "scene_rules", "auto",
                 "facet_shaders"},
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def layer_of(src, path):
    rel = os.path.relpath(path, src)
    return rel.split(os.sep)[0] if os.sep in rel else "renderer"


def included_layer(src, own_folder, name):
    if "/" not in name:
        # A bare name is the file's own folder first, then engine/src's top level.
        return None if os.path.exists(os.path.join(own_folder, name)) else "renderer"
    head = name.split("/")[0]
    if head == "facet":
        return None  # the public headers
    return head


def main():
    engine = sys.argv[1]
    src = os.path.join(engine, "src")
    problems = []
    checked = 0
    for root, _, files in os.walk(src):
        for file in sorted(files):
            if not file.endswith((".cpp", ".hpp", ".h")):
                continue
            path = os.path.join(root, file)
            layer = layer_of(src, path)
            if layer not in ALLOWED:
                problems.append(f"{os.path.relpath(path, engine)}: folder {layer}/ has no entry "
                                "in the layer table (tests/packaging/layering_test.py)")
                continue
            with open(path, encoding="utf-8", errors="replace") as text:
                for number, line in enumerate(text, 1):
                    match = INCLUDE.match(line)
                    if not match:
                        continue
                    checked += 1
                    target = included_layer(src, root, match.group(1))
                    if target is None or target == layer or target in ALLOWED[layer]:
                        continue
                    problems.append(f"{os.path.relpath(path, engine)}:{number}: {layer} includes "
                                    f"\"{match.group(1)}\" ({target}); it may include "
                                    f"{', '.join(sorted(ALLOWED[layer])) or 'only facet/'}")
    public = os.path.join(engine, "include", "facet")
    for file in sorted(os.listdir(public)):
        with open(os.path.join(public, file), encoding="utf-8", errors="replace") as text:
            for number, line in enumerate(text, 1):
                match = INCLUDE.match(line)
                if match:
                    checked += 1
                    name = match.group(1)
                    if not name.startswith("facet/") and not os.path.exists(
                            os.path.join(public, name)):
                        problems.append(f"include/facet/{file}:{number}: a public header "
                                        f"includes \"{name}\", which is not public")
    for problem in problems:
        print(problem)
    print(f"{checked} #include lines checked, {len(problems)} outside the layers")
    return 1 if problems or checked == 0 else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env bash
# Regenerates docs/images/viewer.png: facet_view under Xvfb, scripted, on the default scene; each
# tile is a frame read back from the window's swapchain: the scene's own methods, then the keys
# f (flat), g (Gouraud) and p (Phong, with the spot light swung round by a drag). Tiled with
# oiiotool (Debian openimageio-tools; needed for this picture only).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh release >/dev/null
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cat >"$out/script.txt" <<'SCRIPT'
wait 2
screenshot 1-own
key f
screenshot 2-flat
key g
screenshot 3-gouraud
key p
key m
drag 60 0
screenshot 4-phong
SCRIPT
xvfb-run -a -s "-screen 0 1280x1024x24 -nolisten tcp" build/release/apps/facet_view/facet_view \
  -q --size 512x256 --script "$out/script.txt" --output-dir "$out"
oiiotool "$out/1-own.png" "$out/2-flat.png" "$out/3-gouraud.png" "$out/4-phong.png" \
  --mosaic:pad=4 2x2 --ch R,G,B -o docs/images/viewer.png
echo "docs/images/viewer.png"

#!/usr/bin/env bash
# The speed / accuracy study (docs/STUDY.md): regenerates docs/study/ from scratch -- every point
# as CSV and JSON, the charts (PNG + SVG), TABLES.md -- and the fitted model of
# `facet --method auto` (engine/src/auto/fitted_model.inc, docs/study/auto_model.json), then
# rebuilds so that the command-line tool uses it. The peer (apps/facet_bench/peer_gl.py) is run
# in the same run for the comparison on the lecture sphere.
# Needs (installed here if missing): Debian python3-matplotlib; for the peer as scripts/bench.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
scripts/setup.sh >/dev/null
scripts/build.sh release >/dev/null
out=docs/study
work=build/study
rm -rf "$out" "$work"
mkdir -p "$out" "$work"

peer=$work/peer.jsonl
: >"$peer"
if python3 -c "import moderngl, numpy, PIL" 2>/dev/null || pip install -q moderngl==5.13.0 numpy pillow; then
  for method in gouraud phong; do
    line=$(python3 apps/facet_bench/peer_gl.py --method "$method" --size 512 --seg 64 --frames 30 \
      --out "$work/peer-$method.png")
    draw=$(sed -E 's/.*draw_ms=([0-9.]+).*/\1/' <<<"$line")
    echo "{\"method\":\"$method\",\"size\":512,\"seg\":64,\"draw_ms\":$draw,\"image\":\"$work/peer-$method.png\"}" >>"$peer"
  done
else
  echo "study: the peer could not be set up; the peer comparison is left out" >&2
fi

build/release/apps/facet_study/facet_study --out "$out" --peer "$peer" \
  --model-source engine/src/auto/fitted_model.inc "$@"
/usr/bin/python3 scripts/study_charts.py "$out"
scripts/build.sh release >/dev/null
# The outline cases of docs/STUDY.md (E in {2, 4, 8, 16}, the outline ignored and at 0.5 px; the
# lecture sphere at 1024 x 1024, the torus and the teapot in the lecture's light at 512 x 512),
# with the model just rebuilt in.
build/release/apps/facet_study/facet_study --out "$out" --outline-cases scenes/lecture_sphere.json
for scene in lecture_torus lecture_teapot; do
  build/release/apps/facet_study/facet_study --out "$out" --outline-cases "scenes/$scene.json" \
    --outline-size 512
done
echo "study: docs/study regenerated in $(($(date +%s) - start)) s"

#!/usr/bin/env bash
# The core benchmark: Facet's ms per frame per method on the lecture sphere at 512 and 1024
# pixels, against the peer (the lecture's shaders in OpenGL on the same Mesa rasterizer),
# measured in the same run, interleaved, median of repeated runs. Writes
# build/bench/core.jsonl and prints a table with the ratios.
# Needs (installed here if missing): pip moderngl==5.13.0 numpy pillow; Debian libegl1 libgl1-mesa-dri.
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=${REPEATS:-5}
scripts/setup.sh >/dev/null
python3 -c "import moderngl, numpy, PIL" 2>/dev/null || pip install -q moderngl==5.13.0 numpy pillow
dpkg-query -W -f='${Status}' libegl1 2>/dev/null | grep -q "ok installed" ||
  { apt-get install -y -qq libegl1 libgl1-mesa-dri >/dev/null; }
scripts/build.sh release >/dev/null
mkdir -p build/bench
out=build/bench/core.jsonl
: >"$out"
for round in $(seq "$repeats"); do
  build/release/apps/facet_bench/facet_bench --repeats 1 --frames 30 | sed "s/^{/{\"round\":$round,/" >>"$out"
  # Both flat paths, for docs/BENCHMARKS.md (the plain "flat" rows are the automatic choice).
  for strategy in pull geometry; do
    build/release/apps/facet_bench/facet_bench --repeats 1 --frames 30 --methods flat --flat "$strategy" |
      sed "s/^{/{\"round\":$round,/; s/\"method\":\"flat\"/\"method\":\"flat-$strategy\"/" >>"$out"
  done
  for method in gouraud phong; do
    for size in 512 1024; do
      line=$(python3 apps/facet_bench/peer_gl.py --method "$method" --size "$size" --seg 64 --frames 30)
      draw=$(sed -E 's/.*draw_ms=([0-9.]+).*/\1/' <<<"$line")
      full=$(sed -E 's/.*draw\+readback_ms=([0-9.]+).*/\1/' <<<"$line")
      echo "{\"round\":$round,\"renderer\":\"peer\",\"method\":\"$method\",\"size\":$size,\"draw_ms\":$draw,\"draw_readback_ms\":$full}" >>"$out"
    done
  done
done
python3 scripts/bench_table.py "$out"

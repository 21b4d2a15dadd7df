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
bench=build/release/apps/facet_bench/facet_bench
tag() { sed "s/^{/{\"round\":$round,/; s/\"method\":\"$1\"/\"method\":\"$2\"/"; }
peer() {  # method size segments
  local line draw full
  line=$(python3 apps/facet_bench/peer_gl.py --method "$1" --size "$2" --seg "$3" --frames 30)
  draw=$(sed -E 's/.*draw_ms=([0-9.]+).*/\1/' <<<"$line")
  full=$(sed -E 's/.*draw\+readback_ms=([0-9.]+).*/\1/' <<<"$line")
  echo "{\"round\":$round,\"renderer\":\"peer\",\"method\":\"$1\",\"size\":$2,\"triangles\":$(($3 * $3)),\"draw_ms\":$draw,\"draw_readback_ms\":$full}" >>"$out"
}
for round in $(seq "$repeats"); do
  # The lecture sphere (64 segments, 4096 triangles) with the automatic culling of hidden faces.
  $bench --repeats 1 --frames 30 --sizes 512,1024,2048 | tag x x >>"$out"
  # The same with that culling forced off: the shaders alone.
  $bench --repeats 1 --frames 30 --sizes 1024 --methods gouraud,phong --cull-hidden off |
    sed 's/"method":"\([a-z]*\)"/"method":"\1-nocull"/' | tag x x >>"$out"
  # 256 segments (65,536 triangles): per-vertex and per-triangle work.
  $bench --repeats 1 --frames 10 --sizes 1024 --seg 256 --methods flat,gouraud,phong | tag x x >>"$out"
  # Both flat paths, for docs/BENCHMARKS.md (the plain "flat" rows are the automatic choice).
  for strategy in pull geometry; do
    $bench --repeats 1 --frames 30 --methods flat --flat "$strategy" | tag flat "flat-$strategy" >>"$out"
  done
  for method in gouraud phong; do
    for size in 512 1024; do peer "$method" "$size" 64; done
    peer "$method" 1024 256
  done
  peer phong 2048 64
done
python3 scripts/bench_table.py "$out"

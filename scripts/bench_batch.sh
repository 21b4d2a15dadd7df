#!/usr/bin/env bash
# The batch benchmark: images per second for 200 images of the lecture sphere at 512 x 512 to
# PNG (a turntable), facet_batch against the OpenGL peer (apps/facet_batch/peer_batch.py, the
# peer of apps/facet_bench/peer_gl.py rendering and saving the same views one after another in
# one process), interleaved in the same run, median of REPEATS rounds; then the time to the first
# image of a fresh process, with an empty and with a filled Mesa shader cache.
# Writes build/bench/batch.jsonl and prints a table. Needs (installed here if missing): pip
# moderngl==5.13.0 numpy pillow; Debian libegl1 libgl1-mesa-dri.
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=${REPEATS:-5}
count=${COUNT:-200}
scripts/setup.sh >/dev/null
python3 -c "import moderngl, numpy, PIL" 2>/dev/null || pip install -q moderngl==5.13.0 numpy pillow
dpkg-query -W -f='${Status}' libegl1 2>/dev/null | grep -q "ok installed" ||
  { apt-get install -y -qq libegl1 libgl1-mesa-dri >/dev/null; }
# FACET_BATCH: another build's facet_batch to measure instead of this tree's (not rebuilt).
[[ -z ${FACET_BATCH:-} ]] && scripts/build.sh release >/dev/null

work=build/bench/batch
rm -rf "$work"
mkdir -p "$work"
out=build/bench/batch.jsonl
: >"$out"
tool=${FACET_BATCH:-build/release/apps/facet_batch/facet_batch}
cp scenes/lecture_sphere.json "$work/"  # job files name scenes relative to themselves
cat >"$work/jobs.json" <<JSON
{"jobs": [{"scene": "lecture_sphere.json", "size": [512, 512],
           "output": "{index:03}.png", "turntable": {"views": $count}}]}
JSON
# The same with PNG settings like the peer's (libpng's adaptive row filter), to show what the
# default "none" filter is worth.
sed 's/"turntable"/"png_filter": "adaptive", "turntable"/' "$work/jobs.json" >"$work/adaptive.json"
cat >"$work/one.json" <<JSON
{"jobs": [{"scene": "lecture_sphere.json", "size": [512, 512], "output": "one.png"}]}
JSON

now() { date +%s.%N; }
field() { sed -E "s/.*$1=([0-9.]+).*/\1/" <<<"$2"; }

for round in $(seq "$repeats"); do
  # Throughput: facet_batch, then the peer, alternating which goes first.
  for who in $( ((round % 2)) && echo "facet peer facet-adaptive" || echo "peer facet-adaptive facet"); do
    rm -rf "$work/$who"
    if [[ $who == facet* ]]; then
      jobs=$work/jobs.json
      [[ $who == facet-adaptive ]] && jobs=$work/adaptive.json
      line=$("$tool" "$jobs" -o "$work/$who" --shader-cache "$work/cache" \
        --progress none 2>&1 | tail -1)
      rate=$(sed -E 's/.*\(([0-9.]+) images\/s\).*/\1/' <<<"$line")
      size=$(stat -c %s "$work/$who/000.png")
    else
      line=$(python3 apps/facet_batch/peer_batch.py "$work/peer" --count "$count" --turntable)
      rate=$(field images_per_s "$line")
      size=$(stat -c %s "$work/peer/peer_0000.png")
    fi
    echo "{\"round\":$round,\"what\":\"$who\",\"images_per_s\":$rate,\"png_bytes\":$size}" >>"$out"
  done
  # Each side of facet_batch's pipeline alone: render + read-back only, encode + write only.
  for side in render encode; do
    line=$("$tool" "$work/jobs.json" -o "$work/measure" --shader-cache "$work/cache" \
      --progress none --measure "$side" 2>&1 | tail -1)
    rate=$(sed -E 's/.*\(([0-9.]+) images\/s\).*/\1/' <<<"$line")
    echo "{\"round\":$round,\"what\":\"facet-$side-only\",\"images_per_s\":$rate}" >>"$out"
  done
  # First image of a fresh process (wall time of a one-image run), cold then warm shader cache.
  for cache in cold warm; do
    [[ $cache == cold ]] && rm -rf "$work/first-cache"
    rm -rf "$work/first"
    t0=$(now)
    line=$("$tool" "$work/one.json" -o "$work/first" --shader-cache "$work/first-cache" \
      --progress none 2>&1 | tail -1)
    t1=$(now)
    inner=$(sed -E 's/.*first image after ([0-9.]+) s.*/\1/' <<<"$line")
    echo "{\"round\":$round,\"what\":\"facet-first-$cache\",\"process_s\":$(python3 -c "print(round($t1 - $t0, 4))"),\"after_main_s\":$inner}" >>"$out"
  done
  rm -rf "$work/first"
  t0=$(now)
  python3 apps/facet_batch/peer_batch.py "$work/first" --count 1 >/dev/null
  t1=$(now)
  echo "{\"round\":$round,\"what\":\"peer-first\",\"process_s\":$(python3 -c "print(round($t1 - $t0, 4))")}" >>"$out"
done

python3 - "$out" <<'PY'
import json, statistics, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
def med(what, key):
    v = [r[key] for r in rows if r['what'] == what]
    return statistics.median(v), min(v), max(v), len(v)
f, p = med('facet', 'images_per_s'), med('peer', 'images_per_s')
fa = med('facet-adaptive', 'images_per_s')
print(f"images/s (median of {f[3]}, min-max): facet_batch {f[0]:.1f} ({f[1]:.1f}-{f[2]:.1f}), "
      f"peer {p[0]:.1f} ({p[1]:.1f}-{p[2]:.1f}), ratio {f[0] / p[0]:.2f}; "
      f"facet_batch with png_filter adaptive {fa[0]:.1f} ({fa[1]:.1f}-{fa[2]:.1f}), ratio {fa[0] / p[0]:.2f}")
ratios = []
for r in sorted({r['round'] for r in rows}):
    a = [x['images_per_s'] for x in rows if x['round'] == r and x['what'] == 'facet']
    b = [x['images_per_s'] for x in rows if x['round'] == r and x['what'] == 'peer']
    ratios.append(a[0] / b[0])
print(f"per-round ratios: {', '.join(f'{x:.2f}' for x in ratios)} (median {statistics.median(ratios):.2f})")
r, e = med('facet-render-only', 'images_per_s'), med('facet-encode-only', 'images_per_s')
slower = min(r[0], e[0])
print(f"facet_batch sides alone, images/s: render + read-back {r[0]:.1f} ({r[1]:.1f}-{r[2]:.1f}), "
      f"encode + write {e[0]:.1f} ({e[1]:.1f}-{e[2]:.1f}); the batch runs at {f[0] / slower:.2f} of the slower")
print(f"PNG bytes of one image: facet_batch {med('facet', 'png_bytes')[0]:.0f}, "
      f"with png_filter adaptive {med('facet-adaptive', 'png_bytes')[0]:.0f}, peer {med('peer', 'png_bytes')[0]:.0f}")
for what in ('facet-first-cold', 'facet-first-warm', 'peer-first'):
    m = med(what, 'process_s')
    extra = ''
    if what.startswith('facet'):
        extra = f", of which after main() {med(what, 'after_main_s')[0]:.3f} s"
    print(f"{what}: whole one-image process {m[0]:.3f} s (min {m[1]:.3f}, max {m[2]:.3f}){extra}")
PY

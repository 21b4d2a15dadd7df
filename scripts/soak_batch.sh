#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Soak test of facet_batch: one run of a job file that expands to 20,000 small PNGs (four scenes:
# the embedded default and three of scenes/; flat, Gouraud, Phong, and each object's own method
# with 4x multisampling; 1,250 turntable views each, in ROUNDS rounds of 10 views of every scene
# and method, so that every pipeline and image size is met in the first round and any later
# growth is the run's own; ORDER=blocked renders each scene's 5,000 images one after another) with validation on, its resident memory
# (VmRSS) sampled every INTERVAL seconds. Passes when the run exits 0 (validation on: no
# message), every image is there and decodes (tests/batch/pngcheck.py, which shares no code with
# the writer), and its RSS after the first WARMUP seconds (default 60) stays within 5% (max / min).
# Usage: scripts/soak_batch.sh [BUILD_DIR] [OUT_DIR]
#   defaults: build/rel, a new temporary folder (kept; printed; the images take about 100 MB).
#   SIZE (64), VIEWS (1250: 16 x VIEWS images; a multiple of 10), ORDER (rounds), INTERVAL (5) and WARMUP (60) come from the
#   environment.
# Writes OUT_DIR/jobs/jobs.json, OUT_DIR/images/, OUT_DIR/rss.csv (seconds, kB), OUT_DIR/stderr.txt.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/rel}
out=${2:-$(mktemp -d "${TMPDIR:-/tmp}/facet-soak-batch.XXXXXX")}
size=${SIZE:-64}
views=${VIEWS:-1250}
order=${ORDER:-rounds}
interval=${INTERVAL:-5}
warmup=${WARMUP:-60}
batch=$build/apps/facet_batch/facet_batch
[ -x "$batch" ] || { echo "soak_batch: $batch not built (ninja -C $build facet_batch)" >&2; exit 2; }
mkdir -p "$out/jobs" "$out/images"
cp scenes/minimal.json scenes/lecture_sphere.json scenes/spot_translucent.json "$out/jobs/"
python3 - "$size" "$views" "$order" >"$out/jobs/jobs.json" <<'EOF'
import json, sys
size, views, order = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
scenes = ["@default", "minimal.json", "lecture_sphere.json", "spot_translucent.json"]
rounds, per = (views // 10, 10) if order == "rounds" else (1, views)
jobs = []
for r in range(rounds):
    turn = {"views": per, "degrees": 360 * per / views, "start": 360 * r * per / views}
    for scene in scenes:
        jobs.append({"scene": scene, "output": "{scene}/{method}_{index:05}.png",
                     "turntable": turn, "sweep": {"method": ["flat", "gouraud", "phong"]}})
        jobs.append({"scene": scene, "output": "{scene}/own_x{samples}_{index:05}.png",
                     "turntable": turn, "samples": 4})
print(json.dumps({"defaults": {"size": [size, size], "png_level": 6}, "jobs": jobs}, indent=1))
EOF
expected=$((16 * views))

pidfile=$out/batch.pid
start=$(date +%s.%N)
bash -c 'echo $$ >"$1"; shift; exec "$@"' _ "$pidfile" nice -n 19 "$batch" "$out/jobs/jobs.json" \
  -o "$out/images" --overwrite --validation --progress lines --progress-interval 30 \
  2>"$out/stderr.txt" &
runner=$!
for _ in $(seq 1 200); do [ -s "$pidfile" ] && break; sleep 0.05; done
pid=$(cat "$pidfile")
# Each sample: wall seconds, VmRSS, and the process's CPU seconds so far (user + system), which
# give the time per image on a machine shared with other work.
tick=$(getconf CLK_TCK)
echo "seconds,rss_kb,cpu_s" >"$out/rss.csv"
while kill -0 "$pid" 2>/dev/null; do
  rss=$(awk '/^VmRSS:/ {print $2}' "/proc/$pid/status" 2>/dev/null) || true
  cpu=$(awk -v hz="$tick" '{sub(/.*\) /, ""); printf "%.2f", ($12 + $13) / hz}' \
    "/proc/$pid/stat" 2>/dev/null) || true
  [ -n "$rss" ] && [ -n "$cpu" ] &&
    echo "$(echo "$(date +%s.%N) - $start" | bc | xargs printf '%.1f'),$rss,$cpu" >>"$out/rss.csv"
  sleep "$interval"
done
status=0
wait "$runner" || status=$?
elapsed=$(echo "$(date +%s.%N) - $start" | bc)
messages=$(grep -cE "^facet(_batch)?: validation|validation message" "$out/stderr.txt" || true)
tail -n 3 "$out/stderr.txt"

python3 - "$out" "$warmup" "$status" "$messages" "$elapsed" "$expected" <<'EOF'
import csv, pathlib, sys
sys.path.insert(0, "tests/batch")
import pngcheck
out, warmup, status, messages, elapsed, expected = sys.argv[1:]
out, elapsed, expected = pathlib.Path(out), float(elapsed), int(expected)
images = sorted((out / "images").rglob("*.png"))
bad = []
for path in images:
    try:
        pngcheck.decode(path)
    except Exception as e:  # any failure to decode counts
        bad.append(f"{path}: {e}")
print(f"soak_batch: {len(images)} of {expected} images, {len(bad)} not decodable"
      + "".join("\n  " + b for b in bad[:5]))
print(f"soak_batch: {elapsed:.0f} s, {expected / elapsed:.1f} images/s, "
      f"{1000 * elapsed / expected:.2f} ms per image (wall, with start-up), exit status {status}, "
      f"validation lines {messages}")
table = list(csv.DictReader(open(out / "rss.csv")))
rows = [(float(r["seconds"]), int(r["rss_kb"])) for r in table]
cpu = float(table[-1]["cpu_s"]) if table else 0.0
print(f"soak_batch: CPU time {cpu:.0f} s (user + system, all threads, up to the last sample): "
      f"{1000 * cpu / expected:.2f} ms per image")
after = [kb for t, kb in rows if t >= float(warmup)]
if not after:
    sys.exit("soak_batch: no sample after the warm-up")
lo, hi = min(after), max(after)
print(f"soak_batch: {len(rows)} samples; RSS after the {warmup} s warm-up: first "
      f"{after[0] / 1024:.1f} MiB, min {lo / 1024:.1f}, max {hi / 1024:.1f}, last "
      f"{after[-1] / 1024:.1f} MiB; max/min {hi / lo:.4f}; peak {max(k for _, k in rows) / 1024:.1f} MiB")
ok = (status == "0" and messages == "0" and not bad and len(images) == expected
      and hi <= 1.05 * lo)
print("soak_batch:", "PASS" if ok else "FAIL", f"(files in {out})")
sys.exit(0 if ok else 1)
EOF

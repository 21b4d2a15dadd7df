#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Soak test of the window: facet_view under Xvfb (tests/window/xvfb.sh) with validation on, fed
# SECONDS (default 600) of random scripted input (docs/VIEWER.md, "Scripted runs"): methods,
# tessellation, switches, lights and objects selected, moved and re-attached, drags, pans, wheel,
# resizes, minimise / restore, a screenshot now and then. Its resident memory (VmRSS) is sampled
# every INTERVAL seconds. The script begins by visiting every window size and tessellation level
# the rest may use and every pipeline it may need (each method with culling, two-sided lighting
# and translucency on and off), then a screenshot and a minimise, so that after WARMUP seconds
# (default 60) later frames need no memory the warm-up did not. The random part is CYCLE blocks
# (default 80, about a minute; 0: never repeated) played again and again from a reset (`r`, the
# first size), so that every state the run reaches is reached in its first minutes and growth
# after them is the viewer's own, not a new pipeline or buffer size met for the first time.
# Passes when the viewer exits 0 (validation on: no message), printed no validation message, and
# its RSS after the warm-up stays within 5% (max / min).
# Usage: scripts/soak_view.sh [SECONDS] [BUILD_DIR] [OUT_DIR]
#   defaults: 600, build/rel, a new temporary folder (kept; printed). SCENE (a scene file;
#   default: the embedded default scene, three objects and two lights), INTERVAL (5), WARMUP (60),
#   CYCLE (80) and SEED (1) come from the environment.
# Writes OUT_DIR/script.txt, OUT_DIR/rss.csv (seconds, kB), OUT_DIR/stderr.txt and a summary.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
build=${2:-build/rel}
out=${3:-$(mktemp -d "${TMPDIR:-/tmp}/facet-soak-view.XXXXXX")}
scene=${SCENE:-}
interval=${INTERVAL:-5}
warmup=${WARMUP:-60}
seed=${SEED:-1}
cycle=${CYCLE:-80}
view=$build/apps/facet_view/facet_view
[ -x "$view" ] || { echo "soak_view: $view not built (ninja -C $build facet_view)" >&2; exit 2; }
mkdir -p "$out/shots"

# The script: the warm-up, then BLOCKS blocks of random events, each ending in a few frames' wait.
generate() { # BLOCKS FILE
  python3 - "$1" "$seed" "$cycle" >"$2" <<'EOF'
import random, sys
blocks, seed, cycle = int(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])
rng = random.Random(seed)
sizes = [(320, 240), (480, 320), (256, 256), (400, 200), (640, 480), (200, 300)]
keys = ["f", "g", "p", "0", "m", "a", "tab", "l", "b", "t", "x", "]", "[", "left", "right",
        "up", "down", "pageup", "pagedown"]
tess, top = 0, 2  # the tessellation level: -4 .. top
print("# warm-up: every size, every tessellation level, every pipeline")
for w, h in sizes:
    print(f"resize {w} {h}\nwait 2")
print("resize 640 480\nwait 2")
for _ in range(top):
    print("key =\nwait 2")
for _ in range(top + 4):
    print("key -\nwait 2")
for _ in range(4):
    print("key =\nwait 1")
tess = 0
for method in ("f", "g", "p", "0"):
    print(f"key {method}")
    for switches in range(8):
        for bit, key in enumerate("btx"):
            if (switches ^ (switches - 1 if switches else 0)) >> bit & 1 and switches:
                print(f"key {key}")
        print("wait 2")
    print("key b\nkey t\nkey x\nwait 1")  # from (on, on, on) back to the scene's
print("screenshot warmup\nminimise\nwait 5\nrestore\nwait 2")
shot = 0
state = rng.getstate()
for block in range(blocks):
    if cycle and block % cycle == 0:
        print(f"# cycle {block // cycle}: from the same state, the same input")
        print("key r\nresize 640 480\nwait 1")
        rng.setstate(state)
        tess, shot = 0, 0
    print(f"# block {block}")
    for _ in range(rng.randint(1, 6)):
        r = rng.random()
        if r < 0.45:
            print("key", rng.choice(keys))
        elif r < 0.55:
            step = rng.choice(["=", "-"])
            if step == "=" and tess < top:
                tess += 1
                print("key =")
            elif step == "-" and tess > -4:
                tess -= 1
                print("key -")
        elif r < 0.67:
            print("drag", rng.randint(-80, 80), rng.randint(-80, 80))
        elif r < 0.75:
            print("pan", rng.randint(-40, 40), rng.randint(-40, 40))
        elif r < 0.82:
            print("scroll", rng.choice([-2, -1, -0.5, 0.5, 1, 2]))
        elif r < 0.88:
            print("resize %d %d" % rng.choice(sizes))
        elif r < 0.93:
            print(f"minimise\nwait {rng.randint(5, 40)}\nrestore")
        elif r < 0.935:
            print("key r")
            tess = 0
        elif r < 0.94:
            shot += 1
            print(f"screenshot soak{shot % 4}")
    print("wait", rng.randint(1, 4))
EOF
}

# Runs the viewer on SCRIPT under Xvfb, sampling its RSS into RSS_CSV; returns its status.
run_view() { # SCRIPT RSS_CSV STDERR
  local script=$1 csv=$2 err=$3 pidfile=$out/view.pid
  rm -f "$pidfile"
  tests/window/xvfb.sh bash -c 'echo $$ >"$1"; shift; exec "$@"' _ "$pidfile" \
    nice -n 19 "$view" ${scene:+"$scene"} --validation --size 640x480 --output-dir "$out/shots" \
    --script "$script" >>"$out/stdout.txt" 2>"$err" &
  local runner=$!
  for _ in $(seq 1 200); do [ -s "$pidfile" ] && break; sleep 0.05; done
  local pid start now
  pid=$(cat "$pidfile")
  start=$(date +%s.%N)
  echo "seconds,rss_kb" >"$csv"
  while kill -0 "$pid" 2>/dev/null; do
    now=$(date +%s.%N)
    awk -v t="$(echo "$now - $start" | bc)" '/^VmRSS:/ {printf "%.1f,%d\n", t, $2}' \
      "/proc/$pid/status" >>"$csv" 2>/dev/null || true
    sleep "$interval"
  done
  wait "$runner"
}

# Calibration: the warm-up alone and with 60 blocks, timed, to find how many blocks fill SECONDS
# on this machine now.
calibrate() { # BLOCKS: prints the seconds the run took
  generate "$1" "$out/calibrate-$1.txt"
  local t0 t1
  t0=$(date +%s.%N)
  run_view "$out/calibrate-$1.txt" "$out/calibrate-$1.csv" "$out/calibrate-$1-stderr.txt" || {
    echo "soak_view: the calibration run failed:" >&2
    tail -n 20 "$out/calibrate-$1-stderr.txt" >&2
    exit 1
  }
  t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc
}
c0=$(calibrate 0)
c60=$(calibrate 60)
blocks=$(echo "b = 60 * ($seconds - $c0) / ($c60 - $c0); if (b < 60) b = 60; scale=0; b / 1" | bc -l)
echo "soak_view: calibration: warm-up $c0 s, with 60 blocks $c60 s; $blocks blocks for ${seconds} s"

generate "$blocks" "$out/script.txt"
t0=$(date +%s.%N)
status=0
run_view "$out/script.txt" "$out/rss.csv" "$out/stderr.txt" || status=$?
t1=$(date +%s.%N)
elapsed=$(echo "$t1 - $t0" | bc)
grep -E "frames presented|swapchains" "$out/stderr.txt" || true
messages=$(grep -cE "^facet(_view)?: validation|validation message" "$out/stderr.txt" || true)
python3 - "$out/rss.csv" "$warmup" "$status" "$messages" "$elapsed" "$out" <<'EOF'
import csv, sys
path, warmup, status, messages, elapsed, out = sys.argv[1:]
rows = [(float(r["seconds"]), int(r["rss_kb"])) for r in csv.DictReader(open(path))]
after = [kb for t, kb in rows if t >= float(warmup)]
print(f"soak_view: {float(elapsed):.0f} s, exit status {status}, validation lines {messages}, "
      f"{len(rows)} samples ({len(after)} after the {warmup} s warm-up)")
if not after:
    sys.exit("soak_view: no sample after the warm-up")
lo, hi, last = min(after), max(after), after[-1]
first = after[0]
print(f"soak_view: RSS after warm-up: first {first / 1024:.1f} MiB, min {lo / 1024:.1f}, "
      f"max {hi / 1024:.1f}, last {last / 1024:.1f} MiB; max/min {hi / lo:.4f}")
print(f"soak_view: peak during warm-up {max(kb for _, kb in rows) / 1024:.1f} MiB; files in {out}")
ok = status == "0" and messages == "0" and hi <= 1.05 * lo
print("soak_view:", "PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
EOF

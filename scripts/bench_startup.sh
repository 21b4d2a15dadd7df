#!/usr/bin/env bash
# Time to the first image of a fresh process: facet_batch rendering one 512 x 512 image of the
# lecture sphere to PNG and exiting, with an empty (cold) and a filled (warm) Mesa shader cache,
# against the OpenGL peer doing the same (apps/facet_batch/peer_batch.py --count 1). Rounds are
# interleaved; the table gives medians of REPEATS rounds (min-max). BEFORE=path/to/facet_batch
# adds an older build (for example one built from an earlier commit) to the same rounds.
# Writes build/bench/startup.jsonl. Needs (installed here if missing): pip moderngl==5.13.0
# numpy pillow; Debian libegl1 libgl1-mesa-dri.
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=${REPEATS:-15}
scripts/setup.sh >/dev/null
python3 -c "import moderngl, numpy, PIL" 2>/dev/null || pip install -q moderngl==5.13.0 numpy pillow
dpkg-query -W -f='${Status}' libegl1 2>/dev/null | grep -q "ok installed" ||
  { apt-get install -y -qq libegl1 libgl1-mesa-dri >/dev/null; }
scripts/build.sh release >/dev/null
work=build/bench/startup
rm -rf "$work"
mkdir -p "$work"
cat >"$work/one.json" <<JSON
{"jobs": [{"scene": "$(pwd)/scenes/lecture_sphere.json", "size": [512, 512], "output": "one.png"}]}
JSON
python3 - "$work" "$repeats" "${BEFORE:-}" <<'PY'
import json, os, re, shutil, statistics, subprocess, sys, time
work, repeats, before = sys.argv[1], int(sys.argv[2]), sys.argv[3]
tools = {'facet_batch': 'build/release/apps/facet_batch/facet_batch'}
if before:
    tools['before'] = before
rows = []
def run(what, cmd, out_dir, cache=None):
    shutil.rmtree(out_dir, ignore_errors=True)
    t0 = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True)
    t = time.perf_counter() - t0
    if p.returncode != 0 or not os.listdir(out_dir):
        sys.exit(f"{what} failed ({p.returncode}): {p.stderr}{p.stdout}")
    m = re.search(r'first image after ([0-9.]+) s', p.stderr)
    row = {'what': what, 'process_s': round(t, 4)}
    if m:
        row['after_main_s'] = float(m.group(1))
    rows.append(row)
for round_ in range(repeats):
    order = list(tools) + ['peer']
    if round_ % 2:
        order.reverse()
    for who in order:
        if who == 'peer':
            run('peer', ['python3', 'apps/facet_batch/peer_batch.py', f'{work}/out', '--count', '1'],
                f'{work}/out')
            continue
        for cache in ('cold', 'warm'):
            folder = f'{work}/cache-{who}'
            if cache == 'cold':
                shutil.rmtree(folder, ignore_errors=True)
            run(f'{who}-{cache}', [tools[who], f'{work}/one.json', '-o', f'{work}/out',
                                   '--shader-cache', folder, '--progress', 'none'], f'{work}/out')
with open('build/bench/startup.jsonl', 'w') as f:
    for r in rows:
        f.write(json.dumps(r) + '\n')
def med(what, key):
    v = [r[key] for r in rows if r['what'] == what and key in r]
    return statistics.median(v), min(v), max(v)
peer = med('peer', 'process_s')
print(f"medians of {repeats} rounds (min-max), seconds; ratio = whole process / peer's")
print("| what | whole process | after main() | ratio to peer |")
print("| --- | --- | --- | --- |")
for who in tools:
    for cache in ('cold', 'warm'):
        p, a = med(f'{who}-{cache}', 'process_s'), med(f'{who}-{cache}', 'after_main_s')
        print(f"| {who}, {cache} shader cache | {p[0]:.3f} ({p[1]:.3f}-{p[2]:.3f}) | "
              f"{a[0]:.3f} ({a[1]:.3f}-{a[2]:.3f}) | {p[0] / peer[0]:.2f} |")
print(f"| peer | {peer[0]:.3f} ({peer[1]:.3f}-{peer[2]:.3f}) | | 1.00 |")
PY

#!/usr/bin/env bash
# Load time against input size for the scene loader, the batch job reader and the glTF loader
# (docs/LIMITS.md, "Time"): generated files of growing size, each read by `facet_batch --list`
# (no device is created, nothing is rendered; a glTF is loaded through a scene file's "models"),
# the median wall time of REPEATS runs printed per size. A loader that is linear in its input
# shows a time per element that stays flat down each column.
#
#   scripts/bench_loaders.sh [FACET_BATCH]      (default: build/hardening, else build/release)
#   SIZES="1000 10000 100000" REPEATS=3 BEFORE=/other/facet_batch scripts/bench_loaders.sh
#   SIZES= GLTF_SIZES="10000 100000 400000" scripts/bench_loaders.sh     (the glTF table only)
#
# SIZES are for the scene and job files, GLTF_SIZES (default 10000 100000 400000) for the glTF
# files: N empty materials, a chain of N nodes (node i has child i + 1) and N instanced
# primitives (N / 4 nodes of one mesh of 4 primitives); an empty list skips that table.
#
# BEFORE= times another build on the same files in the same rounds (runs past TIMEOUT seconds,
# default 60, are printed as "> 60 s").
set -euo pipefail
cd "$(dirname "$0")/.."
tool=${1:-}
if [[ -z "$tool" ]]; then
  for candidate in build/hardening build/release; do
    if [[ -x "$candidate/apps/facet_batch/facet_batch" ]]; then
      tool=$candidate/apps/facet_batch/facet_batch
      break
    fi
  done
fi
[[ -x "$tool" ]] || { echo "no facet_batch found; build first" >&2; exit 1; }
sizes=${SIZES-"10000 100000 1000000"}
gltf_sizes=${GLTF_SIZES-"10000 100000 400000"}
repeats=${REPEATS:-3}
timeout_s=${TIMEOUT:-60}
work=$(mktemp -d "${TMPDIR:-/tmp}/facet-bench-loaders.XXXXXX")
trap 'rm -rf "$work"' EXIT

python3 - "$work" "$sizes" "$gltf_sizes" <<'PY'
import base64, json, os, struct, sys
work = sys.argv[1]
sizes, gltf_sizes = [[int(n) for n in arg.split()] for arg in sys.argv[2:4]]
for n in sizes:
    folder = os.path.join(work, str(n))
    os.makedirs(folder)
    # A scene of n objects (cubes; one shared mesh), and one job that names it.
    with open(os.path.join(folder, 'objects.json'), 'w') as f:
        json.dump({'objects': [{'shape': 'cube', 'translate': [i % 100, i // 100 % 100, i // 10000]}
                               for i in range(n)]}, f)
    with open(os.path.join(folder, 'scene-jobs.json'), 'w') as f:
        json.dump({'jobs': [{'scene': 'objects.json', 'output': 'a.png'}]}, f)
    # n jobs, as a JSON array and as JSON Lines.
    job = '{"scene": "@default", "size": 8, "output": "o/%d.png"}'
    with open(os.path.join(folder, 'jobs.json'), 'w') as f:
        f.write('{"jobs": [' + ','.join(job % i for i in range(n)) + ']}')
    with open(os.path.join(folder, 'jobs.jsonl'), 'w') as f:
        f.write(''.join(job % i + '\n' for i in range(n)))
    # A scene of n lights: refused by its count (at most 16) after the parse.
    with open(os.path.join(folder, 'lights.json'), 'w') as f:
        json.dump({'lights': [{'type': 'point', 'position': [i, 0, 0]} for i in range(n)]}, f)
    with open(os.path.join(folder, 'light-jobs.json'), 'w') as f:
        json.dump({'jobs': [{'scene': 'lights.json', 'output': 'a.png'}]}, f)

# glTF files: one triangle (an embedded buffer) and what grows with n.
triangle = base64.b64encode(struct.pack('<9f', 0, 0, 0, 1, 0, 0, 0, 1, 0)).decode()
def gltf(name, folder, nodes, roots, primitives=1, materials=None):
    document = {
        'asset': {'version': '2.0'}, 'scenes': [{'nodes': roots}], 'nodes': nodes,
        'meshes': [{'primitives': [{'attributes': {'POSITION': 0}}] * primitives}],
        'accessors': [{'bufferView': 0, 'componentType': 5126, 'count': 3, 'type': 'VEC3'}],
        'bufferViews': [{'buffer': 0, 'byteLength': 36}],
        'buffers': [{'byteLength': 36,
                     'uri': 'data:application/octet-stream;base64,' + triangle}]}
    if materials is not None:
        document['materials'] = materials
    with open(os.path.join(folder, name + '.gltf'), 'w') as f:
        json.dump(document, f, separators=(',', ':'))
    with open(os.path.join(folder, name + '-scene.json'), 'w') as f:
        json.dump({'models': [{'name': 'm', 'file': name + '.gltf'}]}, f)
    with open(os.path.join(folder, name + '-jobs.json'), 'w') as f:
        json.dump({'jobs': [{'scene': name + '-scene.json', 'output': 'a.png'}]}, f)
for n in gltf_sizes:
    folder = os.path.join(work, 'gltf-' + str(n))
    os.makedirs(folder)
    gltf('materials', folder, [{'mesh': 0}], [0], materials=[{}] * n)
    gltf('chain', folder, [{'children': [i + 1]} for i in range(n - 1)] + [{'mesh': 0}], [0])
    gltf('instanced', folder, [{'mesh': 0}] * (n // 4), list(range(n // 4)), primitives=4)
PY

# Median wall seconds of `facet_batch FILE --list` over REPEATS runs (or "> T s").
time_it() {
  local program=$1 file=$2 times=() start end rc
  for ((r = 0; r < repeats; r++)); do
    start=$(date +%s.%N)
    rc=0
    # Exit 2 is expected for the light scene; a timeout (124) is not.
    timeout "$timeout_s" "$program" "$file" --list -o "$work/out" >/dev/null 2>&1 || rc=$?
    if [[ $rc -eq 124 ]]; then echo "> $timeout_s s"; return; fi
    end=$(date +%s.%N)
    times+=("$(echo "$end - $start" | bc)")
  done
  printf '%s\n' "${times[@]}" | sort -g | awk '{a[NR] = $1} END {printf "%.3f s\n", a[int((NR + 1) / 2)]}'
}

programs=("$tool")
[[ -n "${BEFORE:-}" ]] && programs+=("$BEFORE")
for program in "${programs[@]}"; do
  [[ -n "$sizes" ]] || continue
  echo "## $program"
  echo
  echo "| elements | scene, objects | scene, lights (refused) | jobs, JSON array | jobs, JSON Lines |"
  echo "| ---: | ---: | ---: | ---: | ---: |"
  for n in $sizes; do
    d=$work/$n
    echo "| $n | $(time_it "$program" "$d/scene-jobs.json") | $(time_it "$program" "$d/light-jobs.json") |" \
         "$(time_it "$program" "$d/jobs.json") | $(time_it "$program" "$d/jobs.jsonl") |"
  done
  echo
done
for program in "${programs[@]}"; do
  [[ -n "$gltf_sizes" ]] || continue
  echo "## $program, glTF"
  echo
  echo "| elements | glTF, N materials | glTF, N nodes in a chain | glTF, N instanced primitives |"
  echo "| ---: | ---: | ---: | ---: |"
  for n in $gltf_sizes; do
    d=$work/gltf-$n
    echo "| $n | $(time_it "$program" "$d/materials-jobs.json") |" \
         "$(time_it "$program" "$d/chain-jobs.json") | $(time_it "$program" "$d/instanced-jobs.json") |"
  done
  echo
done

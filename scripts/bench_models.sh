#!/usr/bin/env bash
# Real models through the batch: a 20-view turntable at 512 x 512 of DamagedHelmet and of
# MetalRoughSpheresNoTextures (Khronos glTF sample models; not shipped with Facet, so MODELS
# names the folder that holds them), ms per image, median of REPEATS rounds. With BEFORE set to
# another build's facet_batch, that binary runs too, interleaved with this one in every round.
# Writes build/bench/models.jsonl and prints a table.
#   MODELS=/path/to/sample-models [BEFORE=/other/build/apps/facet_batch/facet_batch] scripts/bench_models.sh
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=${REPEATS:-5}
models=${MODELS:?set MODELS to the folder of the glTF sample models}
scripts/build.sh release >/dev/null
work=build/bench/models
mkdir -p "$work"
cp "$models/DamagedHelmet/DamagedHelmet.glb" "$models/MetalRoughSpheresNoTextures/MetalRoughSpheresNoTextures.glb" "$work/"
light='{"type": "point", "attach": "camera", "position": [0, 0, 0], "ambient": [0.1, 0.1, 0.1]}'
cat >"$work/helmet.json" <<JSON
{"camera": {"position": [0, 0, 3.2], "target": [0, 0, 0]}, "lights": [$light],
 "models": [{"file": "DamagedHelmet.glb"}]}
JSON
cat >"$work/spheres.json" <<JSON
{"camera": {"position": [0, 0, 11], "target": [0, 0, 0]}, "lights": [$light],
 "models": [{"file": "MetalRoughSpheresNoTextures.glb", "scale": 1000, "translate": [-1.5, -2, 0]}]}
JSON
for name in helmet spheres; do
  cat >"$work/$name-jobs.json" <<JSON
{"jobs": [{"scene": "$name.json", "size": [512, 512], "output": "$name-{index:02}.png",
           "turntable": {"views": 20}}]}
JSON
done
out=build/bench/models.jsonl
: >"$out"
builds=("after=build/release/apps/facet_batch/facet_batch")
[[ -n ${BEFORE:-} ]] && builds+=("before=$BEFORE")
for round in $(seq "$repeats"); do
  for name in helmet spheres; do
    for entry in "${builds[@]}"; do
      label=${entry%%=*}
      tool=${entry#*=}
      rm -rf "$work/out-$label"
      line=$("$tool" "$work/$name-jobs.json" -o "$work/out-$label" --shader-cache "$work/cache-$label" \
        --progress none 2>&1 | tail -1)
      rate=$(sed -E "s/.*\(([0-9.]+) images\/s\).*/\1/" <<<"$line")
      seconds=$(python3 -c "print(20 / $rate)")
      echo "{\"round\":$round,\"model\":\"$name\",\"build\":\"$label\",\"seconds\":$seconds,\"images\":20}" >>"$out"
    done
  done
done
python3 - "$out" <<'PY'
import json, statistics, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
print("| model | build | ms per image (median) | rounds |")
print("|---|---|---|---|")
for model in ("helmet", "spheres"):
    for build in ("before", "after"):
        v = [1000 * r["seconds"] / r["images"] for r in rows if r["model"] == model and r["build"] == build]
        if v:
            print(f"| {model} | {build} | {statistics.median(v):.1f} | {len(v)} |")
PY

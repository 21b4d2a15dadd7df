#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the libFuzzer targets with clang (libFuzzer + AddressSanitizer) and fuzzes them, each
# from its seed corpus tests/fuzz/corpus/TARGET:
#   loader        scene files and glTF (.gltf text, .glb bytes), one input given to both loaders
#   scene_models  scene files that place glTF models, the files written to a scratch folder
#   job_file      facet_batch's job files (JSON and JSON Lines), parsed and expanded, no device
# Usage:
#   scripts/fuzz.sh [TARGET|all] [SECONDS] [BUILD_DIR]   fuzz TARGET for SECONDS (default 60);
#                                                        `all` (default) shares them out evenly
#   scripts/fuzz.sh SECONDS [BUILD_DIR]                  the same as `all SECONDS BUILD_DIR`
#   scripts/fuzz.sh merge [BUILD_DIR]                    add to each committed corpus the inputs
#                                                        under $FUZZ_KEEP/TARGET that cover new
#                                                        edges (-merge=1 -use_counters=0: the
#                                                        smallest input for each edge)
#   scripts/fuzz.sh coverage [BUILD_DIR]                 line coverage of the loaders on the
#                                                        committed corpora (llvm-cov report)
# Default build dir: build/fuzz (coverage: BUILD_DIR-cov). New inputs go to a temporary folder
# (printed), or to $FUZZ_KEEP/TARGET when FUZZ_KEEP is set, so the committed corpus stays as it
# is; a crash leaves its input in BUILD_DIR/findings/ and fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."
targets=(loader scene_models job_file)
mode=all
case "${1:-}" in
  loader | scene_models | job_file | all | merge | coverage) mode=$1 && shift ;;
esac
if [ "$mode" = merge ] || [ "$mode" = coverage ]; then
  build=${1:-build/fuzz}
else
  seconds=${1:-60}
  build=${2:-build/fuzz}
fi

configure() { # BUILD_DIR [CMAKE_ARGS...]
  local dir=$1
  shift
  cmake -S . -B "$dir" -G Ninja -DFACET_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null
  # shellcheck disable=SC2046
  cmake --build "$dir" --target $(printf 'facet_%s_fuzzer ' "${targets[@]}")
}
binary() { echo "$1/tests/fuzz/facet_$2_fuzzer"; }
flags=(-timeout=10 -rss_limit_mb=2048 -max_len=65536)

if [ "$mode" = coverage ]; then
  cov=${build}-cov
  configure "$cov" -DFACET_FUZZ_COVERAGE=ON
  profiles=()
  for target in "${targets[@]}"; do
    LLVM_PROFILE_FILE="$cov/$target.profraw" ASAN_OPTIONS=detect_leaks=0 \
      "$(binary "$cov" "$target")" -runs=0 "${flags[@]}" "tests/fuzz/corpus/$target" \
      >"$cov/$target.log" 2>&1
    profiles+=("$cov/$target.profraw")
  done
  llvm-profdata merge -o "$cov/all.profdata" "${profiles[@]}"
  objects=("$(binary "$cov" loader)")
  for target in "${targets[@]:1}"; do objects+=(-object "$(binary "$cov" "$target")"); done
  llvm-cov report "${objects[@]}" -instr-profile="$cov/all.profdata" engine/src \
    apps/facet_batch/batch
  exit 0
fi

configure "$build"
mkdir -p "$build/findings"

if [ "$mode" = merge ]; then
  : "${FUZZ_KEEP:?merge adds the inputs under \$FUZZ_KEEP/TARGET}"
  for target in "${targets[@]}"; do
    [ -d "$FUZZ_KEEP/$target" ] || continue
    before=$(ls "tests/fuzz/corpus/$target" | wc -l)
    ASAN_OPTIONS=detect_leaks=0 "$(binary "$build" "$target")" -merge=1 -use_counters=0 "${flags[@]}" \
      "tests/fuzz/corpus/$target" "$FUZZ_KEEP/$target" 2>&1 | grep -E "MERGE-OUTER: [0-9]+ new" || true
    echo "fuzz: $target: $before -> $(ls "tests/fuzz/corpus/$target" | wc -l) inputs," \
      "$(du -sk "tests/fuzz/corpus/$target" | cut -f1) KiB"
  done
  exit 0
fi

run=("$mode")
[ "$mode" = all ] && run=("${targets[@]}")
each=$((seconds / ${#run[@]}))
[ "$each" -ge 1 ] || each=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for target in "${run[@]}"; do
  out=${FUZZ_KEEP:+$FUZZ_KEEP/$target}
  out=${out:-$work/$target}
  mkdir -p "$out"
  echo "fuzz: $target for ${each} s, new inputs in $out"
  ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1} \
    "$(binary "$build" "$target")" -max_total_time="$each" "${flags[@]}" -print_final_stats=1 \
    -artifact_prefix="$build/findings/$target-" "$out" "tests/fuzz/corpus/$target"
done

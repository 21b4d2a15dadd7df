#!/usr/bin/env bash
# Builds the loaders' libFuzzer target with clang (libFuzzer + AddressSanitizer) and fuzzes the
# scene-file and glTF loaders for SECONDS (default 60), starting from tests/fuzz/corpus.
# Usage: scripts/fuzz.sh [SECONDS] [BUILD_DIR]   (default build dir: build/fuzz)
# New inputs go to a temporary folder (printed), so the committed corpus stays as it is; a crash
# leaves its input in BUILD_DIR/findings/ and fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
build=${2:-build/fuzz}
cmake -S . -B "$build" -G Ninja -DFACET_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build" --target facet_loader_fuzzer
mkdir -p "$build/findings"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "fuzz: ${seconds} s, new inputs in $work"
ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1} \
  "$build/tests/fuzz/facet_loader_fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -max_len=65536 -print_final_stats=1 -artifact_prefix="$build/findings/" \
  "$work" tests/fuzz/corpus

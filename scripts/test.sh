#!/usr/bin/env bash
# Quick start 2: set up, build, and run every test: the release build, then the same suite
# under AddressSanitizer + UndefinedBehaviorSanitizer. Validation is on in every Vulkan test.
# FACET_SKIP_SANITIZERS=1 runs the release suite only (for a quick local loop).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
jobs=$(nproc)

scripts/build.sh release
ctest --preset release -j "$jobs"

if [[ "${FACET_SKIP_SANITIZERS:-0}" != 1 ]]; then
  scripts/build.sh asan
  ctest --preset asan -j "$jobs"
fi
echo "test: all suites passed"

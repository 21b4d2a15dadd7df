#!/usr/bin/env bash
# Quick start 1: set up, build, and render the embedded default scene headless.
# Prints the path of the image. Extra arguments go to `facet` (see build/release/apps/facet/facet --help).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh >&2
scripts/build.sh release >&2
mkdir -p out
build/release/apps/facet/facet -o out/facet-default.png "$@"

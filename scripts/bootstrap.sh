#!/usr/bin/env bash
# Quick start, step 1: install the packages, build everything into build/ and
# run the main job on a bundled example (the 1990 listed case).
# Extra CMake options may be passed through VLMFIG_CMAKE_ARGS.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
# shellcheck disable=SC2086
cmake -S . -B build -G Ninja ${VLMFIG_CMAKE_ARGS:-}
cmake --build build --parallel
echo "== vlmfig run examples/listed_1990.toml --format table"
build/bin/vlmfig run examples/listed_1990.toml --format table

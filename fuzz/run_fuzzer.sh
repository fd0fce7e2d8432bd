#!/usr/bin/env bash
# Builds the libFuzzer targets with clang and runs the case-reader fuzzer for
# a bounded time on a seed corpus of the examples. Any crash is saved under
# fuzz/crashes/ and fails the run; each such input becomes a regression case
# in fuzz/regressions/ (replayed by the unit tests).
# Usage: fuzz/run_fuzzer.sh [SECONDS=60]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DVLMFIG_FUZZ=ON -DVLMFIG_BUILD_TESTS=OFF -DVLMFIG_OPENMP=OFF > build-fuzz.log
cmake --build build-fuzz --target case_reader_fuzzer >> build-fuzz.log
corpus=build-fuzz/corpus
mkdir -p "$corpus" fuzz/crashes
cp examples/*.toml "$corpus/"
[ -d fuzz/regressions ] && cp fuzz/regressions/* "$corpus/" 2>/dev/null || true
build-fuzz/bin/case_reader_fuzzer "$corpus" -max_total_time="$seconds" -max_len=65536 \
  -timeout=10 -rss_limit_mb=2048 -artifact_prefix=fuzz/crashes/ -print_final_stats=1

#!/usr/bin/env bash
# Regenerates reports/performance.md (docs/performance.md). Run on a quiet
# machine:   bash bench/run.sh [BUILD_DIR]      (default: build)
# Needs the targets vlmfig_cli, vlmfig-legacy, vlmfig_perf_case, vlmfig_bench.
# Each case runs in its own process (peak memory = that process's VmHWM).
#   bash bench/run.sh --lifting-line [BUILD_DIR]   only the lifting-line and
# flapping benchmarks (a few seconds; needs vlmfig_bench): rewrites just their
# section of reports/performance.md, with the load average at the time.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
section_only=
if [ "${1:-}" = "--lifting-line" ]; then section_only=1; shift; fi
build=${1:-$root/build}
case $build in /*) ;; *) build=$root/$build ;; esac
bin=$build/bin
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
if [ -n "$section_only" ]; then
  [ -x "$bin/vlmfig_bench" ] || { echo "bench/run.sh: $bin/vlmfig_bench missing (build it first)" >&2; exit 2; }
  "$bin/vlmfig_bench" --benchmark_filter='BM_LiftingLine|BM_Flapping' --benchmark_format=json \
    --benchmark_out="$out/gbench.json" --benchmark_out_format=json --benchmark_min_time=0.5 > /dev/null
  python3 "$root/bench/make_report.py" --lifting-line "$out/gbench.json" "$root/reports/performance.md" \
    > "$root/reports/performance.md.tmp"
  mv "$root/reports/performance.md.tmp" "$root/reports/performance.md"
  echo "updated the lifting-line section of reports/performance.md" >&2
  exit 0
fi
for t in vlmfig vlmfig-legacy vlmfig_perf_case vlmfig_bench; do
  [ -x "$bin/$t" ] || { echo "bench/run.sh: $bin/$t missing (build it first)" >&2; exit 2; }
done
base=$root/bench/cases/ge10.toml
cut -d' ' -f1-3 /proc/loadavg > "$out/load.txt"
: > "$out/scaling.jsonl"
for n in 5 10 20 40 80; do
  sp=$(python3 -c "print(1.0/$n)")
  for model in relaxed flat; do
    echo "scaling n=$n $model" >&2
    "$bin/vlmfig_perf_case" "$base" --chordwise $n --spanwise $n --nodes $((2 * n)) --spacing "$sp" \
      --model $model --max-iterations 60 >> "$out/scaling.jsonl"
  done
done
echo "50 x 120 flat" >&2
"$bin/vlmfig_perf_case" "$base" --chordwise 50 --spanwise 120 --nodes 100 --spacing 0.02 --model flat \
  > "$out/big_flat.json"
echo "threads 1 vs 2" >&2
for t in 1 2; do
  "$bin/vlmfig_perf_case" "$root/bench/cases/ge20.toml" --threads $t > "$out/threads_$t.json"
done
echo "listed 1990 case, modern legacy variant vs Fortran port (best of 5 process runs)" >&2
"$bin/vlmfig" namelist "$root/examples/listed_1990.toml" -o "$out/listed.nml"
python3 - "$bin" "$root/examples/listed_1990.toml" "$out" > "$out/listed.json" <<'PY'
import json, subprocess, sys, time
b, case, out = sys.argv[1:4]
def best(cmd):
    ts = []
    for _ in range(5):
        t = time.perf_counter(); subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        ts.append(time.perf_counter() - t)
    return min(ts)
m = best([b + "/vlmfig", "run", case, "-o", out + "/listed_modern.json"])
f = best([b + "/vlmfig-legacy", out + "/listed.nml", out + "/listed_fortran.txt"])
print(json.dumps({"modern_s": m, "fortran_s": f}))
PY
echo "listed 1990 case in one process (BM_Listed*, 5 repetitions)" >&2
"$bin/vlmfig_bench" --benchmark_filter='BM_Listed' --benchmark_repetitions=5 --benchmark_min_time=1 \
  --benchmark_format=json --benchmark_out="$out/listed_gbench.json" --benchmark_out_format=json > /dev/null
echo "google benchmark" >&2
"$bin/vlmfig_bench" --benchmark_filter='-BM_Listed' --benchmark_format=json --benchmark_out="$out/gbench.json" \
  --benchmark_out_format=json --benchmark_min_time=0.5 > /dev/null
python3 "$root/bench/make_report.py" "$out" "$build" > "$root/reports/performance.md.tmp"
mv "$root/reports/performance.md.tmp" "$root/reports/performance.md"
echo "wrote reports/performance.md" >&2

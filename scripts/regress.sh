#!/usr/bin/env bash
# Regression baseline of every case the repository ships, in both variants.
#   scripts/regress.sh save DIR [BUILD_DIR]    run every case, write DIR/*.json
#   scripts/regress.sh check DIR [BUILD_DIR]   run them again, compare with DIR
# The cases: examples/*.toml, examples/*/*.toml and every *.toml under tests/
# (the golden case matrix, the convergence cases), each run with
# `vlmfig run CASE --format json --variant V` for V in legacy and reference.
# A [flapping] case runs once through `vlmfig flapping` (DIR/<same>.flapping.out,
# compared byte for byte). A result is DIR/<path with / as __>.<variant>.json; a case that the
# program refuses (exit 2, e.g. a case valid for one variant only) or fails
# leaves DIR/<same>.<variant>.refused with the exit code and message, so a
# change of a refusal is noticed too.
# check prints `vlmfig diff DIR NEW` (per field: the largest difference and
# where, then per file; --detail-level output with VLMFIG_REGRESS_DETAIL=1)
# and exits 0 when every number agrees within the tolerance (rtol 1e-10,
# atol 1e-12: the golden tests'; VLMFIG_REGRESS_RTOL overrides), 1 if not.
# The typical loop: save before a refactor, check after it.
set -euo pipefail
usage="usage: scripts/regress.sh save|check DIR [BUILD_DIR]"
mode="${1:?$usage}"
dir="${2:?$usage}"
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${3:-$root/build}"
cli="$build/bin/vlmfig"
rtol="${VLMFIG_REGRESS_RTOL:-1e-10}"
[ -x "$cli" ] || { echo "regress.sh: $cli not found (build first: cmake --build build --target vlmfig_cli)" >&2; exit 2; }
case "$mode" in save | check) ;; *) echo "$usage" >&2; exit 2 ;; esac
if [ "$mode" = check ] && [ ! -d "$dir" ]; then
  echo "regress.sh: $dir: no baseline (make one with scripts/regress.sh save $dir)" >&2
  exit 2
fi

# Runs every case into folder $1.
run_all() {
  local out="$1" n=0 refused=0
  mkdir -p "$out"
  while IFS= read -r toml; do
    local rel="${toml#"$root"/}"
    local base="${rel%.toml}"
    base="${base//\//__}"
    if grep -q '^\[flapping\]' "$toml"; then
      # A flapping study (`vlmfig flapping`, its own JSON, no variant):
      # compared as text, byte for byte.
      n=$((n + 1))
      local rc=0
      "$cli" flapping "$toml" -o "$out/$base.flapping.out" 2> "$out/$base.stderr" || rc=$?
      if [ "$rc" != 0 ]; then
        { echo "exit $rc"; cat "$out/$base.stderr"; } | sed "s|$root/||g" > "$out/$base.flapping.refused"
        refused=$((refused + 1))
      fi
      rm -f "$out/$base.stderr"
      continue
    fi
    for variant in legacy reference; do
      n=$((n + 1))
      local json="$out/$base.$variant.json"
      local rc=0
      "$cli" run "$toml" --format json --variant "$variant" --quiet -o "$json" 2> "$out/$base.$variant.stderr" || rc=$?
      if [ "$rc" != 0 ]; then
        { echo "exit $rc"; cat "$out/$base.$variant.stderr"; } | sed "s|$root/||g" > "$out/$base.$variant.refused"
        refused=$((refused + 1))
      fi
      rm -f "$out/$base.$variant.stderr"
    done
  done < <(cd "$root" && { ls examples/*.toml examples/*/*.toml 2> /dev/null; find tests -name '*.toml'; } | sort | sed "s|^|$root/|")
  echo "regress.sh: $n runs ($((n - refused)) results, $refused refused) in $out" >&2
}

if [ "$mode" = save ]; then
  if [ -d "$dir" ] && [ -n "$(ls -A "$dir")" ]; then
    echo "regress.sh: $dir is not empty (remove it, or check against it)" >&2
    exit 2
  fi
  run_all "$dir"
  echo "regress.sh: baseline saved; after the change: scripts/regress.sh check $dir"
  exit 0
fi

mkdir -p "$build/tests/scratch"
new="$(mktemp -d "$build/tests/scratch/regress-check.XXXXXX")"
trap 'rm -rf "$new"' EXIT
run_all "$new"
status=0
detail=()
[ "${VLMFIG_REGRESS_DETAIL:-0}" = 1 ] && detail=(--detail)
# case_fingerprint hashes the program version too: provenance, not a result.
"$cli" diff "$dir" "$new" --rtol "$rtol" --atol 1e-12 --ignore case_fingerprint "${detail[@]}" || status=$?
# The files compared as text, byte for byte: SUFFIX and what a change is.
compare_text() {
  local suffix="$1" what="$2" f n
  for f in "$dir"/*"$suffix" "$new"/*"$suffix"; do
    [ -e "$f" ] || continue
    n="$(basename "$f")"
    [ -e "$dir/$n" ] && [ -e "$new/$n" ] || { echo "$n: on one side only"; status=1; continue; }
    [ "$f" = "$new/$n" ] && continue
    cmp -s "$dir/$n" "$new/$n" || { echo "$n: the $what changed:"; diff "$dir/$n" "$new/$n" | head -6; status=1; }
  done
}
compare_text .flapping.out "flapping study"
# A case refused before and computed now, or the other way, shows here as a
# refusal on one side only (and above as a result on one side only).
compare_text .refused refusal
[ "$status" = 0 ] && echo "regress.sh: every result agrees with $dir" || echo "regress.sh: results differ from $dir (above)"
exit "$status"

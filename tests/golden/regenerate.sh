#!/usr/bin/env bash
# Regenerate the golden references from the current build and record why.
#   tests/golden/regenerate.sh "reason for the change" [BUILD_DIR]
#   tests/golden/regenerate.sh --check [BUILD_DIR]
# Writes expected/<case>.json (legacy variant) and expected_reference/<case>.json
# (reference variant) for every cases/<case>.toml
# (`vlmfig run CASE --format json --variant V`), shows the per-field summary of
# what changed (`vlmfig diff`, rtol 1e-10 atol 1e-12: the golden test's
# tolerance), and appends an entry to CHANGELOG.md only when a reference
# changed. --check writes nothing: it lists the references that would change
# and exits 1 if any would (0 when all are current, 2 on bad usage).
set -euo pipefail
usage='usage: regenerate.sh "reason" [BUILD_DIR]  |  regenerate.sh --check [BUILD_DIR]'
check=0
if [ "${1:-}" = "--check" ]; then
  check=1
  reason=""
else
  reason="${1:?$usage}"
fi
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${2:-$root/build}"
cli="$build/bin/vlmfig"
[ -x "$cli" ] || { echo "regenerate.sh: $cli not found (build first)" >&2; exit 2; }
scratch="$build/tests/scratch/golden-regenerate.$$"
mkdir -p "$scratch"
trap 'rm -rf "$scratch"' EXIT
changed=0
total=0
for variant in legacy reference; do
  if [ "$variant" = legacy ]; then dir="$here/expected"; else dir="$here/expected_$variant"; fi
  [ "$check" = 1 ] || mkdir -p "$dir"
  for toml in "$here"/cases/*.toml; do
    name="$(basename "$toml" .toml)"
    out="$dir/$name.json"
    tmp="$scratch/$name.$variant.json"
    total=$((total + 1))
    "$cli" run "$toml" --format json --variant "$variant" --quiet -o "$tmp"
    differs=0
    if [ ! -f "$out" ]; then
      echo "== ${out#"$root"/}: new"
      differs=1
    elif ! "$cli" diff "$out" "$tmp" --rtol 1e-10 --atol 1e-12 --ignore case_fingerprint > "$tmp.diff"; then
      echo "== ${out#"$root"/}"
      cat "$tmp.diff"
      differs=1
    fi
    # A reference within tolerance is left as it is (its bytes may differ in
    # the last digits or the fingerprint of a new program version).
    if [ "$differs" = 1 ]; then
      changed=$((changed + 1))
      [ "$check" = 1 ] || mv "$tmp" "$out"
    fi
  done
done
if [ "$check" = 1 ]; then
  if [ "$changed" -gt 0 ]; then
    echo "regenerate.sh --check: $changed of $total reference(s) would change; to rewrite them: tests/golden/regenerate.sh \"why\""
    exit 1
  fi
  echo "regenerate.sh --check: all $total references are current"
  exit 0
fi
if [ "$changed" -eq 0 ]; then
  echo "regenerate.sh: all $total references are current; nothing written, CHANGELOG.md unchanged"
  exit 0
fi
commit="$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)"
{
  echo
  echo "## $(date -u +%Y-%m-%d) (on top of $commit)"
  echo
  echo "$reason"
  echo
  echo "$changed of $total references changed (legacy and reference variants)."
} >> "$here/CHANGELOG.md"
echo "regenerate.sh: $changed reference(s) changed; CHANGELOG.md updated"

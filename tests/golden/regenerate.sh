#!/usr/bin/env bash
# Regenerate the golden references from the current build and record why.
#   tests/golden/regenerate.sh "reason for the change" [BUILD_DIR]
# Writes expected/<case>.json for every cases/<case>.toml with the legacy
# variant (`vlmfig run CASE --format json --variant legacy`), shows the diff
# against the previous references, and appends an entry to CHANGELOG.md.
set -euo pipefail
reason="${1:?usage: regenerate.sh \"reason\" [BUILD_DIR]}"
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${2:-$root/build}"
cli="$build/bin/vlmfig"
[ -x "$cli" ] || { echo "regenerate.sh: $cli not found (build first)" >&2; exit 2; }
mkdir -p "$here/expected"
changed=0
for toml in "$here"/cases/*.toml; do
  name="$(basename "$toml" .toml)"
  out="$here/expected/$name.json"
  tmp="$(mktemp)"
  "$cli" run "$toml" --format json --variant legacy -o "$tmp"
  if [ -f "$out" ] && ! "$cli" diff "$out" "$tmp" --rtol 1e-10 --atol 1e-12 > "$tmp.diff"; then
    echo "== $name"; cat "$tmp.diff"; changed=$((changed + 1))
  elif [ ! -f "$out" ]; then
    changed=$((changed + 1))
  fi
  mv "$tmp" "$out"; rm -f "$tmp.diff"
done
commit="$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)"
{
  echo
  echo "## $(date -u +%Y-%m-%d) (on top of $commit)"
  echo
  echo "$reason"
  echo
  echo "$changed of $(ls "$here"/cases/*.toml | wc -l) references changed."
} >> "$here/CHANGELOG.md"
echo "regenerate.sh: $changed reference(s) changed; CHANGELOG.md updated"

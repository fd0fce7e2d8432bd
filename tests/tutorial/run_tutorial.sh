#!/usr/bin/env bash
# Runs the commands of docs/tutorial.md and checks the committed outputs.
#
#   run_tutorial.sh REPO_ROOT BIN_DIR [--update]
#
# Every fenced block opened with ```sh tutorial is extracted in order and run
# by bash -e -o pipefail in a temporary copy of docs/tutorial/cases (the
# working directory plays docs/tutorial/), with BIN_DIR first on PATH. Any
# non-zero exit fails. Then every file the commands wrote under figures/ and
# results/ must be byte-identical to the committed docs/tutorial/figures/ and
# docs/tutorial/results/, and the two file sets must be equal; and every
# number the prose quotes from a run (marked <!--= expression -->) must be
# what the fresh results give (tests/tutorial/check_prose.py). --update
# copies the fresh outputs over the committed ones instead and rewrites the
# quoted numbers from them (after a change of the numerics; review the diff).
set -euo pipefail
root=$(cd "$1" && pwd)
bin=$(cd "$2" && pwd)
update=${3:-}
doc="$root/docs/tutorial.md"
src="$root/docs/tutorial"
[ -f "$doc" ] || { echo "run_tutorial: $doc not found" >&2; exit 2; }
[ -x "$bin/vlmfig" ] || { echo "run_tutorial: $bin/vlmfig not found" >&2; exit 2; }

# The scratch copy: under $TMPDIR (ctest sets it to BUILD/tests/scratch),
# removed at exit; the committed files change only with --update.
mkdir -p "${TMPDIR:-/tmp}"
work=$(mktemp -d "${TMPDIR:-/tmp}/vlmfig_tutorial.XXXXXX")
trap 'rm -rf "$work"' EXIT
cp -r "$src/cases" "$work/cases"

# The ```sh tutorial blocks, in document order.
awk '/^```sh tutorial[[:space:]]*$/ {on=1; n++; print "# --- block " n; next}
     /^```[[:space:]]*$/ && on {on=0; next}
     on {print}' "$doc" > "$work/tutorial.sh"
blocks=$(grep -c '^# --- block' "$work/tutorial.sh" || true)
[ "$blocks" -gt 0 ] || { echo "run_tutorial: no \`\`\`sh tutorial blocks in $doc" >&2; exit 1; }
echo "run_tutorial: running $blocks blocks of docs/tutorial.md in $work"

(cd "$work" && PATH="$bin:$PATH" bash -e -o pipefail tutorial.sh) || {
  echo "run_tutorial: a tutorial command failed (see above)" >&2
  exit 1
}

if [ "$update" = "--update" ]; then
  for d in figures results; do
    rm -rf "${src:?}/$d"
    [ -d "$work/$d" ] && cp -r "$work/$d" "$src/$d"
  done
  python3 "$root/tests/tutorial/check_prose.py" "$doc" "$work/results" --update
  echo "run_tutorial: updated docs/tutorial/figures, docs/tutorial/results and the numbers quoted in docs/tutorial.md"
  exit 0
fi

status=0
for d in figures results; do
  fresh=$( (cd "$work" && [ -d "$d" ] && find "$d" -type f | LC_ALL=C sort) || true)
  kept=$( (cd "$src" && [ -d "$d" ] && find "$d" -type f | LC_ALL=C sort) || true)
  if [ "$fresh" != "$kept" ]; then
    echo "run_tutorial: the files under $d/ differ from docs/tutorial/$d/:" >&2
    diff <(echo "$kept") <(echo "$fresh") >&2 || true
    status=1
  fi
  for f in $fresh; do
    if [ -f "$src/$f" ] && ! cmp -s "$work/$f" "$src/$f"; then
      echo "run_tutorial: docs/tutorial/$f is not what the tutorial's commands produce now; first lines of the diff:" >&2
      diff -u "$src/$f" "$work/$f" 2>&1 | head -12 | sed 's/^/    /' >&2 || true
      status=1
    fi
  done
done
if ! python3 "$root/tests/tutorial/check_prose.py" "$doc" "$work/results"; then
  echo "run_tutorial: docs/tutorial.md quotes numbers the program no longer gives (listed above)" >&2
  status=1
fi
if [ $status -ne 0 ]; then
  echo "run_tutorial: regenerate with: bash tests/tutorial/run_tutorial.sh . build/bin --update (and review the diff)" >&2
else
  echo "run_tutorial: all committed figures and tables match"
fi
exit $status

#!/usr/bin/env bash
# Writes every SVG the CLI makes for the example cases and checks that each
# stays inside its picture (tests/plots/check_svg.py).
#
#   run_plot_check.sh REPO_ROOT BIN_DIR SCRATCH_DIR
#
# The plots of `vlmfig run --plot` for every examples/*.toml and for the
# tutorial's elevon case, a `vlmfig plot --select` subset, `vlmfig trim --svg`,
# `vlmfig converge --svg` and `vlmfig flapping --svg`. Files go to
# SCRATCH_DIR/plot_check (under the build tree), removed at the end.
set -euo pipefail
root=$(cd "$1" && pwd)
bin=$(cd "$2" && pwd)
work="$3/plot_check_$$"
rm -rf "$work"
mkdir -p "$work"
trap 'rm -rf "$work"' EXIT
v="$bin/vlmfig"
for c in "$root"/examples/*.toml "$root/docs/tutorial/cases/elevon_effectiveness.toml"; do
  n=$(basename "$c" .toml)
  "$v" run "$c" --quiet --format json -o "$work/$n.json" --plot "$work/$n" 2>"$work/$n.err" ||
    { cat "$work/$n.err" >&2; echo "run_plot_check: vlmfig run $c failed" >&2; exit 1; }
done
"$v" plot "$work/elevon_ground_review.json" --select h/b=0.15,free --select delta=-5,10 --out "$work/select" >/dev/null 2>&1
"$v" trim "$root/docs/tutorial/cases/elevon_trim.toml" --cl 0.5 --height-over-span 0.1 0.3 free \
  --flap trailing --format table -o "$work/trim.txt" --svg "$work/trim.svg"
"$v" converge "$root/examples/ground_effect_sweep.toml" --lattices 4x4,6x6,8x8 -o "$work/converge.txt" \
  --svg "$work/converge.svg"
"$v" flapping "$root/docs/tutorial/cases/flapping_plunge.toml" -o "$work/flapping.json" --svg "$work/flapping.svg"
python3 "$root/tests/plots/check_svg.py" "$work"

#!/usr/bin/env bash
# flight_path_table.sh - the quasi-steady flight path's effect on the ground
# increment (issue 28; the table of docs/pitch-rate.md).
#
#   scripts/flight_path_table.sh [VLMFIG]   (default: build/bin/vlmfig)
#
# A 70 deg flat delta (reference variant, 12 x 12 cosine lattice, relaxed
# wake) at alpha 10 and 20 deg, h/b 0.1, 0.2, 0.4 and free air, on the
# flight-path angles gamma = 0, -3, -6 deg: prints a Markdown table of the
# ground increments dCL = CL(h) - CL(free), dCM = CM(h) - CM(free) (CM about
# the apex on the root chord). Scratch files in a temporary directory that
# is removed on exit.
set -euo pipefail
vlmfig=${1:-build/bin/vlmfig}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "| alpha (deg) | h/b | gamma = 0: dCL | dCM | gamma = -3 deg: dCL | dCM | gamma = -6 deg: dCL | dCM |"
echo "|---|---|---|---|---|---|---|---|"
for alpha in 10 20; do
  for gamma in 0 -3 -6; do
    cat > "$tmp/case.toml" <<TOML
title = "flight path table: 70 deg delta, alpha $alpha, gamma $gamma"
[planform]
leading_edge_sweep_deg = 70.0
[lattice]
chordwise = 12
spanwise = 12
spacing = "cosine"
[wake]
model = "relaxed"
[flight]
alpha_deg = $alpha
height_over_span = [0.1, 0.2, 0.4, "free"]
flight_path_deg = $gamma
TOML
    "$vlmfig" run "$tmp/case.toml" --format csv -o "$tmp/g$gamma.csv" >/dev/null
  done
  # CSV columns: alpha_deg, height_over_span, ..., CL (5), ..., CM (8).
  awk -F, -v alpha="$alpha" '
    FNR == 1 { file++; next }
    { h = ($2 == "" ? "free" : $2); cl[file, h] = $5; cm[file, h] = $8; if (file == 1 && h != "free") hs[++n] = h }
    END {
      for (i = 1; i <= n; ++i) {
        h = hs[i]; line = "| " alpha " | " h
        for (f = 1; f <= 3; ++f) line = line sprintf(" | %+.4f | %+.4f", cl[f, h] - cl[f, "free"], cm[f, h] - cm[f, "free"])
        print line " |"
      }
    }' "$tmp/g0.csv" "$tmp/g-3.csv" "$tmp/g-6.csv"
done

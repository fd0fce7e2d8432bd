#!/usr/bin/env bash
# Prints the effect tables of RESTORATION.md (alternative readings) and
# QUIRKS.md (what-if corrections) by running every vlmfig-legacy-alt-* build
# of the port on a few cases.  Usage: variant_effects.sh BUILD_DIR/bin
set -euo pipefail
bin=$(cd "${1:?usage: variant_effects.sh BUILD_DIR/bin}" && pwd)   # absolute: runs cd
here=$(cd "$(dirname "$0")" && pwd)
cases=$here/../../tests/legacy/cases
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# case name -> namelist text
declare -A nml
nml[listed]=$(cat "$cases/listed.nml")
base() {  # alpha ige hovb ncmax panel planform flaps
  printf '&PANEL %s /\n&DATA ALPHA=%s, IGE=%s, HOVB=%s, DI=0.0, CO(1)=1.0, CBAR=1.0, CMOM=0.0,\n %s\n %s\n NCMAX=%s /\n' \
    "$5" "$1" "$2" "$3" "$6" "$7" "$4"
}
P54="NCHORD=5, NSPAN=4, NWAKE=10, WAKDEL=0.20"
D70="LEEDS=1, SWEEP(1)=70.0, NTREDS=1, TWEEP(1)=0., SPOCK=.20, CT=0.0, CN=0.0,"
TEF="NLEFL=0, NTEFL=1, ILINTI(1)=1, ILINTO(1)=5, TFANG(1)=0.0, TFLSWE(1)=0.0, TFINX(1)=1.0, TFINY(1)=0.0, TOUTX(1)=.88, TOUTY(1)=.3203, ITEFLEC(1)=1, DELTE(1)=8.5,"
nml[oge10]=$(base 10 2 0.0 19 "$P54" "$D70" "NLEFL=0, NTEFL=0,")
nml[oge24]=$(base 24 2 0.0 19 "$P54" "$D70" "NLEFL=0, NTEFL=0,")
nml[oge24flat]=$(base 24 2 0.0 2 "$P54" "$D70" "NLEFL=0, NTEFL=0,")
nml[ge03a10]=$(base 10 4 0.3 19 "$P54" "$D70" "NLEFL=0, NTEFL=0,")
nml[ge01a24]=$(base 24 4 0.1 19 "$P54" "$D70" "NLEFL=0, NTEFL=0,")
nml[flap4x4]=$(base 10 2 0.0 19 "NCHORD=4, NSPAN=4, NWAKE=10, WAKDEL=0.20" "$D70" "$TEF")
# NSPAN > NCHORD (RESTORATION.md A-5: VPITCH's YCP(I,J) reads an unfilled row)
nml[oge10n4x6]=$(base 10 2 0.0 19 "NCHORD=4, NSPAN=6, NWAKE=10, WAKDEL=0.20" "$D70" "NLEFL=0, NTEFL=0,")
nml[oge10n3x6]=$(base 10 2 0.0 19 "NCHORD=3, NSPAN=6, NWAKE=10, WAKDEL=0.20" "$D70" "NLEFL=0, NTEFL=0,")
nml[crank]=$(base 10 2 0.0 19 "$P54" "LEEDS=2, SWEEP(1)=80.0, SWEEP(2)=60.0, CRAN(1)=0.1, NTREDS=1, TWEEP(1)=0., SPOCK=.20, CT=0.0, CN=0.0," "NLEFL=0, NTEFL=0,")

get() { awk -F= -v k="$2" '$1==k {printf "%.5f", $2}' "$1"; }
run() {  # exe case -> "CL CM Kp Kv"
  local d=$work/$1_$2
  mkdir -p "$d"
  printf '%s\n' "${nml[$2]}" > "$d/case.nml"
  if ! (cd "$d" && "$bin/$1" case.nml > stdout.txt 2> stderr.txt); then
    echo "variant_effects.sh: $1 failed on case $2: $(tail -n 3 "$d/stderr.txt")" >&2
    echo "$1" >> "$work/failures"
    echo "failed failed failed failed"
    return
  fi
  echo "$(get "$d/result.txt" CL) $(get "$d/result.txt" CM) $(get "$d/result.txt" Kp) $(get "$d/result.txt" Kv)"
}
echo "| build | case | CL | CM | Kp | Kv | CL (chosen) | CM (chosen) | Kp (chosen) | Kv (chosen) |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for exe in $(cd "$bin" && ls vlmfig-legacy-alt-* | sort); do
  for c in listed oge10 oge24 oge24flat ge03a10 ge01a24 flap4x4 crank oge10n4x6 oge10n3x6; do
    read -r a1 a2 a3 a4 <<< "$(run "$exe" "$c")"
    read -r b1 b2 b3 b4 <<< "$(run vlmfig-legacy "$c")"
    [ "$a1 $a2 $a3 $a4" = "$b1 $b2 $b3 $b4" ] && continue   # no effect on this case
    echo "| ${exe#vlmfig-legacy-alt-} | $c | $a1 | $a2 | $a3 | $a4 | $b1 | $b2 | $b3 | $b4 |"
  done
done
if [ -s "$work/failures" ]; then
  echo "variant_effects.sh: $(sort -u "$work/failures" | wc -l) build(s) failed; the table is incomplete" >&2
  exit 1
fi

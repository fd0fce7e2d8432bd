#!/usr/bin/env bash
# Compiler launcher of the Fortran port's targets (legacy_fortran/CMakeLists.txt,
# Fortran_COMPILER_LAUNCHER).  Usage:
#   fortran_warnings_filter.sh DOCUMENTED_LIST COMPILER ARGS...
# Runs the compile unchanged (-Wall stays on the command line), writes its
# complete stderr to OBJECT.warnings.log next to the object file, and shows on
# the console only what is NOT a warning of a documented kind (the list:
# legacy_fortran/documented_warnings.txt, explained in RESTORATION.md
# section 4).  A warning of any other kind is printed in full and fails the
# compile (the object is removed, so the next build retries it).  A failing
# compile prints its whole stderr.  Without "-o OBJECT" the command is run as
# is (nothing to name a log after).
set -u
list=$1
shift
obj=""
prev=""
for a in "$@"; do
  [ "$prev" = "-o" ] && obj=$a
  prev=$a
done
[ -z "$obj" ] && exec "$@"

log=$obj.warnings.log
"$@" 2> "$log"
rc=$?
if [ "$rc" -ne 0 ]; then
  cat "$log" >&2
  exit "$rc"
fi

# A gfortran diagnostic is a block of lines (location, blank, source, caret)
# closed by its "Warning: ...", "Error: ..." or "note: ..." line; a note
# belongs to the diagnostic before it.
awk -v list="$list" -v logf="$log" '
BEGIN {
  while ((getline line < list) > 0) {
    if (line ~ /^#/ || line == "") continue
    split(line, f, "\t"); n++; id[n] = f[1]; pat[n] = f[2]
  }
  if (n == 0) { print "fortran_warnings_filter: no patterns in " list > "/dev/stderr"; exit 2 }
  bad = 0; show = 0; buf = ""
}
{
  gsub(/\033\[[0-9;]*[mK]/, "")
  buf = buf $0 "\n"
  if ($0 ~ /^(Warning|Error|Fatal Error|note): / || $0 ~ /^[^ ]+: ([Ww]arning|[Ee]rror|[Nn]ote): /) {
    if ($0 ~ /^note: / || $0 ~ /: [Nn]ote: /) {
      # same fate as the diagnostic it annotates
    } else if ($0 ~ /[Ww]arning: /) {
      show = 1
      for (i = 1; i <= n; i++) if ($0 ~ pat[i]) { show = 0; break }
      if (show) bad++
    } else {
      show = 1
    }
    if (show) printf "%s", buf > "/dev/stderr"
    buf = ""
  }
}
END {
  if (buf ~ /[^ \n]/) printf "%s", buf > "/dev/stderr"
  if (bad > 0) {
    printf "fortran_warnings_filter: %d warning(s) of a kind not documented in RESTORATION.md section 4 " \
           "(legacy_fortran/documented_warnings.txt); fix the source, or explain the kind there and add " \
           "its pattern to the list.  Full compiler output: %s\n", bad, logf > "/dev/stderr"
    exit 1
  }
}' "$log"
st=$?
if [ "$st" -ne 0 ]; then
  rm -f "$obj"
  exit "$st"
fi
exit 0

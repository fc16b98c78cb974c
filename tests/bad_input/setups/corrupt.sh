#!/bin/sh
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
# Corrupts a file that a bad-input case wrote (tests/bad_input/README.md); from a LAMMPS script:
#   shell sh ${CASES}/setups/corrupt.sh OPERATION FILE ARGS...
#
#   truncate FILE SIZE               truncate(1) -s SIZE: keep SIZE bytes, -N: drop the last N
#   cut-after FILE TEXT DELTA        keep FILE up to DELTA bytes after the start of the first TEXT
#   poke FILE TEXT DELTA HEX...      overwrite the bytes from DELTA after the start of the first
#                                    TEXT with the bytes HEX (e.g. ff 00 f8 7f)
#   field FILE SECTION ID COL VALUE  in the data file section SECTION ('_' for a space, e.g.
#                                    Bond_Coeffs), set column COL of the row whose first column is
#                                    ID to VALUE (COL 1 is the ID itself)
#   cut-row FILE SECTION ID NCOL     keep only the first NCOL columns of that row
#   copy-row FILE SECTION ID         insert a second copy of that row after it
#   drop-row FILE SECTION ID         delete that row
#   recipe FILE DELTA [K]            print what reads the Cement Bonds sections of FILE back
#                                    (doc/bond_cement.rst), made from the sections' header lines
#                                    ("Cement Bonds[ K] # ... property/atom d2_NAME N ..."): one
#                                    line 'fix NAME all property/atom d2_NAME N writedata no' per
#                                    section, with N + DELTA values for the K-th section (default
#                                    1, the "Cement Bonds" one), then the line
#                                    variable cement_sections string 'fix NAME NULL "SECTION" ...'
#                                    for `read_data FILE ${cement_sections}`
#
# TEXT may be preceded by "--nth K" to use its K-th occurrence. A failure (no such TEXT, section or
# row) leaves FILE as it was and exits non-zero (LAMMPS then warns; the case's expect fails).
set -eu
op=$1 file=$2
shift 2
nth=1
offset_of() {
  if [ "$1" = --nth ]; then nth=$2; shift 2; fi
  o=$(LC_ALL=C grep -obUa -- "$1" "$file" | sed -n "${nth}p" | cut -d: -f1)
  [ -n "$o" ] || { echo "corrupt.sh: '$1' (occurrence $nth) not in $file" >&2; exit 1; }
  echo "$o"
}
edit_row() {    # SECTION ID ACTION [COL [VALUE]]
  sec=$(printf '%s' "$1" | tr _ ' ')
  LC_ALL=C awk -v sec="$sec" -v id="$2" -v act="$3" -v col="${4:-0}" -v val="${5:-}" '
    BEGIN { st = 0; done = 0 }
    {
      if (st == 0 && index($0, sec) == 1) { st = 1; print; next }
      if (st == 1 && $0 !~ /^[ \t]*$/) st = 2
      if (st == 2 && $0 ~ /^[ \t]*$/) st = 3
      if (st == 2 && $1 == id && !done) {
        done = 1
        if (act == "drop") next
        if (act == "copy") { print; print; next }
        if (act == "cut") { line = $1; for (i = 2; i <= col; i++) line = line " " $i; print line; next }
        $col = val
      }
      print
    }
    END { exit(done ? 0 : 1) }' "$file" > "$file.tmp" ||
    { rm -f "$file.tmp"; echo "corrupt.sh: no row $2 in section $sec of $file" >&2; exit 1; }
  mv "$file.tmp" "$file"
}
case $op in
  truncate) truncate -s "$1" "$file" ;;
  cut-after)
    if [ "$1" = --nth ]; then o=$(offset_of "$1" "$2" "$3"); shift 2; else o=$(offset_of "$1"); fi
    truncate -s $((o + $2)) "$file" ;;
  poke)
    if [ "$1" = --nth ]; then o=$(offset_of "$1" "$2" "$3"); shift 2; else o=$(offset_of "$1"); fi
    pos=$((o + $2)); shift 2
    for hex in "$@"; do
      printf "\\$(printf %03o "0x$hex")" | dd of="$file" bs=1 seek=$pos conv=notrunc 2>/dev/null
      pos=$((pos + 1))
    done ;;
  field) edit_row "$1" "$2" set "$3" "$4" ;;
  cut-row) edit_row "$1" "$2" cut "$3" ;;
  copy-row) edit_row "$1" "$2" copy ;;
  drop-row) edit_row "$1" "$2" drop ;;
  recipe)
    LC_ALL=C awk -v delta="$1" -v which="${2:-1}" '
      /^Cement Bonds( [0-9]+)? #/ && match($0, /d2_[A-Za-z0-9_]+ [0-9]+/) {
        section = $0
        sub(/ *#.*/, "", section)
        split(substr($0, RSTART, RLENGTH), w, " ")
        name = substr(w[1], 4)
        k++
        out = out sprintf("fix %s all property/atom %s %d writedata no\n", name, w[1],
                          w[2] + (k == which ? delta : 0))
        args = args (k > 1 ? " " : "") "fix " name " NULL \"" section "\""
      }
      END {
        if (k < which) exit 1
        printf "%svariable cement_sections string '"'"'%s'"'"'\n", out, args
      }' "$file" ||
      { echo "corrupt.sh: no Cement Bonds section ${2:-1} in $file" >&2; exit 1; } ;;
  *) echo "corrupt.sh: unknown operation $op" >&2; exit 2 ;;
esac

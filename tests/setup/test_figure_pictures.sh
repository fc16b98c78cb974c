#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
# tools/figure_pictures.sh works: on short strikes of a column (Figure 12) and a wall
# (Figure 15) it writes the panels picture and an animated GIF of more than one frame, its panels
# after the run's end are left out with a warning, and bad input stops it with a named error.
#
#   tests/setup/test_figure_pictures.sh      (LMP set: source build/lammps.env; about 20 s)
#
# cement-build: CEMENT_BUILD, else the one on PATH, else LAMMPS_PLUGIN_PATH/cement-build (ctest).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
[ -n "${LMP:-}" ] || { echo "LMP is not set (source build/lammps.env)" >&2; exit 1; }
if [ -z "${CEMENT_BUILD:-}" ] && ! command -v cement-build >/dev/null && [ -n "${LAMMPS_PLUGIN_PATH:-}" ]; then
  export CEMENT_BUILD=$LAMMPS_PLUGIN_PATH/cement-build
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# figure FIG, strike T: the PICTURES line, both files, a GIF of > 1 frame, N panels
check() { # fig t_strike n_panels
  local fig=$1 t=$2 n=$3 line frames
  line=$(tools/figure_pictures.sh --t-strike "$t" "$fig" "$tmp/out" 2>"$tmp/err$fig") \
    || { cat "$tmp/err$fig" >&2; fail "figure $fig did not make its pictures"; }
  [[ "$line" == "PICTURES figure $fig "* ]] || fail "figure $fig: no PICTURES line: $line"
  [ -s "$tmp/out/fig${fig}_panels.png" ] || fail "no fig${fig}_panels.png"
  [ -s "$tmp/out/fig$fig.gif" ] || fail "no fig$fig.gif"
  frames=$(identify "$tmp/out/fig$fig.gif" | wc -l)
  [ "$frames" -gt 1 ] || fail "fig$fig.gif has $frames frame(s)"
  local panels=${line#* panels }; panels=${panels%% zoom *}; panels=$(wc -w <<<"$panels")
  [ "$panels" -eq "$n" ] || fail "figure $fig: $panels panels, expected $n: $line"
  if compgen -G "$tmp/out/.*partial*" >/dev/null; then fail "a partial file is left in the output folder"; fi
  echo "figure $fig: $frames GIF frames, $panels panel(s): $line"
}
# Figure 12, 0.5 s: the bob touches ~0.3 s after its release (image 70), image 95 is 1 s later
check 12 0.5 1
grep -q "warning: image 95 .* left out" "$tmp/err12" || fail "no warning for the panels after the end"
# Figure 15, 0.2 s: the projectile touches at once (image +0), image +3 is 0.12 s later
check 15 0.2 2
# a view too close (zoom 8: the column fills 4 times the picture): named, with the zoom that fits
tools/figure_pictures.sh --t-strike 0.35 12 "$tmp/close" -- -var frames_zoom 8 >/dev/null 2>"$tmp/errz" \
  || { cat "$tmp/errz" >&2; fail "figure 12 at zoom 8 did not make its pictures"; }
z=$(sed -n 's/.*leaves the frames. view (it fits at -var frames_zoom \([0-9.]*\)).*/\1/p' "$tmp/errz")
[ -n "$z" ] || fail "no warning of a scene leaving the view at zoom 8: $(cat "$tmp/errz")"
awk -v z="$z" 'BEGIN { exit !(z > 0.5 && z < 6) }' || fail "zoom 8: the fit $z is not between 0.5 and 6"
echo "zoom 8: the scene fits at zoom $z"

# bad input: named errors, non-zero exit, nothing written
expect_error() { # message args...
  local msg=$1; shift
  if tools/figure_pictures.sh "$@" >/dev/null 2>"$tmp/e"; then fail "figure_pictures.sh $* did not fail"; fi
  grep -q -- "$msg" "$tmp/e" || fail "figure_pictures.sh $*: no '$msg' in: $(cat "$tmp/e")"
}
expect_error "unknown figure '10'" 10 "$tmp/bad"
expect_error "is not a number" --t-strike abc 12 "$tmp/bad"
expect_error "unknown option" --frames 12
expect_error "no figure given"
expect_error "the LAMMPS run of inputs/fig12.in failed" --t-strike 0.1 12 "$tmp/bad" -- -var cement nosuch
(unset LMP; expect_error "LMP is not set" 12 "$tmp/bad")
[ ! -e "$tmp/bad/fig12.gif" ] || fail "a failed run wrote a GIF"
echo "figure_pictures.sh: all checks passed"

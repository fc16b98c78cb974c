#!/bin/bash
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
# Plots a scene's history: broken cement bonds and fragments (bond-connected pieces) against
# time, from the history.txt the scene scripts of inputs/ write (fix print: time, broken
# bonds, fragments; more columns are ignored). Writes DIR/history.png.
# Usage: tools/plot_scene.sh DIR [TITLE]      (needs gnuplot, e.g. the Debian gnuplot-nox)
set -euo pipefail
if [ $# -lt 1 ] || [ "$1" = "-h" ] || [ "$1" = "--help" ]; then
  echo "usage: $0 DIR [TITLE]   (plots DIR/history.txt into DIR/history.png)" >&2
  exit 2
fi
dir=$1
title=${2:-$(basename "$dir")}
hist=$dir/history.txt
if [ ! -r "$hist" ]; then
  echo "$0: cannot read $hist" >&2
  exit 1
fi
if ! command -v gnuplot > /dev/null; then
  echo "$0: gnuplot not found (apt-get install gnuplot-nox)" >&2
  exit 1
fi
gnuplot <<GP
set terminal pngcairo size 900,500 font ",11"
set output "$dir/history.png"
set title "$title: broken cement bonds and fragments"
set xlabel "time since the release of the striker (s)"
set ylabel "broken cement bonds"
set y2label "fragments (bond-connected pieces)"
set ytics nomirror
set y2tics 1
set y2range [0:*]
set yrange [0:*]
set key top left
set grid
plot "$hist" using 1:2 with lines lw 2 title "broken cement bonds", \
     "$hist" using 1:3 axes x1y2 with steps lw 2 title "fragments"
GP
echo "wrote $dir/history.png"

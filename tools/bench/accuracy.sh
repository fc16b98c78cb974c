#!/bin/bash
# Speed against accuracy on a scene of the paper: the Figure 12 column (SCENE=fig12, default:
# inputs/fig12.in -> inputs/column.in) or the Lego wall of Figure 15 (SCENE=fig15_lego_wall): the
# same scene for each choice a user can make through the scene's variables, its SUMMARY line (broken
# bonds, fragments, wall-clock time) collected into a Markdown table and a plot.
#   [SCENE=...] tools/bench/accuracy.sh OUTDIR [quick]   (after: source build/lammps.env;
#                  LAMMPS_PLUGIN_PATH and LAMMPS_POTENTIALS set, run from the repo root)
# A run that stops (LAMMPS error) is reported with its error, not hidden.
set -euo pipefail
OUT=$1
QUICK=${2:-}
BUILDER=${CEMENT_BUILD:-build/cement-build}
SCENE=${SCENE:-fig12}
mkdir -p "$OUT/img"
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
if [ -n "$QUICK" ]; then
  CASES="dt=1e-4 dt=5e-5"
  EXTRA="-var t_strike 0.05"
elif [ "$SCENE" != fig12 ]; then
  # the walls (inputs/scene_wall.in): projectile speed 3 m/s by default
  CASES="dt=1e-3 dt=5e-4 dt=2e-4 dt=1e-4 dt=5e-5 dt=2.5e-5 dt=1.25e-5 speed=2.99 speed=3.01
         bumper_gamma=0 bumper_gamma=1.0 ground_gamma=0.1"
  EXTRA=""
else
  CASES="dt=1e-3 dt=5e-4 dt=4e-4 dt=3e-4 dt=2e-4 dt=1e-4 dt=5e-5 dt=2.5e-5 dt=1.25e-5 dt=6.25e-6
         dt=3.125e-6 angle=49.99 angle=50.01 angle=49.9 angle=50.1 air=0 air=1e-3 bumper_k=250
         bumper_k=2000 cement_mode=stateless bumpers=all"
  EXTRA=""
fi
echo "| choice | outcome: broken bonds | fragments | wall-clock s | simulated s per wall-clock s | status |"
echo "|---|---|---|---|---|---|"
: > "$WORK/plot.dat"
for c in $CASES; do
  args=""
  for kv in ${c//,/ }; do args="$args -var ${kv%%=*} ${kv#*=}"; done
  name=acc_${c//[=,.]/_}
  # shellcheck disable=SC2086
  if "$LMP" -in "inputs/$SCENE.in" -var frames 0 -var builder "$BUILDER" -var name "$name" \
       -var out "$WORK/$name" $args $EXTRA -log "$WORK/$name.log" -screen none > /dev/null 2>&1; then
    line=$(grep -h '^SUMMARY' "$WORK/$name.log" "$WORK/$name/log.lammps" 2>/dev/null | sed -n 1p)
    get() { echo "$line" | sed -n "s/.* $1 \([^ ]*\).*/\1/p"; }
    nb=$(get broken_bonds); tot=$(echo "$line" | sed -n 's/.* broken_bonds [^ ]* of \([^ ]*\).*/\1/p')
    echo "| $c | $nb of $tot | $(get fragments) | $(get wall_s) | $(get sim_s_per_wall_s) | ok |"
    dtv=$(get dt)
    echo "$c $dtv $(get wall_s) $nb $(get fragments)" >> "$WORK/plot.dat"
  else
    err=$(cat "$WORK/$name.log" "$WORK/$name/log.lammps" 2>/dev/null | grep -m1 -E '^ERROR' | cut -c1-160 || true)
    echo "| $c | - | - | - | - | stopped: ${err:-no SUMMARY} |"
  fi
done
grep '^dt=' "$WORK/plot.dat" > "$WORK/dt.dat" || true
if command -v gnuplot > /dev/null && [ -s "$WORK/dt.dat" ]; then
  gnuplot <<GP
set terminal pngcairo size 900,420 noenhanced
set output "$OUT/img/bench_accuracy_$SCENE.png"
set logscale x
set xlabel "timestep (s)"
set ylabel "broken bonds / fragments"
set y2label "wall-clock time (s)"
set y2tics
set ytics nomirror
set grid
set key top left
set title "$SCENE: outcome and cost against the timestep ($(date -u +%F))"
plot "$WORK/dt.dat" using 2:4 with linespoints title "broken bonds", \
     "" using 2:5 with linespoints title "fragments", \
     "" using 2:3 axes x1y2 with linespoints title "wall-clock s"
GP
fi

#!/bin/bash
# Speed against accuracy on a scene of the paper: the Figure 12 column (SCENE=fig12, default:
# inputs/fig12.in -> inputs/column.in) or the Lego wall of Figure 15 (SCENE=fig15_lego_wall,
# inputs/scene_wall.in): the same scene for each choice a user can make through the scene's
# variables, its SUMMARY line (outcome: broken bonds, fragments, break times, energy error of the
# ledger; cost: wall-clock time of the strike) collected into a Markdown table and two plots
# (outcome and cost against the timestep; outcome against cost for every choice).
#   [SCENE=...] [REPS=n] tools/bench/accuracy.sh OUTDIR [quick]   (after: source build/lammps.env;
#                  LAMMPS_PLUGIN_PATH and LAMMPS_POTENTIALS set, run from the repo root)
# Each case runs REPS times (default 3 for the column, 2 for the wall, 1 in quick mode): the
# outcome of a given input repeats exactly (checked: a differing repeat is reported), the
# wall-clock time is the median. A run that stops (LAMMPS error) is reported with its error, not
# hidden; quick mode never fails on a timing.
set -euo pipefail
OUT=$1
QUICK=${2:-}
BUILDER=${CEMENT_BUILD:-build/cement-build}
SCENE=${SCENE:-fig12}
mkdir -p "$OUT/img"
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
# a case: comma-separated variable=value pairs ("default" = the scene as it is)
if [ -n "$QUICK" ]; then
  CASES="default dt=1e-4 atoms=rigid cement_mode=stateless bumpers=all"
  EXTRA="-var t_strike 0.05"
  REPS=${REPS:-1}
elif [ "$SCENE" != fig12 ]; then
  # the walls (inputs/scene_wall.in); damping off = links, bumpers, projectile bumper and ground
  OFF="bumper_gamma=0,link_gamma=0,proj_gamma=0,ground_gamma=0"
  CASES="default dt=1e-3 dt=5e-4 dt=2e-4 dt=1e-4 dt=2.5e-5 dt=1.25e-5 speed=2.99 speed=3.01
         atoms=rigid atoms=rigid,dt=1e-4 atoms=rigid,dt=2e-4 atoms=rigid,dt=5e-4 atoms=rigid,dt=1e-3
         bumpers=all cement_mode=stateless link_gamma=0 bumper_gamma=0 bumper_gamma=1.0
         ground_gamma=0.1 $OFF $OFF,dt=2.5e-5 $OFF,atoms=rigid"
  EXTRA=""
  REPS=${REPS:-2}
else
  # damping off = the bumpers between masses, the bob's bumper, the floor's dashpots and the air
  # (the column's links are undamped by default: link_gamma=0.02 turns their damping on)
  OFF="bumper_gamma=0,bob_gamma=0,ground_gamma=0,air=0"
  CASES="default dt=1e-3 dt=5e-4 dt=4e-4 dt=3e-4 dt=2e-4 dt=1e-4 dt=2.5e-5 dt=1.25e-5 dt=6.25e-6
         dt=3.125e-6 angle=49.99 angle=50.01 angle=49.9 angle=50.1
         atoms=rigid atoms=rigid,dt=2.5e-5 atoms=rigid,dt=1e-4 atoms=rigid,dt=2e-4 atoms=rigid,dt=5e-4
         atoms=rigid,dt=7.5e-4 atoms=rigid,dt=1e-3 atoms=rigid,dt=2e-3
         bumpers=all cement_mode=stateless air=0 air=1e-3 bumper_k=250 bumper_k=2000
         link_gamma=0.02 bumper_gamma=0 bob_gamma=0 ground_gamma=0 $OFF $OFF,dt=2.5e-5
         $OFF,atoms=rigid"
  EXTRA=""
  REPS=${REPS:-3}
fi
echo "| choice | broken bonds | fragments | first break s | 50 % broken s | 90 % broken s | energy error (ledger) | wall-clock s | cost / default | status |"
echo "|---|---|---|---|---|---|---|---|---|---|"
: > "$WORK/plot.dat"
base=""
for c in $CASES; do
  args=""
  [ "$c" = default ] || for kv in ${c//,/ }; do args="$args -var ${kv%%=*} ${kv#*=}"; done
  name=acc_${c//[=,.]/_}
  walls=""
  outcome=""
  status=ok
  for r in $(seq "$REPS"); do
    # shellcheck disable=SC2086
    if "$LMP" -in "inputs/$SCENE.in" -var frames 0 -var builder "$BUILDER" -var name "$name" \
         -var out "$WORK/$name" $args $EXTRA -log "$WORK/$name.log" -screen none > /dev/null 2>&1; then
      line=$(grep -h '^SUMMARY' "$WORK/$name.log" "$WORK/$name/log.lammps" 2>/dev/null | sed -n 1p)
      get() { echo "$line" | sed -n "s/.* $1 \([^ ]*\).*/\1/p"; }
      this="$(get broken_bonds) $(get fragments) $(get t_first_s) $(get t50_s) $(get t90_s) $(get energy_error)"
      if [ -n "$outcome" ] && [ "$this" != "$outcome" ]; then status="repeats differ: $outcome / $this"; fi
      outcome=$this
      walls="$walls $(get wall_s)"
    else
      err=$(cat "$WORK/$name.log" "$WORK/$name/log.lammps" 2>/dev/null | grep -m1 -E '^ERROR' | cut -c1-160 || true)
      status="stopped: ${err:-no SUMMARY}"
      break
    fi
  done
  if [ -z "$walls" ] || [ "${status#stopped}" != "$status" ]; then
    echo "| $c | - | - | - | - | - | - | - | - | $status |"
    continue
  fi
  read -r nb nfrag t1 t50 t90 eerr <<< "$outcome"
  tot=$(echo "$line" | sed -n 's/.* broken_bonds [^ ]* of \([^ ]*\).*/\1/p')
  scope=$(get energy_ledger)
  mode=$(get mode)
  # stateless cement breaks nothing: its count and times are those of the separations
  [ "$mode" = stateless ] && nb="0 ($(get separated) separated at the end)"
  wall=$(echo "$walls" | tr ' ' '\n' | sed '/^$/d' | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : 0.5 * (v[NR / 2] + v[NR / 2 + 1]) }')
  [ -z "$base" ] && base=$wall
  ratio=$(awk -v w="$wall" -v b="$base" 'BEGIN { printf "%.2f", (b > 0) ? w / b : 0 }')
  echo "| $c | $nb of $tot | $nfrag | $t1 | $t50 | $t90 | $eerr ($scope) | $wall | $ratio | $status |"
  dtv=$(get dt)
  echo "$c $dtv $wall $(get broken_bonds) $nfrag $ratio" >> "$WORK/plot.dat"
done
# the timestep scans: "dt=..." (deformable) and "atoms=rigid[,dt=...]" rows, and the default
awk '$1 ~ /^(default|dt=[^,]*)$/' "$WORK/plot.dat" | sort -g -k2 > "$WORK/dt.dat" || true
awk '$1 ~ /^atoms=rigid(,dt=[^,]*)?$/' "$WORK/plot.dat" | sort -g -k2 > "$WORK/dtrigid.dat" || true
if command -v gnuplot > /dev/null && [ -s "$WORK/dt.dat" ]; then
  rigidplot=""
  [ -s "$WORK/dtrigid.dat" ] && rigidplot=", \"$WORK/dtrigid.dat\" using 2:4 with linespoints lw 2 title \"broken bonds, rigid atoms\", \"\" using 2:3 axes x1y2 with linespoints dt 2 title \"wall-clock s, rigid atoms\""
  gnuplot <<GP
set terminal pngcairo size 900,420 noenhanced
set output "$OUT/img/bench_accuracy_$SCENE.png"
set logscale x
set logscale y2
set xlabel "timestep (s)"
set ylabel "broken bonds / fragments"
set y2label "wall-clock time of the strike (s)"
set y2tics
set ytics nomirror
set grid
set key top left
set title "$SCENE: outcome and cost against the timestep ($(date -u +%F))"
plot "$WORK/dt.dat" using 2:4 with linespoints lw 2 title "broken bonds", \
     "" using 2:5 with linespoints title "fragments", \
     "" using 2:3 axes x1y2 with linespoints dt 2 title "wall-clock s" $rigidplot
GP
  gnuplot <<GP
set terminal pngcairo size 900,520 noenhanced
set output "$OUT/img/bench_accuracy_${SCENE}_choices.png"
set logscale x
set xlabel "cost: wall-clock time / the default's"
set ylabel "outcome: broken cement bonds"
set grid
set key top right
set title "$SCENE: outcome against cost, one point per choice ($(date -u +%F))"
plot "$WORK/plot.dat" using 6:4 with points pt 7 ps 1.2 title "choice", \
     "" using 6:4:1 with labels font ",7" offset char 0,0.8 notitle
GP
fi

#!/bin/bash
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
# Speed against accuracy on a scene of the paper: the Figure 12 column (SCENE=fig12, default:
# inputs/fig12.in -> inputs/column.in) or the Lego wall of Figure 15 (SCENE=fig15_lego_wall,
# inputs/scene_wall.in): the same scene for each choice a user can make through the scene's
# variables, its SUMMARY line (outcome: broken bonds, fragments, break times, energy error of the
# ledger; cost: wall-clock time of the strike) collected into a Markdown table and two plots
# (outcome and cost against the timestep; outcome against cost for every choice).
#   [SCENE=...] [MEMBERS=...] [ONLY=...] tools/bench/accuracy.sh OUTDIR [quick]   (after: source build/lammps.env;
#                  LAMMPS_PLUGIN_PATH and LAMMPS_POTENTIALS set, run from the repo root)
# Each case runs once per member of an ensemble of perturbed strikes (MEMBERS, below; one run in
# quick mode). A run that stops (LAMMPS error) is reported with its error, not hidden; quick mode
# never fails on a timing.
set -euo pipefail
OUT=$1
QUICK=${2:-}
BUILDER=${CEMENT_BUILD:-build/cement-build}
SCENE=${SCENE:-fig12}
mkdir -p "$OUT/img"
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
# a case: comma-separated variable=value pairs ("default" = the scene as it is). Every case runs
# once per member of an ensemble of tiny perturbations of the strike (MEMBERS, the scenes' own
# -var member k, relative to whatever the defaults are: the release angle + 0.05 (k - 3) degree,
# the projectile's speed x (1 + 0.0015 (k - 3)); "default" = k = 3): the fracture is chaotic, so
# one run's count is a sample; a choice changes the answer when it moves the ensemble, not one run.
OFF=no-such-case
if [ -n "$QUICK" ]; then
  CASES="default dt=1e-4 atoms=rigid cement_mode=stateless bumpers=all"
  EXTRA="-var t_strike 0.05"
  MEMBERS=${MEMBERS:-default}
elif [ "$SCENE" != fig12 ]; then
  # the walls (inputs/scene_wall.in); damping off = links, bumpers, projectile bumper and ground
  OFF="bumper_gamma=0,link_gamma=0,proj_gamma=0,ground_gamma=0"
  CASES="default dt=1e-3 dt=5e-4 dt=2e-4 dt=5e-5 dt=2.5e-5 dt=1.25e-5
         atoms=rigid atoms=rigid,dt=5e-5 atoms=rigid,dt=2e-4 atoms=rigid,dt=5e-4 atoms=rigid,dt=1e-3
         bumpers=all cement_mode=stateless link_gamma=0 bumper_gamma=0 bumper_gamma=1.0
         ground_gamma=0.1 $OFF $OFF,dt=2.5e-5 $OFF,atoms=rigid default"
  EXTRA=""
  MEMBERS=${MEMBERS:-"member=2 default member=4"}
else
  # damping off = the bumpers between masses, the bob's bumper, the floor's dashpots and the air
  # (the column's links are undamped by default: link_gamma=0.02 turns their damping on)
  OFF="bumper_gamma=0,bob_gamma=0,ground_gamma=0,air=0"
  CASES="default dt=1e-3 dt=5e-4 dt=4e-4 dt=3e-4 dt=2e-4 dt=5e-5 dt=2.5e-5 dt=1.25e-5 dt=6.25e-6
         dt=3.125e-6
         atoms=rigid atoms=rigid,dt=2.5e-5 atoms=rigid,dt=5e-5 atoms=rigid,dt=2e-4 atoms=rigid,dt=5e-4
         atoms=rigid,dt=7.5e-4 atoms=rigid,dt=1e-3 atoms=rigid,dt=2e-3
         bumpers=all cement_mode=stateless air=0 air=1e-3 bumper_k=250 bumper_k=2000
         link_gamma=0.02 bumper_gamma=0 bob_gamma=0 ground_gamma=0 $OFF $OFF,dt=2.5e-5
         $OFF,atoms=rigid default"
  EXTRA=""
  MEMBERS=${MEMBERS:-"member=1 member=2 default member=4 member=5"}
fi
CASES=${ONLY:-$CASES}    # ONLY="case ...": run only those (pieces of a measurement)
nmem=$(echo "$MEMBERS" | wc -w)
echo "| choice | broken bonds, mean (range) | fragments, mean (range) | first break s | 50 % broken s | 90 % broken s | energy error | CPU s | cost / default | wall-clock s | status |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
: > "$WORK/plot.dat"
base=""
med() { tr ' ' '\n' | sed '/^$/d' | sort -g | awk '{ v[NR] = $1 } END { if (NR == 0) print "-"; else printf "%.4g\n", (NR % 2) ? v[(NR + 1) / 2] : 0.5 * (v[NR / 2] + v[NR / 2 + 1]) }'; }
mean_range() { tr ' ' '\n' | sed '/^$/d' | sort -g | awk '{ v[NR] = $1; s += $1 } END { printf "%.1f (%g-%g)", s / NR, v[1], v[NR] }'; }
for c in $CASES; do
  args=""
  [ "$c" = default ] || for kv in ${c//,/ }; do args="$args -var ${kv%%=*} ${kv#*=}"; done
  name=acc_${c//[=,.]/_}
  status=ok
  nb=""; nfrag=""; t1=""; t50=""; t90=""; eerr=""; cpus=""; walls=""; nsep=""
  for m in $MEMBERS; do
    margs=""
    [ "$m" = default ] || margs="-var ${m%%=*} ${m#*=}"
    # shellcheck disable=SC2086
    if "$LMP" -in "inputs/$SCENE.in" -var frames 0 -var builder "$BUILDER" -var name "$name" \
         -var out "$WORK/$name" $args $margs $EXTRA -log "$WORK/$name.log" -screen none > /dev/null 2>&1; then
      line=$(grep -h '^SUMMARY' "$WORK/$name.log" "$WORK/$name/log.lammps" 2>/dev/null | sed -n 1p)
      get() { echo "$line" | sed -n "s/.* $1 \([^ ]*\).*/\1/p"; }
      # the strike's CPU time: its loop time times the CPU use LAMMPS reports for that run, the
      # last of the log (the machine may be shared: the CPU time is the cost, the wall-clock time
      # is what one waits)
      cpu=$(grep -h 'CPU use' "$WORK/$name/log.lammps" | tail -n 1 | sed -n 's/^ *\([0-9.]*\)% CPU use.*/\1/p')
      wall=$(grep -h '^Loop time of' "$WORK/$name/log.lammps" | tail -n 1 | awk '{ printf "%.2f", $4 }')
      nb="$nb $(get broken_bonds)"; nfrag="$nfrag $(get fragments)"; nsep="$nsep $(get separated)"
      t1="$t1 $(get t_first_s)"; t50="$t50 $(get t50_s)"; t90="$t90 $(get t90_s)"
      eerr="$eerr $(get energy_error)"; walls="$walls $wall"
      cpus="$cpus $(awk -v w="$wall" -v p="${cpu:-100}" 'BEGIN { printf "%.4g", w * p / 100 }')"
    else
      err=$(cat "$WORK/$name.log" "$WORK/$name/log.lammps" 2>/dev/null | grep -m1 -E '^ERROR' | cut -c1-160 || true)
      status="stopped: ${err:-no SUMMARY}"
      break
    fi
  done
  if [ "$status" != ok ]; then
    echo "| ${c//$OFF/damping off} | - | - | - | - | - | - | - | - | - | $status |"
    continue
  fi
  tot=$(echo "$line" | sed -n 's/.* broken_bonds [^ ]* of \([^ ]*\).*/\1/p')
  cpu=$(echo "$cpus" | med)
  [ -z "$base" ] && base=$cpu
  ratio=$(awk -v w="$cpu" -v b="$base" 'BEGIN { printf "%.2f", (b > 0) ? w / b : 0 }')
  nbs="$(echo "$nb" | mean_range) of $tot"
  # stateless cement breaks nothing: its times are those of the separations
  [ "$(get mode)" = stateless ] && nbs="0; separated at the end $(echo "$nsep" | mean_range) of $tot"
  label=${c//$OFF/damping off}
  echo "| $label | $nbs | $(echo "$nfrag" | mean_range) | $(echo "$t1" | med) | $(echo "$t50" | med) | $(echo "$t90" | med) | $(echo "$eerr" | med) | $cpu | $ratio | $(echo "$walls" | med) | $status |"
  echo "${label// /_} $(get dt_s) $cpu $(echo "$nb" | tr ' ' '\n' | sed '/^$/d' | awk '{ s += $1 } END { print s / NR }') $(echo "$nfrag" | tr ' ' '\n' | sed '/^$/d' | awk '{ s += $1 } END { print s / NR }') $ratio $(echo "$nb" | tr ' ' '\n' | sed '/^$/d' | sort -g | sed -n 1p) $(echo "$nb" | tr ' ' '\n' | sed '/^$/d' | sort -g | tail -n 1)" >> "$WORK/plot.dat"
done
echo
echo "Each row: $nmem runs ($MEMBERS); times and energy error: medians; CPU s: median CPU time of the strike."
[ "${CASES##* }" != default ] || echo "The last row runs the default again at the end: its cost against the first row's is the timing's noise."
# the timestep scans: "dt=..." (deformable) and "atoms=rigid[,dt=...]" rows, and the default
awk '$1 ~ /^(default|dt=[^,]*)$/' "$WORK/plot.dat" | sort -g -k2 > "$WORK/dt.dat" || true
awk '$1 ~ /^atoms=rigid(,dt=[^,]*)?$/' "$WORK/plot.dat" | sort -g -k2 > "$WORK/dtrigid.dat" || true
if command -v gnuplot > /dev/null && [ -s "$WORK/dt.dat" ]; then
  rigidplot=""
  [ -s "$WORK/dtrigid.dat" ] && rigidplot=", \"$WORK/dtrigid.dat\" using 2:4:7:8 with yerrorlines lw 2 title \"broken bonds, rigid atoms\", \"\" using 2:3 axes x1y2 with linespoints dt 2 title \"CPU s, rigid atoms\""
  gnuplot 2> /dev/null <<GP
set terminal pngcairo size 900,520 noenhanced
set output "$OUT/img/bench_accuracy_$SCENE.png"
set logscale x
set logscale y2
set xlabel "timestep (s)"
set ylabel "broken bonds / fragments"
set y2label "CPU time of the strike (s)"
set y2tics
set ytics nomirror
set grid
set key outside bottom center horizontal maxrows 2
set title "$SCENE: outcome and cost against the timestep ($(date -u +%F))"
plot "$WORK/dt.dat" using 2:4:7:8 with yerrorlines lw 2 title "broken bonds (ensemble mean, range)", \
     "" using 2:5 with linespoints title "fragments", \
     "" using 2:3 axes x1y2 with linespoints dt 2 title "CPU s" $rigidplot
GP
  gnuplot 2> /dev/null <<GP
set terminal pngcairo size 1000,600 noenhanced
set output "$OUT/img/bench_accuracy_${SCENE}_choices.png"
set object 1 rectangle from graph 0, first $(awk 'NR == 1 { print $7 }' "$WORK/plot.dat") to graph 1, first $(awk 'NR == 1 { print $8 }' "$WORK/plot.dat") fc rgb "#e8e8e8" fs solid noborder behind
set logscale x
set xlabel "cost: CPU time of the strike / the default's"
set ylabel "outcome: broken cement bonds (ensemble mean, range)"
set grid
set key top right
set title "$SCENE: outcome against cost, one point per choice (grey: the default's range) ($(date -u +%F))"
plot "$WORK/plot.dat" using 6:4:7:8 with yerrorbars pt 7 ps 1.2 title "choice", \
     "" using 6:4:1 with labels font ",7" offset char 0,0.8 notitle
GP
fi

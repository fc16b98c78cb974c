#!/bin/bash
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
# Draws doc/img/cement_law.png: force and energy of bond_style cement against the distance, for
# the paper's three cements (potentials/luciani_godard_1997.cement, r0 = 1 m) and one node law,
# evaluated by LAMMPS itself through the plugin (a pair of masses moved step by step).
# Usage: tools/plot_cement_law.sh [build-dir]   (needs gnuplot, e.g. gnuplot-nox)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
# shellcheck source=/dev/null
source "$build/lammps.env"
export LAMMPS_PLUGIN_PATH=$build LAMMPS_POTENTIALS=$here/potentials
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

for law in fig11 fig12 fig13 ramp_jump; do
  cat > "$work/in.$law" <<EOF
units si
atom_style bond
atom_modify map array
region box block -3 3 -1 1 -1 1
create_box 1 box bond/types 1 extra/bond/per/atom 1
mass 1 1.0
create_atoms 1 single 0 0 0
create_atoms 1 single 1 0 0
bond_style cement mode stateless
bond_coeff 1 file luciani_godard_1997.cement $law r0 1.0
create_bonds single/bond 1 1 2
variable r equal x[2]-x[1]
variable f equal fx[2]
variable e equal pe
thermo_style custom step pe v_r v_f v_e
label loop
variable i loop 700
set atom 2 x \$(0.6+0.001*v_i)
run 0 post no
print "\${r} \${f} \${e}" append $work/$law.dat screen no
next i
jump SELF loop
EOF
  (cd "$work" && "$LMP" -in "in.$law" -log none -screen none) || { echo "LAMMPS failed on $law:"; (cd "$work" && "$LMP" -in "in.$law" -log none | tail -5); exit 1; }
done

gnuplot <<EOF
set terminal pngcairo size 1000,520 font ",11"
set output "$here/doc/img/cement_law.png"
set multiplot layout 1,2 title "bond\\\\_style cement, r0 = 1 m (computed by LAMMPS with tools/plot\\\\_cement\\\\_law.sh)"
set xlabel "r (m)"
set grid
set xrange [0.85:1.3]
set ylabel "F (N), positive = repulsive"
set yrange [-60:60]
set key bottom right font ",9"
plot "$work/fig11.dat" u 1:2 w l lw 2 t "fig11: z2 = 20%, z3 = 2%, 500 N/m", \
     "$work/fig12.dat" u 1:2 w l lw 2 t "fig12: z2 = 10%, z3 = 2%, 500 N/m", \
     "$work/fig13.dat" u 1:2 w l lw 2 t "fig13: z2 = 10%, z3 = 2%, 100 N/m", \
     "$work/ramp_jump.dat" u 1:2 w l lw 2 dt 2 t "ramp\\\\_jump (node law)"
set ylabel "E (J) = integral from r to r2 of F"
set yrange [-6:3]
set key top right font ",9"
plot "$work/fig11.dat" u 1:3 w l lw 2 t "fig11", "$work/fig12.dat" u 1:3 w l lw 2 t "fig12", \
     "$work/fig13.dat" u 1:3 w l lw 2 t "fig13", "$work/ramp_jump.dat" u 1:3 w l lw 2 dt 2 t "ramp\\\\_jump"
unset multiplot
EOF
echo "wrote $here/doc/img/cement_law.png"

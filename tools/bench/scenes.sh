#!/bin/bash
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
# Whole scenes of the paper (inputs/fig11.in .. fig15_lego_wall.in) on 1 and 2 MPI ranks: steps per
# second and simulated seconds per wall-clock second at the scene's own timestep and at the paper's
# 1 kHz, from each scene's SUMMARY line (strike phase) and LAMMPS's Loop time; a Markdown table.
#   tools/bench/scenes.sh [quick]     (from the repo root; LMP, LAMMPS_PLUGIN_PATH, LAMMPS_POTENTIALS set)
set -euo pipefail
QUICK=${1:-}
BUILDER=${CEMENT_BUILD:-build/cement-build}
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
EXTRA=""
[ -n "$QUICK" ] && EXTRA="-var t_strike 0.02"
echo "| scene | ranks | masses | dt (s) | steps/s | simulated s per wall-clock s | same at 1 kHz (steps/s / 1000) | broken bonds | fragments |"
echo "|---|---|---|---|---|---|---|---|---|"
for s in fig11 fig12 fig13 fig14_hexa_wall fig15_lego_wall; do
  [ -f "inputs/$s.in" ] || { echo "| $s | - | - | - | - | - | - | - | missing input |"; continue; }
  for np in 1 2; do
    d=$WORK/${s}_$np
    # shellcheck disable=SC2086
    if mpirun -np $np "$LMP" -in "inputs/$s.in" -var frames 0 -var builder "$BUILDER" -var out "$d" \
         $EXTRA -log "$d.log" -screen none > /dev/null 2>&1; then
      log=$(ls "$d/log.lammps" 2>/dev/null || echo "$d.log")
      python3 - "$log" "$s" "$np" <<'PY'
import re, sys
txt = open(sys.argv[1]).read()
m = re.search(r'^SUMMARY (.*)$', txt, re.M)
kv = dict(re.findall(r'(\w+) (\S+)', m.group(1)))
dt, wall, sim = float(kv['dt_s']), float(kv['wall_s']), float(kv['simulated_s'])
atoms = re.findall(r'Loop time of \S+ on \d+ procs for \d+ steps with (\d+) atoms', txt)[-1]
# wall_s has 2 decimals: a short strike (quick mode, large dt) can print 0.00
sps = sim / dt / wall if wall > 0 else float('nan')
rt = sim / wall if wall > 0 else float('nan')
print(f"| {sys.argv[2]} | {sys.argv[3]} | {atoms} | {dt:g} | {sps:.3g} | {rt:.3g} | {sps / 1000:.3g} "
      f"| {kv.get('broken_bonds', '-')} | {kv.get('fragments', '-')} |")
PY
    else
      err=$(cat "$d.log" "$d/log.lammps" 2>/dev/null | grep -m1 '^ERROR' | cut -c1-120 || true)
      echo "| $s | $np | - | - | - | - | - | - | stopped: ${err:-no SUMMARY} |"
    fi
  done
done

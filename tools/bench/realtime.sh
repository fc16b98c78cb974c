#!/bin/bash
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
# Real time: every shipped scene of the paper (inputs/fig11.in .. fig15_lego_wall.in) on
# 1 MPI rank, its strike's run only (the last run of the scene): LAMMPS's loop-time breakdown
# (Pair, Bond, Neigh, Comm, Output, Modify, Other, in % of the loop), the neighbour-list builds,
# the simulated seconds per CPU second and per wall-clock second, and the outcome (broken bonds,
# fragments) of the SUMMARY line; a Markdown table.
#   [CASES="scene[:var=value,...] ..."] tools/bench/realtime.sh [quick]
#                     (from the repo root; LMP, LAMMPS_PLUGIN_PATH, LAMMPS_POTENTIALS set)
# A case is a scene with optional variables (e.g. fig15_lego_wall:atoms=rigid,dt=1e-3): the
# defaults and the fastest choices that keep the outcome (doc/benchmarks.md, speed against
# accuracy). The CPU time is the loop time times LAMMPS's "CPU use" of that run: on a shared
# machine it is the cost, the wall-clock time is what one waits. Never fails on a timing.
set -euo pipefail
QUICK=${1:-}
BUILDER=${CEMENT_BUILD:-build/cement-build}
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
EXTRA=""
DEFAULTS="fig11 fig12 fig13 fig14_hexa_wall fig15_lego_wall"
# quick (CI's smoke run): the scenes at their defaults, 0.02 s of strike each
[ -n "$QUICK" ] && { EXTRA="-var t_strike 0.02"; CASES=${CASES:-$DEFAULTS}; }
CASES=${CASES:-"$DEFAULTS
  fig12:dt=5e-5 fig12:atoms=rigid fig12:atoms=rigid,dt=5e-4
  fig14_hexa_wall:dt=5e-5 fig14_hexa_wall:dt=5e-4 fig14_hexa_wall:atoms=rigid fig14_hexa_wall:atoms=rigid,dt=1e-3 fig14_hexa_wall:atoms=rigid,dt=1.5e-3
  fig15_lego_wall:dt=5e-5 fig15_lego_wall:dt=2e-4 fig15_lego_wall:atoms=rigid fig15_lego_wall:atoms=rigid,dt=1e-3"}
echo "| scene | choices | masses | dt (s) | steps | Pair % | Bond % | Neigh % | Comm % | Output % | Modify % | Other % | Pair+Bond % | neighbour builds | simulated s per CPU s | simulated s per wall-clock s | CPU use % | broken bonds | fragments |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
for c in $CASES; do
  s=${c%%:*}
  vars=""
  [ "$s" = "$c" ] || vars=${c#*:}
  args=""
  for kv in ${vars//,/ }; do args="$args -var ${kv%%=*} ${kv#*=}"; done
  d=$WORK/${c//[:=,.]/_}
  [ -f "inputs/$s.in" ] || { echo "| $s | ${vars:-defaults} | missing input |"; continue; }
  # shellcheck disable=SC2086
  if "$LMP" -in "inputs/$s.in" -var frames 0 -var builder "$BUILDER" -var out "$d" $args $EXTRA \
       -log "$d.log" -screen none > /dev/null 2>&1; then
    python3 - "$d/log.lammps" "$s" "${vars:-defaults}" <<'PY'
import re, sys
txt = open(sys.argv[1]).read()
m = re.search(r'^SUMMARY (.*)$', txt, re.M)
kv = dict(re.findall(r'(\w+) (\S+)', m.group(1)))
# the strike: the last run before the SUMMARY line
part = txt[:m.start()]
part = part[part.rindex('Loop time of'):]
loop, steps, atoms = re.search(r'Loop time of (\S+) on \d+ procs for (\d+) steps with (\d+) atoms', part).groups()
loop, steps = float(loop), int(steps)
cpu = float(re.search(r'^\s*(\S+)% CPU use', part, re.M).group(1))
sec = {k: float(v) for k, v in re.findall(r'^(Pair|Bond|Neigh|Comm|Output|Modify|Other)\s*\|.*\|\s*(\S+)\s*$', part, re.M)}
builds = re.search(r'Neighbor list builds = (\d+)', part).group(1)
dt, sim = float(kv.get('dt_s', kv.get('dt'))), float(kv['simulated_s'])    # dt_s since the units were added
cpus = loop * cpu / 100
row = [sys.argv[2], sys.argv[3], atoms, f'{dt:g}', str(steps)]
row += [f"{sec.get(k, 0.0):.1f}" for k in ('Pair', 'Bond', 'Neigh', 'Comm', 'Output', 'Modify', 'Other')]
# a short strike (quick mode, a loaded machine) can print a CPU use of 0.0 %: nan, never a ZeroDivisionError
per = lambda t: sim / t if t > 0 else float('nan')
row += [f"{sec.get('Pair', 0.0) + sec.get('Bond', 0.0):.1f}", builds, f'{per(cpus):.3g}', f'{per(loop):.3g}', f'{cpu:.0f}',
        kv.get('broken_bonds', '-'), kv.get('fragments', '-')]
print('| ' + ' | '.join(row) + ' |')
PY
  else
    err=$(cat "$d.log" "$d/log.lammps" 2>/dev/null | grep -m1 '^ERROR' | cut -c1-120 || true)
    echo "| $s | ${vars:-defaults} | stopped: ${err:-no SUMMARY} |"
  fi
done

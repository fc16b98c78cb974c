#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
# The shipped scenes with the OPENMP forms (-sf omp -pk omp 2): each runs, and the SUMMARY of a
# strike (broken bonds, fragments, the times of the breaks) is the plain run's. Needs $LMP and a
# LAMMPS with the OPENMP package (skipped, exit 0, without it).
set -euo pipefail
: "${LMP:?LMP is not set (source build/lammps.env)}"
inputs=$(cd "$(dirname "${BASH_SOURCE[0]}")/../../inputs" && pwd)
if ! "$LMP" -h 2>/dev/null | sed -n '/^Installed packages:/,/^List of/p' | grep -qw OPENMP; then
  echo "skipped: this LAMMPS has no OPENMP package"
  exit 0
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail=0
# the scene, its short-run variables, and whether its SUMMARY must match the plain run's
while read -r scene compare args; do
  [ -n "$scene" ] || continue
  rm -rf plain omp
  summary() {    # $1: tag; the rest: extra lmp arguments
    local tag=$1; shift
    mkdir -p "$tag" && cd "$tag"
    # shellcheck disable=SC2086
    if ! OMP_NUM_THREADS=2 "$LMP" -in "$inputs/$scene" -var frames 0 $args "$@" -log log.txt \
        -screen none >out.txt 2>&1; then
      echo "FAIL $scene ($tag): $(grep -h '^ERROR' log.txt out.txt | head -n 1)" >&2
      cd ..; return 1
    fi
    # the outcome fields, without the timings
    grep -h '^SUMMARY' -- */log.lammps log.txt 2>/dev/null | head -n 1 \
      | sed -E 's/ (wall_s|sim_s_per_wall_s|[a-z_]*per_cpu_s) [^ ]+//g'
    cd ..
  }
  omp=$(summary omp -sf omp -pk omp 2) || { fail=1; continue; }
  if [ "$compare" = yes ]; then
    plain=$(summary plain) || { fail=1; continue; }
    if [ "$plain" != "$omp" ]; then
      echo "FAIL $scene: the omp run's SUMMARY differs from the plain run's" >&2
      echo "  plain: $plain" >&2
      echo "  omp:   $omp" >&2
      fail=1; continue
    fi
  fi
  echo "ok $scene${omp:+: ${omp:0:110}}"
done <<'SCENES'
fig12.in yes
fig15_lego_wall.in yes -var t_strike 0.05
fig14_hexa_wall.in no -var t_strike 0.02
dry_stone_wall.in no -var t_settle 0.002 -var t_strike 0.002
ground_slope_stick_slip.in no
own/arch.in no
SCENES
exit $fail

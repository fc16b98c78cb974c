#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
# The /kk bond styles on KOKKOS's OpenMP back-end against the /omp ones (doc/accelerated.md,
# "KOKKOS"): the same LAMMPS (tools/setup.sh --kokkos, LMP_KOKKOS), the same scene
# (tools/bench/bonds.in), N threads each, run in turn REPS times; prints the Bond section of each
# run's timing breakdown and the ratio /kk over /omp of each pair of neighbouring runs. The two
# forms run in separate runs: under KOKKOS (-k on) the plain and /omp cement styles cannot run in
# this LAMMPS (its FixBondHistory reads a host bond list KOKKOS leaves unset), so the /omp runs are
# plain LAMMPS runs (-sf omp) of the same binary. LAMMPS's own bond_style harmonic (harmonic/omp
# against harmonic/kk) is the reference: what KOKKOS's atomic force additions cost on this CPU.
# Then pair_style bumper against LAMMPS's pair_style soft on the same pairs (Pair section)
# and fix ground (Modify section), on the lattices of tools/bench/contacts.in.
# With RT=1 (root: chrt) each LAMMPS process is raised to SCHED_FIFO once its log has begun (its
# threads, made later, inherit it), so that other jobs of a shared machine keep only the kernel's
# 5 % of the cores while it runs.
#   tools/bench/kokkos_vs_omp.sh [N_LATTICE [STEPS [REPS [THREADS]]]]     (defaults 28 200 3 2)
set -euo pipefail
REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
BUILD=${CEMENT_BUILD_DIR:-$REPO/build}
# shellcheck source=/dev/null
source "$BUILD/lammps-intree-kokkos.env"
n=${1:-28} steps=${2:-200} reps=${3:-3} t=${4:-2}
work=$(mktemp -d -p "$BUILD" kk_bench_XXXXXX)
trap 'rm -rf "$work"' EXIT
cp "$REPO/tools/bench/bonds.in" "$REPO/tools/bench/contacts.in" "$work/"
cd "$work"
# the time of a section (Bond, Pair, Modify) in a log's timing breakdown
# one LAMMPS run (the arguments), raised to SCHED_FIFO with RT=1
lmp() {
  if [ "${RT:-0}" != 1 ]; then "$LMP_KOKKOS" "$@" 2>/dev/null; return; fi
  local log=$3 p    # (the arguments begin: -nocite -log FILE)
  rm -f "$log"
  "$LMP_KOKKOS" "$@" 2>/dev/null &
  for _ in $(seq 1 300); do grep -q "^LAMMPS (" "$log" 2>/dev/null && break; sleep 0.05; done
  for p in $(pgrep -f "build/lmp -nocite .*-log $log "); do chrt -a -f -p 10 "$p"; done
  wait $!
}
section_time() { sed -n "s/^$2 *| *[^ ]* *| *\([^ ]*\) .*/\1/p" "$1" | sed -n 1p; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f", b / a }'; }
export OMP_NUM_THREADS=$t OMP_PROC_BIND=false
echo "n $n ($((3 * n * n * n)) bonds), $steps steps, $t threads; Bond section (s):"
for style in harmonic cement_set viscoelastic_damped; do
  omp=${style}_omp kk=${style}_kk
  [ "$style" != harmonic ] || omp=harmonic kk=harmonic    # (the suffix names it)
  for ((r = 1; r <= reps; r++)); do
    lmp -nocite -log omp.log -sf omp -pk omp "$t" -screen none -in bonds.in \
      -var n "$n" -var steps "$steps" -var reps 1 -var styles "$omp"
    lmp -nocite -log kk.log -k on t "$t" -sf kk -screen none -in bonds.in \
      -var n "$n" -var steps "$steps" -var reps 1 -var styles "$kk"
    a=$(section_time omp.log Bond) b=$(section_time kk.log Bond)
    echo "$style: omp $a kk $b ratio $(ratio "$a" "$b")"
  done
done
echo "pair_style bumper and fix ground (tools/bench/contacts.in, n $n), $steps steps, $t threads:"
for contact in soft bumper ground; do
  section=Pair
  [ "$contact" != ground ] || section=Modify
  for ((r = 1; r <= reps; r++)); do
    lmp -nocite -log omp.log -sf omp -pk omp "$t" -screen none -in contacts.in \
      -var n "$n" -var steps "$steps" -var contact "$contact"
    lmp -nocite -log kk.log -k on t "$t" -sf kk -screen none -in contacts.in \
      -var n "$n" -var steps "$steps" -var contact "$contact"
    a=$(section_time omp.log $section) b=$(section_time kk.log $section)
    echo "$contact ($section): omp $a kk $b ratio $(ratio "$a" "$b")"
  done
done

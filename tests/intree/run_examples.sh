#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
# The package built inside LAMMPS (src/CEMENT, tools/setup.sh --in-tree) on the examples of
# examples/PACKAGES/cement. Each example runs on 1 and 2 MPI ranks with the in-tree lmp
# ($LMP_INTREE, no plugin loaded) and with the plugin ($LMP, LAMMPS_PLUGIN_PATH). For each number
# of ranks, its SUMMARY line must be the same from both builds and the same as in the example's
# log of that number of ranks (log.<date>.<name>.g++.<ranks>), and must show the example's
# outcome (expect() below). The /omp forms of lammps-package/OPENMP must be styles of the in-tree lmp.
#
#   tools/setup.sh --in-tree -- tests/intree/run_examples.sh [BUILD]     (ctest: intree.examples)
#   tools/setup.sh --in-tree -- tests/intree/run_examples.sh --write-logs [BUILD]
#        the same, then (re)writes the logs of examples/PACKAGES/cement from the in-tree runs
# BUILD: the plugin's build folder (default $CEMENT_BUILD_DIR, else build/), with lammps.env and
# the lammps-intree.env that tools/setup.sh --in-tree writes.
set -euo pipefail
REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
EXAMPLES=$REPO/examples/PACKAGES/cement
write_logs=0
if [ "${1:-}" = --write-logs ]; then write_logs=1; shift; fi
BUILD=$(cd "${1:-${CEMENT_BUILD_DIR:-$REPO/build}}" && pwd)
# shellcheck source=/dev/null
[ -n "${LMP:-}" ] || source "$BUILD/lammps.env"
[ -f "$BUILD/lammps-intree.env" ] || { echo "no $BUILD/lammps-intree.env: run through tools/setup.sh --in-tree -- $0" >&2; exit 1; }
# shellcheck source=/dev/null
source "$BUILD/lammps-intree.env"
export LAMMPS_PLUGIN_PATH=${LAMMPS_PLUGIN_PATH:-$BUILD} LAMMPS_POTENTIALS=$REPO/potentials OMP_NUM_THREADS=1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
MPIRUN=${MPIRUN:-mpirun}
WORK=$BUILD/intree-examples
rm -rf "$WORK"
fail=0
bad() { echo "FAIL: $*" >&2; fail=1; }

# check LINE CONDITION: an awk condition on the values of LINE, each named by the word before it
# (a/b becomes a_b)
check() {
  local vars=() k v
  while read -r k v; do vars+=(-v "$k=$v"); done < <(awk '{
    for (i = 1; i < NF; i++) { k = $i; gsub(/[^A-Za-z0-9_]/, "_", k); if (k ~ /^[A-Za-z]/) print k, $(i + 1) } }' <<<"$1")
  awk "${vars[@]}" "BEGIN { exit !($2) }"
}
# the outcome each example must show, as conditions on the keys of its SUMMARY line
expect() {
  case "$1" in
    column_strike) echo 'broken_bonds > 0 && fragments >= 2' ;;
    bar_tension) echo 'broken_bonds == 4 && fragments == 2 && largest_pull_N > 0.97 * strength_N && largest_pull_N < 1.03 * strength_N' ;;
    ground_slide) echo 'broken_bonds == 0 && slide_m > 0.95 * coulomb_m && slide_m < 1.05 * coulomb_m && sticking == of' ;;
    bumper_pile) echo 'ledger_error < 1e-4 && friction_J > 0 && ke_J < 1e-5 && top_m > 0.07' ;;
    *) echo 0 ;;
  esac
}

# run KIND NP NAME: one example with the in-tree lmp (KIND intree) or the plugin (KIND plugin) on
# NP ranks, in a folder of its own; prints its SUMMARY line
run() {
  local kind=$1 np=$2 name=$3 dir="$WORK/$1-np$2" lmp=()
  mkdir -p "$dir"
  cp "$EXAMPLES"/in.* "$EXAMPLES"/*.mol "$dir/"
  [ "$np" -eq 1 ] || lmp=("$MPIRUN" -np "$np")
  # the in-tree lmp without the plugin, and with its own liblammps.so (lammps.env's
  # LD_LIBRARY_PATH names the plugin's LAMMPS, whose library has the same name and would be loaded)
  if [ "$kind" = intree ]; then
    lmp+=(env -u LAMMPS_PLUGIN_PATH LD_LIBRARY_PATH="${LMP_INTREE%/*}" "$LMP_INTREE")
  else
    lmp+=("$LMP")
  fi
  if ! (cd "$dir" && "${lmp[@]}" -in "in.$name" -log "log.$name" -screen none >"$name.out" 2>&1); then
    echo "FAIL: $name ($kind, $np ranks) failed: see $dir/log.$name" >&2; return 1
  fi
  # (LAMMPS logs "Loaded N plugins from DIR" for the plugins of LAMMPS_PLUGIN_PATH)
  if [ "$kind" = intree ] && grep -q '^Loaded .* plugins' "$dir/log.$name"; then
    echo "FAIL: $name: the in-tree lmp loaded a plugin ($dir/log.$name)" >&2; return 1
  fi
  if [ "$kind" = plugin ] && ! grep -q '^Loaded 1 plugins' "$dir/log.$name"; then
    echo "FAIL: $name: the plugin was not loaded ($dir/log.$name)" >&2; return 1
  fi
  grep '^SUMMARY ' "$dir/log.$name" || { echo "FAIL: $name ($kind, $np ranks): no SUMMARY in $dir/log.$name" >&2; return 1; }
}

# the /omp forms, installed into src/OPENMP, are styles of the in-tree LAMMPS (LAMMPS's CMake builds
# a foo_omp.cpp when its base style foo.h is registered): each lammps-package/OPENMP/*_omp.h's
# style name is listed by lmp -h
styles=$(env -u LAMMPS_PLUGIN_PATH LD_LIBRARY_PATH="${LMP_INTREE%/*}" "$LMP_INTREE" -h 2>/dev/null \
  | sed -n '/^\* Atom styles:/,$p')
for h in "$REPO"/lammps-package/OPENMP/*_omp.h; do
  style=$(sed -n 's/^[A-Za-z]*Style(\([^,]*\),.*/\1/p' "$h")
  [ -n "$style" ] || { bad "${h##*/}: no ...Style(name, class) line"; continue; }
  grep -q -w -F -- "$style" <<<"$styles" || bad "the in-tree LAMMPS has no style $style (${h##*/} in src/OPENMP)"
done

names=()
for f in "$EXAMPLES"/in.*; do names+=("${f##*/in.}"); done
[ ${#names[@]} -gt 0 ] || { echo "no examples in $EXAMPLES" >&2; exit 1; }
mkdir -p "$WORK"
for name in "${names[@]}"; do
  for np in 1 2; do
    intree=$(run intree "$np" "$name") || { fail=1; continue; }
    plugin=$(run plugin "$np" "$name") || { fail=1; continue; }
    echo "$name, $np ranks, in-tree: $intree"
    [ "$intree" = "$plugin" ] || bad "$name, $np ranks: the in-tree build and the plugin differ
  in-tree: $intree
  plugin:  $plugin"
    cond=$(expect "$name")
    check "$intree" "$cond" || bad "$name, $np ranks: not the expected outcome ($cond)"
    if [ "$write_logs" -eq 1 ]; then
      rm -f "$EXAMPLES"/log.*."$name".g++."$np"
      cp "$WORK/intree-np$np/log.$name" "$EXAMPLES/log.$(date +%-d%b%Y).$name.g++.$np"
      continue
    fi
    logs=("$EXAMPLES"/log.*."$name".g++."$np")
    if [ ! -f "${logs[0]}" ] || [ ${#logs[@]} -ne 1 ]; then
      bad "$name: not exactly one log.<date>.$name.g++.$np in $EXAMPLES (write them: tools/setup.sh --in-tree -- $0 --write-logs)"
      continue
    fi
    logged=$(grep '^SUMMARY ' "${logs[0]}" || true)
    [ "$intree" = "$logged" ] || bad "$name, $np ranks: the outcome differs from ${logs[0]##*/}
  now:    $intree
  logged: $logged
  (if the change is meant, write the logs again: tools/setup.sh --in-tree -- $0 --write-logs)"
  done
done
[ "$fail" -eq 0 ] || exit 1
if [ "$write_logs" -eq 1 ]; then
  echo "${#names[@]} examples on 1 and 2 ranks: the in-tree build and the plugin agree; logs written to $EXAMPLES"
else
  echo "${#names[@]} examples on 1 and 2 ranks: the in-tree build and the plugin agree, as logged"
fi

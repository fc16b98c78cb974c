#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
# tools/setup.sh --kokkos on bad settings, and tools/check-gpu.sh without a GPU: each stops before
# any build with a message naming the setting (and the GPU check skips with exit 0). Uses the
# LAMMPS source of LAMMPS_SOURCE_DIR or the cache, fetches nothing.
set -euo pipefail
REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0

# expect_error WHAT MESSAGE CMD...: CMD exits non-zero and its output has MESSAGE
expect_error() {
  local what=$1 msg=$2 rc=0
  shift 2
  "$@" >"$tmp/out" 2>&1 || rc=$?
  if [ "$rc" -eq 0 ]; then echo "FAIL: $what: exit 0" >&2; fail=1
  elif ! grep -q -F -- "$msg" "$tmp/out"; then
    echo "FAIL: $what: no '$msg' in:" >&2; cat "$tmp/out" >&2; fail=1
  else echo "ok: $what: $(grep -F -- "$msg" "$tmp/out" | head -n 1)"; fi
}

mkdir -p "$tmp/empty"
expect_error "KOKKOS_BACKEND=hip" "KOKKOS_BACKEND=hip is not supported; choose openmp or cuda" \
  env KOKKOS_BACKEND=hip bash "$REPO/tools/setup.sh" --kokkos
expect_error "KOKKOS_DIR missing" "KOKKOS_DIR=$tmp/none does not exist" \
  env KOKKOS_DIR="$tmp/none" bash "$REPO/tools/setup.sh" --kokkos
expect_error "KOKKOS_DIR not a Kokkos" "$tmp/empty has no lib*/cmake/Kokkos/KokkosConfig.cmake" \
  env KOKKOS_DIR="$tmp/empty" bash "$REPO/tools/setup.sh" --kokkos
expect_error "unknown argument" "allowed: --fetch-only, --in-tree [-- CMD ...], --kokkos [-- CMD ...]" \
  bash "$REPO/tools/setup.sh" --kokos

# check-gpu.sh: no nvidia-smi on PATH, then one that finds no device (as nvidia-smi does on a
# machine without a GPU, exit 6 "No devices were found"); PATH holds only the tools the script
# needs, so that a real nvidia-smi (a machine with a GPU) is never found here
mkdir -p "$tmp/nobin" "$tmp/bin"
for t in bash dirname grep; do
  ln -s "$(command -v "$t")" "$tmp/nobin/$t"; ln -s "$(command -v "$t")" "$tmp/bin/$t"
done
printf '#!/bin/sh\necho "No devices were found"\nexit 6\n' >"$tmp/bin/nvidia-smi"
chmod +x "$tmp/bin/nvidia-smi"
for path in "$tmp/nobin" "$tmp/bin"; do
  rc=0
  out=$(env PATH="$path" bash "$REPO/tools/check-gpu.sh" 2>&1) || rc=$?
  if [ "$rc" -ne 0 ] || [ "$out" != "check-gpu: skipped: no NVIDIA GPU (nvidia-smi lists none)" ]; then
    echo "FAIL: check-gpu.sh with PATH=$path: exit $rc, '$out'" >&2; fail=1
  else echo "ok: check-gpu.sh with PATH=$path: $out"; fi
done
[ "$fail" -eq 0 ] && echo "setup --kokkos and check-gpu: 6 checks passed"
exit "$fail"

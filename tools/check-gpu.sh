#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
# The KOKKOS forms on an NVIDIA GPU: builds the CUDA back-end configuration
# (KOKKOS_BACKEND=cuda tools/setup.sh --kokkos, Kokkos and LAMMPS cached in their own folders),
# then runs the kokkos-labelled tests (the /kk styles against the plain ones) with it, and the
# benchmark of doc/accelerated.md ("KOKKOS") with the bonds on the GPU (-k on g 1).
#
#   tools/check-gpu.sh      on a machine without an NVIDIA GPU (nvidia-smi lists none): prints
#                           "skipped: no NVIDIA GPU" and exits 0 (nvcc alone is not a GPU)
# Plugin and tests: CEMENT_BUILD_DIR (default build/), made by tools/setup.sh first.
set -euo pipefail
REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${CEMENT_BUILD_DIR:-$REPO/build}

gpus=""
if command -v nvidia-smi >/dev/null 2>&1; then
  gpus=$(nvidia-smi -L 2>/dev/null | grep '^GPU ' || true)
fi
if [ -z "$gpus" ]; then
  echo "check-gpu: skipped: no NVIDIA GPU (nvidia-smi lists none)"
  exit 0
fi
echo "check-gpu: $gpus"
[ -f "$BUILD/lammps.env" ] || bash "$REPO/tools/setup.sh"
KOKKOS_BACKEND=cuda bash "$REPO/tools/setup.sh" --kokkos
cd "$BUILD"
tests=$(ctest -N -L kokkos | sed -n 's/^Total Tests: //p')
if [ "${tests:-0}" -eq 0 ]; then
  echo "check-gpu: FAIL: $BUILD has no kokkos-labelled tests (no /kk styles to compare yet)" >&2
  exit 1
fi
ctest -L kokkos --output-on-failure
# the /kk bond styles on the GPU against the /omp ones on one thread, in one run (tools/bench/bonds.in)
# shellcheck source=/dev/null
source "$BUILD/lammps-intree-kokkos.env"
work=$(mktemp -d -p "$BUILD" gpu_bench_XXXXXX)
n=48
(cd "$work" && "$LMP_KOKKOS" -k on g 1 -sf kk -pk omp 1 -log bench.log -screen none \
   -in "$REPO/tools/bench/bonds.in" -var n $n -var steps 200 -var reps 3 \
   -var styles "cement_set_omp cement_set_kk viscoelastic_damped_omp viscoelastic_damped_kk")
python3 "$REPO/tools/bench/bench.py" "$work/bench.log" Bond cement_set_omp $((3 * n * n * n)) - cement_set_kk
python3 "$REPO/tools/bench/bench.py" "$work/bench.log" Bond viscoelastic_damped_omp $((3 * n * n * n)) - viscoelastic_damped_kk
rm -rf "$work"

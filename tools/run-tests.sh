#!/usr/bin/env bash
# Run every test of lammps-cement (kernels, LAMMPS-driven, MPI, LAMMPS's force-style harness,
# builders, input-script smoke runs). Sets everything up first on a fresh machine.
set -euo pipefail
REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$REPO/tools/setup.sh"
cd "$REPO/build"
ctest --output-on-failure -j "${CTEST_JOBS:-2}" "$@"

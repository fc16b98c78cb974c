#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
# Run every test of lammps-cement (kernels, LAMMPS-driven, MPI, LAMMPS's force-style harness,
# builders, input-script smoke runs). Sets everything up first on a fresh machine.
#   tools/run-tests.sh [ctest args]           against the default LAMMPS (4Jul2026), in build/
#   LAMMPS_CEMENT_LAMMPS=20250204 CEMENT_BUILD_DIR=build-20250204 tools/run-tests.sh
#                                             against LAMMPS 4Feb2025 (Debian stable's)
set -euo pipefail
REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$REPO/tools/setup.sh"
cd "${CEMENT_BUILD_DIR:-$REPO/build}"
ctest --output-on-failure -j "${CTEST_JOBS:-2}" "$@"

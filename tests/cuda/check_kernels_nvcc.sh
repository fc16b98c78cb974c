#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
# Compiles tests/cuda/kernels_device.cu (the kernel functions the /kk styles call, each from a
# __global__ function) as CUDA device code with nvcc, warnings as errors (a host function called
# from device code is only a warning): compile only, no GPU needed. Skipped (77)
# where there is no nvcc (NVCC, else nvcc on PATH, else /usr/local/cuda/bin/nvcc).
#   tests/cuda/check_kernels_nvcc.sh [OUTPUT_FOLDER]
set -euo pipefail
REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
nvcc=${NVCC:-$(command -v nvcc || true)}
[ -n "$nvcc" ] || [ ! -x /usr/local/cuda/bin/nvcc ] || nvcc=/usr/local/cuda/bin/nvcc
if [ -z "$nvcc" ]; then
  echo "skipped: no nvcc (set NVCC, or put CUDA's bin folder on PATH)"
  exit 77
fi
out=${1:-$(mktemp -d)}
mkdir -p "$out"
"$nvcc" --version | sed -n '$p'
# device code for one architecture is enough to check the marks (the oldest this nvcc accepts
# is not needed: any real one compiles the same source)
"$nvcc" -std=c++17 -x cu -c -Werror all-warnings -I "$REPO/lammps-package/kernels" \
  -o "$out/kernels_device.o" "$REPO/tests/cuda/kernels_device.cu"
echo "kernels_device.cu: compiled as device code ($out/kernels_device.o)"

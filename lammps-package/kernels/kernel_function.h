/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   CEMENT package: the mark of a kernel function that the /kk styles call
   on a Kokkos device. Header-only, no LAMMPS, no Kokkos:
     compiled by nvcc (or hipcc):      __host__ __device__ inline
     with Kokkos included before:      KOKKOS_INLINE_FUNCTION
     otherwise (the plain styles,
     the builders, the kernel tests):  inline
   The device compilers come first, so that every translation unit of a
   CUDA build (LAMMPS compiles them all with nvcc) sees the same mark,
   whether it includes Kokkos or not.
------------------------------------------------------------------------- */

#ifndef CEMENT_KERNEL_FUNCTION_H
#define CEMENT_KERNEL_FUNCTION_H

#if defined(__CUDACC__) || defined(__HIPCC__)
#define CEMENT_KERNEL_FUNCTION __host__ __device__ inline
#elif defined(KOKKOS_INLINE_FUNCTION)
#define CEMENT_KERNEL_FUNCTION KOKKOS_INLINE_FUNCTION
#else
#define CEMENT_KERNEL_FUNCTION inline
#endif

#endif

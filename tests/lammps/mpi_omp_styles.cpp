/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// The OPENMP forms on 1 and 2 MPI ranks with 2 threads each: a cemented bar pulled apart
// (bond cement/omp, its breaks across the processors' border) with bumpers with friction
// (pair bumper/omp) resting on fix ground/omp gives the same positions and breaks on 1 and 2
// ranks. Run as `mpirun -np 2`: rank 0 alone first, then both ranks.
#include "cement_test.h"

#include "info.h"

#include <cmath>
#include <string>

using namespace CementTest;

namespace {

std::string scene()
{
  std::string s = "package omp 2\nsuffix omp\nunits si\natom_style bond\natom_modify map array\n"
                  "boundary f f f\nprocessors * 1 1\ncomm_modify vel yes cutoff 2.0\n"
                  "region box block -2 18 -2 4 -2 4\n"
                  "create_box 1 box bond/types 2 extra/bond/per/atom 6 extra/special/per/atom 12\n"
                  "mass 1 1.0\npair_style bumper 1.1\n"
                  "pair_coeff * * 500 1.0 1.0 kt 500 gamma_t 1.0 mu_s 0.6 mu_d 0.5\n"
                  "bond_style cement\n"
                  "bond_coeff 1 zones 500 500 500 set 0.2 0.02 widths relative gamma 0.5\n"
                  "bond_coeff 2 zones 500 500 500 set 0.05 0.01 widths relative gamma 0.5\n"
                  "special_bonds lj/coul 0 1 1\n";
  for (int iz = 0; iz < 2; ++iz)
    for (int iy = 0; iy < 2; ++iy)
      for (int ix = 0; ix < 10; ++ix)
        s += "create_atoms 1 single " + std::to_string(ix) + " " + std::to_string(iy) + " " +
            std::to_string(iz) + ".001 units box\n";
  return s + "region left block -0.1 4.5 -0.1 1.1 -0.1 1.1 units box\n"
             "region right block 4.5 9.1 -0.1 1.1 -0.1 1.1 units box\n"
             "group left region left\ngroup right region right\n"
             "create_bonds many left left 1 0.99 1.01\ncreate_bonds many right right 1 0.99 1.01\n"
             "create_bonds many left right 2 0.99 1.01\n"
             "region e0 block -0.1 0.1 -0.1 1.1 -0.1 1.1 units box\n"
             "region e1 block 8.9 9.1 -0.1 1.1 -0.1 1.1 units box\n"
             "group e0 region e0\ngroup e1 region e1\ngroup inner subtract all e0 e1\n"
             "fix floor inner ground plane z 0 kn 1e3 gamma_n 10 kt 1e3 gamma_t 10 mu_s 0.6 "
             "mu_d 0.5\nfix g inner gravity 9.81 vector 0 0 -1\n"
             "compute nb all cement/breaks\ncompute d all cement/dissipated\n"
             "fix m0 e0 move linear -0.1 0 0\nfix m1 e1 move linear 0.1 0 0\nfix 1 inner nve\n"
             "timestep 1e-3\nthermo 0\nrun 1500 post no\n";
}

}    // namespace

TEST(OmpStylesMPI, SameBarOnOneAndTwoRanks)
{
  if (!LAMMPS_NS::Info::has_package("OPENMP")) GTEST_SKIP() << "LAMMPS without OPENMP";
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  SceneResult serial, parallel;
  run_serial_then_parallel(scene(), {"c_nb", "c_d", "f_floor[5]"}, serial, parallel);
  if (me != 0) return;
  EXPECT_EQ(parallel.nprocs, 2);
  EXPECT_GT(serial.values[0], 0.0);    // the middle broke (2 bonds, the ground holding the bar)
  EXPECT_EQ(parallel.values[0], serial.values[0]);
  EXPECT_LT(max_abs_diff(serial.x, parallel.x), 1e-9);
  for (int m = 1; m < 3; ++m)
    EXPECT_NEAR(parallel.values[m], serial.values[m], 1e-9 * std::fabs(serial.values[m]) + 1e-15);
}

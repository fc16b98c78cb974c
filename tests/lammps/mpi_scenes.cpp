/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// The paper's column scenes (Figures 11, 12, 13) on 2 MPI ranks: the same script
// inputs/column.in and the same assertions as tests/lammps/test_scenes.cpp, the LAMMPS instance
// spread over both ranks (run as `mpirun -np 2`).
#include "column_scene.h"

#include <cstdio>
#include <string>
#include <vector>

using namespace CementTest;

TEST(ScenesMPI, ColumnsFigures11To13TwoRanks)
{
  int nprocs = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  ASSERT_EQ(nprocs, 2);
  const auto f11 = run_column("fig11", "1e-4", "np2");
  const auto f12 = run_column("fig12", "1e-4", "np2");
  const auto f13 = run_column("fig13", "1e-4", "np2");
  std::printf("fragments %g %g %g, broken %g %g %g of %g\n", f11.fragments, f12.fragments,
              f13.fragments, f11.broken, f12.broken, f13.broken, f11.cement_bonds);
  expect_paper_outcomes(f11, f12, f13, "2 ranks");
}

TEST(ScenesMPI, RigidAtomsColumnSameOnOneAndTwoRanks)
{
  // rigid atoms (fix rigid: the bodies on every rank, their masses spread) and the strike's records
  const std::string block =
      std::string("variable out index ") + CEMENT_BINARY_DIR + "/tests/scenes_out/rigid_ranks\n" +
      "variable frames index 0\nvariable builder index " + CEMENT_BINARY_DIR + "/cement-build\n" +
      "variable inputs index " + source_path("inputs") + "\nvariable cement index fig12\n" +
      "variable atoms index rigid\nvariable dt index 1e-4\nvariable t_strike index 0.45\n" +
      "include " + source_path("inputs/column.in") + "\n";
  const std::vector<std::string> formulas = {"c_nb", "v_nfrag", "v_t_first_s", "v_t50_s",
                                             "v_t90_s", "v_energy_error"};
  SceneResult serial, parallel;
  run_serial_then_parallel(block, formulas, serial, parallel);
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me != 0) return;
  ASSERT_EQ(parallel.nprocs, 2);
  std::printf("1 rank: %g broken, %g fragments, breaks %g %g %g s, energy error %g; 2 ranks: %g, "
              "%g, %g %g %g s, %g\n", serial.values[0], serial.values[1], serial.values[2],
              serial.values[3], serial.values[4], serial.values[5], parallel.values[0],
              parallel.values[1], parallel.values[2], parallel.values[3], parallel.values[4],
              parallel.values[5]);
  EXPECT_GT(serial.values[0], 0.0);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(serial.values[k], parallel.values[k]) << formulas[k];
  EXPECT_NEAR(serial.values[5], parallel.values[5], 1e-4);    // sums in another order
}

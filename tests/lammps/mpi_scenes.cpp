// The paper's column scenes (Figures 11, 12, 13) on 2 MPI ranks: the same script
// inputs/column.in and the same assertions as tests/lammps/test_scenes.cpp, the LAMMPS instance
// spread over both ranks (run as `mpirun -np 2`).
#include "column_scene.h"

#include <cstdio>

using namespace CementTest;

TEST(ScenesMPI, ColumnsFigures11To13TwoRanks)
{
  int nprocs = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  ASSERT_EQ(nprocs, 2);
  const auto f11 = run_column("fig11", "5e-5", "np2");
  const auto f12 = run_column("fig12", "5e-5", "np2");
  const auto f13 = run_column("fig13", "5e-5", "np2");
  std::printf("fragments %g %g %g, broken %g %g %g of %g\n", f11.fragments, f12.fragments,
              f13.fragments, f11.broken, f12.broken, f13.broken, f11.cement_bonds);
  expect_paper_outcomes(f11, f12, f13, "2 ranks");
}

/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// Stability at the extremes on 2 MPI ranks: 2500 cement bonds breaking in the same
// step are counted exactly once each, at the same step, on 1 rank and on 2 ranks, with
// newton_bond on and off. The processor boundary is put between the two cemented layers, so
// that every bond straddles it. Run as `mpirun -np 2`: rank 0 first runs the scene alone
// (MPI_COMM_SELF), then both ranks run it together.
#include "cement_test.h"

#include "comm.h"

#include <string>

using namespace CementTest;

namespace {

struct Counts {
  double before = -1, after = -1, later = -1, bonds0 = -1, left_before = -1, left_after = -1;
  int nprocs = 0;
};

// two 50 x 50 layers of unit masses cemented face to face (r0 = 1, r2 = 1.22), pulled apart at
// +-0.5 m/s: the separation 1 + t reaches r2 between steps 219 and 221 (dt = 1 ms)
Counts run_scene(MPI_Comm comm, int newton)
{
  auto *lmp = make_lammps(comm);
  commands(lmp, std::string("newton on ") + (newton ? "on" : "off") + "\n" +
               "units si\natom_style bond\natom_modify map array\nboundary f f f\n"
               "comm_modify vel yes cutoff 3.0\nprocessors 1 1 *\nlattice sc 1.0\n"
               "region box block -1 51 -1 51 -2.5 3.5\n"
               "create_box 1 box bond/types 1 extra/bond/per/atom 1 extra/special/per/atom 1\n"
               "mass 1 1.0\nregion lo block 0 49.5 0 49.5 -0.5 0.4\n"
               "region hi block 0 49.5 0 49.5 0.6 1.5\n"
               "create_atoms 1 region lo\ncreate_atoms 1 region hi\n"
               "group lo region lo\ngroup hi region hi\n"
               "pair_style zero 1.5 nocoeff\npair_coeff * *\n"
               "bond_style cement\nbond_coeff 1 zones 1e-6 1e-6 1e-6 1.0 0.2 0.02\n"
               "special_bonds lj/coul 0 1 1\ncreate_bonds many lo hi 1 0.9 1.1\n"
               "velocity lo set 0 0 -0.5\nvelocity hi set 0 0 0.5\n"
               "compute nb all cement/breaks\ncompute ct all count/type bond\n"
               "fix 1 all nve\ntimestep 0.001\nthermo_style custom step c_nb c_ct[1]\n"
               "run 0 post no");
  Counts c;
  c.nprocs = lmp->comm->nprocs;
  c.left_before = equal(lmp, "c_ct[1]");
  command(lmp, "run 219 post no");
  c.before = equal(lmp, "c_nb");
  command(lmp, "run 2 post no");
  c.after = equal(lmp, "c_nb");
  c.left_after = equal(lmp, "c_ct[1]");
  command(lmp, "run 100 post no");
  c.later = equal(lmp, "c_nb");
  delete lmp;
  return c;
}

}    // namespace

class ExtremesMPI : public ::testing::TestWithParam<int> {};

TEST_P(ExtremesMPI, ThousandsOfSimultaneousBreaksCountedExactlyOnOneAndTwoRanks)
{
  const int newton = GetParam();
  int me, nprocs;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  Counts serial;
  if (me == 0) serial = run_scene(MPI_COMM_SELF, newton);
  MPI_Barrier(MPI_COMM_WORLD);
  const Counts par = run_scene(MPI_COMM_WORLD, newton);
  EXPECT_EQ(par.nprocs, nprocs);
  for (const Counts *c : {&par, static_cast<const Counts *>(&serial)}) {
    if (c == &serial && me != 0) continue;
    const std::string where = (c == &serial) ? "1 rank" : std::to_string(nprocs) + " ranks";
    EXPECT_EQ(c->left_before, 2500.0) << where;
    EXPECT_EQ(c->before, 0.0) << where;
    EXPECT_EQ(c->after, 2500.0) << where;
    EXPECT_EQ(c->left_after, 0.0) << where;
    EXPECT_EQ(c->later, 2500.0) << where;
  }
}

INSTANTIATE_TEST_SUITE_P(NewtonBond, ExtremesMPI, ::testing::Values(1, 0));

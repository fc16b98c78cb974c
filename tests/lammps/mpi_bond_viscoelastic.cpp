/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// bond_style viscoelastic on 1 and 2 MPI ranks: the same trajectory.
// Run as `mpirun -np 2`: rank 0 first runs the scene alone (MPI_COMM_SELF), then both ranks
// run it together; positions are compared atom by atom.
#include "cement_test.h"

#include <cmath>

using namespace CementTest;

namespace {

// a 6x6x6 simple-cubic block of masses, every nearest neighbour linked (damped), shaken
const char *SCENE = R"(
units si
atom_style bond
atom_modify map array
comm_modify vel yes
boundary f f f
lattice sc 1.0
region box block -1 7 -1 7 -1 7
create_box 1 box bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 26
region blk block 0 5.5 0 5.5 0 5.5
create_atoms 1 region blk
mass 1 1.0
pair_style zero 1.2
pair_coeff * *
special_bonds lj/coul 0 1 1
bond_style viscoelastic
bond_coeff 1 500.0 1.0 0.5
create_bonds many all all 1 0.99 1.01
velocity all create 1e23 87287 loop geom
timestep 1e-3
fix 1 all nve
run 500 post no
)";

}    // namespace

TEST(BondViscoelasticMPI, SameTrajectoryOnOneAndTwoRanks)
{
  int me, np;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm_size(MPI_COMM_WORLD, &np);
  ASSERT_EQ(np, 2) << "run this test with mpirun -np 2";
  SceneResult serial, parallel;
  run_serial_then_parallel(SCENE, {}, serial, parallel);
  if (me == 0) {
    EXPECT_EQ(serial.nprocs, 1);
    EXPECT_EQ(parallel.nprocs, 2);
    ASSERT_EQ(serial.x.size(), 216u * 3);
    EXPECT_LT(max_abs_diff(serial.x, parallel.x), 1e-10);
    double maxmove = 0.0;
    for (double c : serial.x) maxmove = std::max(maxmove, std::fabs(c - std::round(c)));
    EXPECT_GT(maxmove, 1e-3);    // the block did move
  }
}

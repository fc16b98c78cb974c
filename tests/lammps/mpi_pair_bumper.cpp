/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// pair_style bumper on 1 and 2 MPI ranks: the same trajectory.
// Run as `mpirun -np 2`: rank 0 first runs the scene alone (MPI_COMM_SELF), then both ranks
// run it together; positions are compared atom by atom.
#include "cement_test.h"

#include "comm.h"

#include <cmath>

using namespace CementTest;

namespace {

// the jiggled, periodic block of two types (two_type_block(), cement_test.h), every neighbour
// pair overlapping, shaken, damped bumpers
const char *SCENE = R"(
pair_style bumper 1.4
pair_coeff 1 1 800.0 1.1 2.0
pair_coeff 2 2 500.0 1.2 4.0 1.3
velocity all create 1e23 87287 loop geom
timestep 1e-3
fix 1 all nve
run 500 post no
)";

}    // namespace

TEST(PairBumperMPI, SameTrajectoryOnOneAndTwoRanks)
{
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  for (const auto &r : block_on_one_and_two_ranks(SCENE, {"pe"}))
    if (me == 0) {
      const double pe_serial = r.serial.values[0], pe_parallel = r.parallel.values[0];
      EXPECT_GT(pe_serial, 1.0);    // the bumpers are at work
      EXPECT_NEAR(pe_parallel, pe_serial, 1e-9 * pe_serial) << "newton " << r.newton;
    }
}

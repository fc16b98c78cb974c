/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// pair_style bumper with friction on 1 and 2 MPI ranks: the same trajectory and the same ledger
//. The friction history of a pair lives in fix NEIGH_HISTORY and must follow its
// atoms across processors and neighbour-list rebuilds. Run as `mpirun -np 2`: rank 0 first runs
// the scene alone (MPI_COMM_SELF), then both ranks run it together.
#include "cement_test.h"

#include <cmath>

using namespace CementTest;

namespace {

// the jiggled, periodic block of two types (two_type_block(), cement_test.h), shaken, bumpers
// with friction (mixed between the types); pairs cross the boundaries and the processors'
// border, the lists are rebuilt every 10 steps, atoms migrate
const char *SCENE = R"(
pair_style bumper 1.4
pair_coeff 1 1 800.0 1.1 2.0 kt 600.0 gamma_t 1.0 mu_s 0.6 mu_d 0.4
pair_coeff 2 2 500.0 1.2 4.0 1.3 kt 400.0 gamma_t 2.0 mu_s 0.4 mu_d 0.3
neigh_modify every 10 delay 0 check no
velocity all create 3e23 87287 loop geom
compute d all cement/dissipated
timestep 1e-3
fix 1 all nve
thermo 0
run 500 post no
)";

}    // namespace

TEST(PairBumperFrictionMPI, SameTrajectoryAndLedgerOnOneAndTwoRanks)
{
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  for (const auto &r : block_on_one_and_two_ranks(SCENE, {"pe", "c_d", "c_d[5]"}))
    if (me == 0) {
      const auto &serial = r.serial.values, &parallel = r.parallel.values;
      for (int m = 0; m < 3; ++m)
        EXPECT_NEAR(parallel[m], serial[m], 1e-9 * std::fabs(serial[m]))
            << "value " << m << ", newton " << r.newton;
      EXPECT_GT(serial[0], 1.0);                   // the bumpers are at work
      EXPECT_GT(serial[2], 0.05 * serial[1]);      // and slide
    }
}

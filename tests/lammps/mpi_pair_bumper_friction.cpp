// pair_style bumper with friction on 1 and 2 MPI ranks: the same trajectory and the same ledger
// (issue 14). The friction history of a pair lives in fix NEIGH_HISTORY and must follow its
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
  int me, np;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm_size(MPI_COMM_WORLD, &np);
  ASSERT_EQ(np, 2) << "run this test with mpirun -np 2";
  for (const char *newton : {"on", "off"}) {
    SceneResult serial, parallel;
    run_serial_then_parallel(two_type_block(newton) + SCENE, {"pe", "c_d", "c_d[5]"}, serial,
                             parallel);
    if (me == 0) {
      EXPECT_EQ(serial.nprocs, 1);
      EXPECT_EQ(parallel.nprocs, 2);
      ASSERT_EQ(serial.x.size(), 216u * 3);
      EXPECT_LT(max_abs_diff(serial.x, parallel.x), 1e-10) << "newton " << newton;
      for (int m = 0; m < 3; ++m)
        EXPECT_NEAR(parallel.values[m], serial.values[m], 1e-9 * std::fabs(serial.values[m]))
            << "value " << m << ", newton " << newton;
      EXPECT_GT(serial.values[0], 1.0);                      // the bumpers are at work
      EXPECT_GT(serial.values[2], 0.05 * serial.values[1]);    // and slide
    }
  }
}

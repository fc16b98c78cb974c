// pair_style bumper on 1 and 2 MPI ranks: the same trajectory (issue 4).
// Run as `mpirun -np 2`: rank 0 first runs the scene alone (MPI_COMM_SELF), then both ranks
// run it together; positions are compared atom by atom.
#include "cement_test.h"

#include "comm.h"

#include <cmath>

using namespace CementTest;

namespace {

// a jiggled 6x6x6 block of masses of two types, every neighbour pair overlapping, shaken,
// damped bumpers; periodic, so that pairs also cross the boundaries
const char *SCENE = R"(
units si
atom_style atomic
atom_modify map array
comm_modify vel yes
newton ${newton}
boundary p p p
lattice sc 1.0
region box block 0 6 0 6 0 6
create_box 2 box
region blk block 0 6 0 6 0 6
create_atoms 1 region blk
set type 1 type/fraction 2 0.4 1234
displace_atoms all random 0.1 0.1 0.1 4321 units box
mass 1 1.0
mass 2 2.0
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
  int me, np;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm_size(MPI_COMM_WORLD, &np);
  ASSERT_EQ(np, 2) << "run this test with mpirun -np 2";
  for (const char *newton : {"on", "off"}) {
    SceneResult serial, parallel;
    run_serial_then_parallel(std::string("variable newton string ") + newton + "\n" + SCENE, {"pe"},
                             serial, parallel);
    if (me == 0) {
      EXPECT_EQ(serial.nprocs, 1);
      EXPECT_EQ(parallel.nprocs, 2);
      ASSERT_EQ(serial.x.size(), 216u * 3);
      EXPECT_LT(max_abs_diff(serial.x, parallel.x), 1e-10) << "newton " << newton;
      const double pe_serial = serial.values[0], pe_parallel = parallel.values[0];
      EXPECT_GT(pe_serial, 1.0);    // the bumpers are at work
      EXPECT_NEAR(pe_parallel, pe_serial, 1e-9 * pe_serial);
    }
  }
}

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

std::vector<double> run_scene(MPI_Comm comm, const char *newton, int &nprocs, double &pe)
{
  auto *lmp = make_lammps(comm);
  command(lmp, std::string("variable newton string ") + newton);
  commands(lmp, SCENE);
  nprocs = lmp->comm->nprocs;
  pe = equal(lmp, "pe");
  auto x = gather(lmp, "x");
  delete lmp;
  return x;
}

}    // namespace

TEST(PairBumperMPI, SameTrajectoryOnOneAndTwoRanks)
{
  int me, np;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm_size(MPI_COMM_WORLD, &np);
  ASSERT_EQ(np, 2) << "run this test with mpirun -np 2";
  for (const char *newton : {"on", "off"}) {
    std::vector<double> serial;
    int nserial = 0, nparallel = 0;
    double pe_serial = 0.0, pe_parallel = 0.0;
    if (me == 0) serial = run_scene(MPI_COMM_SELF, newton, nserial, pe_serial);
    MPI_Barrier(MPI_COMM_WORLD);
    const auto parallel = run_scene(MPI_COMM_WORLD, newton, nparallel, pe_parallel);
    if (me == 0) {
      EXPECT_EQ(nserial, 1);
      EXPECT_EQ(nparallel, 2);
      ASSERT_EQ(serial.size(), parallel.size());
      ASSERT_EQ(serial.size(), 216u * 3);
      double maxdiff = 0.0;
      for (size_t i = 0; i < serial.size(); ++i)
        maxdiff = std::max(maxdiff, std::fabs(serial[i] - parallel[i]));
      EXPECT_LT(maxdiff, 1e-10) << "newton " << newton;
      EXPECT_GT(pe_serial, 1.0);    // the bumpers are at work
      EXPECT_NEAR(pe_parallel, pe_serial, 1e-9 * pe_serial);
    }
  }
}

// bond_style viscoelastic on 1 and 2 MPI ranks: the same trajectory (issue 2).
// Run as `mpirun -np 2`: rank 0 first runs the scene alone (MPI_COMM_SELF), then both ranks
// run it together; positions are compared atom by atom.
#include "cement_test.h"

#include "comm.h"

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

std::vector<double> run_scene(MPI_Comm comm, int &nprocs)
{
  auto *lmp = make_lammps(comm);
  commands(lmp, SCENE);
  nprocs = lmp->comm->nprocs;
  auto x = gather(lmp, "x");
  delete lmp;
  return x;
}

}    // namespace

TEST(BondViscoelasticMPI, SameTrajectoryOnOneAndTwoRanks)
{
  int me, np;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm_size(MPI_COMM_WORLD, &np);
  ASSERT_EQ(np, 2) << "run this test with mpirun -np 2";
  std::vector<double> serial;
  int nserial = 0, nparallel = 0;
  if (me == 0) serial = run_scene(MPI_COMM_SELF, nserial);
  MPI_Barrier(MPI_COMM_WORLD);
  const auto parallel = run_scene(MPI_COMM_WORLD, nparallel);
  if (me == 0) {
    EXPECT_EQ(nserial, 1);
    EXPECT_EQ(nparallel, 2);
    ASSERT_EQ(serial.size(), parallel.size());
    ASSERT_EQ(serial.size(), 216u * 3);
    double maxdiff = 0.0, maxmove = 0.0;
    for (size_t i = 0; i < serial.size(); ++i) {
      maxdiff = std::max(maxdiff, std::fabs(serial[i] - parallel[i]));
      maxmove = std::max(maxmove, std::fabs(serial[i] - std::round(serial[i])));
    }
    EXPECT_LT(maxdiff, 1e-10);
    EXPECT_GT(maxmove, 1e-3);    // the block did move
  }
}

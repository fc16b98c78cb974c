/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// pair_style bumper with friction on 1 and 2 MPI ranks: the same trajectory and the same
// ledger, and restart files written and read on 2 ranks. The friction history of a pair lives in
// fix NEIGH_HISTORY and must follow its atoms across processors and neighbour-list rebuilds.
// Run as `mpirun -np 2`: rank 0 first runs the scene alone (MPI_COMM_SELF), then both ranks run
// it together.
#include "cement_test.h"

#include "comm.h"

#include <cmath>
#include <cstdio>
#include <unistd.h>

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

TEST(PairBumperFrictionMPI, RestartOnTwoRanksKeepsTheSpringsBetweenRanks)
{
  // the pressed block of the 1-rank restart test (pressed_friction_block()) on 2 ranks, written
  // by the write_restart command after a run and read back on 2 ranks: the history of the pairs
  // across the processors' border and the box's faces comes back with them, so the forces and
  // the energy are those of a run 0 without the file, on the same 2 ranks (with LAMMPS's own
  // write_restart of the history fix, pe was 647.33 J against 650.97 J)
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  int id = me ? 0 : ::getpid();    // one file name for both ranks
  MPI_Bcast(&id, 1, MPI_INT, 0, MPI_COMM_WORLD);
  const std::string file = "/tmp/cement-friction-mpi-" + std::to_string(id) + ".restart";
  for (const char *newton : {"on", "off"}) {
    const std::string block = std::string("newton ") + newton + "\n" + pressed_friction_block();
    auto *lmp = make_lammps(MPI_COMM_WORLD);
    commands(lmp, block + "run 200 post no\nrun 0 post no");
    const double pe = equal(lmp, "pe");
    const auto f = gather(lmp, "f");
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    commands(lmp, block + "run 200 post no\nwrite_restart " + file);
    delete lmp;
    lmp = make_lammps(MPI_COMM_WORLD);
    commands(lmp, std::string("newton ") + newton + "\nread_restart " + file +
                      "\ncomm_modify vel yes\nspecial_bonds lj/coul 0 1 1\ntimestep 1e-3\n"
                      "fix 1 all nve\nneighbor 0.3 bin\nthermo 0\nrun 0 post no");
    EXPECT_EQ(lmp->comm->nprocs, 2);
    EXPECT_NEAR(equal(lmp, "pe"), pe, 1e-12 * std::fabs(pe)) << "newton " << newton;
    EXPECT_LT(max_abs_diff(f, gather(lmp, "f")), 1e-10) << "newton " << newton;
    delete lmp;
    MPI_Barrier(MPI_COMM_WORLD);
    if (me == 0) std::remove(file.c_str());
  }
}

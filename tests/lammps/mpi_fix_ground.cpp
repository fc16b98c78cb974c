/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// fix ground on 1 and 2 MPI ranks: sliders that cross the processor boundary carry
// their friction history with them and stop where the serial run stops, v0^2 / (2 mu_d g).
// Run as `mpirun -np 2`: rank 0 first runs the scene alone (MPI_COMM_SELF), then both ranks
// run it together.
#include "cement_test.h"

#include "comm.h"

#include <cmath>
#include <cstdio>
#include <string>

using namespace CementTest;

namespace {

// four sliders launched along +x or -x across x = 0 (the boundary between the two ranks'
// halves with `processors 2 1 1`); atom 2 crosses at the end of its slide, slowly, where the
// tangential spring (kt v dt < mu_d Fn) and so the migrated history decide the motion (a
// history lost on migration makes the test fail); the run is split in two runs
const char *SCENE = R"(
units si
atom_style atomic
atom_modify map array
boundary p p f
processors * 1 1
region box block -2 2 -1 1 -1 1
create_box 1 box
mass 1 1.0
create_atoms 1 single -0.20 -0.6 1e-6 units box
create_atoms 1 single -0.40 -0.2 1e-6 units box
create_atoms 1 single  0.10  0.2 1e-6 units box
create_atoms 1 single  0.25  0.6 1e-6 units box
fix g all gravity 9.81 vector 0 0 -1
fix floor all ground plane z 0 kn 1e5 gamma_n 632 kt 1e4 gamma_t 20 mu_s 0.6 mu_d 0.5
fix 1 all nve
timestep 1e-4
run 2000 post no
velocity all set 2 0 0
set atom 3 vx -1.5
set atom 4 vx -2.5
run 2500 post no
run 3500 post no
)";

}    // namespace

TEST(FixGroundMPI, SlidersCrossingRanksStopAtTheSerialDistance)
{
  int me, np;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm_size(MPI_COMM_WORLD, &np);
  ASSERT_EQ(np, 2) << "run this test with mpirun -np 2";
  SceneResult r1, r2;
  run_serial_then_parallel(SCENE, {"f_floor[5]"}, r1, r2);
  if (me == 0) {
    EXPECT_EQ(r1.nprocs, 1);
    EXPECT_EQ(r2.nprocs, 2);
    const auto &serial = r1.x, &parallel = r2.x;
    const double fs = r1.values[0], fp = r2.values[0];
    ASSERT_EQ(serial.size(), 12u);
    ASSERT_EQ(parallel.size(), 12u);
    const double x0[4] = {-0.20, -0.40, 0.10, 0.25}, v0[4] = {2.0, 2.0, -1.5, -2.5};
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(parallel[3 * i], serial[3 * i], 1e-12) << "atom " << i + 1;
      EXPECT_NEAR(parallel[3 * i + 2], serial[3 * i + 2], 1e-12) << "atom " << i + 1;
      // every slider crossed x = 0 and stopped after v0^2 / (2 mu_d g)
      EXPECT_LT(x0[i] * parallel[3 * i], 0.0) << "atom " << i + 1 << " did not cross";
      const double d = std::fabs(parallel[3 * i] - x0[i]);
      const double expect = v0[i] * v0[i] / (2 * 0.5 * 9.81);
      EXPECT_NEAR(d, expect, 0.01 * expect) << "atom " << i + 1;
    }
    EXPECT_NEAR(fp, fs, 1e-10 * fs);
  }
}

TEST(FixGroundMPI, SerialRestartMidSlideContinuesOnTwoRanks)
{
  // a restart written mid-slide by one rank, read by two: the per-atom history is spread over
  // the ranks by read_restart and the slide goes on exactly as in the serial run
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  const std::string restart = std::string(CEMENT_BINARY_DIR) + "/mpi_fix_ground.restart";
  std::string scene = SCENE;
  const auto cut = scene.find("run 3500 post no");
  ASSERT_NE(cut, std::string::npos);
  const std::string first = scene.substr(0, cut);
  const std::string fixes =
      "fix g all gravity 9.81 vector 0 0 -1\n"
      "fix floor all ground plane z 0 kn 1e5 gamma_n 632 kt 1e4 gamma_t 20 mu_s 0.6 mu_d 0.5\n"
      "fix 1 all nve\n";
  std::vector<double> serial;
  double fs = 0;
  if (me == 0) {
    auto *lmp = make_lammps(MPI_COMM_SELF);
    commands(lmp, first);
    command(lmp, "write_restart " + restart);
    command(lmp, "run 3500 post no");
    serial = gather(lmp, "x");
    fs = equal(lmp, "f_floor[5]");
    delete lmp;
  }
  MPI_Barrier(MPI_COMM_WORLD);
  auto *lmp = make_lammps(MPI_COMM_WORLD);
  commands(lmp, "processors * 1 1\nread_restart " + restart + "\n" + fixes + "run 3500 post no");
  const int nprocs = lmp->comm->nprocs;
  const auto parallel = gather(lmp, "x");
  const double fp = equal(lmp, "f_floor[5]");
  delete lmp;
  if (me == 0) {
    EXPECT_EQ(nprocs, 2);
    ASSERT_EQ(serial.size(), parallel.size());
    for (size_t i = 0; i < serial.size(); ++i) EXPECT_NEAR(parallel[i], serial[i], 1e-12) << i;
    EXPECT_NEAR(fp, fs, 1e-10 * fs);
    std::remove(restart.c_str());
  }
}

TEST(FixGroundMPI, FrictionLedgerNeverDecreasesAndSlidesSurviveSetupsOnTwoRanks)
{
  // on two ranks: the friction ledger (summed over the ranks) never decreases, and a
  // run's set-up counts the sliders as sliding, as the step before it did
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  std::string scene = SCENE;
  const auto cut = scene.find("run 2500 post no");
  ASSERT_NE(cut, std::string::npos);
  scene = scene.substr(0, cut) +
      "variable fr equal f_floor[5]\nfix vfr all vector 1 v_fr\nrun 1500 post no\n"
      "variable stick_end equal $(f_floor[2])\nvariable contact_end equal $(f_floor[1])\n"
      "run 0 post no\n";
  auto *lmp = make_lammps(MPI_COMM_WORLD);
  commands(lmp, scene);
  const int nprocs = lmp->comm->nprocs;
  double lo = 0.0;
  for (int i = 2; i <= 1501; ++i)
    lo = std::min(lo, equal(lmp, "f_vfr[" + std::to_string(i) + "]") -
                          equal(lmp, "f_vfr[" + std::to_string(i - 1) + "]"));
  const double stick_end = equal(lmp, "v_stick_end"), stick_setup = equal(lmp, "f_floor[2]");
  const double contact = equal(lmp, "f_floor[1]"), friction = equal(lmp, "f_floor[5]");
  delete lmp;
  if (me == 0) {
    EXPECT_EQ(nprocs, 2);
    EXPECT_GE(lo, 0.0);
    EXPECT_GT(friction, 1.0);
    EXPECT_EQ(contact, 4.0);
    EXPECT_EQ(stick_end, 0.0);       // all four still sliding at the end of the run
    EXPECT_EQ(stick_setup, 0.0);     // and at the set-up of the next
  }
}

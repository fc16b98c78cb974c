/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// compute cement/dissipated on 1 and 2 MPI ranks: the same ledger, link by link and
// pair by pair counted once whatever the ranks and the newton setting.
// Run as `mpirun -np 2`: rank 0 first runs the scene alone (MPI_COMM_SELF), then both ranks
// run it together.
#include "cement_test.h"

#include <cmath>
#include <cstdio>
#include <string>

using namespace CementTest;

namespace {

// a jiggled, shaken 4x4x3 block, periodic along x and y, dropped on the ground with gravity:
// damped links between neighbours, damped bumpers (halved between linked masses), fix ground
// with friction. Links and bumpers cross the periodic boundaries and the boundary between the
// ranks; the links stretch beyond the pair cutoff, so the ghost cutoff is set for them.
const char *SCENE = R"(
units si
atom_style bond
atom_modify map array
newton ${newton}
boundary p p f
processors * * 1
lattice sc 1.0
region box block 0 4 0 4 -1 5
create_box 1 box bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 30
region blk block 0 4 0 4 0.5 3.2
create_atoms 1 region blk
mass 1 1.0
displace_atoms all random 0.05 0.05 0.05 4321 units box
comm_modify vel yes cutoff 2.0
bond_style viscoelastic
bond_coeff 1 200.0 1.0 1.0
pair_style bumper 1.2
pair_coeff 1 1 800.0 1.1 2.0
special_bonds lj 0 1 1
create_bonds many all all 1 0.85 1.15
special_bonds lj 0.5 1 1
velocity all create 1e23 87287 loop geom
fix g all gravity 9.81 vector 0 0 -1
fix_modify g energy yes
fix floor all ground plane z 0 kn 1e4 gamma_n 10 kt 1e4 gamma_t 10 mu_s 0.5 mu_d 0.4
fix_modify floor energy yes
fix 1 all nve
compute d all cement/dissipated
variable led equal ke+pe+c_d
timestep 1e-3
thermo_style custom step ke pe c_d
run 0 post no
variable e0 equal ${led}
run 800 post no
)";

}    // namespace

TEST(ComputeCementDissipatedMPI, SameLedgerOnOneAndTwoRanks)
{
  int me, np;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm_size(MPI_COMM_WORLD, &np);
  ASSERT_EQ(np, 2) << "run this test with mpirun -np 2";
  const std::vector<std::string> formulas = {"c_d[2]", "c_d[3]", "c_d[4]", "c_d", "v_led-v_e0",
                                             "v_e0"};
  std::vector<double> by_newton[2];
  for (int newton = 0; newton < 2; ++newton) {
    SceneResult serial, parallel;
    run_serial_then_parallel(std::string("variable newton string ") + (newton ? "on" : "off") +
                                 "\n" + SCENE,
                             formulas, serial, parallel);
    if (me == 0) {
      EXPECT_EQ(serial.nprocs, 1);
      EXPECT_EQ(parallel.nprocs, 2);
      const auto &s = serial.values, &p = parallel.values;
      for (int k = 0; k < 3; ++k) {
        EXPECT_GT(s[k], 0.01 * s[3]) << "share " << k + 2 << " did not work";
        EXPECT_NEAR(p[k], s[k], 1e-10 * s[k]) << "share " << k + 2 << ", newton " << newton;
      }
      EXPECT_NEAR(p[3], s[0] + s[1] + s[2], 1e-10 * s[3]);
      // the ledger closes (measured: 0.58 J of 1350 J at the end of the run, 4.3e-4)
      EXPECT_LT(std::fabs(s[4]), 2e-3 * s[5]);
      EXPECT_LT(std::fabs(p[4]), 2e-3 * s[5]);
      by_newton[newton] = s;
      std::fprintf(stderr,
                   "newton %d: dissipated links %.10g bumpers %.10g ground %.10g; ledger error "
                   "at the end %.3g of %.6g J\n",
                   newton, s[0], s[1], s[2], s[4], s[5]);
    }
  }
  if (me == 0)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(by_newton[0][k], by_newton[1][k], 1e-10 * by_newton[1][k]);
}

/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// fix dt/advisor gives the same limit and the same limiting atom on 1 and 2 MPI ranks.
#include "cement_test.h"


#include <cmath>
#include <string>

using namespace CementTest;

namespace {
const char *SCENE = R"(
units si
atom_style bond
atom_modify map array
boundary f f f
lattice sc 1.0
region box block -1 9 -1 5 -1 5
create_box 2 box bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 26
region blk block 0 7.5 0 3.5 0 3.5
create_atoms 1 region blk
region light block 3.9 4.1 1.9 2.1 1.9 2.1
set region light type 2
mass 1 1.0
mass 2 0.01
pair_style zero 1.2
pair_coeff * *
special_bonds lj/coul 0 1 1
bond_style viscoelastic
bond_coeff 1 500.0 1.0
create_bonds many all all 1 0.99 1.01
fix adv all dt/advisor
thermo_style custom step f_adv f_adv[3]
run 0 post no
)";

// the same block with dashpots on the links (gamma 5) and ghost velocities
std::string damped_scene()
{
  std::string s = SCENE;
  const std::string from = "bond_coeff 1 500.0 1.0\n";
  s.replace(s.find(from), from.size(), "bond_coeff 1 500.0 1.0 5.0\ncomm_modify vel yes\n");
  return s;
}

}    // namespace

TEST(FixDtAdvisorMPI, SameLimitOnOneAndTwoRanks)
{
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  SceneResult serial, parallel;
  run_serial_then_parallel(SCENE, {"f_adv"}, serial, parallel);
  if (me == 0) {
    EXPECT_EQ(parallel.nprocs, 2);
    EXPECT_DOUBLE_EQ(serial.values[0], parallel.values[0]);
    // the light interior atom limits (whatever its ID on either run): 6 links of k = 500 to unit masses, m = 0.01
    EXPECT_NEAR(serial.values[0], 2.0 / std::sqrt(6 * 500 / 0.01 + 6 * 500 / std::sqrt(0.01)), 1e-12);
  }
}

TEST(FixDtAdvisorMPI, DampedLimitTheSameOnOneAndTwoRanks)
{
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  SceneResult serial, parallel;
  run_serial_then_parallel(damped_scene(), {"f_adv", "f_adv[6]", "f_adv[2]"}, serial, parallel);
  if (me == 0) {
    EXPECT_EQ(parallel.nprocs, 2);
    // the damping rate by power iteration, started from a vector made from the atom IDs, which
    // create_atoms gives in another order on 2 ranks: the same to the iteration's accuracy
    EXPECT_NEAR(serial.values[0], parallel.values[0], 1e-4 * serial.values[0]);
    EXPECT_NEAR(serial.values[1], parallel.values[1], 1e-4 * serial.values[1]);
    EXPECT_DOUBLE_EQ(serial.values[2], parallel.values[2]);
    // damped: below the undamped limit; the rate at most the Gershgorin bound of the light atom
    const double w2 = 6 * 500 / 0.01 + 6 * 500 / std::sqrt(0.01);
    const double c_bound = 6 * 5 / 0.01 + 6 * 5 / std::sqrt(0.01);
    EXPECT_LT(serial.values[0], 2.0 / std::sqrt(w2));
    EXPECT_GT(serial.values[1], 0.0);
    EXPECT_LE(serial.values[1], c_bound);
  }
}

/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// LAMMPS-driven tests of compute cement/selfweight against the statics of a truss: three masses
// of 10 g, A and C on a frictionless ground 4 cm apart, B 2 cm above their middle, cement bonds
// A-B and C-B (struts at 45 degrees) and the tie A-C. B's weight W = m g loads the struts with
// W / (2 sin 45) each and the tie with W / (2 tan 45) = W / 2 in tension; the ground's
// frictionless contact gives A and C no horizontal support, so the tie alone holds them.
#include "cement_test.h"

#include "gtest/gtest.h"

#include <cmath>
#include <string>

using namespace CementTest;

namespace {

const double MASS = 0.01, G = 9.81;
const double TIE_TENSION = 0.5 * MASS * G;    // W / (2 tan 45)

// the truss with the tie's strength S (k2 = 1000 N/m, z2 = 2 S / k2), at rest under gravity,
// the compute defined and evaluated at a run 0
std::string truss(double strength)
{
  const double k = 1000.0;
  return "units si\natom_style bond\natom_modify map array\nboundary f f f\n"
         "region box block -0.05 0.09 -0.05 0.05 -0.01 0.05\n"
         "create_box 1 box bond/types 2 extra/bond/per/atom 4 extra/special/per/atom 6\n"
         "mass 1 " + num(MASS) + "\n"
         "create_atoms 1 single 0.00 0 0.00\ncreate_atoms 1 single 0.04 0 0.00\n"
         "create_atoms 1 single 0.02 0 0.02\n"
         "bond_style cement\n"
         "bond_coeff 1 zones " + num(k) + " " + num(k) + " " + num(k) + " " +
         num(std::sqrt(2.0) * 0.02) + " 0.002 0.0002\n"
         "bond_coeff 2 zones " + num(k) + " " + num(k) + " " + num(k) + " 0.04 " +
         num(2.0 * strength / k) + " 0.0002\n"
         "create_bonds single/bond 1 1 3\ncreate_bonds single/bond 1 2 3\n"
         "create_bonds single/bond 2 1 2\n"
         "pair_style zero 0.05\npair_coeff * *\n"
         "fix floor all ground plane z 0.0 kn 5000\n"
         "fix weight all gravity " + num(G) + " vector 0 0 -1\n"
         "fix nve all nve\ntimestep 1e-5\n"
         "compute sw all cement/selfweight ground floor support 0.001 tol 1e-12\n"
         "compute nb all cement/breaks\n"
         "thermo_style custom step c_sw c_sw[2] c_sw[3] c_nb\n"
         "run 0 post no\n";
}

class ComputeCementSelfweight : public LammpsTest {};

}    // namespace

// the tie's load at equilibrium is the truss's W / 2, to the solve's tolerance, and it holds
TEST_F(ComputeCementSelfweight, TrussTieCarriesHalfTheWeight)
{
  commands(truss(1.0));
  EXPECT_NEAR(equal("c_sw[3]"), TIE_TENSION / 1.0, 1e-6 * TIE_TENSION);
  EXPECT_EQ(equal("c_sw"), 0.0);
  EXPECT_EQ(equal("c_sw[2]"), 0.0);
  EXPECT_EQ(equal("c_sw[4]"), 3.0);    // the cement bonds checked
  EXPECT_EQ(equal("c_sw[8]"), 2.0);    // A and C on the ground
}

// weaker than W / 2: the tie will not hold its static load (the WARNING's text:
// tools.test_large_wall_scene), and it breaks under the load applied slowly (heavy air)
TEST_F(ComputeCementSelfweight, WeakTieWillNotHold)
{
  commands(truss(0.8 * TIE_TENSION));
  EXPECT_EQ(equal("c_sw"), 1.0);
  EXPECT_EQ(equal("c_sw[2]"), 0.0);
  EXPECT_NEAR(equal("c_sw[3]"), 1.0 / 0.8, 1e-6);
  commands("fix air all viscous 0.5\nrun 20000 post no");
  EXPECT_EQ(equal("c_nb"), 1.0);
}

// between W / 2 and W: it holds the load applied slowly, not the load applied at once: released
// from rest without damping, the truss swings beyond its static sag and the tie breaks. The
// factor 2 of the check is a one-degree-of-freedom structure's: this truss's tie overshoots to
// 3.3 times its static extension (measured: its modes add up, and A and C leave the ground), so
// a tie at 2.2 W / 2 is not flagged and still breaks; at 4 W / 2 it holds
TEST_F(ComputeCementSelfweight, SuddenLoadBreaksWhatTheStaticLoadDoesNot)
{
  commands(truss(1.4 * TIE_TENSION));
  EXPECT_EQ(equal("c_sw"), 0.0);
  EXPECT_EQ(equal("c_sw[2]"), 1.0);
  commands("run 5000 post no");
  EXPECT_EQ(equal("c_nb"), 1.0);

  restart_instance();
  commands(truss(2.2 * TIE_TENSION));
  EXPECT_EQ(equal("c_sw"), 0.0);
  EXPECT_EQ(equal("c_sw[2]"), 0.0);
  commands("run 5000 post no");
  EXPECT_EQ(equal("c_nb"), 1.0);

  restart_instance();
  commands(truss(4.0 * TIE_TENSION));
  commands("run 5000 post no");
  EXPECT_EQ(equal("c_nb"), 0.0);
}

// the same answer with newton_bond off, and on 2 ranks (ghost values by forward and reverse
// communication): the tie at W / 2
TEST(ComputeCementSelfweightRanks, SameOnOneAndTwoRanksNewtonOnAndOff)
{
  for (const char *newton : {"on", "off"})
    for (int np : {1, 2}) {
      std::string out;
      const std::string input = std::string("newton on ") + newton + "\n" + truss(1.0) +
          "print \"TIE ratio $(c_sw[3]:%.10g) fail $(c_sw) checked $(c_sw[4])\"\n";
      ASSERT_EQ(run_lmp(input, out, "", np), 0) << out;
      SCOPED_TRACE(std::string("newton_bond ") + newton + ", ranks " + std::to_string(np));
      const size_t at = out.find("TIE ratio ");
      ASSERT_NE(at, std::string::npos) << out;
      EXPECT_NEAR(std::stod(out.substr(at + 10)), TIE_TENSION, 1e-6 * TIE_TENSION);
      EXPECT_NE(out.find("fail 0 checked 3"), std::string::npos) << out;
    }
}

/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// Stability at the extremes: behaviour asserted, never timing.
//   - stiffnesses 1e-3 .. 1e9 N/m and masses 1e-6 .. 1 kg in one scene, at the advisor's timestep
//   - zero-length links, coincident masses
//   - an impact at 1000 m/s
//   - 2500 bonds breaking in the same step, counted exactly (2 ranks: mpi_extremes.cpp)
//   - 1e6 steps of an undamped atom, energy drift bounded
//   - never a NaN: above the stable limit, a LAMMPS error naming the atom and the cause
#include "cement_test.h"

#include "gmock/gmock.h"

#include <cmath>
#include <string>
#include <vector>

using namespace CementTest;
using ::testing::HasSubstr;

namespace {

// a chain of 10 masses alternating 1 kg and 1e-6 kg, linked (viscoelastic, undamped) with
// stiffnesses 1e-3, 1e-1, ..., 1e9 N/m (one decade step of 100 each), every link stretched by
// 1e-3 of its rest length 0.1 m
std::string extreme_chain()
{
  std::string s = "units si\natom_style bond\natom_modify map array\nboundary f f f\n"
                  "region box block -1 2 -1 1 -1 1\n"
                  "create_box 2 box bond/types 7 extra/bond/per/atom 2\n"
                  "mass 1 1.0\nmass 2 1e-6\nbond_style viscoelastic\n";
  for (int b = 1; b <= 7; ++b)
    s += "bond_coeff " + std::to_string(b) + " " + num(std::pow(10.0, -3.0 + 2.0 * (b - 1))) +
        " 0.1\n";
  for (int i = 0; i < 8; ++i)
    s += "create_atoms " + std::to_string(1 + i % 2) + " single " + num(i * 0.1001) + " 0 0\n";
  for (int i = 1; i < 8; ++i)
    s += "create_bonds single/bond " + std::to_string(i) + " " + std::to_string(i) + " " +
        std::to_string(i + 1) + "\n";
  return s;
}

}    // namespace

class Extremes : public LammpsTest {};

TEST_F(Extremes, StiffnessAndMassRangesInOneSceneAreStableAtTheAdvisedStep)
{
  commands(extreme_chain());
  commands("fix adv all dt/advisor check 1\nfix 1 all nve\n"
           "thermo_style custom step pe ke etotal f_adv\nrun 0 post no");
  const double limit = equal("f_adv");
  // the stiffest link (1e9 N/m) between 1 kg and 1e-6 kg: 2 / sqrt(k / m_reduced) at most
  const double two_body = 2.0 / std::sqrt(1e9 / (1e-6 * 1.0 / (1.0 + 1e-6)));
  ASSERT_GT(limit, 0.0);
  EXPECT_LE(limit, two_body * (1 + 1e-12));
  EXPECT_GT(limit, 0.4 * two_body);
  // the softest link (1e-3 N/m, 1e-4 m stretch) pulls its masses with 1e-7 N, next to 1e5 N
  EXPECT_NEAR(equal("fx[1]"), 1e-3 * (0.1001 - 0.1), 1e-3 * 1e-4 * 1e-6);
  EXPECT_NEAR(equal("fx[8]"), -1e9 * (0.1001 - 0.1), 1e9 * 1e-4 * 1e-6);
  // at 0.2 x the limit the stiffest mode has w dt <= 0.4: Verlet's energy oscillates by at most
  // (w dt)^2 / 4 = 4 % of it, and does not drift
  command("timestep " + num(0.2 * limit));
  const double e0 = equal("etotal");
  ASSERT_GT(e0, 0.0);
  double emin = e0, emax = e0;
  for (int block = 0; block < 50; ++block) {
    command("run 1000 post no");
    const double e = equal("etotal");
    ASSERT_TRUE(std::isfinite(e));
    emin = std::min(emin, e);
    emax = std::max(emax, e);
  }
  EXPECT_LT(emax - e0, 0.04 * e0);
  EXPECT_LT(e0 - emin, 0.04 * e0);
  EXPECT_TRUE(std::isfinite(equal("x[2]+x[8]+vx[2]+vx[8]")));
}

TEST_F(Extremes, AboveTheLimitTheRunStopsWithAnErrorNamingTheAtom)
{
  commands(extreme_chain());
  commands("fix adv all dt/advisor check 1\nfix 1 all nve\nrun 0 post no");
  const double limit = equal("f_adv");
  command("timestep " + num(3.0 * limit));
  const std::string err = error_of("run 20000 post no");
  EXPECT_THAT(err, HasSubstr("Atom "));
  EXPECT_THAT(err, HasSubstr("the run cannot go on"));
}

TEST_F(Extremes, ZeroLengthLinksOscillateThroughZero)
{
  // two 1 kg masses 0.1 m apart on links of rest length 0: they must meet and pass through
  // each other harmonically, x1(t) = -0.05 cos(w t) with w = sqrt(2 k / m)
  for (const std::string law : {"viscoelastic 100.0 0.0", "cement zones 100.0 100.0 100.0 0.0 1.0 0.1"}) {
    restart_instance();
    const std::string style = law.substr(0, law.find(' '));
    commands("units si\natom_style bond\natom_modify map array\nboundary f f f\n"
             "region box block -1 1 -1 1 -1 1\n"
             "create_box 1 box bond/types 1 extra/bond/per/atom 1\nmass 1 1.0\n"
             "create_atoms 1 single -0.05 0 0\ncreate_atoms 1 single 0.05 0 0\n"
             "bond_style " + style + "\nbond_coeff 1 " + law.substr(law.find(' ') + 1) +
             "\ncreate_bonds single/bond 1 1 2\nfix 1 all nve\ntimestep 1e-4\n");
    const double w = std::sqrt(2 * 100.0 / 1.0);
    const int nsteps = 1000;    // 2 nsteps dt = 0.2 s, w t = 2.83 rad
    // the masses meet at w t = pi / 2 (t = 0.111 s): the run goes through it
    command("run " + std::to_string(2 * nsteps) + " post no");
    const double t = 2 * nsteps * 1e-4;
    EXPECT_TRUE(std::isfinite(equal("x[1]"))) << style;
    // the cement's stop zone is empty at r0 = 0, its cohesion tent pulls with slope -k2 up to
    // z2/2 = 0.5 m: the same harmonic motion as the link for |r| < 0.5
    EXPECT_NEAR(equal("x[1]"), -0.05 * std::cos(w * t), 2e-4) << style;
    EXPECT_GT(equal("x[1]"), 0.0) << style << ": the masses must have passed through each other";
  }
}

TEST_F(Extremes, CoincidentMassesGiveFiniteForces)
{
  // two masses at the same point, with a bumper between them and a zero-length link or cement
  // bond: the direction is undefined, the forces must be finite. (Not with bond_style hybrid
  // and fix dt/advisor: LAMMPS 4Feb2025's BondHybrid::copy_svector() runs off svector on a
  // sub-style with single_extra > 0, see doc/benchmarks.md.)
  for (const std::string law :
       {"viscoelastic 100.0 0.0", "cement zones 100.0 100.0 100.0 0.0 0.1 0.01"}) {
    restart_instance();
    const std::string style = law.substr(0, law.find(' '));
    commands("units si\natom_style bond\natom_modify map array\nboundary f f f\n"
             "region box block -1 1 -1 1 -1 1\n"
             "create_box 1 box bond/types 1 extra/bond/per/atom 2\nmass 1 1.0\n"
             "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 0 0 0\n"
             "create_atoms 1 single 0.3 0 0\ncomm_modify vel yes\n"
             "pair_style bumper 0.2\npair_coeff * * 1000.0 0.2 1.0\n"
             "special_bonds lj/coul 0 1 1\n"
             "bond_style " + style + "\nbond_coeff 1 " + law.substr(law.find(' ') + 1) + "\n"
             "create_bonds single/bond 1 1 2\ncreate_bonds single/bond 1 1 3\n"
             "fix 1 all nve\nfix adv all dt/advisor check 1\ntimestep 1e-4\n"
             "thermo_style custom step pe ke f_adv\nrun 0 post no");
    // at r = 0 the central forces between 1 and 2 vanish: only the bond to atom 3 pulls
    EXPECT_NEAR(equal("fx[1]+fx[3]"), 0.0, 1e-9) << style;
    EXPECT_DOUBLE_EQ(equal("fy[1]"), 0.0) << style;
    EXPECT_DOUBLE_EQ(equal("fx[2]"), 0.0) << style;
    EXPECT_GT(equal("f_adv"), 0.0) << style;
    command("run 100 post no");
    for (int i = 1; i <= 3; ++i)
      for (const char *c : {"x", "vx", "fx", "fy", "fz"})
        EXPECT_TRUE(std::isfinite(equal(std::string(c) + "[" + std::to_string(i) + "]")))
            << style << " " << c << "[" << i << "]";
    EXPECT_TRUE(std::isfinite(equal("pe"))) << style;
  }
}

TEST_F(Extremes, ImpactAt1000MetresPerSecond)
{
  // k = 1e11 N/m can store k L^2 / 2 = 5e6 J > 2.5e5 J (the kinetic energy in the centre of
  // mass frame): the masses stop at 2.2 mm overlap and exchange their speeds (equal masses)
  for (const double k : {1e11, 1e9}) {
    restart_instance();
    const double w = std::sqrt(k / 0.5), dt = 2.0 / w / 50;
    commands("units si\natom_style atomic\natom_modify map array\nboundary f f f\n"
             "region box block -0.1 0.4 -0.05 0.05 -0.05 0.05\ncreate_box 1 box\nmass 1 1.0\n"
             "create_atoms 1 single -0.0105 0 0\ncreate_atoms 1 single 0 0 0\n"
             "pair_style bumper 0.01\npair_coeff * * " + num(k) + " 0.01 0.0\n"
             "comm_modify vel yes\nneighbor 0.01 bin\nneigh_modify every 1 delay 0 check yes\n"
             "velocity all set 0 0 0\nset atom 1 vx 1000.0\n"
             "fix 1 all nve\nfix adv all dt/advisor check 1\nthermo_style custom step ke pe\n"
             "timestep " + num(dt) + "\nrun 0 post no");
    const double ke0 = equal("ke");
    command("run " + std::to_string(static_cast<int>((5e-7 + 2 * M_PI / w) / dt)) + " post no");
    EXPECT_NEAR(equal("vx[1]") + equal("vx[2]"), 1000.0, 1e-9 * 1000.0) << k;
    EXPECT_TRUE(std::isfinite(equal("x[1]+x[2]+vx[1]+vx[2]"))) << k;
    EXPECT_DOUBLE_EQ(equal("pe"), 0.0) << k;    // apart again
    if (k > 1e10) {
      EXPECT_NEAR(equal("vx[1]"), 0.0, 1.0);
      EXPECT_NEAR(equal("vx[2]"), 1000.0, 1.0);
      EXPECT_NEAR(equal("ke"), ke0, 1e-3 * ke0);
      EXPECT_LT(equal("x[1]"), equal("x[2]"));
    } else {
      // k = 1e9 N/m stores at most 5e4 J: the bumper cannot stop the impact, the masses go
      // through each other (without a NaN at r = 0) and keep most of their speeds
      EXPECT_GT(equal("x[1]"), equal("x[2]"));
      EXPECT_GT(equal("vx[1]"), equal("vx[2]"));
      EXPECT_LE(equal("ke"), ke0 * (1 + 1e-3));
    }
  }
}

TEST_F(Extremes, ThousandsOfBondsBreakInTheSameStep)
{
  // two 50 x 50 layers of masses cemented face to face (2500 bonds, r0 = 1, r2 = 1.22), pulled
  // apart at +-1 m/s: every bond reaches r2 at the same step and breaks then, for ever
  commands("units si\natom_style bond\natom_modify map array\nboundary f f f\n"
           "comm_modify vel yes cutoff 3.0\nlattice sc 1.0\n"
           "region box block -1 51 -1 51 -2 4\n"
           "create_box 1 box bond/types 1 extra/bond/per/atom 1 extra/special/per/atom 1\n"
           "mass 1 1.0\nregion lo block 0 49.5 0 49.5 -0.5 0.5\nregion hi block 0 49.5 0 49.5 0.5 1.5\n"
           "create_atoms 1 region lo\ncreate_atoms 1 region hi\n"
           "group lo region lo\ngroup hi region hi\n"
           "bond_style cement\nbond_coeff 1 zones 1e-6 1e-6 1e-6 1.0 0.2 0.02\n"
           "pair_style zero 1.5 nocoeff\npair_coeff * *\n"
           "special_bonds lj/coul 0 1 1\ncreate_bonds many lo hi 1 0.9 1.1\n"
           "velocity lo set 0 0 -0.5\nvelocity hi set 0 0 0.5\n"
           "compute nb all cement/breaks\ncompute ct all count/type bond\n"
           "fix 1 all nve\ntimestep 0.001\nthermo_style custom step c_nb c_ct[1]\n"
           "run 0 post no");
  EXPECT_EQ(equal("c_ct[1]"), 2500.0);
  // separation 1 + t (forces 1e-6 N change it by < 1e-9 m): r2 = 1.22 reached at t = 0.22 s
  command("run 219 post no");
  EXPECT_EQ(equal("c_nb"), 0.0);
  EXPECT_EQ(equal("c_ct[1]"), 2500.0);
  command("run 2 post no");
  EXPECT_EQ(equal("c_nb"), 2500.0);
  EXPECT_EQ(equal("c_ct[1]"), 0.0);
  command("run 100 post no");
  EXPECT_EQ(equal("c_nb"), 2500.0);
}

TEST_F(Extremes, MillionStepsOfAnUndampedAtomKeepTheEnergy)
{
  // a tetrahedron of 4 masses on 6 undamped links, spinning and vibrating, 1e6 steps at 1/10 of
  // the advisor's limit: the total energy stays within 1e-3 of its start, with no drift between
  // the first and the last 100,000 steps
  commands("units si\natom_style bond\natom_modify map array\nboundary f f f\n"
           "region box block -10 10 -10 10 -10 10\n"
           "create_box 1 box bond/types 1 extra/bond/per/atom 3\nmass 1 0.01\n"
           "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 0.1 0 0\n"
           "create_atoms 1 single 0.05 0.0866025403784 0\n"
           "create_atoms 1 single 0.05 0.0288675134595 0.0816496580928\n"
           "bond_style viscoelastic\nbond_coeff 1 1000.0 0.1\n"
           "create_bonds single/bond 1 1 2\ncreate_bonds single/bond 1 1 3\n"
           "create_bonds single/bond 1 1 4\ncreate_bonds single/bond 1 2 3\n"
           "create_bonds single/bond 1 2 4\ncreate_bonds single/bond 1 3 4\n"
           "velocity all create 1e20 87287 mom yes rot no\n"
           "set atom 1 vx 0.3\nfix 1 all nve\nfix adv all dt/advisor check 10000\n"
           "thermo_style custom step ke pe etotal f_adv\nthermo 0\nrun 0 post no");
  const double limit = equal("f_adv");
  command("timestep " + num(0.1 * limit));
  const double e0 = equal("etotal");
  ASSERT_GT(e0, 0.0);
  // 1000 samples, one every 1000 steps; the mean energy of the first 100 and of the last 100
  // samples (the oscillation of Verlet averaged out) must agree to 1e-3 (measured: 1.4e-4),
  // the excursion stay within
  // Verlet's bound (w dt)^2 / 4 = 1 % at w dt <= 0.2
  std::vector<double> e;
  for (int block = 0; block < 1000; ++block) {
    command("run 1000 post no");
    e.push_back(equal("etotal"));
    ASSERT_TRUE(std::isfinite(e.back())) << "step " << equal("step");
  }
  EXPECT_EQ(equal("step"), 1000000.0);
  double worst = 0, first = 0, last = 0;
  for (double x : e) worst = std::max(worst, std::fabs(x - e0) / e0);
  for (int i = 0; i < 100; ++i) {
    first += e[i] / 100;
    last += e[e.size() - 1 - i] / 100;
  }
  EXPECT_LT(worst, 0.01);
  EXPECT_LT(std::fabs(last - first) / e0, 1e-3) << "first " << first << " last " << last;
}

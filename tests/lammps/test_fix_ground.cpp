/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// LAMMPS-driven tests of fix ground (SPEC 1.4): the analytic slides, slopes and
// bounces, the energy ledger, restarts, foundations and bad input.
#include "cement_test.h"

#include "fix.h"
#include "ground_step.h"
#include "modify.h"

#include "gmock/gmock.h"

#include <cmath>
#include <cstdio>
#include <string>

using namespace CementTest;
using ::testing::HasSubstr;

namespace {

const double G = 9.81;

// one unit mass a little above the plane z = 0, in a box periodic along x and y
std::string box(const std::string &atom_style = "atomic")
{
  return "units si\natom_style " + atom_style +
      "\natom_modify map array\nboundary p p f\n"
      "region box block -5 5 -1 1 -1 1\ncreate_box 1 box\nmass 1 1.0\n"
      "create_atoms 1 single 0 0 1e-6 units box\n";
}

// gravity g along (gx, 0, gz); the ground with these friction and damping values
std::string ground(double gx, double gz, const std::string &fixargs)
{
  return "fix g all gravity " + num(G) + " vector " + num(gx) + " 0 " + num(gz) +
      "\nfix_modify g energy yes\nfix floor all ground plane z 0 " + fixargs +
      "\nfix_modify floor energy yes\nfix 1 all nve\n";
}

const char *SLIDE_LAW = "kn 1e5 gamma_n 632 kt 1e5 gamma_t 20 mu_s 0.6 mu_d 0.5";
const double MU_S = 0.6, MU_D = 0.5;

}    // namespace

class FixGround : public LammpsTest {};

TEST_F(FixGround, SlidingMassStopsAfterAnalyticDistance)
{
  // v0^2 / (2 mu_d g) = 0.40775 m for v0 = 2 m/s, mu_d = 0.5
  const double v0 = 2.0;
  commands(box() + ground(0, -1, SLIDE_LAW) + "timestep 1e-4\nrun 2000 post no");
  const double x0 = equal("x[1]");
  EXPECT_EQ(equal("f_floor[1]"), 1.0);              // in contact,
  EXPECT_EQ(equal("f_floor[2]"), 1.0);              // at rest: sticking
  EXPECT_NEAR(equal("f_floor[3]"), G, 1e-6 * G);    // carrying its weight
  commands("velocity all set " + num(v0) + " 0 0\nrun 1000 post no");
  EXPECT_EQ(equal("f_floor[2]"), 0.0);    // sliding
  EXPECT_NEAR(equal("f_floor[4]"), MU_D * G, 1e-6);
  command("run 4000 post no");    // stops at t = v0/(mu_d g) = 0.41 s
  EXPECT_EQ(equal("f_floor[2]"), 1.0);
  // stuck, it rings on its tangential spring: |vx| <= mu_d g / sqrt(kt / m)
  EXPECT_LT(std::fabs(equal("vx[1]")), MU_D * G / std::sqrt(1e5));
  const double dist = equal("x[1]") - x0, expect = v0 * v0 / (2 * MU_D * G);
  EXPECT_NEAR(dist, expect, 0.01 * expect);
  EXPECT_NEAR(dist, expect, 1e-3 * expect);    // measured: 7e-5 relative
  // the kinetic energy went into friction (the dashpots only took the small stick phase)
  EXPECT_NEAR(equal("f_floor[5]"), 0.5 * v0 * v0, 0.01 * 0.5 * v0 * v0);
}

TEST_F(FixGround, SlopeSticksWhileTanThetaBelowMuS)
{
  // critically damped contact (gamma = 2 sqrt(k m)) so that settling does not overshoot
  const double theta = std::atan(0.9 * MU_S);
  commands(box() +
           ground(std::sin(theta), -std::cos(theta),
                  "kn 1e5 gamma_n 632 kt 1e5 gamma_t 632 mu_s 0.6 mu_d 0.5") +
           "timestep 1e-4\nrun 3000 post no");
  const double x1 = equal("x[1]");
  command("run 5000 post no");
  EXPECT_EQ(equal("f_floor[2]"), 1.0);
  EXPECT_NEAR(equal("x[1]"), x1, 1e-9);
  EXPECT_NEAR(equal("vx[1]"), 0.0, 1e-9);
  // the stuck spring carries the downhill weight
  EXPECT_NEAR(equal("f_floor[4]"), G * std::sin(theta), 1e-6);
}

TEST_F(FixGround, SlopeSlidesWithAnalyticAcceleration)
{
  for (double ratio : {1.2, 1.5}) {
    restart_instance();
    const double theta = std::atan(ratio * MU_S);
    commands(box() +
             ground(std::sin(theta), -std::cos(theta),
                    "kn 1e5 gamma_n 632 kt 1e5 gamma_t 632 mu_s 0.6 mu_d 0.5") +
             "timestep 1e-4\nrun 2000 post no");
    const double v1 = equal("vx[1]");
    command("run 3000 post no");
    EXPECT_EQ(equal("f_floor[2]"), 0.0);
    const double a = (equal("vx[1]") - v1) / 0.3;
    const double expect = G * (std::sin(theta) - MU_D * std::cos(theta));
    EXPECT_NEAR(a, expect, 0.01 * expect) << "tan(theta) = " << ratio << " mu_s";
    EXPECT_NEAR(a, expect, 1e-4 * expect);
  }
}

namespace {

// The clamped spring-dashpot bounce: delta(t) = (v0/wd) exp(-zeta w0 t) sin(wd t) until the
// force kn delta + gamma delta' first vanishes; the mass leaves with speed -delta'(t*).
double clamped_rebound(double kn, double gamma, double m, double v0)
{
  const double w0 = std::sqrt(kn / m), zeta = gamma / (2 * std::sqrt(kn * m));
  const double wd = w0 * std::sqrt(1 - zeta * zeta), s = zeta * w0;
  auto delta = [&](double t) {
    return v0 / wd * std::exp(-s * t) * std::sin(wd * t);
  };
  auto ddelta = [&](double t) {
    return v0 * std::exp(-s * t) * (std::cos(wd * t) - s / wd * std::sin(wd * t));
  };
  auto force = [&](double t) {
    return kn * delta(t) + gamma * ddelta(t);
  };
  double lo = 0.5 * M_PI / wd, hi = M_PI / wd;    // force > 0 at lo, < 0 at hi
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (force(mid) > 0 ? lo : hi) = mid;
  }
  return -ddelta(0.5 * (lo + hi));
}

}    // namespace

TEST_F(FixGround, BounceLosesTheEnergyTheDampingPredicts)
{
  const double kn = 1e4, m = 1.0, v0 = 1.0;
  for (double zeta : {0.05, 0.2}) {
    restart_instance();
    const double gamma = 2 * zeta * std::sqrt(kn * m);
    commands("units si\natom_style atomic\natom_modify map array\nboundary p p f\n"
             "region box block -1 1 -1 1 -1 1\ncreate_box 1 box\nmass 1 1.0\n"
             "create_atoms 1 single 0 0 0.01 units box\nvelocity all set 0 0 -1\n"
             "fix floor all ground plane z 0 kn 1e4 gamma_n " +
             num(gamma) + "\nfix 1 all nve\ntimestep 1e-5\nrun 6000 post no");
    EXPECT_EQ(equal("f_floor[1]"), 0.0);    // it has left
    const double vout = equal("vz[1]");
    const double expect = clamped_rebound(kn, gamma, m, v0);
    EXPECT_NEAR(vout, expect, 0.002 * expect) << "zeta " << zeta;
    std::fprintf(stderr,
                 "bounce zeta %g: rebound %.6f m/s, clamped analytic %.6f, unclamped %.6f\n", zeta,
                 vout, expect, v0 * std::exp(-M_PI * zeta / std::sqrt(1 - zeta * zeta)));
    // close to, but above, the unclamped restitution exp(-pi zeta / sqrt(1 - zeta^2))
    EXPECT_GT(vout, v0 * std::exp(-M_PI * zeta / std::sqrt(1 - zeta * zeta)));
    // and the loss is booked as damping, not friction
    const double lost = 0.5 * m * (v0 * v0 - vout * vout);
    EXPECT_NEAR(equal("f_floor[6]"), lost, 1e-3 * lost);
    EXPECT_NEAR(equal("f_floor[5]"), 0.0, 1e-3 * lost);
  }
}

TEST_F(FixGround, EnergyLedgerConstantWithFriction)
{
  // thrown onto the ground: bounces, slides, stops; KE + PE + contact + dissipated constant
  commands("units si\natom_style atomic\natom_modify map array\nboundary p p f\n"
           "region box block -5 5 -1 1 -1 1\ncreate_box 1 box\nmass 1 1.0\n"
           "create_atoms 1 single 0 0 0.05 units box\nvelocity all set 1.5 0 0.3\n" +
           ground(0, -1, "kn 1e4 gamma_n 10 kt 1e4 gamma_t 10 mu_s 0.5 mu_d 0.4") +
           "compute ke all ke\nvariable ledger equal c_ke+pe+f_floor[5]+f_floor[6]\n"
           "thermo_style custom step c_ke pe v_ledger\ntimestep 1e-4\nrun 0 post no");
  const double l0 = equal("v_ledger");
  const double erest = -G * 0.0;    // PE of the mass resting at z = 0 (penetration aside)
  const double e0 = l0 - erest;     // what can be dissipated
  double maxdev = 0.0, maxfree = 0.0;
  int nfree = 0;
  for (int k = 0; k < 100; ++k) {
    command("run 100 post no");
    const double dev = std::fabs(equal("v_ledger") - l0);
    maxdev = std::max(maxdev, dev);
    if (equal("f_floor[1]") == 0.0) {
      maxfree = std::max(maxfree, dev);
      ++nfree;
    }
  }
  EXPECT_LT(maxdev, 1e-4 * e0);    // measured: 8e-6, at the deepest point of the first bounce
  // that is velocity-Verlet's bounded |F|^2 dt^2 / (8 m) at full steps, not a drift: between
  // bounces (no contact force) the ledger is back to its start (measured: 4e-8 relative)
  ASSERT_GT(nfree, 10);
  EXPECT_LT(maxfree, 1e-7 * e0);
  // a run where most of the energy went: both channels worked
  EXPECT_GT(equal("f_floor[5]"), 0.3 * e0);
  EXPECT_GT(equal("f_floor[6]"), 0.01 * e0);
  EXPECT_NEAR(equal("f_floor"), equal("pe") - equal("f_g"), 1e-12);
  std::fprintf(stderr, "ledger: max deviation %.3g, between contacts %.3g, of %.6g J\n", maxdev,
               maxfree, e0);
}

TEST_F(FixGround, RestartMidSlideContinuesExactly)
{
  const std::string restart = std::string(CEMENT_BINARY_DIR) + "/fix_ground_slide.restart";
  const std::string fixes = ground(0, -1, SLIDE_LAW);
  commands(box() + fixes +
           "timestep 1e-4\nrun 2000 post no\nvelocity all set 2 0 0\n"
           "run 1000 post no");
  ASSERT_EQ(equal("f_floor[2]"), 0.0);    // mid-slide
  command("write_restart " + restart);
  command("run 1500 post no");
  const double x = equal("x[1]"), vx = equal("vx[1]"), fr = equal("f_floor[5]"),
               dm = equal("f_floor[6]"), e = equal("f_floor");
  restart_instance();
  command("read_restart " + restart);
  commands(fixes + "run 1500 post no");
  EXPECT_DOUBLE_EQ(equal("x[1]"), x);
  EXPECT_DOUBLE_EQ(equal("vx[1]"), vx);
  EXPECT_DOUBLE_EQ(equal("f_floor[5]"), fr);
  EXPECT_DOUBLE_EQ(equal("f_floor[6]"), dm);
  EXPECT_DOUBLE_EQ(equal("f_floor"), e);
  std::remove(restart.c_str());
}

TEST_F(FixGround, RunsInARowAndStartStopMatchOneRun)
{
  commands(box() + ground(0, -1, SLIDE_LAW) +
           "timestep 1e-4\nrun 2000 post no\n"
           "velocity all set 2 0 0\nrun 3000 post no");
  const double x = equal("x[1]"), fr = equal("f_floor[5]");
  restart_instance();
  commands(box() + ground(0, -1, SLIDE_LAW) +
           "timestep 1e-4\nrun 2000 post no\n"
           "velocity all set 2 0 0\n"
           "run 1000 start 2000 stop 5000 post no\nrun 1000 start 2000 stop 5000 post no\n"
           "run 1000 start 2000 stop 5000 post no");
  // a set-up recomputes the force from the stored history without advancing it, but with the
  // full-step velocity in the dashpots: not bit-identical (measured: 7e-8 m of 0.38 m)
  EXPECT_NEAR(equal("x[1]"), x, 1e-6 * x);
  EXPECT_NEAR(equal("f_floor[5]"), fr, 1e-6 * fr);
}

TEST_F(FixGround, HollowSphereHoldsTheMassInside)
{
  // the paper's ground: a mass falling inside the sphere rests at R + m g / kn from its centre
  commands("units si\natom_style atomic\natom_modify map array\nboundary f f f\n"
           "region box block -2 2 -2 2 -2 2\ncreate_box 1 box\nmass 1 1.0\n"
           "create_atoms 1 single 0.001 0 -0.9 units box\n"
           "fix g all gravity 9.81 vector 0 0 -1\n"
           "fix floor all ground sphere 0 0 0 1.0 kn 1e4 gamma_n 200 kt 1e4 gamma_t 200 "
           "mu_s 0.5\nfix 1 all nve\ntimestep 1e-4\nrun 20000 post no");
  const double r = std::sqrt(std::pow(equal("x[1]"), 2) + std::pow(equal("z[1]"), 2));
  EXPECT_NEAR(r, 1.0 + G / 1e4, 1e-6);
  EXPECT_EQ(equal("f_floor[2]"), 1.0);
  EXPECT_NEAR(equal("vz[1]"), 0.0, 1e-6);
}

TEST_F(FixGround, HollowSphereWallSticksBelowMuSSlidesAbove)
{
  // a mass on the inside of the sphere at polar angle theta from the bottom sees a slope of
  // angle theta: it sticks there for tan(theta) <= mu_s, slides down to the bottom above
  for (double ratio : {0.9, 1.2}) {
    restart_instance();
    const double theta = std::atan(ratio * 0.5), r = 1.0 - 1e-6;
    commands("units si\natom_style atomic\natom_modify map array\nboundary f f f\n"
             "region box block -2 2 -2 2 -2 2\ncreate_box 1 box\nmass 1 1.0\n"
             "create_atoms 1 single " +
             num(r * std::sin(theta)) + " 0 " + num(-r * std::cos(theta)) +
             " units box\nfix g all gravity 9.81 vector 0 0 -1\n"
             "fix floor all ground sphere 0 0 0 1.0 kn 1e5 gamma_n 632 kt 1e5 gamma_t 632 "
             "mu_s 0.5 mu_d 0.4\nfix 1 all nve\ntimestep 1e-4\nrun 3000 post no");
    const double x1 = equal("x[1]"), sliding = 1.0 - equal("f_floor[2]");
    command("run 5000 post no");
    if (ratio < 1) {
      EXPECT_EQ(equal("f_floor[2]"), 1.0);
      EXPECT_NEAR(equal("x[1]"), x1, 1e-9);
      // the stuck spring carries the weight along the wall, the normal force the rest
      // (at the angle where it stopped: it crept by ~1e-4 rad, measured 4e-4 N of change)
      EXPECT_NEAR(equal("f_floor[4]"), G * std::sin(theta), 2e-3);
      EXPECT_NEAR(equal("f_floor[3]"), G * std::cos(theta), 2e-3);
    } else {
      EXPECT_EQ(sliding, 1.0);
      EXPECT_LT(equal("x[1]"), x1 - 0.1);    // slid on down towards the bottom
    }
    std::fprintf(stderr, "sphere tan = %g mu_s: x %.6f -> %.6f\n", ratio, x1, equal("x[1]"));
  }
}

TEST_F(FixGround, SideHiIsACeiling)
{
  commands("units si\natom_style atomic\natom_modify map array\nboundary p p f\n"
           "region box block -1 1 -1 1 -1 1\ncreate_box 1 box\nmass 1 1.0\n"
           "create_atoms 1 single 0 0 0.49 units box\nvelocity all set 0 0 1\n"
           "fix floor all ground plane z 0.5 side hi kn 1e4\nfix 1 all nve\ntimestep 1e-5\n"
           "run 5000 post no");
  EXPECT_NEAR(equal("vz[1]"), -1.0, 1e-3);    // elastic: bounced back down
  EXPECT_LT(equal("z[1]"), 0.5);
}

TEST_F(FixGround, FoundationBreaksAtTheCementStrength)
{
  // a 2x2 block of 10 g masses cemented to the ground, pulled up by a slowly rising force:
  // it lets go when the force reaches 4 k2 z2 / 2
  const double k2 = 1000, z2 = 0.01, rate = 10.0;    // N/s on the whole block
  commands("units si\natom_style bond\natom_modify map array\nboundary p p f\n"
           "region box block -1 1 -1 1 -0.1 1\n"
           "create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 6\n"
           "mass 1 0.01\n"
           "create_atoms 1 single 0 0 0 units box\ncreate_atoms 1 single 0.1 0 0 units box\n"
           "create_atoms 1 single 0 0.1 0 units box\ncreate_atoms 1 single 0.1 0.1 0 units box\n"
           "comm_modify vel yes\nbond_style viscoelastic\nbond_coeff 1 1e4 0.1 1.0\n"
           "create_bonds single/bond 1 1 2\ncreate_bonds single/bond 1 3 4\n"
           "create_bonds single/bond 1 1 3\ncreate_bonds single/bond 1 2 4\n"
           "group bottom id 1:4\n"
           "fix floor all ground plane z 0 kn 1e5 kt 1e5 mu_s 0.5 foundation bottom " +
           num(k2) + " 100 " + num(z2) +
           " 0.002\n"
           "variable f equal " +
           num(rate / 4) +
           "*time\nfix pull all addforce 0 0 v_f\n"
           "fix 1 all nve\ntimestep 1e-4\nrun 0 post no");
  EXPECT_EQ(equal("f_floor[8]"), 4.0);
  // the block holds until the pull reaches the top of the cohesion tent (r = z2/2), then runs
  // away and the bonds break at r2 = z2 + z3 a little later
  double fpeak = -1, fbreak = -1;
  for (int k = 0; k < 4000 && fbreak < 0; ++k) {
    command("run 10 pre no post no");
    if (fpeak < 0 && equal("z[1]") > 0.5 * z2) fpeak = 4 * equal("v_f");
    if (equal("f_floor[7]") > 0) fbreak = 4 * equal("v_f");
  }
  ASSERT_GT(fpeak, 0.0);
  ASSERT_GT(fbreak, 0.0);
  EXPECT_EQ(equal("f_floor[7]"), 4.0);    // all four went together
  EXPECT_EQ(equal("f_floor[8]"), 0.0);
  const double strength = 4 * 0.5 * k2 * z2;
  EXPECT_NEAR(fpeak, strength, 0.005 * strength);
  EXPECT_GE(fbreak, fpeak);
  EXPECT_NEAR(fbreak, strength, 0.02 * strength);
  std::fprintf(stderr, "foundation: held up to %.4f N, broke at %.4f N, strength %.4f N\n", fpeak,
               fbreak, strength);
  // broken for ever: pushed back onto its anchor it is not held again
  commands("unfix pull\nvelocity all set 0 0 0\nset group all z 0.0\nrun 100 post no");
  EXPECT_EQ(equal("f_floor[7]"), 4.0);
  EXPECT_EQ(equal("f_floor[8]"), 0.0);
}

TEST_F(FixGround, MinimizeFindsTheStaticPenetration)
{
  // energy m g z + kn z^2 / 2 is least at z = -m g / kn; the ledger does not move
  commands("units si\natom_style atomic\natom_modify map array\nboundary p p f\n"
           "region box block -1 1 -1 1 -1 1\ncreate_box 1 box\nmass 1 1.0\n"
           "create_atoms 1 single 0.2 0 0.001 units box\n"
           // fix gravity does not act in minimizations: the weight as fix addforce
           "fix w all addforce 0 0 " +
           num(-G) +
           "\nfix_modify w energy yes\n"
           "fix floor all ground plane z 0 " +
           std::string(SLIDE_LAW) + "\nfix_modify floor energy yes\nminimize 0 1e-12 1000 10000");
  EXPECT_NEAR(equal("z[1]"), -G / 1e5, 1e-6 * G / 1e5);
  EXPECT_NEAR(equal("x[1]"), 0.2, 1e-12);
  EXPECT_NEAR(equal("pe"), -0.5 * G * G / 1e5, 1e-6 * G * G / 1e5);
  EXPECT_EQ(equal("f_floor[5]"), 0.0);
  EXPECT_EQ(equal("f_floor[6]"), 0.0);
}

TEST_F(FixGround, OutputWorksWithFixAveTime)
{
  commands(box() + ground(0, -1, SLIDE_LAW) +
           "fix av all ave/time 10 10 100 f_floor[1] f_floor[3] f_floor mode scalar\n"
           "timestep 1e-4\nrun 2000 post no");
  EXPECT_EQ(equal("f_av[1]"), 1.0);
  EXPECT_NEAR(equal("f_av[2]"), G, 1e-3);
  EXPECT_NEAR(equal("f_av[3]"), 0.5 * G * G / 1e5, 1e-3 * G * G / 1e5);
}

TEST_F(FixGround, BadInputClearErrors)
{
  const std::string setup = box();
  commands(setup);
  const std::string fix = "fix floor all ground plane z 0 ";
  EXPECT_THAT(error_of(fix + "kn -1"), HasSubstr("kn = -1 is out of range (must be finite and > 0)"));
  EXPECT_THAT(error_of(fix + "kn 0"), HasSubstr("kn = 0 is out of range (must be finite and > 0)"));
  EXPECT_THAT(error_of(fix + "kn 1e4 gamma_n -2"), HasSubstr("gamma_n = -2 is out of range"));
  EXPECT_THAT(error_of(fix + "kn 1e4 kt -5"), HasSubstr("kt = -5 is out of range"));
  EXPECT_THAT(error_of(fix + "kn 1e4 kt 1 gamma_t -1"), HasSubstr("gamma_t = -1 is out of range"));
  EXPECT_THAT(error_of(fix + "kn 1e4 kt 1 mu_s -0.1"), HasSubstr("mu_s = -0.1 is out of range"));
  EXPECT_THAT(error_of(fix + "kn 1e4 kt 1 mu_s 0.6 mu_d 0.7"),
              HasSubstr("mu_d = 0.7 exceeds mu_s = 0.6"));
  EXPECT_THAT(error_of(fix + "kn 1e4 mu_s 0.5"), HasSubstr("mu_s = 0.5 > 0 needs kt > 0"));
  EXPECT_THAT(error_of(fix + "gamma_n 3"), HasSubstr("the keyword kn is required"));
  EXPECT_THAT(error_of(fix + "kn 1e4 bogus 3"), HasSubstr("unknown keyword bogus"));
  EXPECT_THAT(error_of(fix + "kn"), HasSubstr("keyword 'kn' needs a value"));
  EXPECT_THAT(error_of(fix + "kn abc"), HasSubstr("Expected floating point"));
  EXPECT_THAT(error_of("fix floor all ground plane w 0 kn 1"),
              HasSubstr("plane dimension w must be x, y or z"));
  EXPECT_THAT(error_of("fix floor all ground plane z 0 side up kn 1"),
              HasSubstr("side up must be lo or hi"));
  EXPECT_THAT(error_of("fix floor all ground cube 0 kn 1"), HasSubstr("unknown geometry cube"));
  EXPECT_THAT(error_of("fix floor all ground sphere 0 0 0 0 kn 1"),
              HasSubstr("R = 0 is out of range (must be finite and > 0)"));
  EXPECT_THAT(error_of(fix + "kn 1 foundation nobody 1 1 1 1"),
              HasSubstr("foundation group nobody does not exist"));
  EXPECT_THAT(error_of(fix + "kn 1 foundation all 1 1 0 1"),
              HasSubstr("foundation z2 = 0 is out of range (must be finite and > 0)"));
  EXPECT_THAT(error_of(fix + "kn 1 foundation all -1 1 1 1"),
              HasSubstr("foundation k2 = -1 is out of range"));
  // a plane across a periodic axis
  EXPECT_THAT(error_of("fix floor all ground plane x 0 kn 1e4"),
              HasSubstr("plane x lies across a periodic dimension"));
}

TEST(FixGroundLmp, WarnsAboutAtomsStartingInsideTheGround)
{
  std::string out;
  const std::string input = "units si\natom_style atomic\nboundary p p f\n"
                            "region box block -1 1 -1 1 -1 1\ncreate_box 1 box\nmass 1 1.0\n"
                            "create_atoms 1 single 0 0 -0.01 units box\n"
                            "create_atoms 1 single 0.5 0 0.2 units box\n"
                            "fix floor all ground plane z 0 kn 1e4 gamma_n 10\nfix 1 all nve\n"
                            "run 10\nrun 10\n";
  ASSERT_EQ(run_lmp(input, out), 0) << out;
  EXPECT_THAT(out,
              HasSubstr("Fix ground: 1 atoms of group all start inside the ground "
                        "(deepest by 0.01, normal force up to 100)"));
  // once, at the first run only
  EXPECT_EQ(out.find("start inside the ground"), out.rfind("start inside the ground"));
}

TEST(FixGroundLmp, WarnsAboutAnUnstableTimestep)
{
  // kn = 1e4 on 1 kg: 2/sqrt(k/m) = 0.02 s
  std::string out;
  const std::string input = "units si\natom_style atomic\nboundary p p f\n"
                            "region box block -1 1 -1 1 -1 1\ncreate_box 1 box\nmass 1 1.0\n"
                            "create_atoms 1 single 0 0 0.5 units box\n"
                            "fix floor all ground plane z 0 kn 1e4\nfix 1 all nve\n"
                            "timestep 0.01\nrun 1\ntimestep 0.03\nrun 1\n";
  ASSERT_EQ(run_lmp(input, out), 0) << out;
  EXPECT_THAT(out,
              HasSubstr("Fix ground: timestep 0.03 exceeds the stability limit "
                        "2/sqrt(k/m) = 0.02 of a ground spring k = 10000 on the lightest "
                        "mass m = 1"));
  EXPECT_EQ(out.find("exceeds the stability limit"), out.rfind("exceeds the stability limit"));
}

TEST(FixGroundLmp, SideBySideWithFixWallGranExample)
{
  // inputs/ground_slide_vs_wallgran.in: the same slide with fix ground on a point mass and
  // fix wall/gran hooke/history on a non-rotating sphere; both stop at v0^2 / (2 mu g)
  std::string out;
  const std::string input = "include " + source_path("inputs/ground_slide_vs_wallgran.in") + "\n";
  ASSERT_EQ(run_lmp(input, out), 0) << out;
  double dground = 0, dgran = 0, expect = 0;
  const auto pos = out.find("STOP ground");
  ASSERT_NE(pos, std::string::npos) << out;
  ASSERT_EQ(std::sscanf(out.c_str() + pos, "STOP ground %lf wall/gran %lf analytic %lf", &dground,
                        &dgran, &expect),
            3);
  EXPECT_NEAR(dground, expect, 0.01 * expect);
  EXPECT_NEAR(dgran, expect, 0.01 * expect);
}

TEST(FixGroundLmp, SlopeAndFoundationExamples)
{
  std::string out;
  ASSERT_EQ(run_lmp("include " + source_path("inputs/ground_slope_stick_slip.in") + "\n", out), 0)
      << out;
  double xa, xb, ca, cb, a, expect;
  auto pos = out.find("SLOPE stick");
  ASSERT_NE(pos, std::string::npos) << out;
  ASSERT_EQ(std::sscanf(out.c_str() + pos,
                        "SLOPE stick a %lf m b %lf m (creep m g sin / kt: %lf %lf)", &xa, &xb, &ca,
                        &cb),
            4);
  // stuck: crept by the spring stretch (plus the slip of the first touch), no more
  EXPECT_GT(xa, ca);
  EXPECT_LT(xa, 1.05 * ca);
  EXPECT_GT(xb, cb);
  EXPECT_LT(xb, 1.05 * cb);
  pos = out.find("SLOPE slide");
  ASSERT_NE(pos, std::string::npos) << out;
  ASSERT_EQ(std::sscanf(out.c_str() + pos,
                        "SLOPE slide c acceleration %lf m/s^2, analytic g (sin - mu_d cos) = %lf",
                        &a, &expect),
            2);
  EXPECT_NEAR(a, expect, 1e-3 * expect);

  ASSERT_EQ(run_lmp("include " + source_path("inputs/ground_foundation_pull.in") + "\n", out), 0)
      << out;
  double fbreak, strength, nbroken, nhold;
  pos = out.find("FOUNDATION broke");
  ASSERT_NE(pos, std::string::npos) << out;
  ASSERT_EQ(std::sscanf(out.c_str() + pos,
                        "FOUNDATION broke at a pull of %lf N; cement strength 5 k2 z2 / 2 = %lf N",
                        &fbreak, &strength),
            2);
  EXPECT_NEAR(fbreak, strength, 0.02 * strength);
  pos = out.find("FOUNDATION broken");
  ASSERT_NE(pos, std::string::npos) << out;
  ASSERT_EQ(std::sscanf(out.c_str() + pos, "FOUNDATION broken %lf holding %lf", &nbroken, &nhold),
            2);
  EXPECT_EQ(nbroken, 5.0);
  EXPECT_EQ(nhold, 0.0);
}

// ---- the friction ledger never decreases; the stick/slip state survives ----------------------

namespace {

// the smallest step-to-step increment of the fix vector `id` (one value per step) over n steps
double min_increment(LAMMPS_NS::LAMMPS *lmp, const std::string &id, int n)
{
  double lo = 0.0;
  for (int i = 2; i <= n; ++i)
    lo = std::min(lo, equal(lmp, "f_" + id + "[" + std::to_string(i) + "]") -
                          equal(lmp, "f_" + id + "[" + std::to_string(i - 1) + "]"));
  return lo;
}

// largest |f_vec[i] - f_vec[1]|
double max_deviation(LAMMPS_NS::LAMMPS *lmp, const std::string &id, int n)
{
  double dev = 0.0;
  const double first = equal(lmp, "f_" + id + "[1]");
  for (int i = 2; i <= n; ++i)
    dev = std::max(dev, std::fabs(equal(lmp, "f_" + id + "[" + std::to_string(i) + "]") - first));
  return dev;
}

// a unit mass 1 cm above the plane coming down at 0.5 m/s while moving along x at 2 m/s: it
// touches down sliding, bounces, slides and stops; every step of the friction ledger, the
// dashpot ledger and the energy ledger KE + PE + contact + dissipated is kept
std::string touch_down_sliding(const std::string &law)
{
  return "units si\natom_style atomic\natom_modify map array\nboundary p p f\n"
         "region box block -5 5 -1 1 -1 1\ncreate_box 1 box\nmass 1 1.0\n"
         "create_atoms 1 single 0 0 0.01 units box\nvelocity all set 2 0 -0.5\n" +
      ground(0, -1, law) +
      "compute ke all ke\nvariable led equal c_ke+pe+f_floor[5]+f_floor[6]\n"
      "variable fr equal f_floor[5]\nvariable dm equal f_floor[6]\n"
      "fix vfr all vector 1 v_fr\nfix vdm all vector 1 v_dm\nfix vled all vector 1 v_led\n"
      "timestep 1e-4\nrun 6000 post no\n";
}

}    // namespace

TEST_F(FixGround, FrictionLedgerNeverDecreasesWhenTouchingDownSliding)
{
  // an anchor put at -(Ft + gamma_t vt)/kt while sliding would load the spring with the
  // dashpot's force when the mass touches down at 2 m/s, and the friction ledger would book the
  // energy that came out of it again as negative friction
  for (const char *gt : {"20", "632"}) {
    restart_instance();
    commands(touch_down_sliding(std::string("kn 1e5 gamma_n 632 kt 1e5 gamma_t ") + gt +
                                " mu_s 0.6 mu_d 0.5"));
    const double e0 = equal("f_vled[1]");
    const double dfr = min_increment(lmp, "vfr", 6001), ddm = min_increment(lmp, "vdm", 6001);
    const double dev = max_deviation(lmp, "vled", 6001);
    std::fprintf(stderr,
                 "gamma_t %s: friction ledger min increment %.3g J, dashpot ledger min increment "
                 "%.3g J, ledger max deviation %.3g of %.4g J; friction %.6g J, dashpots %.6g J\n",
                 gt, dfr, ddm, dev, e0, equal("f_floor[5]"), equal("f_floor[6]"));
    EXPECT_GE(dfr, 0.0);                   // measured: 0
    EXPECT_GT(ddm, -1e-9 * e0);            // measured: -1.7e-11 J (rounding), 0
    EXPECT_LT(dev, 2e-4 * e0);             // as before the change (velocity-Verlet's |F|^2 dt^2 / 8m)
    EXPECT_GT(equal("f_floor[5]"), 0.5 * e0);    // the slide went into friction
    EXPECT_EQ(equal("f_floor[1]"), 1.0);
    EXPECT_EQ(equal("f_floor[2]"), 1.0);         // and it stopped
  }
}

TEST_F(FixGround, FrictionlessGroundBooksNoFriction)
{
  // mu_s = mu_d = 0 (a spring and dashpot given for the tangent do nothing): the friction
  // ledger is exactly 0 at every step, and the dashpots' ledger closes the energy alone (their
  // integration residue must not leak into the friction)
  for (const char *law : {"kn 1e5 gamma_n 632 kt 1e5 gamma_t 20", "kn 1e5 gamma_n 632",
                          "kn 1e5"}) {
    restart_instance();
    commands(touch_down_sliding(law));
    EXPECT_EQ(equal("max(f_vfr)"), 0.0) << law;
    EXPECT_EQ(equal("min(f_vfr)"), 0.0) << law;
    const double e0 = equal("f_vled[1]");
    EXPECT_LT(max_deviation(lmp, "vled", 6001), 2e-4 * e0) << law;
    // still sliding at 2 m/s: nothing tangential
    EXPECT_NEAR(equal("vx[1]"), 2.0, 1e-12) << law;
  }
  // an elastic bounce: the dashpot ledger holds only velocity-Verlet's rounding where the
  // contact begins and ends (measured: 4.5e-5 J of 2.2 J after two bounces)
  EXPECT_LT(std::fabs(equal("f_floor[6]")), 1e-4);
}

TEST_F(FixGround, SlideStateSurvivesRunsAndRestarts)
{
  // a set-up that decided the state again from the stored spring, which holds mu_d Fn, would
  // count a sliding mass as sticking at every set-up
  const std::string restart = std::string(CEMENT_BINARY_DIR) + "/fix_ground_slide_state.restart";
  for (const char *gt : {"20", "0"}) {
    restart_instance();
    const std::string fixes = ground(0, -1, std::string("kn 1e5 gamma_n 632 kt 1e5 gamma_t ") + gt +
                                                " mu_s 0.6 mu_d 0.5");
    commands(box() + fixes + "timestep 1e-4\nrun 2000 post no\nvelocity all set 2 0 0\n"
             "run 1000 post no");
    ASSERT_EQ(equal("f_floor[2]"), 0.0) << gt;    // sliding
    command("run 0 post no");
    EXPECT_EQ(equal("f_floor[1]"), 1.0) << gt;
    EXPECT_EQ(equal("f_floor[2]"), 0.0) << gt;    // still sliding at the set-up
    EXPECT_NEAR(equal("f_floor[4]"), MU_D * G, 1e-6) << gt;
    command("run 500 post no");
    EXPECT_EQ(equal("f_floor[2]"), 0.0) << gt;
    command("write_restart " + restart);
    const double x = equal("x[1]"), fr = equal("f_floor[5]");
    restart_instance();
    command("read_restart " + restart);
    commands(fixes + "run 0 post no");
    EXPECT_EQ(equal("f_floor[2]"), 0.0) << gt;    // and after a restart
    EXPECT_NEAR(equal("f_floor[4]"), MU_D * G, 1e-6) << gt;
    EXPECT_EQ(equal("x[1]"), x);
    EXPECT_EQ(equal("f_floor[5]"), fr);
    command("run 4000 post no");
    EXPECT_EQ(equal("f_floor[2]"), 1.0) << gt;    // it stops as before
  }
  std::remove(restart.c_str());
}

TEST_F(FixGround, HistoriesFollowTheirMassesThroughDeletionsSortsAndNewAtoms)
{
  // The history is kept only for masses that touch the ground (a row each): sliders, masses
  // that touch down later, atoms deleted mid-slide and atoms created where deleted ones were.
  // Deleting every other slider (delete_atoms moves the last atom into the hole) and sorting
  // every 7 steps must leave every other mass's motion bit for bit as in the run without them,
  // and an atom created afterwards must start with an empty history, not a deleted one's.
  auto scene = [](bool shuffle) {
    std::string s = "units si\natom_style atomic\natom_modify map array sort " +
        std::string(shuffle ? "7 0.5" : "0 0.0") +
        "\nboundary p p f\nregion box block -5 5 -1 1 -1 1\ncreate_box 1 box\nmass 1 1.0\n";
    for (int i = 0; i < 20; ++i)    // sliders, then masses that touch down later
      s += "create_atoms 1 single " + num(-4.5 + 0.45 * i) + " " + num(-0.9 + 0.09 * i) +
          " 1e-6 units box\n";
    for (int i = 0; i < 10; ++i)
      s += "create_atoms 1 single " + num(-4.3 + 0.9 * i) + " 0.5 " + num(0.05 + 0.01 * i) +
          " units box\n";
    s += "group sliders id 1:20\ngroup odd id 1:19:2\n" + ground(0, -1, SLIDE_LAW) +
        "timestep 1e-4\nrun 2000 post no\nvariable vx atom 0.5+0.1*id\n"
        "velocity sliders set v_vx 0 0\nrun 1000 post no\n";
    if (shuffle) s += "delete_atoms group odd compress no\n";
    s += "create_atoms 1 single -4.5 -0.9 1e-6 units box\n"
         "create_atoms 1 single 0.45 0.1 1e-6 units box\nrun 3000 post no\n";
    return s;
  };
  commands(scene(false));
  std::vector<double> plain;
  for (int id = 1; id <= 32; ++id)
    if (id > 20 || id % 2 == 0)
      for (const char *c : {"x", "y", "z", "vx"})
        plain.push_back(equal(std::string(c) + "[" + std::to_string(id) + "]"));
  restart_instance();
  commands(scene(true));
  ASSERT_EQ(equal("count(all)"), 22.0);
  size_t k = 0;
  for (int id = 1; id <= 32; ++id)
    if (id > 20 || id % 2 == 0)
      for (const char *c : {"x", "y", "z", "vx"})
        EXPECT_EQ(equal(std::string(c) + "[" + std::to_string(id) + "]"), plain[k++])
            << c << " of atom " << id;
  // the later masses touched down, the new atoms slid nowhere (they started at rest)
  EXPECT_LT(equal("z[25]"), 1e-3);
  EXPECT_NEAR(equal("x[31]"), -4.5, 1e-9);
  EXPECT_NEAR(equal("x[32]"), 0.45, 1e-9);
}

TEST_F(FixGround, KeepsHistoriesOnlyForTheMassesThatTouch)
{
  // a block of 12,000 masses standing on its bottom layer of 400: the fix's memory follows
  // the 400 (and a reserve of rows), not the 12,000
  commands("units si\natom_style atomic\natom_modify map array\nboundary p p f\n"
           "lattice sc 0.1\nregion box block 0 20 0 20 -1 31\ncreate_box 1 box\n"
           "region block block 0 20 0 20 0 29.5\ncreate_atoms 1 region block\nmass 1 1.0\n"
           "displace_atoms all move 0 0 -1e-6 units box\n"
           "fix floor all ground plane z 0 kn 1e5\nfix 1 all nve\ntimestep 1e-4\nrun 0 post no");
  ASSERT_EQ(equal("count(all)"), 12000.0);
  EXPECT_EQ(equal("f_floor[1]"), 400.0);
  const double bytes = lmp->modify->get_fix_by_id("floor")->memory_usage();
  const double dense = 12000.0 * CementKernel::GH_NHIST * sizeof(double);
  EXPECT_LT(bytes, 0.25 * dense) << bytes << " bytes";
  EXPECT_GT(bytes, 400.0 * CementKernel::GH_NHIST * sizeof(double)) << bytes << " bytes";
}

TEST_F(FixGround, RestartChecksTheGroundAndKeepsFoundations)
{
  const std::string restart = std::string(CEMENT_BINARY_DIR) + "/fix_ground_checks.restart";
  const std::string law = "kn 1e5 kt 1e5 mu_s 0.5";
  // a 2-atom row on the ground, one of them cemented
  const std::string scene = "units si\natom_style atomic\natom_modify map array\nboundary p p f\n"
                            "region box block -1 1 -1 1 -0.1 1\ncreate_box 1 box\nmass 1 0.01\n"
                            "create_atoms 1 single 0 0 0 units box\n"
                            "create_atoms 1 single 0.5 0 0 units box\ngroup one id 1\n"
                            "fix 1 all nve\ntimestep 1e-4\n";
  commands(scene + "fix floor all ground plane z 0 " + law + "\nrun 10 post no\nwrite_restart " +
           restart);
  // the same ground: fine; another: an error naming both
  restart_instance();
  commands("read_restart " + restart + "\nfix floor all ground plane z 0 " + law +
           "\nrun 0 post no");
  EXPECT_EQ(equal("f_floor[8]"), 0.0);
  restart_instance();
  command("read_restart " + restart);
  EXPECT_THAT(error_of("fix floor all ground plane z 0.1 " + law),
              HasSubstr("the restart file holds the contacts of the ground 'plane z 0 side lo', "
                        "this command defines 'plane z 0.1 side lo'"));
  // foundations asked for after a restart without them: anchored where the atoms are
  restart_instance();
  commands("read_restart " + restart + "\nfix floor all ground plane z 0 " + law +
           " foundation one 1000 100 0.01 0.002\nrun 0 post no\nwrite_restart " + restart);
  EXPECT_EQ(equal("f_floor[8]"), 1.0);
  // and kept by the next restart; dropping them is an error
  restart_instance();
  command("read_restart " + restart);
  EXPECT_THAT(error_of("fix floor all ground plane z 0 " + law),
              HasSubstr("the restart file holds foundations (1 holding, 0 broken), this command "
                        "has no 'foundation' keyword"));
  restart_instance();
  commands("read_restart " + restart + "\nfix floor all ground plane z 0 " + law +
           " foundation one 1000 100 0.01 0.002\nrun 0 post no");
  EXPECT_EQ(equal("f_floor[8]"), 1.0);
  std::remove(restart.c_str());
}

TEST_F(FixGround, FoundationsMustTouchTheGroundAndBelongToTheFixGroup)
{
  const std::string scene = "units si\natom_style atomic\natom_modify map array\nboundary p p f\n"
                            "region box block -1 1 -1 1 -0.1 1\ncreate_box 1 box\nmass 1 0.01\n"
                            "create_atoms 1 single 0 0 0 units box\n"
                            "create_atoms 1 single 0.5 0 0.3 units box\ngroup low id 1\n"
                            "group high id 2\nfix 1 all nve\n";
  commands(scene);
  EXPECT_THAT(error_of("fix floor high ground plane z 0 kn 1e4 foundation all 100 100 0.01 0\n"),
              HasSubstr("1 atoms of the foundation group all are not in the fix group high"));
  restart_instance();
  commands(scene);
  EXPECT_THAT(error_of("fix floor all ground plane z 0 kn 1e4 foundation high 100 100 0.01 0\n"
                       "run 0 post no"),
              HasSubstr("none of the 1 anchored atoms of the foundation group high touches the "
                        "ground: the nearest is 0.3 from it, farther than the cohesion width "
                        "z2 = 0.01"));
}

TEST(FixGroundLmp, WarnsAboutFoundationsOffTheGround)
{
  std::string out;
  const std::string input = "units si\natom_style atomic\nboundary p p f\n"
                            "region box block -1 1 -1 1 -0.1 1\ncreate_box 1 box\nmass 1 0.01\n"
                            "create_atoms 1 single 0 0 0 units box\n"
                            "create_atoms 1 single 0.5 0 0.3 units box\n"
                            "fix floor all ground plane z 0 kn 1e4 foundation all 100 100 0.01 0\n"
                            "fix 1 all nve\nrun 0\n";
  ASSERT_EQ(run_lmp(input, out), 0) << out;
  EXPECT_THAT(out, HasSubstr("Fix ground: 1 of the 2 atoms of the foundation group all do not "
                             "touch the ground (up to 0.3 from it, farther than the cohesion "
                             "width z2 = 0.01)"));
}

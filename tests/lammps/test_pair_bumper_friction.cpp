/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// LAMMPS-driven tests of pair_style bumper's dry friction: the ground's contact law
// (kernels/ground_contact.h) between two masses, with its history in fix NEIGH_HISTORY.
// Analytic checks (a slider stopping after v0^2 / (2 mu_d g), a block on an incline that sticks
// below tan(theta) = mu_s and slides above it with g (sin theta - mu_d cos theta)), the ledger,
// newton on/off, restart, data file, mixing, single() against compute(), bad input.
#include "cement_test.h"

#include "atom.h"
#include "fix.h"
#include "force.h"
#include "modify.h"
#include "pair.h"

#include "gmock/gmock.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <unistd.h>

using namespace CementTest;
using ::testing::HasSubstr;

namespace {

const double G = 9.81;
const double MU_S = 0.5, MU_D = 0.4;

// A slider (type 2, unit mass, in group `slider`, atom n^2 + 1) resting on a plate of n x n
// masses (type 1, spacing 0.01 m, centred under it, never integrated; n = 1: one plate mass at
// the origin) through bumpers of threshold L = 1000 sharing its weight m g / n^2 each: every
// contact normal stays within (d + 0.01 n) / L of the vertical over a slide of d (5e-5 rad
// here), the slider moves on a sphere of radius L, so that the plate is flat for it to 1e-4, the
// friction is the sum of mu_d N_i = mu_d m g (g_eff = g), and the centripetal correction to the
// normal load, v^2 / L, is below 3e-5 g.
std::string slider_on_plate(double v0, const std::string &newton = "on", int n = 1)
{
  const double k = 1e5 / (n * n), gamma = 300.0 / (n * n), L = 1000.0;
  const double delta = G / (n * n * k);    // the overlap at rest under m g / n^2
  std::string s = "units si\natom_style atomic\natom_modify map array\nnewton " + newton +
      "\nboundary f f f\ncomm_modify vel yes\nregion box block -1500 1500 -1500 1500 -1500 1500\n"
      "create_box 2 box\n";
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      s += "create_atoms 1 single " + num(0.01 * (i - 0.5 * (n - 1))) + " " +
          num(0.01 * (j - 0.5 * (n - 1))) + " 0 units box\n";
  return s + "create_atoms 2 single 0 0 " + num(L - delta) + " units box\nmass * 1.0\n"
      "group slider type 2\npair_style bumper 1000.5\npair_coeff * * " + num(k) + " 1000.0 " +
      num(gamma) + " kt " + num(k) + " gamma_t " + num(gamma) + " mu_s " + num(MU_S) +
      " mu_d " + num(MU_D) + "\nneigh_modify exclude type 1 1\nneigh_modify exclude type 2 2\n"
      "fix g slider gravity " + num(G) + " vector 0 0 -1\nfix_modify g energy yes\n"
      "fix 1 slider nve\ntimestep 1e-4\nvelocity slider set " + num(v0) + " 0 0 units box\n";
}

// A block of 2x2 atoms (type 2, unit masses, one rigid body) on a block of 2x2 atoms (type 1,
// at rest, not integrated), spacing 0.01, threshold L = 1000 between every atom of one and
// every atom of the other (16 contacts, all within 1e-5 rad of the normal of the blocks' faces,
// their overlaps equal to 0.1 %), no pair inside a block. Tilting gravity by theta makes the
// lower block an incline. First settled under vertical gravity (the normal dashpots, 2000
// steps), then tilted slowly (over 3000 steps, 0.3 s, 10 periods of the block on its tangential
// springs): a sudden tilt would load the springs dynamically, their force overshooting the
// static load by 13 % even when critically damped, and a block within 13 % of the limit would
// slip (as it should).
std::string block_on_block(double theta_deg)
{
  const double k = 1e4, L = 1000.0;
  const double delta = 4.0 * G / (16.0 * k);    // 16 contacts carry the 4 unit masses
  std::string s =
      "units si\natom_style atomic\natom_modify map array\nboundary f f f\ncomm_modify vel yes\n"
      "region box block -1500 1500 -1500 1500 -1500 1500\ncreate_box 2 box\n";
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      const std::string xy = num(0.01 * i - 0.005) + " " + num(0.01 * j - 0.005);
      s += "create_atoms 1 single " + xy + " 0 units box\n";
      s += "create_atoms 2 single " + xy + " " + num(L - delta) + " units box\n";
    }
  // the tangential dashpots critically damp the block on its 16 springs (16 kt on mass 4:
  // 2 sqrt(16 kt 4) / 16 = 100 per contact): loaded at once, the springs carry the load without
  // overshooting past mu_s
  s += "mass * 1.0\ngroup top type 2\npair_style bumper 1000.5\n"
       "pair_coeff * * 1e4 1000.0 100.0 kt 1e4 gamma_t 100.0 mu_s " + num(MU_S) + " mu_d " +
      num(MU_D) +
      "\nneigh_modify exclude type 1 1\nneigh_modify exclude type 2 2\n"
      "fix rb top rigid single\ntimestep 1e-4\nthermo 0\n"
      "variable th equal " + num(theta_deg) + "*PI/180*ternary(step<2000,0,ternary(step>5000,1,(step-2000)/3000))\n"
      "variable sx equal sin(v_th)\nvariable sz equal -cos(v_th)\n"
      "fix g top gravity " + num(G) + " vector v_sx 0 v_sz\n"
      "variable xc equal xcm(top,x)\nvariable vc equal vcm(top,x)\n"
      "run 2000 post no\nvariable x0 equal $(v_xc:%.17g)\nrun 3000 post no\n";
  return s;
}

// A jiggled, shaken periodic 4x4x4 block of masses of two types, neighbours overlapping:
// bumpers with friction between all pairs (mixed between the types), many stick/slip changes.
std::string frictional_cloud(const std::string &newton)
{
  return "units si\natom_style atomic\natom_modify map array\nnewton " + newton +
      "\nboundary p p p\ncomm_modify vel yes\nlattice sc 1.0\nregion box block 0 4 0 4 0 4\n"
      "create_box 2 box\ncreate_atoms 1 box\nset type 1 type/fraction 2 0.4 1234\n"
      "displace_atoms all random 0.1 0.1 0.1 4321 units box\nmass 1 1.0\nmass 2 2.0\n"
      "pair_style bumper 1.4\n"
      "pair_coeff 1 1 800.0 1.1 2.0 kt 600.0 gamma_t 1.0 mu_s 0.6 mu_d 0.4\n"
      "pair_coeff 2 2 500.0 1.2 4.0 1.3 kt 400.0 gamma_t 2.0 mu_s 0.4 mu_d 0.3\n"
      "velocity all create 1e23 87287 loop geom\ntimestep 1e-3\nfix 1 all nve\n";
}

}    // namespace

class PairBumperFriction : public LammpsTest {};

TEST_F(PairBumperFriction, SliderStopsAfterTheDynamicDistance)
{
  // v0 = 0.5 m/s, mu_d = 0.4: d = v0^2 / (2 mu_d g) = 31.9 mm in t = v0 / (mu_d g) = 0.127 s
  const double v0 = 0.5;
  commands(slider_on_plate(v0));
  commands("compute d all cement/dissipated\nvariable led equal ke+pe+c_d\nthermo 0\n"
           "run 0 post no");
  const double x0 = equal("x[2]"), e0 = equal("v_led");
  commands("fix hist all vector 1 v_led\nfix fric all vector 1 c_d[5]\nrun 2500 post no");
  const double d = equal("x[2]") - x0;
  const double expected = v0 * v0 / (2.0 * MU_D * G);
  std::fprintf(stderr, "slider: stopped after %.6f m, v0^2/(2 mu_d g) = %.6f m\n", d, expected);
  // the stick spring's last stretch, mu_s m g / kt = 5e-5 m, and the curvature: 0.3 %
  EXPECT_NEAR(d, expected, 3e-3 * expected);
  EXPECT_LT(std::fabs(equal("vx[2]")), 1e-3);    // stuck again, not creeping
  EXPECT_LT(std::fabs(equal("z[2]") - (1000.0 - G / 1e5)), 1e-5);

  // the ledger: the friction took the kinetic energy (the dashpots a little, at the first and
  // last steps); it never went backwards, and ke + pe + dissipated held its value
  const double friction = equal("c_d[5]");
  EXPECT_NEAR(friction, 0.5 * v0 * v0, 0.02 * 0.5 * v0 * v0);
  EXPECT_NEAR(equal("c_d[3]"), equal("c_d"), 1e-12);
  const double dev = std::max(equal("max(f_hist)") - e0, e0 - equal("min(f_hist)"));
  std::fprintf(stderr, "slider: ledger error %.3g J of %.4g J dissipated (friction %.4g J)\n",
               dev, equal("c_d"), friction);
  EXPECT_LT(dev, 1e-3 * 0.5 * v0 * v0);
  auto *fric = lmp->modify->get_fix_by_id("fric");
  ASSERT_NE(fric, nullptr);
  const int n = fric->size_vector;
  ASSERT_GT(n, 2000);
  for (int m = 1; m < n; ++m) ASSERT_GE(fric->compute_vector(m), fric->compute_vector(m - 1));
}

TEST_F(PairBumperFriction, SliderOnAPlateOfMassesStopsAfterTheDynamicDistance)
{
  // 16 plate masses under the slider: the same v0^2 / (2 mu_d g) = 31.9 mm as on one
  const double v0 = 0.5;
  const int n = 4;
  const std::string id = std::to_string(n * n + 1);
  commands(slider_on_plate(v0, "on", n) + "compute d all cement/dissipated\nthermo 0\nrun 0 post no");
  const double x0 = equal("x[" + id + "]");
  EXPECT_EQ(equal("count(all)"), n * n + 1);
  commands("run 2500 post no");
  const double d = equal("x[" + id + "]") - x0;
  const double expected = v0 * v0 / (2.0 * MU_D * G);
  std::fprintf(stderr, "slider on %d plate masses: stopped after %.6f m, expected %.6f m\n",
               n * n, d, expected);
  EXPECT_NEAR(d, expected, 3e-3 * expected);
  EXPECT_LT(std::fabs(equal("vx[" + id + "]")), 1e-3);
  EXPECT_NEAR(equal("c_d[5]"), 0.5 * v0 * v0, 0.02 * 0.5 * v0 * v0);
}

TEST_F(PairBumperFriction, SliderSameWithNewtonOff)
{
  commands(slider_on_plate(0.5, "off") + "thermo 0\nrun 2500 post no");
  const double off = equal("x[2]");
  restart_instance();
  commands(slider_on_plate(0.5, "on") + "thermo 0\nrun 2500 post no");
  EXPECT_NEAR(equal("x[2]"), off, 1e-12);
}

TEST_F(PairBumperFriction, BlockSticksBetweenTheTwoCoefficients)
{
  // tan(25 deg) = 0.466: above mu_d = 0.4, below mu_s = 0.5. A slider once sliding would keep
  // sliding; at rest, true static friction holds it. Elastic give: m g sin / (16 kt) = 1e-4 m.
  commands(block_on_block(25.0));
  const double x0 = equal("v_x0");    // before the tilt
  commands("run 5000 post no");
  std::fprintf(stderr, "block at 25 deg: moved %.3g m, speed %.3g m/s\n", equal("v_xc") - x0,
               equal("v_vc"));
  EXPECT_LT(std::fabs(equal("v_xc") - x0), 2e-4);
  EXPECT_LT(std::fabs(equal("v_vc")), 1e-4);
  EXPECT_GT(std::fabs(equal("v_xc") - x0), 1e-6);    // the springs carry the load
}

TEST_F(PairBumperFriction, BlockSlidesAboveMuSWithTheDynamicAcceleration)
{
  for (const double theta : {30.0, 27.0}) {    // tan = 0.577, 0.510: just above mu_s
    restart_instance();
    commands(block_on_block(theta));    // sliding since tan(theta) crossed mu_s in the tilt
    commands("run 1000 post no");
    const double v1 = equal("v_vc");
    commands("run 2000 post no");
    const double v2 = equal("v_vc");
    const double a = (v2 - v1) / 0.2;
    const double t = theta * M_PI / 180.0;
    const double expected = G * (std::sin(t) - MU_D * std::cos(t));
    std::fprintf(stderr, "block at %g deg: a = %.5f m/s^2, g (sin - mu_d cos) = %.5f\n", theta, a,
                 expected);
    EXPECT_NEAR(a, expected, 5e-3 * expected) << theta << " deg";
  }
}

TEST_F(PairBumperFriction, SameTrajectoryNewtonOnOff)
{
  commands(frictional_cloud("on") + "thermo 0\nrun 400 post no");
  const auto on = gather(lmp, "x");
  const double pe_on = equal("pe");
  restart_instance();
  commands(frictional_cloud("off") + "thermo 0\nrun 400 post no");
  EXPECT_LT(max_abs_diff(on, gather(lmp, "x")), 1e-10);
  EXPECT_NEAR(equal("pe"), pe_on, 1e-9 * std::fabs(pe_on));
  EXPECT_GT(pe_on, 1.0);
}

TEST_F(PairBumperFriction, FrictionChangesTheTrajectory)
{
  // the control for the tests above: without friction the same cloud goes elsewhere
  commands(frictional_cloud("on") + "thermo 0\nrun 400 post no");
  const auto with = gather(lmp, "x");
  restart_instance();
  std::string scene = frictional_cloud("on");
  for (const char *kw : {" kt 600.0 gamma_t 1.0 mu_s 0.6 mu_d 0.4",
                         " kt 400.0 gamma_t 2.0 mu_s 0.4 mu_d 0.3"})
    scene.replace(scene.find(kw), std::string(kw).size(), "");
  commands(scene + "thermo 0\nrun 400 post no");
  EXPECT_GT(max_abs_diff(with, gather(lmp, "x")), 1e-3);
}

TEST_F(PairBumperFriction, RestartMidStickContinuesAsTheRunWouldHave)
{
  // the block at 25 deg, stuck, its 16 springs loaded: written mid-stick, read back, continued
  const std::string file = "/tmp/cement-friction-" + std::to_string(::getpid()) + ".restart";
  commands(block_on_block(25.0) + "run 500 post no\nwrite_restart " + file +
           "\nrun 0 post no");
  const double pe_written = equal("pe");
  commands("run 1000 post no");
  const auto straight = gather(lmp, "x");
  const double pe_straight = equal("pe");

  restart_instance();
  commands("read_restart " + file +
           "\ncomm_modify vel yes\nneigh_modify exclude type 1 1\nneigh_modify exclude type 2 2\n"
           "group top type 2\nfix rb top rigid single\ntimestep 1e-4\nthermo 0\n"
           "variable th equal 25*PI/180*ternary(step<2000,0,ternary(step>5000,1,(step-2000)/3000))\n"
           "variable sx equal sin(v_th)\nvariable sz equal -cos(v_th)\n"
           "fix g top gravity 9.81 vector v_sx 0 v_sz\nrun 0 post no");
  // the springs came back: their energy is in pe (without them pe would lack it)
  EXPECT_NEAR(equal("pe"), pe_written, 1e-6 * std::fabs(pe_written));
  commands("run 1000 post no");
  // (the coordinates are near 1000: 1e-9 is a few ulps of the rigid body's re-made frame)
  EXPECT_LT(max_abs_diff(straight, gather(lmp, "x")), 1e-9);
  EXPECT_NEAR(equal("pe"), pe_straight, 1e-6 * std::fabs(pe_straight));
  std::remove(file.c_str());
}

TEST_F(PairBumperFriction, RestartKeepsTheSpringsAcrossPeriodicBoundaries)
{
  // a pressed periodic block (each mass within the threshold of its six neighbours, friction on
  // the type 1 pairs, a bonded corner), written by the write_restart command after a run (the
  // atoms remapped into the box, the ghosts rebuilt) and read back: every contact's history,
  // those across the box's faces too, gives the same forces and energy as a run 0 without the
  // file (before, 74 pairs with a ghost partner came back without their springs: pe 624.19 J
  // against 626.10 J)
  const std::string block = pressed_friction_block();
  for (const char *newton : {"on", "off"}) {
    // the reference without the file (writing it had spoilt the history in memory too)
    restart_instance();
    commands(std::string("newton ") + newton + "\n" + block + "run 200 post no\nrun 0 post no");
    const double pe = equal("pe");
    const auto f = gather(lmp, "f");
    restart_instance();
    const std::string file = "/tmp/cement-friction-pbc-" + std::to_string(::getpid()) + ".restart";
    commands(std::string("newton ") + newton + "\n" + block + "run 200 post no\nwrite_restart " +
             file);
    restart_instance();
    commands(std::string("newton ") + newton + "\nread_restart " + file +
             "\ncomm_modify vel yes\nspecial_bonds lj/coul 0 1 1\ntimestep 1e-3\nfix 1 all nve\n"
             "neighbor 0.3 bin\nthermo 0\nrun 0 post no");
    EXPECT_NEAR(equal("pe"), pe, 1e-12 * std::fabs(pe)) << "newton " << newton;
    EXPECT_LT(max_abs_diff(f, gather(lmp, "f")), 1e-10) << "newton " << newton;
    std::remove(file.c_str());
  }
}

TEST_F(PairBumperFriction, TangentialSpringEnergyIsInPe)
{
  // a stuck block: pe = normal springs + tangential springs; the tangential part is what the
  // tilted gravity loaded, (m g sin)^2 / (2 * 16 kt) in total
  commands(block_on_block(25.0) + "run 3000 post no");
  const double s = std::sin(25.0 * M_PI / 180.0), c = std::cos(25.0 * M_PI / 180.0);
  const double ft = 4.0 * G * s, fn = 4.0 * G * c;
  const double expected = ft * ft / (2.0 * 16.0 * 1e4) + fn * fn / (2.0 * 16.0 * 1e4);
  EXPECT_NEAR(equal("pe"), expected, 0.01 * expected);
}

TEST_F(PairBumperFriction, LedgerClosesAndConvergesInTheShakenCloud)
{
  double dev[2], total = 0.0, fric = 0.0;
  for (int pass = 0; pass < 2; ++pass) {
    restart_instance();
    const double dt = pass ? 5e-4 : 1e-3;
    commands(frictional_cloud("on") + "timestep " + num(dt) +
             "\ncompute d all cement/dissipated\nvariable led equal ke+pe+c_d\nthermo 0\n"
             "run 0 post no");
    const double e0 = equal("v_led");
    commands("fix hist all vector 1 v_led\nfix fr all vector 1 c_d[5]\nrun " +
             std::to_string(static_cast<int>(0.5 / dt)) + " post no");
    dev[pass] = std::max(equal("max(f_hist)") - e0, e0 - equal("min(f_hist)"));
    total = equal("c_d");
    fric = equal("c_d[5]");
    auto *fr = lmp->modify->get_fix_by_id("fr");
    for (int m = 1; m < fr->size_vector; ++m)
      ASSERT_GE(fr->compute_vector(m), fr->compute_vector(m - 1)) << "step " << m;
    std::fprintf(stderr, "cloud, dt %g: ledger error %.3g J of %.4g J dissipated (friction %.4g)\n",
                 dt, dev[pass], total, fric);
  }
  EXPECT_GT(fric, 0.05 * total);
  EXPECT_LT(dev[1], 0.6 * dev[0]);    // shrinks with dt
  EXPECT_LT(dev[0], 0.05 * total);
}

TEST_F(PairBumperFriction, DataFileAndMixing)
{
  commands(frictional_cloud("on") + "run 0 post no");
  // mixed 1-2: kt, gamma_t in series, mu by the geometric mean
  const std::string data = "/tmp/cement-friction-" + std::to_string(::getpid()) + ".data";
  commands("write_data " + data + " pair ij");
  FILE *fp = std::fopen(data.c_str(), "r");
  ASSERT_NE(fp, nullptr);
  char line[512];
  std::string mixed;
  bool in_section = false;
  while (std::fgets(line, sizeof(line), fp)) {
    const std::string l(line);
    if (l.rfind("PairIJ Coeffs", 0) == 0) in_section = true;
    if (in_section && mixed.empty() && l.rfind("1 2 ", 0) == 0) mixed = l;
  }
  std::fclose(fp);
  char buf[400];
  std::snprintf(buf, sizeof(buf), "kt %.17g gamma_t %.17g mu_s %.17g mu_d %.17g",
                2.0 * 600.0 * 400.0 / 1000.0, 2.0 * 1.0 * 2.0 / 3.0,
                std::sqrt(0.6 * 0.4), std::sqrt(0.4 * 0.3));
  EXPECT_THAT(mixed, HasSubstr(buf));
  const auto before = gather(lmp, "f");
  restart_instance();
  commands("units si\natom_style atomic\natom_modify map array\ncomm_modify vel yes\n"
           "pair_style bumper 1.4\nread_data " + data + "\nrun 0 post no");
  EXPECT_LT(max_abs_diff(before, gather(lmp, "f")), 1e-12);
  std::remove(data.c_str());
}

TEST_F(PairBumperFriction, BadInputClearErrors)
{
  const std::string setup = "units si\natom_style atomic\nboundary f f f\n"
                            "region box block -5 5 -5 5 -5 5\ncreate_box 2 box\nmass * 1.0\n"
                            "create_atoms 1 single 0 0 0\ncreate_atoms 2 single 0.9 0 0\n"
                            "pair_style bumper 1.5\n";
  auto err = [&](const std::string &line) {
    restart_instance();
    commands(setup);
    return error_of(line);
  };
  EXPECT_THAT(err("pair_coeff * * 1000 1.0 mu_s 0.5"), HasSubstr("mu_s = 0.5 > 0 needs kt > 0"));
  EXPECT_THAT(err("pair_coeff * * 1000 1.0 kt 1e3 mu_s 0.5 mu_d 0.6"),
              HasSubstr("mu_d = 0.6 exceeds mu_s = 0.5"));
  EXPECT_THAT(err("pair_coeff * * 1000 1.0 kt -1 mu_s 0.5"),
              HasSubstr("kt = -1 is out of range (must be finite and >= 0)"));
  EXPECT_THAT(err("pair_coeff * * 1000 1.0 kt 1e3 mu_s -0.5"),
              HasSubstr("mu_s = -0.5 is out of range"));
  EXPECT_THAT(err("pair_coeff * * 1000 1.0 kt 1e3 gamma_t -2 mu_s 0.5"),
              HasSubstr("gamma_t = -2 is out of range"));
  EXPECT_THAT(err("pair_coeff * * 1000 1.0 kt 1e3 mu_s"), HasSubstr("keyword 'mu_s' needs a value"));
  EXPECT_THAT(err("pair_coeff * * 1000 1.0 kt 1e3 mu_s 0.5 mu_x 1"), HasSubstr("unknown keyword 'mu_x'"));
  EXPECT_THAT(err("pair_coeff * * 1000 1.0 kt 1e3 mu_s inf"),
              HasSubstr("Expected floating point parameter instead of 'inf'"));
  // at the run: ghost velocities, special_bonds weights
  EXPECT_THAT(err("pair_coeff * * 1000 1.0 kt 1e3 mu_s 0.5\nrun 0 post no"),
              HasSubstr("with friction (mu_s > 0) needs the velocities of ghost atoms"));
  EXPECT_THAT(err("comm_modify vel yes\nspecial_bonds lj 0 0.5 1\n"
                  "pair_coeff * * 1000 1.0 kt 1e3 mu_s 0.5\nrun 0 post no"),
              HasSubstr("special_bonds lj weight 2 = 0.5 is not supported"));
}

TEST_F(PairBumperFriction, SingleGivesTheTangentialForceOfCompute)
{
  // Two free masses meeting obliquely, slowly (they stick) or fast (they slide; damped: slide,
  // then stick), and parting. At every stop of the contact the force compute() put on each mass
  // (the pair is all that acts on it) is single()'s central force fforce (x_i - x_j) plus its
  // tangential extras p3-p5, for single(i, j) and single(j, i) (the history is kept by one of
  // the two), with newton on and off; the energy is pe, and compute pair/local gives the same.
  // Undamped, the forces of the last step depend on the positions and the history only: single()
  // is called at the end of the step. Damped, they depend on the velocities, which velocity-Verlet
  // has moved on since (as for every damped pair style): the forces are then those of a set-up
  // (run 0) at the stop, made from the stored history.
  int stick[2] = {0, 0}, slide[2] = {0, 0};
  auto contact = [&](bool damped, double vt, const std::string &newton) {
    const std::string tag = std::string(damped ? "damped" : "undamped") + ", v_t " + num(vt) +
        ", newton " + newton;
    restart_instance();
    commands("units si\natom_style atomic\natom_modify map array\nnewton " + newton +
             "\nboundary f f f\ncomm_modify vel yes\nregion box block -5 5 -5 5 -5 5\n"
             "create_box 1 box\ncreate_atoms 1 single 0 0 0\ncreate_atoms 1 single 0 0 1.0\n"
             "mass * 1.0\npair_style bumper 1.2\npair_coeff * * 1e4 1.0 " +
             std::string(damped ? "20.0 kt 1e4 gamma_t 10.0" : "0.0 kt 1e4") +
             " mu_s 0.5 mu_d 0.4\ngroup top id 2\nvelocity top set " + num(vt) + " " +
             num(vt / 3.0) + " -0.5 units box\nfix 1 all nve\ntimestep 1e-5\n"
             "compute pl all pair/local fx fy fz p3 p4 p5 p6\n"
             "compute s all reduce sum c_pl[1] c_pl[2] c_pl[3] c_pl[4] c_pl[5] c_pl[6] c_pl[7] "
             "inputs local\nthermo_style custom step pe c_s[*]\nthermo 25\n");
    for (int stop = 0; stop < 100; ++stop) {
      commands(damped ? "run 25 post no\nrun 0 post no" : "run 25 post no");
      LAMMPS_NS::Pair *pair = lmp->force->pair;
      ASSERT_GE(pair->single_extra, 6);
      const int a[2] = {lmp->atom->map(1), lmp->atom->map(2)};
      double **x = lmp->atom->x, **f = lmp->atom->f;
      double dx[3], rsq = 0.0;
      for (int d = 0; d < 3; ++d) {
        dx[d] = x[a[0]][d] - x[a[1]][d];
        rsq += dx[d] * dx[d];
      }
      const double fmag = std::sqrt(f[a[0]][0] * f[a[0]][0] + f[a[0]][1] * f[a[0]][1] +
                                    f[a[0]][2] * f[a[0]][2]);
      // apart, or parting (the clamp holds the force at 0)
      if (rsq >= 1.0 || fmag == 0.0) continue;
      for (int m = 0; m < 2; ++m) {
        const int i = a[m], j = a[1 - m];
        const double sign = (m == 0) ? 1.0 : -1.0;    // x_i - x_j = sign dx
        double fforce = 0.0;
        EXPECT_NEAR(pair->single(i, j, 1, 1, rsq, 1.0, 1.0, fforce), equal("pe"),
                    1e-12 * equal("pe"));
        double ft2 = 0.0;
        for (int d = 0; d < 3; ++d) {
          const double ft = f[i][d] - fforce * sign * dx[d];
          EXPECT_NEAR(pair->svector[2 + d], ft, 1e-12 * fmag)
              << tag << ", stop " << stop << ", atom " << m + 1 << ", component " << d;
          ft2 += ft * ft;
        }
        const int state = static_cast<int>(pair->svector[5]);
        ASSERT_TRUE(state == 1 || state == 2) << tag << ", stop " << stop;
        if (m == 1) continue;
        (state == 1 ? stick : slide)[damped] += 1;
        // a slip: the tangential force is mu_d Fn = mu_d fforce r at the end of a step; a set-up
        // (the damped case) decides nothing and keeps the stored state, its force within mu_d Fn
        // (at the end of a contact, the normal force clamped at 0 by its dashpot, a pair is
        // left sliding with its spring's remainder: the next step holds it again)
        if (state == 2 && !damped)
          EXPECT_NEAR(std::sqrt(ft2), 0.4 * fforce * std::sqrt(rsq), 1e-12 * fmag)
              << tag << ", stop " << stop;
        if (state == 2)
          EXPECT_LE(std::sqrt(ft2), 0.4 * fforce * std::sqrt(rsq) + 1e-12 * fmag)
              << tag << ", stop " << stop;
      }
      // compute pair/local: central + tangential = the force on its atom i, one of the two
      double fl[3], dev[2] = {0.0, 0.0};
      for (int d = 0; d < 3; ++d)
        fl[d] = equal("c_s[" + std::to_string(d + 1) + "]") +
            equal("c_s[" + std::to_string(d + 4) + "]");
      for (int m = 0; m < 2; ++m)
        for (int d = 0; d < 3; ++d) dev[m] = std::max(dev[m], std::fabs(fl[d] - f[a[m]][d]));
      EXPECT_LE(std::min(dev[0], dev[1]), 1e-12 * fmag) << tag << ", stop " << stop;
      EXPECT_EQ(equal("c_s[7]"), pair->svector[5]) << tag << ", stop " << stop;
    }
  };
  for (const bool damped : {false, true})
    for (const double vt : {0.12, 0.3})
      for (const std::string newton : {"on", "off"}) contact(damped, vt, newton);
  for (const int damped : {0, 1}) {
    std::fprintf(stderr, "%s: %d stops sticking, %d sliding\n", damped ? "damped" : "undamped",
                 stick[damped], slide[damped]);
    EXPECT_GT(stick[damped], 20);
    EXPECT_GT(slide[damped], 20);
  }
}

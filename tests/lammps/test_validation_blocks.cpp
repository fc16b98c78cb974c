/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// Masonry validation, blocks (doc/validation.md): a block of point masses on a slowly tilting
// table (inputs/validation_block_tilt.in) tips at tan(theta) = b/h when friction holds it and
// slides at tan(theta) = mu_s when it does not, on fix ground and on a plate of masses; with
// mu_d well below mu_s it lets go between atan(mu_d) and atan(mu_s). A block on a block
// (inputs/validation_overhang.in) stands while its centre of mass is over the support; a
// harmonic stack stands. The rigid-block predictions come from the scene's own geometry; the
// tolerances are the measured departures (the block's rocking onto its edge, its elastic lean,
// the tilt rate) with a margin, doc/validation.md.
#include "cement_test.h"

#include <cmath>
#include <cstdio>
#include <string>

using namespace CementTest;

namespace {

constexpr double RAD = 180.0 / M_PI;

struct Tilt {
  double angle = -1, lifted = 0, slid = 0, lift = 0, slip = 0, b = 0, h = 0, tip_rigid = 0;
};

Tilt run_tilt(const std::string &tag, const std::string &presets)
{
  auto *lmp = run_input_scene("inputs/validation_block_tilt.in", tag, presets);
  Tilt t;
  t.angle = equal(lmp, "v_theta_end");
  t.lifted = equal(lmp, "v_lifted");
  t.slid = equal(lmp, "v_slid");
  t.lift = equal(lmp, "v_lift");
  t.slip = equal(lmp, "v_slip");
  t.b = equal(lmp, "v_b");
  t.h = equal(lmp, "v_h");
  t.tip_rigid = equal(lmp, "v_tip_rigid");
  delete lmp;
  std::fprintf(stderr, "%s: let go at %.3f deg (lifted %.4g m, slid %.4g m); atan(b/h) %.3f, rigid %.3f\n",
               tag.c_str(), t.angle, t.lifted, t.slid, std::atan(t.b / t.h) * RAD, t.tip_rigid);
  return t;
}

}    // namespace

// b/h = 0.5 (2 x 4 cells), mu_s 0.8: tips (measured 25.81 deg against atan(b/h) 26.67 and the
// rigid block's 26.02 once rocked onto its edge; 25.71 at half the rate)
TEST(ValidationBlocks, BlockOnATiltingGroundTipsAtAtanBOverH)
{
  const Tilt t = run_tilt("tilt_tip", "");
  EXPECT_GT(t.lifted, t.lift) << "tipped";
  EXPECT_LT(t.slid, t.slip) << "did not slide";
  EXPECT_NEAR(t.angle, t.tip_rigid, 0.5);
  EXPECT_NEAR(t.angle, std::atan(t.b / t.h) * RAD, 1.0);
}

// mu_s = mu_d = 0.3 < b/h: slides (measured 17.09 deg, 16.94 at half the rate, atan 0.3 = 16.70)
TEST(ValidationBlocks, BlockOnATiltingGroundSlidesAtAtanMu)
{
  const Tilt t = run_tilt("tilt_slide", "variable mu_s index 0.3");
  EXPECT_GT(t.slid, t.slip) << "slid";
  EXPECT_LT(t.lifted, t.lift) << "did not tip";
  EXPECT_NEAR(t.angle, std::atan(0.3) * RAD, 0.5);
}

// mu_s 0.3, mu_d 0.2: the first contacts to slip drop to mu_d and pass their load on: the block
// lets go between atan(mu_d) = 11.31 and atan(mu_s) = 16.70 (measured 14.29)
TEST(ValidationBlocks, SeveralContactsLetGoBetweenMuDAndMuS)
{
  const Tilt t = run_tilt("tilt_cascade", "variable mu_s index 0.3\nvariable mu_d index 0.2");
  EXPECT_GT(t.slid, t.slip) << "slid";
  EXPECT_GT(t.angle, std::atan(0.2) * RAD + 0.5);
  EXPECT_LT(t.angle, std::atan(0.3) * RAD - 0.5);
}

// on a plate of masses held in place (bumpers with friction): tips as on the ground (measured
// 25.89 deg)
TEST(ValidationBlocks, BlockOnATiltingPlateOfMassesTips)
{
  const Tilt t = run_tilt("tilt_plate", "variable support index plate");
  EXPECT_GT(t.lifted, t.lift) << "tipped";
  EXPECT_NEAR(t.angle, t.tip_rigid, 0.5);
}

namespace {

struct Overhang {
  double drop = 0, turned = 0, top_shift = 0, settled = 0, b = 0, spacing = 0;
};

Overhang run_overhang(const std::string &tag, const std::string &presets)
{
  auto *lmp = run_input_scene("inputs/validation_overhang.in", tag, presets);
  Overhang o;
  o.drop = equal(lmp, "v_drop");
  o.turned = equal(lmp, "v_turned");
  o.spacing = equal(lmp, "v_spacing");
  o.top_shift = equal(lmp, "(v_xtop0-xcm(base,x))/v_b");
  o.settled = equal(lmp, "v_settled");
  o.b = equal(lmp, "v_b");
  delete lmp;
  std::fprintf(stderr, "%s: top block's centre %.4f b beyond the base's (%.4f b at the end), dropped %.4g m, "
               "turned %.3g m\n", tag.c_str(), o.top_shift, o.settled, o.drop, o.turned);
  return o;
}

}    // namespace

// a block on a block (4 x 2 x 1 cells) stands while its centre is over the support: shifted by
// 0.4 b it stands, by 0.55 b it falls off (the bisection: 0.430 b, 0.3 link lengths short of b/2
// with an even number of cells; doc/validation.md)
TEST(ValidationBlocks, BlockOnABlockStandsWhileItsCentreIsOverTheSupport)
{
  const Overhang in = run_overhang("overhang_in", "variable shift index 0.4");
  EXPECT_LT(in.drop, 0.01) << "stands, settled by millimetres";
  EXPECT_LT(in.turned, 0.1 * in.spacing) << "level";
  const Overhang out = run_overhang("overhang_out", "variable shift index 0.55");
  EXPECT_GT(out.drop, 1.0) << "fell off (nothing is under the base)";
}

// the harmonic stack of 4 blocks on the base, block k from the top shifted fraction x b/(2k) on the
// one below: with 0.7 of the harmonic shifts (the top block's centre 0.73 b beyond the base's) it
// stands, its blocks nested a few degrees into each other's shifted faces; with 1.15 it falls.
// (With 0.9 it does not stand: doc/validation.md, Overhangs.)
TEST(ValidationBlocks, HarmonicStackStands)
{
  const Overhang h = run_overhang("harmonic_07", "variable blocks index 4\nvariable harmonic index yes\n"
                                                 "variable fraction index 0.7");
  EXPECT_NEAR(h.top_shift, 0.7 * (1 + 1.0 / 2 + 1.0 / 3 + 1.0 / 4) / 2, 0.02);
  EXPECT_LT(h.drop, 0.05) << "stands";
  EXPECT_LT(h.turned, 0.5 * h.spacing) << "no block turned over";
  const Overhang f = run_overhang("harmonic_115", "variable blocks index 4\nvariable harmonic index yes\n"
                                                  "variable fraction index 1.15");
  EXPECT_GT(f.drop, 1.0) << "falls";
}

namespace {

// blocks of 9 x 2 x 1 cells with links and bumpers 16 times stiffer than the scene's defaults (the
// timestep a quarter, the dampers 4 times: the same damping ratios); stiff enough that the slender
// blocks do not bend visibly under an overhang (turned 0.6 degrees at 0.48 b, 3.9 with the defaults)
const std::string stiff_nine = "variable nx index 9\nvariable k index 32000\nvariable bumper_k index 80000\n"
                               "variable dt index 2.5e-5\nvariable link_gamma index 2\nvariable bumper_gamma index 4\n";

}    // namespace

// a block of 9 cells across (an odd number: its centre between two columns of masses) tips within
// 2 % of the width of b/2 (bisection: stands at 0.5014 b, falls at 0.5076 b, with the default and
// the 16 times stiffer links and bumpers alike; doc/validation.md). Its centre 0.48 b beyond the
// base's it stands level; 0.52 b it falls off
TEST(ValidationBlocks, BlockOfNineCellsTipsWithinTwoPercentOfHalfItsWidth)
{
  const Overhang in = run_overhang("overhang9_in", stiff_nine + "variable shift index 0.485");
  EXPECT_NEAR(in.top_shift, 0.48, 0.002);
  EXPECT_LT(in.drop, 0.01) << "stands, settled by millimetres";
  EXPECT_LT(in.turned, 0.1 * in.spacing) << "level";
  EXPECT_LT(in.settled, 0.5) << "its centre still over the support once at rest";
  const Overhang out = run_overhang("overhang9_out", stiff_nine + "variable shift index 0.525");
  EXPECT_NEAR(out.top_shift, 0.52, 0.002);
  EXPECT_GT(out.drop, 1.0) << "fell off";
}

// the harmonic stack of 4 of those blocks: with 0.95 of the harmonic shifts (the top block's
// centre 0.98 b beyond the base's) it stands; with 1.05 it falls. With the default stiffness the
// slender blocks bend under the overhangs above them and it falls at 0.9 (4 times stiffer: at 0.95;
// doc/validation.md, Overhangs)
TEST(ValidationBlocks, HarmonicStackOfStiffBlocksStandsAt95PerCentOfItsShifts)
{
  const std::string stack = stiff_nine + "variable blocks index 4\nvariable harmonic index yes\n";
  const double harmonic = (1 + 1.0 / 2 + 1.0 / 3 + 1.0 / 4) / 2;
  const Overhang h = run_overhang("harmonic9_095", stack + "variable fraction index 0.95");
  EXPECT_NEAR(h.top_shift, 0.95 * harmonic, 0.02);
  EXPECT_LT(h.drop, 0.05) << "stands";
  EXPECT_LT(h.turned, 0.5 * h.spacing) << "no block turned over";
  const Overhang f = run_overhang("harmonic9_105", stack + "variable fraction index 1.05");
  EXPECT_NEAR(f.top_shift, 1.05 * harmonic, 0.02);
  EXPECT_GT(f.drop, 1.0) << "falls";
}

/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// Kernel tests of a mass's step on fix ground's ground (kernels/ground_step.h): the sums, the
// ledger of a slide, the set-up that books nothing, and a foundation that holds, then breaks
// for ever.
#include "ground_step.h"

#include "gtest/gtest.h"

#include <cmath>

using namespace CementKernel;

namespace {

GroundContact law(double mu)
{
  GroundContact p;
  p.kn = 1e4;
  p.gamma_n = 0.0;
  p.kt = 8e3;
  p.gamma_t = 0.0;
  p.mu_s = mu;
  p.mu_d = mu;
  return p;
}

const double UP[3] = {0.0, 0.0, 1.0};

}    // namespace

TEST(GroundStep, SlideIsBookedAsFriction)
{
  // a mass pressed 1 mm in (fn = 10 N) and dragged along x at 1 cm/s, mu 0.5: it sticks until
  // the spring holds 5 N (0.625 mm), then slides; each step of the slide takes mu fn u dt out
  // of the motion, all of it the slider's
  const double dt = 1e-3, u = 0.01, v[3] = {u, 0.0, 0.0};
  double h[GH_NHIST] = {}, fc[3];
  GroundStepSums total, late;
  for (int step = 1; step <= 2000; ++step) {
    GroundStepSums s;
    ground_mass_step(law(0.5), CementZonesPrepared(), 1e-3, UP, v, nullptr, dt, false, h, fc, s);
    total += s;
    if (step > 1000) late += s;
    ASSERT_EQ(s.step[0], 1.0);    // in contact
    ASSERT_NEAR(s.step[2], 10.0, 1e-12);
  }
  EXPECT_EQ(h[GH_STATE], GROUND_SLIDE);
  EXPECT_NEAR(fc[0], -5.0, 1e-12);
  EXPECT_NEAR(fc[2], 10.0, 1e-12);
  EXPECT_NEAR(late.fric, 1000 * 0.5 * 10.0 * u * dt, 1e-12);
  EXPECT_NEAR(late.damp, 0.0, 1e-12);    // no dashpots
  // the energy the step holds: the normal spring and the tangential one at mu fn
  EXPECT_NEAR(h[GH_EPREV], 0.5 * 1e4 * 1e-6 + 0.5 * 8e3 * std::pow(5.0 / 8e3, 2), 1e-12);
  EXPECT_EQ(total.nbroken, 0.0);
  EXPECT_EQ(total.step[5], 0.0);    // no foundation
}

TEST(GroundStep, SetUpBooksNothingAndKeepsTheHistory)
{
  const double v[3] = {0.01, 0.0, 0.0};
  double h[GH_NHIST] = {}, fc[3];
  GroundStepSums s;
  for (int step = 0; step < 50; ++step)
    ground_mass_step(law(0.5), CementZonesPrepared(), 1e-3, UP, v, nullptr, 1e-3, false, h, fc, s);
  double before[GH_NHIST];
  for (int m = 0; m < GH_NHIST; ++m) before[m] = h[m];
  GroundStepSums setup;
  double fs[3];
  ground_mass_step(law(0.5), CementZonesPrepared(), 1e-3, UP, v, nullptr, 1e-3, true, h, fs, setup);
  EXPECT_EQ(setup.fric, 0.0);
  EXPECT_EQ(setup.damp, 0.0);
  for (int m = 0; m < 3; ++m) EXPECT_EQ(h[GH_XI0 + m], before[GH_XI0 + m]);    // not advanced
  EXPECT_EQ(h[GH_STATE], before[GH_STATE]);
  for (int d = 0; d < 3; ++d) EXPECT_EQ(fs[d], fc[d]);    // the stored force again
}

TEST(GroundStep, FoundationHoldsThenBreaksForEver)
{
  // a foundation (rest length 0, cohesion 1 mm, anti-reassembly 2 mm) pulled up from its anchor
  // at the origin, 0.1 mm a step: it holds, its energy in the sums, until it is stretched past
  // 3 mm
  const CementZonesPrepared found = cement_prepare(CementZones{0.0, 1e-3, 2e-3, 1e5, 1e5, 5e4});
  double h[GH_NHIST] = {};
  h[GH_FOUND] = GROUND_FOUND_HOLD;
  const double v[3] = {0.0, 0.0, 0.1};
  double fc[3];
  int held = 0;
  for (int step = 1; step <= 100 && h[GH_FOUND] == GROUND_FOUND_HOLD; ++step) {
    const double xu[3] = {0.0, 0.0, 1e-4 * step};    // above the ground: no contact
    GroundStepSums s;
    ground_mass_step(law(0.5), found, -xu[2], UP, v, xu, 1e-3, false, h, fc, s);
    if (h[GH_FOUND] == GROUND_FOUND_HOLD) {
      ++held;
      EXPECT_EQ(s.step[5], 1.0);
      // the cement's force and energy (no contact up there): pulled back down in the cohesion
      // zone (up to 1 mm), pushed away in the anti-reassembly zone beyond
      double fref[3] = {0.0, 0.0, 0.0}, eref;
      cement_anchor(found, xu, fref, eref);
      EXPECT_EQ(fc[2], fref[2]);
      if (step < 10) EXPECT_LT(fc[2], 0.0);
      if (step > 10) EXPECT_GT(fc[2], 0.0);
      EXPECT_EQ(s.step[4], eref);
      EXPECT_EQ(h[GH_EPREV], eref);    // stored for the ledger
    } else {
      EXPECT_EQ(s.nbroken, 1.0);
      EXPECT_EQ(s.step[5], 0.0);
      for (double c : fc) EXPECT_EQ(c, 0.0);
    }
  }
  EXPECT_EQ(h[GH_FOUND], GROUND_FOUND_BROKEN);
  EXPECT_EQ(held, 29);    // 0.1 mm a step, broken past 3 mm (the 30th step)
}

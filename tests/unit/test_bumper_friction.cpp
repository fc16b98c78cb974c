/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// Kernel tests of the bumper's dry friction: bumper_friction_pair() is the ground's
// contact law on the relative motion of two masses, the same normal force as the bumper, the
// history equal and opposite seen from the other mass; the pair styles' step and its ledger
// (bumper_friction_step(), bumper_friction_leave()); and the mixing rules.
#include "bumper.h"

#include "gtest/gtest.h"

#include <cmath>

using namespace CementKernel;

namespace {

GroundContact friction_law()
{
  return bumper_friction_law(Bumper{1000.0, 1.0, 5.0}, BumperFriction{800.0, 2.0, 0.6, 0.4});
}

}    // namespace

TEST(BumperFriction, LawIsTheGroundsWithTheBumpersNormal)
{
  const GroundContact law = friction_law();
  EXPECT_EQ(law.kn, 1000.0);
  EXPECT_EQ(law.gamma_n, 5.0);
  EXPECT_EQ(law.kt, 800.0);
  EXPECT_EQ(law.gamma_t, 2.0);
  EXPECT_EQ(law.mu_s, 0.6);
  EXPECT_EQ(law.mu_d, 0.4);
}

TEST(BumperFriction, NormalForceIsTheBumpers)
{
  // a pair approaching along a tilted line, sliding across it
  const double dx[3] = {0.5, 0.3, 0.6}, dv[3] = {-0.4, 0.9, 0.2};
  const double rsq = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
  double xi[3] = {0.0, 0.0, 0.0}, ftp[3] = {0.0, 0.0, 0.0};
  int state = GROUND_FREE;
  GroundForce out;
  bumper_friction_pair(friction_law(), 1.0, dx, rsq, dv, 1e-3, true, xi, state, out, ftp);
  double fpair, pdamp;
  const double dxdv = dx[0] * dv[0] + dx[1] * dv[1] + dx[2] * dv[2];
  bumper_pair(Bumper{1000.0, 1.0, 5.0}, rsq, dxdv, fpair, &pdamp);
  const double r = std::sqrt(rsq);
  EXPECT_NEAR(out.fn, fpair * r, 1e-12 * out.fn);
  // the normal part of the force is the bumper's, the tangential part is normal to dx
  EXPECT_NEAR(dot3(out.f, dx) / r, fpair * r, 1e-12 * out.fn);
  EXPECT_NEAR(dot3(out.ft_vec, dx), 0.0, 1e-12 * out.fn);
  EXPECT_GT(out.ft, 0.0);
  EXPECT_EQ(state, GROUND_STICK);    // first contact: the spring is short
}

TEST(BumperFriction, TheOtherMassSeesTheOppositeHistory)
{
  // i-j and j-i stepped side by side: forces opposite, springs opposite, the same state
  const GroundContact law = friction_law();
  double xa[3] = {0, 0, 0}, xb[3] = {0, 0, 0}, fa[3] = {0, 0, 0}, fb[3] = {0, 0, 0};
  int sa = GROUND_FREE, sb = GROUND_FREE;
  for (int step = 0; step < 200; ++step) {
    const double t = 1e-3 * step;
    const double dx[3] = {0.9 + 0.01 * std::sin(40 * t), 0.05 * t, 0.1};
    const double dv[3] = {0.4 * std::cos(40 * t), 3.0 * std::sin(7 * t), -0.2};
    const double mdx[3] = {-dx[0], -dx[1], -dx[2]}, mdv[3] = {-dv[0], -dv[1], -dv[2]};
    const double rsq = dot3(dx, dx);
    GroundForce a, b;
    bumper_friction_pair(law, 1.0, dx, rsq, dv, 1e-3, true, xa, sa, a, fa);
    bumper_friction_pair(law, 1.0, mdx, rsq, mdv, 1e-3, true, xb, sb, b, fb);
    for (int d = 0; d < 3; ++d) {
      fa[d] = a.ft_vec[d];
      fb[d] = b.ft_vec[d];
      ASSERT_NEAR(a.f[d], -b.f[d], 1e-12);
      ASSERT_NEAR(xa[d], -xb[d], 1e-15);
    }
    ASSERT_EQ(sa, sb);
    ASSERT_NEAR(a.slip_work, b.slip_work, 1e-15);
    ASSERT_GE(a.slip_work, 0.0);
  }
  EXPECT_EQ(sa, GROUND_SLIDE);    // 3 m/s across: it slid
}

TEST(BumperFriction, StepAndLeaveBookTheSlideAndTheLastEnergy)
{
  // a pair pressed 1 cm in (fn = 10 N) and dragged across at 1 cm/s (no dashpots, mu_s = mu_d =
  // 0.5): the spring sticks until kt xi = mu fn (625 steps), then the anchor slides and each
  // step takes mu fn u dt out of the motion, all of it the slider's; the pair then leaves at
  // once: its last step books the elastic energy it held, kn d^2/2 + kt xi^2/2, less the
  // half-step work of its last force, and its history is cleared
  const GroundContact law =
      bumper_friction_law(Bumper{1000.0, 1.0, 0.0}, BumperFriction{800.0, 0.0, 0.5, 0.5});
  const double dt = 1e-3, u = 0.01, dx[3] = {0.99, 0.0, 0.0}, dv[3] = {0.0, u, 0.0};
  double h[BUMPER_NHISTORY] = {}, contact = 0.0, slipped = 0.0;
  double contact_1000 = 0.0, slipped_1000 = 0.0;
  int touch = 0;
  GroundForce gf;
  for (int step = 1; step <= 2000; ++step) {
    bumper_friction_step(law, 1.0, dx, dot3(dx, dx), dv, dt, true, true, 1.0, 1.0, h, touch, gf,
                         contact, slipped);
    if (step == 1000) {
      contact_1000 = contact;
      slipped_1000 = slipped;
    }
  }
  EXPECT_EQ(touch, 1);
  EXPECT_EQ(h[BUMPER_H_STATE], GROUND_SLIDE);
  EXPECT_NEAR(gf.f[0], 10.0, 1e-12);
  EXPECT_NEAR(gf.f[1], -5.0, 1e-12);
  EXPECT_NEAR(contact - contact_1000, 1000 * 0.5 * 10.0 * u * dt, 1e-12);
  EXPECT_NEAR(slipped - slipped_1000, contact - contact_1000, 1e-12);
  EXPECT_NEAR(0.5 * 800.0 * dot3(&h[BUMPER_H_XI], &h[BUMPER_H_XI]),
              0.5 * 800.0 * std::pow(5.0 / 800.0, 2), 1e-12);

  const double before = contact;
  const double held = 0.5 * 1000.0 * 1e-4 + 0.5 * 800.0 * std::pow(5.0 / 800.0, 2);
  EXPECT_TRUE(bumper_friction_leave(dv, dt, true, 1.0, 1.0, h, touch, contact));
  EXPECT_NEAR(contact - before, held - 0.5 * dt * (-5.0 * u), 1e-12);
  EXPECT_EQ(touch, 0);
  for (double v : h) EXPECT_EQ(v, 0.0);
  // gone: nothing more to book
  EXPECT_FALSE(bumper_friction_leave(dv, dt, true, 1.0, 1.0, h, touch, contact));
  EXPECT_NEAR(contact - before, held - 0.5 * dt * (-5.0 * u), 1e-12);
}

TEST(BumperFriction, SignedHistoryKeepsStateAndEnergyThroughNegation)
{
  // the same pair with its state and stored energy kept times -1 (as bumper/kk keeps them for
  // the partner of higher ID): the same forces and ledger, the vectors the same, those two
  // values negated, at every step of a press, a slide and a release
  const GroundContact law = friction_law();
  double ha[BUMPER_NHISTORY] = {}, hb[BUMPER_NHISTORY] = {};
  double ca = 0.0, sa = 0.0, cb = 0.0, sb = 0.0;
  int ta = 0, tb = 0, left = 0;
  for (int step = 0; step < 300; ++step) {
    const double t = 1e-3 * step;
    const double dx[3] = {0.97 + 0.04 * std::sin(30 * t), 0.05 * t, 0.0};
    const double dv[3] = {1.2 * std::cos(30 * t), 2.0 * std::sin(9 * t), 0.1};
    const double rsq = dot3(dx, dx);
    if (rsq >= 1.0) {
      const bool a = bumper_friction_leave(dv, 1e-3, true, 1.0, 0.5, ha, ta, ca);
      ASSERT_EQ(a, bumper_friction_leave(dv, 1e-3, true, -1.0, 0.5, hb, tb, cb));
      left += a;
    } else {
      GroundForce a, b;
      bumper_friction_step(law, 1.0, dx, rsq, dv, 1e-3, true, true, 1.0, 0.5, ha, ta, a, ca, sa);
      bumper_friction_step(law, 1.0, dx, rsq, dv, 1e-3, true, true, -1.0, 0.5, hb, tb, b, cb, sb);
      for (int d = 0; d < 3; ++d) ASSERT_EQ(a.f[d], b.f[d]) << "step " << step;
    }
    ASSERT_EQ(ta, tb);
    for (int m = 0; m < BUMPER_NHISTORY; ++m) {
      const bool signed_value = (m == BUMPER_H_STATE || m == BUMPER_H_EPREV);
      ASSERT_EQ(hb[m], signed_value ? -ha[m] : ha[m]) << "step " << step << ", value " << m;
    }
    ASSERT_EQ(ca, cb);
    ASSERT_EQ(sa, sb);
  }
  EXPECT_GT(sa, 0.0);    // it slid
  EXPECT_GT(ca, sa);     // and the normal dashpot took its share
  EXPECT_GE(left, 2);    // and it let go, more than once
}

TEST(BumperFriction, CoincidentMassesNoForceNoNaN)
{
  const double dx[3] = {0, 0, 0}, dv[3] = {1, 2, 3};
  double xi[3] = {0.01, 0, 0}, ftp[3] = {0, 0, 0};
  int state = GROUND_STICK;
  GroundForce out;
  bumper_friction_pair(friction_law(), 1.0, dx, 0.0, dv, 1e-3, true, xi, state, out, ftp);
  for (double c : out.f) EXPECT_EQ(c, 0.0);
  EXPECT_EQ(state, GROUND_STICK);
  EXPECT_EQ(xi[0], 0.01);
  EXPECT_DOUBLE_EQ(out.energy, 0.5 * 1000.0 + 0.5 * 800.0 * 1e-4);
}

TEST(BumperFriction, MixingByTheGeometricMean)
{
  EXPECT_DOUBLE_EQ(bumper_mix_friction(0.4, 0.9), 0.6);
  EXPECT_EQ(bumper_mix_friction(0.0, 0.9), 0.0);
  EXPECT_EQ(bumper_mix_friction(0.5, 0.5), 0.5);
  // mu_d <= mu_s survives the mixing
  EXPECT_LE(bumper_mix_friction(0.3, 0.2), bumper_mix_friction(0.5, 0.25));
  // no overflow for huge finite values
  EXPECT_TRUE(std::isfinite(bumper_mix_friction(1e300, 1e300)));
}

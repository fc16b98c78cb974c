/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// Kernel tests of the ground contact and its stick/slip update (SPEC 1.4).
#include "ground_contact.h"

#include "gtest/gtest.h"

#include <cmath>
#include <cstdio>

using namespace CementKernel;

namespace {

GroundContact law(double kn, double gn, double kt, double gt, double mus, double mud)
{
  GroundContact p;
  p.kn = kn;
  p.gamma_n = gn;
  p.kt = kt;
  p.gamma_t = gt;
  p.mu_s = mus;
  p.mu_d = mud;
  return p;
}

const double UP[3] = {0.0, 0.0, 1.0};

}    // namespace

TEST(GroundContact, NoContactResetsHistory)
{
  const auto p = law(100, 1, 50, 1, 0.5, 0.4);
  double xi[3] = {0.1, 0.2, 0.0};
  int state = GROUND_SLIDE;
  GroundForce out;
  const double v[3] = {1, 0, 0};
  EXPECT_EQ(ground_contact(p, -0.01, UP, v, 1e-3, true, xi, state, out), GROUND_FREE);
  EXPECT_EQ(state, GROUND_FREE);
  EXPECT_EQ(xi[0], 0.0);
  EXPECT_EQ(xi[1], 0.0);
  EXPECT_EQ(out.f[0], 0.0);
  EXPECT_EQ(out.f[2], 0.0);
  EXPECT_EQ(out.energy, 0.0);
  // delta = 0 exactly is not a contact either
  EXPECT_EQ(ground_contact(p, 0.0, UP, v, 1e-3, true, xi, state, out), GROUND_FREE);
}

TEST(GroundContact, NormalSpringDashpotNeverPulls)
{
  const auto p = law(1000, 20, 0, 0, 0, 0);
  double xi[3] = {0, 0, 0};
  int state = GROUND_FREE;
  GroundForce out;
  const double vin[3] = {0, 0, -0.5};    // moving into the ground
  ground_contact(p, 0.01, UP, vin, 1e-3, true, xi, state, out);
  EXPECT_DOUBLE_EQ(out.fn, 1000 * 0.01 + 20 * 0.5);
  EXPECT_DOUBLE_EQ(out.f[2], out.fn);
  EXPECT_DOUBLE_EQ(out.energy, 0.5 * 1000 * 0.01 * 0.01);
  EXPECT_DOUBLE_EQ(out.pdamp, 20 * 0.5 * 0.5);
  // leaving fast: the dashpot would pull, the force is clamped at 0
  const double vout[3] = {0, 0, 2.0};
  ground_contact(p, 0.01, UP, vout, 1e-3, true, xi, state, out);
  EXPECT_EQ(out.fn, 0.0);
  EXPECT_EQ(out.f[2], 0.0);
  // the clamp dissipates the spring's power kn delta vn
  EXPECT_DOUBLE_EQ(out.pdamp, 1000 * 0.01 * 2.0);
}

TEST(GroundContact, SphereAndPlaneGeometry)
{
  double n[3];
  const double x[3] = {0.3, -0.2, -0.05};
  EXPECT_DOUBLE_EQ(ground_plane(x, 2, 0.0, true, n), 0.05);
  EXPECT_EQ(n[2], 1.0);
  EXPECT_DOUBLE_EQ(ground_plane(x, 0, 0.5, false, n), -0.2);
  EXPECT_EQ(n[0], -1.0);
  const double c[3] = {0, 0, 0};
  const double far[3] = {3, 4, 0};
  EXPECT_DOUBLE_EQ(ground_sphere(far, c, 4.0, n), 1.0);
  EXPECT_DOUBLE_EQ(n[0], -0.6);
  EXPECT_DOUBLE_EQ(n[1], -0.8);
  const double centre[3] = {0, 0, 0};
  EXPECT_DOUBLE_EQ(ground_sphere(centre, c, 4.0, n), -4.0);
  EXPECT_TRUE(std::isfinite(n[0] + n[1] + n[2]));
}

TEST(GroundContact, SticksWithinStaticLimitThenSlidesAtDynamic)
{
  // Fn = kn delta = 10; mu_s Fn = 5, mu_d Fn = 4; kt = 100: stick until |xi| = 0.05
  const auto p = law(1000, 0, 100, 0, 0.5, 0.4);
  const double delta = 0.01, dt = 1e-3, vx = 1.1;
  double xi[3] = {0, 0, 0};
  int state = GROUND_FREE;
  GroundForce out;
  const double v[3] = {vx, 0, 0};
  int nstick = 0;
  for (;;) {
    ground_contact(p, delta, UP, v, dt, true, xi, state, out);
    if (state != GROUND_STICK) break;
    ++nstick;
    EXPECT_NEAR(out.f[0], -p.kt * xi[0], 1e-12);
    EXPECT_NEAR(out.energy, 0.5 * p.kn * delta * delta + 0.5 * p.kt * xi[0] * xi[0], 1e-12);
    ASSERT_LT(nstick, 1000);
  }
  // xi grows by v dt per step: it slips on the step where kt xi first exceeds mu_s Fn = 5
  EXPECT_EQ(nstick, 45);    // kt xi = 4.95 after 45 steps, 5.06 after 46
  EXPECT_EQ(state, GROUND_SLIDE);
  EXPECT_NEAR(out.f[0], -4.0, 1e-12);    // mu_d Fn, against the motion
  EXPECT_NEAR(out.ft, 4.0, 1e-12);
  EXPECT_NEAR(xi[0], 0.04, 1e-12);    // anchor moved: the spring holds mu_d Fn
  EXPECT_EQ(xi[2], 0.0);
  // keeps sliding at mu_d Fn while it moves
  for (int s = 0; s < 10; ++s) {
    ground_contact(p, delta, UP, v, dt, true, xi, state, out);
    EXPECT_EQ(state, GROUND_SLIDE);
    EXPECT_NEAR(out.ft, 4.0, 1e-12);
  }
  // stops: the trial force is back within mu_d Fn, it sticks again
  const double rest[3] = {0, 0, 0};
  ground_contact(p, delta, UP, rest, dt, true, xi, state, out);
  EXPECT_EQ(state, GROUND_STICK);
  EXPECT_NEAR(out.f[0], -4.0, 1e-12);
}

TEST(GroundContact, SetupDoesNotAdvanceHistory)
{
  const auto p = law(1000, 0, 100, 0, 0.5, 0.4);
  double xi[3] = {0.01, 0, 0};
  int state = GROUND_STICK;
  GroundForce out;
  const double v[3] = {1, 0, 0};
  ground_contact(p, 0.01, UP, v, 1e-3, false, xi, state, out);
  EXPECT_EQ(xi[0], 0.01);
  EXPECT_EQ(state, GROUND_STICK);
  EXPECT_NEAR(out.f[0], -1.0, 1e-12);
  // and a free atom's stale history is ignored (a new contact starts from its anchor)
  double stale[3] = {0.3, 0, 0};
  int fresh = GROUND_FREE;
  ground_contact(p, 0.01, UP, v, 1e-3, false, stale, fresh, out);
  EXPECT_NEAR(out.f[0], 0.0, 1e-12);
}

TEST(GroundContact, TangentialDampingInsideCoulombCap)
{
  // a large gamma_t alone hits the cap: the total stays mu_d Fn
  const auto p = law(1000, 0, 100, 1e4, 0.5, 0.4);
  double xi[3] = {0, 0, 0};
  int state = GROUND_FREE;
  GroundForce out;
  const double v[3] = {0, 1, 0};
  ground_contact(p, 0.01, UP, v, 1e-3, true, xi, state, out);
  EXPECT_EQ(state, GROUND_SLIDE);
  EXPECT_NEAR(out.f[1], -4.0, 1e-12);
  // the spring (0.1 N after one step) is below the cap: the anchor stays, the dashpot carries
  // the rest of the capped force, and is not stored in the spring
  EXPECT_NEAR(xi[1], 1e-3, 1e-15);
  EXPECT_EQ(out.slip, 0.0);
  EXPECT_LE(out.energy - 0.5 * p.kn * 0.01 * 0.01, 4.0 * 4.0 / (2 * p.kt));
  // below the cap the dashpot acts and its power is counted
  const auto q = law(1000, 0, 100, 1.0, 0.5, 0.4);
  double xj[3] = {0, 0, 0};
  int sj = GROUND_FREE;
  const double slow[3] = {0.5, 0, 0};
  ground_contact(q, 0.01, UP, slow, 1e-3, true, xj, sj, out);
  EXPECT_EQ(sj, GROUND_STICK);
  EXPECT_NEAR(out.pdamp, 1.0 * 0.25, 1e-12);
}

TEST(GroundContact, HistoryRotatedIntoNewTangentPlaneKeepsLength)
{
  const auto p = law(1000, 0, 100, 0, 10, 10);
  double xi[3] = {0.02, 0, 0};
  int state = GROUND_STICK;
  GroundForce out;
  const double tilt = 0.1;
  const double n[3] = {-std::sin(tilt), 0, std::cos(tilt)};
  const double v[3] = {0, 0, 0};
  ground_contact(p, 0.01, n, v, 1e-3, true, xi, state, out);
  const double len = std::sqrt(dot3(xi, xi));
  EXPECT_NEAR(len, 0.02, 1e-14);
  EXPECT_NEAR(dot3(xi, n), 0.0, 1e-14);
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(out.f[d], out.fn * n[d] - p.kt * xi[d], 1e-12);
}

TEST(GroundContact, FrictionlessHasNoTangentialForce)
{
  const auto p = law(1000, 5, 0, 0, 0, 0);
  double xi[3] = {0, 0, 0};
  int state = GROUND_FREE;
  GroundForce out;
  const double v[3] = {3, -2, -0.1};
  ground_contact(p, 0.01, UP, v, 1e-3, true, xi, state, out);
  EXPECT_EQ(out.f[0], 0.0);
  EXPECT_EQ(out.f[1], 0.0);
  EXPECT_GT(out.f[2], 0.0);
  EXPECT_EQ(out.ft, 0.0);
  // with a tangential spring and dashpot but mu = 0: still nothing tangential, no stored energy
  const auto q = law(1000, 5, 100, 3, 0, 0);
  for (int s = 0; s < 3; ++s) ground_contact(q, 0.01, UP, v, 1e-3, true, xi, state, out);
  EXPECT_EQ(out.f[0], 0.0);
  EXPECT_EQ(out.f[1], 0.0);
  EXPECT_EQ(xi[0], 0.0);
  EXPECT_EQ(state, GROUND_SLIDE);
  EXPECT_DOUBLE_EQ(out.energy, 0.5 * 1000 * 0.01 * 0.01);
}

TEST(GroundContact, DtLimit)
{
  EXPECT_DOUBLE_EQ(ground_dt_limit(400.0, 1.0), 0.1);
}

TEST(GroundContact, TouchDownWhileSlidingStoresNoDashpotForce)
{
  // with the anchor set to -(Ft + gamma_t vt)/kt a mass touching down at 2 m/s
  // stored the dashpot's 40 N in the spring (8 J at kt = 100); now the spring holds at most
  // mu_d Fn, never more than the motion stretched it, and the slider's dissipation is >= 0 at
  // every step
  const auto p = law(1000, 0, 100, 20, 0.5, 0.4);
  const double dt = 1e-3, v[3] = {2.0, 0, 0};
  double xi[3] = {0, 0, 0}, ftprev[3] = {0, 0, 0};
  int state = GROUND_FREE;
  GroundForce out;
  // the spring stretches by v dt a step (the dashpot carrying the rest of the 4 N) until it
  // holds the cap, after 20 steps; from then on the anchor slides with the mass
  for (int step = 0; step < 40; ++step) {
    ground_contact(p, 0.01, UP, v, dt, true, xi, state, out, ftprev);
    ASSERT_EQ(state, GROUND_SLIDE);
    ASSERT_NEAR(out.ft, 4.0, 1e-12);
    ASSERT_LE(0.5 * p.kt * dot3(xi, xi), 4.0 * 4.0 / (2 * p.kt) * (1 + 1e-12));
    ASSERT_GE(out.slip_work, 0.0);
    if (step == 0) {
      EXPECT_NEAR(xi[0], v[0] * dt, 1e-15);
      EXPECT_EQ(out.slip_work, 0.0);
    }
    for (int d = 0; d < 3; ++d) ftprev[d] = out.ft_vec[d];
  }
  // steady: the spring holds mu_d Fn, the anchor follows the mass, the slider takes
  // mu_d Fn v dt
  EXPECT_NEAR(p.kt * xi[0], 4.0, 1e-12);
  EXPECT_NEAR(out.slip, v[0] * dt, 1e-12);
  EXPECT_NEAR(out.slip_work, 4.0 * v[0] * dt, 1e-12);
}

TEST(GroundContact, SetupKeepsTheStoredState)
{
  // sliding at the cap (the spring holds mu_d Fn): a set-up reports the mass as sliding, with
  // the sliding force, whatever the small change of Fn or v since the step
  const auto p = law(1000, 0, 100, 0, 0.5, 0.4);
  double xi[3] = {0.04, 0, 0};
  int state = GROUND_SLIDE;
  GroundForce out;
  const double v[3] = {1, 0, 0};
  ground_contact(p, 0.01 * (1 + 1e-9), UP, v, 1e-3, false, xi, state, out);
  EXPECT_EQ(out.state, GROUND_SLIDE);
  EXPECT_EQ(state, GROUND_SLIDE);
  EXPECT_EQ(xi[0], 0.04);
  EXPECT_NEAR(out.f[0], -4.0, 1e-6);
  EXPECT_EQ(out.slip_work, 0.0);
  // a stuck mass whose velocity was changed between runs: still stuck (the next step decides),
  // its spring (1 N) within mu_s Fn, the dashpot in parallel: the force a step would give, the
  // held contact's at most 2 mu_s Fn (1 + 100 N asked)
  double xs[3] = {0.01, 0, 0};
  int stuck = GROUND_STICK;
  const auto q = law(1000, 0, 100, 50, 0.5, 0.4);
  const double fast[3] = {2, 0, 0};
  ground_contact(q, 0.01, UP, fast, 1e-3, false, xs, stuck, out);
  EXPECT_EQ(out.state, GROUND_STICK);
  EXPECT_EQ(xs[0], 0.01);
  EXPECT_NEAR(out.ft, 10.0, 1e-12);
  EXPECT_NEAR(out.f[0], -10.0, 1e-12);    // spring and the dashpot's share, against the motion
  const double slow[3] = {0.1, 0, 0};     // within it: spring and dashpot in full, 1 + 5 N
  ground_contact(q, 0.01, UP, slow, 1e-3, false, xs, stuck, out);
  EXPECT_NEAR(out.f[0], -6.0, 1e-12);
  EXPECT_NEAR(out.pdamp, 50 * 0.01, 1e-12);
  // its spring past mu_s Fn (restart data of another law): what a slip would give, mu_d Fn
  double xp[3] = {0.06, 0, 0};
  ground_contact(q, 0.01, UP, fast, 1e-3, false, xp, stuck, out);
  EXPECT_EQ(out.state, GROUND_STICK);
  EXPECT_NEAR(out.ft, 4.0, 1e-12);
}

TEST(GroundContact, FrictionlessSlidesWithoutFrictionWork)
{
  const auto p = law(1000, 5, 100, 3, 0, 0);
  double xi[3] = {0, 0, 0}, ftprev[3] = {0, 0, 0};
  int state = GROUND_FREE;
  GroundForce out;
  const double v[3] = {3, -2, -0.1};
  for (int s = 0; s < 5; ++s) {
    ground_contact(p, 0.01, UP, v, 1e-3, true, xi, state, out, ftprev);
    EXPECT_EQ(out.slip_work, 0.0);
    EXPECT_EQ(out.ft_vec[0], 0.0);
  }
}

// A slide ends when the slip velocity reaches or crosses zero, whichever way the slip went: the
// contact is then held up to mu_s Fn again, not mu_d Fn.
TEST(GroundContact, SlideEndsWhenTheSlipVelocityCrossesZero)
{
  // Fn = 10: mu_s Fn = 5, mu_d Fn = 4. Sliding along +x, the spring stretched to mu_d Fn / kt.
  const auto p = law(1000, 0, 100, 0, 0.5, 0.4);
  const double delta = 0.01, dt = 1e-3;
  GroundForce out;
  // still moving forward, the spring loaded past mu_d Fn: the slide goes on
  {
    double xi[3] = {0.04, 0, 0};
    int state = GROUND_SLIDE;
    const double v[3] = {0.2, 0, 0};
    ground_contact(p, delta, UP, v, dt, true, xi, state, out);
    EXPECT_EQ(state, GROUND_SLIDE);
    EXPECT_NEAR(out.ft, 4.0, 1e-12);
    EXPECT_GT(out.slip, 0.0);
  }
  // the spring holds 4.5 (between mu_d Fn and mu_s Fn) as the mass turns back (vx < 0), or
  // has come to rest (vx = 0): held again, no slip, no friction work
  for (const double vx : {-0.2, 0.0}) {
    double xi[3] = {0.0452, 0, 0};
    int state = GROUND_SLIDE;
    const double v[3] = {vx, 0, 0};
    ground_contact(p, delta, UP, v, dt, true, xi, state, out);
    EXPECT_EQ(state, GROUND_STICK) << "vx = " << vx;
    EXPECT_NEAR(xi[0], 0.0452 + vx * dt, 1e-15);
    EXPECT_NEAR(out.f[0], -p.kt * xi[0], 1e-12);
    EXPECT_GT(out.ft, 4.0);
    EXPECT_EQ(out.slip, 0.0);
    EXPECT_EQ(out.slip_work, 0.0);
  }
  // turning back with the spring past mu_s Fn: it slides again at once, now at mu_d Fn
  {
    double xi[3] = {0.06, 0, 0};
    int state = GROUND_SLIDE;
    const double v[3] = {-0.2, 0, 0};
    ground_contact(p, delta, UP, v, dt, true, xi, state, out);
    EXPECT_EQ(state, GROUND_SLIDE);
    EXPECT_NEAR(out.f[0], -4.0, 1e-12);
  }
  // a slip in any direction of the plane: the test is along the spring, the slip's direction
  {
    double xi[3] = {0.03, 0.03, 0};    // |kt xi| = 4.24, slipping along (1, 1)
    int state = GROUND_SLIDE;
    const double ahead[3] = {0.1, 0.05, 0}, back[3] = {-0.1, 0.05, 0};
    double xi2[3] = {xi[0], xi[1], xi[2]};
    int state2 = state;
    ground_contact(p, delta, UP, ahead, dt, true, xi, state, out);
    EXPECT_EQ(state, GROUND_SLIDE);
    ground_contact(p, delta, UP, back, dt, true, xi2, state2, out);
    EXPECT_EQ(state2, GROUND_STICK);
  }
}

// Without a tangential spring the slip's direction is the opposite of the force of the step
// before: a mass whose slip has reversed is held up to mu_s Fn by the dashpot alone.
TEST(GroundContact, SlideEndsWithoutASpringFromTheForceBefore)
{
  const auto p = law(1000, 0, 0, 100, 0.5, 0.4);    // |Ft'| = gamma_t |vt|
  const double delta = 0.01, dt = 1e-3;
  GroundForce out;
  double xi[3] = {0, 0, 0};
  int state = GROUND_SLIDE;
  const double ft_prev[3] = {-4.0, 0, 0};    // it was sliding along +x
  const double v[3] = {-0.045, 0, 0};        // |Ft'| = 4.5: held at mu_s, not at mu_d
  ground_contact(p, delta, UP, v, dt, true, xi, state, out, ft_prev);
  EXPECT_EQ(state, GROUND_STICK);
  EXPECT_NEAR(out.f[0], 4.5, 1e-12);
  state = GROUND_SLIDE;
  const double ahead[3] = {0.045, 0, 0};
  ground_contact(p, delta, UP, ahead, dt, true, xi, state, out, ft_prev);
  EXPECT_EQ(state, GROUND_SLIDE);
  EXPECT_NEAR(out.f[0], -4.0, 1e-12);
}

namespace {

// A unit point mass on the plane z = 0 under gravity tilted by theta (tan theta between mu_d and
// mu_s), by velocity Verlet as LAMMPS's fix nve with the force after the positions: launched
// uphill (-x) at v0, returns how far up it went in one second, how far it moved in the second
// after, and its velocity at the start and end of that second.
struct SlopeRun {
  double up = 0.0, creep = 0.0, vstop = 0.0, vlast = 0.0;
  int state = GROUND_FREE;
};

SlopeRun launch_uphill(const GroundContact &p, double tan_theta, double v0, double dt)
{
  const double g = 9.81, c = 1.0 / std::sqrt(1.0 + tan_theta * tan_theta), sn = tan_theta * c;
  const double gvec[3] = {g * sn, 0.0, -g * c};
  double x[3] = {0.0, 0.0, -g * c / p.kn}, v[3] = {0.0, 0.0, 0.0}, f[3];
  double xi[3] = {0, 0, 0};
  int state = GROUND_FREE;
  GroundForce out;
  auto force = [&](bool update) {
    const double *prev = out.ft_vec;
    double ft_prev[3] = {prev[0], prev[1], prev[2]};
    double n[3];
    const double delta = ground_plane(x, 2, 0.0, true, n);
    ground_contact(p, delta, n, v, dt, update, xi, state, out, ft_prev);
    for (int d = 0; d < 3; ++d) f[d] = out.f[d] + gvec[d];
  };
  force(true);
  auto steps = [&](int nsteps) {
    for (int s = 0; s < nsteps; ++s) {
      for (int d = 0; d < 3; ++d) {
        v[d] += 0.5 * dt * f[d];
        x[d] += dt * v[d];
      }
      force(true);
      for (int d = 0; d < 3; ++d) v[d] += 0.5 * dt * f[d];
    }
  };
  steps(static_cast<int>(0.2 / dt));    // settle at rest, stuck
  const double x0 = x[0];
  v[0] = -v0;
  steps(static_cast<int>(1.0 / dt));    // up, stop (t = 0.1 s), then one second more
  SlopeRun r;
  r.up = x0 - x[0];
  const double xstop = x[0];
  r.vstop = v[0];
  steps(static_cast<int>(1.0 / dt));
  r.creep = x[0] - xstop;
  r.vlast = v[0];
  r.state = state;
  return r;
}

}    // namespace

TEST(GroundContact, LaunchedUpASlopeStopsAndStays)
{
  // tan theta = 0.55, mu_s = 0.6, mu_d = 0.5: up at g (sin + mu_d cos), d = v0^2 / (2 that);
  // then held: static friction carries m g sin < mu_s m g cos. Critically damped contact.
  const double mu_s = 0.6, mu_d = 0.5, t = 0.55, g = 9.81, v0 = 1.0;
  const double c = 1.0 / std::sqrt(1.0 + t * t), sn = t * c;
  const double expect = v0 * v0 / (2.0 * g * (sn + mu_d * c));    // 0.0554 m
  for (const double k : {1e5, 1e7}) {
    const double gam = 2.0 * std::sqrt(k);
    const auto p = law(k, gam, k, gam, mu_s, mu_d);
    for (const double dt : {1e-4, 2e-5, 5e-6}) {
      if (dt > 0.1 * ground_dt_limit(k, 1.0)) continue;
      const SlopeRun r = launch_uphill(p, t, v0, dt);
      EXPECT_EQ(r.state, GROUND_STICK) << "k " << k << " dt " << dt;
      EXPECT_LT(std::fabs(r.creep), 1e-9) << "k " << k << " dt " << dt;
      EXPECT_LT(std::fabs(r.vlast), 1e-8) << "k " << k << " dt " << dt;
      // set moving while held, the mass slips once its spring has gone from the downhill weight
      // it held to mu_s Fn the other way (2 mu_s Fn / k at most: within the first step at 1e-4 s
      // on k = 1e5, 100 steps of 1e-6 s); until then its dashpot brakes it as well, with at most
      // 2 mu_s Fn (held_dashpot()), over that time and the first half-kick
      const double fn = g * c, pre_slip = 2.0 * mu_s * fn / (k * v0) + 1.5 * dt;
      const double dv = 2.0 * mu_s * fn * pre_slip;
      const double lo = expect * (1.0 - dv / v0) * (1.0 - dv / v0) * (1.0 - 1e-3);
      std::printf("k %g dt %g: up %.6f m (rigid Coulomb %.6f)\n", k, dt, r.up, expect);
      EXPECT_GE(r.up, lo) << "k " << k << " dt " << dt;
      EXPECT_LE(r.up, expect * (1 + 1e-3)) << "k " << k << " dt " << dt;
    }
  }
  // above mu_s (tan theta = 0.65) it comes back down at g (sin - mu_d cos): the test can fail
  const auto p = law(1e5, 632, 1e5, 632, mu_s, mu_d);
  const SlopeRun down = launch_uphill(p, 0.65, v0, 1e-4);
  EXPECT_EQ(down.state, GROUND_SLIDE);
  const double c2 = 1.0 / std::sqrt(1.0 + 0.65 * 0.65);
  const double a = g * c2 * (0.65 - mu_d);
  EXPECT_NEAR(down.vlast - down.vstop, a, 1e-3 * a);              // over the last second
  EXPECT_NEAR(down.creep, down.vstop + 0.5 * a, 1e-3 * down.creep);
}

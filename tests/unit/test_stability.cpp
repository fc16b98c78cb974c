/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// Kernel tests for the stable-timestep bound (kernels/stability.h), no LAMMPS involved.
#include "stability.h"

#include "gtest/gtest.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

using namespace CementKernel;

TEST(Stability, TwoMassesIsExact)
{
  // omega^2 = k / m_eff for two masses on one spring
  const double k = 300.0, m1 = 2.0, m2 = 0.5, meff = m1 * m2 / (m1 + m2);
  double d1 = 0, o1 = 0, d2 = 0, o2 = 0;
  stability_add(d1, o1, k, m1, m2);
  stability_add(d2, o2, k, m2, m1);
  // row 2 (the lighter mass) carries k/m2 + k/sqrt(m1 m2) >= k/m_eff
  const double bound = std::max(stability_omega2(d1, o1), stability_omega2(d2, o2));
  EXPECT_GE(bound, k / meff * (1 - 1e-14));
  // equal masses: the bound is the exact frequency
  double d = 0, o = 0;
  stability_add(d, o, k, 1.0, 1.0);
  EXPECT_DOUBLE_EQ(stability_omega2(d, o), 2.0 * k);
  EXPECT_DOUBLE_EQ(verlet_dt_limit(2.0 * k), 2.0 / std::sqrt(2.0 * k));
}

TEST(Stability, ChainBoundIsAboveTheTrueFrequencyAndClose)
{
  // free-free chain of N equal masses: omega_max^2 = 2 k/m (1 + cos(pi/N)) < 4 k/m = bound
  const int N = 20;
  const double k = 50.0, m = 0.1;
  std::vector<double> d(N, 0.0), o(N, 0.0);
  for (int i = 0; i + 1 < N; ++i) {
    stability_add(d[i], o[i], k, m, m);
    stability_add(d[i + 1], o[i + 1], k, m, m);
  }
  double bound = 0;
  for (int i = 0; i < N; ++i) bound = std::max(bound, stability_omega2(d[i], o[i]));
  const double exact = 2 * k / m * (1 + std::cos(M_PI / N));
  EXPECT_DOUBLE_EQ(bound, 4 * k / m);
  EXPECT_GE(bound, exact);
  EXPECT_LT(bound, 1.01 * exact);
}

TEST(Stability, AnchorAndNothing)
{
  double d = 0;
  stability_add_anchor(d, 1e4, 2.0);
  EXPECT_DOUBLE_EQ(stability_omega2(d, 0.0), 5e3);
  EXPECT_TRUE(std::isinf(verlet_dt_limit(0.0)));
}

TEST(Stability, SlopeFromSamplesTakesTheSteeperSide)
{
  // a kink: slope 100 on the left, 500 on the right
  const double h = 1e-3;
  EXPECT_NEAR(slope_from_samples(0.1, 0.0, -0.5, h), 500.0, 1e-9);
  EXPECT_NEAR(slope_from_samples(-0.1, 0.0, 0.1, h), 100.0, 1e-9);
}

// ---- damping ------------------------------------------------------------------------------

namespace {
// LAMMPS's velocity-Verlet on the scalar oscillator m x'' = -k x - c x' in its update order
// (fix nve's initial_integrate: v += f dt/2m, x += v dt; the force with the half-step
// velocity; final_integrate: v += f dt/2m). Returns the largest |x| + |v|/omega over the last
// tenth of the steps (inf once it is no longer finite).
double run_damped_verlet(double k, double m, double c, double dt, int nsteps)
{
  const double omega = std::sqrt(k / m);
  double x = 1.0, v = 0.0, f = -k * x;
  double late = 0.0;
  for (int n = 0; n < nsteps; ++n) {
    v += 0.5 * dt * f / m;
    x += dt * v;
    f = -k * x - c * v;
    v += 0.5 * dt * f / m;
    if (!std::isfinite(x) || !std::isfinite(v)) return std::numeric_limits<double>::infinity();
    if (n >= nsteps - nsteps / 10) late = std::max(late, std::fabs(x) + std::fabs(v) / omega);
  }
  return late;
}
}    // namespace

TEST(Stability, DampedLimitIsTheClosedForm)
{
  const double w2 = 5e5, w = std::sqrt(w2);
  for (double zeta : {0.05, 0.5, 1.0, 2.0, 5.0}) {
    const double c = 2.0 * zeta * w;
    EXPECT_NEAR(damped_verlet_dt_limit(w2, c), 2.0 * (std::sqrt(1 + zeta * zeta) - zeta) / w,
                1e-12 * 2.0 / w)
        << "zeta " << zeta;
    EXPECT_NEAR(damping_ratio(w2, c), zeta, 1e-12 * zeta);
  }
  // below the undamped limit, decreasing in the damping, ~ 2/c at large zeta
  EXPECT_LT(damped_verlet_dt_limit(w2, 1.0), verlet_dt_limit(w2));
  EXPECT_LT(damped_verlet_dt_limit(w2, 2e4), damped_verlet_dt_limit(w2, 1e4));
  EXPECT_NEAR(damped_verlet_dt_limit(w2, 1e8) * 1e8 / 2.0, 1.0, 1e-6);
}

TEST(Stability, UndampedLimitIsExactlyTodays)
{
  for (double w2 : {1.0, 3.0, 5e5, 7.3e7, 1.234567e11}) {
    EXPECT_EQ(damped_verlet_dt_limit(w2, 0.0), verlet_dt_limit(w2));
    EXPECT_EQ(damping_ratio(w2, 0.0), 0.0);
  }
  EXPECT_TRUE(std::isinf(damped_verlet_dt_limit(0.0, 0.0)));
  // a dashpot alone (no spring): c h < 2
  EXPECT_DOUBLE_EQ(damped_verlet_dt_limit(0.0, 400.0), 2.0 / 400.0);
  EXPECT_TRUE(std::isinf(damping_ratio(0.0, 400.0)));
}

TEST(Stability, DampedLimitSeparatesBoundedFromGrowingRuns)
{
  // the scheme itself at 0.99 and 1.01 of the limit: decays (or stays bounded) vs grows
  const double k = 500.0, m = 0.001, w = std::sqrt(k / m);
  const int nsteps = 4000;
  for (double zeta : {0.0, 0.1, 0.5, 1.0, 2.0, 5.0, 20.0}) {
    const double c = 2.0 * zeta * w * m;    // N s/m
    const double limit = damped_verlet_dt_limit(k / m, c / m);
    const double below = run_damped_verlet(k, m, c, 0.99 * limit, nsteps);
    const double above = run_damped_verlet(k, m, c, 1.01 * limit, nsteps);
    EXPECT_LE(below, 1.5) << "zeta " << zeta << " at 0.99 x the limit";
    EXPECT_GT(above, 1e6) << "zeta " << zeta << " at 1.01 x the limit";
  }
  // the undamped formula misses it: at zeta = 2 the undamped limit is 4.2 times too large
  const double c2 = 4.0 * w * m;
  EXPECT_GT(run_damped_verlet(k, m, c2, 0.5 * verlet_dt_limit(k / m), nsteps), 1e6);
}

TEST(Stability, DashpotBetweenTwoEqualMassesIsExact)
{
  // relative motion: m_eff r'' = -k r - gamma r', m_eff = m/2: w^2 = 2k/m, c = 2 gamma/m
  const double k = 500.0, gamma = 2.0, m = 0.001;
  double d = 0, o = 0, cd = 0, co = 0;
  stability_add(d, o, k, m, m);
  stability_add(cd, co, gamma, m, m);
  EXPECT_DOUBLE_EQ(stability_omega2(d, o), 2.0 * k / m);
  EXPECT_DOUBLE_EQ(stability_omega2(cd, co), 2.0 * gamma / m);
  // and a ground dashpot
  double ga = 0;
  stability_add_anchor(ga, 4.5, m);
  EXPECT_DOUBLE_EQ(ga, 4500.0);
}

TEST(Stability, NetworkBelowTheSmallestRowLimitStaysBounded)
{
  // a chain of unequal masses on springs and dashpots (neither proportional to the other),
  // tied to the ground at one end: the leapfrog at 0.99 x min over rows of the damped limit
  // does not grow (the energy argument in stability.h), at 0.5 x the undamped one it does
  const int N = 12;
  std::vector<double> m(N), k(N), g(N);
  for (int i = 0; i < N; ++i) {
    m[i] = 0.001 * (1.0 + 0.7 * std::sin(1.3 * i));
    k[i] = 500.0 * (1.0 + 0.5 * std::cos(0.9 * i));
    g[i] = 2.0 * (1.0 + 0.8 * std::sin(2.1 * i + 0.4));
  }
  std::vector<double> d(N, 0.0), o(N, 0.0), cd(N, 0.0), co(N, 0.0);
  for (int i = 0; i + 1 < N; ++i) {
    stability_add(d[i], o[i], k[i], m[i], m[i + 1]);
    stability_add(d[i + 1], o[i + 1], k[i], m[i + 1], m[i]);
    stability_add(cd[i], co[i], g[i], m[i], m[i + 1]);
    stability_add(cd[i + 1], co[i + 1], g[i], m[i + 1], m[i]);
  }
  stability_add_anchor(d[0], 5000.0, m[0]);
  stability_add_anchor(cd[0], 4.5, m[0]);
  double limit = std::numeric_limits<double>::infinity(), w2max = 0.0;
  for (int i = 0; i < N; ++i) {
    limit = std::min(limit, damped_verlet_dt_limit(stability_omega2(d[i], o[i]),
                                                   stability_omega2(cd[i], co[i])));
    w2max = std::max(w2max, stability_omega2(d[i], o[i]));
  }
  auto run = [&](double dt) {
    std::vector<double> x(N), v(N, 0.0), f(N, 0.0);
    for (int i = 0; i < N; ++i) x[i] = 1e-3 * std::cos(2.5 * i);    // all modes
    auto force = [&]() {
      for (int i = 0; i < N; ++i) f[i] = -5000.0 * (i == 0) * x[0] - 4.5 * (i == 0) * v[0];
      for (int i = 0; i + 1 < N; ++i) {
        const double fi = -k[i] * (x[i] - x[i + 1]) - g[i] * (v[i] - v[i + 1]);
        f[i] += fi;
        f[i + 1] -= fi;
      }
    };
    force();
    double big = 0.0;
    for (int n = 0; n < 20000; ++n) {
      for (int i = 0; i < N; ++i) {
        v[i] += 0.5 * dt * f[i] / m[i];
        x[i] += dt * v[i];
      }
      force();
      for (int i = 0; i < N; ++i) v[i] += 0.5 * dt * f[i] / m[i];
      for (int i = 0; i < N; ++i) big = std::max(big, std::fabs(x[i]));
      if (!std::isfinite(big)) return big;
    }
    return big;
  };
  EXPECT_LT(run(0.99 * limit), 1e-2);
  EXPECT_FALSE(run(1.5 * limit) < 1.0);    // the bound is within a factor 1.5 of the truth here
  EXPECT_LT(limit, 0.5 * verlet_dt_limit(w2max));
  EXPECT_FALSE(run(0.5 * verlet_dt_limit(w2max)) < 1.0);
}

/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// Kernel tests for the visco-elastic bumper (SPEC 1.3), no LAMMPS involved.
#include "bumper.h"

#include "gtest/gtest.h"

#include <array>
#include <cmath>
#include <limits>

using namespace CementKernel;

namespace {

const double ZERO[3] = {0.0, 0.0, 0.0};

double norm(const double *a)
{
  return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

// force on i from the energy by central differences along each axis
void numeric_force(const Bumper &p, const double dx[3], double f[3])
{
  const double h = 1e-7;
  for (int d = 0; d < 3; ++d) {
    double xp[3] = {dx[0], dx[1], dx[2]}, xm[3] = {dx[0], dx[1], dx[2]};
    xp[d] += h;
    xm[d] -= h;
    f[d] = -(bumper_energy(p, norm(xp)) - bumper_energy(p, norm(xm))) / (2 * h);
  }
}

// the overlap d = L - r of a head-on collision, m_eff d'' = F(d, d'), integrated with RK4 at a
// tiny step until the masses part: returns the restitution (exit speed / entry speed)
double restitution_by_ode(const Bumper &p, double meff, bool clamp)
{
  const double v0 = 1.0, dt = 1e-6 * bumper_contact_time(p.k, meff);
  auto acc = [&](double d, double dd) {
    // r = L - d, v_n = dr/dt = -dd
    const double f = clamp ? bumper_force(p, p.L - d, -dd) : p.k * d + p.gamma * dd;
    return f / meff * -1.0;    // the repulsion decelerates the approach: d'' = -F / m_eff
  };
  double d = 0.0, dd = v0;
  for (int s = 0; s < 100000000; ++s) {
    const double k1d = dd, k1v = acc(d, dd);
    const double k2d = dd + 0.5 * dt * k1v, k2v = acc(d + 0.5 * dt * k1d, dd + 0.5 * dt * k1v);
    const double k3d = dd + 0.5 * dt * k2v, k3v = acc(d + 0.5 * dt * k2d, dd + 0.5 * dt * k2v);
    const double k4d = dd + dt * k3v, k4v = acc(d + dt * k3d, dd + dt * k3v);
    d += dt / 6 * (k1d + 2 * k2d + 2 * k3d + k4d);
    dd += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (d <= 0.0) return -dd / v0;                              // the overlap closed
    if (clamp && dd < 0 && p.k * d + p.gamma * dd <= 0.0) return -dd / v0;    // force off for good
  }
  return NAN;
}

}    // namespace

TEST(Bumper, ForceAndEnergyValues)
{
  const Bumper p{1000.0, 1.0, 0.0};
  EXPECT_DOUBLE_EQ(bumper_force(p, 0.9, 0.0), 100.0);
  EXPECT_DOUBLE_EQ(bumper_energy(p, 0.9), 0.5 * 1000.0 * 0.01);
  EXPECT_DOUBLE_EQ(bumper_force(p, 1.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(bumper_energy(p, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(bumper_force(p, 1.5, -3.0), 0.0);    // beyond L: nothing, whatever the speed
  EXPECT_DOUBLE_EQ(bumper_energy(p, 1.5), 0.0);
  // the vector force pushes i away from j along the line of centres
  const double dx[3] = {0.3, -0.4, 0.0};    // r = 0.5
  double f[3], fpair;
  EXPECT_DOUBLE_EQ(bumper_compute(p, dx, ZERO, f, &fpair), 0.5 * 1000.0 * 0.25);
  EXPECT_NEAR(f[0], 500.0 * 0.6, 1e-12);
  EXPECT_NEAR(f[1], -500.0 * 0.8, 1e-12);
  EXPECT_DOUBLE_EQ(f[2], 0.0);
  EXPECT_NEAR(fpair * dx[0], f[0], 1e-12);
}

TEST(Bumper, ForceIsMinusGradientOfEnergy)
{
  const Bumper p{750.0, 1.3, 0.0};
  for (const auto &dx : {std::array<double, 3>{0.7, -0.2, 0.3}, {0.01, 0.02, -0.03},
                         {1.2, 0.1, 0.0}, {-0.4, 0.9, 0.5}, {1.0, 1.0, 1.0}}) {
    double f[3], fn[3];
    bumper_compute(p, dx.data(), ZERO, f);
    numeric_force(p, dx.data(), fn);
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(f[d], fn[d], 1e-5 * (1 + std::fabs(fn[d])));
  }
  // and -dE/dr along r, on both sides of L (the force is continuous, 0 at L)
  for (double r : {0.05, 0.5, 1.0, 1.29, 1.2999, 1.31, 2.0}) {
    const double h = 1e-7;
    const double fnum = -(bumper_energy(p, r + h) - bumper_energy(p, r - h)) / (2 * h);
    EXPECT_NEAR(bumper_force(p, r, 0.0), fnum, 1e-5) << "r=" << r;
  }
}

TEST(Bumper, DampingAddsAlongTheLineOfCentres)
{
  const Bumper p{1000.0, 1.0, 20.0};
  const double x[3] = {0.8 * 0.9, 0.0, 0.6 * 0.9};    // r = 0.9 along u = (0.8, 0, 0.6)
  // approaching at 1 m/s along the line (v_n = -1), plus a tangential speed that must not count
  const double dv[3] = {-0.8 + 0.6 * 5.0, 0.0, -0.6 - 0.8 * 5.0};
  double f[3];
  bumper_compute(p, x, dv, f);
  const double fmag = 1000.0 * 0.1 + 20.0 * 1.0;
  EXPECT_NEAR(f[0], fmag * 0.8, 1e-10);
  EXPECT_NEAR(f[1], 0.0, 1e-12);
  EXPECT_NEAR(f[2], fmag * 0.6, 1e-10);
  // separating at 1 m/s: the damping takes away
  EXPECT_NEAR(bumper_force(p, 0.9, 1.0), 100.0 - 20.0, 1e-12);
}

TEST(Bumper, ClampedNeverPulls)
{
  const Bumper p{1000.0, 1.0, 50.0};
  // separating fast at a small overlap: the unclamped law would pull
  EXPECT_LT(bumper_force_unclamped(p, 0.99, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(bumper_force(p, 0.99, 1.0), 0.0);
  const double dx[3] = {0.99, 0.0, 0.0}, dv[3] = {1.0, 0.0, 0.0};
  double f[3], fpair;
  const double e = bumper_compute(p, dx, dv, f, &fpair);
  EXPECT_DOUBLE_EQ(f[0], 0.0);
  EXPECT_DOUBLE_EQ(fpair, 0.0);
  EXPECT_NEAR(e, 0.5 * 1000.0 * 0.01 * 0.01, 1e-15);    // the energy is the elastic one, unclamped
  // on the edge: exactly balanced
  EXPECT_NEAR(bumper_force(p, 0.95, 1.0), 0.0, 1e-12);
  for (double r = 0.0; r < 1.2; r += 0.01)
    for (double vn = -5.0; vn <= 5.0; vn += 0.25) EXPECT_GE(bumper_force(p, r, vn), 0.0);
}

TEST(Bumper, DampingPowerIsWhatTheForceFallsShortOfTheElasticOne)
{
  // pdamp = (F_elastic - F) v_n: gamma v_n^2 while pushing, k (L - r) v_n once clamped, never < 0
  const Bumper p{1000.0, 1.0, 50.0};
  double fpair, pdamp;
  const double r = 0.9;
  bumper_pair(p, r * r, r * -2.0, fpair, &pdamp);    // approaching at 2 m/s
  EXPECT_NEAR(pdamp, 50.0 * 4.0, 1e-10);
  bumper_pair(p, r * r, r * 1.0, fpair, &pdamp);     // separating slowly: still pushing
  EXPECT_GT(fpair, 0.0);
  EXPECT_NEAR(pdamp, 50.0 * 1.0, 1e-10);
  bumper_pair(p, r * r, r * 3.0, fpair, &pdamp);     // separating fast: clamped
  EXPECT_DOUBLE_EQ(fpair, 0.0);
  EXPECT_NEAR(pdamp, 1000.0 * 0.1 * 3.0, 1e-10);
  EXPECT_LT(pdamp, 50.0 * 9.0);
  for (double rr = 0.05; rr < 1.0; rr += 0.05)
    for (double vn = -5.0; vn <= 5.0; vn += 0.25) {
      bumper_pair(p, rr * rr, rr * vn, fpair, &pdamp);
      EXPECT_GE(pdamp, 0.0) << "r=" << rr << " vn=" << vn;
    }
  bumper_pair(Bumper{1000.0, 1.0, 0.0}, r * r, r * -2.0, fpair, &pdamp);
  EXPECT_DOUBLE_EQ(pdamp, 0.0);
  bumper_pair(p, 0.0, 0.0, fpair, &pdamp);
  EXPECT_DOUBLE_EQ(pdamp, 0.0);
}

TEST(Bumper, CoincidentMassesGiveNoNaN)
{
  const Bumper p{1000.0, 1.0, 10.0};
  const double dv[3] = {1.0, -2.0, 0.5};
  double f[3], fpair = -1.0;
  const double e = bumper_compute(p, ZERO, dv, f, &fpair);
  for (double c : f) EXPECT_EQ(c, 0.0);
  EXPECT_EQ(fpair, 0.0);
  EXPECT_DOUBLE_EQ(e, 500.0);
  // and just off r = 0 the force is the finite k L, no blow-up
  const double tiny[3] = {1e-100, 0.0, 0.0};
  bumper_compute(p, tiny, ZERO, f);
  EXPECT_TRUE(std::isfinite(f[0]));
  EXPECT_NEAR(f[0], 1000.0, 1e-9);
}

TEST(Bumper, Mixing)
{
  EXPECT_DOUBLE_EQ(bumper_mix_series(500.0, 500.0), 500.0);          // like pairs unchanged
  EXPECT_DOUBLE_EQ(bumper_mix_series(100.0, 300.0), 150.0);          // 2 k1 k2 / (k1 + k2)
  EXPECT_DOUBLE_EQ(bumper_mix_series(0.0, 300.0), 0.0);              // no bumper, no contact
  EXPECT_DOUBLE_EQ(bumper_mix_series(0.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(bumper_mix_threshold(1.0, 2.0), 1.5);             // contact of two spheres
}

TEST(Bumper, MixingNeverOverflowsFiniteValues)
{
  // 2 k1 k2 / (k1 + k2) overflowed to inf for k = 1e200 per type
  EXPECT_DOUBLE_EQ(bumper_mix_series(1e200, 1e200), 1e200);
  EXPECT_DOUBLE_EQ(bumper_mix_series(1e200, 3e200), 1.5e200);
  const double big = std::numeric_limits<double>::max();
  EXPECT_DOUBLE_EQ(bumper_mix_series(big, big), big);
  EXPECT_TRUE(std::isfinite(bumper_mix_series(1e308, big)));
  EXPECT_DOUBLE_EQ(bumper_mix_series(1e-200, 1e-200), 1e-200);    // no underflow to 0 either
  EXPECT_DOUBLE_EQ(bumper_mix_series(1e-300, 3e-300), 1.5e-300);
  EXPECT_DOUBLE_EQ(bumper_mix_threshold(big, big), big);
}

TEST(Bumper, RestitutionFormulas)
{
  const double k = 1000.0, meff = 0.75;
  EXPECT_DOUBLE_EQ(bumper_restitution_clamped(k, 0.0, meff), 1.0);
  EXPECT_DOUBLE_EQ(bumper_restitution_linear(k, 0.0, meff), 1.0);
  EXPECT_NEAR(bumper_contact_time(k, meff), M_PI * std::sqrt(meff / k), 1e-15);
  // both formulas against an accurate integration of the contact, with and without the clamp
  for (double zeta : {0.02, 0.1, 0.3, 0.7}) {
    const double gamma = zeta * 2.0 * std::sqrt(k * meff);
    const Bumper p{k, 1.0, gamma};
    EXPECT_NEAR(bumper_damping_ratio(k, gamma, meff), zeta, 1e-14);
    EXPECT_NEAR(restitution_by_ode(p, meff, false), bumper_restitution_linear(k, gamma, meff), 1e-6)
        << "zeta=" << zeta;
    EXPECT_NEAR(restitution_by_ode(p, meff, true), bumper_restitution_clamped(k, gamma, meff), 1e-6)
        << "zeta=" << zeta;
    // the clamp only ever gives back more
    EXPECT_GT(bumper_restitution_clamped(k, gamma, meff), bumper_restitution_linear(k, gamma, meff));
  }
}

// the undamped inner-loop form is the general one with no normal speed (but for the rounding of
// one division: f / r instead of f * (1 / r))
TEST(Bumper, ElasticFormIsTheUndampedLaw)
{
  const Bumper p{800.0, 1.1, 0.0};
  for (int i = 0; i <= 1200; ++i) {
    const double r = 1.2 * i / 1000.0;
    const double rsq = r * r;
    double f_general = 0.0, f_elastic = 0.0;
    const double e_general = bumper_pair(p, rsq, 0.0, f_general);
    const double e_elastic = bumper_pair_elastic(p.k, p.L, rsq, f_elastic);
    if (rsq >= p.L * p.L) continue;    // the pair style never calls either there
    EXPECT_NEAR(f_elastic, f_general, 1e-15 * std::fabs(f_general)) << "r=" << r;
    EXPECT_EQ(e_elastic, e_general) << "r=" << r;
    EXPECT_TRUE(std::isfinite(f_elastic));
  }
  double fpair = 1.0;
  EXPECT_EQ(bumper_pair_elastic(p.k, p.L, 0.0, fpair), 0.5 * p.k * p.L * p.L);
  EXPECT_EQ(fpair, 0.0);    // coincident: no direction, no force
}

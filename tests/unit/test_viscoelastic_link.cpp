/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// Kernel tests for the atoms' visco-elastic link (SPEC 1.1), no LAMMPS involved.
#include "viscoelastic_link.h"

#include "gtest/gtest.h"

#include <array>
#include <cmath>

using namespace CementKernel;

namespace {

// force on i from the energy by central differences along each axis
void numeric_force(const ViscoelasticLink &p, const double dx[3], double f[3])
{
  const double h = 1e-6;
  for (int d = 0; d < 3; ++d) {
    double xp[3] = {dx[0], dx[1], dx[2]}, xm[3] = {dx[0], dx[1], dx[2]};
    xp[d] += h;
    xm[d] -= h;
    const double rp = std::sqrt(xp[0] * xp[0] + xp[1] * xp[1] + xp[2] * xp[2]);
    const double rm = std::sqrt(xm[0] * xm[0] + xm[1] * xm[1] + xm[2] * xm[2]);
    f[d] = -(link_energy(p, rp) - link_energy(p, rm)) / (2 * h);
  }
}

}    // namespace

TEST(ViscoelasticLink, ForceIsMinusGradientOfEnergy)
{
  const double zero[3] = {0, 0, 0};
  for (double r0 : {0.0, 0.5, 2.0}) {
    const ViscoelasticLink p{500.0, r0, 0.0};
    for (const auto &dx : {std::array<double, 3>{1.3, -0.2, 0.7}, {0.01, 0.02, -0.03},
                           {2.5, 0.0, 0.0}, {-0.4, 3.0, 1.0}}) {
      double f[3], fn[3];
      link_compute(p, dx.data(), zero, f);
      numeric_force(p, dx.data(), fn);
      for (int d = 0; d < 3; ++d) EXPECT_NEAR(f[d], fn[d], 1e-6 * (1 + std::fabs(fn[d]))) << "r0=" << r0;
    }
  }
}

TEST(ViscoelasticLink, RestLengthIsEquilibrium)
{
  const ViscoelasticLink p{1e3, 2.0, 0.0};
  const double dx[3] = {2.0, 0.0, 0.0}, zero[3] = {0, 0, 0};
  double f[3];
  EXPECT_DOUBLE_EQ(link_compute(p, dx, zero, f), 0.0);
  EXPECT_DOUBLE_EQ(f[0], 0.0);
  // stretched: pulls i back towards j (negative x), compressed: pushes away
  const double dxs[3] = {2.1, 0, 0}, dxc[3] = {1.9, 0, 0};
  link_compute(p, dxs, zero, f);
  EXPECT_NEAR(f[0], -100.0, 1e-9);
  link_compute(p, dxc, zero, f);
  EXPECT_NEAR(f[0], 100.0, 1e-9);
  EXPECT_NEAR(link_energy(p, 2.1), 0.5 * 1e3 * 0.01, 1e-12);
}

TEST(ViscoelasticLink, ZeroLengthIsIsotropicVectorSpring)
{
  const ViscoelasticLink p{200.0, 0.0, 3.0};
  const double dx[3] = {0.1, -0.2, 0.3}, dv[3] = {1.0, 0.5, -2.0};
  double f[3];
  const double e = link_compute(p, dx, dv, f);
  for (int d = 0; d < 3; ++d) EXPECT_DOUBLE_EQ(f[d], -200.0 * dx[d] - 3.0 * dv[d]);
  EXPECT_DOUBLE_EQ(e, 0.5 * 200.0 * (0.01 + 0.04 + 0.09));
}

TEST(ViscoelasticLink, CoincidentMassesGiveNoNaN)
{
  const double zero[3] = {0, 0, 0}, dv[3] = {1, 2, 3};
  for (double r0 : {0.0, 1.0}) {
    const ViscoelasticLink p{100.0, r0, 5.0};
    double f[3];
    const double e = link_compute(p, zero, dv, f);
    EXPECT_TRUE(std::isfinite(e));
    for (double c : f) EXPECT_TRUE(std::isfinite(c));
    EXPECT_DOUBLE_EQ(e, 0.5 * 100.0 * r0 * r0);
  }
  // r0 = 0: still the isotropic damping at coincidence
  const ViscoelasticLink p{100.0, 0.0, 5.0};
  double f[3];
  link_compute(p, zero, dv, f);
  EXPECT_DOUBLE_EQ(f[2], -15.0);
}

TEST(ViscoelasticLink, DampingOpposesRelativeRadialMotion)
{
  const ViscoelasticLink p{0.0, 1.0, 2.0};
  const double dx[3] = {1.0, 0.0, 0.0};
  double f[3];
  const double separating[3] = {0.5, 0.0, 0.0};    // i moving away from j
  link_compute(p, dx, separating, f);
  EXPECT_DOUBLE_EQ(f[0], -1.0);    // pulls i back
  const double approaching[3] = {-0.5, 0.0, 0.0};
  link_compute(p, dx, approaching, f);
  EXPECT_DOUBLE_EQ(f[0], 1.0);
  // tangential relative motion is not damped by a link of finite length
  const double sideways[3] = {0.0, 3.0, 0.0};
  link_compute(p, dx, sideways, f);
  EXPECT_DOUBLE_EQ(f[0], 0.0);
  EXPECT_DOUBLE_EQ(f[1], 0.0);
  // power dissipated is never positive
  for (const auto &dv : {std::array<double, 3>{0.3, -1, 2}, {-5, 0.1, 0.2}}) {
    link_compute(p, dx, dv.data(), f);
    EXPECT_LE(f[0] * dv[0] + f[1] * dv[1] + f[2] * dv[2], 0.0);
  }
}

TEST(ViscoelasticLink, DampingPowerIsMinusDampingForceDotDv)
{
  // pdamp = -(F_i - F_i,elastic) . dv: the energy ledger of bond_style viscoelastic
  const double dx[3] = {0.3, -0.7, 0.4}, dv[3] = {1.1, 0.4, -2.3};
  for (double r0 : {0.0, 0.5, 1.2}) {
    const ViscoelasticLink damped{40.0, r0, 3.0}, elastic{40.0, r0, 0.0};
    double f[3], fel[3], pdamp = -1.0, pel = -1.0;
    link_compute(damped, dx, dv, f, &pdamp);
    link_compute(elastic, dx, dv, fel, &pel);
    double expect = 0.0;
    for (int d = 0; d < 3; ++d) expect -= (f[d] - fel[d]) * dv[d];
    EXPECT_NEAR(pdamp, expect, 1e-12 * std::fabs(expect)) << "r0=" << r0;
    EXPECT_GT(pdamp, 0.0);
    EXPECT_DOUBLE_EQ(pel, 0.0);
  }
  // r0 = 0 is isotropic: the sideways motion is damped too, gamma |dv|^2
  double f[3], pdamp;
  link_compute(ViscoelasticLink{40.0, 0.0, 3.0}, dx, dv, f, &pdamp);
  EXPECT_NEAR(pdamp, 3.0 * (1.1 * 1.1 + 0.4 * 0.4 + 2.3 * 2.3), 1e-12);
  // coincident masses, r0 > 0: no force, nothing dissipated
  const double zero[3] = {0.0, 0.0, 0.0};
  link_compute(ViscoelasticLink{40.0, 1.0, 3.0}, zero, dv, f, &pdamp);
  EXPECT_DOUBLE_EQ(pdamp, 0.0);
}

TEST(ViscoelasticLink, StableTimestepLimit)
{
  // two unit masses on a k = 100 spring: m_eff = 0.5, omega = sqrt(200), dt_max = 2/omega
  EXPECT_NEAR(link_dt_limit(100.0, 1.0, 1.0), 2.0 / std::sqrt(200.0), 1e-15);
}

// link_spring() is bond_style viscoelastic's path for undamped links: the force and energy of
// link_compute() with gamma = 0, bit for bit, so a scene's trajectory does not depend on the path
TEST(ViscoelasticLink, SpringIsLinkComputeUndampedBitForBit)
{
  const double zero[3] = {0, 0, 0};
  unsigned s = 12345u;
  auto uni = [&s]() {
    s = 1664525u * s + 1013904223u;
    return (s >> 8) * (1.0 / 16777216.0) - 0.5;
  };
  for (double r0 : {0.0, 0.0213, 1.7}) {
    for (double kk : {1.0, 500.0, 3.3e4}) {
      const ViscoelasticLink p{kk, r0, 0.0};
      for (int n = 0; n < 2000; ++n) {
        const double sc = (n % 3 == 0) ? 1e-3 : (n % 3 == 1) ? 0.05 : 4.0;
        const double dx[3] = {sc * uni(), sc * uni(), sc * uni()};
        double f1[3], f2[3], e2 = -1.0;
        const double e1 = link_compute(p, dx, zero, f1);
        link_spring(p, dx, f2, &e2);
        for (int d = 0; d < 3; ++d) EXPECT_EQ(f1[d], f2[d]) << "r0=" << r0 << " k=" << kk << " n=" << n;
        EXPECT_EQ(e1, e2);
        double f3[3];
        link_spring(p, dx, f3);    // no energy asked: the same force
        for (int d = 0; d < 3; ++d) EXPECT_EQ(f1[d], f3[d]);
      }
    }
  }
  // a link of zero length: no force, the energy of its compression
  const ViscoelasticLink p{500.0, 0.5, 0.0};
  const double dx[3] = {0, 0, 0};
  double f[3], e;
  link_spring(p, dx, f, &e);
  EXPECT_EQ(f[0], 0.0);
  EXPECT_DOUBLE_EQ(e, 0.5 * 500.0 * 0.25);
}

/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// Kernel tests for the cement law, no LAMMPS involved.
#include "cement_law.h"
#include "cement_state.h"

#include "gtest/gtest.h"

#include <cmath>
#include <vector>
#include <cstring>

using namespace CementKernel;

namespace {

const CementZones FIG11 = cement_zones_relative(1.0, 0.20, 0.02, 500.0, 500.0, 500.0);
const CementZones ODD{0.7, 0.13, 0.05, 900.0, 350.0, 120.0};    // all slopes and widths differ

double F(const CementZones &p, double r)
{
  double e;
  int z;
  return cement_force(p, r, e, z);
}
double E(const CementZones &p, double r)
{
  double e;
  int z;
  cement_force(p, r, e, z);
  return e;
}
int Z(const CementZones &p, double r)
{
  double e;
  int z;
  cement_force(p, r, e, z);
  return z;
}

// integral_r^r2 F by composite Simpson, far finer than the law's features
double integral_to_break(const CementZones &p, double r)
{
  const double r2 = cement_break_distance(p);
  const int n = 200000;
  const double h = (r2 - r) / n;
  double s = F(p, r) + F(p, r2);
  for (int i = 1; i < n; ++i) s += F(p, r + i * h) * ((i % 2) ? 4.0 : 2.0);
  return s * h / 3.0;
}

}    // namespace

TEST(CementLaw, ForceAtEveryNodeAndZoneBoundary)
{
  for (const auto &p : {FIG11, ODD}) {
    const double r1 = p.r0 + p.z2, r2 = r1 + p.z3;
    EXPECT_DOUBLE_EQ(F(p, p.r0), 0.0);
    EXPECT_NEAR(F(p, p.r0 + 0.5 * p.z2), -0.5 * p.k2 * p.z2, 1e-12);
    EXPECT_NEAR(F(p, r1), 0.0, 1e-12);
    EXPECT_NEAR(F(p, r1 + 0.5 * p.z3), 0.5 * p.k3 * p.z3, 1e-12);
    EXPECT_DOUBLE_EQ(F(p, r2), 0.0);
    EXPECT_DOUBLE_EQ(F(p, r2 + 1.0), 0.0);
    EXPECT_NEAR(F(p, 0.5 * p.r0), 0.5 * p.k1 * p.r0, 1e-12);
    // slopes inside each half tent
    const double h = 1e-3 * p.z3;
    EXPECT_NEAR((F(p, p.r0 + 2 * h) - F(p, p.r0 + h)) / h, -p.k2, 1e-6 * p.k2);
    EXPECT_NEAR((F(p, r1 - h) - F(p, r1 - 2 * h)) / h, p.k2, 1e-6 * p.k2);
    EXPECT_NEAR((F(p, r1 + 2 * h) - F(p, r1 + h)) / h, p.k3, 1e-6 * p.k3);
    EXPECT_NEAR((F(p, r2 - h) - F(p, r2 - 2 * h)) / h, -p.k3, 1e-6 * p.k3);
    EXPECT_NEAR((F(p, p.r0 - h) - F(p, p.r0 - 2 * h)) / h, -p.k1, 1e-6 * p.k1);
  }
}

TEST(CementLaw, ZonesAreTheSpecsRanges)
{
  const auto &p = ODD;
  const double r1 = p.r0 + p.z2, r2 = r1 + p.z3;
  EXPECT_EQ(Z(p, 0.0), ZONE_STOP);
  EXPECT_EQ(Z(p, std::nextafter(p.r0, 0.0)), ZONE_STOP);
  EXPECT_EQ(Z(p, p.r0), ZONE_COHESION);
  EXPECT_EQ(Z(p, std::nextafter(r1, 0.0)), ZONE_COHESION);
  EXPECT_EQ(Z(p, r1), ZONE_ANTIREASSEMBLY);
  EXPECT_EQ(Z(p, std::nextafter(r2, 0.0)), ZONE_ANTIREASSEMBLY);
  EXPECT_EQ(Z(p, r2), ZONE_FREE);
  EXPECT_EQ(cement_zone(p, p.r0), ZONE_COHESION);
  EXPECT_EQ(cement_zone(p, r2), ZONE_FREE);
}

TEST(CementLaw, ContinuousEverywhere)
{
  for (const auto &p : {FIG11, ODD}) {
    const double r1 = p.r0 + p.z2, r2 = r1 + p.z3;
    for (double rb : {p.r0, p.r0 + 0.5 * p.z2, r1, r1 + 0.5 * p.z3, r2}) {
      const double eps = 1e-10;
      EXPECT_NEAR(F(p, rb - eps), F(p, rb + eps), 1e-6) << "rb=" << rb;
      EXPECT_NEAR(E(p, rb - eps), E(p, rb + eps), 1e-8) << "rb=" << rb;
    }
  }
}

TEST(CementLaw, EnergyIsTheIntegralOfForceToTheBreak)
{
  for (const auto &p : {FIG11, ODD}) {
    const double r2 = cement_break_distance(p);
    for (double r : {0.0, 0.3 * p.r0, p.r0, p.r0 + 0.3 * p.z2, p.r0 + 0.5 * p.z2, p.r0 + 0.9 * p.z2,
                     p.r0 + p.z2 + 0.25 * p.z3, p.r0 + p.z2 + 0.75 * p.z3})
      EXPECT_NEAR(E(p, r), integral_to_break(p, r), 1e-9 * (1 + std::fabs(E(p, r)))) << "r=" << r;
    EXPECT_EQ(E(p, r2), 0.0);
    EXPECT_EQ(E(p, r2 + 5.0), 0.0);
  }
}

TEST(CementLaw, ForceIsMinusDerivativeOfEnergy)
{
  for (const auto &p : {FIG11, ODD}) {
    const double r2 = cement_break_distance(p);
    const double h = 1e-7;
    for (int i = 1; i < 400; ++i) {
      const double r = r2 * 1.2 * i / 400.0;
      const double num = -(E(p, r + h) - E(p, r - h)) / (2 * h);
      // away from the kinks the central difference is exact to rounding
      EXPECT_NEAR(F(p, r), num, 1e-5 * (1 + std::fabs(num)) + 2 * p.k1 * h) << "r=" << r;
    }
  }
}

TEST(CementLaw, StrengthAndBreakEnergyOfSpec)
{
  for (const auto &p : {FIG11, ODD}) {
    EXPECT_DOUBLE_EQ(cement_strength(p), 0.5 * p.k2 * p.z2);
    // the strength is the largest pull of the curve
    double fmin = 0.0;
    for (int i = 0; i <= 10000; ++i) fmin = std::min(fmin, F(p, p.r0 + p.z2 * i / 10000.0));
    EXPECT_NEAR(-fmin, cement_strength(p), 1e-12);
    // energy to break from rest: E(r0) = -(k2 z2^2/4 - k3 z3^2/4)
    EXPECT_NEAR(-E(p, p.r0), cement_break_energy(p), 1e-12);
    EXPECT_NEAR(cement_break_energy(p), 0.25 * (p.k2 * p.z2 * p.z2 - p.k3 * p.z3 * p.z3), 1e-15);
  }
  // Figure 11 (r0 = 1): strength 50, break energy 5 - 0.05
  EXPECT_NEAR(cement_strength(FIG11), 50.0, 1e-12);
  EXPECT_NEAR(cement_break_energy(FIG11), 4.95, 1e-12);
  EXPECT_NEAR(cement_break_distance(FIG11), 1.22, 1e-15);
}

TEST(CementLaw, RelativeWidthsAreFractionsOfR0)
{
  const auto p = cement_zones_relative(0.02, 0.1, 0.02, 100, 200, 300);
  EXPECT_DOUBLE_EQ(p.z2, 0.002);
  EXPECT_DOUBLE_EQ(p.z3, 0.0004);
  EXPECT_DOUBLE_EQ(p.k1, 100);
  EXPECT_DOUBLE_EQ(p.k2, 200);
  EXPECT_DOUBLE_EQ(p.k3, 300);
}

TEST(CementLaw, DegenerateZones)
{
  // z3 = 0: zone 3 is empty, the bond goes from cohesion straight to free at r1 = r2
  const CementZones noz3{1.0, 0.1, 0.0, 500, 500, 500};
  EXPECT_EQ(Z(noz3, 1.0999), ZONE_COHESION);
  EXPECT_EQ(Z(noz3, 1.1), ZONE_FREE);
  EXPECT_NEAR(-E(noz3, 1.0), 0.25 * 500 * 0.01, 1e-12);
  EXPECT_NEAR(E(noz3, 1.05), integral_to_break(noz3, 1.05), 1e-10);
  // k3 = 0: zone 3 exists but is flat
  const CementZones nok3{1.0, 0.1, 0.05, 500, 500, 0};
  EXPECT_EQ(Z(nok3, 1.12), ZONE_ANTIREASSEMBLY);
  EXPECT_EQ(F(nok3, 1.12), 0.0);
  EXPECT_EQ(E(nok3, 1.12), 0.0);
  EXPECT_NEAR(-E(nok3, 1.0), 1.25, 1e-12);
  // r = 0: finite, the full stop force and energy
  for (const auto &p : {FIG11, ODD, noz3, nok3}) {
    EXPECT_NEAR(F(p, 0.0), p.k1 * p.r0, 1e-12);
    EXPECT_TRUE(std::isfinite(E(p, 0.0)));
    EXPECT_NEAR(E(p, 0.0), 0.5 * p.k1 * p.r0 * p.r0 - cement_break_energy(p), 1e-12);
  }
  // r0 = 0 with absolute widths: no stop zone, the bond attracts from r = 0
  const CementZones zero{0.0, 0.1, 0.02, 500, 500, 500};
  EXPECT_EQ(Z(zero, 0.0), ZONE_COHESION);
  EXPECT_EQ(F(zero, 0.0), 0.0);
}

TEST(CementNodes, ZonesAsNodesGiveTheSameLaw)
{
  for (const auto &p : {FIG11, ODD}) {
    const CementNodes q = cement_zones_as_nodes(p);
    const double r2 = cement_break_distance(p);
    for (int i = 0; i <= 1000; ++i) {
      const double r = 1.1 * r2 * i / 1000.0;
      double e, en;
      int z, seg;
      const double f = cement_force(p, r, e, z);
      const double fn = cement_nodes_force(q, r - p.r0, en, seg);
      EXPECT_NEAR(fn, f, 1e-9 * (1 + std::fabs(f))) << "r=" << r;
      EXPECT_NEAR(en, e, 1e-9 * (1 + std::fabs(e))) << "r=" << r;
      EXPECT_EQ(cement_nodes_zone(r - p.r0, fn, q), z) << "r=" << r;
    }
  }
}

TEST(CementNodes, JumpIsRightContinuousAndEnergyExact)
{
  // a cohesive ramp that jumps to a repulsive step, then free
  CementNodes q;
  const double d[6] = {-1.0, 0.0, 0.1, 0.1, 0.12, 0.12};
  const double f[6] = {500.0, 0.0, -50.0, 2.0, 2.0, 0.0};
  q.n = 6;
  for (int i = 0; i < 6; ++i) {
    q.d[i] = d[i];
    q.f[i] = f[i];
  }
  ASSERT_EQ(cement_nodes_finalize(q), nullptr);
  double e;
  int seg;
  EXPECT_NEAR(cement_nodes_force(q, 0.0999999, e, seg), -50.0, 1e-3);
  EXPECT_DOUBLE_EQ(cement_nodes_force(q, 0.1, e, seg), 2.0);
  EXPECT_DOUBLE_EQ(cement_nodes_force(q, 0.11, e, seg), 2.0);
  EXPECT_NEAR(e, 2.0 * 0.01, 1e-14);
  EXPECT_DOUBLE_EQ(cement_nodes_force(q, 0.12, e, seg), 0.0);
  EXPECT_EQ(e, 0.0);
  EXPECT_EQ(seg, 5);
  // at rest: E = 2*0.02 - 50*0.1/2
  cement_nodes_force(q, 0.0, e, seg);
  EXPECT_NEAR(e, 0.04 - 2.5, 1e-12);
  // below the first node the first segment is extended
  EXPECT_NEAR(cement_nodes_force(q, -1.5, e, seg), 750.0, 1e-9);
  EXPECT_EQ(seg, -1);
  EXPECT_NEAR(e, 0.04 - 2.5 + 0.5 * 500 * 1.5 * 1.5, 1e-9);
  // -dE/dd = F away from the jump
  const double h = 1e-7;
  for (double x : {-0.7, -0.2, 0.03, 0.07, 0.105, 0.115}) {
    double ep, em;
    const double fx = cement_nodes_force(q, x, e, seg);
    cement_nodes_force(q, x + h, ep, seg);
    cement_nodes_force(q, x - h, em, seg);
    EXPECT_NEAR(-(ep - em) / (2 * h), fx, 1e-5 * (1 + std::fabs(fx))) << "d=" << x;
  }
  EXPECT_EQ(cement_nodes_zone(0.05, -25.0, q), ZONE_COHESION);
  EXPECT_EQ(cement_nodes_zone(0.11, 2.0, q), ZONE_ANTIREASSEMBLY);
  EXPECT_EQ(cement_nodes_zone(-0.1, 50.0, q), ZONE_STOP);
  EXPECT_EQ(cement_nodes_zone(0.12, 0.0, q), ZONE_FREE);
}

TEST(CementNodes, FinalizeRejectsBadLaws)
{
  CementNodes q;
  q.n = 1;
  EXPECT_NE(cement_nodes_finalize(q), nullptr);
  q.n = 33;
  EXPECT_NE(cement_nodes_finalize(q), nullptr);
  q.n = 3;
  q.d[0] = 0.0, q.d[1] = 0.2, q.d[2] = 0.1;
  EXPECT_STREQ(cement_nodes_finalize(q), "node distances must not decrease");
  q.d[2] = 0.3;
  q.f[1] = NAN;
  EXPECT_STREQ(cement_nodes_finalize(q), "node values must be finite");
  q.f[1] = -1.0;
  EXPECT_EQ(cement_nodes_finalize(q), nullptr);
  q.n = 2;
  q.d[0] = q.d[1] = 0.1;
  EXPECT_STREQ(cement_nodes_finalize(q), "the last node must lie beyond the first");
}

// The inner loop of bond_style cement evaluates the prepared, branch-free form; it must be the
// two-branch law of SPEC 1.2 (written out here independently) to the bit, force and energy.
TEST(CementLaw, PreparedFormIsTheTwoBranchLawToTheBit)
{
  for (const auto &p : {FIG11, ODD}) {
    const CementZonesPrepared q = cement_prepare(p);
    const double r1 = p.r0 + p.z2;
    EXPECT_EQ(q.r1, r1);
    EXPECT_EQ(q.r2, cement_break_distance(p));
    // the grid, and the borders of zones 1-2 themselves (r0, the middle of the tent, r1) and
    // their neighbouring doubles
    std::vector<double> rs;
    for (int i = 0; i <= 20000; ++i) rs.push_back(1.2 * q.r2 * i / 20000.0);
    for (double b : {p.r0, p.r0 + 0.5 * p.z2, r1})
      for (double r : {std::nextafter(b, 0.0), b, std::nextafter(b, HUGE_VAL)}) rs.push_back(r);
    // bond_style cement's loop calls cement_force_near_rest() with its per-bond copy of these
    const double w[3] = {q.z2, -q.k1, -q.k2};
    for (const double r : rs) {
      double e_ref = 0.0, f_ref = 0.0;
      if (r < r1) {
        const double s = r - p.r0, t = p.z2 - s;
        const double e3 = 0.25 * p.k3 * p.z3 * p.z3, e2 = -0.25 * p.k2 * p.z2 * p.z2;
        if (s < 0.0) {
          f_ref = -p.k1 * s;
          e_ref = e3 + e2 + 0.5 * p.k1 * s * s;
        } else if (s <= t) {
          f_ref = -p.k2 * s;
          e_ref = e3 + e2 + 0.5 * p.k2 * s * s;
        } else {
          f_ref = -p.k2 * t;
          e_ref = e3 + e2 + (-e2 - 0.5 * p.k2 * t * t);
        }
      } else {
        f_ref = F(p, r);    // zones 3 and 4: one branch each, unchanged
        e_ref = E(p, r);
      }
      double e = -1.0, e_unused = -1.0;
      int z = 0, z_noenergy = 0;
      const double f = cement_force<true>(q, r, e, z);
      const double f_noenergy = cement_force<false>(q, r, e_unused, z_noenergy);
      EXPECT_EQ(f + 0.0, f_ref + 0.0) << "r=" << r;    // + 0.0: the sign of a zero may differ
      EXPECT_EQ(e, e_ref) << "r=" << r;
      EXPECT_EQ(f_noenergy, f) << "r=" << r;
      EXPECT_EQ(z_noenergy, z);
      EXPECT_EQ(e_unused, -1.0);    // not touched without ENERGY
      EXPECT_EQ(z, cement_zone(p, r)) << "r=" << r;
      if (r < q.r1) {
        int z_near = 0;
        EXPECT_EQ(cement_force_near_rest(q.r0, w, r, z_near), f) << "r=" << r;
        EXPECT_EQ(z_near, z);
      }
    }
  }
}

TEST(CementNodes, SlopesAndForceWithoutEnergy)
{
  const CementNodes q = cement_zones_as_nodes(ODD);
  for (int i = 0; i < q.n - 1; ++i) {
    const double w = q.d[i + 1] - q.d[i];
    EXPECT_EQ(q.slope[i], (q.f[i + 1] - q.f[i]) / w);
  }
  for (int i = 0; i <= 1000; ++i) {
    const double d = -ODD.r0 + 1.2 * (ODD.r0 + ODD.z2 + ODD.z3) * i / 1000.0;
    double e = 0.0, e_unused = -1.0;
    int seg = 0, seg2 = 0;
    EXPECT_EQ(cement_nodes_force<false>(q, d, e_unused, seg2), cement_nodes_force(q, d, e, seg));
    EXPECT_EQ(seg, seg2);
    EXPECT_EQ(e_unused, -1.0);
  }
}

// Below cement_nodes_bonded_extension() a node law is in zone 1 or 2 whatever d: the fast path
// of bond_style cement relies on it.
TEST(CementNodes, BondedExtensionBoundsZonesOneAndTwo)
{
  auto law = [](std::initializer_list<double> dd, std::initializer_list<double> ff) {
    CementNodes q;
    q.n = static_cast<int>(dd.size());
    int i = 0;
    for (double x : dd) q.d[i++] = x;
    i = 0;
    for (double x : ff) q.f[i++] = x;
    EXPECT_EQ(cement_nodes_finalize(q), nullptr);
    return q;
  };
  // the 4-zone law as nodes: zone 3 starts at z2
  const CementNodes a = cement_zones_as_nodes(ODD);
  EXPECT_DOUBLE_EQ(cement_nodes_bonded_extension(a), ODD.z2);
  EXPECT_EQ(cement_nodes_first_at_or_beyond(a, ODD.z2), 3);    // nodes -r0, 0, z2/2, z2, ...
  EXPECT_EQ(cement_nodes_first_at_or_beyond(a, 1e9), a.n);
  // a repulsive step after a jump: zone 3 starts at the jump
  const CementNodes b = law({-1.0, 0.0, 0.1, 0.1, 0.12, 0.12}, {500.0, 0.0, -50.0, 2.0, 2.0, 0.0});
  EXPECT_EQ(cement_nodes_bonded_extension(b), 0.1);
  // cohesive to the end: the last node
  const CementNodes c = law({-1.0, 0.0, 0.3}, {100.0, 0.0, -5.0});
  EXPECT_EQ(cement_nodes_bonded_extension(c), 0.3);
  // still repulsive just beyond r0: no fast extension at all
  const CementNodes d = law({-1.0, 0.05, 0.3}, {100.0, -5.0, 0.0});
  EXPECT_EQ(cement_nodes_bonded_extension(d), 0.0);
  // a first node beyond r0: its extension may repel below it
  const CementNodes g = law({0.05, 0.3}, {-5.0, 0.0});
  EXPECT_EQ(cement_nodes_bonded_extension(g), 0.0);
  for (const CementNodes *q : {&a, &b, &c, &d, &g}) {
    const double lim = cement_nodes_bonded_extension(*q);
    for (int i = 0; i < 2000; ++i) {
      const double x = -1.0 + (lim + 1.0) * i / 2000.0;    // below the limit
      double e;
      int seg;
      const double fx = cement_nodes_force(*q, x, e, seg);
      const int zone = cement_nodes_zone(x, fx, *q);
      EXPECT_TRUE(zone == ZONE_STOP || zone == ZONE_COHESION) << "d=" << x << " zone " << zone;
      // below the limit the nodes from the first at or beyond it need no counting: the same bits
      const int kend = cement_nodes_first_at_or_beyond(*q, lim);
      double e2;
      int seg2;
      EXPECT_EQ(cement_nodes_force(*q, x, e2, seg2, kend), fx) << "d=" << x;
      EXPECT_EQ(e2, e);
      EXPECT_EQ(seg2, seg);
    }
  }
}

TEST(CementLaw, AnchorPullsBackAlongItsLineUntilItBreaks)
{
  // a foundation (rest length 0): zone 2 at a stretch s < z2 pulls back with k2 s along -dx,
  // its energy the law's at r = s; beyond the break distance no force and ZONE_FREE
  const CementZones p{0.0, 0.001, 0.002, 1e5, 1e5, 1e5};
  const CementZonesPrepared q = cement_prepare(p);
  const double s = 0.0004, dir[3] = {0.6, 0.0, -0.8};
  const double dx[3] = {s * dir[0], s * dir[1], s * dir[2]};
  double f[3] = {1.0, 2.0, 3.0}, e = -1.0;
  EXPECT_EQ(cement_anchor(q, dx, f, e), ZONE_COHESION);
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(f[d], (d + 1.0) - 1e5 * s * dir[d], 1e-12) << d;
  EXPECT_DOUBLE_EQ(e, E(p, s));
  const double far[3] = {0.0, 0.0, 0.0031};
  double g[3] = {0.0, 0.0, 0.0};
  EXPECT_EQ(cement_anchor(q, far, g, e), ZONE_FREE);
  EXPECT_EQ(g[0] + g[1] + g[2], 0.0);
  EXPECT_EQ(e, 0.0);
  // at the anchor itself: no direction, no force
  const double at[3] = {0.0, 0.0, 0.0};
  EXPECT_EQ(cement_anchor(q, at, g, e), ZONE_COHESION);
  EXPECT_EQ(g[0] + g[1] + g[2], 0.0);
}

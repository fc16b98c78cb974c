// Kernel tests for the stable-timestep bound (kernels/stability.h), no LAMMPS involved.
#include "stability.h"

#include "gtest/gtest.h"

#include <cmath>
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

/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// Kernel tests of the contact ledger (kernels/contact_ledger.h), the one fix ground and the
// frictional pairs of pair_style bumper keep: a step's value by hand, and a mass bouncing off
// the ground under velocity-Verlet, whose kinetic energy lost over the whole contact is the
// sum of the steps' values to rounding (the trapezoidal work is what the integrator conserves;
// the term dt^2 (F_n+1^2 - F_n^2) / 8m it leaves per step telescopes to 0 from F = 0 to F = 0).
#include "contact_ledger.h"
#include "ground_contact.h"

#include "gtest/gtest.h"

#include <cmath>

using namespace CementKernel;

TEST(ContactLedger, OneStepByHand)
{
  // work dt (F_before + F) . v / 2 = 0.25 (4 * 2 - 1 * 1) = 1.75, elastic energy up by 1
  const double fb[3] = {1.0, 0.0, 2.0}, f[3] = {3.0, 1.0, -2.0}, v[3] = {2.0, -1.0, 5.0};
  EXPECT_DOUBLE_EQ(contact_step_dissipation(fb, f, v, 1.0, 2.0, 0.5), -1.75 - 1.0);
  // the step a contact ends: no force, no energy left, the work of the last force
  const double none[3] = {0.0, 0.0, 0.0};
  EXPECT_DOUBLE_EQ(contact_step_dissipation(fb, none, v, 1.5, 0.0, 0.5), -0.25 * 12.0 + 1.5);
}

TEST(ContactLedger, ClosesOverABounceUnderVelocityVerlet)
{
  for (const double gamma_n : {0.0, 5.0, 80.0}) {
    GroundContact law;
    law.kn = 1e4;
    law.gamma_n = gamma_n;
    const double m = 0.5, dt = 1e-4, n[3] = {0.0, 0.0, 1.0};
    double x[3] = {0.0, 0.0, 0.001}, v[3] = {0.3, 0.0, -1.0}, xi[3] = {0.0, 0.0, 0.0};
    int state = GROUND_FREE;
    GroundForce gf;
    double f[3] = {0.0, 0.0, 0.0}, e = 0.0, dissipated = 0.0;
    const double ke0 = 0.5 * m * (v[0] * v[0] + v[2] * v[2]);
    bool touched = false;
    for (int step = 0; step < 4000; ++step) {
      for (int d = 0; d < 3; ++d) v[d] += 0.5 * dt * f[d] / m;
      for (int d = 0; d < 3; ++d) x[d] += dt * v[d];
      ground_contact(law, -x[2], n, v, dt, true, xi, state, gf);
      dissipated += contact_step_dissipation(f, gf.f, v, e, gf.energy, dt);
      for (int d = 0; d < 3; ++d) f[d] = gf.f[d];
      e = gf.energy;
      for (int d = 0; d < 3; ++d) v[d] += 0.5 * dt * f[d] / m;
      touched = touched || state != GROUND_FREE;
    }
    ASSERT_TRUE(touched);
    ASSERT_GT(x[2], 0.0);    // gone again
    const double ke = 0.5 * m * (v[0] * v[0] + v[2] * v[2]);
    EXPECT_NEAR(ke + dissipated, ke0, 1e-12 * ke0) << "gamma_n " << gamma_n;
    if (gamma_n > 0.0) EXPECT_GT(dissipated, 0.01 * ke0);
  }
}

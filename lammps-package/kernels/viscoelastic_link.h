/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   CEMENT package: the unbreakable visco-elastic link inside an atom.
   Header-only, no LAMMPS: used by bond_style viscoelastic, the builders
   and the kernel tests.

   With dx = x_i - x_j, dv = v_i - v_j, r = |dx|, u = dx / r:
     r0 > 0:  F_i = [-k (r - r0) - gamma (dv . u)] u        (along the link)
     r0 = 0:  F_i = -k dx - gamma dv                        (isotropic, no 1/r)
     E = k (r - r0)^2 / 2,  F_j = -F_i.
   k is the slope (force per length) as in the paper, so the harmonic
   equivalent is bond_style harmonic with K = k/2.
------------------------------------------------------------------------- */

#ifndef CEMENT_KERNEL_VISCOELASTIC_LINK_H
#define CEMENT_KERNEL_VISCOELASTIC_LINK_H

#include "kernel_function.h"

#include <cmath>

namespace CementKernel {

struct ViscoelasticLink {
  double k = 0.0;        // stiffness (force/length)
  double r0 = 0.0;       // rest length (length); 0 = zero-length isotropic spring
  double gamma = 0.0;    // damping (force*time/length)
};

// Elastic energy at distance r.
CEMENT_KERNEL_FUNCTION double link_energy(const ViscoelasticLink &p, double r)
{
  const double dr = r - p.r0;
  return 0.5 * p.k * dr * dr;
}

// Scalar force along the link at distance r, with radial speed vr = dv . u
// (positive = repulsive, i.e. pushing i away from j).
CEMENT_KERNEL_FUNCTION double link_force(const ViscoelasticLink &p, double r, double vr)
{
  return -p.k * (r - p.r0) - p.gamma * vr;
}

// Force on i (fi), given dx = x_i - x_j and dv = v_i - v_j; returns the elastic energy.
// Coincident masses give a finite answer: for r0 = 0 the law is isotropic; for r0 > 0 the
// direction is undefined at r = 0 and the force is 0 there (as bond_style harmonic does).
// pdamp (optional) receives the power the dashpot takes out of the pair, -F_damp,i . dv >= 0:
// gamma |dv|^2 for r0 = 0 (isotropic), gamma (dv . u)^2 along the link for r0 > 0.
CEMENT_KERNEL_FUNCTION double link_compute(const ViscoelasticLink &p, const double dx[3], const double dv[3],
                           double fi[3], double *pdamp = nullptr)
{
  const double rsq = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
  if (p.r0 == 0.0) {
    for (int d = 0; d < 3; ++d) fi[d] = -p.k * dx[d] - p.gamma * dv[d];
    if (pdamp) *pdamp = p.gamma * (dv[0] * dv[0] + dv[1] * dv[1] + dv[2] * dv[2]);
    return 0.5 * p.k * rsq;
  }
  const double r = std::sqrt(rsq);
  if (r == 0.0) {
    fi[0] = fi[1] = fi[2] = 0.0;
    if (pdamp) *pdamp = 0.0;
    return link_energy(p, r);
  }
  const double rinv = 1.0 / r;
  const double vr = (dx[0] * dv[0] + dx[1] * dv[1] + dx[2] * dv[2]) * rinv;
  const double fbond = link_force(p, r, vr) * rinv;
  for (int d = 0; d < 3; ++d) fi[d] = fbond * dx[d];
  if (pdamp) *pdamp = p.gamma * vr * vr;
  return link_energy(p, r);
}

// Largest stable velocity-Verlet timestep of one undamped link between masses m1 and m2:
// dt < 2 / omega, omega = sqrt(k / m_eff), m_eff = m1 m2 / (m1 + m2).
// The undamped link (gamma = 0, velocities not read): the force on i and, when energy is not
// null, the energy. The hot path of bond_style viscoelastic, whose links are most of a scene's
// bonds (the column: 1023 links, 135 cement bonds). Bit for bit the force and energy of
// link_compute() with gamma = 0 (the same operations in the same order: (-k (r - r0)) / r as a
// product with 1 / r), so that a scene gives the same trajectory on either path (tested).
CEMENT_KERNEL_FUNCTION void link_spring(const ViscoelasticLink &p, const double dx[3], double fi[3],
                        double *energy = nullptr)
{
  const double rsq = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
  if (p.r0 == 0.0) {
    for (int d = 0; d < 3; ++d) fi[d] = -p.k * dx[d];
    if (energy) *energy = 0.5 * p.k * rsq;
    return;
  }
  const double r = std::sqrt(rsq);
  const double dr = r - p.r0;
  if (r == 0.0) {
    fi[0] = fi[1] = fi[2] = 0.0;
  } else {
    const double fbond = (-p.k * dr) * (1.0 / r);
    for (int d = 0; d < 3; ++d) fi[d] = fbond * dx[d];
  }
  if (energy) *energy = 0.5 * p.k * dr * dr;
}

inline double link_dt_limit(double k, double m1, double m2)
{
  const double meff = m1 * m2 / (m1 + m2);
  return 2.0 / std::sqrt(k / meff);
}

}    // namespace CementKernel

#endif

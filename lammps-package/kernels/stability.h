/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   CEMENT package: the largest stable velocity-Verlet timestep of a network
   of point masses joined by springs. Header-only, no LAMMPS: used by
   fix dt/advisor, the builders and the tests.

   The angular frequencies of the network are the square roots of the
   eigenvalues of M^-1/2 K M^-1/2. Block Gershgorin bounds the largest one:
     omega_max^2 <= max_i [ sum_j k_ij / m_i  +  sum_j k_ij / sqrt(m_i m_j) ]
   (the norm of each 3x3 block k_ij u u^T is k_ij). The bound is exact for
   two masses on one spring (k / m_eff) and for the middle of a long chain
   (4 k / m). Velocity-Verlet is stable while dt < 2 / omega_max.

   Damping. Dashpots (force -gamma_ij times the relative velocity along the
   link, or -gamma v to a fixed ground) add a damping matrix C with the same
   block structure; its rate at atom i is bounded the same way:
     c_i = sum_j gamma_ij / m_i + sum_j gamma_ij / sqrt(m_i m_j).
   LAMMPS's velocity-Verlet (v += f dt/2m; x += v dt; f(x, v); v += f dt/2m)
   evaluates a velocity-dependent force with the half-step velocity, so it is
   the leapfrog x_{n+1} = x_n + h u, u' = u - h (K x_{n+1} + C u) (u the
   half-step velocity, mass-normalised). For the scalar oscillator
   x'' = -w^2 x - c x' its matrix [[1, h], [-w^2 h, 1 - c h - w^2 h^2]] has
   det 1 - c h and trace 2 - c h - w^2 h^2; both roots lie in the unit disc
   (Schur-Cohn) iff c h < 2 and 4 - 2 c h - w^2 h^2 > 0, the latter the
   tighter: h < 4 / (c + sqrt(c^2 + 4 w^2)) = 2 (sqrt(1 + zeta^2) - zeta) / w,
   zeta = c / (2 w). (The other root of the boundary is lambda = -1: beyond
   the limit the run grows with alternating sign.) For a network, with
   E_n = u^T (I - h C/2 - h^2 K/4) u + y^T K y (u = u_{n+1/2},
   y = (x_n + x_{n+1}) / 2), E_n - E_{n-1} = -(h/2) s^T C s <= 0
   (s = u_{n+1/2} + u_{n-1/2}), so the run does not grow while
   h^2 K + 2 h C < 4 (mass-normalised); block Gershgorin on that matrix gives
   h^2 omega_i^2 + 2 h c_i < 4 at every atom i: the scene's limit is the
   smallest per-atom limit 4 / (c_i + sqrt(c_i^2 + 4 omega_i^2)). Undamped
   (c = 0) it is 2 / omega, the same number as verlet_dt_limit(). Weyl's
   inequality gives another: h^2 lambda_max(K) + 2 h lambda_max(C) < 4, i.e.
   damped_verlet_dt_limit(omega_max^2, c_max) with the two largest
   eigenvalues. fix dt/advisor takes omega_max^2 from the Gershgorin rows and
   c_max from a power iteration: the Gershgorin bound on C is ~4 x too large
   in a lattice of dashpots in many directions (the row sums ignore their
   directions), and with heavy damping the limit is ~2 / c_max.
------------------------------------------------------------------------- */

#ifndef CEMENT_KERNEL_STABILITY_H
#define CEMENT_KERNEL_STABILITY_H

#include <algorithm>
#include <cmath>
#include <limits>

namespace CementKernel {

struct StabilityRow {
  double diag = 0.0;    // sum_j k_ij / m_i
  double off = 0.0;     // sum_j k_ij / sqrt(m_i m_j)
};

// Adds the spring of stiffness k between masses mi and mj to row i (call once per side).
// A dashpot gamma between them is added the same way to the damping row (diag: sum gamma/m_i,
// off: sum gamma/sqrt(m_i m_j); its rate c_i = stability_omega2(diag, off)).
inline void stability_add(double &diag, double &off, double k, double mi, double mj)
{
  diag += k / mi;
  off += k / std::sqrt(mi * mj);
}

// Adds a spring (or a dashpot) to a fixed point (the ground) to row i.
inline void stability_add_anchor(double &diag, double k, double mi)
{
  diag += k / mi;
}

inline double stability_omega2(double diag, double off)
{
  return diag + off;
}

// dt limit of velocity-Verlet for the largest squared angular frequency omega2 (infinite if 0).
inline double verlet_dt_limit(double omega2)
{
  return (omega2 > 0.0) ? 2.0 / std::sqrt(omega2) : std::numeric_limits<double>::infinity();
}

// dt limit of LAMMPS's velocity-Verlet for the squared angular frequency omega2 and the damping
// rate c (damping / mass, 1/time) of one row: 2 (sqrt(1 + zeta^2) - zeta) / omega with
// zeta = c / (2 omega), written 4 / (c + sqrt(c^2 + 4 omega2)) so that it has no cancellation at
// large zeta and is 2 / c for a dashpot alone. Exactly verlet_dt_limit(omega2) when c = 0;
// infinite when both are 0.
inline double damped_verlet_dt_limit(double omega2, double c)
{
  if (!(c > 0.0)) return verlet_dt_limit(omega2);
  return 4.0 / (c + std::sqrt(c * c + 4.0 * omega2));
}

// The damping ratio zeta = c / (2 omega) of a row (infinite for a dashpot alone, 0 undamped).
inline double damping_ratio(double omega2, double c)
{
  if (!(c > 0.0)) return 0.0;
  return (omega2 > 0.0) ? c / (2.0 * std::sqrt(omega2)) : std::numeric_limits<double>::infinity();
}

// Stiffness |dF/dr| of a force law sampled at r - h, r, r + h: the larger one-sided slope,
// so that a kink at r (a zone boundary of the cement) counts with its steeper side.
inline double slope_from_samples(double fm, double f0, double fp, double h)
{
  return std::max(std::fabs(f0 - fm), std::fabs(fp - f0)) / h;
}

}    // namespace CementKernel

#endif

/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package: the largest stable velocity-Verlet timestep of a network
   of point masses joined by springs. Header-only, no LAMMPS: used by
   fix dt/advisor, the builders and the tests.

   The angular frequencies of the network are the square roots of the
   eigenvalues of M^-1/2 K M^-1/2. Block Gershgorin bounds the largest one:
     omega_max^2 <= max_i [ sum_j k_ij / m_i  +  sum_j k_ij / sqrt(m_i m_j) ]
   (the norm of each 3x3 block k_ij u u^T is k_ij). The bound is exact for
   two masses on one spring (k / m_eff) and for the middle of a long chain
   (4 k / m). Velocity-Verlet is stable while dt < 2 / omega_max.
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
inline void stability_add(double &diag, double &off, double k, double mi, double mj)
{
  diag += k / mi;
  off += k / std::sqrt(mi * mj);
}

// Adds a spring to a fixed point (the ground) to row i.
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

// Stiffness |dF/dr| of a force law sampled at r - h, r, r + h: the larger one-sided slope,
// so that a kink at r (a zone boundary of the cement) counts with its steeper side.
inline double slope_from_samples(double fm, double f0, double fp, double h)
{
  return std::max(std::fabs(f0 - fm), std::fabs(fp - f0)) / h;
}

}    // namespace CementKernel

#endif

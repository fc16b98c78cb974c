/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   CEMENT package: the visco-elastic bumper ("butee visco-elastique",
   paper 5.2, SPEC 1.3) between two masses closer than a threshold L.
   Header-only, no LAMMPS: used by pair_style bumper and the kernel tests.

   With dx = x_i - x_j, dv = v_i - v_j, r = |dx|, u = dx / r and the
   normal speed v_n = dv . u (positive when the masses separate):
     r < L:   F_i = max(0, k (L - r) - gamma v_n) u,  E = k (L - r)^2 / 2
     r >= L:  F_i = 0,                                E = 0
   F_j = -F_i. The clamp at 0 keeps the damped bumper from ever pulling
   (as LAMMPS's granular normal models with limit_damping do). At r = 0 the
   direction is undefined: the force is 0 (the energy stays k L^2 / 2).
------------------------------------------------------------------------- */

#ifndef CEMENT_KERNEL_BUMPER_H
#define CEMENT_KERNEL_BUMPER_H

#include "contact_ledger.h"
#include "ground_contact.h"
#include "kernel_function.h"

#include <cmath>
#include <limits>

namespace CementKernel {

struct Bumper {
  double k = 0.0;        // stiffness (force/length)
  double L = 0.0;        // threshold: the bumper acts for r < L (length)
  double gamma = 0.0;    // damping (force*time/length)
};

// Elastic energy at distance r.
CEMENT_KERNEL_FUNCTION double bumper_energy(const Bumper &p, double r)
{
  if (r >= p.L) return 0.0;
  const double d = p.L - r;
  return 0.5 * p.k * d * d;
}

// The elastic and damped force before the clamp (may be negative).
CEMENT_KERNEL_FUNCTION double bumper_force_unclamped(const Bumper &p, double r, double vn)
{
  if (r >= p.L) return 0.0;
  return p.k * (p.L - r) - p.gamma * vn;
}

// Scalar force along the line of centres (positive = repulsive) at distance r with normal
// speed vn (positive = separating); never negative.
CEMENT_KERNEL_FUNCTION double bumper_force(const Bumper &p, double r, double vn)
{
  const double f = bumper_force_unclamped(p, r, vn);
  return f > 0.0 ? f : 0.0;
}

// Force on i (fi), given dx = x_i - x_j and dv = v_i - v_j; returns the elastic energy.
// fpair (optional) receives the central factor F_i = fpair * dx, as LAMMPS pair styles tally it.
inline double bumper_compute(const Bumper &p, const double dx[3], const double dv[3],
                             double fi[3], double *fpair = nullptr)
{
  fi[0] = fi[1] = fi[2] = 0.0;
  if (fpair) *fpair = 0.0;
  const double rsq = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
  if (rsq >= p.L * p.L) return 0.0;
  const double r = std::sqrt(rsq);
  if (r == 0.0) return bumper_energy(p, r);
  const double rinv = 1.0 / r;
  const double vn = (dx[0] * dv[0] + dx[1] * dv[1] + dx[2] * dv[2]) * rinv;
  const double f = bumper_force(p, r, vn) * rinv;
  for (int d = 0; d < 3; ++d) fi[d] = f * dx[d];
  if (fpair) *fpair = f;
  return bumper_energy(p, r);
}

// The same law for a pair style's inner loop: from rsq (< L^2, checked by the caller) and
// dxdv = dx . dv, the central force over r (F_i = fpair dx) and the energy. r = 0 gives no force.
// pdamp (optional) receives the power taken out of the pair, (F_elastic - F) v_n >= 0: gamma v_n^2
// while the bumper pushes; once the clamp holds the force at 0 (separating faster than
// k (L - r) / gamma) the elastic energy left, k (L - r) v_n per unit time, is lost instead --
// not gamma v_n^2, which would count more than the force ever took.
CEMENT_KERNEL_FUNCTION double bumper_pair(const Bumper &p, double rsq, double dxdv, double &fpair,
                          double *pdamp = nullptr)
{
  const double r = std::sqrt(rsq);
  if (r == 0.0) {
    fpair = 0.0;
    if (pdamp) *pdamp = 0.0;
    return bumper_energy(p, r);
  }
  const double rinv = 1.0 / r;
  const double vn = dxdv * rinv;
  const double f = bumper_force(p, r, vn);
  fpair = f * rinv;
  if (pdamp) *pdamp = (p.k * (p.L - r) - f) * vn;
  return bumper_energy(p, r);
}

// The undamped law (gamma = 0) for a pair style's inner loop: what bumper_pair() gives with
// dxdv = 0, in fewer operations (no normal speed, one division), as harmonic/cut does it. The
// caller has checked rsq < L^2; the clamp guards the rounding at r = L, r = 0 gives no force.
CEMENT_KERNEL_FUNCTION double bumper_pair_elastic(double k, double L, double rsq, double &fpair)
{
  const double r = std::sqrt(rsq);
  const double d = L - r;
  const double f = (d > 0.0) ? k * d : 0.0;
  fpair = (r > 0.0) ? f / r : 0.0;
  return (d > 0.0) ? 0.5 * k * d * d : 0.0;
}

// ---- mixing for unlike types (used by pair_style bumper's init_one) ------------------------
// Each mass carries a shell; the bumper between i and j is the two shells in series, each of
// stiffness 2 k_i so that like pairs give back k_i: k_ij = 2 k_i k_j / (k_i + k_j) (harmonic
// mean; 0 if either is 0: a type without bumpers bumps nothing). Dashpots in series likewise.
// 2 a b overflows from a = b = 1e154 on (and underflows below 1e-154): there the mean is worked
// out as lo * 2 / (1 + lo/hi) (lo <= hi), which stays finite for any finite a, b (the mean lies
// between lo and 2 lo, and below hi); elsewhere as 2 a b / (a + b), exact for round values.
inline double bumper_mix_series(double a, double b)
{
  const double lo = (a < b) ? a : b, hi = (a < b) ? b : a;
  if (!(lo > 0.0)) return 0.0;
  const double twice = 2.0 * a * b;
  if (std::isfinite(twice) && twice >= std::numeric_limits<double>::min() && std::isfinite(a + b))
    return twice / (a + b);
  return lo * (2.0 / (1.0 + lo / hi));
}

// The threshold is a contact distance, like that of two spheres of diameters L_i and L_j
// (halves first: a + b overflows for finite a, b near the largest double).
inline double bumper_mix_threshold(double a, double b)
{
  return 0.5 * a + 0.5 * b;
}

// ---- dry friction between two masses --------------------------------------------------------
// The frictional bumper is the ground's contact law (ground_contact.h) applied to the relative
// motion of the two masses: the "ground" of mass i is mass j, its outward normal n = dx / r,
// its penetration L - r, its velocity v_i - v_j. One implementation for both: the normal part
// is the bumper above (max(0, k (L - r) - gamma v_n), the same pdamp), the tangential part the
// ground's spring anchored at first contact (history xi, kept by the caller per pair), its
// dashpot gamma_t, static/dynamic coefficients mu_s >= mu_d with true stick, the anchor sliding
// just far enough at a slip, slip_work >= 0 the friction's share of the dissipation. Point
// masses: no radius, no torque; the force on j is -out.f. The spring xi lives in the tangent
// plane of the current line of centres (the kernel projects it there and keeps its length).
struct BumperFriction {
  double kt = 0.0;         // tangential spring (force/length); > 0 when mu_s > 0
  double gamma_t = 0.0;    // tangential damping (force*time/length)
  double mu_s = 0.0;       // static friction coefficient
  double mu_d = 0.0;       // dynamic friction coefficient, <= mu_s
};

// The contact law of a pair with friction, as a ground contact.
CEMENT_KERNEL_FUNCTION GroundContact bumper_friction_law(const Bumper &p, const BumperFriction &q)
{
  GroundContact law;
  law.kn = p.k;
  law.gamma_n = p.gamma;
  law.kt = q.kt;
  law.gamma_t = q.gamma_t;
  law.mu_s = q.mu_s;
  law.mu_d = q.mu_d;
  return law;
}

// One pair with friction: dx = x_i - x_j (rsq = |dx|^2 < L^2, checked by the caller), dv = v_i
// - v_j, dt the timestep; update = false at the set-up of a run (the stored history gives the
// force, nothing is advanced). xi (3), state and ft_prev (3, the tangential force of the step
// before, for the slip work) are the pair's history, seen from i. out.f is the force on i and
// out.energy the elastic energy k (L - r)^2/2 + kt |xi|^2/2. At r = 0 there is no direction: no
// force, the history is kept, the energy is k L^2 / 2 + kt |xi|^2 / 2.
CEMENT_KERNEL_FUNCTION int bumper_friction_pair(const GroundContact &law, double L,
                                                const double dx[3], double rsq,
                                                const double dv[3], double dt, bool update,
                                                double xi[3], int &state, GroundForce &out,
                                                const double *ft_prev)
{
  const double r = std::sqrt(rsq);
  if (r == 0.0) {
    out = GroundForce();
    out.energy = 0.5 * law.kn * L * L + 0.5 * law.kt * dot3(xi, xi);
    out.state = state;
    return state;
  }
  const double n[3] = {dx[0] / r, dx[1] / r, dx[2] / r};
  return ground_contact(law, L - r, n, dv, dt, update, xi, state, out, ft_prev);
}

// The history of a pair with friction, as the pair styles keep it between steps (11 values of
// fix NEIGH_HISTORY per pair, seen from atom i): the tangential spring xi, the stick/slide state,
// the tangential force, the whole force on i and the elastic energy of the step before (the
// last two for the ledger).
enum BumperHistory : int {
  BUMPER_H_XI = 0,
  BUMPER_H_STATE = 3,
  BUMPER_H_FT = 4,
  BUMPER_H_FC = 7,
  BUMPER_H_EPREV = 10,
  BUMPER_NHISTORY = 11
};

// One step of a listed pair with friction and its history h (BumperHistory) with its
// "touching" flag, and the ledger of fix ground (contact_ledger.h): what the contact took out
// of the motion over the step is added to `contact`, the slider's share of it to `slipped`,
// each times `share` (1, or 1/2 for a pair a processor sees with a ghost partner and newton
// off). At the set-up of a run (advance false) the force comes from the stored history, which
// is not advanced, and nothing is booked; outside the dynamics (a minimization) nothing is
// stored either. The state and the stored energy are kept times sigma (+1 or -1): a history
// handed to the partner negated as a whole (KOKKOS's fix neigh/history/kk) then keeps them as
// they are.
// A pair beyond reach (rsq >= L^2): a contact that has just ended books the work of its last
// force, then its history is cleared and touch is 0; returns whether it ended (h changed).
CEMENT_KERNEL_FUNCTION bool bumper_friction_leave(const double dv[3], double dt, bool advance,
                                                  double sigma, double share, double *h,
                                                  int &touch, double &contact)
{
  if (!(touch && advance)) return false;
  const double none[3] = {0.0, 0.0, 0.0};
  contact += share *
      contact_step_dissipation(&h[BUMPER_H_FC], none, dv, sigma * h[BUMPER_H_EPREV], 0.0, dt);
  for (int m = 0; m < BUMPER_NHISTORY; m++) h[m] = 0.0;
  touch = 0;
  return true;
}

// A pair within reach (rsq < L^2): its force bumper_friction_pair() gives (in gf), its history
// advanced.
CEMENT_KERNEL_FUNCTION void bumper_friction_step(const GroundContact &law, double L,
                                                 const double dx[3], double rsq,
                                                 const double dv[3], double dt, bool dynamics,
                                                 bool advance, double sigma, double share,
                                                 double *h, int &touch, GroundForce &gf,
                                                 double &contact, double &slipped)
{
  int state = GROUND_FREE;
  if (touch) state = static_cast<int>(sigma * h[BUMPER_H_STATE]);
  else
    for (int m = 0; m < BUMPER_NHISTORY; m++) h[m] = 0.0;
  bumper_friction_pair(law, L, dx, rsq, dv, dt, advance, &h[BUMPER_H_XI], state, gf,
                       &h[BUMPER_H_FT]);
  if (advance) h[BUMPER_H_STATE] = sigma * state;
  if (advance || touch == 0) touch = 1;

  if (advance) {
    contact += share *
        contact_step_dissipation(&h[BUMPER_H_FC], gf.f, dv, sigma * h[BUMPER_H_EPREV], gf.energy,
                                 dt);
    slipped += share * gf.slip_work;
  }
  if (dynamics) {
    for (int d = 0; d < 3; d++) {
      h[BUMPER_H_FC + d] = gf.f[d];
      h[BUMPER_H_FT + d] = gf.ft_vec[d];
    }
    h[BUMPER_H_EPREV] = sigma * gf.energy;
  }
}

// Mixing of the friction of unlike types: the tangential spring and dashpot in series as the
// normal ones (bumper_mix_series), the coefficients by their geometric mean, as LAMMPS's
// granular pair styles mix them: 0 when either type is frictionless, and mu_d <= mu_s holds
// for the mixture when it holds for both types.
// (sqrt(a b), exact for round values; sqrt(a) sqrt(b) where a b would overflow or underflow)
inline double bumper_mix_friction(double a, double b)
{
  if (!(a > 0.0 && b > 0.0)) return 0.0;
  if (a == b) return a;
  const double ab = a * b;
  if (std::isfinite(ab) && ab >= std::numeric_limits<double>::min()) return std::sqrt(ab);
  return std::sqrt(a) * std::sqrt(b);
}

// ---- the head-on collision of two masses (analytic, for docs and tests) ---------------------
// damping ratio zeta = gamma / (2 sqrt(k m_eff))
inline double bumper_damping_ratio(double k, double gamma, double meff)
{
  return gamma / (2.0 * std::sqrt(k * meff));
}

// Duration of an undamped contact: half a period, pi / sqrt(k / m_eff).
inline double bumper_contact_time(double k, double meff)
{
  return M_PI / std::sqrt(k / meff);
}

// Restitution of the linear spring-dashpot without the clamp, the textbook formula
// e = exp(-pi zeta / sqrt(1 - zeta^2)) (zeta < 1).
inline double bumper_restitution_linear(double k, double gamma, double meff)
{
  const double z = bumper_damping_ratio(k, gamma, meff);
  return std::exp(-M_PI * z / std::sqrt(1.0 - z * z));
}

// Restitution of the clamped bumper (zeta < 1): the overlap d(t) = (v0/w) e^{-b t} sin(w t),
// b = gamma / (2 m_eff), w = sqrt(k/m_eff - b^2), while k d + gamma d' > 0; the masses leave
// with the speed they have when that force reaches 0, at w t* = atan2(w, b - k/gamma) wrapped
// into (0, pi) -- before the overlap closes, so the clamped bumper loses a little less energy
// than the textbook one (Schwager & Poeschel, Phys Rev E 75, 051304, 2007).
inline double bumper_restitution_clamped(double k, double gamma, double meff)
{
  if (gamma == 0.0) return 1.0;
  const double b = gamma / (2.0 * meff);
  const double w = std::sqrt(k / meff - b * b);
  // k d + gamma d' = 0  <=>  w cot(w t) = b - k / gamma
  double wt = std::atan2(w, b - k / gamma);    // in (0, pi): cot(wt) = (b - k/gamma)/w
  if (wt <= 0.0) wt += M_PI;
  const double t = wt / w;
  // d'(t) / v0 = e^{-b t} (cos(w t) - (b / w) sin(w t))
  return -std::exp(-b * t) * (std::cos(wt) - (b / w) * std::sin(wt));
}

}    // namespace CementKernel

#endif

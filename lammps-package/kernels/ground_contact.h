/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   CEMENT package: the ground of Luciani & Godard (1997), sections 5.2, 6.2.
   Header-only, no LAMMPS: used by fix ground and by the kernel tests.

   A point mass meets the ground with penetration delta (> 0 in contact) and
   unit normal n pointing out of the ground. With vn = v.n, vt = v - vn n:

     normal      Fn = max(kn delta - gamma_n vn, 0)          never pulls
     tangential  xi += vt dt   (spring anchored where contact began)
                 Ft' = -kt xi - gamma_t vt                   trial force
                 sticking: stays stuck while the spring holds no more than
                           the static limit, kt |xi| <= mu_s Fn (touching
                           down, the whole |Ft'|); the force is Ft', its
                           dashpot's share cut where |Ft'| > 2 mu_s Fn
                 sliding:  Ft = mu_d Fn Ft'/|Ft'|; the anchor slides along
                           the motion, -Ft'/|Ft'|, just far enough that the
                           spring holds no more than mu_d Fn:
                           lambda = max(0, xi . (-u) - mu_d Fn / kt), u = Ft'/|Ft'|;
                           the dashpot carries the rest of Ft (the spring is
                           never loaded with the dashpot's force)
                 a slide ends when the slip velocity falls to or through
                 zero (vt . xi <= 0: the mass no longer moves ahead of its
                 anchor), or when |Ft'| <= mu_d Fn: the contact is then held
                 again up to mu_s Fn, whichever way the slip went, so that a
                 mass launched up a slope with atan(mu_d) < theta < atan(mu_s)
                 stops and stays
     energy      kn delta^2/2 + kt |xi|^2/2
   A slip never raises the spring's energy. The slider alone dissipates by
   friction: lambda times its force, by the trapezoidal rule from the
   tangential force of the step before to mu_d Fn (what velocity-Verlet's
   trapezoidal work ledger books for it; in a steady slide mu_d Fn v dt), >= 0.
   The spring holds only what the slider passes on: were it loaded with the
   dashpot's force, a mass touching down while sliding would store gamma_t v
   in it and get it back as energy.
   At the set-up of a run (update = false) the state is the stored one: the
   force is made from the stored history, capped at mu_d Fn if it exceeds the
   state's limit, and nothing is decided or advanced.
   The history (xi, state) is reset when contact is lost. The kernel is
   stateless: the caller passes the history in and receives it back.
------------------------------------------------------------------------- */

#ifndef CEMENT_KERNEL_GROUND_CONTACT_H
#define CEMENT_KERNEL_GROUND_CONTACT_H

#include "kernel_function.h"

#include <algorithm>
#include <cmath>

namespace CementKernel {

enum GroundState { GROUND_FREE = 0, GROUND_STICK = 1, GROUND_SLIDE = 2 };

struct GroundContact {
  double kn = 0.0;         // normal stiffness (force/length)
  double gamma_n = 0.0;    // normal damping (force*time/length)
  double kt = 0.0;         // tangential spring stiffness (force/length)
  double gamma_t = 0.0;    // tangential damping (force*time/length)
  double mu_s = 0.0;       // static friction coefficient
  double mu_d = 0.0;       // dynamic friction coefficient, <= mu_s
};

// What one contact gives back besides the updated history.
struct GroundForce {
  double f[3] = {0.0, 0.0, 0.0};     // force on the mass (normal + tangential)
  double ft_vec[3] = {0.0, 0.0, 0.0};    // its tangential part
  double fn = 0.0;                   // normal force, >= 0
  double ft = 0.0;                   // magnitude of the tangential force
  double energy = 0.0;               // elastic energy kn delta^2/2 + kt |xi|^2/2
  double pdamp = 0.0;                // power dissipated by the dashpots (>= 0)
  double slip = 0.0;                 // distance the anchor slid in this step (>= 0)
  double slip_work = 0.0;            // energy the slider dissipated in this step (>= 0)
  int state = GROUND_FREE;           // state after this call
};

// max(0, a) as std::max(0.0, a) gives it (a NaN gives 0), callable on a device (std::max is not)
CEMENT_KERNEL_FUNCTION double max0(double a)
{
  return (0.0 < a) ? a : 0.0;
}

CEMENT_KERNEL_FUNCTION double dot3(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// The force of a held contact, spring -kt s plus dashpot -gamma_t vt, in ft: the dashpot's share
// is cut (by the factor returned, in [0, 1], that scales its power too) where the total would
// pass twice the static limit, 2 mu_s Fn. A contact ringing under a load within the limit never
// reaches that (its total overshoots the load by 13 % critically damped, 100 % undamped); only a
// mass set moving while held does, until its spring passes the limit a step or two later, and
// the cut keeps it from being braked much harder than a slip would brake it.
CEMENT_KERNEL_FUNCTION double held_dashpot(const GroundContact &p, double fn, const double s[3],
                           const double vt[3], double ft[3])
{
  const double lim = 2.0 * p.mu_s * fn;
  if (dot3(ft, ft) <= lim * lim) return 1.0;
  // |fs + a fd| = lim with fs = -kt s (|fs| <= mu_s Fn < lim), fd = -gamma_t vt: the root a in (0, 1)
  double fs[3], fd[3];
  for (int d = 0; d < 3; ++d) {
    fs[d] = -p.kt * s[d];
    fd[d] = -p.gamma_t * vt[d];
  }
  const double a2 = dot3(fd, fd), b = dot3(fs, fd), c = dot3(fs, fs) - lim * lim;
  const double a = (-b + std::sqrt(max0(b * b - a2 * c))) / a2;
  for (int d = 0; d < 3; ++d) ft[d] = fs[d] + a * fd[d];
  return a;
}

// The contact of one mass. delta: penetration; n: unit normal out of the ground; v: velocity
// of the mass; dt: timestep. xi (3) and state are the history, read and (if update) written.
// With update = false (the set-up of a run) the force is computed from the stored history
// without advancing it, in the stored state. ft_prev (optional): the tangential force of the
// step before (0 if there was no contact), for the slider's dissipation. Returns the state
// (GROUND_FREE when not in contact).
CEMENT_KERNEL_FUNCTION int ground_contact(const GroundContact &p, double delta, const double n[3],
                          const double v[3], double dt, bool update, double xi[3], int &state,
                          GroundForce &out, const double *ft_prev = nullptr)
{
  out = GroundForce();
  if (!(delta > 0.0)) {
    if (update) {
      xi[0] = xi[1] = xi[2] = 0.0;
      state = GROUND_FREE;
    }
    return GROUND_FREE;
  }

  // normal: spring-dashpot clamped at 0
  const double vn = dot3(v, n);
  const double felastic = p.kn * delta;
  double fn = felastic - p.gamma_n * vn;
  if (fn < 0.0) fn = 0.0;
  // power of the dashpot part (fn - felastic) taken out of the mass; with the clamp the
  // dashpot cancels the spring and the stored energy is lost as delta shrinks
  out.pdamp = -(fn - felastic) * vn;

  double vt[3];
  for (int d = 0; d < 3; ++d) vt[d] = v[d] - vn * n[d];

  // a frictionless ground: no tangential force, no spring, never sticking
  if (p.mu_s == 0.0) {
    for (int d = 0; d < 3; ++d) out.f[d] = fn * n[d];
    out.fn = fn;
    out.energy = 0.5 * p.kn * delta * delta;
    out.state = GROUND_SLIDE;
    if (update) {
      xi[0] = xi[1] = xi[2] = 0.0;
      state = GROUND_SLIDE;
    }
    return GROUND_SLIDE;
  }

  // tangential spring: keep it in the tangent plane, with its length
  double s[3] = {xi[0], xi[1], xi[2]};
  if (state == GROUND_FREE) s[0] = s[1] = s[2] = 0.0;
  const double len0 = std::sqrt(dot3(s, s));
  const double sn = dot3(s, n);
  if (sn != 0.0) {
    for (int d = 0; d < 3; ++d) s[d] -= sn * n[d];
    const double len1 = std::sqrt(dot3(s, s));
    if (len1 > 0.0)
      for (int d = 0; d < 3; ++d) s[d] *= len0 / len1;
  }
  if (p.kt == 0.0) s[0] = s[1] = s[2] = 0.0;
  const double s_before[3] = {s[0], s[1], s[2]};
  if (update && p.kt > 0.0)
    for (int d = 0; d < 3; ++d) s[d] += vt[d] * dt;

  double ft[3];
  for (int d = 0; d < 3; ++d) ft[d] = -p.kt * s[d] - p.gamma_t * vt[d];
  const double ftrial = std::sqrt(dot3(ft, ft));
  // a slide ends when the slip velocity falls to or through zero: the mass no longer moves
  // along its slip (the spring's stretch, the mass ahead of its anchor; without a spring the
  // opposite of the friction of the step before). The contact is then held again up to mu_s.
  bool sliding = (state == GROUND_SLIDE);
  if (sliding && update) {
    const double *along_slip = (p.kt > 0.0) ? s_before : nullptr;
    double minus_ft_prev[3];
    if (!along_slip && ft_prev) {
      for (int d = 0; d < 3; ++d) minus_ft_prev[d] = -ft_prev[d];
      along_slip = minus_ft_prev;
    }
    if (along_slip && dot3(vt, along_slip) <= 0.0) sliding = false;
  }
  // While the anchor holds, the static limit bounds the spring, the elastic part of the force;
  // the dashpot damps the mass on it in parallel. Testing spring + dashpot instead would let a
  // held mass slip on its own ringing: loaded suddenly (as when a slide ends), a critically
  // damped spring-dashpot's total overshoots its static load by 13 %, its spring never does.
  // Touching down (free before), sliding, or without a spring, the whole trial force is tested.
  const bool held = (state == GROUND_STICK) || (state == GROUND_SLIDE && !sliding);
  const double fspring = p.kt * std::sqrt(dot3(s, s));
  const double ftest = (held && p.kt > 0.0) ? fspring : ftrial;
  const double mu = sliding ? p.mu_d : p.mu_s;
  const double cap = p.mu_d * fn;
  int newstate;
  if (!update && state != GROUND_FREE) {
    // set-up: the stored state, the stored spring; a force beyond the state's limit (the
    // velocities were changed between runs) is what a slip would give
    newstate = state;
    if (ftest > mu * fn) {
      const double scale = (ftrial > 0.0) ? cap / ftrial : 0.0;
      for (double &c : ft) c *= scale;
    } else if (state == GROUND_STICK) {
      out.pdamp += held_dashpot(p, fn, s, vt, ft) * p.gamma_t * dot3(vt, vt);
    }
  } else if (ftest > mu * fn) {
    newstate = GROUND_SLIDE;
    // the force is cap u, u = Ft'/|Ft'|; the anchor slides along the motion, -u, by lambda, just
    // enough that the spring's part along it holds no more than cap (s = mass - anchor, so the
    // spring shortens: s += lambda u); the dashpot carries the rest of the force
    // (a spring past the limit with the dashpot cancelling it: the spring's direction)
    double u[3];
    if (ftrial > 0.0)
      for (int d = 0; d < 3; ++d) u[d] = ft[d] / ftrial;
    else
      for (int d = 0; d < 3; ++d) u[d] = -p.kt * s[d] / fspring;
    if (update && p.kt > 0.0) {
      const double along = -dot3(s, u);
      const double lambda = max0(along - cap / p.kt);
      for (int d = 0; d < 3; ++d) s[d] += lambda * u[d];
      // the anchor is driven by the reaction -Ft of the force on the mass: the slider's force
      // along its motion, Ft . u, goes from that of the step before to cap
      const double f_before = ft_prev ? dot3(ft_prev, u) : cap;
      out.slip = lambda;
      out.slip_work = 0.5 * lambda * (max0(f_before) + cap);
    }
    for (int d = 0; d < 3; ++d) ft[d] = cap * u[d];
    // the dashpot's share of the force, cap u + kt s, takes power -(cap u + kt s) . vt
    double fd[3];
    for (int d = 0; d < 3; ++d) fd[d] = ft[d] + p.kt * s[d];
    out.pdamp += max0(-dot3(fd, vt));
  } else {
    newstate = GROUND_STICK;
    out.pdamp += held_dashpot(p, fn, s, vt, ft) * p.gamma_t * dot3(vt, vt);
  }

  for (int d = 0; d < 3; ++d) out.f[d] = fn * n[d] + ft[d];
  for (int d = 0; d < 3; ++d) out.ft_vec[d] = ft[d];
  out.fn = fn;
  out.ft = std::sqrt(dot3(ft, ft));
  out.energy = 0.5 * p.kn * delta * delta + 0.5 * p.kt * dot3(s, s);
  out.state = newstate;
  if (update) {
    for (int d = 0; d < 3; ++d) xi[d] = s[d];
    state = newstate;
  }
  return newstate;
}

// Penetration and outward normal of a plane ground across dimension dim at coord:
// side_lo = true: the ground fills x[dim] < coord.
CEMENT_KERNEL_FUNCTION double ground_plane(const double x[3], int dim, double coord, bool side_lo, double n[3])
{
  n[0] = n[1] = n[2] = 0.0;
  n[dim] = side_lo ? 1.0 : -1.0;
  return side_lo ? coord - x[dim] : x[dim] - coord;
}

// Penetration and normal of the paper's hollow sphere (centre c, radius R): a mass farther
// than R from c is in contact; the normal points back to the centre. At the centre itself
// (never in contact for R > 0) the normal is arbitrary.
CEMENT_KERNEL_FUNCTION double ground_sphere(const double x[3], const double c[3], double radius, double n[3])
{
  double d[3] = {x[0] - c[0], x[1] - c[1], x[2] - c[2]};
  const double r = std::sqrt(dot3(d, d));
  if (r > 0.0) {
    for (int k = 0; k < 3; ++k) n[k] = -d[k] / r;
  } else {
    n[0] = n[1] = 0.0;
    n[2] = 1.0;
  }
  return r - radius;
}

// Largest stable velocity-Verlet timestep of a mass m on a contact spring k: 2/sqrt(k/m).
inline double ground_dt_limit(double k, double m)
{
  return 2.0 / std::sqrt(k / m);
}

}    // namespace CementKernel

#endif

/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   CEMENT package: one step of a mass on fix ground's ground, as fix ground
   keeps it (its per-atom history, its sums): the contact (ground_contact.h),
   the foundation's cement where it holds (cement_law.h, cement_anchor()),
   and the ledger (contact_ledger.h). Header-only, no LAMMPS: shared by fix
   ground, its OPENMP form and ground/kk.
------------------------------------------------------------------------- */

#ifndef CEMENT_KERNEL_GROUND_STEP_H
#define CEMENT_KERNEL_GROUND_STEP_H

#include "cement_law.h"
#include "contact_ledger.h"
#include "ground_contact.h"
#include "kernel_function.h"

namespace CementKernel {

// A mass's history (15 values a mass): the tangential spring xi, the stick/slide state, the
// force on the mass and its elastic energy at the step before (for the ledger), the
// foundation's anchor and state (GroundFoundation), the tangential force of the step before
// (for the slip work)
enum GroundHistory : int {
  GH_XI0 = 0,
  GH_STATE = 3,
  GH_FC0 = 4,
  GH_EPREV = 7,
  GH_AN0 = 8,
  GH_FOUND = 11,
  GH_FT0 = 12,
  GH_NHIST = 15
};
enum GroundFoundation : int {
  GROUND_FOUND_NONE = 0,
  GROUND_FOUND_HOLD = 1,
  GROUND_FOUND_BROKEN = 2
};

// What a step sums over masses: step[] the contacts, those sticking, the sum of the normal
// forces, of the tangential ones, the elastic energy (contacts and foundations), the
// foundations holding; what the contacts dissipated (the sliders' share, the dashpots'); the
// foundations that broke
struct GroundStepSums {
  double step[6], fric, damp, nbroken;
  CEMENT_KERNEL_FUNCTION GroundStepSums() :
      step{0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, fric(0.0), damp(0.0), nbroken(0.0)
  {
  }
  CEMENT_KERNEL_FUNCTION GroundStepSums &operator+=(const GroundStepSums &o)
  {
    for (int m = 0; m < 6; ++m) step[m] += o.step[m];
    fric += o.fric;
    damp += o.damp;
    nbroken += o.nbroken;
    return *this;
  }
};

// One mass's step: penetration delta along the outward normal n (ground_plane(),
// ground_sphere()), velocity v, the step dt; at the set-up of a run (setup) the force comes
// from the stored history, which is not advanced, and nothing is booked. xu: the mass's
// unwrapped position where its foundation holds (nullptr otherwise), whose cement (found)
// pulls it back to its anchor until it breaks, for ever. The force on the mass in fc, the
// history h (GroundHistory) and the sums s advanced.
CEMENT_KERNEL_FUNCTION void ground_mass_step(const GroundContact &law,
                                             const CementZonesPrepared &found, double delta,
                                             const double n[3], const double v[3],
                                             const double *xu, double dt, bool setup, double *h,
                                             double fc[3], GroundStepSums &s)
{
  int state = static_cast<int>(h[GH_STATE]);
  GroundForce gf;
  ground_contact(law, delta, n, v, dt, !setup, &h[GH_XI0], state, gf, &h[GH_FT0]);
  if (!setup) h[GH_STATE] = state;

  if (gf.state != GROUND_FREE) {
    s.step[0] += 1.0;
    if (gf.state == GROUND_STICK) s.step[1] += 1.0;
    s.step[2] += gf.fn;
    s.step[3] += gf.ft;
  }
  for (int d = 0; d < 3; ++d) fc[d] = gf.f[d];
  double energy = gf.energy;
  if (xu) {
    const double dx[3] = {xu[0] - h[GH_AN0], xu[1] - h[GH_AN0 + 1], xu[2] - h[GH_AN0 + 2]};
    double ecem;
    if (cement_anchor(found, dx, fc, ecem) == ZONE_FREE) {
      h[GH_FOUND] = GROUND_FOUND_BROKEN;    // for ever
      s.nbroken += 1.0;
    } else {
      energy += ecem;
      s.step[5] += 1.0;
    }
  }
  s.step[4] += energy;

  // the ledger: friction is what the sliders took (>= 0, exactly 0 on a frictionless ground or
  // while everything sticks); the rest of what the contact took out of the mass over the step
  // is the dashpots' (with the integrator's rounding where the contact begins and ends)
  if (!setup) {
    const double dtotal = contact_step_dissipation(&h[GH_FC0], fc, v, h[GH_EPREV], energy, dt);
    s.fric += gf.slip_work;
    s.damp += dtotal - gf.slip_work;
  }
  for (int d = 0; d < 3; ++d) h[GH_FC0 + d] = fc[d];
  h[GH_EPREV] = energy;
  for (int d = 0; d < 3; ++d) h[GH_FT0 + d] = gf.ft_vec[d];
}

}    // namespace CementKernel

#endif

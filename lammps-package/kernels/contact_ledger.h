/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   CEMENT package: the energy a contact of the ground's law (ground_contact.h)
   dissipated over one step, for fix ground and for the frictional pairs of
   pair_style bumper. Header-only, no LAMMPS.

   Velocity-Verlet moves a mass by v dt over a step, v the half-step velocity
   its forces are made with, so the work the contact's force did on it over
   the step is, by the trapezoidal rule, dt (F_before + F) . v / 2 (what the
   integrator conserves); what the contact took out of the motion is minus
   that work minus the change of its elastic energy (the normal and the
   tangential springs). The slider's share (ground_contact()'s slip_work,
   >= 0) is the friction, the rest the dashpots'. The step in which a contact
   ends has F = 0 and E = 0: it books the work of the last force.
------------------------------------------------------------------------- */

#ifndef CEMENT_KERNEL_CONTACT_LEDGER_H
#define CEMENT_KERNEL_CONTACT_LEDGER_H

#include "kernel_function.h"

namespace CementKernel {

// f_before, e_before: the force on the mass and the elastic energy at the step before; f, e:
// at this step; v: the velocity the force was made with (relative, for a pair); dt: the step
CEMENT_KERNEL_FUNCTION double contact_step_dissipation(const double f_before[3], const double f[3],
                                       const double v[3], double e_before, double e, double dt)
{
  const double work = 0.5 * dt *
      ((f_before[0] + f[0]) * v[0] + (f_before[1] + f[1]) * v[1] + (f_before[2] + f[2]) * v[2]);
  return -work - (e - e_before);
}

}    // namespace CementKernel

#endif

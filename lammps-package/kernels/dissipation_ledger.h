/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   CEMENT package: the energy a style's dashpots take out, step by step.
   Header-only, no LAMMPS: used by bond_style viscoelastic, bond_style cement
   and pair_style bumper, summed by compute cement/dissipated.

   Velocity-Verlet applies the damping force of step n, made with v(n-1/2),
   in two half-kicks: the work it does over the step is dt (3 P_n + P_n-1)/4
   up to O(dt^3), P the dashpots' power. The plain dt P_n would leave an error
   dt P_n / 4 at every step, first order in dt. The set-up of a run adds
   nothing (no time passes), but its force, made with v(n), gives the P_n-1
   of the first step (doc/compute_cement_dissipated.rst).
------------------------------------------------------------------------- */

#ifndef CEMENT_KERNEL_DISSIPATION_LEDGER_H
#define CEMENT_KERNEL_DISSIPATION_LEDGER_H

namespace CementKernel {

struct DissipationLedger {
  double total = 0.0;         // energy dissipated (on this processor) since the style was made
  double power_prev = 0.0;    // the dashpots' power at the previous evaluation

  // one evaluation of the forces whose dashpots had power `power`; step = the timestep of the
  // dynamics at this style's level, 0 for the set-up of a run
  void add(double power, double step)
  {
    total += step * (0.75 * power + 0.25 * power_prev);
    power_prev = power;
  }
};

}    // namespace CementKernel

#endif

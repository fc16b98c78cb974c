/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement builders, stage 3: check an atom before it is written.
------------------------------------------------------------------------- */

#ifndef CEMENT_BUILD_ATOM_CHECK_H
#define CEMENT_BUILD_ATOM_CHECK_H

#include "build_types.h"
#include "network.h"

#include <string>

namespace CementBuild {

struct AtomReport {
  int masses = 0, links = 0;
  ModeReport modes;             // of the tangent stiffness at the written positions
  // large atoms (more than kDenseMaxMasses): the modes come from sparse_modes() (sparse.h), which
  // finds the largest eigenvalue and the smallest one beside the rigid motions (K's 7th), not every
  // one: modes.zero is then 6 if that one is above the zero band and 7 ("at least 7") if inside it,
  // modes.negative 1 ("at least 1") if below it, and modes.lambda_min_nonzero that eigenvalue
  bool sparse = false;
  double max_force = 0.0;       // largest residual force at the written positions
  double energy = 0.0;          // elastic energy at rest: the prestress only
  double min_distance = 0.0;    // closest pair of masses (exact when closer than the spacing;
                                // otherwise a value >= the spacing)
  Timestep dt;
};

// Analyse one atom (not an assembly): stiffness modes, residual force, energy, timestep bounds.
AtomReport analyse_atom(const Atom &a);

// Throw BuildError unless the atom is sound: no coincident masses, links between existing
// masses, a volumetric atom rigid (exactly 6 zero modes, none negative), residual forces small.
void check_atom(const Atom &a, const AtomReport &r);

// One-paragraph human summary (counts vs the paper's, zero modes, energy, timestep).
std::string describe(const Atom &a, const AtomReport &r);

}    // namespace CementBuild

#endif

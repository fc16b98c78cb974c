/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement builders: assemblies of copies of one (relaxed) atom,
   each copy with its own molecule ID: columns and walls.
------------------------------------------------------------------------- */

#ifndef CEMENT_BUILD_ASSEMBLY_H
#define CEMENT_BUILD_ASSEMBLY_H

#include "build_types.h"

namespace CementBuild {

// Translate the atom so that its lowest corner (min x, min y, min z) is at the origin.
void move_to_origin(Atom &a);

// relax() the atom to its prestressed equilibrium and put it in its own frame: the lowest corner
// at the origin (move_to_origin), or for a wedge its arch centre (centre_wedge). What cement-build
// writes for one atom, and what a scene places.
void relax_in_frame(Atom &a);

// Distances between copies of an atom in a wall: along x and y (side by side, faces a gap apart) and
// along z (stacked, the Lego studs / hexagonal nesting masses in the hollows of the atom above,
// bottom face a gap above the top face, or the nesting layer a gap below the hcp site above).
struct Pitch {
  double x = 0.0, y = 0.0, z = 0.0;
};
Pitch wall_pitch(const Atom &a, double gap);

struct WallParams {
  int rows = 1, columns = 1;
  double gap = 0.002;        // clearance between neighbouring atoms (m)
  bool stagger = false;      // odd rows shifted by half a pitch along x (brick bond)
};

// rows x columns copies of `a` in the x-z plane, molecule ID = row * columns + column + 1
// (bottom row first). Throws BuildError for impossible sizes or gaps.
Atom make_wall(const Atom &a, const WallParams &w);

}    // namespace CementBuild

#endif

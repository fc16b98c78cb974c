/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement builders, stage 1+2: the paper's atoms (section 4) as
   built geometry and links. Rest lengths are set from the built lengths
   (prestressed link types, the struts, a fraction longer); nothing is relaxed here.
------------------------------------------------------------------------- */

#ifndef CEMENT_BUILD_GEOMETRY_H
#define CEMENT_BUILD_GEOMETRY_H

#include "build_types.h"

#include <string>
#include <vector>

namespace CementBuild {

// Names accepted by make_atom (and the command line), in SPEC order.
const std::vector<std::string> &atom_names();

// Build one atom by name; throws BuildError for an unknown name or bad parameters.
Atom make_atom(const std::string &name, const AtomParams &p);

Atom make_cube(const AtomParams &p);
Atom make_parallelepiped(const AtomParams &p);
Atom make_lego(const AtomParams &p);
Atom make_hexagonal_compact(const AtomParams &p);
Atom make_hexagonal_stackable(const AtomParams &p);
Atom make_triple_hexagonal(const AtomParams &p);
Atom make_slat(const AtomParams &p);
Atom make_helix(const AtomParams &p);
// A voussoir: the parallelepiped's cells (--cells NX NY NZ: along the arch, its depth, its
// thickness) bent round the arch centre, filling --angle degrees of arch less the --gap; the
// arch centre is the origin and the wedge's axis is +z (doc/builders.md, Wedges).
Atom make_wedge(const AtomParams &p);
// After relax(): put the relaxed wedge back on its arch centre (it grows a little about its
// centroid as the prestress settles).
void centre_wedge(Atom &relaxed, const Atom &built);

// Check the parameters every atom needs (positive sizes, prestress in [0, 0.5), ...).
void check_params(const AtomParams &p);

// Set every type's built length from its links (all links of a type must agree) and its
// coefficients k, r0 = built * (1 + prestress if prestressed), gamma.

// The paper's prestress for each atom: 0.02 for the blocks, 0 for the slat (it has none) and
// the helix (its i to i+4 links have exactly their geometric length c 2 sqrt(6)/3).
double default_prestress(const std::string &name);
void set_link_coefficients(Atom &a, const AtomParams &p);

// Height of the hcp prism (c = a sqrt(8/3)) and related hexagonal sizes.
double hcp_height(double a);

}    // namespace CementBuild

#endif

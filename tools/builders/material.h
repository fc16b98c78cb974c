/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement builders: cement-build material, the links, masses and
   cement law of a material given by its Young's modulus, tensile strength
   and fracture energy at a spacing (doc/own_scene.md, "From a material").
------------------------------------------------------------------------- */

#ifndef CEMENT_BUILD_MATERIAL_H
#define CEMENT_BUILD_MATERIAL_H

#include <iosfwd>
#include <string>
#include <vector>

namespace CementBuild {

// The link and cement parameters of a material (doc/own_scene.md, "From a material"): a bar of
// cube atoms of edge `spacing`, `gap` apart, cemented face to face by the 4 facing pairs, pulled
// along its axis, has Young's modulus E, tensile strength and fracture energy as asked.
struct Material {
  double E = 0, strength = 0, fracture_energy = 0, spacing = 0, gap = 0, density = 0;
  double joint_compliance = 0.5;    // share of the bar's compliance in the cement joints
  // results
  double pitch = 0;          // m, relaxed cube size + gap
  double mass = 0;           // kg per point mass (density x pitch^3 / 8)
  double link_k = 0;         // N/m, every link of the cube
  double cube_stiffness = 0; // N/m, axial stiffness of one cube with those links
  double cement_k = 0;       // N/m, slope of a cement bond up to its peak (and in compression)
  double peak = 0;           // N, peak pull of a cement bond (strength x pitch^2 / 4)
  double d_peak = 0, d_break = 0;    // m, extension at the peak and where the bond breaks
};
Material material_parameters(Material m);
// the bond_style cement file entry NAME (nodes, absolute widths)
std::string material_cement_entry(const Material &m, const std::string &name);

// cement-build material --E .. --tensile-strength .. --fracture-energy .. --spacing .. (args
// without "material")
int run_material(const std::vector<std::string> &args, std::ostream &out, std::ostream &err);

}    // namespace CementBuild

#endif

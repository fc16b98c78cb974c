/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement builders: cement-build check, the scales of a scene before it
   is run (doc/own_scene.md, "The check"): for a data file written by
   cement-build (and its .coeffs file), a cement law and a load, the stable
   timestep, the network's wave speed against the impact speed, and the
   static forces of the standing structure under gravity on its most loaded
   cement bonds against what the cement carries, each with a verdict.
------------------------------------------------------------------------- */

#ifndef CEMENT_BUILD_SCALE_H
#define CEMENT_BUILD_SCALE_H

#include <iosfwd>
#include <string>
#include <vector>

namespace CementBuild {

// What the check found (SI units), for the tests; run_check prints it with the verdicts.
struct ScaleReport {
  double dt_limit = 0.0;           // s, velocity-Verlet limit of links + cement (Gershgorin bound)
  double wave_speed = 0.0;         // m/s, spacing * sqrt(k / m) of the softest of links and cement
  double impact_ratio = 0.0;       // impact speed / wave speed
  double max_compression = 0.0;    // N, largest compressive force on one cement bond, standing
  double compression_capacity = 0.0;   // N, k1 r0 of that bond (the stop's travel)
  double max_crush = 0.0;          // largest compression / (k1 r0) of a cement bond (sound below 0.5)
  double max_tension = 0.0;        // N, largest tensile force on one cement bond, standing
  double strength = 0.0;           // N, the cement's peak pull
  double max_link_strain = 0.0;    // largest |r - r_rest| / r0 of a link under the weight
  bool held = true;                // false: the structure is not held (a mechanism, a free part)
  int verdicts_failed = 0;         // how many verdicts are not "sound"
};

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

// cement-build check DATA --cement-file FILE --cement ENTRY [options] (args without "check")
int run_check(const std::vector<std::string> &args, std::ostream &out, std::ostream &err);

}    // namespace CementBuild

#endif

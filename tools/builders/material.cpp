/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement builders: cement-build material (see material.h,
   doc/own_scene.md "From a material").
------------------------------------------------------------------------- */

#include "material.h"

#include "assembly.h"
#include "build_types.h"
#include "geometry.h"
#include "network.h"
#include "options.h"
#include "writer.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <set>
#include <sstream>

namespace CementBuild {

Material material_parameters(Material m)
{
  // one cube with links of k = 1 N/m: its axial stiffness along x (4 opposite forces on the
  // faces x = 0 and x = max, free sideways) is proportional to k, the geometric (prestress)
  // term included, since every tension scales with k
  AtomParams p;
  p.spacing = m.spacing;
  p.k = 1.0;
  p.mass = 1.0;
  Atom cube = make_cube(p);
  relax_in_frame(cube);
  const Eigen::VectorXd x = positions(cube);
  const Eigen::MatrixXd K = stiffness_matrix(cube, x);
  double xmax = 0.0;
  for (const Vec3 &q : cube.x) xmax = std::max(xmax, q[0]);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(x.size());
  for (int i = 0; i < cube.nmasses(); ++i) f[3 * i] = cube.x[i][0] > 0.5 * xmax ? 0.25 : -0.25;
  const Eigen::VectorXd u = K.completeOrthogonalDecomposition().solve(f);
  double stretch = 0.0;
  for (int i = 0; i < cube.nmasses(); ++i) stretch += (cube.x[i][0] > 0.5 * xmax ? 0.25 : -0.25) * u[3 * i];
  const double unit_cube = 1.0 / stretch;    // N/m per N/m of link
  m.pitch = xmax + m.gap;
  const double bar = m.E * m.pitch;          // stiffness of one pitch of bar (area p^2, length p)
  const double cube_stiffness = bar / (1.0 - m.joint_compliance);
  const double joint = bar / m.joint_compliance;
  m.link_k = cube_stiffness / unit_cube;
  m.cube_stiffness = cube_stiffness;
  m.cement_k = joint / 4.0;
  m.peak = m.strength * m.pitch * m.pitch / 4.0;
  m.d_peak = m.peak / m.cement_k;
  // energy per bond: the triangle up to the peak and down to 0 at d_break, area peak d_break / 2
  m.d_break = 2.0 * m.fracture_energy * m.pitch * m.pitch / 4.0 / m.peak;
  m.mass = m.density * std::pow(m.pitch, 3) / 8.0;
  if (!(m.d_break > m.d_peak)) {
    std::ostringstream e;
    e.precision(4);
    e << "the fracture energy " << m.fracture_energy << " J/m^2 is too small for E " << m.E << " Pa and strength "
      << m.strength << " Pa at the pitch " << m.pitch << " m: the cement would break (at " << m.d_break
      << " m) before its peak (at " << m.d_peak << " m). It needs fracture energy > strength^2 x pitch x "
      << "joint-compliance / (2 E) = " << 0.5 * m.strength * m.strength * m.pitch * m.joint_compliance / m.E
      << " J/m^2: give a smaller --spacing, a smaller --joint-compliance or a larger --fracture-energy";
    throw BuildError(e.str());
  }
  // a joint that stretches further than a link length before it breaks reaches past the masses
  // of the next atom: no longer a joint between neighbours (and longer than the ghost cutoff the
  // scenes give their bonds); most often a fracture energy in the wrong unit
  if (m.d_break > m.spacing) {
    std::ostringstream e;
    e.precision(4);
    e << "the fracture energy " << m.fracture_energy << " J/m^2 with the strength " << m.strength
      << " Pa makes a joint that stretches " << m.d_break << " m (" << m.d_break / m.spacing
      << " link lengths) before it breaks (2 G / S); a joint must break within a link length: it needs "
      << "fracture energy <= strength x spacing / 2 = " << 0.5 * m.strength * m.spacing
      << " J/m^2: check the unit of --fracture-energy (J/m^2, not J/mm^2 or N/mm), or give a larger "
      << "--tensile-strength or --spacing";
    throw BuildError(e.str());
  }
  return m;
}

std::string material_cement_entry(const Material &m, const std::string &name)
{
  std::ostringstream s;
  s.precision(10);
  s << "# UNITS: si CONTRIBUTOR: cement-build material\n";
  s << "# from cement-build material --E " << m.E << " --tensile-strength " << m.strength << " --fracture-energy "
    << m.fracture_energy << " --spacing " << m.spacing << " --gap " << m.gap << " --density " << m.density
    << " --joint-compliance " << m.joint_compliance << "\n";
  s << "# rises at " << m.cement_k << " N/m to the peak pull " << m.peak << " N at " << m.d_peak
    << " m, softens linearly to 0 at " << m.d_break << " m; the same slope in compression\n";
  s << name << " nodes 4 absolute\n";
  s << -m.gap << " " << m.cement_k * m.gap << "\n0 0\n" << m.d_peak << " " << -m.peak << "\n" << m.d_break << " 0\n";
  return s.str();
}

int run_material(const std::vector<std::string> &args, std::ostream &out, std::ostream &err)
{
  return report_errors(err, [&]() -> int {
    Material m;
    std::string output, name = "material";
    std::set<std::string> given;
    for (size_t i = 0; i < args.size(); ++i) {
      const std::string a = args[i];
      auto value = [&]() -> std::string { return option_value(args, i); };
      mark_given(given, a, a);
      if (a == "-h" || a == "--help") {
        out << "usage: cement-build material --E E --tensile-strength S --fracture-energy G --spacing A\n"
               "       [--gap G] [--density RHO] [--joint-compliance F] [-o FILE.cement] [--name NAME]\n\n"
               "Links and cement for a material (SI units): a bar of cube atoms (edge A, m), GAP apart\n"
               "(default A/10), cemented face to face by the 4 facing pairs of masses, pulled along its axis,\n"
               "has Young's modulus E (Pa), tensile strength S (Pa) and fracture energy G (J/m^2). F (0.5)\n"
               "is the share of the bar's compliance in the joints. Prints --k and --mass for cement-build\n"
               "and the cement law; -o writes it as a bond_style cement file (entry NAME). Derivation:\n"
               "doc/own_scene.md, From a material.\n";
        return 0;
      } else if (a == "--E") m.E = number_in(a, value(), 0.0, 1e15, true, false, "Pa");
      else if (a == "--tensile-strength") m.strength = number_in(a, value(), 0.0, 1e12, true, false, "Pa");
      else if (a == "--fracture-energy") m.fracture_energy = number_in(a, value(), 0.0, 1e9, true, false, "J/m^2");
      else if (a == "--spacing") m.spacing = number_in(a, value(), 1e-9, 1e6, false, false, "m");
      else if (a == "--gap") m.gap = number_in(a, value(), 0.0, 1e6, true, false, "m");
      else if (a == "--density") m.density = number_in(a, value(), 0.0, 1e6, true, false, "kg/m^3");
      else if (a == "--joint-compliance") m.joint_compliance = number_in(a, value(), 0.0, 1.0, true, true);
      else if (a == "-o") output = value();
      else if (a == "--name") name = value();
      else throw BuildError("unknown argument '" + a + "' for material (see material --help)");
    }
    for (const char *o : {"--E", "--tensile-strength", "--fracture-energy", "--spacing"})
      if (!given.count(o)) throw BuildError(std::string("material needs ") + o);
    if (!given.count("--gap")) m.gap = 0.1 * m.spacing;
    if (!given.count("--density")) m.density = 1000.0;
    if (m.gap >= m.spacing) throw BuildError("--gap must be smaller than --spacing");
    const Material r = material_parameters(m);
    const std::string entry = material_cement_entry(r, name);
    if (!output.empty()) write_files_atomically({{"-o", output, entry}});
    out.precision(6);
    out << "material: E " << r.E << " Pa, tensile strength " << r.strength << " Pa, fracture energy "
        << r.fracture_energy << " J/m^2, density " << r.density << " kg/m^3\n"
        << "cubes of edge " << r.spacing << " m, pitch " << r.pitch << " m (gap " << r.gap << " m)\n"
        << "atoms: cement-build cube --spacing " << r.spacing << " --k " << r.link_k << " --mass " << r.mass
        << "   (links " << r.link_k << " N/m: one cube " << r.cube_stiffness << " N/m along an axis; " << r.mass
        << " kg per mass)\n"
        << "cement (4 bonds per face, cement RMAX between " << r.gap << " and " << std::sqrt(r.spacing * r.spacing + r.gap * r.gap)
        << " m): slope " << r.cement_k << " N/m, peak pull " << r.peak << " N at " << r.d_peak
        << " m, broken at " << r.d_break << " m\n"
        << "wave speed sqrt(E / density) " << std::sqrt(r.E / r.density) << " m/s\n"
        << "MATERIAL k " << r.link_k << " mass " << r.mass << " pitch " << r.pitch << " cement_k " << r.cement_k
        << " peak " << r.peak << " d_peak " << r.d_peak << " d_break " << r.d_break << "\n"
        << entry;
    return 0;
  });
}

}    // namespace CementBuild

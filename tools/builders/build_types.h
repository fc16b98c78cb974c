/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement builders: the data every stage of the pipeline
   (geometry -> links -> check -> write) passes on. No globals: each
   stage takes what it needs and returns a value.
------------------------------------------------------------------------- */

#ifndef CEMENT_BUILD_TYPES_H
#define CEMENT_BUILD_TYPES_H

#include <Eigen/Dense>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CementBuild {

using Vec3 = Eigen::Vector3d;

// Every user-facing failure (bad option, impossible geometry, unwritable file) is one of these:
// the command-line tool prints its message and exits non-zero, having written nothing.
class BuildError : public std::runtime_error {
 public:
  explicit BuildError(const std::string &msg) : std::runtime_error(msg) {}
};

// One class of links of the same built length and the same law (one LAMMPS bond type).
struct LinkType {
  std::string name;          // e.g. "edge", "body diagonal"
  double built = 0.0;        // length in the built (nominal) geometry
  bool prestressed = false;  // a strut: rest length longer than built, r0 = (1 + prestress) * built
  double k = 0.0, r0 = 0.0, gamma = 0.0;    // bond_style viscoelastic coefficients
};

struct Link {
  int i = 0, j = 0;    // 0-based mass indices
  int type = 0;        // 0-based index into Atom::types (LAMMPS bond type = type + 1)
};

// A spring network: one paper "atom", or an assembly of copies of one.
struct Atom {
  std::string kind;                 // "cube", "lego", "column", ...
  std::vector<Vec3> x;              // positions of the point masses
  std::vector<int> molecule;        // per mass, 1-based molecule ID (one per paper atom)
  std::vector<Link> links;
  std::vector<LinkType> types;
  double mass = 0.0;                // every mass is the same
  bool volumetric = true;           // a "block": must be rigid (exactly 6 zero modes)
  int paper_masses = 0, paper_links = 0;    // the paper's counts (SPEC section 2), 0 = none
  double spacing = 0.0;             // the characteristic link length a (for tolerances)
  std::vector<Link> cement;         // cement bonds between atoms (cement-build scene --cement),
                                    // written after the links as LAMMPS bond type n + 1
  std::vector<std::pair<std::string, double>> vars;    // more cb_* variables for the .coeffs file

  int nmasses() const { return static_cast<int>(x.size()); }
  int nlinks() const { return static_cast<int>(links.size()); }
};

// Options shared by every atom: the paper's values (SPEC section 2) or ours where it is silent.
struct AtomParams {
  double spacing = 0.02;      // a: edge / nearest-neighbour / helix link length (m)
  double mass = 0.01;         // mass of each point mass (kg)
  double k = 500.0;           // link stiffness (N/m), as the paper's cement slopes
  double gamma = 0.0;         // link damping (N s/m)
  double prestress = 0.02;    // prestressed links (struts) are this fraction longer than built,
                              // which puts the outer links under tension (see doc/builders.md)
  int nx = 4, ny = 2, nz = 2; // cells of the parallelepiped / Lego (paper: 4 x 2 x 2)
  int helix_masses = 100;     // N of the helix (paper Figure 9: 100)
  double wedge_angle = 20.0;  // wedge (voussoir): the angle of arch it fills, degrees (--angle)
  double wedge_gap = 0.002;   // wedge: clearance to the next voussoir at mid-thickness (m, --gap)
  double wedge_thickness = 0.0;  // wedge: its radial thickness (m, --thickness); 0: NZ link lengths
};

}    // namespace CementBuild

#endif

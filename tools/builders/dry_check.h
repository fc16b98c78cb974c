/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement builders: the standing of a dry structure for cement-build
   check (doc/own_scene.md, "A dry structure"): atoms without cement, held by
   contact and friction between their masses (pair_style bumper) and with the
   ground (fix ground). Rigid-block statics: each atom a rigid body, every pair
   of masses of different atoms within the bumper threshold (and every mass on
   the ground) a point contact that pushes only, its force within the friction
   cone mu_s, acting on each atom at that atom's mass of the pair (as the
   bumper's: its friction, not along the pair, then makes a couple of the
   pair's length times the force) or, at_middle, on both at the pair's middle
   (the one contact point of classical rigid-block analysis). Held when such
   forces balance every atom's weight; found as the contact impulses of one
   step from rest under gravity (projected Gauss-Seidel, as in non-smooth
   contact dynamics): held when no atom moves after it.
------------------------------------------------------------------------- */

#ifndef CEMENT_BUILD_DRY_CHECK_H
#define CEMENT_BUILD_DRY_CHECK_H

#include "build_types.h"

#include <iosfwd>
#include <string>
#include <vector>

namespace CementBuild {

struct DryStructure {
  std::vector<Vec3> x;
  std::vector<double> m;
  std::vector<int> mol;          // one molecule ID per atom
  double spacing = 0.02;         // m, link length: contacts and ground within a twentieth of it
  double gravity = 9.81;         // m/s^2
  double tilt = 0.0;             // degrees: gravity turned towards +x (or +y): a tilted table
  bool towards_y = false;
  double threshold = 0.0;        // m, the bumper threshold L (force 0 beyond it)
  double k_contact = 0.0;        // N/m, the bumper's k: how far the largest contact force closes it
  double mu_s = 0.0;             // static friction of every contact
  bool at_middle = false;        // each contact's force at the middle of its pair (a rigid-block
                                 // contact), not at each of its masses as pair_style bumper's
};

struct DryReport {
  int contacts = 0;               // pairs of masses of different atoms closer than L + a/20
  int ground_contacts = 0;        // masses within a/20 of the lowest
  double gap_min = 0.0, gap_max = 0.0;    // m, distances of those pairs (the gaps across the joints)
  int precompressed = 0;          // pairs closer than L: the bumpers push them from the first step
  double precompression_force = 0.0;      // N, the largest of those pushes, k (L - r)
  double lightest_weight = 0.0;   // N, weight of the lightest atom
  bool held = false;
  std::string not_held;           // why not
  int sweeps = 0;                 // Gauss-Seidel sweeps over the contacts
  double residual = 0.0;          // fastest point of an atom after the step / the free fall's speed
  std::vector<int> moving;        // not held: the molecule IDs of the atoms that move
  int active = 0, active_ground = 0;      // contacts that push
  int at_friction_limit = 0;      // of those, how many at mu_s
  double max_normal = 0.0;        // N, largest contact force
  double max_friction = 0.0;      // largest |tangential| / normal force of a joint (all the contacts
                                  // between two atoms, or between an atom and the ground, as one)
};

DryReport dry_standing(const DryStructure &s);

// The report's lines and VERDICT lines (standing, contacts, bumpers); the WARNING
// line of a pre-compressing threshold. Returns how many verdicts are NOT SOUND.
int print_dry_report(const DryStructure &s, const DryReport &r, std::ostream &out);

}    // namespace CementBuild

#endif

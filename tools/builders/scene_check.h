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

#ifndef CEMENT_BUILD_SCENE_CHECK_H
#define CEMENT_BUILD_SCENE_CHECK_H

#include <iosfwd>
#include <string>
#include <vector>

namespace CementBuild {

// What the check found (SI units), for the tests; run_check prints it with the verdicts.
struct CheckReport {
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

// cement-build check DATA --cement-file FILE --cement ENTRY [options] (args without "check")
int run_check(const std::vector<std::string> &args, std::ostream &out, std::ostream &err);

}    // namespace CementBuild

#endif

/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement builders, stage 0: how large a build will be, worked out
   from the options before anything is allocated, so that a build that
   cannot fit is refused at once (with the memory it would need) instead of
   running for minutes and then failing or exhausting the machine.
------------------------------------------------------------------------- */

#ifndef CEMENT_BUILD_SIZE_H
#define CEMENT_BUILD_SIZE_H

#include "build_types.h"

#include <string>

namespace CementBuild {

// The builder's own limits, whatever the machine: one atom is a sparse system of 3N unknowns with
// about 130 stored entries per mass (Eigen's 32-bit indices hold 2^31), and a data file is read by
// one LAMMPS rank (above 2e7 masses use inputs/large_wall.in).
constexpr double kMaxAtomMasses = 1.0e6;
constexpr double kMaxWrittenMasses = 2.0e7;

struct BuildSize {
  double atom_masses = 0.0;      // masses of the one atom that is relaxed and checked
  double written_masses = 0.0;   // masses written (atom_masses x copies)
  double bytes = 0.0;            // peak memory of the build (estimate, from measurements)
};

// Sizes of atom `name` with parameters p, `copies` times (wall rows x columns, column blocks).
// Computed in floating point: no overflow whatever the options.
BuildSize estimate_size(const std::string &name, const AtomParams &p, double copies);

// Memory this process may still take, in bytes: MemAvailable (/proc/meminfo), or the cgroup's
// limit minus its use if lower; infinity if neither can be read.
double available_memory();

// Throws BuildError if the build exceeds the builder's limits or `available` bytes; `what` names
// the build in the message ("parallelepiped --cells 30 30 30").
void check_size(const BuildSize &s, double available, const std::string &what);

// "1.5 GB", "820 MB", ...
std::string format_bytes(double bytes);

}    // namespace CementBuild

#endif

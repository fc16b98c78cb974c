/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement builders: the size of a build, before it is made.
------------------------------------------------------------------------- */

#include "size.h"

#include "network.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

namespace CementBuild {

namespace {

double atom_masses(const std::string &name, const AtomParams &p)
{
  const double nx = p.nx, ny = p.ny, nz = p.nz;
  if (name == "parallelepiped" || name == "wedge") return (nx + 1) * (ny + 1) * (nz + 1);
  if (name == "lego") return (nx + 1) * (ny + 1) * (nz + 1) + nx * ny;
  if (name == "helix") return p.helix_masses;
  // the fixed atoms (tests/tools/test_builders_limits.cpp checks these against make_atom)
  if (name == "cube") return 8;
  if (name == "hexagonal-compact") return 17;
  if (name == "hexagonal-stackable") return 20;
  if (name == "triple-hexagonal") return 52;
  if (name == "slat") return 12;
  return 60;    // not an atom: make_atom will say so
}

// one number from a "key value" file such as /proc/meminfo (value in kB there)
double read_number(const std::string &path, const std::string &key)
{
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (!key.empty() && line.rfind(key, 0) != 0) continue;
    std::istringstream w(key.empty() ? line : line.substr(key.size()));
    double v = 0.0;
    if (w >> v) return v;
    return -1.0;    // e.g. "max" in memory.max: no limit
  }
  return -1.0;
}

}    // namespace

BuildSize estimate_size(const std::string &name, const AtomParams &p, double copies)
{
  BuildSize s;
  s.atom_masses = atom_masses(name, p);
  s.written_masses = s.atom_masses * std::max(1.0, copies);
  // Measured peak resident memory (doc/builders.md, Limits): the sparse relaxation and check take
  // 7.0-7.1 kB per mass of the atom (20^3: 66 MB, 30^3: 210 MB), plus the coarse matrix of the
  // preconditioner (at most 500 boxes: 3000^2 doubles, a few copies); the dense one, below
  // kDenseMaxMasses masses, a few (3N)^2 matrices. Writing takes 0.57 kB per written mass (a
  // 100 x 100 Lego wall, 530,000 masses: 300 MB; the text is built whole before it is written).
  double atom_bytes;
  if (s.atom_masses <= kDenseMaxMasses) {
    atom_bytes = 6.0 * std::pow(3.0 * s.atom_masses, 2) * 8.0;
  } else {
    const double coarse = 6.0 * std::min(500.0, s.atom_masses / 200.0);
    atom_bytes = 8.0e3 * s.atom_masses + 3.0 * coarse * coarse * 8.0;
  }
  s.bytes = 20.0e6 + atom_bytes + 1.0e3 * s.written_masses;
  return s;
}

double available_memory()
{
  double avail = std::numeric_limits<double>::infinity();
  const double kb = read_number("/proc/meminfo", "MemAvailable:");
  if (kb > 0.0) avail = kb * 1024.0;
  const double max = read_number("/sys/fs/cgroup/memory.max", "");
  const double cur = read_number("/sys/fs/cgroup/memory.current", "");
  if (max > 0.0 && cur >= 0.0) avail = std::min(avail, std::max(0.0, max - cur));
  return avail;
}

std::string format_bytes(double bytes)
{
  char buf[64];
  if (bytes >= 1e12) std::snprintf(buf, sizeof(buf), "%.3g TB", bytes / 1e12);
  else if (bytes >= 1e9) std::snprintf(buf, sizeof(buf), "%.3g GB", bytes / 1e9);
  else std::snprintf(buf, sizeof(buf), "%.3g MB", bytes / 1e6);
  return buf;
}

void check_size(const BuildSize &s, double available, const std::string &what)
{
  auto count = [](double v) {
    char buf[64];
    std::snprintf(buf, sizeof(buf), v < 1e15 ? "%.0f" : "%.3g", v);
    return std::string(buf);
  };
  const std::string need = "it would need about " + format_bytes(s.bytes) + " of memory";
  if (s.atom_masses > kMaxAtomMasses)
    throw BuildError(what + ": one atom of " + count(s.atom_masses) + " masses is more than the " +
                     "builder's limit of " + count(kMaxAtomMasses) + " masses (" + need + ")");
  if (s.written_masses > kMaxWrittenMasses)
    throw BuildError(what + ": " + count(s.written_masses) + " masses are more than a data file " +
                     "should hold (limit " + count(kMaxWrittenMasses) + ", " + need +
                     "): use inputs/large_wall.in (create_atoms mol in LAMMPS) instead");
  if (s.bytes > available)
    throw BuildError(what + ": " + count(s.written_masses) + " masses; " + need +
                     " to be built and checked, more than the " + format_bytes(available) +
                     " available on this machine");
}

}    // namespace CementBuild

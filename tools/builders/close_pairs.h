/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement builders: every pair of points closer than a reach, found
   through cells of that size (a pair closer than the reach lies in
   neighbouring cells). The builders' checks and the scene composer use it.
------------------------------------------------------------------------- */

#ifndef CEMENT_BUILD_CLOSE_PAIRS_H
#define CEMENT_BUILD_CLOSE_PAIRS_H

#include "build_types.h"

#include <array>
#include <cmath>
#include <map>
#include <vector>

namespace CementBuild {

// Calls f(i, j, d) once for every pair i < j of x whose distance d is below reach, in the order
// of i, then of the cells around it (the same order for the same points).
template <class F> void for_each_close_pair(const std::vector<Vec3> &x, double reach, F f)
{
  if (!(reach > 0.0)) return;
  using Cell = std::array<long long, 3>;
  auto cell = [reach](const Vec3 &p) {
    return Cell{static_cast<long long>(std::floor(p[0] / reach)),
                static_cast<long long>(std::floor(p[1] / reach)),
                static_cast<long long>(std::floor(p[2] / reach))};
  };
  std::map<Cell, std::vector<int>> cells;
  const int n = static_cast<int>(x.size());
  for (int i = 0; i < n; ++i) cells[cell(x[i])].push_back(i);
  for (int i = 0; i < n; ++i) {
    const Cell ci = cell(x[i]);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          const auto it = cells.find({ci[0] + dx, ci[1] + dy, ci[2] + dz});
          if (it == cells.end()) continue;
          for (int j : it->second) {
            if (j <= i) continue;
            const double d = (x[j] - x[i]).norm();
            if (d < reach) f(i, j, d);
          }
        }
  }
}

}    // namespace CementBuild

#endif

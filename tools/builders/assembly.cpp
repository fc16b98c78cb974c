/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement builders: columns and walls.
------------------------------------------------------------------------- */

#include "assembly.h"

#include "geometry.h"
#include "network.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace CementBuild {

void move_to_origin(Atom &a)
{
  Vec3 lo = a.x.front();
  for (const Vec3 &p : a.x) lo = lo.cwiseMin(p);
  for (Vec3 &p : a.x) {
    p -= lo;
    for (int d = 0; d < 3; ++d)
      if (std::abs(p[d]) < 1e-12 * a.spacing) p[d] = 0.0;    // round-off of the relaxation
  }
}

void relax_in_frame(Atom &a)
{
  if (a.kind == "wedge") {
    const Atom built = a;
    relax(a);
    centre_wedge(a, built);
  } else {
    relax(a);
    move_to_origin(a);
  }
}

namespace {

double zmin_of(const Atom &a)
{
  double z = a.x.front()[2];
  for (const Vec3 &p : a.x) z = std::min(z, p[2]);
  return z;
}

// top of the body: the highest mass that is not a stud / nesting mass (those stand more than
// a/4 above the top face); for atoms without them, the highest mass
double body_top(const Atom &a, bool has_extras)
{
  double zmax = a.x.front()[2];
  for (const Vec3 &p : a.x) zmax = std::max(zmax, p[2]);
  if (!has_extras) return zmax;
  double top = -1e300;
  for (const Vec3 &p : a.x)
    if (p[2] < zmax - 0.25 * a.spacing) top = std::max(top, p[2]);
  return top;
}

bool is_hexagonal(const Atom &a)
{
  return a.kind == "hexagonal-stackable" || a.kind == "triple-hexagonal" ||
      a.kind == "hexagonal-compact";
}

}    // namespace

Pitch wall_pitch(const Atom &a, double gap)
{
  Vec3 lo = a.x.front(), hi = lo;
  for (const Vec3 &p : a.x) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  Pitch pt;
  pt.x = hi[0] - lo[0] + gap;
  pt.y = hi[1] - lo[1] + gap;
  const double z0 = zmin_of(a);
  if (is_hexagonal(a)) {
    // hcp stacking: the next block's bottom layer is one prism height c above this top layer
    const bool nest = a.kind != "hexagonal-compact";
    pt.z = 2.0 * (body_top(a, nest) - z0) + gap;
  } else {
    pt.z = body_top(a, a.kind == "lego") - z0 + gap;
  }
  return pt;
}

Atom make_wall(const Atom &a, const WallParams &w)
{
  if (w.rows < 1 || w.columns < 1)
    throw BuildError("--rows and --columns must be integers >= 1, got " + std::to_string(w.rows) +
                     " and " + std::to_string(w.columns));
  if (!(w.gap >= 0.0) || !std::isfinite(w.gap))
    throw BuildError("--gap must be >= 0 (atoms would overlap), got " + std::to_string(w.gap));
  if (w.gap > 10.0 * a.spacing) {
    std::ostringstream s;
    s << "--gap " << w.gap << " is more than 10 link lengths (" << 10.0 * a.spacing
      << "): the atoms would not touch and cement could not be set";
    throw BuildError(s.str());
  }
  const double nmass = static_cast<double>(a.nmasses()) * w.rows * w.columns;
  if (nmass > 2.0e7)
    throw BuildError("a wall of " + std::to_string(static_cast<long long>(nmass)) +
                     " masses is too large for a data file: use inputs/large_wall.in "
                     "(create_atoms mol in LAMMPS) instead");
  if (w.stagger && is_hexagonal(a))
    throw BuildError("--stagger is for Lego / cubic walls: staggered hexagonal atoms cannot "
                     "nest their masses in the hollows of the row above");
  const Pitch pt = wall_pitch(a, w.gap);
  Atom out;
  out.kind = a.kind + " wall";
  out.types = a.types;
  out.mass = a.mass;
  out.volumetric = a.volumetric;
  out.spacing = a.spacing;
  const int n = a.nmasses();
  for (int r = 0; r < w.rows; ++r)
    for (int c = 0; c < w.columns; ++c) {
      const int base = out.nmasses();
      const int mol = r * w.columns + c + 1;
      const Vec3 shift((c + ((w.stagger && (r % 2)) ? 0.5 : 0.0)) * pt.x, 0.0, r * pt.z);
      for (int i = 0; i < n; ++i) {
        out.x.push_back(a.x[i] + shift);
        out.molecule.push_back(mol);
      }
      for (const Link &l : a.links) out.links.push_back({l.i + base, l.j + base, l.type});
    }
  return out;
}

}    // namespace CementBuild

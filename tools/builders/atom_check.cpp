/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement builders: checks and the summary printed by cement-build.
------------------------------------------------------------------------- */

#include "atom_check.h"

#include "sparse.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <unordered_map>

namespace CementBuild {

namespace {

// closest pair of masses: every pair in the same or neighbouring cells of side h (so every pair
// closer than h is seen); O(N) for the atoms' nearly uniform density
double closest_pair(const std::vector<Vec3> &x, double h)
{
  double best = std::numeric_limits<double>::infinity();
  if (x.size() < 2 || !(h > 0.0)) return best;
  auto cell = [&](double v) { return static_cast<long long>(std::floor(v / h)); };
  auto key = [](long long i, long long j, long long k) {
    return static_cast<unsigned long long>(i) * 73856093ULL ^
        static_cast<unsigned long long>(j) * 19349663ULL ^ static_cast<unsigned long long>(k) * 83492791ULL;
  };
  std::unordered_map<unsigned long long, std::vector<int>> cells;
  for (size_t n = 0; n < x.size(); ++n) {
    const long long c[3] = {cell(x[n][0]), cell(x[n][1]), cell(x[n][2])};
    for (long long i = c[0] - 1; i <= c[0] + 1; ++i)
      for (long long j = c[1] - 1; j <= c[1] + 1; ++j)
        for (long long k = c[2] - 1; k <= c[2] + 1; ++k) {
          const auto found = cells.find(key(i, j, k));
          if (found == cells.end()) continue;
          for (int m : found->second) best = std::min(best, (x[m] - x[n]).norm());
        }
    cells[key(c[0], c[1], c[2])].push_back(static_cast<int>(n));
  }
  return best;
}

bool has_no_prestress(const Atom &a)
{
  bool any = false;
  for (const LinkType &t : a.types)
    if (t.prestressed) {
      any = true;
      if (t.r0 != t.built) return false;
    }
  return any;
}

}    // namespace

AtomReport analyse_atom(const Atom &a)
{
  AtomReport r;
  r.masses = a.nmasses();
  r.links = a.nlinks();
  const Eigen::VectorXd x = positions(a);
  Eigen::VectorXd f;
  r.energy = network_energy(a, x, &f);
  r.max_force = f.size() ? f.cwiseAbs().maxCoeff() : 0.0;
  if (a.nmasses() <= kDenseMaxMasses) {
    const Eigen::MatrixXd K = stiffness_matrix(a, x);
    r.modes = stiffness_modes(K);
  } else {
    const double rel_tol = 1e-8;    // the dense check's zero band
    const SparseModeReport s = sparse_modes(a, x, rel_tol);
    r.sparse = true;
    r.modes.lambda_max = s.lambda_max;
    r.modes.lambda_min_nonzero = s.lambda_min_nonrigid;
    const double band = rel_tol * s.lambda_max;
    r.modes.zero = s.lambda_min_nonrigid > band ? 6 : (s.lambda_min_nonrigid >= -band ? 7 : 6);
    r.modes.negative = s.lambda_min_nonrigid < -band ? 1 : 0;
  }
  r.dt = timestep_bounds(a, r.modes.lambda_max);
  r.min_distance = closest_pair(a.x, a.spacing);
  return r;
}

void check_atom(const Atom &a, const AtomReport &r)
{
  for (const Link &l : a.links)
    if (l.i < 0 || l.j < 0 || l.i >= a.nmasses() || l.j >= a.nmasses() || l.i == l.j ||
        l.type < 0 || l.type >= static_cast<int>(a.types.size()))
      throw BuildError("internal: a link of '" + a.kind + "' joins masses that do not exist");
  if (a.nmasses() > 1 && !(r.min_distance > 0.1 * a.spacing)) {
    std::ostringstream s;
    s << a.kind << ": two masses are only " << r.min_distance << " apart (spacing " << a.spacing
      << "): the prestress is too large for this atom";
    throw BuildError(s.str());
  }
  if (a.volumetric && (r.modes.zero != 6 || r.modes.negative != 0)) {
    std::ostringstream s;
    if (!r.sparse) {
      s << a.kind << " is not rigid: its stiffness matrix has " << r.modes.zero
        << " zero modes (a rigid block has exactly 6) and " << r.modes.negative << " negative ones";
    } else {
      s << a.kind << " is not rigid: besides its 6 rigid motions, its stiffness matrix has an "
        << "eigenvalue of " << r.modes.lambda_min_nonzero << " (zero band: within 1e-8 of the largest, "
        << r.modes.lambda_max << "), so it has "
        << (r.modes.negative ? "a negative mode" : "at least 7 zero modes (a rigid block has exactly 6)");
    }
    if (has_no_prestress(a)) s << "; cube, parallelepiped and Lego need --prestress > 0";
    throw BuildError(s.str());
  }
  double kmax = 0.0;
  for (const LinkType &t : a.types) kmax = std::max(kmax, t.k);
  if (!(r.max_force <= 1e-8 * kmax * a.spacing)) {
    std::ostringstream s;
    s << a.kind << ": the written shape is not at rest (largest force " << r.max_force << ")";
    throw BuildError(s.str());
  }
}

std::string describe(const Atom &a, const AtomReport &r)
{
  std::ostringstream s;
  s << a.kind << ": " << r.masses << " masses, " << r.links << " links";
  if (a.paper_masses)
    s << " (paper: " << a.paper_masses << " masses, " << a.paper_links << " links"
      << ((a.paper_masses == r.masses && a.paper_links == r.links) ? ", same" : ", see doc/builders.md")
      << ")";
  s << "\n";
  std::vector<int> count(a.types.size(), 0);
  for (const Link &l : a.links) ++count[l.type];
  for (size_t t = 0; t < a.types.size(); ++t)
    s << "  bond type " << t + 1 << ": " << count[t] << " x " << a.types[t].name << ", built "
      << a.types[t].built << " m, k " << a.types[t].k << " N/m, r0 " << a.types[t].r0 << " m, gamma "
      << a.types[t].gamma << " N s/m" << (a.types[t].prestressed ? " (prestressed strut)" : "") << "\n";
  if (!r.sparse)
    s << "  stiffness: " << r.modes.zero << " zero modes, " << r.modes.negative
      << " negative, smallest non-zero eigenvalue " << r.modes.lambda_min_nonzero << " N/m, largest "
      << r.modes.lambda_max << " N/m\n";
  else
    s << "  stiffness (sparse): " << r.modes.zero << " zero modes, " << r.modes.negative
      << " negative, smallest non-zero eigenvalue " << r.modes.lambda_min_nonzero << " N/m (LOBPCG), largest "
      << r.modes.lambda_max << " N/m (Lanczos)\n";
  s << "  at rest: energy " << r.energy << " J (prestress), largest force " << r.max_force << " N\n";
  s << "  timestep: single stiffest link limit " << r.dt.link_limit << " s, whole atom limit "
    << r.dt.network_limit << " s, suggested " << r.dt.suggested << " s (for the --mass " << a.mass
    << " kg of each mass)\n";
  return s.str();
}

}    // namespace CementBuild

/* ----------------------------------------------------------------------
   lammps-cement builders: checks and the summary printed by cement-build.
------------------------------------------------------------------------- */

#include "check.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace CementBuild {

AtomReport analyse_atom(const Atom &a)
{
  AtomReport r;
  r.masses = a.nmasses();
  r.links = a.nlinks();
  const Eigen::VectorXd x = positions(a);
  Eigen::VectorXd f;
  r.energy = network_energy(a, x, &f);
  r.max_force = f.size() ? f.cwiseAbs().maxCoeff() : 0.0;
  const Eigen::MatrixXd K = stiffness_matrix(a, x);
  r.modes = stiffness_modes(K);
  r.dt = timestep_bounds(a, K);
  r.min_distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < a.nmasses(); ++i)
    for (int j = i + 1; j < a.nmasses(); ++j)
      r.min_distance = std::min(r.min_distance, (a.x[i] - a.x[j]).norm());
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
    s << a.kind << " is not rigid: its stiffness matrix has " << r.modes.zero
      << " zero modes (a rigid block has exactly 6) and " << r.modes.negative
      << " negative ones; cube and parallelepiped need --prestress > 0";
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
      << a.types[t].built << ", k " << a.types[t].k << " r0 " << a.types[t].r0 << " gamma "
      << a.types[t].gamma << (a.types[t].prestressed ? " (prestressed strut)" : "") << "\n";
  s << "  stiffness: " << r.modes.zero << " zero modes, " << r.modes.negative
    << " negative, smallest non-zero eigenvalue " << r.modes.lambda_min_nonzero << ", largest "
    << r.modes.lambda_max << "\n";
  s << "  at rest: energy " << r.energy << " (prestress), largest force " << r.max_force << "\n";
  s << "  timestep: single stiffest link limit " << r.dt.link_limit << ", whole atom limit "
    << r.dt.network_limit << ", suggested " << r.dt.suggested << "\n";
  return s.str();
}

}    // namespace CementBuild

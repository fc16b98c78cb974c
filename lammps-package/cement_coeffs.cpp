/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#include "cement_coeffs.h"

#include "range_checks.h"
#include "comm.h"
#include "error.h"
#include "potential_file_reader.h"
#include "tokenizer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <stdexcept>

using namespace LAMMPS_NS;
using namespace CementKernel;

namespace {
// a law's values: NINTS ints, then NDOUBLES doubles, whatever its kind (a corrupt node count in a
// restart file then shifts nothing that follows)
constexpr int NINTS = 4;     // kind, relative, set, N
constexpr int NFIXED = 7;    // r0, gamma, k1, k2, k3, z2, z3; then d_i, F_i of every node slot
constexpr int NDOUBLES = NFIXED + 2 * CEMENT_MAX_NODES;

void to_values(const CementLaw &p, int *ints, double *values)
{
  const int n = (p.kind == CementLaw::NODES) ? p.nodes.n : 0;
  const int head[NINTS] = {p.kind, p.relative, p.set, n};
  const double fixed[NFIXED] = {p.r0, p.gamma, p.zones.k1, p.zones.k2, p.zones.k3, p.zones.z2,
                                p.zones.z3};
  std::copy(head, head + NINTS, ints);
  std::copy(fixed, fixed + NFIXED, values);
  for (int i = 0; i < CEMENT_MAX_NODES; i++) {
    values[NFIXED + 2 * i] = (i < n) ? p.nodes.d[i] : 0.0;
    values[NFIXED + 2 * i + 1] = (i < n) ? p.nodes.f[i] : 0.0;
  }
}

CementLaw from_values(const int *ints, const double *values)
{
  CementLaw p;
  p.kind = ints[0];
  p.relative = ints[1];
  p.set = ints[2];
  p.nodes.n = ints[3];
  p.r0 = values[0];
  p.gamma = values[1];
  p.zones = {0.0, values[5], values[6], values[2], values[3], values[4]};
  for (int i = 0; i < p.nodes.n; i++) {
    p.nodes.d[i] = values[NFIXED + 2 * i];
    p.nodes.f[i] = values[NFIXED + 2 * i + 1];
  }
  return p;
}

// the first quantity derived from law p at rest length r0 (1 when set: the relative widths'
// scale is checked again where the rest lengths are known) that is not finite, or nullptr
const char *overflow_of(const CementLaw &p, double r0)
{
  const double scale = p.relative ? r0 : 1.0;
  if (p.kind == CementLaw::ZONES) {
    const CementZones &z = p.zones;
    const double z2 = z.z2 * scale, z3 = z.z3 * scale, r = (r0 > 0.0) ? r0 : 1.0;
    if (!std::isfinite(r0 + z2 + z3)) return "the break distance r0 + z2 + z3";
    if (!std::isfinite(z.k2 * z2)) return "the cohesive strength k2 z2";
    if (!std::isfinite(z.k3 * z3)) return "the anti-reassembly barrier k3 z3";
    if (!std::isfinite(z.k2 * z2 * z2 + z.k3 * z3 * z3)) return "the energy to break k2 z2^2/4";
    if (!std::isfinite(z.k1 * r * r)) return "the stop zone's force k1 r0";
    return nullptr;
  }
  CementNodes q = p.nodes;
  if (cement_nodes_finalize(q)) return "the node law";
  for (int i = 0; i < q.n; i++) {
    if (!std::isfinite(q.e[i] * scale * scale)) return "the node law's energy";
    if (!std::isfinite(q.slope[i])) return "the node law's slope";
    if (i + 1 < q.n && !std::isfinite(q.d[i + 1] - q.d[i])) return "a node law's segment width";
  }
  return nullptr;
}
}    // namespace

/* ----------------------------------------------------------------------
   bond_coeff T zones k1 k2 k3 r0|set z2 z3 [widths absolute|relative] [gamma G]
   bond_coeff T nodes N d1 F1 ... dN FN [r0 VALUE|set] [widths ...] [gamma G]
   bond_coeff T file FILE ENTRY [r0 VALUE|set] [gamma G]
------------------------------------------------------------------------- */

CementLaw CementCoeffs::parse(int narg, char **arg)
{
  const std::string who = fmt::format("Bond cement: bond_coeff {}", arg[0]);
  if (narg < 2)
    error->all(FLERR, "{}: expected 'bond_coeff T zones k1 k2 k3 r0 z2 z3 ...', 'bond_coeff T "
               "nodes N d1 F1 ...' or 'bond_coeff T file FILE ENTRY ...'", who);
  CementLaw p;
  p.set = 1;    // the default of node and file laws
  const std::string kind = arg[1];
  if (kind == "zones") {
    if (narg < 8)
      error->all(FLERR, "{} zones: expected 'bond_coeff T zones k1 k2 k3 r0 z2 z3 [widths "
                 "absolute|relative] [gamma G]', got {} args", who, narg);
    p.zones.k1 = utils::numeric(FLERR, arg[2], false, lmp);
    p.zones.k2 = utils::numeric(FLERR, arg[3], false, lmp);
    p.zones.k3 = utils::numeric(FLERR, arg[4], false, lmp);
    rest_length(p, who, arg[5]);
    p.zones.z2 = utils::numeric(FLERR, arg[6], false, lmp);
    p.zones.z3 = utils::numeric(FLERR, arg[7], false, lmp);
    parse_keywords(p, narg, arg, 8, who, false, true);
  } else if (kind == "nodes") {
    if (narg < 3)
      error->all(FLERR, "{} nodes: expected 'bond_coeff T nodes N d1 F1 ... dN FN [r0 VALUE|set] "
                 "[widths ...] [gamma G]'", who);
    const int n = utils::inumeric(FLERR, arg[2], false, lmp);
    if (n < 2 || n > CEMENT_MAX_NODES)
      error->all(FLERR, "{}: N = {} nodes is out of range (must be 2 to {})", who, arg[2],
                 CEMENT_MAX_NODES);
    if (narg < 3 + 2 * n)
      error->all(FLERR, "{} nodes: {} nodes need {} values, got {}", who, n, 2 * n, narg - 3);
    p.kind = CementLaw::NODES;
    p.nodes.n = n;
    for (int i = 0; i < n; i++) {
      p.nodes.d[i] = utils::numeric(FLERR, arg[3 + 2 * i], false, lmp);
      p.nodes.f[i] = utils::numeric(FLERR, arg[4 + 2 * i], false, lmp);
    }
    parse_keywords(p, narg, arg, 3 + 2 * n, who, true, true);
  } else if (kind == "file") {
    if (narg < 4)
      error->all(FLERR, "{} file: expected 'bond_coeff T file FILE ENTRY [r0 VALUE|set] "
                 "[gamma G]'", who);
    read_file_entry(p, arg[2], arg[3]);
    parse_keywords(p, narg, arg, 4, who, true, false);
  } else {
    error->all(FLERR, "{}: law {} is unknown (must be zones, nodes or file)", who, kind);
  }

  check(p, who);
  if (p.kind == CementLaw::NODES) cement_nodes_finalize(p.nodes);
  return p;
}

/* ----------------------------------------------------------------------
   r0 VALUE or set
------------------------------------------------------------------------- */

void CementCoeffs::rest_length(CementLaw &p, const std::string &who, const char *value)
{
  p.set = (strcmp(value, "set") == 0);
  p.r0 = p.set ? 0.0 : utils::numeric(FLERR, value, false, lmp);
  if (!std::isfinite(p.r0) || p.r0 < 0.0)
    error->all(FLERR, "{}: r0 = {} is out of range (must be >= 0 or 'set')", who, value);
}

/* ----------------------------------------------------------------------
   keywords after the law: r0 VALUE|set, widths absolute|relative, gamma G
------------------------------------------------------------------------- */

void CementCoeffs::parse_keywords(CementLaw &p, int narg, char **arg, int iarg,
                                  const std::string &who, bool allow_r0, bool allow_widths)
{
  for (; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg) error->all(FLERR, "{}: keyword {} needs a value", who, key);
    const char *val = arg[iarg + 1];
    if (key == "r0" && allow_r0) {
      rest_length(p, who, val);
    } else if (key == "widths" && allow_widths) {
      if (strcmp(val, "absolute") != 0 && strcmp(val, "relative") != 0)
        error->all(FLERR, "{}: widths {} is unknown (must be absolute or relative)", who, val);
      p.relative = (strcmp(val, "relative") == 0);
    } else if (key == "gamma") {
      p.gamma = utils::numeric(FLERR, val, false, lmp);
      RangeCheck::finite_nonnegative(error, FLERR, who, "gamma", p.gamma, val);
    } else {
      error->all(FLERR, "{}: keyword {} is unknown or not allowed here (allowed: {}{}gamma)", who,
                 key, allow_r0 ? "r0, " : "", allow_widths ? "widths, " : "");
    }
  }
}

/* ---------------------------------------------------------------------- */

void CementCoeffs::check(const CementLaw &p, const std::string &who)
{
  const auto shown = [](double value) { return fmt::format("{}", value); };
  if (p.kind == CementLaw::ZONES) {
    const CementZones &z = p.zones;
    RangeCheck::finite_nonnegative(error, FLERR, who, "k1", z.k1, shown(z.k1));
    RangeCheck::finite_nonnegative(error, FLERR, who, "k2", z.k2, shown(z.k2));
    RangeCheck::finite_nonnegative(error, FLERR, who, "k3", z.k3, shown(z.k3));
    RangeCheck::finite_positive(error, FLERR, who, "z2", z.z2, shown(z.z2));
    RangeCheck::finite_nonnegative(error, FLERR, who, "z3", z.z3, shown(z.z3));
  } else if (p.kind == CementLaw::NODES) {
    if (p.nodes.n < 2 || p.nodes.n > CEMENT_MAX_NODES)
      error->all(FLERR, "{}: N = {} nodes is out of range (must be 2 to {})", who, p.nodes.n,
                 CEMENT_MAX_NODES);
    CementNodes q = p.nodes;
    const char *msg = cement_nodes_finalize(q);
    if (msg) error->all(FLERR, "{}: bad node law: {}", who, msg);
    if (q.d[q.n - 1] <= 0.0)
      error->all(FLERR, "{}: the last node d = {} must lie beyond the rest length (d > 0), else "
                 "the bond is born broken", who, q.d[q.n - 1]);
  } else {
    error->all(FLERR, "{}: law kind {} is unknown (must be zones or nodes)", who, p.kind);
  }
  if (p.relative != 0 && p.relative != 1)
    error->all(FLERR, "{}: widths flag {} is out of range (must be 0 absolute or 1 relative)",
               who, p.relative);
  if (p.set != 0 && p.set != 1)
    error->all(FLERR, "{}: set flag {} is out of range (must be 0 or 1)", who, p.set);
  if (!std::isfinite(p.r0) || p.r0 < 0.0)
    error->all(FLERR, "{}: r0 = {} is out of range (must be >= 0 or 'set')", who, p.r0);
  RangeCheck::finite_nonnegative(error, FLERR, who, "gamma", p.gamma, shown(p.gamma));
  if (!p.set && p.relative && p.r0 == 0.0)
    error->all(FLERR, "{}: r0 = 0 with relative widths gives zones of width 0 (the bond is born "
               "broken): give r0 > 0, r0 set, or absolute widths", who);
  const char *overflow = overflow_of(p, p.set ? 1.0 : p.r0);
  if (overflow)
    error->all(FLERR, "{}: {} overflows (is not finite): the law's values are too large", who,
               overflow);
}

/* ----------------------------------------------------------------------
   one named entry of a cement parameter file, read on proc 0 with LAMMPS's
   PotentialFileReader (UNITS: tag, comments, LAMMPS_POTENTIALS), then sent
     NAME zones k1 k2 k3 z2 z3 relative|absolute
     NAME nodes N relative|absolute   + N lines "d F"
   The whole file is read, so that a name defined twice is an error; an
   entry's shape is always checked (a nodes entry's count says how many
   lines follow), its values only when it is the one asked for.
------------------------------------------------------------------------- */

void CementCoeffs::read_file_entry(CementLaw &p, const char *file, const char *entry)
{
  std::string problem;
  if (comm->me == 0) {
    PotentialFileReader reader(lmp, file, "cement");
    bool found = false;
    try {
      std::set<std::string> names;
      while (char *line = reader.next_line()) {
        ValueTokenizer values(line);
        const std::string name = values.next_string();
        if (!values.has_next()) throw TokenizerException("entry without a law", name);
        const std::string kind = values.next_string();
        if (!names.insert(name).second)
          throw TokenizerException("entry defined twice (names must be unique)", name);
        CementLaw q;
        try {
          if (kind == "zones") {
            if (values.count() != 8)
              throw std::runtime_error(fmt::format(
                  "a zones entry needs 'NAME zones k1 k2 k3 z2 z3 relative|absolute': '{}'", name));
            q.zones.k1 = values.next_double();
            q.zones.k2 = values.next_double();
            q.zones.k3 = values.next_double();
            q.zones.z2 = values.next_double();
            q.zones.z3 = values.next_double();
          } else if (kind == "nodes") {
            if (values.count() != 4)
              throw std::runtime_error(
                  fmt::format("a nodes entry needs 'NAME nodes N relative|absolute': '{}'", name));
            const std::string count = values.next_string();
            if (!utils::is_integer(count) || std::stol(count) < 2 ||
                std::stol(count) > CEMENT_MAX_NODES)
              throw std::runtime_error(fmt::format("entry {}: the number of nodes must be an "
                                                   "integer from 2 to {}, got '{}'",
                                                   name, CEMENT_MAX_NODES, count));
            q.kind = CementLaw::NODES;
            q.nodes.n = std::stoi(count);
            std::string bad_node;
            for (int i = 0; i < q.nodes.n; i++) {
              char *node_line = reader.next_line();
              if (!node_line)
                throw std::runtime_error(fmt::format(
                    "entry {}: the file ends before its {} node lines", name, q.nodes.n));
              try {
                ValueTokenizer node(node_line);
                if (node.count() != 2) throw TokenizerException("a node line needs 'd F'", name);
                q.nodes.d[i] = node.next_double();
                q.nodes.f[i] = node.next_double();
              } catch (TokenizerException &e) {
                if (bad_node.empty()) bad_node = e.what();
              }
            }
            if (!bad_node.empty()) throw TokenizerException(bad_node, name);
          } else {
            throw std::runtime_error(fmt::format(
                "the law of an entry must be zones or nodes: '{}' (entry {})", kind, name));
          }
          const std::string widths = values.next_string();
          if (widths != "relative" && widths != "absolute")
            throw TokenizerException("widths must be relative or absolute", widths);
          q.relative = (widths == "relative");
          if (name == entry) {
            q.set = 1;
            p = q;
            found = true;
          }
        } catch (TokenizerException &e) {
          if (name == entry) throw;
        }
      }
    } catch (std::exception &e) {
      problem = fmt::format("Bond cement: error reading cement file {}: {}", file, e.what());
    }
    if (problem.empty() && !found)
      problem = fmt::format("Bond cement: entry {} not found in cement file {}", entry, file);
  }

  RangeCheck::error_all_from_any(lmp, FLERR, problem);
  broadcast(p);
}

/* ----------------------------------------------------------------------
   full precision; a file law is written as the zones or nodes it holds
------------------------------------------------------------------------- */

std::string CementCoeffs::data_line(int i, const CementLaw &p)
{
  const std::string r0 = p.set ? std::string("set") : fmt::format("{:.17g}", p.r0);
  const char *widths = p.relative ? "relative" : "absolute";
  if (p.kind == CementLaw::ZONES)
    return fmt::format(
        "{} zones {:.17g} {:.17g} {:.17g} {} {:.17g} {:.17g} widths {} gamma {:.17g}\n", i,
        p.zones.k1, p.zones.k2, p.zones.k3, r0, p.zones.z2, p.zones.z3, widths, p.gamma);
  std::string line = fmt::format("{} nodes {}", i, p.nodes.n);
  for (int k = 0; k < p.nodes.n; k++)
    line += fmt::format(" {:.17g} {:.17g}", p.nodes.d[k], p.nodes.f[k]);
  return line + fmt::format(" r0 {} widths {} gamma {:.17g}\n", r0, widths, p.gamma);
}

/* ---------------------------------------------------------------------- */

void CementCoeffs::broadcast(CementLaw &p)
{
  int ints[NINTS];
  double values[NDOUBLES];
  to_values(p, ints, values);
  MPI_Bcast(ints, NINTS, MPI_INT, 0, world);
  MPI_Bcast(values, NDOUBLES, MPI_DOUBLE, 0, world);
  p = from_values(ints, values);
}

/* ---------------------------------------------------------------------- */

void CementCoeffs::write_restart(FILE *fp, const CementLaw &p)
{
  int ints[NINTS];
  double values[NDOUBLES];
  to_values(p, ints, values);
  fwrite(ints, sizeof(int), NINTS, fp);
  fwrite(values, sizeof(double), NDOUBLES, fp);
}

/* ---------------------------------------------------------------------- */

CementLaw CementCoeffs::read_restart(FILE *fp, int type)
{
  int ints[NINTS];
  double values[NDOUBLES];
  if (comm->me == 0) {
    utils::sfread(FLERR, ints, sizeof(int), NINTS, fp, nullptr, error);
    utils::sfread(FLERR, values, sizeof(double), NDOUBLES, fp, nullptr, error);
  }
  MPI_Bcast(ints, NINTS, MPI_INT, 0, world);
  MPI_Bcast(values, NDOUBLES, MPI_DOUBLE, 0, world);
  const std::string who = fmt::format("Bond cement: read_restart type {}", type);
  if (ints[0] == CementLaw::ZONES && ints[3] != 0)
    error->all(FLERR, "{}: N = {} nodes is out of range (must be 0 for a zones law)", who, ints[3]);
  if (ints[3] < 0 || ints[3] > CEMENT_MAX_NODES)
    error->all(FLERR, "{}: N = {} nodes is out of range (must be 2 to {})", who, ints[3],
               CEMENT_MAX_NODES);
  CementLaw p = from_values(ints, values);
  check(p, who);
  if (p.kind == CementLaw::NODES) cement_nodes_finalize(p.nodes);
  return p;
}

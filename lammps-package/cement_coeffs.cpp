/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   The coefficients of bond_style cement: parsing (bond_coeff and cement
   files through LAMMPS's PotentialFileReader), the one check that every
   way in (bond_coeff, read_restart) goes through, and the data-file line.
------------------------------------------------------------------------- */

#include "cement_coeffs.h"

#include "cement_checks.h"
#include "comm.h"
#include "error.h"
#include "potential_file_reader.h"
#include "tokenizer.h"

#include <cmath>
#include <cstring>
#include <set>
#include <stdexcept>

using namespace LAMMPS_NS;
using namespace CementKernel;

namespace {
// a law's values: NINTS ints, then NDOUBLES doubles, whatever its kind (a corrupt node count in a
// restart file then shifts nothing that follows)
constexpr int NINTS = 4;      // kind, relative, set, N
constexpr int NFIXED = 7;     // r0, gamma, k1, k2, k3, z2, z3; then d_i, F_i of every node slot
constexpr int NDOUBLES = NFIXED + 2 * CEMENT_MAX_NODES;

void to_values(const CementLaw &p, int *ints, double *values)
{
  const int n = (p.kind == CementLaw::NODES) ? p.nodes.n : 0;
  ints[0] = p.kind;
  ints[1] = p.relative;
  ints[2] = p.set;
  ints[3] = n;
  const CementZones &z = p.zones;
  const double fixed[NFIXED] = {p.r0, p.gamma, z.k1, z.k2, z.k3, z.z2, z.z3};
  for (int i = 0; i < NFIXED; i++) values[i] = fixed[i];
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
    const double z2 = z.z2 * scale, z3 = z.z3 * scale;
    if (!std::isfinite(r0 + z2 + z3)) return "the break distance r0 + z2 + z3";
    if (!std::isfinite(z.k2 * z2)) return "the cohesive strength k2 z2";
    if (!std::isfinite(z.k3 * z3)) return "the anti-reassembly barrier k3 z3";
    if (!std::isfinite(z.k2 * z2 * z2 + z.k3 * z3 * z3)) return "the energy to break k2 z2^2/4";
    if (!std::isfinite(z.k1 * (r0 > 0.0 ? r0 : 1.0) * (r0 > 0.0 ? r0 : 1.0)))
      return "the stop zone's force k1 r0";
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
  if (narg < 2)
    error->all(FLERR,
               "Incorrect number of args for bond_coeff cement: expected 'bond_coeff T "
               "zones k1 k2 k3 r0 z2 z3 ...', 'bond_coeff T nodes N d1 F1 ...' or 'bond_coeff T "
               "file FILE ENTRY ...'");
  CementLaw p;
  const std::string kind = arg[1];
  if (kind == "zones") {
    if (narg < 8)
      error->all(FLERR,
                 "Incorrect number of args for bond_coeff cement {} zones: expected "
                 "'bond_coeff T zones k1 k2 k3 r0 z2 z3 [widths absolute|relative] [gamma G]', "
                 "got {} args",
                 arg[0], narg);
    p.kind = CementLaw::ZONES;
    p.zones.k1 = utils::numeric(FLERR, arg[2], false, lmp);
    p.zones.k2 = utils::numeric(FLERR, arg[3], false, lmp);
    p.zones.k3 = utils::numeric(FLERR, arg[4], false, lmp);
    if (strcmp(arg[5], "set") == 0) {
      p.set = 1;
    } else {
      p.r0 = utils::numeric(FLERR, arg[5], false, lmp);
      if (!std::isfinite(p.r0) || p.r0 < 0.0)
        error->all(FLERR, "Bond_coeff cement {}: r0 = {} is out of range (must be >= 0 or 'set')",
                   arg[0], arg[5]);
    }
    p.zones.z2 = utils::numeric(FLERR, arg[6], false, lmp);
    p.zones.z3 = utils::numeric(FLERR, arg[7], false, lmp);
    parse_keywords(p, narg, arg, 8, false, true);
  } else if (kind == "nodes") {
    if (narg < 3)
      error->all(FLERR,
                 "Incorrect number of args for bond_coeff cement {} nodes: expected "
                 "'bond_coeff T nodes N d1 F1 ... dN FN [r0 VALUE|set] [widths ...] [gamma G]'",
                 arg[0]);
    const int nnodes = utils::inumeric(FLERR, arg[2], false, lmp);
    if (nnodes < 2 || nnodes > CEMENT_MAX_NODES)
      error->all(FLERR, "Bond_coeff cement {}: N = {} nodes is out of range (must be 2 to {})",
                 arg[0], arg[2], CEMENT_MAX_NODES);
    if (narg < 3 + 2 * nnodes)
      error->all(FLERR,
                 "Incorrect number of args for bond_coeff cement {} nodes: {} nodes need "
                 "{} values, got {}",
                 arg[0], nnodes, 2 * nnodes, narg - 3);
    p.kind = CementLaw::NODES;
    p.set = 1;    // default: instant set
    p.nodes.n = nnodes;
    for (int i = 0; i < nnodes; i++) {
      p.nodes.d[i] = utils::numeric(FLERR, arg[3 + 2 * i], false, lmp);
      p.nodes.f[i] = utils::numeric(FLERR, arg[4 + 2 * i], false, lmp);
    }
    parse_keywords(p, narg, arg, 3 + 2 * nnodes, true, true);
  } else if (kind == "file") {
    if (narg < 4)
      error->all(FLERR,
                 "Incorrect number of args for bond_coeff cement {} file: expected "
                 "'bond_coeff T file FILE ENTRY [r0 VALUE|set] [gamma G]'",
                 arg[0]);
    read_file_entry(p, arg[2], arg[3]);
    p.set = 1;    // default: instant set
    parse_keywords(p, narg, arg, 4, true, false);
  } else {
    error->all(FLERR, "Bond_coeff cement {}: law {} is unknown (must be zones, nodes or file)",
               arg[0], kind);
  }

  check(p, fmt::format("Bond_coeff cement {}", arg[0]));
  if (p.kind == CementLaw::NODES) cement_nodes_finalize(p.nodes);
  return p;
}

/* ----------------------------------------------------------------------
   keywords after the law: r0 VALUE|set, widths absolute|relative, gamma G
------------------------------------------------------------------------- */

int CementCoeffs::parse_keywords(CementLaw &p, int narg, char **arg, int iarg, bool allow_r0,
                               bool allow_widths)
{
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg)
      error->all(FLERR, "Bond_coeff cement {}: keyword {} needs a value", arg[0], key);
    const char *val = arg[iarg + 1];
    if (key == "r0" && allow_r0) {
      if (strcmp(val, "set") == 0) {
        p.set = 1;
        p.r0 = 0.0;
      } else {
        p.set = 0;
        p.r0 = utils::numeric(FLERR, val, false, lmp);
        if (!std::isfinite(p.r0) || p.r0 < 0.0)
          error->all(FLERR, "Bond_coeff cement {}: r0 = {} is out of range (must be >= 0 or 'set')",
                     arg[0], val);
      }
    } else if (key == "widths" && allow_widths) {
      if (strcmp(val, "absolute") == 0)
        p.relative = 0;
      else if (strcmp(val, "relative") == 0)
        p.relative = 1;
      else
        error->all(FLERR,
                   "Bond_coeff cement {}: widths {} is unknown (must be absolute or relative)",
                   arg[0], val);
    } else if (key == "gamma") {
      p.gamma = utils::numeric(FLERR, val, false, lmp);
      CementCheck::finite_nonnegative(error, FLERR, fmt::format("Bond_coeff cement {}", arg[0]),
                                      "gamma", p.gamma, val);
    } else {
      error->all(FLERR,
                 "Bond_coeff cement {}: keyword {} is unknown or not allowed here (allowed: {}{}"
                 "gamma)",
                 arg[0], key, allow_r0 ? "r0, " : "", allow_widths ? "widths, " : "");
    }
    iarg += 2;
  }
  return iarg;
}

/* ---------------------------------------------------------------------- */

void CementCoeffs::check(const CementLaw &p, const std::string &type)
{
  if (p.kind != CementLaw::ZONES && p.kind != CementLaw::NODES)
    error->all(FLERR, "{}: law kind {} is unknown (must be zones or nodes)", type, p.kind);
  if (p.kind == CementLaw::ZONES) {
    const CementZones &z = p.zones;
    const auto shown = [](double value) { return fmt::format("{}", value); };
    CementCheck::finite_nonnegative(error, FLERR, type, "k1", z.k1, shown(z.k1));
    CementCheck::finite_nonnegative(error, FLERR, type, "k2", z.k2, shown(z.k2));
    CementCheck::finite_nonnegative(error, FLERR, type, "k3", z.k3, shown(z.k3));
    CementCheck::finite_positive(error, FLERR, type, "z2", z.z2, shown(z.z2));
    CementCheck::finite_nonnegative(error, FLERR, type, "z3", z.z3, shown(z.z3));
  } else {
    if (p.nodes.n < 2 || p.nodes.n > CEMENT_MAX_NODES)
      error->all(FLERR, "{}: N = {} nodes is out of range (must be 2 to {})", type, p.nodes.n,
                 CEMENT_MAX_NODES);
    CementNodes q = p.nodes;
    const char *msg = cement_nodes_finalize(q);
    if (msg) error->all(FLERR, "{}: bad node law: {}", type, msg);
    if (q.d[q.n - 1] <= 0.0)
      error->all(FLERR,
                 "{}: the last node d = {} must lie beyond the rest length "
                 "(d > 0), else the bond is born broken",
                 type, q.d[q.n - 1]);
  }
  if (p.relative != 0 && p.relative != 1)
    error->all(FLERR, "{}: widths flag {} is out of range (must be 0 absolute or 1 relative)",
               type, p.relative);
  if (p.set != 0 && p.set != 1)
    error->all(FLERR, "{}: set flag {} is out of range (must be 0 or 1)", type, p.set);
  if (!std::isfinite(p.r0) || p.r0 < 0.0)
    error->all(FLERR, "{}: r0 = {} is out of range (must be >= 0 or 'set')", type, p.r0);
  CementCheck::finite_nonnegative(error, FLERR, type, "gamma", p.gamma, fmt::format("{}", p.gamma));
  // a law with fixed rest length 0 and relative widths has no cohesion zone at all: the bond
  // is born broken
  if (!p.set && p.relative && p.r0 == 0.0)
    error->all(FLERR,
               "{}: r0 = 0 with relative widths gives zones of width 0 (the bond is born broken): "
               "give r0 > 0, r0 set, or absolute widths",
               type);
  const char *overflow = overflow_of(p, p.set ? 1.0 : p.r0);
  if (overflow)
    error->all(FLERR, "{}: {} overflows (is not finite): the law's values are too large", type,
               overflow);
}

/* ----------------------------------------------------------------------
   one named entry of a cement parameter file, read on proc 0 with LAMMPS's
   PotentialFileReader (UNITS: tag, comments, LAMMPS_POTENTIALS), then sent
     NAME zones k1 k2 k3 z2 z3 relative|absolute
     NAME nodes N relative|absolute   + N lines "d F"
   The whole file is read, so that a name defined twice is an error.
------------------------------------------------------------------------- */

void CementCoeffs::read_file_entry(CementLaw &p, const char *file, const char *entry)
{
  std::string problem;
  if (comm->me == 0) {
    PotentialFileReader reader(lmp, file, "cement");
    bool found = false;
    std::set<std::string> names;
    try {
      char *line;
      while ((line = reader.next_line())) {
        ValueTokenizer values(line);
        const std::string name = values.next_string();
        if (!values.has_next()) throw TokenizerException("entry without a law", name);
        const std::string kind = values.next_string();
        if (!names.insert(name).second)
          throw TokenizerException("entry defined twice (names must be unique)", name);
        const bool wanted = (name == entry);
        // an entry's values are checked only when it is the one asked for; its shape always
        // (a nodes entry's count says how many lines follow)
        try {
          if (kind == "zones") {
            if (values.count() != 8)
              throw std::runtime_error(fmt::format(
                  "a zones entry needs 'NAME zones k1 k2 k3 z2 z3 relative|absolute': '{}'",
                  name));
            CementZones z;
            z.k1 = values.next_double();
            z.k2 = values.next_double();
            z.k3 = values.next_double();
            z.z2 = values.next_double();
            z.z3 = values.next_double();
            const std::string widths = values.next_string();
            if (widths != "relative" && widths != "absolute")
              throw TokenizerException("widths must be relative or absolute", widths);
            if (wanted) {
              p.kind = CementLaw::ZONES;
              p.zones = z;
              p.relative = (widths == "relative");
              found = true;
            }
          } else if (kind == "nodes") {
            if (values.count() != 4)
              throw std::runtime_error(fmt::format(
                  "a nodes entry needs 'NAME nodes N relative|absolute': '{}'", name));
            const std::string count = values.next_string();
            const std::string widths = values.next_string();
            if (!utils::is_integer(count) || std::stol(count) < 2 || std::stol(count) > CEMENT_MAX_NODES)
              throw std::runtime_error(fmt::format(
                  "entry {}: the number of nodes must be an integer from 2 to {}, got '{}'", name,
                  CEMENT_MAX_NODES, count));
            const int n = std::stoi(count);
            CementNodes q;
            q.n = n;
            std::string bad_node;
            for (int i = 0; i < n; i++) {
              char *node_line = reader.next_line();
              if (!node_line)
                throw std::runtime_error(fmt::format("entry {}: the file ends before its {} node lines",
                                                     name, n));
              try {
                ValueTokenizer node(node_line);
                if (node.count() != 2) throw TokenizerException("a node line needs 'd F'", name);
                q.d[i] = node.next_double();
                q.f[i] = node.next_double();
              } catch (TokenizerException &e) {
                if (bad_node.empty()) bad_node = e.what();
              }
            }
            if (!bad_node.empty()) throw TokenizerException(bad_node, name);
            if (widths != "relative" && widths != "absolute")
              throw TokenizerException("widths must be relative or absolute", widths);
            if (wanted) {
              p.kind = CementLaw::NODES;
              p.nodes = q;
              p.relative = (widths == "relative");
              found = true;
            }
          } else {
            throw std::runtime_error(fmt::format(
                "the law of an entry must be zones or nodes: '{}' (entry {})", kind, name));
          }
        } catch (TokenizerException &e) {
          if (wanted) throw;
        }
      }
    } catch (std::exception &e) {
      problem = fmt::format("Bond_coeff cement: error reading cement file {}: {}", file, e.what());
    }
    if (problem.empty() && !found)
      problem = fmt::format("Bond_coeff cement: entry {} not found in cement file {}", entry, file);
  }

  int len = problem.size();
  MPI_Bcast(&len, 1, MPI_INT, 0, world);
  if (len > 0) {
    problem.resize(len);
    MPI_Bcast(&problem[0], len, MPI_CHAR, 0, world);
    error->all(FLERR, problem);
  }
  broadcast(p);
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
  const std::string where = fmt::format("Read_restart: bond_style cement type {}", type);
  const int n = ints[3];
  if (ints[0] == CementLaw::ZONES && n != 0)
    error->all(FLERR, "{}: N = {} nodes is out of range (must be 0 for a zones law)", where, n);
  if (n < 0 || n > CEMENT_MAX_NODES)
    error->all(FLERR, "{}: N = {} nodes is out of range (must be 2 to {})", where, n,
               CEMENT_MAX_NODES);
  CementLaw p = from_values(ints, values);
  check(p, where);
  if (p.kind == CementLaw::NODES) cement_nodes_finalize(p.nodes);
  return p;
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

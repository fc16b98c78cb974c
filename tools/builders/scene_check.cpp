/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement builders: cement-build check (see scene_check.h, doc/own_scene.md).
------------------------------------------------------------------------- */

#include "scene_check.h"

#include "assembly.h"
#include "build_types.h"
#include "close_pairs.h"
#include "dry_check.h"
#include "geometry.h"
#include "network.h"
#include "options.h"
#include "writer.h"

#include "cement_law.h"
#include "stability.h"

#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <ostream>
#include <set>
#include <sstream>

namespace CementBuild {

namespace {

struct Bond {
  int type, i, j;
};

struct DataFile {
  std::map<int, double> type_mass;
  std::vector<Vec3> x;
  std::vector<int> type, mol;
  std::vector<Bond> bonds;
};

DataFile read_data(const std::string &path)
{
  std::ifstream in(path);
  if (!in) throw BuildError("cannot read the data file '" + path + "'");
  DataFile d;
  std::string line, section;
  std::map<int, int> index;    // atom ID -> index
  std::vector<std::array<double, 3>> pos;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string body = line.substr(0, line.find('#'));
    std::istringstream w(body);
    std::string first;
    if (!(w >> first)) continue;
    if (first == "Masses" || first == "Atoms" || first == "Bonds" || first == "Velocities" ||
        first == "Bond") {
      section = first;
      continue;
    }
    if (!std::isdigit(static_cast<unsigned char>(first[0])) && first[0] != '-') {
      section = "";
      continue;
    }
    std::istringstream v(body);
    if (section == "Masses") {
      int t;
      double m;
      if (v >> t >> m) d.type_mass[t] = m;
    } else if (section == "Atoms") {
      int id, mol, t;
      double a, b, c;
      if (!(v >> id >> mol >> t >> a >> b >> c))
        throw BuildError(path + ":" + std::to_string(lineno) + ": an Atoms line of atom_style bond "
                         "(ID molecule type x y z) was expected");
      index[id] = static_cast<int>(d.x.size());
      d.x.emplace_back(a, b, c);
      d.mol.push_back(mol);
      d.type.push_back(t);
    } else if (section == "Bonds") {
      int id, t, i, j;
      if (v >> id >> t >> i >> j) d.bonds.push_back({t, i, j});
    }
  }
  for (Bond &b : d.bonds) {
    if (!index.count(b.i) || !index.count(b.j))
      throw BuildError(path + ": a bond names an atom that is not in the Atoms section");
    b.i = index[b.i];
    b.j = index[b.j];
  }
  if (d.x.empty()) throw BuildError(path + ": no Atoms section (a data file of cement-build is expected)");
  return d;
}

struct Coeffs {
  std::map<int, std::array<double, 3>> link;    // type -> k r0 gamma
  int cement_type = 0;
  bool cement_type_given = false;
  double spacing = 0.0;
};

Coeffs read_coeffs(const std::string &path)
{
  std::ifstream in(path);
  if (!in) throw BuildError("cannot read the coefficients file '" + path + "' (give --coeffs)");
  Coeffs c;
  std::string line;
  while (std::getline(in, line)) {
    for (char &ch : line)
      if (ch == '"' || ch == '&') ch = ' ';
    std::istringstream w(line);
    std::vector<std::string> t;
    std::string s;
    while (w >> s) t.push_back(s);
    if (t.size() >= 4 && t[0] == "variable" && t[2] == "equal") {
      if (t[1] == "cb_cement_type") c.cement_type = std::atoi(t[3].c_str()), c.cement_type_given = true;
      if (t[1] == "cb_spacing") c.spacing = std::atof(t[3].c_str());
    }
    if (t.size() >= 5 && t[0] == "bond_coeff") {
      size_t k = 2;
      if (t[k] == "viscoelastic") ++k;
      if (t.size() < k + 3) continue;
      c.link[std::atoi(t[1].c_str())] = {std::atof(t[k].c_str()), std::atof(t[k + 1].c_str()),
                                         std::atof(t[k + 2].c_str())};
    }
  }
  // cb_cement_type 0: atoms built with --cement-types 0, which hold no cement (a dry structure)
  if (c.link.empty() || !c.cement_type_given)
    throw BuildError(path + ": no bond_coeff lines or cb_cement_type: a .coeffs file of cement-build is expected");
  return c;
}

// the cement law of an entry of a .cement file: what the check needs of it
struct Law {
  bool relative = true;
  double k1 = 0, k2 = 0, k3 = 0, z2 = 0, z3 = 0;    // zones (z relative or absolute)
  std::vector<std::pair<double, double>> nodes;     // nodes (d, F)
  // at rest length r0: slopes in compression and in tension, peak pull, force at d = -r0
  double slope_c(double r0) const { return nodes.empty() ? k1 : (nodes[0].second - nodes[1].second) / ((nodes[1].first - nodes[0].first) * (relative ? r0 : 1.0)); }
  double slope_t(double r0) const
  {
    if (nodes.empty()) return k2;
    for (size_t n = 1; n < nodes.size(); ++n)
      if (nodes[n].first > 0.0)
        return std::abs(nodes[n].second - nodes[n - 1].second) / ((nodes[n].first - nodes[n - 1].first) * (relative ? r0 : 1.0));
    return 0.0;
  }
  double strength(double r0) const
  {
    if (nodes.empty()) return 0.5 * k2 * z2 * (relative ? r0 : 1.0);
    double f = 0.0;
    for (const auto &n : nodes) f = std::max(f, -n.second);
    return f;
  }
  double stiffest(double r0) const
  {
    if (nodes.empty()) return std::max({k1, k2, k3});
    double s = 0.0;
    for (size_t n = 1; n < nodes.size(); ++n)
      if (nodes[n].first > nodes[n - 1].first)
        s = std::max(s, std::abs(nodes[n].second - nodes[n - 1].second) /
                            ((nodes[n].first - nodes[n - 1].first) * (relative ? r0 : 1.0)));
    return s;
  }
  // compression carried when the masses meet (r = 0): k1 r0 for the zones
  double capacity(double r0) const { return slope_c(r0) * r0; }
};

Law read_law(const std::string &path, const std::string &entry)
{
  std::ifstream in(path);
  if (!in) throw BuildError("cannot read the cement file '" + path + "'");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream w(line.substr(0, line.find('#')));
    std::string name, kind;
    if (!(w >> name >> kind) || name != entry) continue;
    Law l;
    std::string widths;
    if (kind == "zones") {
      if (!(w >> l.k1 >> l.k2 >> l.k3 >> l.z2 >> l.z3 >> widths))
        throw BuildError(path + ": entry '" + entry + "': zones k1 k2 k3 z2 z3 relative|absolute expected");
    } else if (kind == "nodes") {
      int n = 0;
      if (!(w >> n >> widths) || n < 2) throw BuildError(path + ": entry '" + entry + "': nodes N WIDTHS expected");
      for (int k = 0; k < n && std::getline(in, line); ++k) {
        std::istringstream v(line);
        double dd, f;
        if (!(v >> dd >> f)) throw BuildError(path + ": entry '" + entry + "': a node 'd F' expected");
        l.nodes.push_back({dd, f});
      }
    } else
      throw BuildError(path + ": entry '" + entry + "': unknown kind '" + kind + "' (zones or nodes)");
    l.relative = widths == "relative";
    return l;
  }
  throw BuildError(path + ": no entry '" + entry + "'");
}

const char *verdict(bool sound) { return sound ? "sound" : "NOT SOUND"; }

}    // namespace

int run_check(const std::vector<std::string> &args, std::ostream &out, std::ostream &err)
{
  return report_errors(err, [&]() -> int {
    std::string data, coeffs, law_file, entry;
    double g = 9.81, speed = 0.0, imass = 0.0, dt = 0.0, bumper = 0.0;
    double tilt = 0.0, bumper_k = 0.0, mu_s = 0.7;
    bool dry_asked = false, towards_y = false, at_middle = false;
    std::set<std::string> given;
    for (size_t i = 0; i < args.size(); ++i) {
      const std::string a = args[i];
      auto value = [&]() -> std::string { return option_value(args, i); };
      mark_given(given, a, a);
      if (a == "-h" || a == "--help") {
        out << "usage: cement-build check DATA --cement-file FILE --cement ENTRY [--coeffs FILE]\n"
               "       [--gravity G] [--impact-speed V] [--impactor-mass M] [--dt DT] [--bumper L]\n"
               "       cement-build check DATA --dry --bumper L [--bumper-k K] [--mu-s MU] [--tilt DEG]\n"
               "       [--towards x|y] [--contact-point masses|middle]\n\n"
               "The scales of a scene written by cement-build (SI units), each with a verdict:\n"
               "  timestep     the velocity-Verlet limit of the links and cement (s), against --dt\n"
               "  wave speed   spacing x sqrt(k / m) of the softest of links and cement (m/s), against\n"
               "               --impact-speed: sound below 0.1 of it, closer the atoms squash like jelly\n"
               "  standing     the structure under --gravity (m/s^2, default 9.81) held at its foot (the\n"
               "               masses within a quarter link length of the lowest): the largest force on\n"
               "               one cement bond (N) in compression against k1 r0 (what the stop carries\n"
               "               before the masses meet) and in tension against the cement's peak pull;\n"
               "               sound below half of each; the largest strain of a link\n"
               "  impact       the kinetic energy of --impactor-mass (kg) at --impact-speed (J) against\n"
               "               the energy to break every cement bond\n"
               "  bumpers      --bumper L, the threshold of pair_style bumper between atoms (m): the pairs\n"
               "               of masses of different atoms closer than L that no cement bond joins, which\n"
               "               the bumpers push apart from the first step\n"
               "  dry          a structure without cement, held by contact and friction (--dry, or atoms\n"
               "               built with --cement-types 0; no cement law): rigid-block statics, each atom\n"
               "               rigid, every pair of masses of different atoms closer than --bumper L + a/20\n"
               "               and every mass within a/20 of the lowest (the ground) a contact that pushes\n"
               "               only, within the friction cone --mu-s MU (0 to 10, default 0.7), under\n"
               "               --gravity turned --tilt DEG towards +x or +y (--towards, default x; 0 to\n"
               "               89.9 degrees, default 0): held\n"
               "               if such forces balance every atom; each contact's force acts on each atom\n"
               "               at its own mass of the pair (--contact-point masses, the default: as the\n"
               "               bumpers act, their friction making a couple of the pair's length times\n"
               "               the force) or on both at the pair's middle (middle: classical rigid blocks);\n"
               "               the largest contact force against\n"
               "               --bumper-k K (N/m, default the softest link's k) and L; the threshold\n"
               "               against the gaps: a WARNING if it starts the scene pre-compressed\n"
               "Exit status 0 whatever the verdicts (they are on the VERDICT lines), 1 on bad input.\n";
        return 0;
      } else if (a == "--coeffs") coeffs = value();
      else if (a == "--cement-file") law_file = value();
      else if (a == "--cement") entry = value();
      else if (a == "--gravity") g = number_in(a, value(), 0.0, 1e6, false, false, "m/s^2");
      else if (a == "--impact-speed") speed = number_in(a, value(), 0.0, 1e6, false, false, "m/s");
      else if (a == "--impactor-mass") imass = number_in(a, value(), 0.0, 1e30, false, false, "kg");
      else if (a == "--dt") dt = number_in(a, value(), 0.0, 1e6, true, false, "s");
      else if (a == "--bumper") bumper = number_in(a, value(), 0.0, 1e6, true, false, "m");
      else if (a == "--dry") dry_asked = true;
      else if (a == "--tilt") tilt = number_in(a, value(), 0.0, 89.9, false, false, "degrees");
      else if (a == "--towards") {
        const std::string v = value();
        if (v != "x" && v != "y") throw BuildError("--towards must be 'x' or 'y', got '" + v + "'");
        towards_y = v == "y";
      }
      else if (a == "--contact-point") {
        const std::string v = value();
        if (v != "masses" && v != "middle")
          throw BuildError("--contact-point must be 'masses' or 'middle', got '" + v + "'");
        at_middle = v == "middle";
      }
      else if (a == "--bumper-k") bumper_k = number_in(a, value(), 0.0, 1e12, true, false, "N/m");
      else if (a == "--mu-s") mu_s = number_in(a, value(), 0.0, 10.0, false, false);
      else if (a.size() > 1 && a[0] == '-') throw BuildError("unknown option '" + a + "' for check (see check --help)");
      else if (data.empty()) data = a;
      else throw BuildError("unexpected argument '" + a + "' (one data file only)");
    }
    if (data.empty()) throw BuildError("check needs a data file (see cement-build check --help)");
    if (coeffs.empty()) coeffs = data + ".coeffs";
    const DataFile d = read_data(data);
    const Coeffs c = read_coeffs(coeffs);
    int cement_bonds = 0;
    for (const Bond &b : d.bonds) cement_bonds += c.cement_type > 0 && b.type == c.cement_type;
    const bool dry = dry_asked || c.cement_type == 0;
    if (dry && (!law_file.empty() || !entry.empty()))
      throw BuildError("--cement-file and --cement do not apply to a dry structure (" +
                       std::string(dry_asked ? "--dry" : "atoms built with --cement-types 0") + ": no cement)");
    if (dry && cement_bonds > 0)
      throw BuildError("--dry: " + data + " has " + std::to_string(cement_bonds) + " cement bonds (type " +
                       std::to_string(c.cement_type) + "): check it with --cement-file FILE --cement ENTRY");
    if (dry && bumper <= 0.0)
      throw BuildError("a dry structure needs --bumper L, the bumper threshold between atoms (m)");
    if (!dry) {
      for (const char *o : {"--tilt", "--towards", "--bumper-k", "--mu-s", "--contact-point"})
        if (given.count(o)) throw BuildError(std::string(o) + " is for a dry structure (--dry)");
      if (law_file.empty() || entry.empty())
        throw BuildError("check needs the cement law: --cement-file FILE --cement ENTRY (or --dry --bumper L for a "
                         "structure without cement, held by friction)");
    }
    const Law law = dry ? Law() : read_law(law_file, entry);
    const int n = static_cast<int>(d.x.size());
    std::vector<double> m(n);
    for (int i = 0; i < n; ++i) {
      if (!d.type_mass.count(d.type[i])) throw BuildError(data + ": no mass for atom type " + std::to_string(d.type[i]));
      m[i] = d.type_mass.at(d.type[i]);
    }
    CheckReport r;
    std::ostringstream s;
    s.precision(4);

    // 1. timestep: the Gershgorin bound of fix dt/advisor (kernels/stability.h)
    std::vector<CementKernel::StabilityRow> rows(n);
    double kmin_link = 1e300, r0_min = 1e300;
    int ncement = 0;
    for (const Bond &b : d.bonds) {
      double k;
      if (b.type == c.cement_type) {
        const double r0 = (d.x[b.i] - d.x[b.j]).norm();
        k = law.stiffest(r0);
        r0_min = std::min(r0_min, r0);
        ++ncement;
      } else {
        if (!c.link.count(b.type)) throw BuildError(coeffs + ": no bond_coeff for bond type " + std::to_string(b.type));
        k = c.link.at(b.type)[0];
        kmin_link = std::min(kmin_link, k);
      }
      CementKernel::stability_add(rows[b.i].diag, rows[b.i].off, k, m[b.i], m[b.j]);
      CementKernel::stability_add(rows[b.j].diag, rows[b.j].off, k, m[b.j], m[b.i]);
    }
    double w2 = 0.0;
    for (const auto &row : rows) w2 = std::max(w2, CementKernel::stability_omega2(row.diag, row.off));
    r.dt_limit = CementKernel::verlet_dt_limit(w2);
    s << "masses " << n << " (" << *std::min_element(m.begin(), m.end()) << " to "
      << *std::max_element(m.begin(), m.end()) << " kg), links " << d.bonds.size() - ncement << ", cement bonds "
      << ncement;
    if (dry) s << " (a dry structure)\n";
    else s << " (law " << entry << " of " << law_file << ")\n";
    s << "timestep: stable below " << r.dt_limit << " s (links and cement, as fix dt/advisor)";
    if (dt > 0.0) {
      const bool ok = dt <= 0.5 * r.dt_limit;
      r.verdicts_failed += !ok;
      s << "; --dt " << dt << " s is " << dt / r.dt_limit << " of it\nVERDICT timestep " << verdict(ok)
        << (ok ? "" : ": take dt below half the limit (the bound ignores bumpers, ground and impacts)") << "\n";
    } else
      s << "; suggested " << 0.1 * r.dt_limit << " s\n";

    // 2. wave speed
    const double mmax = *std::max_element(m.begin(), m.end());
    const double a = c.spacing > 0.0 ? c.spacing : 0.02;
    const double kc = ncement ? law.slope_c(r0_min) : kmin_link;
    const double ksoft = std::min(kmin_link, kc);
    r.wave_speed = a * std::sqrt(ksoft / mmax);
    s << "wave speed: spacing " << a << " m x sqrt(k " << ksoft << " N/m / m " << mmax << " kg) = " << r.wave_speed
      << " m/s (links k " << kmin_link << " N/m, cement stop k1 " << kc << " N/m)";
    if (speed > 0.0) {
      r.impact_ratio = speed / r.wave_speed;
      const bool ok = r.impact_ratio < 0.1;
      r.verdicts_failed += !ok;
      s << "; impact " << speed << " m/s is " << r.impact_ratio << " of it\nVERDICT impact speed " << verdict(ok);
      if (!ok)
        s << (r.impact_ratio < 0.3 ? ": the atoms near the impact deform strongly" : ": the atoms will squash like jelly")
          << " (keep the impact below 0.1 of the wave speed: stiffer k, heavier-free masses or a slower impact)";
      s << "\n";
    } else
      s << "\n";

    // 3. standing under gravity: the linear static response, foot held (links with their
    // geometric stiffness, which is what makes the prestressed atoms rigid; cement with k1 in
    // compression, the tension slope in tension, iterated until the signs agree)
    double zmin = 1e300;
    for (const Vec3 &p : d.x) zmin = std::min(zmin, p[2]);
    std::vector<int> dof(n, -1);
    int ndof = 0;
    for (int i = 0; i < n; ++i)
      if (d.x[i][2] > zmin + 0.25 * a) dof[i] = ndof++;
    std::vector<double> kbond(d.bonds.size());
    std::vector<double> r0b(d.bonds.size()), tension(d.bonds.size(), 0.0);
    for (size_t b = 0; b < d.bonds.size(); ++b) {
      const Bond &bd = d.bonds[b];
      const double len = (d.x[bd.i] - d.x[bd.j]).norm();
      if (bd.type == c.cement_type) {
        r0b[b] = len;
        kbond[b] = law.slope_t(len);
      } else {
        const auto &k = c.link.at(bd.type);
        r0b[b] = k[1];
        kbond[b] = k[0];
        tension[b] = k[0] * (len - k[1]);
      }
    }
    Eigen::VectorXd u = Eigen::VectorXd::Zero(3 * ndof);
    if (!dry && g > 0.0 && ndof > 0) {
      Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * ndof);
      for (int i = 0; i < n; ++i)
        if (dof[i] >= 0) f[3 * dof[i] + 2] = -m[i] * g;
      for (int iter = 0; iter < 4; ++iter) {
        std::vector<Eigen::Triplet<double>> t;
        for (size_t b = 0; b < d.bonds.size(); ++b) {
          const Bond &bd = d.bonds[b];
          const Vec3 dx = d.x[bd.j] - d.x[bd.i];
          const double len = dx.norm();
          const Vec3 e = dx / len;
          const Eigen::Matrix3d K = kbond[b] * e * e.transpose() +
              (tension[b] / len) * (Eigen::Matrix3d::Identity() - e * e.transpose());
          const int di = dof[bd.i], dj = dof[bd.j];
          for (int p = 0; p < 3; ++p)
            for (int q = 0; q < 3; ++q) {
              if (di >= 0) t.emplace_back(3 * di + p, 3 * di + q, K(p, q));
              if (dj >= 0) t.emplace_back(3 * dj + p, 3 * dj + q, K(p, q));
              if (di >= 0 && dj >= 0) {
                t.emplace_back(3 * di + p, 3 * dj + q, -K(p, q));
                t.emplace_back(3 * dj + p, 3 * di + q, -K(p, q));
              }
            }
        }
        Eigen::SparseMatrix<double> A(3 * ndof, 3 * ndof);
        A.setFromTriplets(t.begin(), t.end());
        Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
        if (solver.info() != Eigen::Success) {
          r.held = false;
          break;
        }
        u = solver.solve(f);
        if (solver.info() != Eigen::Success || !u.allFinite() ||
            (A * u - f).norm() > 1e-6 * f.norm() || solver.vectorD().minCoeff() <= 0.0) {
          r.held = false;
          break;
        }
        bool changed = false;
        for (size_t b = 0; b < d.bonds.size(); ++b) {
          const Bond &bd = d.bonds[b];
          if (bd.type != c.cement_type) continue;
          const Vec3 ui = dof[bd.i] >= 0 ? Vec3(u.segment<3>(3 * dof[bd.i])) : Vec3::Zero();
          const Vec3 uj = dof[bd.j] >= 0 ? Vec3(u.segment<3>(3 * dof[bd.j])) : Vec3::Zero();
          const Vec3 e = (d.x[bd.j] - d.x[bd.i]).normalized();
          const double stretch = (uj - ui).dot(e);
          const double k = stretch < 0.0 ? law.slope_c(r0b[b]) : law.slope_t(r0b[b]);
          if (k != kbond[b]) kbond[b] = k, changed = true;
        }
        if (!changed) break;
      }
    }
    DryReport dr;
    if (dry) {
      // 3'. a dry structure: contacts that push and stick, never pull (dry_check.h)
      DryStructure ds;
      ds.x = d.x;
      ds.m = m;
      ds.mol = d.mol;
      ds.spacing = a;
      ds.gravity = g;
      ds.tilt = tilt;
      ds.towards_y = towards_y;
      ds.threshold = bumper;
      ds.k_contact = bumper_k > 0.0 ? bumper_k : kmin_link;
      ds.mu_s = mu_s;
      ds.at_middle = at_middle;
      dr = dry_standing(ds);
      r.held = dr.held;
      r.verdicts_failed += print_dry_report(ds, dr, s);
    } else if (!r.held) {
      r.verdicts_failed++;
      s << "standing: NOT HELD: the structure held at its foot (masses below z = " << zmin + 0.25 * a
        << " m) has a mechanism or a free part (an atom without cement, a piece not on the ground, or a joint whose "
           "cement bonds are all parallel and so cannot resist shear: cement the neighbours across the gap too, "
           "cement RMAX a little above the link length)\n"
        << "  (a linear static solve: a mechanism costs no energy to first order. LAMMPS may still show it "
           "standing for a while, held by bumpers, the ground's friction and the links' stiffness at finite "
           "displacement, until a disturbance finds the mechanism: run it longer with no load to see)\n"
        << "VERDICT standing NOT SOUND: it falls apart under gravity\n";
    } else if (g > 0.0) {
      double strength = 0.0, cap_at = 0.0;
      for (size_t b = 0; b < d.bonds.size(); ++b) {
        const Bond &bd = d.bonds[b];
        const Vec3 ui = dof[bd.i] >= 0 ? Vec3(u.segment<3>(3 * dof[bd.i])) : Vec3::Zero();
        const Vec3 uj = dof[bd.j] >= 0 ? Vec3(u.segment<3>(3 * dof[bd.j])) : Vec3::Zero();
        const Vec3 e = (d.x[bd.j] - d.x[bd.i]).normalized();
        const double stretch = (uj - ui).dot(e);
        if (bd.type == c.cement_type) {
          const double f = kbond[b] * stretch;    // > 0: tension
          strength = law.strength(r0b[b]);
          if (f < 0.0 && -f > r.max_compression) r.max_compression = -f, cap_at = law.capacity(r0b[b]);
          if (f < 0.0) r.max_crush = std::max(r.max_crush, -f / law.capacity(r0b[b]));
          r.max_tension = std::max(r.max_tension, f);
        } else
          r.max_link_strain = std::max(r.max_link_strain, std::abs(stretch) / r0b[b]);
      }
      r.compression_capacity = cap_at;
      r.strength = strength;
      double weight = 0.0;
      for (int i = 0; i < n; ++i) weight += m[i] * g;
      s << "standing under " << g << " m/s^2 (weight " << weight << " N, held at its foot):\n"
        << "  most compressed cement bond " << r.max_compression << " N against " << cap_at
        << " N carried before its masses meet (k1 r0); the most loaded against its own k1 r0: "
        << r.max_crush << " of it\n"
        << "  most stretched cement bond " << r.max_tension << " N against the cement's peak pull " << strength << " N\n"
        << "  largest link strain " << r.max_link_strain << "\n";
      const bool okc = r.max_crush < 0.5;
      const bool okt = r.max_tension < 0.5 * strength;
      const bool okl = r.max_link_strain < 0.05;
      r.verdicts_failed += !okc + !okt + !okl;
      s << "VERDICT compression " << verdict(okc)
        << (okc ? "" : ": the joints crush under the weight (stiffer cement k1, lighter masses, a lower structure)")
        << "\nVERDICT tension " << verdict(okt)
        << (okt ? "" : ": cement bonds pull apart under the weight alone (a stronger cement, or less span)")
        << "\nVERDICT links " << verdict(okl)
        << (okl ? "" : ": the atoms squash under the weight (stiffer links --k, lighter masses)") << "\n";
    }

    // 4. bumpers: pairs of masses of different atoms within the threshold and not cemented are
    // pushed apart from the first step (a threshold longer than the gap across the joints)
    if (bumper > 0.0 && !dry) {
      std::set<std::pair<int, int>> cemented;
      for (const Bond &b : d.bonds)
        if (b.type == c.cement_type) cemented.insert({std::min(b.i, b.j), std::max(b.i, b.j)});
      long long pushed = 0;
      double closest = 1e300;
      for_each_close_pair(d.x, bumper, [&](int i, int j, double r) {
        if (d.mol[i] != d.mol[j] && !cemented.count({i, j})) ++pushed, closest = std::min(closest, r);
      });
      const bool ok = pushed == 0;
      r.verdicts_failed += !ok;
      s << "bumpers: threshold " << bumper << " m: " << pushed
        << " pairs of masses of different atoms closer than it and not cemented";
      if (!ok) s << " (the closest " << closest << " m apart)";
      s << "\nVERDICT bumpers " << verdict(ok)
        << (ok ? "" : ": they push the atoms apart from the first step; take the threshold below the gap across "
                      "the joints, or cement those pairs")
        << "\n";
    }

    // 5. impact energy against the energy to break the cement
    if (imass > 0.0 && speed > 0.0) {
      double ebreak = 0.0;
      for (size_t b = 0; b < d.bonds.size(); ++b)
        if (d.bonds[b].type == c.cement_type) {
          const double r0 = r0b[b];
          if (law.nodes.empty()) {
            const double sc = law.relative ? r0 : 1.0;
            CementKernel::CementZones z{r0, law.z2 * sc, law.z3 * sc, law.k1, law.k2, law.k3};
            ebreak += CementKernel::cement_break_energy(z);
          }
        }
      const double ek = 0.5 * imass * speed * speed;
      s << "impact: " << ek << " J (" << imass << " kg at " << speed << " m/s)";
      if (ebreak > 0.0) s << " against " << ebreak << " J to break every cement bond (" << ek / ebreak << " times)";
      s << "\n";
    }
    s << "SCALE dt_limit_s " << r.dt_limit << " wave_speed_m_s " << r.wave_speed << " impact_ratio " << r.impact_ratio
      << " max_compression_N " << r.max_compression << " compression_capacity_N " << r.compression_capacity
      << " crush_ratio " << r.max_crush << " max_tension_N " << r.max_tension << " strength_N " << r.strength << " max_link_strain "
      << r.max_link_strain << " held " << (r.held ? 1 : 0) << " not_sound " << r.verdicts_failed;
    if (dry)
      s << " dry 1 contacts " << dr.contacts << " ground_contacts " << dr.ground_contacts << " max_friction "
        << dr.max_friction << " max_contact_force_N " << dr.max_normal << " residual " << dr.residual << " sweeps " << dr.sweeps << " gap_min_m " << dr.gap_min << " gap_max_m "
        << dr.gap_max << " precompressed " << dr.precompressed;
    s << "\n";
    out << s.str();
    return 0;
  });
}

}    // namespace CementBuild

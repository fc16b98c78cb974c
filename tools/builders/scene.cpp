/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement builders: cement-build scene (see scene.h, doc/builders.md).
------------------------------------------------------------------------- */

#include "scene.h"

#include "assembly.h"
#include "atom_check.h"
#include "geometry.h"
#include "network.h"
#include "options.h"
#include "writer.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <ostream>
#include <set>
#include <sstream>
#include <unordered_map>

namespace CementBuild {

std::string scene_format()
{
  return R"(Scene file (cement-build scene FILE -o OUT): one command per line, '#' starts a comment, SI units.
  set OPTION VALUE ...      defaults for the atom lines below it: --spacing, --k, --gamma,
                            --prestress, --cells NX NY NZ, --masses, --angle, --gap (clearance
                            between atoms for repeat and wedges, m; 0.002), --thickness
                            (a wedge's radial thickness, m; NZ link lengths if not given), --mass
                            (--mass only before the first atom: one mass for every point mass)
  cement RMAX               write a cement bond between every two masses of different atoms
                            closer than RMAX (m); without it no cement bond is written (use
                            create_bonds many in LAMMPS)
  KIND X Y Z [rotate AX AY AZ DEG]... [repeat N DX DY DZ | repeat N x|y|z] [OPTION VALUE]...
                            one atom of the builder (cube, lego, wedge, ...) or 'list FILE' (an
                            atom given as masses and links), its own frame turned by DEG degrees
                            about the axis (AX, AY, AZ) (in the order given), then moved by
                            (X, Y, Z); repeat: N copies, each (DX, DY, DZ) further, or side by
                            side along x, y or z (the atom's size + --gap apart). The frame of
                            an atom is that of 'cement-build KIND' (lowest corner at the origin);
                            a wedge's origin is its arch centre, its axis +z.
List atom file (KIND 'list FILE', FILE relative to the scene file):
  mass X Y Z                one point mass (m); numbered from 1 in the order given
  link I J                  a link (spring of --k, rest length its listed length)
  strut I J                 a prestressed link (--prestress longer than listed)
  The atom must be rigid (6 zero modes), like the builder's own.
)";
}

namespace {

struct LineError {
  std::string file;
  int line;
  std::string where(int field, const std::string &what) const
  {
    return file + ":" + std::to_string(line) + ": field " + std::to_string(field) + " (" + what + ")";
  }
};

std::vector<std::string> split(const std::string &line)
{
  std::string s = line.substr(0, line.find('#'));
  std::istringstream in(s);
  std::vector<std::string> w;
  std::string t;
  while (in >> t) w.push_back(t);
  return w;
}

// The next line of `in` that has words (comments and blank lines skipped): its words in w, its
// number in n (counted from the caller's n); false at the end.
bool next_words(std::istream &in, int &n, std::vector<std::string> &w)
{
  std::string line;
  while (std::getline(in, line)) {
    ++n;
    w = split(line);
    if (!w.empty()) return true;
  }
  return false;
}

std::string folder_of(const std::string &path)
{
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

// options an atom line (or a set line) may carry, with their ranges (as the command line)
struct AtomOptions {
  AtomParams p;
  std::set<std::string> given;
};

constexpr double kMinSpacing = 1e-9, kMaxSpacing = 1e6, kMinPositive = 1e-30, kMaxPositive = 1e30;

// reads the options from w[k..]: returns the index after them
size_t read_options(const std::vector<std::string> &w, size_t k, AtomOptions &o, const LineError &le,
                    bool mass_allowed)
{
  while (k < w.size()) {
    const std::string opt = w[k];
    const int field = static_cast<int>(k) + 1;
    auto value = [&](int n = 0) -> std::string {
      if (k + 1 + n >= w.size()) throw BuildError(le.where(field, opt) + " needs a value");
      return w[k + 1 + n];
    };
    const std::string tag = le.where(field + 1, opt);
    if (opt == "--spacing") o.p.spacing = number_in(tag, value(), kMinSpacing, kMaxSpacing, false, false, "m");
    else if (opt == "--k") o.p.k = number_in(tag, value(), kMinPositive, kMaxPositive, false, false, "N/m");
    else if (opt == "--gamma") o.p.gamma = number_in(tag, value(), 0.0, kMaxPositive, false, false, "N s/m");
    else if (opt == "--prestress") o.p.prestress = number_in(tag, value(), 0.0, 0.5, false, true);
    else if (opt == "--angle") o.p.wedge_angle = number_in(tag, value(), 0.0, 90.0, true, false, "degrees");
    else if (opt == "--gap") o.p.wedge_gap = number_in(tag, value(), 0.0, 1e6, false, false, "m");
    else if (opt == "--thickness") o.p.wedge_thickness = number_in(tag, value(), 0.0, 1e6, true, false, "m");
    else if (opt == "--masses") o.p.helix_masses = integer_in(tag, value(), 5, 450);
    else if (opt == "--mass") {
      if (!mass_allowed)
        throw BuildError(le.where(field, opt) + ": every point mass of a scene has one mass: give "
                         "'set --mass M' before the first atom line");
      o.p.mass = number_in(tag, value(), kMinPositive, kMaxPositive, false, false, "kg");
    } else if (opt == "--cells") {
      o.p.nx = integer_in(le.where(field + 1, "--cells NX"), value(0), 1, 1000);
      o.p.ny = integer_in(le.where(field + 2, "--cells NY"), value(1), 1, 1000);
      o.p.nz = integer_in(le.where(field + 3, "--cells NZ"), value(2), 1, 1000);
      k += 2;
    } else
      throw BuildError(le.where(field, opt) + ": unknown option '" + opt +
                       "' (allowed: --spacing --k --gamma --prestress --cells --masses --angle --gap "
                       "--thickness, and --mass on a set line)");
    o.given.insert(opt);
    k += 2;
  }
  return k;
}

// an atom given as masses and links
Atom read_list_atom(const std::string &path, const std::string &shown, const AtomParams &p)
{
  std::ifstream in(path);
  if (!in) throw BuildError(shown + ": cannot read the list atom file '" + path + "'");
  std::vector<Vec3> x;
  struct Pair {
    int i, j;
    bool strut;
  };
  std::vector<Pair> pairs;
  std::vector<std::string> w;
  int n = 0;
  while (next_words(in, n, w)) {
    const LineError le{path, n};
    if (w[0] == "mass") {
      if (w.size() != 4) throw BuildError(le.where(1, "mass") + ": needs 3 numbers X Y Z (m)");
      Vec3 v;
      for (int d = 0; d < 3; ++d)
        v[d] = number_in(le.where(d + 2, std::string(1, "xyz"[d])), w[d + 1], -1e6, 1e6, false, false, "m");
      x.push_back(v);
    } else if (w[0] == "link" || w[0] == "strut") {
      if (w.size() != 3) throw BuildError(le.where(1, w[0]) + ": needs 2 mass numbers I J");
      const int i = integer_in(le.where(2, "I"), w[1], 1, 1000000);
      const int j = integer_in(le.where(3, "J"), w[2], 1, 1000000);
      if (i > static_cast<int>(x.size()) || j > static_cast<int>(x.size()))
        throw BuildError(le.where(i > static_cast<int>(x.size()) ? 2 : 3, "I J") +
                         ": no such mass yet (" + std::to_string(x.size()) + " masses listed above this line)");
      if (i == j) throw BuildError(le.where(3, "J") + ": a link joins a mass to itself");
      pairs.push_back({i - 1, j - 1, w[0] == "strut"});
    } else
      throw BuildError(le.where(1, "command") + ": unknown '" + w[0] + "' (allowed: mass, link, strut)");
  }
  if (x.size() < 2 || pairs.empty())
    throw BuildError(path + ": a list atom needs masses and links (found " + std::to_string(x.size()) +
                     " masses, " + std::to_string(pairs.size()) + " links)");
  Atom a;
  a.kind = "list " + shown;
  a.x = x;
  a.molecule.assign(x.size(), 1);
  a.mass = p.mass;
  double lmin = 1e300;
  // one bond type per distinct (length, strut): lengths equal to 1e-9 relative
  for (const Pair &q : pairs) {
    const double len = (x[q.i] - x[q.j]).norm();
    if (!(len > 0.0))
      throw BuildError(path + ": masses " + std::to_string(q.i + 1) + " and " + std::to_string(q.j + 1) +
                       " coincide: a link needs a length");
    lmin = std::min(lmin, len);
    int t = -1;
    for (size_t n2 = 0; n2 < a.types.size(); ++n2)
      if (a.types[n2].prestressed == q.strut && std::abs(a.types[n2].built - len) <= 1e-9 * len)
        t = static_cast<int>(n2);
    if (t < 0) {
      LinkType lt;
      lt.name = std::string(q.strut ? "strut" : "link") + " of length " + number_text(len);
      lt.built = len;
      lt.prestressed = q.strut;
      a.types.push_back(lt);
      t = static_cast<int>(a.types.size()) - 1;
    }
    a.links.push_back({q.i, q.j, t});
  }
  a.spacing = lmin;
  set_link_coefficients(a, p);
  return a;
}

Eigen::Matrix3d rotation(double ax, double ay, double az, double deg, const std::string &where)
{
  const Vec3 axis(ax, ay, az);
  if (!(axis.norm() > 0.0)) throw BuildError(where + ": the rotation axis (0, 0, 0) has no direction");
  return Eigen::AngleAxisd(deg * std::acos(-1.0) / 180.0, axis.normalized()).toRotationMatrix();
}

struct Line {
  int number = 0;
  std::string kind, key;    // key: the atom with its options (one built atom per key)
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Vec3 t = Vec3::Zero(), step = Vec3::Zero();
  int copies = 1;
  int auto_axis = -1;       // repeat N x|y|z: step = the atom's size along it + the gap
  double gap = 0.002;
};

// a hash of cells of size h for pair searches
// the atom of a placement as an error names it: "this cube" (of the line the error is on, with
// "(copy 2 of its repeat)" if the line has copies), "the cube of line 1", "copy 1 of the same line"
std::string this_atom(const Placement &p)
{
  if (p.copies == 1) return "this " + p.kind;
  return "this " + p.kind + " (copy " + std::to_string(p.copy + 1) + " of its repeat)";
}
std::string other_atom(const Placement &p, const Placement &from)
{
  if (p.line == from.line) return "copy " + std::to_string(p.copy + 1) + " of the same line";
  std::string s = "the " + p.kind + " of line " + std::to_string(p.line);
  if (p.copies > 1) s += " (copy " + std::to_string(p.copy + 1) + ")";
  return s;
}

// a link length of 0.5 m or more is most likely centimetres or millimetres typed as metres
std::string unit_hint(double spacing)
{
  if (spacing < 0.5) return "";
  std::ostringstream s;
  s << " (the link length is " << spacing << " m: scene files are in SI units, metres; for "
    << spacing << " cm give --spacing " << spacing / 100 << ")";
  return s.str();
}

struct Grid {
  double h;
  std::unordered_map<long long, std::vector<int>> cells;
  long long key(long long i, long long j, long long k) const
  {
    return (i * 73856093LL) ^ (j * 19349663LL) ^ (k * 83492791LL);
  }
  long long c(double v) const { return static_cast<long long>(std::floor(v / h)); }
  template <class F>
  void pairs(const std::vector<Vec3> &x, F f)
  {
    for (size_t n = 0; n < x.size(); ++n) cells[key(c(x[n][0]), c(x[n][1]), c(x[n][2]))].push_back(static_cast<int>(n));
    for (size_t n = 0; n < x.size(); ++n) {
      const long long ci = c(x[n][0]), cj = c(x[n][1]), ck = c(x[n][2]);
      std::set<long long> seen;
      for (long long i = ci - 1; i <= ci + 1; ++i)
        for (long long j = cj - 1; j <= cj + 1; ++j)
          for (long long k = ck - 1; k <= ck + 1; ++k) {
            const long long kk = key(i, j, k);
            if (!seen.insert(kk).second) continue;
            const auto it = cells.find(kk);
            if (it == cells.end()) continue;
            for (int m : it->second)
              if (m > static_cast<int>(n) && (x[m] - x[n]).norm() < h) f(static_cast<int>(n), m);
          }
    }
  }
};

}    // namespace

Scene build_scene(const std::string &text, const std::string &name, double cement_override)
{
  Scene sc;
  AtomOptions defaults;
  bool any_atom = false;
  double cement_rmax = 0.0;
  int cement_line = 0;
  std::vector<Line> lines;
  std::map<std::string, Atom> atoms;    // built, relaxed and checked once per key
  std::map<std::string, AtomReport> reports;
  std::vector<std::string> order;
  std::istringstream in(text);
  std::vector<std::string> w;
  int n = 0;
  while (next_words(in, n, w)) {
    const LineError le{name, n};
    if (w[0] == "set") {
      if (w.size() < 3) throw BuildError(le.where(2, "OPTION") + ": 'set' needs an option and its value");
      read_options(w, 1, defaults, le, !any_atom);
      continue;
    }
    if (w[0] == "cement") {
      if (w.size() != 2) throw BuildError(le.where(1, "cement") + ": needs one distance RMAX (m)");
      cement_rmax = number_in(le.where(2, "RMAX"), w[1], 0.0, 1e6, true, false, "m");
      cement_line = n;
      continue;
    }
    // an atom line
    Line L;
    L.number = n;
    size_t k = 0;
    std::string path;
    if (w[0] == "list") {
      if (w.size() < 2) throw BuildError(le.where(2, "FILE") + ": 'list' needs the file of the atom");
      path = w[1];
      L.kind = "list " + path;
      k = 2;
    } else {
      bool known = false;
      for (const auto &nm : atom_names()) known = known || nm == w[0];
      if (!known) {
        std::string all;
        for (const auto &nm : atom_names()) all += (all.empty() ? "" : ", ") + nm;
        throw BuildError(le.where(1, "KIND") + ": unknown atom '" + w[0] + "' (known: " + all +
                         ", list FILE; commands: set, cement)");
      }
      L.kind = w[0];
      k = 1;
    }
    if (w.size() < k + 3) throw BuildError(le.where(static_cast<int>(k) + 1, "X Y Z") + ": needs the position X Y Z (m)");
    for (int d = 0; d < 3; ++d)
      L.t[d] = number_in(le.where(static_cast<int>(k) + d + 1, std::string(1, "XYZ"[d])), w[k + d], -1e6, 1e6,
                         false, false, "m");
    k += 3;
    while (k < w.size() && (w[k] == "rotate" || w[k] == "repeat")) {
      const int f = static_cast<int>(k) + 1;
      if (w[k] == "repeat" && w.size() >= k + 3 && (w[k + 2] == "x" || w[k + 2] == "y" || w[k + 2] == "z")) {
        // repeat N AXIS: side by side along the axis, the atom's size + the scene's gap apart
        L.copies = integer_in(le.where(f + 1, "repeat N"), w[k + 1], 1, 100000);
        L.auto_axis = w[k + 2][0] - 'x';
        k += 3;
        continue;
      }
      if (w.size() < k + 5)
        throw BuildError(le.where(f, w[k]) + (w[k] == "rotate" ? ": needs AX AY AZ DEG" : ": needs N DX DY DZ"));
      if (w[k] == "rotate") {
        double v[4];
        const char *what[4] = {"AX", "AY", "AZ", "DEG"};
        for (int d = 0; d < 4; ++d)
          v[d] = number_in(le.where(f + d + 1, std::string("rotate ") + what[d]), w[k + 1 + d], -1e6, 1e6, false,
                           false, d == 3 ? "degrees" : "");
        L.R = rotation(v[0], v[1], v[2], v[3], le.where(f, "rotate")) * L.R;
      } else {
        L.copies = integer_in(le.where(f + 1, "repeat N"), w[k + 1], 1, 100000);
        for (int d = 0; d < 3; ++d)
          L.step[d] = number_in(le.where(f + d + 2, std::string("repeat D") + "XYZ"[d]), w[k + 2 + d], -1e6, 1e6,
                                false, false, "m");
      }
      k += 5;
    }
    AtomOptions o = defaults;
    o.given.clear();
    read_options(w, k, o, le, false);
    L.gap = o.p.wedge_gap;
    // the builder's default prestress for the kind (0 for the slat and the helix), 0.02 for the
    // struts of a list atom, unless given
    if (!defaults.given.count("--prestress") && !o.given.count("--prestress"))
      o.p.prestress = (L.kind.rfind("list ", 0) == 0) ? 0.02 : default_prestress(L.kind);
    std::ostringstream key;
    key.precision(17);
    key << L.kind << " " << o.p.spacing << " " << o.p.k << " " << o.p.gamma << " " << o.p.prestress << " "
        << o.p.nx << " " << o.p.ny << " " << o.p.nz << " " << o.p.helix_masses << " " << o.p.wedge_angle << " "
        << o.p.wedge_gap << " " << o.p.wedge_thickness;
    L.key = key.str();
    if (!atoms.count(L.key)) {
      Atom a;
      try {
        a = L.kind.rfind("list ", 0) == 0
            ? read_list_atom(path.size() && path[0] == '/' ? path : folder_of(name) + path, path, o.p)
            : make_atom(L.kind, o.p);
        relax_in_frame(a);
        const AtomReport r = analyse_atom(a);
        check_atom(a, r);
        reports[L.key] = r;
      } catch (const BuildError &e) {
        throw BuildError(name + ":" + std::to_string(n) + ": " + L.kind + ": " + e.what());
      }
      atoms[L.key] = a;
      order.push_back(L.key);
    }
    any_atom = true;
    lines.push_back(L);
  }
  if (lines.empty()) throw BuildError(name + ": no atom line (see cement-build --help, Scene file)");
  if (cement_override > 0.0) cement_rmax = cement_override;

  // the scene: the atoms' link types one after the other, the copies placed
  Atom &all = sc.all;
  all.kind = "scene " + name;
  all.mass = defaults.p.mass;
  all.volumetric = false;
  std::map<std::string, int> type_offset;
  std::ostringstream rep;
  rep.precision(4);
  for (const std::string &key : order) {
    const Atom &a = atoms.at(key);
    type_offset[key] = static_cast<int>(all.types.size());
    for (LinkType t : a.types) {
      t.name = a.kind + ": " + t.name;
      all.types.push_back(t);
    }
    all.spacing = std::max(all.spacing, a.spacing);
    for (const auto &v : a.vars)
      if (std::find_if(all.vars.begin(), all.vars.end(), [&](const auto &u) { return u.first == v.first; }) ==
          all.vars.end())
        all.vars.push_back(v);
    const AtomReport &r = reports.at(key);
    Vec3 lo = a.x.front(), hi = lo;
    for (const Vec3 &p : a.x) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    rep << "atom " << a.kind << ": size " << hi[0] - lo[0] << " x " << hi[1] - lo[1] << " x " << hi[2] - lo[2]
        << " m (x from " << lo[0] << ", z from " << lo[2] << " m in its frame), " << r.masses << " masses of " << a.mass << " kg, " << r.links
        << " links (bond types " << type_offset[key] + 1 << ".." << type_offset[key] + a.types.size()
        << "), " << r.modes.zero << " zero modes, energy at rest " << r.energy << " J, timestep limit "
        << r.dt.network_limit << " s (suggested " << r.dt.suggested << " s)\n";
  }
  double dmin = 1e300;
  for (const auto &kv : atoms) dmin = std::min(dmin, kv.second.spacing);
  int mol = 0;
  for (Line &L : lines) {
    const Atom &a = atoms.at(L.key);
    if (L.auto_axis >= 0) {
      Vec3 lo = L.R * a.x.front(), hi = lo;
      for (const Vec3 &p : a.x) lo = lo.cwiseMin(L.R * p), hi = hi.cwiseMax(L.R * p);
      L.step = Vec3::Zero();
      L.step[L.auto_axis] = hi[L.auto_axis] - lo[L.auto_axis] + L.gap;
    }
    for (int c = 0; c < L.copies; ++c) {
      ++mol;
      const int base = all.nmasses();
      const Vec3 t = L.t + c * L.step;
      for (const Vec3 &p : a.x) {
        all.x.push_back(L.R * p + t);
        all.molecule.push_back(mol);
      }
      for (const Link &l : a.links) all.links.push_back({l.i + base, l.j + base, l.type + type_offset[L.key]});
      sc.placed.push_back({L.number, mol, L.kind, c, L.copies});
    }
  }
  // overlaps: two masses of different atoms closer than the clearance rule allows, atoms placed
  // on top of each other or touching with no gap. The rule: 2 % of the smallest link length (a
  // tenth of the builder's default gap), or half the smaller --gap of the two atoms' lines if
  // that is less (a scene asked for a small clearance: a dry arch), but never below 0.1 % of a
  // link length. Half the gap, not the gap: a wedge's clearance is angular (the gap grows with
  // the radius, so it is narrower at the intrados than --gap), and the prestress bends each
  // relaxed face, by about half a link length times the prestress (doc/builders.md, Wedges)
  {
    std::vector<double> line_gap(mol + 1, 0.0);
    {
      int m = 0;
      for (const Line &L : lines)
        for (int c = 0; c < L.copies; ++c) line_gap[++m] = L.gap;
    }
    auto closest_allowed = [&](int mi, int mj) {
      return std::min(0.02 * dmin, std::max(0.5 * std::min(line_gap[mi], line_gap[mj]), 1e-3 * dmin));
    };
    Grid g{0.02 * dmin, {}};
    g.pairs(all.x, [&](int i, int j) {
      if (all.molecule[i] == all.molecule[j]) return;
      const double r = (all.x[i] - all.x[j]).norm(), allowed = closest_allowed(all.molecule[i], all.molecule[j]);
      if (r >= allowed) return;
      const Placement &A = sc.placed[all.molecule[i] - 1], &B = sc.placed[all.molecule[j] - 1];
      std::ostringstream s;
      s << name << ":" << B.line << ": " << this_atom(B) << " overlaps " << other_atom(A, B)
        << ": masses " << r << " m apart (less than " << allowed << " m: 2 % of the link length "
        << dmin << " m, or half the --gap asked); leave a gap between the atoms (cement-build's walls "
        << "leave 0.1 link length)" << unit_hint(dmin);
      throw BuildError(s.str());
    });
  }
  // the clearance as built: for each mass, the nearest mass of another atom within half a link
  // length (its facing mass across a joint); the closest and the widest of those. A bumper
  // threshold at or below the closest starts no pair compressed (cb_clearance_min, .coeffs)
  double clear_min = 1e300, clear_max = 0.0;
  {
    std::vector<double> nearest(all.nmasses(), 1e300);
    Grid g{0.5 * dmin, {}};
    g.pairs(all.x, [&](int i, int j) {
      if (all.molecule[i] == all.molecule[j]) return;
      const double r = (all.x[i] - all.x[j]).norm();
      nearest[i] = std::min(nearest[i], r);
      nearest[j] = std::min(nearest[j], r);
    });
    for (double r : nearest)
      if (r < 1e300) clear_min = std::min(clear_min, r), clear_max = std::max(clear_max, r);
  }
  if (clear_max > 0.0) {
    all.vars.push_back({"cb_clearance_min", clear_min});
    all.vars.push_back({"cb_clearance_max", clear_max});
  }
  // atoms inside each other: a mass with two masses of another atom within 0.9 link length is
  // between them (across a joint a mass has one, its facing mass; the next are a link length
  // away). A few such masses are nesting (the Lego's studs in the cells above, a wedge's
  // intrados); a quarter of an atom's masses or more is an atom placed partly inside another
  {
    std::map<std::pair<int, int>, std::map<int, int>> near;    // (atom, other) -> mass -> count
    Grid g{0.9 * dmin, {}};
    g.pairs(all.x, [&](int i, int j) {
      const int mi = all.molecule[i], mj = all.molecule[j];
      if (mi == mj) return;
      ++near[{mi, mj}][i];
      ++near[{mj, mi}][j];
    });
    for (const auto &kv : near) {
      int inside = 0;
      for (const auto &mc : kv.second) inside += mc.second >= 2;
      const int natom = static_cast<int>(std::count(all.molecule.begin(), all.molecule.end(), kv.first.first));
      if (4 * inside < natom) continue;
      const Placement &B = sc.placed[kv.first.first - 1], &A = sc.placed[kv.first.second - 1];
      std::ostringstream s;
      s << name << ":" << B.line << ": " << this_atom(B) << " is partly inside " << other_atom(A, B)
        << ": " << inside << " of its " << natom << " masses lie between masses of the other (two of them within "
        << 0.9 * dmin << " m, 0.9 link length); place the atoms side by side, a gap apart (repeat N x|y|z "
        << "does it), or check the positions for a unit slip" << unit_hint(dmin);
      throw BuildError(s.str());
    }
  }
  // the cement: every pair of masses of different atoms closer than cement_rmax
  std::map<std::pair<int, int>, int> interfaces;
  if (cement_rmax > 0.0) {
    // up to a little more than a link length: the facing masses and, across the gap, their
    // neighbours (sqrt(a^2 + gap^2)): the inclined bonds are what gives a joint its shear
    // stiffness (a joint of parallel bonds only shears freely, a mechanism cement-build check finds)
    if (cement_rmax > 1.1 * dmin)
      throw BuildError(name + ":" + std::to_string(cement_line) + ": cement RMAX " + number_text(cement_rmax) +
                       " m is longer than 1.1 link lengths (" + number_text(1.1 * dmin) +
                       " m): cement would join masses deep inside the neighbouring atoms");
    Grid g{cement_rmax, {}};
    g.pairs(all.x, [&](int i, int j) {
      if (all.molecule[i] == all.molecule[j]) return;
      all.cement.push_back({i, j, 0});
      ++interfaces[{std::min(all.molecule[i], all.molecule[j]), std::max(all.molecule[i], all.molecule[j])}];
    });
  }
  sc.cement_rmax = cement_rmax;
  all.vars.push_back({"cb_cement_rmax", cement_rmax});
  rep << all.kind << ": " << mol << " atoms, " << all.nmasses() << " masses, " << all.nlinks() << " links, ";
  if (cement_rmax > 0.0) {
    std::vector<int> cemented(mol + 1, 0);
    for (const auto &kv : interfaces) cemented[kv.first.first] = cemented[kv.first.second] = 1;
    int fewest = 1 << 30;
    for (const auto &kv : interfaces) fewest = std::min(fewest, kv.second);
    double rmin = 1e300, rmax = 0.0;
    for (const Link &c : all.cement) {
      const double r = (all.x[c.i] - all.x[c.j]).norm();
      rmin = std::min(rmin, r);
      rmax = std::max(rmax, r);
    }
    rep << all.cement.size() << " cement bonds (masses of different atoms closer than " << cement_rmax
        << " m) on " << interfaces.size() << " interfaces";
    if (!all.cement.empty())
      rep << " (" << fewest << " bonds on the weakest), lengths " << rmin << " to " << rmax << " m";
    rep << "\n";
    for (int m = 1; m <= mol; ++m)
      if (!cemented[m] && mol > 1)
        rep << "warning: the " << sc.placed[m - 1].kind << " of " << name << ":" << sc.placed[m - 1].line
            << " (molecule " << m << ") has no cement bond: it stands free\n";
  } else
    rep << "no cement bond written (no 'cement' line or --cement: make them with create_bonds many)\n";
  if (clear_max > 0.0)
    rep << "clearance: facing masses of different atoms " << clear_min << " to " << clear_max
        << " m apart (a bumper threshold above " << clear_min << " m starts pairs compressed)\n";
  sc.report = rep.str();
  return sc;
}

int run_scene(const std::vector<std::string> &args, std::ostream &out, std::ostream &err)
{
  return report_errors(err, [&]() -> int {
    std::string file, output, coeffs;
    double cement = -1.0;
    WriteOptions w;
    bool quiet = false;
    std::set<std::string> given;
    for (size_t i = 0; i < args.size(); ++i) {
      const std::string a = args[i];
      auto value = [&]() -> std::string { return option_value(args, i); };
      const std::string opt = a == "-o" ? "--output" : a;
      mark_given(given, opt, a);
      if (a == "-h" || a == "--help") {
        out << "usage: cement-build scene FILE -o DATA [--coeffs FILE] [--cement RMAX] [--hybrid]\n"
               "       [--extra-bonds N] [--extra-specials N] [--margin M] [--quiet]\n\n"
            << scene_format();
        return 0;
      } else if (opt == "--output") output = value();
      else if (opt == "--coeffs") coeffs = value();
      else if (opt == "--cement") cement = number_in(a, value(), 0.0, 1e6, true, false, "m");
      else if (opt == "--hybrid") w.hybrid = true;
      else if (opt == "--quiet") quiet = true;
      else if (opt == "--extra-bonds") w.extra_bonds = integer_in(a, value(), 0, 1000);
      else if (opt == "--extra-specials") w.extra_specials = integer_in(a, value(), 0, 1000);
      else if (opt == "--margin") w.margin = number_in(a, value(), 0.0, 1e6, true, false, "m");
      else if (a.size() > 1 && a[0] == '-') throw BuildError("unknown option '" + a + "' for scene (see scene --help)");
      else if (file.empty()) file = a;
      else throw BuildError("unexpected argument '" + a + "' (one scene file only)");
    }
    if (file.empty()) throw BuildError("scene needs a scene file (see cement-build scene --help)");
    if (output.empty()) throw BuildError("no output file: give -o FILE");
    if (coeffs.empty()) coeffs = output + ".coeffs";
    check_outputs({{"-o", output}, {"--coeffs", coeffs}});
    std::ifstream in(file);
    if (!in) throw BuildError("cannot read the scene file '" + file + "'");
    std::stringstream text;
    text << in.rdbuf();
    const Scene sc = build_scene(text.str(), file, cement);
    w.command = "cement-build scene";
    for (const auto &a : args) w.command += " " + a;
    w.gap = 0.0;
    write_files_atomically({{"-o", output, data_file_text(sc.all, w)},
                            {"--coeffs", coeffs, coeff_file_text(sc.all, w)}});
    if (!quiet)
      out << sc.report << "wrote " << output << " (data) and " << coeffs << "; cement bond type "
          << cement_bond_type(sc.all) << "\n";
    return 0;
  });
}

}    // namespace CementBuild

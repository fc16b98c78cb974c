/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement builders: the paper's atoms (Luciani & Godard 1997, section 4).
   Our reading of each construction is in SPEC section 2 and doc/builders.md.
------------------------------------------------------------------------- */

#include "geometry.h"

#include "size.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <unordered_set>
#include <sstream>

namespace CementBuild {

namespace {

// Collects masses and links; merges masses that fall on the same place (within tol) and drops
// duplicated links, so blocks can be glued by "merging the masses that coincide". Both lookups are
// hashed (masses by their tol-sized cell, links by their pair), so a block of 30 x 30 x 30 cells is
// built in a fraction of a second.
class NetworkBuilder {
 public:
  explicit NetworkBuilder(double tol) : tol_(tol) {}

  int add_type(const std::string &name, bool prestressed)
  {
    LinkType t;
    t.name = name;
    t.prestressed = prestressed;
    types_.push_back(t);
    return static_cast<int>(types_.size()) - 1;
  }

  // index of the mass at x (an existing one if it coincides)
  int mass(const Vec3 &x)
  {
    const long long c[3] = {cell(x[0]), cell(x[1]), cell(x[2])};
    for (long long i = c[0] - 1; i <= c[0] + 1; ++i)
      for (long long j = c[1] - 1; j <= c[1] + 1; ++j)
        for (long long k = c[2] - 1; k <= c[2] + 1; ++k) {
          const auto found = cells_.find(key(i, j, k));
          if (found == cells_.end()) continue;
          for (int m : found->second)
            if ((x_[m] - x).norm() < tol_) return m;
        }
    x_.push_back(x);
    const int m = static_cast<int>(x_.size()) - 1;
    cells_[key(c[0], c[1], c[2])].push_back(m);
    return m;
  }

  // link i-j of the given type; a link that already exists (either order) is kept once
  void link(int i, int j, int type)
  {
    if (i == j) throw BuildError("internal: a link joins a mass to itself");
    const int lo = std::min(i, j), hi = std::max(i, j);
    const unsigned long long k = (static_cast<unsigned long long>(lo) << 32) | static_cast<unsigned>(hi);
    if (!seen_.insert(k).second) return;
    links_.push_back({lo, hi, type});
  }

  Atom finish(const std::string &kind, double mass, double spacing) const
  {
    Atom a;
    a.kind = kind;
    a.x = x_;
    a.molecule.assign(x_.size(), 1);
    a.links = links_;
    a.types = types_;
    a.mass = mass;
    a.spacing = spacing;
    return a;
  }

 private:
  long long cell(double v) const { return static_cast<long long>(std::floor(v / tol_)); }
  static unsigned long long key(long long i, long long j, long long k)
  {
    // a hash, not an index: equal cells give equal keys; unequal cells may share one (the
    // distance test above decides)
    return static_cast<unsigned long long>(i) * 73856093ULL ^
        static_cast<unsigned long long>(j) * 19349663ULL ^ static_cast<unsigned long long>(k) * 83492791ULL;
  }

  double tol_;
  std::vector<Vec3> x_;
  std::vector<Link> links_;
  std::vector<LinkType> types_;
  std::unordered_map<unsigned long long, std::vector<int>> cells_;
  std::unordered_set<unsigned long long> seen_;
};

// a box of nx*ny*nz cubic cells of edge a, min corner at the origin: 12 edges per cell (shared)
// and 4 body diagonals per cell (prestressed)
void add_cell_grid(NetworkBuilder &b, int nx, int ny, int nz, double a, int edge, int diag,
                   std::vector<int> &node)
{
  node.assign((nx + 1) * (ny + 1) * (nz + 1), -1);
  auto id = [&](int i, int j, int k) { return (k * (ny + 1) + j) * (nx + 1) + i; };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) node[id(i, j, k)] = b.mass(Vec3(i * a, j * a, k * a));
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        if (i < nx) b.link(node[id(i, j, k)], node[id(i + 1, j, k)], edge);
        if (j < ny) b.link(node[id(i, j, k)], node[id(i, j + 1, k)], edge);
        if (k < nz) b.link(node[id(i, j, k)], node[id(i, j, k + 1)], edge);
      }
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        b.link(node[id(i, j, k)], node[id(i + 1, j + 1, k + 1)], diag);
        b.link(node[id(i + 1, j, k)], node[id(i, j + 1, k + 1)], diag);
        b.link(node[id(i, j + 1, k)], node[id(i + 1, j, k + 1)], diag);
        b.link(node[id(i + 1, j + 1, k)], node[id(i, j, k + 1)], diag);
      }
}

Atom cell_block(const std::string &kind, const AtomParams &p, int nx, int ny, int nz, bool studs)
{
  const double a = p.spacing;
  NetworkBuilder b(1e-6 * a);
  const int edge = b.add_type("edge", false);
  const int diag = b.add_type("body diagonal", true);
  std::vector<int> node;
  add_cell_grid(b, nx, ny, nz, a, edge, diag, node);
  if (studs) {
    // one square pyramid of edge a on each top cell: apex at height a / sqrt(2), 4 links of
    // length a (the same length as the edges, so the same bond type)
    auto id = [&](int i, int j, int k) { return (k * (ny + 1) + j) * (nx + 1) + i; };
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int apex = b.mass(Vec3((i + 0.5) * a, (j + 0.5) * a, nz * a + a / std::sqrt(2.0)));
        b.link(apex, node[id(i, j, nz)], edge);
        b.link(apex, node[id(i + 1, j, nz)], edge);
        b.link(apex, node[id(i, j + 1, nz)], edge);
        b.link(apex, node[id(i + 1, j + 1, nz)], edge);
      }
  }
  Atom atom = b.finish(kind, p.mass, a);
  set_link_coefficients(atom, p);
  return atom;
}

// The hcp prism of nearest-neighbour distance a, height c = a sqrt(8/3), centred on
// (cx, cy) with its bottom layer at z0. Hexagon corners at 30 + 60 m degrees, so that prisms
// placed sqrt(3) a apart along x share a vertical side face. Layers: A (z0: 6 corners + centre),
// B (z0 + c/2: 3 masses over alternate triangles), A (z0 + c). If nest, 3 more masses in the
// B sites above the top face (z0 + 3c/2), each linked to its 3 neighbours of the top layer.
struct HexTypes {
  int nn, vertical, diagonal;
};

void add_hcp_prism(NetworkBuilder &b, double a, double cx, double cy, double z0, bool nest,
                   const HexTypes &t)
{
  const double c = hcp_height(a);
  const double pi = std::acos(-1.0);
  auto corner = [&](int m, double z) {
    const double th = pi / 6.0 + m * pi / 3.0;
    return Vec3(cx + a * std::cos(th), cy + a * std::sin(th), z);
  };
  auto bsite = [&](int j, double z) {    // centroid of triangle (centre, corner 2j, corner 2j+1)
    const double th = pi / 3.0 + j * 2.0 * pi / 3.0;
    return Vec3(cx + a / std::sqrt(3.0) * std::cos(th), cy + a / std::sqrt(3.0) * std::sin(th), z);
  };
  int lo[6], hi[6], mid[3], top_b[3];
  const int clo = b.mass(Vec3(cx, cy, z0));
  const int chi = b.mass(Vec3(cx, cy, z0 + c));
  for (int m = 0; m < 6; ++m) {
    lo[m] = b.mass(corner(m, z0));
    hi[m] = b.mass(corner(m, z0 + c));
  }
  for (int j = 0; j < 3; ++j) mid[j] = b.mass(bsite(j, z0 + 0.5 * c));
  // nearest neighbours (length a): 45
  for (int m = 0; m < 6; ++m) {
    b.link(lo[m], lo[(m + 1) % 6], t.nn);    // hexagon sides
    b.link(hi[m], hi[(m + 1) % 6], t.nn);
    b.link(lo[m], clo, t.nn);                // spokes
    b.link(hi[m], chi, t.nn);
  }
  for (int j = 0; j < 3; ++j) {
    for (int layer = 0; layer < 2; ++layer) {
      const int *ring = layer ? hi : lo;
      const int centre = layer ? chi : clo;
      b.link(mid[j], centre, t.nn);
      b.link(mid[j], ring[2 * j], t.nn);
      b.link(mid[j], ring[2 * j + 1], t.nn);
    }
    b.link(mid[j], mid[(j + 1) % 3], t.nn);
  }
  // vertical edges of the prism and its axis (length c): 7
  for (int m = 0; m < 6; ++m) b.link(lo[m], hi[m], t.vertical);
  b.link(clo, chi, t.vertical);
  // prestressed body diagonals (struts) through the centre, bottom corner m to top corner m+3: 6
  for (int m = 0; m < 6; ++m) b.link(lo[m], hi[(m + 3) % 6], t.diagonal);
  if (nest) {
    for (int j = 0; j < 3; ++j) {
      top_b[j] = b.mass(bsite(j, z0 + 1.5 * c));
      b.link(top_b[j], chi, t.nn);
      b.link(top_b[j], hi[2 * j], t.nn);
      b.link(top_b[j], hi[2 * j + 1], t.nn);
    }
  }
}

Atom hex_block(const std::string &kind, const AtomParams &p, int nprisms, bool nest)
{
  const double a = p.spacing;
  NetworkBuilder b(1e-6 * a);
  HexTypes t;
  t.nn = b.add_type("nearest neighbour", false);
  t.vertical = b.add_type("vertical edge", false);
  t.diagonal = b.add_type("body diagonal", true);
  for (int n = 0; n < nprisms; ++n) add_hcp_prism(b, a, n * std::sqrt(3.0) * a, 0.0, 0.0, nest, t);
  Atom atom = b.finish(kind, p.mass, a);
  set_link_coefficients(atom, p);
  return atom;
}

}    // namespace

double hcp_height(double a)
{
  return a * std::sqrt(8.0 / 3.0);
}

double default_prestress(const std::string &name)
{
  return (name == "slat" || name == "helix") ? 0.0 : 0.02;
}

const std::vector<std::string> &atom_names()
{
  static const std::vector<std::string> names = {
      "cube", "parallelepiped", "lego", "hexagonal-compact", "hexagonal-stackable",
      "triple-hexagonal", "slat", "helix", "wedge"};
  return names;
}

void check_params(const AtomParams &p)
{
  auto positive = [](double v, const char *what) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      std::ostringstream s;
      s << what << " must be a positive number, got " << v;
      throw BuildError(s.str());
    }
  };
  positive(p.spacing, "--spacing");
  positive(p.mass, "--mass");
  positive(p.k, "--k");
  if (!(p.gamma >= 0.0) || !std::isfinite(p.gamma))
    throw BuildError("--gamma must be >= 0, got " + std::to_string(p.gamma));
  if (!(p.prestress >= 0.0 && p.prestress < 0.5))
    throw BuildError("--prestress must be in [0, 0.5) (fraction by which the prestressed links "
                     "are longer than built), got " + std::to_string(p.prestress));
  if (p.nx < 1 || p.ny < 1 || p.nz < 1)
    throw BuildError("--cells needs three integers >= 1, got " + std::to_string(p.nx) + " " +
                     std::to_string(p.ny) + " " + std::to_string(p.nz));
  // above 450 masses the helix's softest bending mode is inside the zero band of the rigidity
  // check (1e-8 of its stiffest: 1.5e-8 at 450, 1.0e-8 at 500): it would be refused as not rigid
  if (p.helix_masses < 5 || p.helix_masses > 450)
    throw BuildError("--masses (helix) " + std::to_string(p.helix_masses) +
                     " is out of range (allowed range 5 to 450)");
}

void set_link_coefficients(Atom &a, const AtomParams &p)
{
  std::vector<int> seen(a.types.size(), 0);
  for (const Link &l : a.links) {
    const double r = (a.x[l.i] - a.x[l.j]).norm();
    LinkType &t = a.types[l.type];
    if (!seen[l.type]) {
      t.built = r;
      seen[l.type] = 1;
    } else if (std::abs(r - t.built) > 1e-9 * a.spacing) {
      std::ostringstream s;
      s << "internal: links of type '" << t.name << "' have different built lengths (" << t.built
        << " and " << r << ")";
      throw BuildError(s.str());
    }
  }
  for (size_t n = 0; n < a.types.size(); ++n) {
    if (!seen[n]) throw BuildError("internal: link type '" + a.types[n].name + "' is unused");
    LinkType &t = a.types[n];
    t.k = p.k;
    t.gamma = p.gamma;
    t.r0 = t.prestressed ? (1.0 + p.prestress) * t.built : t.built;
  }
}

Atom make_cube(const AtomParams &p)
{
  Atom a = cell_block("cube", p, 1, 1, 1, false);
  a.paper_masses = 8;
  a.paper_links = 16;
  return a;
}

Atom make_parallelepiped(const AtomParams &p)
{
  Atom a = cell_block("parallelepiped", p, p.nx, p.ny, p.nz, false);
  if (p.nx == 4 && p.ny == 2 && p.nz == 2) {
    a.paper_masses = 45;
    a.paper_links = 160;
  }
  return a;
}

Atom make_lego(const AtomParams &p)
{
  Atom a = cell_block("lego", p, p.nx, p.ny, p.nz, true);
  if (p.nx == 4 && p.ny == 2 && p.nz == 2) {
    a.paper_masses = 53;
    a.paper_links = 192;
  }
  return a;
}

Atom make_hexagonal_compact(const AtomParams &p)
{
  Atom a = hex_block("hexagonal-compact", p, 1, false);
  a.paper_masses = 17;
  a.paper_links = 61;
  return a;
}

Atom make_hexagonal_stackable(const AtomParams &p)
{
  Atom a = hex_block("hexagonal-stackable", p, 1, true);
  a.paper_masses = 20;
  a.paper_links = 70;
  return a;
}

Atom make_triple_hexagonal(const AtomParams &p)
{
  Atom a = hex_block("triple-hexagonal", p, 3, true);
  a.paper_masses = 52;
  a.paper_links = 191;
  return a;
}

Atom make_slat(const AtomParams &p)
{
  // flat 2 x 6 grid of side a in the x-y plane: 16 sides, 10 diagonals sqrt2, 8 sqrt5, 4 sqrt17
  const double a = p.spacing;
  NetworkBuilder b(1e-6 * a);
  const int side = b.add_type("side", false);
  const int d2 = b.add_type("diagonal sqrt2 (X1)", false);
  const int d5 = b.add_type("diagonal sqrt5 (X2)", false);
  const int d17 = b.add_type("diagonal sqrt17 (X4)", false);
  int n[2][6];
  for (int r = 0; r < 2; ++r)
    for (int i = 0; i < 6; ++i) n[r][i] = b.mass(Vec3(i * a, r * a, 0.0));
  for (int i = 0; i < 6; ++i) {
    b.link(n[0][i], n[1][i], side);
    if (i < 5) {
      b.link(n[0][i], n[0][i + 1], side);
      b.link(n[1][i], n[1][i + 1], side);
      b.link(n[0][i], n[1][i + 1], d2);
      b.link(n[1][i], n[0][i + 1], d2);
    }
    if (i < 4) {
      b.link(n[0][i], n[1][i + 2], d5);
      b.link(n[1][i], n[0][i + 2], d5);
    }
    if (i < 2) {
      b.link(n[0][i], n[1][i + 4], d17);
      b.link(n[1][i], n[0][i + 4], d17);
    }
  }
  Atom atom = b.finish("slat", p.mass, a);
  atom.volumetric = false;
  atom.paper_masses = 12;
  atom.paper_links = 38;
  set_link_coefficients(atom, p);
  return atom;
}

Atom make_helix(const AtomParams &p)
{
  // The Boerdijk-Coxeter helix: masses n, n+1, n+2, n+3 form a regular tetrahedron of edge c,
  // which is what the paper's recurrence (n+1 linked to n, n-1, n-2 at length c) builds;
  // i and i+4 are then c 2 sqrt(6)/3 apart, the paper's (prestress) link that removes the
  // ambiguity of the mirror position (the mirror of n+1 across (n, n-1, n-2) is n-3 itself).
  const double c = p.spacing;
  const int N = p.helix_masses;
  const double theta = std::acos(-2.0 / 3.0);
  const double radius = 3.0 * std::sqrt(3.0) / 10.0 * c;
  const double rise = c / std::sqrt(10.0);
  NetworkBuilder b(1e-6 * c);
  const int edge = b.add_type("triangle side", false);
  const int pre = b.add_type("i to i+4 (prestress)", true);
  std::vector<int> m(N);
  for (int n = 0; n < N; ++n)
    m[n] = b.mass(Vec3(radius * std::cos(n * theta), radius * std::sin(n * theta), n * rise));
  for (int n = 1; n < N; ++n)
    for (int back = 1; back <= 3 && n - back >= 0; ++back) b.link(m[n], m[n - back], edge);
  for (int i = 0; i + 4 < N; ++i) b.link(m[i], m[i + 4], pre);
  Atom atom = b.finish("helix", p.mass, c);
  atom.paper_masses = N;
  atom.paper_links = 3 * N - 6 + (N - 4);
  set_link_coefficients(atom, p);
  return atom;
}

Atom make_wedge(const AtomParams &p)
{
  // The parallelepiped's cells bent round the arch centre (the origin): node (i, j, k) at angle
  // phi_i = (i / nx - 1/2) theta_in from +z, radius R_k = R_in + k a_r, depth y = j a (a_r = a, or
  // --thickness / nz). Radial edges have the length a_r, depth edges a; tangential edges are chords 2 R_k sin(dphi / 2), one length
  // (one bond type) per layer k; the 4 body diagonals of a cell layer share one length. R_mid is
  // chosen so that the chord at mid-thickness is a. theta_in is the wedge's --angle less the
  // clearance: two wedges turned by --angle about the y axis are --gap apart at mid-thickness.
  const double a = p.spacing;
  const double pi = std::acos(-1.0);
  const int nx = p.nx, ny = p.ny, nz = p.nz;
  const double theta = p.wedge_angle * pi / 180.0;
  if (!(p.wedge_angle > 0.0 && p.wedge_angle <= 90.0))
    throw BuildError("--angle " + std::to_string(p.wedge_angle) +
                     " is out of range (allowed range 0 to 90 degrees, 0 excluded)");
  double theta_in = theta, r_mid = 0.0;
  for (int it = 0; it < 50; ++it) {
    r_mid = a / (2.0 * std::sin(0.5 * theta_in / nx));
    theta_in = theta - 2.0 * std::asin(std::min(1.0, p.wedge_gap / (2.0 * r_mid)));
  }
  if (!(theta_in > 0.0))
    throw BuildError("--gap is too large for a wedge of --angle " + std::to_string(p.wedge_angle) +
                     " degrees: nothing of the wedge is left");
  // the radial cells: --thickness / NZ each, or the link length a
  const double ar = p.wedge_thickness > 0.0 ? p.wedge_thickness / nz : a;
  const double r_in = r_mid - 0.5 * nz * ar;
  if (!(r_in > 0.0))
    throw BuildError("a wedge of --angle " + std::to_string(p.wedge_angle) + " degrees and " +
                     std::to_string(nz) + " radial cells would reach past its arch centre: "
                     "give a smaller --angle or fewer cells NZ");
  NetworkBuilder b(1e-6 * a);
  // radial edges of the length a share the depth edges' type; of another length (--thickness)
  // they have their own
  const bool own_radial = std::abs(ar - a) > 1e-9 * a;
  const int edge = b.add_type(own_radial ? "edge (depth)" : "edge (radial, depth)", false);
  const int radial = own_radial ? b.add_type("edge (radial)", false) : edge;
  std::vector<int> chord(nz + 1), diag(nz);
  for (int k = 0; k <= nz; ++k) chord[k] = b.add_type("tangential edge, layer " + std::to_string(k), false);
  for (int k = 0; k < nz; ++k) diag[k] = b.add_type("body diagonal, layer " + std::to_string(k), true);
  std::vector<int> node((nx + 1) * (ny + 1) * (nz + 1));
  auto id = [&](int i, int j, int k) { return (k * (ny + 1) + j) * (nx + 1) + i; };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        const double phi = (static_cast<double>(i) / nx - 0.5) * theta_in, r = r_in + k * ar;
        node[id(i, j, k)] = b.mass(Vec3(r * std::sin(phi), j * a, r * std::cos(phi)));
      }
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        if (i < nx) b.link(node[id(i, j, k)], node[id(i + 1, j, k)], chord[k]);
        if (j < ny) b.link(node[id(i, j, k)], node[id(i, j + 1, k)], edge);
        if (k < nz) b.link(node[id(i, j, k)], node[id(i, j, k + 1)], radial);
      }
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        b.link(node[id(i, j, k)], node[id(i + 1, j + 1, k + 1)], diag[k]);
        b.link(node[id(i + 1, j, k)], node[id(i, j + 1, k + 1)], diag[k]);
        b.link(node[id(i, j + 1, k)], node[id(i + 1, j, k + 1)], diag[k]);
        b.link(node[id(i + 1, j + 1, k)], node[id(i, j, k + 1)], diag[k]);
      }
  // its link length for the scene's closeness rules: the shorter of a and a_r (radial cells
  // thinner than a would otherwise look like masses of one atom between those of the next)
  Atom atom = b.finish("wedge", p.mass, std::min(a, ar));
  set_link_coefficients(atom, p);
  atom.vars = {{"cb_wedge_angle", p.wedge_angle},
               {"cb_wedge_r_in", r_in},
               {"cb_wedge_r_out", r_in + nz * ar}};
  return atom;
}

void centre_wedge(Atom &relaxed, const Atom &built)
{
  // the relaxed wedge is (to the prestress's first order) the built one grown about its centroid
  // c by a factor s: moving it by (s - 1) c makes that growth about the arch centre (the origin),
  // which keeps the angles of its faces, so that wedges turned by --angle about y stay --gap apart
  Vec3 c = Vec3::Zero(), c0 = Vec3::Zero();
  for (const Vec3 &p : relaxed.x) c += p;
  for (const Vec3 &p : built.x) c0 += p;
  c /= relaxed.nmasses();
  c0 /= built.nmasses();
  double r2 = 0.0, b2 = 0.0;
  for (const Vec3 &p : relaxed.x) r2 += (p - c).squaredNorm();
  for (const Vec3 &p : built.x) b2 += (p - c0).squaredNorm();
  const double s = std::sqrt(r2 / b2);
  const Vec3 shift = s * c0 - c;    // the centroid goes where a growth about the origin puts it
  for (Vec3 &p : relaxed.x) p += shift;
  for (auto &v : relaxed.vars)
    if (v.first != "cb_wedge_angle") v.second *= s;
}

Atom make_atom(const std::string &name, const AtomParams &p)
{
  check_params(p);
  // the builder's own size limits (not the machine's: the command line checks that)
  check_size(estimate_size(name, p, 1.0), std::numeric_limits<double>::infinity(), name);
  if (name == "cube") return make_cube(p);
  if (name == "parallelepiped") return make_parallelepiped(p);
  if (name == "lego") return make_lego(p);
  if (name == "hexagonal-compact") return make_hexagonal_compact(p);
  if (name == "hexagonal-stackable") return make_hexagonal_stackable(p);
  if (name == "triple-hexagonal") return make_triple_hexagonal(p);
  if (name == "slat") return make_slat(p);
  if (name == "helix") return make_helix(p);
  if (name == "wedge") return make_wedge(p);
  std::string known;
  for (const auto &n : atom_names()) known += (known.empty() ? "" : ", ") + n;
  throw BuildError("unknown atom '" + name + "' (known: " + known + ")");
}

}    // namespace CementBuild

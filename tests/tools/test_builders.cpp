/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement: the atom builders without LAMMPS. Counts against the
   paper (SPEC section 2), rigidity from each atom's stiffness matrix,
   the prestressed equilibrium, assemblies, the writers and bad input.
------------------------------------------------------------------------- */

#include "assembly.h"
#include "atom_check.h"
#include "cli.h"
#include "geometry.h"
#include "network.h"
#include "writer.h"

#include "viscoelastic_link.h"

#include "gtest/gtest.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

using namespace CementBuild;

namespace {

Atom relaxed(const std::string &name, AtomParams p = AtomParams())
{
  p.prestress = default_prestress(name);
  Atom a = make_atom(name, p);
  relax(a);
  move_to_origin(a);
  return a;
}

std::map<int, int> links_per_type(const Atom &a)
{
  std::map<int, int> n;
  for (const Link &l : a.links) ++n[l.type];
  return n;
}

bool exists(const std::string &path)
{
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

std::string slurp(const std::string &path)
{
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// a fresh empty folder for file tests
std::string scratch_dir()
{
  char tmpl[] = "/tmp/cement_build_test_XXXXXX";
  const char *d = mkdtemp(tmpl);
  return d ? std::string(d) : std::string("/tmp");
}

int cli(const std::vector<std::string> &args, std::string &err)
{
  std::ostringstream o, e;
  const int rc = run_cli(args, o, e);
  err = e.str();
  return rc;
}

}    // namespace

// ---- counts (SPEC section 2) -----------------------------------------------------------------

TEST(BuilderCounts, PaperTable)
{
  struct Row {
    const char *name;
    int masses, links, lengths;
  };
  // the paper's counts, or ours where doc/builders.md explains the difference (hexagonal rows)
  const Row rows[] = {{"cube", 8, 16, 2},
                      {"parallelepiped", 45, 160, 2},
                      {"lego", 53, 192, 2},
                      {"hexagonal-compact", 17, 58, 3},      // paper 61
                      {"hexagonal-stackable", 20, 67, 3},    // paper 70 = 61 + 9: we add the same 9
                      {"triple-hexagonal", 52, 193, 3},      // paper 191
                      {"slat", 12, 38, 4},
                      {"helix", 100, 390, 2}};
  for (const Row &r : rows) {
    const Atom a = make_atom(r.name, AtomParams());
    EXPECT_EQ(a.nmasses(), r.masses) << r.name;
    EXPECT_EQ(a.nlinks(), r.links) << r.name;
    // distinct built lengths
    std::set<long> lengths;
    for (const LinkType &t : a.types) lengths.insert(std::lround(t.built / a.spacing * 1e6));
    EXPECT_EQ(static_cast<int>(lengths.size()), r.lengths) << r.name;
  }
  // the stackable prism is the compact one + 3 masses with 3 links each, as in the paper (70 - 61)
  EXPECT_EQ(make_atom("hexagonal-stackable", AtomParams()).nlinks() -
                make_atom("hexagonal-compact", AtomParams()).nlinks(),
            70 - 61);
  // the triple block: 3 stackable blocks, 8 masses merged (paper: "de 60 masses a 52")
  EXPECT_EQ(3 * make_atom("hexagonal-stackable", AtomParams()).nmasses() - 8, 52);
}

TEST(BuilderCounts, LinkClasses)
{
  const AtomParams p;
  const double a = p.spacing;
  {
    const Atom c = make_atom("cube", p);
    auto n = links_per_type(c);
    EXPECT_EQ(n[0], 12);
    EXPECT_EQ(n[1], 4);
    EXPECT_NEAR(c.types[1].built, std::sqrt(3.0) * a, 1e-15);
    EXPECT_TRUE(c.types[1].prestressed);
    EXPECT_NEAR(c.types[1].r0, 1.02 * std::sqrt(3.0) * a, 1e-15);
  }
  {
    const Atom pp = make_atom("parallelepiped", p);
    auto n = links_per_type(pp);
    EXPECT_EQ(n[0], 96);
    EXPECT_EQ(n[1], 64);
  }
  {
    AtomParams q = p;
    q.prestress = 0.0;
    const Atom s = make_atom("slat", q);
    auto n = links_per_type(s);
    EXPECT_EQ(n[0], 16);
    EXPECT_EQ(n[1], 10);
    EXPECT_EQ(n[2], 8);
    EXPECT_EQ(n[3], 4);
    EXPECT_NEAR(s.types[1].built, std::sqrt(2.0) * a, 1e-15);
    EXPECT_NEAR(s.types[2].built, std::sqrt(5.0) * a, 1e-15);
    EXPECT_NEAR(s.types[3].built, std::sqrt(17.0) * a, 1e-15);
  }
  for (int N : {5, 7, 100, 250}) {
    AtomParams q = p;
    q.helix_masses = N;
    const Atom h = make_atom("helix", q);
    EXPECT_EQ(h.nmasses(), N);
    auto n = links_per_type(h);
    EXPECT_EQ(n[0], 3 * N - 6);
    EXPECT_EQ(n[1], N - 4);
    // the paper's i to i+4 length c 2 sqrt(6) / 3
    EXPECT_NEAR(h.types[1].built, a * 2.0 * std::sqrt(6.0) / 3.0, 1e-12 * a);
  }
}

// ---- rigidity: exactly 6 zero modes of the stiffness matrix --------------------------------------

TEST(BuilderRigidity, VolumetricAtomsHaveSixZeroModes)
{
  for (const std::string name : {"cube", "parallelepiped", "lego", "hexagonal-compact",
                                  "hexagonal-stackable", "triple-hexagonal", "helix"}) {
    const Atom a = relaxed(name);
    const ModeReport m = stiffness_modes(stiffness_matrix(a, positions(a)));
    EXPECT_EQ(m.zero, 6) << name;
    EXPECT_EQ(m.negative, 0) << name;
    // the first non-zero mode is well separated from the zero band
    EXPECT_GT(m.lambda_min_nonzero, 1e-6 * m.lambda_max) << name;
  }
}

TEST(BuilderRigidity, ZeroModesAreTheRigidMotions)
{
  // translations and rotations cost nothing: K r = 0 for each rigid motion r
  const Atom a = relaxed("lego");
  const Eigen::VectorXd x = positions(a);
  const Eigen::MatrixXd K = stiffness_matrix(a, x);
  for (int d = 0; d < 3; ++d) {
    Eigen::VectorXd t = Eigen::VectorXd::Zero(x.size()), r = t;
    Vec3 axis = Vec3::Zero();
    axis[d] = 1.0;
    for (int i = 0; i < a.nmasses(); ++i) {
      t[3 * i + d] = 1.0;
      r.segment<3>(3 * i) = axis.cross(a.x[i]);
    }
    EXPECT_LT((K * t).norm(), 1e-9 * K.norm() * t.norm());
    EXPECT_LT((K * r).norm(), 1e-9 * K.norm() * r.norm());
  }
}

TEST(BuilderRigidity, PrestressIsWhatMakesCubesRigid)
{
  // without prestress the cube (16 links < 3*8-6) and the parallelepiped have 3 mechanisms
  for (const std::string name : {"cube", "parallelepiped"}) {
    AtomParams p;
    p.prestress = 0.0;
    Atom a = make_atom(name, p);
    const ModeReport m = stiffness_modes(stiffness_matrix(a, positions(a)));
    EXPECT_EQ(m.zero, 9) << name;
  }
  // diagonals as struts (longer) give 6 zero modes, the reverse (shorter, SPEC's first reading)
  // makes the regular cube an unstable equilibrium (negative modes)
  AtomParams p;
  p.prestress = 0.0;
  Atom c = make_atom("cube", p);
  for (LinkType &t : c.types)
    if (t.prestressed) t.r0 = 0.98 * t.built;
  // its symmetric equilibrium: the cube scaled by 1 - 0.02 / 2 (edges pushed, diagonals pulled)
  Atom scaled = c;
  for (Vec3 &x : scaled.x) x *= 0.99;
  Eigen::VectorXd f;
  network_energy(scaled, positions(scaled), &f);
  EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-12);
  const ModeReport m = stiffness_modes(stiffness_matrix(scaled, positions(scaled)));
  EXPECT_EQ(m.zero, 6);
  EXPECT_GT(m.negative, 0);
}

TEST(BuilderRigidity, FlatSlatHasFifteenZeroModes)
{
  // all 38 links lie in the plane: in-plane the slat is rigid (3 zero modes: 2 translations,
  // 1 rotation), but every out-of-plane displacement of the 12 masses costs nothing to first
  // order: 3 + 12 = 15 zero modes (9 more than a rigid body)
  const Atom s = relaxed("slat");
  const ModeReport m = stiffness_modes(stiffness_matrix(s, positions(s)));
  EXPECT_EQ(m.zero, 15);
  EXPECT_EQ(m.negative, 0);
  // and the in-plane part alone is rigid: 2D stiffness (x, y) has exactly 3 zero modes
  const Eigen::MatrixXd K = stiffness_matrix(s, positions(s));
  std::vector<int> keep;
  for (int i = 0; i < s.nmasses(); ++i) {
    keep.push_back(3 * i);
    keep.push_back(3 * i + 1);
  }
  Eigen::MatrixXd K2(keep.size(), keep.size());
  for (size_t r = 0; r < keep.size(); ++r)
    for (size_t c = 0; c < keep.size(); ++c) K2(r, c) = K(keep[r], keep[c]);
  EXPECT_EQ(stiffness_modes(K2).zero, 3);
}

// ---- the prestressed equilibrium ---------------------------------------------------------------

TEST(BuilderRelax, AtRestTheEnergyIsThePrestress)
{
  for (const std::string name : {"cube", "lego", "triple-hexagonal"}) {
    Atom a = relaxed(name);
    const AtomReport r = analyse_atom(a);
    EXPECT_LT(r.max_force, 1e-12 * 500.0 * a.spacing) << name;
    EXPECT_GT(r.energy, 0.0) << name;
    // energy = sum over links of k (r - r0)^2 / 2, recomputed here from the kernel's law
    double e = 0.0;
    for (const Link &l : a.links) {
      const LinkType &t = a.types[l.type];
      e += CementKernel::link_energy({t.k, t.r0, t.gamma}, (a.x[l.i] - a.x[l.j]).norm());
    }
    EXPECT_NEAR(r.energy, e, 1e-12 * e) << name;
    // without prestress there is nothing to store
    AtomParams p;
    p.prestress = 0.0;
    Atom z = make_atom(name == "cube" ? "lego" : name, p);
    relax(z);
    EXPECT_LT(analyse_atom(z).energy, 1e-20) << name;
  }
  // the cube's equilibrium is known: struts push, every edge stretched by the same amount,
  // node balance 3 k (s - 1) a / sqrt3 = k sqrt3 a (1 + p - s) gives s = 1 + p / 2
  const Atom c = relaxed("cube");
  for (const Link &l : c.links) {
    const double r = (c.x[l.i] - c.x[l.j]).norm();
    EXPECT_NEAR(r, 1.01 * c.types[l.type].built, 1e-12);
  }
}

TEST(BuilderRelax, PerturbedAtomReturnsToOneShape)
{
  // from random perturbations of 10% of a link, the relaxation finds the same shape every
  // time (all pairwise distances agree): one regular equilibrium
  for (const std::string name : {"cube", "parallelepiped", "lego", "hexagonal-stackable", "triple-hexagonal"}) {
    const Atom ref = relaxed(name);
    std::mt19937 gen(12345);
    std::uniform_real_distribution<double> u(-0.1 * ref.spacing, 0.1 * ref.spacing);
    for (int trial = 0; trial < 3; ++trial) {
      Atom a = ref;
      for (Vec3 &x : a.x) x += Vec3(u(gen), u(gen), u(gen));
      relax(a, 500);
      double worst = 0.0;
      for (int i = 0; i < a.nmasses(); ++i)
        for (int j = i + 1; j < a.nmasses(); ++j)
          worst = std::max(worst, std::abs((a.x[i] - a.x[j]).norm() - (ref.x[i] - ref.x[j]).norm()));
      EXPECT_LT(worst, 1e-9 * ref.spacing) << name << " trial " << trial;
    }
  }
}

TEST(BuilderTimestep, BoundsFromTheKernel)
{
  const Atom a = relaxed("cube");
  const AtomReport r = analyse_atom(a);
  EXPECT_DOUBLE_EQ(r.dt.link_limit, CementKernel::link_dt_limit(500.0, 0.01, 0.01));
  // the whole atom is stiffer than one link: its limit is smaller
  EXPECT_LT(r.dt.network_limit, r.dt.link_limit);
  EXPECT_DOUBLE_EQ(r.dt.suggested, 0.1 * r.dt.network_limit);
  // and scales as sqrt(m / k)
  AtomParams p;
  p.mass = 0.04;
  p.k = 1000.0;
  Atom b = make_atom("cube", p);
  relax(b);
  EXPECT_NEAR(analyse_atom(b).dt.network_limit / r.dt.network_limit, std::sqrt(2.0), 1e-9);
}

// ---- assemblies ---------------------------------------------------------------------------------

TEST(BuilderAssembly, WallOfLego)
{
  const Atom lego = relaxed("lego");
  WallParams w;
  w.rows = 4;
  w.columns = 6;
  w.gap = 0.002;
  const Atom wall = make_wall(lego, w);
  EXPECT_EQ(wall.nmasses(), 24 * 53);    // the paper's 24 Lego atoms (1275 masses with the scene)
  EXPECT_EQ(wall.nlinks(), 24 * 192);
  std::set<int> mols(wall.molecule.begin(), wall.molecule.end());
  EXPECT_EQ(mols.size(), 24u);
  EXPECT_EQ(*mols.begin(), 1);
  // no link crosses from one atom to another, and every link keeps its rest state
  for (const Link &l : wall.links) EXPECT_EQ(wall.molecule[l.i], wall.molecule[l.j]);
  EXPECT_NEAR(network_energy(wall, positions(wall)), 24 * analyse_atom(lego).energy, 1e-9);
  // the closest masses of two different atoms are the gap apart (faces opposite each other)
  double closest = 1e300;
  for (int i = 0; i < wall.nmasses(); ++i)
    for (int j = i + 1; j < wall.nmasses(); ++j)
      if (wall.molecule[i] != wall.molecule[j]) closest = std::min(closest, (wall.x[i] - wall.x[j]).norm());
  EXPECT_NEAR(closest, w.gap, 1e-12);
  // bottom row first: molecules 1..6 are the lowest
  double zlow = 1e300, zhigh = -1e300;
  for (int i = 0; i < wall.nmasses(); ++i) {
    if (wall.molecule[i] <= 6) zhigh = std::max(zhigh, wall.x[i][2]);
    else zlow = std::min(zlow, wall.x[i][2]);
  }
  EXPECT_LT(zhigh, zlow + lego.spacing);    // only the studs reach into the row above
}

TEST(BuilderAssembly, ColumnOfTripleHexagonalNests)
{
  const Atom t = relaxed("triple-hexagonal");
  WallParams w;
  w.rows = 5;
  w.columns = 1;
  w.gap = 0.0;
  const Atom col = make_wall(t, w);
  EXPECT_EQ(col.nmasses(), 5 * 52);
  // with no gap the nesting masses of each block sit at hcp sites of the block above: the
  // closest masses of two blocks are (about) one nearest-neighbour distance apart, never closer
  double closest = 1e300;
  for (int i = 0; i < col.nmasses(); ++i)
    for (int j = i + 1; j < col.nmasses(); ++j)
      if (col.molecule[i] != col.molecule[j]) closest = std::min(closest, (col.x[i] - col.x[j]).norm());
  EXPECT_NEAR(closest, t.spacing, 0.05 * t.spacing);
  // the hexagonal wall of the paper: 30 triple hexagonal atoms, 1560 masses (+3 in the scene)
  WallParams h;
  h.rows = 5;
  h.columns = 6;
  EXPECT_EQ(make_wall(t, h).nmasses(), 1560);
}

TEST(BuilderAssembly, BadWalls)
{
  const Atom lego = relaxed("lego");
  WallParams w;
  w.rows = 0;
  EXPECT_THROW(make_wall(lego, w), BuildError);
  w.rows = 2;
  w.columns = -1;
  EXPECT_THROW(make_wall(lego, w), BuildError);
  w.columns = 2;
  w.gap = -0.001;
  EXPECT_THROW(make_wall(lego, w), BuildError);
  w.gap = 1.0;    // 50 link lengths: atoms too far apart to be cemented
  EXPECT_THROW(make_wall(lego, w), BuildError);
  w.gap = 0.002;
  w.stagger = true;
  EXPECT_NO_THROW(make_wall(lego, w));
  EXPECT_THROW(make_wall(relaxed("triple-hexagonal"), w), BuildError);
}

// ---- files --------------------------------------------------------------------------------------

TEST(BuilderFiles, DataFileHeaderAndSections)
{
  const Atom a = relaxed("cube");
  WriteOptions w;
  const std::string text = data_file_text(a, w);
  EXPECT_NE(text.find("8 atoms\n"), std::string::npos);
  EXPECT_NE(text.find("16 bonds\n"), std::string::npos);
  EXPECT_NE(text.find("3 bond types\n"), std::string::npos);    // 2 link types + 1 cement
  EXPECT_NE(text.find("6 extra bond per atom\n"), std::string::npos);
  EXPECT_NE(text.find("6 extra special per atom\n"), std::string::npos);
  EXPECT_EQ(text.find("\nBond Coeffs"), std::string::npos);
  w.cement_types = 0;
  const std::string plain = data_file_text(a, w);
  EXPECT_NE(plain.find("2 bond types\n"), std::string::npos);
  EXPECT_NE(plain.find("Bond Coeffs # viscoelastic"), std::string::npos);
  w.hybrid = true;
  EXPECT_NE(coeff_file_text(a, w).find("bond_coeff 1 viscoelastic 500 0.02 0"), std::string::npos);
  const std::string mol = molecule_file_text(a, WriteOptions());
  for (const char *section : {"Coords", "Types", "Molecules", "Bonds", "Special Bond Counts", "Special Bonds"})
    EXPECT_NE(mol.find(std::string("\n") + section + "\n"), std::string::npos) << section;
}

TEST(BuilderFiles, CommandLineWritesBothFiles)
{
  const std::string dir = scratch_dir();
  std::string err;
  ASSERT_EQ(cli({"lego", "-o", dir + "/lego.data", "--quiet"}, err), 0) << err;
  EXPECT_TRUE(exists(dir + "/lego.data"));
  EXPECT_TRUE(exists(dir + "/lego.data.coeffs"));
  EXPECT_NE(slurp(dir + "/lego.data.coeffs").find("variable cb_cement_type equal 3"), std::string::npos);
  ASSERT_EQ(cli({"wall", "--of", "hexa", "--rows", "5", "--columns", "6", "-o", dir + "/w.data",
                 "--quiet"}, err), 0) << err;
  EXPECT_NE(slurp(dir + "/w.data").find("1560 atoms"), std::string::npos);
  ASSERT_EQ(cli({"column", "--blocks", "4", "-o", dir + "/c.mol", "--format", "molecule", "--quiet"}, err), 0);
  EXPECT_NE(slurp(dir + "/c.mol").find("208 atoms"), std::string::npos);
  std::ostringstream o, e;
  EXPECT_EQ(run_cli({"--help"}, o, e), 0);
  for (const auto &n : atom_names()) EXPECT_NE(o.str().find(n), std::string::npos) << n;
}

// each bad input: a clear message, exit status 1, and no file at all
TEST(BuilderFiles, BadInputWritesNothing)
{
  const std::string dir = scratch_dir();
  const std::string out = dir + "/x.data";
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"dodecahedron", "-o", out}, "unknown atom 'dodecahedron'"},
      {{"cube", "-o", out, "--spacing", "0"}, "--spacing 0 is out of range (allowed range 1e-09 to 1e+06 m)"},
      {{"cube", "-o", out, "--spacing", "-0.02"}, "--spacing -0.02 is out of range"},
      {{"cube", "-o", out, "--mass", "0"}, "--mass 0 is out of range (allowed range 1e-30 to 1e+30 kg)"},
      {{"cube", "-o", out, "--k", "-5"}, "--k -5 is out of range"},
      {{"cube", "-o", out, "--gamma", "-1"}, "--gamma -1 is out of range (allowed range 0 to 1e+30 N s/m)"},
      {{"cube", "-o", out, "--spacing", "abc"}, "--spacing needs a number, got 'abc'"},
      {{"cube", "-o", out, "--prestress", "0.7"}, "--prestress 0.7 is out of range (allowed range 0 to 0.5, 0.5 excluded"},
      {{"cube", "-o", out, "--prestress", "0"}, "cube is not rigid: its stiffness matrix has 9 zero modes"},
      {{"parallelepiped", "-o", out, "--cells", "4", "0", "2"}, "--cells NY 0 is out of range (allowed range 1 to 100000)"},
      {{"helix", "-o", out, "--masses", "3"}, "--masses 3 is out of range (allowed range 5 to 450)"},
      {{"wall", "-o", out, "--rows", "0"}, "--rows 0 is out of range (allowed range 1 to 1000000)"},
      {{"wall", "-o", out, "--gap", "-0.001"}, "--gap -0.001 is out of range (allowed range 0 to 0.2"},
      {{"wall", "-o", out, "--gap", "5"}, "up to 10 link lengths"},
      {{"wall", "--of", "hexa", "--stagger", "-o", out}, "--stagger is for Lego"},
      {{"wall", "--of", "pyramid", "-o", out}, "unknown atom 'pyramid'"},
      {{"column", "--blocks", "0", "-o", out}, "--blocks 0 is out of range (allowed range 1 to 1000000)"},
      {{"cube", "-o", out, "--format", "xyz"}, "--format must be 'data' or 'molecule'"},
      {{"cube", "-o", out, "--bogus"}, "unknown option '--bogus'"},
      {{"cube", "-o", out, "--format", "molecule", "--diameter", "0"}, "--diameter 0 is out of range (allowed range 0 to 0.2, 0 excluded"},
      {{"cube", "-o", out, "--diameter", "0.01"}, "--diameter does not apply to --format data"},
      {{"cube", "-o", out, "--cement-types", "-1"}, "--cement-types -1 is out of range (allowed range 0 to 100)"},
      {{"cube"}, "no output file"},
      {{"-o", out}, "nothing to build"},
      {{"cube", "-o", dir + "/no/such/folder/x.data"}, "cannot write '" + dir + "/no/such/folder/x.data' (-o): its folder"},
      {{"cube", "-o", dir + "/"}, "it names a folder"},
      // the data file could be written but its coeffs file cannot: neither is written
      {{"cube", "-o", out, "--coeffs", dir + "/missing/x.coeffs"}, "cannot write '" + dir + "/missing/x.coeffs' (--coeffs): its folder"},
  };
  for (const Case &c : cases) {
    std::string err;
    EXPECT_EQ(cli(c.args, err), 1) << c.args[0];
    EXPECT_NE(err.find("cement-build: error: "), std::string::npos) << err;
    EXPECT_NE(err.find(c.message), std::string::npos) << "expected '" << c.message << "' in: " << err;
    EXPECT_FALSE(exists(out)) << err;
    EXPECT_FALSE(exists(out + ".coeffs")) << err;
  }
  // and no temporary file is left behind
  int left = 0;
  if (FILE *p = popen(("ls -A " + dir).c_str(), "r")) {
    char buf[512];
    while (fgets(buf, sizeof(buf), p)) ++left;
    pclose(p);
  }
  EXPECT_EQ(left, 0);
}

TEST(BuilderFiles, FailedBuildKeepsTheOldFile)
{
  const std::string dir = scratch_dir();
  const std::string out = dir + "/keep.data";
  { std::ofstream(out) << "old contents\n"; }
  std::string err;
  EXPECT_EQ(cli({"cube", "-o", out, "--spacing", "-1"}, err), 1);
  EXPECT_EQ(slurp(out), "old contents\n");
  // a path whose folder is a file
  EXPECT_EQ(cli({"cube", "-o", out + "/x.data"}, err), 1);
  EXPECT_NE(err.find("cannot write"), std::string::npos);
  EXPECT_EQ(slurp(out), "old contents\n");
}

/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement: cement-build scene and check, and the example scenes of
   inputs/own/ (doc/own_scene.md) run in LAMMPS: each stands under gravity
   with no cement bond broken, then, loaded, breaks where a mason expects.
   Where it broke is read from the cement bonds left at the end (the script's
   bonds.txt, dump local) against those of the data file, per interface
   (pair of molecule IDs).
------------------------------------------------------------------------- */

#include "assembly.h"
#include "atom_check.h"
#include "geometry.h"
#include "scene.h"

#include "shell_run.h"

#include "gtest/gtest.h"

#include <cmath>
#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <unistd.h>

using namespace CementBuild;

namespace {

using CementTest::run;
using Interface = std::pair<int, int>;

std::string scratch_dir()
{
  char tmpl[] = "/tmp/cement_own_scene_XXXXXX";
  const char *d = mkdtemp(tmpl);
  return d ? std::string(d) : std::string("/tmp");
}

struct Breaks {
  std::map<Interface, int> total, broken;
  double fraction(int a, int b) const
  {
    const Interface k{std::min(a, b), std::max(a, b)};
    return total.count(k) ? static_cast<double>(broken.count(k) ? broken.at(k) : 0) / total.at(k) : -1.0;
  }
};

// cement bonds of the data file against those left in bonds.txt (dump local: type atom1 atom2)
Breaks where_broken(const std::string &data, const std::string &left, int cement_type)
{
  std::ifstream in(data);
  std::string line, sec;
  std::map<int, int> mol;
  std::vector<std::pair<int, int>> cement;
  while (std::getline(in, line)) {
    std::istringstream w(line.substr(0, line.find('#')));
    std::string first;
    if (!(w >> first)) continue;
    if (first == "Atoms" || first == "Bonds" || first == "Masses") {
      sec = first;
      continue;
    }
    if (!std::isdigit(static_cast<unsigned char>(first[0]))) {
      sec.clear();
      continue;
    }
    std::istringstream v(line);
    int id, a, b, c;
    if (sec == "Atoms" && (v >> id >> a)) mol[id] = a;
    if (sec == "Bonds" && (v >> id >> a >> b >> c) && a == cement_type) cement.push_back({std::min(b, c), std::max(b, c)});
  }
  std::set<std::pair<int, int>> kept;
  std::ifstream lf(left);
  bool entries = false;
  while (std::getline(lf, line)) {
    if (line.rfind("ITEM: ENTRIES", 0) == 0) {
      entries = true;
      continue;
    }
    if (line.rfind("ITEM:", 0) == 0) {
      entries = false;
      continue;
    }
    if (!entries) continue;
    std::istringstream v(line);
    int t, a, b;
    if ((v >> t >> a >> b) && t == cement_type) kept.insert({std::min(a, b), std::max(a, b)});
  }
  Breaks r;
  for (const auto &c : cement) {
    const Interface k{std::min(mol[c.first], mol[c.second]), std::max(mol[c.first], mol[c.second])};
    ++r.total[k];
    if (!kept.count(c)) ++r.broken[k];
  }
  return r;
}

struct SceneRun {
  std::string out, dir;
  int status = -1;
  Breaks breaks;
};

SceneRun run_scene_script(const std::string &scene, int nprocs = 1)
{
  SceneRun s;
  s.dir = scratch_dir();
  const std::string mpi = nprocs > 1 ? "mpirun -np " + std::to_string(nprocs) + " " : std::string();
  const std::string cmd = std::string("cd " CEMENT_SOURCE_DIR " && ") + mpi + std::string(LMP_EXECUTABLE " -nocite -echo none -log none -in inputs/own/") +
      scene + ".in -var builder " CEMENT_BUILD_EXE " -var out " + s.dir;
  s.status = run(cmd, s.out);
  // the cement type from the .coeffs file
  std::ifstream cf(s.dir + "/" + scene + ".data.coeffs");
  std::string line;
  int cement_type = 0;
  while (std::getline(cf, line))
    if (line.rfind("variable cb_cement_type equal ", 0) == 0) cement_type = std::atoi(line.c_str() + 30);
  s.breaks = where_broken(s.dir + "/" + scene + ".data", s.dir + "/bonds.txt", cement_type);
  return s;
}

void expect_stands(const SceneRun &s)
{
  ASSERT_EQ(s.status, 0) << s.out;
  EXPECT_EQ(CementTest::tagged_value(s.out, "STAND", "broken_bonds"), 0.0) << s.out;
  EXPECT_GT(CementTest::tagged_value(s.out, "SUMMARY", "broken_bonds"), 0.0) << s.out;
  EXPECT_EQ(s.out.find("WARNING"), std::string::npos) << s.out;
}

}    // namespace

// arch of 9 voussoirs, a mass falls on the crown: the joints beside the keystone break most, then
// the haunches; the joints between them (3-4, 6-7) hold (the hinges of a masonry arch under a
// crown load)
TEST(OwnScenes, ArchBreaksAtCrownAndHaunches)
{
  const SceneRun s = run_scene_script("arch");
  expect_stands(s);
  const Breaks &b = s.breaks;
  EXPECT_GT(b.fraction(4, 5), 0.5);
  EXPECT_GT(b.fraction(5, 6), 0.5);
  EXPECT_GT(b.fraction(1, 2) + b.fraction(8, 9), 0.5);
  for (auto [i, j] : {Interface{3, 4}, Interface{6, 7}}) {
    EXPECT_LT(b.fraction(i, j), b.fraction(4, 5)) << i << "-" << j;
    EXPECT_LT(b.fraction(i, j), b.fraction(5, 6)) << i << "-" << j;
  }
}

// tower of 8 cubes tilted and dropped: it breaks through, at a joint of its middle third (the
// falling chimney), and its top joint breaks least
TEST(OwnScenes, TowerDroppedBreaksInItsMiddle)
{
  const SceneRun s = run_scene_script("tower");
  expect_stands(s);
  const Breaks &b = s.breaks;
  double worst = 0.0;
  int at = 0;
  for (int j = 1; j < 8; ++j)
    if (b.fraction(j, j + 1) > worst) worst = b.fraction(j, j + 1), at = j;
  EXPECT_EQ(worst, 1.0) << "no joint broke through";
  EXPECT_GE(at, 3);
  EXPECT_LE(at, 5);
  for (int j = 1; j < 7; ++j) EXPECT_LE(b.fraction(7, 8), b.fraction(j, j + 1) + 1e-12);
}

// bridge: molecules 1-12 are the piers (3 x 2 cubes each), 13-17 the deck slabs. A mass on
// midspan: the deck's joints between the slabs break through; the joints inside the piers hold
TEST(OwnScenes, BridgeDeckBreaksAtItsJoints)
{
  const SceneRun s = run_scene_script("bridge");
  expect_stands(s);
  const Breaks &b = s.breaks;
  for (int j = 14; j <= 15; ++j) EXPECT_EQ(b.fraction(j, j + 1), 1.0) << "deck joint " << j << "-" << j + 1;
  double pier = 0.0;
  int n = 0;
  for (const auto &kv : b.total)
    if (kv.first.second <= 12) pier += b.fraction(kv.first.first, kv.first.second), ++n;
  EXPECT_LT(pier / n, 0.2) << "the piers' own joints should mostly hold";
}

// running-bond wall (rows 1-4, 5-7, 8-11, 12-14), hit from above a quarter of its length from the
// left: a stepped crack (head and bed joints) on the struck side; the far bottom joints hold
TEST(OwnScenes, WallCracksAlongStaggeredJoints)
{
  const SceneRun s = run_scene_script("wall");
  expect_stands(s);
  const Breaks &b = s.breaks;
  EXPECT_EQ(b.fraction(12, 13), 1.0) << "top course head joint under the impact";
  EXPECT_GT(b.fraction(8, 12) + b.fraction(9, 12), 1.0) << "bed joint under the struck block";
  EXPECT_LT(b.fraction(2, 3), 0.2);
  EXPECT_LT(b.fraction(3, 4), 0.2);
}

// 1 and 2 ranks: the arch stands with no bond broken on both and breaks alike (the same number of
// broken bonds within 5 %: after the first breaks the summation order of 2 ranks may make the
// fragments differ, as any fragmentation does; measured equal for the arch, the tower and the
// bridge, 327 against 307 for the wall)
TEST(OwnScenes, ArchOnTwoRanks)
{
  const SceneRun one = run_scene_script("arch");
  const SceneRun two = run_scene_script("arch", 2);
  expect_stands(two);
  const double b1 = CementTest::tagged_value(one.out, "SUMMARY", "broken_bonds");
  const double b2 = CementTest::tagged_value(two.out, "SUMMARY", "broken_bonds");
  EXPECT_NEAR(b2, b1, 0.05 * b1);
  EXPECT_GT(two.breaks.fraction(4, 5), 0.5);
  EXPECT_GT(two.breaks.fraction(5, 6), 0.5);
}

// the scene format: errors name the file, line and field
TEST(OwnScenes, SceneErrorsNameLineAndField)
{
  auto error = [](const std::string &text) {
    try {
      build_scene(text, "s.scene");
    } catch (const BuildError &e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("cube 0 0 abc\n").find("s.scene:1: field 4 (Z)"), std::string::npos) << error("cube 0 0 abc\n");
  EXPECT_NE(error("\nbrick 0 0 0\n").find("s.scene:2: field 1 (KIND): unknown atom 'brick'"), std::string::npos);
  EXPECT_NE(error("cube 0 0 0\ncube 0 0 0\n").find("s.scene:2: this cube overlaps the cube of line 1"),
            std::string::npos);
  EXPECT_NE(error("cube 0 0 0 --mass 2\n").find("set --mass"), std::string::npos);
  EXPECT_NE(error("cube 0 0 0 rotate 0 0 0 10\n").find("no direction"), std::string::npos);
  EXPECT_NE(error("cement 0.05\ncube 0 0 0\n").find("1.1 link lengths"), std::string::npos);
  EXPECT_NE(error("cube 0 0 0 --angle 100\n").find("field 6 (--angle)"), std::string::npos);
}

// placing: repeat along z stacks copies the cube's size + the gap apart; the distance rule makes
// 4 facing + 8 neighbour bonds per face-to-face joint of two cubes; a rotated wedge fits
TEST(OwnScenes, PlacementAndCement)
{
  const Scene s = build_scene("cement 0.0205\ncube 0 0 0 repeat 3 z\n", "t.scene");
  EXPECT_EQ(s.all.nmasses(), 24);
  EXPECT_EQ(s.placed.size(), 3u);
  EXPECT_EQ(s.all.cement.size(), 2u * 12u);
  double zmax = 0.0;
  for (const Vec3 &p : s.all.x) zmax = std::max(zmax, p[2]);
  const Scene one = build_scene("cube 0 0 0\n", "t.scene");
  double h = 0.0;
  for (const Vec3 &p : one.all.x) h = std::max(h, p[2]);
  EXPECT_NEAR(zmax, 3 * h + 2 * 0.002, 1e-12);
  // two wedges of 30 degrees turned by 30 degrees: a gap of 2 mm at mid-thickness (less inside,
  // more outside: 1.7 to 2.3 mm)
  const Scene w = build_scene("set --angle 30\ncement 0.003\nwedge 0 0 0\nwedge 0 0 0 rotate 0 1 0 30\n", "w.scene");
  double dmin = 1e9;
  for (const Link &c : w.all.cement) dmin = std::min(dmin, (w.all.x[c.i] - w.all.x[c.j]).norm());
  EXPECT_GT(dmin, 0.0015);
  EXPECT_LT(dmin, 0.0021);
  EXPECT_EQ(w.all.cement.size(), 9u) << "3 x 3 facing masses across the joint";
}

// check: verdicts on a sound tower, and on the same tower made of light atoms hit fast (jelly),
// or too soft (standing tension / compression), or not held (an atom without cement)
TEST(OwnScenes, CheckVerdicts)
{
  const std::string dir = scratch_dir();
  auto write_scene = [&](const std::string &name, const std::string &text) {
    std::ofstream(dir + "/" + name) << text;
  };
  write_scene("t.scene", "set --mass 0.002 --k 5000\ncement 0.0205\ncube 0 0 0 repeat 8 z\n");
  write_scene("loose.scene", "set --mass 0.002 --k 5000\ncube 0 0 0 repeat 2 z\n");
  std::string out;
  const std::string cb = CEMENT_BUILD_EXE;
  const std::string law = " --cement-file " CEMENT_SOURCE_DIR "/inputs/own/own.cement --cement mortar";
  ASSERT_EQ(run("cd " + dir + " && " + cb + " scene t.scene -o t.data --quiet", out), 0) << out;
  ASSERT_EQ(run("cd " + dir + " && " + cb + " check t.data" + law + " --impact-speed 1 --dt 2e-5", out), 0) << out;
  EXPECT_EQ(CementTest::tagged_value(out, "SCALE", "not_sound"), 0.0) << out;
  EXPECT_NEAR(CementTest::tagged_value(out, "SCALE", "wave_speed_m_s"), 0.02 * std::sqrt(5000 / 0.002), 1e-2);
  // the tower weighs 64 x 0.002 x 9.81 = 1.256 N; its foot joint carries most of it in compression
  EXPECT_GT(CementTest::tagged_value(out, "SCALE", "max_compression_N"), 0.05);
  ASSERT_EQ(run("cd " + dir + " && " + cb + " check t.data" + law + " --impact-speed 20", out), 0) << out;
  EXPECT_NE(out.find("squash like jelly"), std::string::npos) << out;
  ASSERT_EQ(run("cd " + dir + " && " + cb + " check t.data" + law + " --gravity 2000", out), 0) << out;
  EXPECT_NE(out.find("VERDICT compression NOT SOUND"), std::string::npos) << out;
  ASSERT_EQ(run("cd " + dir + " && " + cb + " check t.data" + law + " --dt 1e-3", out), 0) << out;
  EXPECT_NE(out.find("VERDICT timestep NOT SOUND"), std::string::npos) << out;
  // bumpers: a 2 mm threshold stays inside the cemented pairs; 22 mm reaches the neighbours across
  // a joint cemented by its facing masses only (cement 0.003): 4 x 4 pairs per joint of 2 cubes
  ASSERT_EQ(run("cd " + dir + " && " + cb + " check t.data" + law + " --bumper 0.002", out), 0) << out;
  EXPECT_NE(out.find("VERDICT bumpers sound"), std::string::npos) << out;
  write_scene("t3.scene", "cement 0.003\ncube 0 0 0 repeat 3 z\n");
  ASSERT_EQ(run("cd " + dir + " && " + cb + " scene t3.scene -o t3.data --quiet", out), 0) << out;
  ASSERT_EQ(run("cd " + dir + " && " + cb + " check t3.data" + law + " --bumper 0.022 --gravity 0", out), 0) << out;
  EXPECT_NE(out.find("16 pairs of masses of different atoms closer than it and not cemented"), std::string::npos) << out;
  EXPECT_NE(out.find("VERDICT bumpers NOT SOUND"), std::string::npos) << out;
  // ... and that tower's joints of parallel bonds shear freely: not held
  ASSERT_EQ(run("cd " + dir + " && " + cb + " check t3.data" + law, out), 0) << out;
  EXPECT_NE(out.find("NOT HELD"), std::string::npos) << out;
  ASSERT_EQ(run("cd " + dir + " && " + cb + " scene loose.scene -o loose.data --quiet", out), 0) << out;
  ASSERT_EQ(run("cd " + dir + " && " + cb + " check loose.data" + law, out), 0) << out;
  EXPECT_NE(out.find("NOT HELD"), std::string::npos) << out;
  EXPECT_EQ(run("cd " + dir + " && " + cb + " check loose.data --cement-file nofile --cement x", out), 1);
  EXPECT_NE(out.find("cannot read the cement file"), std::string::npos) << out;
}

// material: a bar of 6 cubes built from cement-build material (E 1 MPa, tensile strength 10 kPa,
// fracture energy 2 J/m^2, 2 cm cubes), pulled slowly in LAMMPS along its axis (one end cube
// held, the other moved at 1 cm/s, the rest lightly damped): the modulus (stress / strain between
// the centroids of cubes 2 and 5, strain below half the peak) and the strength (the peak stress)
// are within 10 % of what was asked
TEST(OwnScenes, MaterialBarHasTheModulusAndStrengthAsked)
{
  const std::string dir = scratch_dir();
  const std::string cb = CEMENT_BUILD_EXE;
  const double E = 1e6, S = 1e4;
  std::string out;
  ASSERT_EQ(run("cd " + dir + " && " + cb + " material --E 1e6 --tensile-strength 1e4 --fracture-energy 2 --spacing 0.02 -o mat.cement", out), 0) << out;
  const double k = CementTest::tagged_value(out, "MATERIAL", "k");
  const double m = CementTest::tagged_value(out, "MATERIAL", "mass");
  const double p = CementTest::tagged_value(out, "MATERIAL", "pitch");
  {
    std::ostringstream sc;
    sc.precision(10);
    sc << "set --spacing 0.02 --k " << k << " --mass " << m << "\ncement 0.003\ncube 0 0 0 repeat 6 x\n";
    std::ofstream(dir + "/bar.scene") << sc.str();
  }
  ASSERT_EQ(run("cd " + dir + " && " + cb + " scene bar.scene -o bar.data --hybrid --quiet", out), 0) << out;
  std::ostringstream in;
  in.precision(10);
  in << R"LMP(units si
atom_style bond
atom_modify map array
boundary m m m
read_data bar.data extra/special/per/atom 20
change_box all x final -0.05 0.25 units box
bond_style hybrid viscoelastic cement
include bar.data.coeffs
bond_coeff ${cb_cement_type} cement file mat.cement material
special_bonds lj/coul 0 1 1
pair_style zero 0.03
pair_coeff * *
comm_modify cutoff 0.05
group left molecule 1
group right molecule 6
group c2 molecule 2
group c5 molecule 5
group inner subtract all left right
fix hold left move linear 0 0 0
fix pull right move linear 0.01 0 0
fix nve inner nve
fix air inner viscous 0.005
timestep 1e-5
variable L0 equal $(xcm(c5,x)-xcm(c2,x))
variable strain equal (xcm(c5,x)-xcm(c2,x))/v_L0-1
variable stress equal -fcm(right,x)/)LMP" << p * p << R"LMP(
compute nb all cement/breaks
fix rec all print 100 "${strain} ${stress}" file ss.txt screen no
thermo 5000
run 25000
print "BAR broken $(c_nb)"
)LMP";
  std::ofstream(dir + "/in.bar") << in.str();
  ASSERT_EQ(run("cd " + dir + " && " LMP_EXECUTABLE " -nocite -log none -echo none -in in.bar", out), 0) << out;
  EXPECT_GE(CementTest::tagged_value(out, "BAR", "broken"), 4.0) << "the bar did not break through";
  std::ifstream ss(dir + "/ss.txt");
  std::string line;
  std::vector<std::pair<double, double>> curve;
  std::getline(ss, line);
  while (std::getline(ss, line)) {
    std::istringstream w(line);
    double e, s;
    if (w >> e >> s) curve.push_back({e, s});
  }
  double peak = 0.0, sxy = 0.0, sxx = 0.0;
  size_t at = 0;
  for (size_t n = 0; n < curve.size(); ++n)
    if (curve[n].second > peak) peak = curve[n].second, at = n;
  // the loading branch before the peak (after it the broken bar rings)
  for (size_t n = 0; n < at; ++n) {
    const double e = curve[n].first, s = curve[n].second;
    if (s > 0.1 * S && s < 0.5 * S) sxy += e * s, sxx += e * e;    // fit through 0
  }
  ASSERT_GT(sxx, 0.0);
  const double modulus = sxy / sxx;
  EXPECT_NEAR(modulus / E, 1.0, 0.1) << "measured modulus " << modulus << " Pa";
  EXPECT_NEAR(peak / S, 1.0, 0.1) << "measured strength " << peak << " Pa";
  std::cout << "bar: modulus " << modulus << " Pa (asked " << E << "), strength " << peak << " Pa (asked " << S << ")\n";
}

// list atoms: a regular tetrahedron of masses and links (rigid without prestress) placed twice and
// turned; a flat square of 4 links (not rigid) refused, naming the scene line; a bad link line
TEST(OwnScenes, ListAtoms)
{
  const std::string dir = scratch_dir();
  std::ofstream(dir + "/tet.atom") << "# a tetrahedron of edge 2 cm\nmass 0 0 0\nmass 0.02 0 0\nmass 0.01 0.017320508075688773 0\n"
                                      "mass 0.01 0.005773502691896258 0.016329931618554522\n"
                                      "link 1 2\nlink 1 3\nlink 1 4\nlink 2 3\nlink 2 4\nlink 3 4\n";
  std::ofstream(dir + "/square.atom") << "mass 0 0 0\nmass 0.02 0 0\nmass 0.02 0.02 0\nmass 0 0.02 0\n"
                                         "link 1 2\nlink 2 3\nlink 3 4\nlink 4 1\n";
  std::ofstream(dir + "/bad.atom") << "mass 0 0 0\nmass 0.02 0 0\nlink 1 3\n";
  const Scene s = build_scene("list tet.atom 0 0 0\nlist tet.atom 0.1 0 0 rotate 0 0 1 90\n", dir + "/t.scene");
  EXPECT_EQ(s.all.nmasses(), 8);
  EXPECT_EQ(s.all.nlinks(), 12);
  EXPECT_EQ(s.all.types.size(), 1u) << "6 links of one length: one bond type";
  // the turned copy keeps its shape (edges 2 cm)
  for (const Link &l : s.all.links) EXPECT_NEAR((s.all.x[l.i] - s.all.x[l.j]).norm(), 0.02, 1e-9);
  auto error = [&](const std::string &text) {
    try {
      build_scene(text, dir + "/t.scene");
    } catch (const BuildError &e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("cube 0 0 0\nlist square.atom 0 0 0.1\n").find("t.scene:2: list square.atom"), std::string::npos)
      << error("cube 0 0 0\nlist square.atom 0 0 0.1\n");
  EXPECT_NE(error("cube 0 0 0\nlist square.atom 0 0 0.1\n").find("zero modes"), std::string::npos);
  EXPECT_NE(error("list bad.atom 0 0 0\n").find("bad.atom:3: field 3 (I J): no such mass yet"), std::string::npos)
      << error("list bad.atom 0 0 0\n");
  EXPECT_NE(error("list none.atom 0 0 0\n").find("cannot read the list atom file"), std::string::npos);
}

// check's standing forces (a linear static solve, the foot held) against LAMMPS: the tower and
// the arch stand 1 s under gravity with strong air (settled), and the largest compressive and
// tensile forces on a cement bond (compute bond/local) agree with what check printed, within 10 %
// (measured: tower 0.2771 N against 0.2774 N; arch 0.377 N against 0.355 N in compression,
// 0.0751 against 0.0743 N in tension: the arch's foot stands on foundation springs, not clamped)
TEST(OwnScenes, CheckStandingForcesMatchLammps)
{
  for (const std::string scene : {"tower", "arch"}) {
    const std::string dir = scratch_dir();
    std::ofstream(dir + "/in.stand") << "variable scene index " << scene << "\nvariable load index none\n"
        << "variable t_stand index 1.0\nvariable air index 0.05\nvariable t_load index 0\nvariable out index " << dir << "\n"
        << "variable builder index " CEMENT_BUILD_EXE "\ninclude inputs/own/own_scene.in\n"
        << "compute bf all bond/local force\ncompute bt all property/local btype\n"
        << "dump bfd all local 1 " << dir << "/bf.txt c_bt c_bf\nrun 0 post no\n";
    std::string out;
    ASSERT_EQ(run("cd " CEMENT_SOURCE_DIR " && " LMP_EXECUTABLE " -nocite -echo none -log none -in " + dir + "/in.stand", out), 0) << out;
    EXPECT_EQ(CementTest::tagged_value(out, "STAND", "broken_bonds"), 0.0);
    std::ifstream cf(dir + "/" + scene + ".data.coeffs");
    std::string line;
    int ct = 0;
    while (std::getline(cf, line))
      if (line.rfind("variable cb_cement_type equal ", 0) == 0) ct = std::atoi(line.c_str() + 30);
    std::ifstream bf(dir + "/bf.txt");
    bool entries = false;
    double fmax = 0.0, fmin = 0.0;    // bond/local force: > 0 pushes apart (compression)
    while (std::getline(bf, line)) {
      if (line.rfind("ITEM: ENTRIES", 0) == 0) { entries = true; continue; }
      if (line.rfind("ITEM:", 0) == 0) { entries = false; continue; }
      std::istringstream w(line);
      int t;
      double f;
      if (entries && (w >> t >> f) && t == ct) fmax = std::max(fmax, f), fmin = std::min(fmin, f);
    }
    ASSERT_EQ(run(std::string(CEMENT_BUILD_EXE) + " check " + dir + "/" + scene + ".data --cement-file " CEMENT_SOURCE_DIR
                  "/inputs/own/own.cement --cement mortar", out), 0) << out;
    EXPECT_NEAR(fmax / CementTest::tagged_value(out, "SCALE", "max_compression_N"), 1.0, 0.1) << scene << ": LAMMPS " << fmax;
    EXPECT_NEAR(-fmin / CementTest::tagged_value(out, "SCALE", "max_tension_N"), 1.0, 0.1) << scene << ": LAMMPS " << fmin;
  }
}

// the wedge: the parallelepiped's counts, rigid, and once relaxed its end faces still lie on
// planes through the arch centre (the origin) at +-(angle - clearance)/2 from +z
TEST(OwnScenes, WedgeFrame)
{
  AtomParams p;
  p.wedge_angle = 20.0;
  Atom w = make_wedge(p);
  EXPECT_EQ(w.nmasses(), 45);
  EXPECT_EQ(w.nlinks(), 160);
  relax_in_frame(w);
  const AtomReport r = analyse_atom(w);
  EXPECT_EQ(r.modes.zero, 6);
  EXPECT_EQ(r.modes.negative, 0);
  double lo = 1e9, hi = -1e9, lo_face = 1e9;
  for (const Vec3 &x : w.x) {
    const double a = std::atan2(x[0], x[2]);
    lo = std::min(lo, a), hi = std::max(hi, a);
  }
  for (const Vec3 &x : w.x) lo_face = std::min(lo_face, std::abs(std::atan2(x[0], x[2]) - lo));
  EXPECT_NEAR(lo, -hi, 1e-9) << "symmetric about +z";
  // the 9 masses of an end face: angles within 2e-3 rad of each other (measured 1.0e-3: the relaxed
  // prestress bows the face a little, 0.25 mm at the gap), the next column of masses far off
  std::vector<double> ang;
  for (const Vec3 &x : w.x) ang.push_back(std::atan2(x[0], x[2]));
  std::sort(ang.begin(), ang.end());
  EXPECT_LT(ang[8] - ang[0], 2e-3) << "the 3 x 3 masses of an end face lie on one plane through the arch centre";
  EXPECT_GT(ang[9] - ang[8], 0.05);
  EXPECT_LT(hi - lo, 20.0 * std::acos(-1.0) / 180.0);
  EXPECT_GT(hi - lo, 18.0 * std::acos(-1.0) / 180.0);
}

// a scene is at rest as written, its cement bonds included (P1: no force at the set): each example's
// data file read into LAMMPS, no gravity, run 0: the largest force on any mass is the relaxation's
// residue (< 1e-9 N: the cement bonds, r0 set, take their written lengths), and every bond written
// (links + cement) is read
TEST(OwnScenes, ScenesAreAtRestAsWritten)
{
  for (const std::string scene : {"arch", "tower", "bridge", "wall"}) {
    const std::string dir = scratch_dir();
    std::string out;
    ASSERT_EQ(run("cd " CEMENT_SOURCE_DIR " && " CEMENT_BUILD_EXE " scene inputs/own/" + scene + ".scene -o " + dir +
                  "/s.data --hybrid --quiet", out), 0) << out;
    std::ofstream(dir + "/in.rest") << "units si\natom_style bond\natom_modify map array\nboundary m m m\n"
        << "read_data s.data extra/special/per/atom 40\nbond_style hybrid viscoelastic cement\ninclude s.data.coeffs\n"
        << "bond_coeff ${cb_cement_type} cement file " CEMENT_SOURCE_DIR "/inputs/own/own.cement mortar\n"
        << "special_bonds lj/coul 0 1 1\npair_style zero 0.03\npair_coeff * *\ncomm_modify vel yes cutoff 0.06\n"
        << "thermo_style custom step fmax ebond\nrun 0 post no\n"
        << "print \"REST fmax $(fmax:%.6g) bonds $(bonds) cement ${cb_cement_bonds} links ${cb_links}\"\n";
    ASSERT_EQ(run("cd " + dir + " && " LMP_EXECUTABLE " -nocite -log none -echo none -in in.rest", out), 0) << out;
    EXPECT_LT(CementTest::tagged_value(out, "REST", "fmax"), 1e-9) << scene;
    EXPECT_EQ(CementTest::tagged_value(out, "REST", "bonds"),
              CementTest::tagged_value(out, "REST", "cement") + CementTest::tagged_value(out, "REST", "links")) << scene;
  }
}

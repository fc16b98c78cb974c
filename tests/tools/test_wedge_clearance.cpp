/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement: the scene composer's clearance rule for dry structures
   (doc/validation_arch.md, doc/builders.md): wedges of a small --gap are
   accepted (their clearance is angular, narrower at the intrados), atoms
   closer than the rule allows are still refused, the clearance as built is
   reported (cb_clearance_min/max), and a wedge's --thickness is the radial
   thickness it is built with.
------------------------------------------------------------------------- */

#include "geometry.h"
#include "scene.h"

#include "gtest/gtest.h"

#include <algorithm>
#include <cmath>
#include <string>

using namespace CementBuild;

namespace {

double var(const Atom &a, const std::string &name)
{
  for (const auto &v : a.vars)
    if (v.first == name) return v.second;
  ADD_FAILURE() << "no variable " << name;
  return 0.0;
}

std::string error_of(const std::string &text)
{
  try {
    build_scene(text, "s.scene");
  } catch (const BuildError &e) {
    return e.what();
  }
  return "no error";
}

// two wedges of 20 degrees (a joint at mid-thickness radius R_mid, thickness t)
std::string two_wedges(const std::string &set)
{
  return "set --angle 20 --cells 4 1 2 " + set + "\nwedge 0 0 0 rotate 0 1 0 -10\nwedge 0 0 0 rotate 0 1 0 10\n";
}

}    // namespace

// a gap below 2 % of the link length (0.4 mm): the old rule refused the intrados of such wedges;
// the clearance as built lies between the intrados' and the extrados' angular gap, the faces
// flat to the prestress's bending
TEST(WedgeClearance, SmallGapAcceptedAndReported)
{
  for (const double gap : {0.0002, 0.0001}) {
    const std::string g = std::to_string(gap);
    const Scene s = build_scene(two_wedges("--gap " + g + " --prestress 0.0005"), "w.scene");
    const double ri = var(s.all, "cb_wedge_r_in"), ro = var(s.all, "cb_wedge_r_out");
    const double rmid = 0.5 * (ri + ro);
    const double lo = var(s.all, "cb_clearance_min"), hi = var(s.all, "cb_clearance_max");
    // the angular clearance: gap x r / R_mid, plus the prestress's bending of the faces, about
    // half a link length times the prestress (measured: 1.7 and 5.3 um here at 0.0005, 6.7 and
    // 21 um at 0.002, -60 and +210 um at the default 0.02)
    EXPECT_NEAR(lo, gap * ri / rmid, 8e-6) << g;
    EXPECT_NEAR(hi, gap * ro / rmid, 8e-6) << g;
    EXPECT_GE(lo, gap * ri / rmid) << g;
    EXPECT_NE(s.report.find("clearance: facing masses of different atoms"), std::string::npos) << s.report;
  }
  // the default prestress (0.02) bends the faces: the narrowest clearance is well below the
  // angular one, and the widest above
  const Scene d = build_scene(two_wedges("--gap 0.0005"), "w.scene");
  const double ri = var(d.all, "cb_wedge_r_in"), ro = var(d.all, "cb_wedge_r_out"), rmid = 0.5 * (ri + ro);
  EXPECT_LT(var(d.all, "cb_clearance_min"), 0.0005 * ri / rmid - 3e-5);
  EXPECT_GT(var(d.all, "cb_clearance_max"), 0.0005 * ro / rmid + 1e-4);
}

// the rule still refuses what it is for: atoms on top of each other, and atoms closer than half
// the gap they asked for (cubes asked 2 mm apart placed 0.2 mm apart)
TEST(WedgeClearance, OverlapsStillRefused)
{
  EXPECT_NE(error_of("set --gap 0.0002\nwedge 0 0 0\nwedge 0 0 0\n").find("s.scene:3: this wedge overlaps the wedge of line 2"),
            std::string::npos);
  EXPECT_NE(error_of("set --gap 0.0002\ncube 0 0 0\ncube 0 0 0\n").find("overlaps"), std::string::npos);
  // a 2 cm cube relaxes to 2.02 cm (prestress 0.02): 0.2 mm apart when placed 2.04 cm above
  const Scene one = build_scene("cube 0 0 0\n", "t.scene");
  double h = 0.0;
  for (const Vec3 &p : one.all.x) h = std::max(h, p[2]);
  const std::string z = std::to_string(h + 0.0002);
  const std::string near = "cube 0 0 0\ncube 0 0 " + z + "\n";
  EXPECT_NE(error_of(near).find("s.scene:2: this cube overlaps the cube of line 1"), std::string::npos) << error_of(near);
  EXPECT_EQ(error_of("set --gap 0.0002\n" + near), "no error");
  // never below 0.1 % of a link length, whatever the gap asked
  EXPECT_NE(error_of("set --gap 0\ncube 0 0 0\ncube 0 0 " + std::to_string(h + 1e-5) + "\n").find("overlaps"),
            std::string::npos);
}

// --thickness: the radial cells are thickness / NZ, the mean radius that of the chord rule
TEST(WedgeClearance, Thickness)
{
  AtomParams p;
  p.wedge_angle = 180.0 / 11;
  p.nx = 4;
  p.ny = 1;
  p.nz = 2;
  p.wedge_gap = 0.0001;
  p.wedge_thickness = 0.033;
  const Atom a = make_wedge(p);
  const double ri = var(a, "cb_wedge_r_in"), ro = var(a, "cb_wedge_r_out");
  EXPECT_NEAR(ro - ri, 0.033, 1e-12);
  // R_mid: the chord at mid-thickness is the spacing a (angle less the clearance)
  const double theta_in = p.wedge_angle * std::acos(-1.0) / 180.0 - 2.0 * std::asin(0.0001 / (ro + ri));
  EXPECT_NEAR(0.5 * (ri + ro), 0.02 / (2.0 * std::sin(theta_in / (2 * p.nx))), 1e-9);
  bool radial = false;
  for (const LinkType &t : a.types) radial = radial || (t.name == "edge (radial)" && std::abs(t.built - 0.0165) < 1e-12);
  EXPECT_TRUE(radial) << "the radial edges have their own type, of length thickness / NZ";
  // without --thickness: NZ link lengths, one type for radial and depth edges (as before)
  p.wedge_thickness = 0.0;
  const Atom b = make_wedge(p);
  EXPECT_NEAR(var(b, "cb_wedge_r_out") - var(b, "cb_wedge_r_in"), 0.04, 1e-12);
  EXPECT_EQ(b.types.size() + 1, a.types.size());
  // radial cells thinner than 0.9 link length: two wedges side by side are not "inside" each other
  EXPECT_EQ(error_of("set --angle 16 --cells 2 1 1 --gap 0.0001 --thickness 0.015\n"
                     "wedge 0 0 0 rotate 0 1 0 -8\nwedge 0 0 0 rotate 0 1 0 8\n"), "no error");
  EXPECT_NE(error_of("wedge 0 0 0 --thickness 0\n").find("--thickness"), std::string::npos);
  EXPECT_NE(error_of("wedge 0 0 0 --thickness -1\n").find("--thickness"), std::string::npos);
}

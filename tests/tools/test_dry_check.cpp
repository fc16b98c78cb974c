/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement: cement-build check on dry structures (tools/builders/
   dry_check.cpp): atoms without cement held by contact and friction. The
   verdicts against rigid-block statics: a block on a tilted table is held
   below tan(theta) = b/h and tips above it; a block on a block stands while
   its centre of mass is over the support; friction needed against mu_s; atoms
   built with --cement-types 0 accepted; a threshold inside the range of the
   gaps found and warned about.
------------------------------------------------------------------------- */

#include "shell_run.h"

#include "gtest/gtest.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {

using CementTest::run;
using CementTest::tagged_value;

std::string scratch_dir()
{
  char tmpl[] = "/tmp/cement_dry_check_XXXXXX";
  const char *d = mkdtemp(tmpl);
  return d ? std::string(d) : std::string("/tmp");
}

struct Dry : public ::testing::Test {
  std::string dir = scratch_dir();
  std::string cb = CEMENT_BUILD_EXE;
  std::string out;
  int sh(const std::string &cmd) { return run("cd " + dir + " && " + cmd, out); }
  void scene(const std::string &name, const std::string &text)
  {
    std::ofstream(dir + "/" + name + ".scene") << text;
    ASSERT_EQ(sh(cb + " scene " + name + ".scene -o " + name + ".data --quiet"), 0) << out;
  }
  bool held() const { return out.find("VERDICT standing sound") != std::string::npos; }
};

// an atom built with --cement-types 0 is checked as a dry structure, with no cement law
TEST_F(Dry, AcceptsAtomsWithoutCementTypes)
{
  ASSERT_EQ(sh(cb + " cube --cement-types 0 -o c.data --quiet"), 0) << out;
  ASSERT_EQ(sh(cb + " check c.data --bumper 0.01"), 0) << out;
  EXPECT_NE(out.find("standing, dry (no cement: held by contact and friction)"), std::string::npos) << out;
  EXPECT_TRUE(held()) << out;
  EXPECT_EQ(tagged_value(out, "SCALE", "dry"), 1.0);
  EXPECT_EQ(tagged_value(out, "SCALE", "ground_contacts"), 4.0) << "the 4 bottom corners";
  EXPECT_EQ(tagged_value(out, "SCALE", "contacts"), 0.0);
  // a cement law does not apply to it
  EXPECT_EQ(sh(cb + " check c.data --bumper 0.01 --cement-file " CEMENT_SOURCE_DIR
                    "/inputs/own/own.cement --cement mortar"), 1);
  EXPECT_NE(out.find("do not apply to a dry structure (atoms built with --cement-types 0"), std::string::npos) << out;
}

// a block 2 cells wide and 4 high (b/h = 0.5: tips at 26.565 degrees) on a tilted ground, mu_s 0.8:
// held at 26.4 degrees, carrying tan(26.4) by friction on its one joint, not held at 26.7; with
// mu_s 0.3 it slides first: held at 16.6 degrees, not at 16.8 (atan 0.3 = 16.70)
TEST_F(Dry, BlockOnATiltedTableTipsAtAtanBOverHOrSlidesAtAtanMu)
{
  scene("b", "set --k 2000\nparallelepiped 0 0 0 --cells 2 2 4\n");
  ASSERT_EQ(sh(cb + " check b.data --dry --bumper 0.01 --mu-s 0.8 --tilt 26.4"), 0) << out;
  EXPECT_TRUE(held()) << out;
  EXPECT_NEAR(tagged_value(out, "SCALE", "max_friction"), std::tan(26.4 * M_PI / 180), 1e-4);    // printed to 4 digits
  ASSERT_EQ(sh(cb + " check b.data --dry --bumper 0.01 --mu-s 0.8 --tilt 26.7"), 0) << out;
  EXPECT_FALSE(held()) << out;
  EXPECT_NE(out.find("NOT HELD: no set of contact forces within the friction cones holds every atom"),
            std::string::npos) << out;
  ASSERT_EQ(sh(cb + " check b.data --dry --bumper 0.01 --mu-s 0.3 --tilt 16.6"), 0) << out;
  EXPECT_TRUE(held()) << out;
  ASSERT_EQ(sh(cb + " check b.data --dry --bumper 0.01 --mu-s 0.3 --tilt 16.8"), 0) << out;
  EXPECT_FALSE(held()) << out;
  // untilted it stands on any friction, even none (nothing pushes it sideways)
  ASSERT_EQ(sh(cb + " check b.data --dry --bumper 0.01 --mu-s 0"), 0) << out;
  EXPECT_TRUE(held()) << out;
}

// the dry-stone wall of inputs/dry_stone_wall.in (24 Lego atoms, 1 cm contacts): held by friction
// 0.7 (as it stands in LAMMPS), not on ice (where 16 of its blocks fall in LAMMPS, doc/scenes.md)
TEST_F(Dry, DryStoneWallStandsByFriction)
{
  ASSERT_EQ(sh(cb + " wall --of lego --rows 4 --columns 6 --gap 0.01 --mass 0.001 --hybrid --quiet -o w.data"), 0) << out;
  ASSERT_EQ(sh(cb + " check w.data --dry --bumper 0.01 --bumper-k 500 --mu-s 0.7"), 0) << out;
  EXPECT_TRUE(held()) << out;
  EXPECT_NE(out.find("VERDICT bumpers sound"), std::string::npos) << out;
  EXPECT_NE(out.find("VERDICT contacts sound"), std::string::npos) << out;
  ASSERT_EQ(sh(cb + " check w.data --dry --bumper 0.01 --bumper-k 500 --mu-s 0"), 0) << out;
  EXPECT_FALSE(held()) << out;
  // tilted out of its plane it topples as a whole about its foot (depth over height: atan 11.3
  // degrees, 13.0 to 13.5 with the couples of the bumpers' friction, below): held at 12.5, all 24
  // atoms move at 14
  ASSERT_EQ(sh(cb + " check w.data --dry --bumper 0.01 --bumper-k 500 --mu-s 0.7 --tilt 12.5 --towards y"), 0) << out;
  EXPECT_TRUE(held()) << out;
  ASSERT_EQ(sh(cb + " check w.data --dry --bumper 0.01 --bumper-k 500 --mu-s 0.7 --tilt 14 --towards y"), 0) << out;
  EXPECT_FALSE(held()) << out;
  EXPECT_NE(out.find("the atoms that move (molecule IDs): 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 "
                     "22 23 24\n"), std::string::npos) << out;
}

// one column of that wall (4 atoms stacked), tilted out of its plane: with each contact's force at
// the middle of its pair (classical rigid blocks) it topples as one body about its downhill foot,
// at atan(lever / height of its centre of mass) = atan(0.0203 / 0.1018) = 11.27 degrees; with the
// forces at the masses, as the bumpers act, the friction of each bed joint (the weight above it
// times sin(theta)) acts 1 cm apart on the two atoms: a couple against the topple, which holds the
// column to 13.0 (tan = 0.0203 x 4 / (0.1018 x 4 - 0.0097 x (3 + 2 + 1)): 13.2 degrees)
TEST_F(Dry, ColumnTopplesAtItsFootOrIsHeldByTheBumpersCouples)
{
  ASSERT_EQ(sh(cb + " wall --of lego --rows 4 --columns 1 --gap 0.01 --mass 0.001 --hybrid --quiet -o c.data"), 0) << out;
  const std::string check = cb + " check c.data --dry --bumper 0.01 --bumper-k 500 --mu-s 0.7 --towards y";
  ASSERT_EQ(sh(check + " --contact-point middle --tilt 11.0"), 0) << out;
  EXPECT_TRUE(held()) << out;
  EXPECT_NE(out.find("at the middle of its pair"), std::string::npos) << out;
  ASSERT_EQ(sh(check + " --contact-point middle --tilt 11.5"), 0) << out;
  EXPECT_FALSE(held()) << out;
  EXPECT_NE(out.find("the atoms that move (molecule IDs): 1 2 3 4\n"), std::string::npos) << out;
  ASSERT_EQ(sh(check + " --tilt 13.0"), 0) << out;
  EXPECT_TRUE(held()) << out;
  EXPECT_NE(out.find("on each atom at its own mass"), std::string::npos) << out;
  ASSERT_EQ(sh(check + " --contact-point masses --tilt 13.5"), 0) << out;
  EXPECT_FALSE(held()) << out;
}

// a block on a block (4 cells wide), shifted along x: stands while its centre of mass is over the
// support (shift < b/2 = 0.04 m), not beyond (shifts of whole spacings: the scene refuses masses
// a half-spacing gap above two masses of another atom as "partly inside" it)
TEST_F(Dry, BlockOnABlockStandsWhileItsCentreIsOverTheSupport)
{
  for (double f : {0.25, 0.75}) {
    const std::string name = f < 0.5 ? "in" : "out";
    scene(name, "set --k 2000 --gap 0.01\nparallelepiped 0 0 0 --cells 4 2 1\nparallelepiped " +
                    std::to_string(f * 0.08) + " 0 0.0302 --cells 4 2 1\n");
    ASSERT_EQ(sh(cb + " check " + name + ".data --dry --bumper 0.0095 --mu-s 0.8"), 0) << out;
    EXPECT_EQ(held(), f < 0.5) << "shift " << f << " b\n" << out;
  }
}

// the rigid-block prediction for the overhang scene's built blocks (tools/validation_blocks.py
// overhang-dry: the relaxed blocks of inputs/validation_overhang.in, the top one lowered onto the
// base at each shift; doc/validation.md, Overhangs). 9 x 2 x 1 cells, an odd number (the centre
// between two columns of masses): held up to b/2, not beyond. 4 x 2 x 1, an even number (the
// centre on a column, the outermost in contact within half a spacing of b/2): held beyond b/2,
// the weight's line through that contact, until it leaves the friction cone (b/2 + 0.46 a)
TEST_F(Dry, OverhangOfTheBuiltBlocks)
{
  const std::string cbdir = cb.substr(0, cb.find_last_of('/'));
  const std::string tool = "LMP=" LMP_EXECUTABLE " PATH=" + cbdir + ":$PATH python3 " CEMENT_SOURCE_DIR
                           "/tools/validation_blocks.py overhang-dry --step 0.01 ";
  auto held_at = [&](double shift) {
    char key[64];
    std::snprintf(key, sizeof key, "DRY shift %.4f held ", shift);
    const size_t at = out.find(key);
    EXPECT_NE(at, std::string::npos) << key << "\n" << out;
    return at != std::string::npos && out.compare(at + std::strlen(key), 3, "yes") == 0;
  };
  ASSERT_EQ(sh(tool + "--lo 0.48 --hi 0.51 -- -var nx 9"), 0) << out;
  EXPECT_TRUE(held_at(0.48)) << out;
  EXPECT_TRUE(held_at(0.50)) << out;
  EXPECT_FALSE(held_at(0.51)) << out;
  ASSERT_EQ(sh(tool + "--lo 0.55 --hi 0.65 -- -var nx 4"), 0) << out;
  EXPECT_TRUE(held_at(0.55)) << out;
  EXPECT_TRUE(held_at(0.60)) << out;
  EXPECT_FALSE(held_at(0.63)) << out;
}

// the threshold against the gaps: two cubes stacked 2 mm apart; a threshold above the gap starts
// them pre-compressed (WARNING, bumpers NOT SOUND), one below the smallest gap does not
TEST_F(Dry, WarnsAboutAPreCompressingThreshold)
{
  scene("t", "cube 0 0 0 repeat 2 z\n");
  ASSERT_EQ(sh(cb + " check t.data --dry --bumper 0.003"), 0) << out;
  EXPECT_NE(out.find("WARNING: the bumper threshold 0.003 m is above every gap"), std::string::npos) << out;
  EXPECT_NE(out.find("VERDICT bumpers NOT SOUND"), std::string::npos) << out;
  EXPECT_EQ(tagged_value(out, "SCALE", "precompressed"), 4.0) << "the 4 facing pairs";
  const double gmin = tagged_value(out, "SCALE", "gap_min_m"), gmax = tagged_value(out, "SCALE", "gap_max_m");
  EXPECT_GT(gmin, 0.0015);
  EXPECT_LE(gmin, gmax);
  ASSERT_EQ(sh(cb + " check t.data --dry --bumper " + std::to_string(0.999 * gmin)), 0) << out;
  EXPECT_EQ(out.find("WARNING"), std::string::npos) << out;
  EXPECT_NE(out.find("VERDICT bumpers sound"), std::string::npos) << out;
  EXPECT_TRUE(held()) << out;
}

// the dry options and the cement ones do not mix
TEST_F(Dry, RefusesMixedOptions)
{
  scene("c", "cement 0.0205\ncube 0 0 0 repeat 2 z\n");
  EXPECT_EQ(sh(cb + " check c.data --dry --bumper 0.002"), 1);
  EXPECT_NE(out.find("--dry: c.data has"), std::string::npos) << out;
  EXPECT_EQ(sh(cb + " check c.data --cement-file " CEMENT_SOURCE_DIR "/inputs/own/own.cement --cement mortar --mu-s 0.5"), 1);
  EXPECT_NE(out.find("--mu-s is for a dry structure (--dry)"), std::string::npos) << out;
  scene("d", "cube 0 0 0\n");
  EXPECT_EQ(sh(cb + " check d.data --dry"), 1);
  EXPECT_NE(out.find("a dry structure needs --bumper L"), std::string::npos) << out;
  EXPECT_EQ(sh(cb + " check d.data --dry --bumper 0.01 --tilt 90"), 1);
  EXPECT_NE(out.find("--tilt 90 is out of range (allowed range 0 to 89.9 degrees)"), std::string::npos) << out;
  EXPECT_EQ(sh(cb + " check d.data --dry --bumper 0.01 --contact-point centre"), 1);
  EXPECT_NE(out.find("--contact-point must be 'masses' or 'middle', got 'centre'"), std::string::npos) << out;
  EXPECT_EQ(sh(cb + " check c.data --cement-file " CEMENT_SOURCE_DIR "/inputs/own/own.cement --cement mortar "
                    "--contact-point middle"), 1);
  EXPECT_NE(out.find("--contact-point is for a dry structure (--dry)"), std::string::npos) << out;
}

}    // namespace

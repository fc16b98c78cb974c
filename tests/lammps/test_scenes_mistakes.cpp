/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// A new user's mistakes with the scene scripts (doc/scenes.md, "Choices the scene scripts
// take"): each one is said, with its cause and its remedy, instead of a run that goes on silently:
// the scene's variables printed with their values and units (a mistyped -var shows), a wall whose
// cement reaches across no joint, a projectile or a falling mass that touches nothing, and the
// foundations stated (what fix ground anchors, in the SUMMARY).
#include "cement_test.h"

#include <gmock/gmock.h>

#include <string>

using namespace CementTest;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

// a scene script run as a separate lmp process, as a user runs it (its output: screen and log)
std::string run_scene(const std::string &script, const std::string &tag, const std::string &vars,
                      int *rc = nullptr)
{
  const std::string input = "variable frames index 0\nvariable out index " + scene_out(tag) +
      "\nvariable builder index " + CEMENT_BINARY_DIR + "/cement-build\n" + vars +
      "include " + source_path(script) + "\n";
  std::string out;
  const int status = run_lmp(input, out);
  if (rc) *rc = status;
  return out;
}

// a short wall: little settling per assembled row, a short strike
const std::string kShortWall = "variable asm_t_row index 0.02\nvariable asm_t_check index 0.002\n";

}    // namespace

TEST(ScenesMistakes, VariablesArePrintedWithTheirUnits)
{
  const std::string out = run_scene("inputs/fig12.in", "mistakes_vars",
                                    "variable t_strike index 0.002\nvariable sped index 3\n");
  EXPECT_THAT(out, HasSubstr("scene variables (-var NAME VALUE; LAMMPS ignores any other name):"));
  EXPECT_THAT(out, HasSubstr("mass 0.0003 kg"));
  EXPECT_THAT(out, HasSubstr("dt 1e-4 s"));
  EXPECT_THAT(out, HasSubstr("angle 90 degrees"));
  EXPECT_THAT(out, HasSubstr("bumper_k 500 N/m"));
  EXPECT_THAT(out, Not(HasSubstr("sped")));    // the typo is not one of them
}

TEST(ScenesMistakes, CementThatReachesNoJointIsAnError)
{
  int rc = 0;
  const std::string out = run_scene("inputs/fig14_hexa_wall.in", "mistakes_rmax",
                                    kShortWall + "variable cement_rmax index 0.015\n", &rc);
  EXPECT_NE(rc, 0);
  EXPECT_THAT(out, HasSubstr("WARNING: row 1 of the wall got no cement bond: cement_rmax 0.015 m is "
                             "shorter than the distance across its joints (bumper contact 0.022 m)"));
  EXPECT_THAT(out, HasSubstr("no cement bond was made: cement_rmax 0.015 m, bumper contact 0.022 m"));
  EXPECT_THAT(out, HasSubstr("ERROR: Unknown command: ERROR: no cement bond was made: cement_rmax is "
                             "shorter than the distance across every joint of the wall"));
  EXPECT_THAT(out, Not(HasSubstr("SUMMARY")));
}

TEST(ScenesMistakes, ProjectileThatMissesIsNoted)
{
  const std::string missed = run_scene("inputs/fig14_hexa_wall.in", "mistakes_miss",
                                       kShortWall + "variable hit_z index 2\nvariable t_strike index 0.08\n");
  EXPECT_THAT(missed, HasSubstr("NOTE: the projectile touched nothing in the 0.08 s of the strike"));
  EXPECT_THAT(missed, ::testing::ContainsRegex("SUMMARY scene fig14 .* broken_bonds 0 of .* projectile_hit no"));
  const std::string hit = run_scene("inputs/fig14_hexa_wall.in", "mistakes_hit",
                                    kShortWall + "variable t_strike index 0.08\n");
  EXPECT_THAT(hit, Not(HasSubstr("NOTE: the projectile touched nothing")));
  EXPECT_THAT(hit, ::testing::ContainsRegex("SUMMARY scene fig14 .* projectile_hit yes"));
  // the ghost cutoff set once covers every phase, create_bonds' widened skin included
  EXPECT_THAT(hit, Not(HasSubstr("WARNING: Communication cutoff")));
}

TEST(ScenesMistakes, FallingMassThatMissesIsNoted)
{
  const std::string missed = run_scene("inputs/own/arch.in", "mistakes_fall_miss",
                                       "variable load_x index 3\nvariable t_load index 0.02\n");
  EXPECT_THAT(missed, HasSubstr("NOTE: the falling mass touched nothing in the 0.02 s of the load"));
  EXPECT_THAT(missed, ::testing::ContainsRegex("SUMMARY scene arch load fall broken_bonds 0 .* load_hit no"));
  const std::string hit = run_scene("inputs/own/arch.in", "mistakes_fall_hit", "variable t_load index 0.05\n");
  EXPECT_THAT(hit, ::testing::ContainsRegex("SUMMARY scene arch load fall .* load_hit yes"));
}

TEST(ScenesMistakes, FoundationsSayWhatIsAnchored)
{
  // Figure 15's bottom row: 318 masses, 90 of them on the ground
  const std::string anchor = run_scene("inputs/fig15_lego_wall.in", "mistakes_anchor",
                                       kShortWall + "variable t_strike index 0.002\n");
  EXPECT_THAT(anchor, HasSubstr("foundations anchor: 318 of the 318 masses of the bottom row bound, 90 of them on the "
                                       "ground (within found_z2) and 228 above it, bound where they are"));
  EXPECT_THAT(anchor, HasSubstr("foundations anchor anchored_masses 318 of 318 anchored_on_ground 90"));
  const std::string contact = run_scene("inputs/fig15_lego_wall.in", "mistakes_contact",
                                        kShortWall + "variable t_strike index 0.002\nvariable foundations index contact\n");
  EXPECT_THAT(contact, HasSubstr("foundations contact: 90 of the 318 masses of the bottom row bound, 90 of them on the "
                                        "ground (within found_z2) and 0 above it"));
  EXPECT_THAT(contact, HasSubstr("foundations contact anchored_masses 90 of 318 anchored_on_ground 90"));
  EXPECT_THAT(contact, Not(HasSubstr("do not touch the ground")));
  int rc = 0;
  const std::string yes = run_scene("inputs/fig15_lego_wall.in", "mistakes_found_yes",
                                    kShortWall + "variable foundations index yes\n", &rc);
  EXPECT_NE(rc, 0);
  EXPECT_THAT(yes, HasSubstr("the variable foundations must be no, contact (the masses of the bottom row "
                             "that touch the ground) or anchor"));
}

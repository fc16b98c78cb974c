/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement: inputs/large_wall_scene.in on small walls, on 1 and 2
   MPI ranks: the wall settles before its cement is set, the set adds no
   force (P1), the self-weight check (compute cement/selfweight) finds it
   holds, the projectile breaks bonds near where it hits, the energy
   ledger closes; and the self-weight check on a wall that holds and one
   that does not (cemented as written, its weight comes on at once).
------------------------------------------------------------------------- */

#include "shell_run.h"

#include "gtest/gtest.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <unistd.h>

namespace {

using CementTest::run;

double summary(const std::string &out, const std::string &key)
{
  return CementTest::tagged_value(out, "SUMMARY ", key);
}

std::string summary_word(const std::string &out, const std::string &key)
{
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("SUMMARY ", 0) != 0) continue;
    std::istringstream w(line);
    for (std::string tok; w >> tok;)
      if (tok == key && (w >> tok)) return tok;
  }
  return "";
}

// the scene in a fresh folder on np ranks with the given variables; its output
std::string scene(int np, const std::string &vars)
{
  char tmpl[] = "/tmp/cement_large_wall_scene_XXXXXX";
  const std::string dir = mkdtemp(tmpl);
  std::string out;
  std::ostringstream cmd;
  cmd << "cd " << dir << " && mpirun -np " << np << " " << LMP_EXECUTABLE
      << " -nocite -log none -echo none -in " << CEMENT_SOURCE_DIR
      << "/inputs/large_wall_scene.in -var frames 0 " << vars;
  const int status = run(cmd.str(), out);
  EXPECT_EQ(status, 0) << out;
  std::string ignored;
  run("rm -rf " + dir, ignored);
  return out;
}

size_t count_of(const std::string &out, const std::string &what)
{
  size_t n = 0;
  for (size_t at = out.find(what); at != std::string::npos; at = out.find(what, at + 1)) ++n;
  return n;
}

}    // namespace

// a Lego wall of 4 rows x 8 columns (1,696 masses) settled, set, struck at (0.5, 0.7) of its
// face by 0.5 kg at 1 m/s for 50 ms
TEST(LargeWallScene, SettledSetStruckOnOneAndTwoRanks)
{
  double cement_bonds[2] = {0.0, 0.0}, broken[2] = {0.0, 0.0}, settled[2] = {0.0, 0.0};
  for (int np : {1, 2}) {
    const std::string out = scene(np, "-var rows 4 -var columns 8 -var t_strike 0.05 -var near 0.15 "
                                      "-var proj 0.5 -var speed 1");
    SCOPED_TRACE("np " + std::to_string(np));
    ASSERT_NE(out.find("SUMMARY "), std::string::npos) << out;
    // settled before the set: within settle_max, and it says so
    settled[np - 1] = summary(out, "settled_s");
    EXPECT_GT(settled[np - 1], 0.0);
    EXPECT_EQ(out.find("did not settle"), std::string::npos) << out;
    // the set check (P1): bond_style cement's report, and no force changed by the set
    EXPECT_NE(out.find("Bond cement: set "), std::string::npos) << out;
    EXPECT_LT(summary(out, "p1_df"), 1e-9);
    cement_bonds[np - 1] = summary(out, "cement_bonds");
    EXPECT_GT(cement_bonds[np - 1], 0.0);
    // it carries its own weight: the check says so, before the strike
    EXPECT_EQ(summary(out, "selfweight_fail"), 0.0);
    EXPECT_EQ(summary(out, "selfweight_sudden"), 0.0);
    EXPECT_NE(out.find("Compute cement/selfweight: "), std::string::npos) << out;
    // the strike: the projectile hit, bonds broke, nearly all of them near the impact point
    EXPECT_EQ(summary_word(out, "projectile_hit"), "yes");
    broken[np - 1] = summary(out, "broken_bonds");
    EXPECT_GT(broken[np - 1], 0.0);
    // (within 0.15 m of the impact point, as the masses were at the release)
    EXPECT_GT(summary(out, "near_impact_fraction"), 0.9);
    EXPECT_GE(summary(out, "fragments"), 1.0);
    // the energy ledger closes (relative to the projectile's energy)
    EXPECT_GE(summary(out, "energy_error"), 0.0);
    EXPECT_LT(summary(out, "energy_error"), 1e-2);
    // the ghost cutoff is set once for every phase: LAMMPS never adjusts it
    EXPECT_EQ(count_of(out, "Communication cutoff adjusted"), 0u) << out;
  }
  // the same wall on 1 and 2 ranks: settled at the same time, the same cement, about the same
  // breaks (the strike's trajectories part by rounding only)
  EXPECT_EQ(settled[0], settled[1]);
  EXPECT_EQ(cement_bonds[0], cement_bonds[1]);
  EXPECT_NEAR(broken[0], broken[1], 0.05 * broken[0]);
}

// fix balance during the strike (2 ranks, the cuts moved every 100 steps) changes nothing in the
// outcome: the same breaks, fragments and ledger as without it
TEST(LargeWallScene, FixBalanceChangesNothing)
{
  const std::string vars = "-var rows 4 -var columns 8 -var t_strike 0.05 -var near 0.15 -var proj 0.5 ";
  const std::string plain = scene(2, vars);
  const std::string balanced = scene(2, vars + "-var balance 100");
  for (const char *key : {"broken_bonds", "fragments", "largest_kg", "cement_bonds", "near_impact_fraction"})
    EXPECT_EQ(summary(plain, key), summary(balanced, key)) << key;
  EXPECT_NEAR(summary(plain, "energy_error"), summary(balanced, "energy_error"), 1e-6);
}

// the self-weight check on walls cemented as written (no settling: the weight comes on the
// cement at once, as the exact-geometry shortcut of inputs/scene_wall.in does): a low wall holds
// (no warning, no break while it stands), a tall one does not (the warning, with its count,
// comes at the set, before its first break; then it loses bonds standing)
TEST(LargeWallScene, SelfWeightCheckHoldsAndFails)
{
  for (int np : {1, 2}) {
    SCOPED_TRACE("np " + std::to_string(np));
    const std::string low =
        scene(np, "-var rows 2 -var columns 3 -var construction written -var speed 0 -var t_strike 0.3");
    EXPECT_EQ(summary(low, "selfweight_fail"), 0.0);
    EXPECT_EQ(summary(low, "selfweight_sudden"), 0.0);
    EXPECT_EQ(low.find("cannot carry its own weight"), std::string::npos) << low;
    EXPECT_EQ(summary(low, "broken_bonds"), 0.0);

    const std::string tall = scene(np, "-var rows 12 -var columns 2 -var construction written "
                                       "-var speed 0 -var t_strike 0.3");
    const size_t warned = tall.find("cannot carry its own weight");
    ASSERT_NE(warned, std::string::npos) << tall;
    EXPECT_GT(summary(tall, "selfweight_fail") + summary(tall, "selfweight_sudden"), 0.0);
    // before its first break: the warning comes before the standing run's first thermo line
    EXPECT_LT(warned, tall.find("v_nfrag")) << tall;
    EXPECT_GT(summary(tall, "broken_bonds"), 0.0);
  }
}

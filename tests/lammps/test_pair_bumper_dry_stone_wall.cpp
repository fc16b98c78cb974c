/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// The dry-stone wall: inputs/dry_stone_wall.in, the Lego wall of Figure 15 without
// cement, held by its weight and the dry friction of pair_style bumper between the masses of its
// blocks. It stands under gravity; the same wall on ice (no friction between the blocks)
// collapses; struck like Figure 15, blocks are knocked off and stop. Outcomes from the script's
// own measures (doc/scenes.md, "The dry-stone wall").
#include "cement_test.h"

#include <cstdio>
#include <string>

using namespace CementTest;

namespace {

struct DryWall {
  double settle_max = -1, settle_drop = 0, moved = -1, fallen = -1, travel_max = -1;
  double vmax = -1, friction = -1, broken = -1;
};

DryWall run_dry_wall(const std::string &tag, const std::string &extra)
{
  auto *lmp = run_input_scene("inputs/dry_stone_wall.in", tag, extra);
  DryWall w;
  w.settle_max = equal(lmp, "v_settle_max");
  w.settle_drop = equal(lmp, "v_settle_drop");
  w.moved = equal(lmp, "v_nmoved");
  w.fallen = equal(lmp, "v_nfallen");
  w.travel_max = equal(lmp, "v_hmax");
  w.vmax = equal(lmp, "v_vmax");
  w.friction = equal(lmp, "c_lg_diss[5]");
  w.broken = equal(lmp, "c_nb");
  delete lmp;
  std::fprintf(stderr,
               "%s: settled max %.4g m (drop %.4g m), blocks moved %g fallen %g, travel max %.4g m, "
               "fastest block %.4g m/s, friction %.4g J\n",
               tag.c_str(), w.settle_max, w.settle_drop, w.moved, w.fallen, w.travel_max, w.vmax,
               w.friction);
  return w;
}

}    // namespace

TEST(DryStoneWall, StandsByFrictionAndCollapsesOnIce)
{
  const DryWall dry = run_dry_wall("dry_still", "variable speed index 0\nvariable t_strike index 0.2");
  EXPECT_LT(dry.settle_max, 0.005);    // measured 2.2 mm: the blocks settle onto each other
  EXPECT_EQ(dry.moved, 0.0);
  EXPECT_EQ(dry.fallen, 0.0);
  EXPECT_LT(dry.vmax, 0.1);
  EXPECT_EQ(dry.broken, 0.0);    // no cement to break
  // the control: the same wall with frictionless bumpers between its blocks does not stand
  const DryWall ice = run_dry_wall(
      "dry_ice", "variable speed index 0\nvariable t_strike index 0.2\nvariable bumper_mu_s index 0");
  EXPECT_GT(ice.settle_max, 0.03);
  EXPECT_GE(ice.fallen, 4.0);
  EXPECT_EQ(ice.friction, 0.0);
}

TEST(DryStoneWall, StruckLikeFigure15)
{
  const DryWall w = run_dry_wall("dry_struck", "variable t_strike index 0.6");
  EXPECT_GE(w.moved, 2.0);
  EXPECT_GE(w.fallen, 1.0);
  EXPECT_GT(w.friction, 0.0);
  EXPECT_LT(w.moved, 24.0);    // not the whole wall
}

/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// The paper's walls (Luciani & Godard 1997, Figures 14 and 15): the full scripts
// inputs/fig14_hexa_wall.in and inputs/fig15_lego_wall.in (both through inputs/scene_wall.in)
// run in the LAMMPS library; the outcomes are measured and asserted: Figure 14 (hexa wall, no
// foundations, frictionless ground) slides and rotates about the vertical on impact, and stands
// still without the impact; Figure 15 (Lego wall, foundations, dry friction) keeps its bottom
// row in place while blocks of the upper rows are knocked off, and the fallen blocks slow down.
// Both scripts build their walls by assembly by default (doc/scenes.md, "The walls"); the
// paper's outcomes over an ensemble of strikes are tools/scene_outcome.py's.
#include "cement_test.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace CementTest;

namespace {

struct Wall {
  double slide = 0, yaw = 0, bottom_move = 0, vmax_end = 0, vmax_peak = 0, fragments = 0;
  double broken = 0, cement_bonds = 0, p1_df = -1;
  double t_last_piece = -1;    // when the number of pieces reached its final value (s)
  double t_stop = -1;          // from then on every upper atom is slower than 0.05 m/s (s)
};

Wall run_wall(const std::string &script, const std::string &tag, const std::string &extra = "")
{
  const std::string out = scene_out(tag);
  auto *lmp = run_input_scene(script, tag, extra);
  Wall w;
  w.slide = equal(lmp, "v_slide");
  w.yaw = equal(lmp, "v_yaw");
  w.bottom_move = equal(lmp, "v_bmove");
  w.vmax_end = equal(lmp, "v_vmax");
  w.fragments = equal(lmp, "v_nfrag");
  w.broken = equal(lmp, "c_nb");
  w.cement_bonds = equal(lmp, "v_cement_bonds");
  // P1, the largest change of a force when the cement sets: every row's set of the assembled
  // wall (v_asm_p1_df, inputs/wall_assembly.in), the written wall's one set (v_p1_df; in an
  // assembled wall that one compares the forces of its last settling step, taken at the half-step
  // velocities, with the same positions at the full-step ones: the damping's share, ~5e-7 N)
  w.p1_df = equal(lmp, "is_defined(variable,asm_p1_df)") > 0 ? equal(lmp, "v_asm_p1_df")
                                                             : equal(lmp, "v_p1_df");
  delete lmp;
  // the largest centre-of-mass speed of an upper atom over the run (history column 8)
  std::ifstream in(out + "/history.txt");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::vector<double> v(8);
    for (auto &x : v) s >> x;
    if (!s) continue;
    w.vmax_peak = std::max(w.vmax_peak, v[7]);
    if (v[2] != w.fragments) w.t_last_piece = -1;
    else if (w.t_last_piece < 0) w.t_last_piece = v[0];
    if (v[7] >= 0.05) w.t_stop = -1;
    else if (w.t_stop < 0) w.t_stop = v[0];
  }
  std::printf("%s: slide %g m, yaw %g deg, bottom row %g m, fastest atom %g (peak %g) m/s, "
              "fragments %g (final from %g s), broken %g of %g, slower than 0.05 m/s from %g s\n",
              tag.c_str(), w.slide, w.yaw, w.bottom_move, w.vmax_end, w.vmax_peak, w.fragments,
              w.t_last_piece, w.broken, w.cement_bonds, w.t_stop);
  return w;
}

}    // namespace

TEST(ScenesWalls, Figure14HexaWallSlidesAndRotates)
{
  // without the projectile the wall stands: nothing moves, nothing breaks
  const auto still = run_wall("inputs/fig14_hexa_wall.in", "fig14_still",
                              "variable speed index 0\nvariable t_strike index 0.2");
  EXPECT_LT(still.p1_df, 1e-12);               // P1: the cement sets without a force
  EXPECT_EQ(still.broken, 0.0);
  EXPECT_LT(std::fabs(still.slide), 1e-4);
  EXPECT_LT(std::fabs(still.yaw), 0.1);
  // struck: it slides (no friction holds it) and turns about the vertical
  const auto hit = run_wall("inputs/fig14_hexa_wall.in", "fig14");
  EXPECT_GT(hit.cement_bonds, 1000.0);         // 1328 (assembled)
  EXPECT_GT(hit.slide, 0.05);                  // m, along the projectile's flight (0.14)
  EXPECT_GT(std::fabs(hit.yaw), 20.0);         // degrees (27)
  EXPECT_GT(hit.bottom_move, 0.05);            // the bottom row is not held
}

TEST(ScenesWalls, Figure15LegoWallBottomRowHolds)
{
  const auto w = run_wall("inputs/fig15_lego_wall.in", "fig15");
  EXPECT_GT(w.cement_bonds, 1000.0);
  EXPECT_LT(w.p1_df, 1e-12);
  EXPECT_LT(w.bottom_move, 1e-3);              // the foundations hold the bottom row
  EXPECT_GE(w.fragments, 8.0);                 // the upper rows come apart into blocks (15)
  EXPECT_GT(w.broken, 0.5 * w.cement_bonds);   // 2776 of 2964
  // the fallen blocks stop soon after touching the ground (dry friction, damped links)
  EXPECT_GT(w.vmax_peak, 1.0);                 // m/s (1.96)
  EXPECT_LT(w.vmax_end, 0.01);                 // m/s, at the end (1.5 s; 1.2e-4)
  ASSERT_GT(w.t_stop, 0.0);
  EXPECT_LT(w.t_stop - w.t_last_piece, 0.5);   // s, from the last fall to rest (0.36)
}

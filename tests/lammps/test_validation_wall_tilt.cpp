/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// Masonry validation, the dry-stone wall on a tilting table (doc/validation.md, section 3): one
// column of the stacked wall of inputs/validation_wall_tilt.in (4 Lego atoms, each one rigid
// body; bumpers 500 N/m, friction 0.7), tilted out of its plane. A rigid-block analysis of the
// settled column has it topple as one body about its downhill foot at tan(theta) = lever /
// height of its centre of mass (the scene's rigid_topple_deg, 11.35 degrees); the run must stand
// held 0.4 degree below it and fall held 0.4 degree above it (measured: stands at 11.20, falls
// at 11.25), and the steady tilt at 1 degree/s let go within [-0.2, +0.8] degree of it (the
// column takes about 0.4 s to fall 3 cm once past its limit: measured 11.82), its top block
// first, toppling (moved sideways, not down). The column stands for the whole wall: its six
// columns give the same angles to the third decimal (doc/validation.md).
#include "cement_test.h"

#include <cstdio>
#include <string>

using namespace CementTest;

namespace {

const std::string COLUMN = "variable atoms index rigid\n"
                           "variable columns index 1\n"
                           "variable dt index 2e-4\n"
                           "variable rate_fast index 2\n"
                           "variable theta_slow index 9\n";

struct Tilt {
  double angle = -1, rigid = -1, moved = 0, d_half = 0, d_end = 0, top_sideways = 0, top_down = 0;
};

Tilt run_wall_tilt(const std::string &tag, const std::string &presets)
{
  auto *lmp = run_input_scene("inputs/validation_wall_tilt.in", tag, COLUMN + presets);
  Tilt t;
  t.angle = equal(lmp, "v_theta_end");
  t.rigid = equal(lmp, "v_topple_rigid");
  t.moved = equal(lmp, "v_nmoved");
  t.d_half = equal(lmp, "v_d_half");
  t.d_end = equal(lmp, "v_dmax");
  t.top_sideways = equal(lmp, "v_dxy[4]");
  t.top_down = -equal(lmp, "v_dz[4]");
  delete lmp;
  std::fprintf(stderr, "%s: %.3f deg, rigid-block topple %.3f deg, %g blocks moved, top block %.4f m sideways, "
               "%.4f m down; held: largest move %.4f m half-way, %.4f m at the end\n",
               tag.c_str(), t.angle, t.rigid, t.moved, t.top_sideways, t.top_down, t.d_half, t.d_end);
  return t;
}

}    // namespace

TEST(ValidationWallTilt, RigidColumnLetsGoAtTheRigidBlockTopple)
{
  const Tilt t = run_wall_tilt("wall_tilt_column", "");
  ASSERT_GT(t.moved, 0.5) << "a block moved 3 cm before theta_max";
  EXPECT_NEAR(t.rigid, 11.35, 0.1) << "the settled column's lever and height (doc/validation.md)";
  EXPECT_GT(t.angle, t.rigid - 0.2);
  EXPECT_LT(t.angle, t.rigid + 0.8);
  EXPECT_GT(t.top_sideways, 0.03) << "the top block moved first";
  EXPECT_LT(t.top_down, 0.005) << "it toppled (it did not drop)";

  const std::string hold = "variable t_hold index 2\nvariable theta_hold index ";
  char below[32], above[32];
  std::snprintf(below, sizeof below, "%.3f", t.rigid - 0.4);
  std::snprintf(above, sizeof above, "%.3f", t.rigid + 0.4);
  const Tilt s = run_wall_tilt("wall_hold_below", hold + below);
  EXPECT_LT(s.moved, 0.5) << "stands held at " << below << " degrees";
  EXPECT_LT(s.d_end, 0.01) << "leans by millimetres";
  EXPECT_NEAR(s.d_end, s.d_half, 0.001) << "and no longer moves in the second second";
  const Tilt f = run_wall_tilt("wall_hold_above", hold + above);
  EXPECT_GT(f.moved, 0.5) << "falls held at " << above << " degrees";
}

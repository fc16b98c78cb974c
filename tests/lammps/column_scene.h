/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   The column scene of the paper's Figures 11-13 (inputs/column.in) as the
   tests run it and the outcomes they assert, shared by the serial test
   (test_scenes.cpp) and the 2-rank one (mpi_scenes.cpp).
------------------------------------------------------------------------- */

#ifndef CEMENT_TEST_COLUMN_SCENE_H
#define CEMENT_TEST_COLUMN_SCENE_H

#include "cement_test.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

namespace CementTest {

struct Outcome {
  double fragments = -1, broken = -1, cement_bonds = -1, blocks = -1;
  double broken_before_impact = -1;    // broken cement bonds 0.2 s after the release
  double p1_df = -1;                   // largest force change when the cement sets
};

// broken cement bonds at time t (s) from the history file the scene writes (fix print)
inline double broken_at(const std::string &history, double t)
{
  std::ifstream in(history);
  std::string line;
  double best = -1, tbest = 1e30;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    double time, nb, nf;
    if (!(s >> time >> nb >> nf)) continue;
    if (std::fabs(time - t) < tbest) {
      tbest = std::fabs(time - t);
      best = nb;
    }
  }
  return best;
}

inline Outcome run_column(const std::string &cement, const std::string &dt, const std::string &tag)
{
  const std::string run = tag + "_" + cement;
  auto *lmp = run_input_scene("inputs/column.in", run,
                              "variable cement index " + cement + "\nvariable dt index " + dt);
  Outcome o;
  o.fragments = equal(lmp, "v_nfrag");
  o.broken = equal(lmp, "c_nb");
  o.cement_bonds = equal(lmp, "v_cement_bonds");
  o.blocks = equal(lmp, "v_blocks");
  o.p1_df = equal(lmp, "v_p1_df");
  delete lmp;
  o.broken_before_impact = broken_at(scene_out(run) + "/history.txt", 0.2);
  return o;
}

// the three outcomes of the paper, and their order
inline void expect_paper_outcomes(const Outcome &f11, const Outcome &f12, const Outcome &f13,
                           const std::string &what)
{
  for (const auto *o : {&f11, &f12, &f13}) {
    EXPECT_GT(o->cement_bonds, 100.0) << what;           // ~27 cement bonds per interface
    EXPECT_EQ(o->broken_before_impact, 0.0) << what;     // it holds its own weight
    EXPECT_LT(o->p1_df, 1e-12) << what;                  // P1: the set adds no force
  }
  // Figure 11: the column deforms and resists: one piece, (nearly) no bond broken (measured: 6
  // of the ceiling's 47 bonds, 3.9 % of 155)
  EXPECT_EQ(f11.fragments, 1.0) << what;
  EXPECT_LT(f11.broken, 0.05 * f11.cement_bonds) << what;
  // Figure 12: about 3 pieces, each of several atoms (measured: 3, of 2, 2 and 1 atoms)
  EXPECT_GE(f12.fragments, 2.0) << what;
  EXPECT_LE(f12.fragments, 4.0) << what;
  EXPECT_LT(f12.fragments, f12.blocks) << what;
  // Figure 13: more pieces than Figure 12, down to a mix of single atoms and whole parts
  // (measured: 4, of 2, 1, 1 and 1 atoms: the landing splits one part of 2 and keeps the other)
  EXPECT_GE(f13.fragments, f13.blocks - 1.0) << what;
  EXPECT_LT(f13.fragments, f13.blocks) << what;    // some parts stay whole
  // the order: the weaker the cement, the more pieces; Figures 12 and 13 break the same two
  // interfaces at the impact (the hit atom's, 2-3 and 3-4) and a similar number of bonds in all
  // (measured 84-92 and 90-92 of 155), so only Figure 11's count is compared
  EXPECT_LT(f11.fragments, f12.fragments) << what;
  EXPECT_LT(f12.fragments, f13.fragments) << what;
  EXPECT_LT(f11.broken, f12.broken) << what;
  EXPECT_LT(f11.broken, f13.broken) << what;
}

}    // namespace CementTest

#endif

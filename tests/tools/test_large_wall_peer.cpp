/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement: inputs/large_wall_scene.in's restart and its peer. The
   cemented wall written to a restart file before the strike (-var restart)
   and the strike resumed from it (-var resume) give the same breaks,
   fragments and positions as the run that wrote it, on 1 and 2 MPI ranks;
   the same wall with LAMMPS's BPM styles (-var peer bpm) is set, struck,
   and breaks its bonds near the impact, its break count the same as BPM's
   own break records.
------------------------------------------------------------------------- */

#include "shell_run.h"

#include "gtest/gtest.h"

#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <unistd.h>

namespace {

using CementTest::run;

double summary(const std::string &out, const std::string &key)
{
  return CementTest::tagged_value(out, "SUMMARY ", key);
}

// a fresh folder for the runs of one test
std::string fresh_dir()
{
  char tmpl[] = "/tmp/cement_large_wall_peer_XXXXXX";
  return mkdtemp(tmpl);
}

// the scene in folder dir on np ranks with the given variables; its output and exit status
std::string scene(const std::string &dir, int np, const std::string &vars, int *status = nullptr)
{
  std::string out;
  std::ostringstream cmd;
  cmd << "cd " << dir << " && mpirun -np " << np << " " << LMP_EXECUTABLE
      << " -nocite -log none -echo none -in " << CEMENT_SOURCE_DIR
      << "/inputs/large_wall_scene.in -var frames 0 " << vars << " 2>&1";
  const int rc = run(cmd.str(), out);
  if (status)
    *status = rc;
  else
    EXPECT_EQ(rc, 0) << out;
  return out;
}

// id -> x, y, z of a text dump of the scene (columns id mol type mass x y z ...)
std::map<long, std::array<double, 3>> positions(const std::string &file)
{
  std::map<long, std::array<double, 3>> xyz;
  std::ifstream in(file);
  bool atoms = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("ITEM: ATOMS", 0) == 0) {
      atoms = true;
      continue;
    }
    if (!atoms || line.empty()) continue;
    std::istringstream w(line);
    long id = 0, mol = 0, type = 0;
    double mass = 0.0, x = 0.0, y = 0.0, z = 0.0;
    if (w >> id >> mol >> type >> mass >> x >> y >> z) xyz[id] = {x, y, z};
  }
  return xyz;
}

// the records of a dump local: the sum of its NUMBER OF ENTRIES
long entries(const std::string &file)
{
  std::ifstream in(file);
  long n = 0;
  for (std::string line; std::getline(in, line);)
    if (line == "ITEM: NUMBER OF ENTRIES" && std::getline(in, line)) n += std::atol(line.c_str());
  return n;
}

const char *SMALL_WALL = "-var rows 4 -var columns 8 -var t_strike 0.05 -var near 0.15 -var proj 0.5 ";

}    // namespace

// the strike resumed from the restart file written before it: the same SUMMARY line (breaks,
// fragments, break times, ledger), the same break records, the same positions at the end
TEST(LargeWallPeer, ResumedStrikeIsTheStraightRun)
{
  for (int np : {1, 2}) {
    SCOPED_TRACE("np " + std::to_string(np));
    const std::string dir = fresh_dir();
    const std::string straight = scene(dir, np, std::string(SMALL_WALL) + "-var restart set.restart -var out a");
    ASSERT_NE(straight.find("SUMMARY "), std::string::npos) << straight;
    EXPECT_NE(straight.find("restart: set.restart written"), std::string::npos) << straight;
    const std::string resumed = scene(dir, np, std::string(SMALL_WALL) + "-var resume set.restart -var out b");
    ASSERT_NE(resumed.find("SUMMARY "), std::string::npos) << resumed;
    EXPECT_NE(resumed.find("resumed from set.restart: 1696 masses"), std::string::npos) << resumed;
    // the resumed run neither settles nor sets the cement: it reads them
    EXPECT_EQ(resumed.find("Bond cement: set "), std::string::npos) << resumed;
    EXPECT_GT(summary(straight, "broken_bonds"), 0.0);
    for (const char *key : {"broken_bonds", "fragments", "largest_kg", "near_impact_fraction",
                            "cement_bonds", "settled_s", "selfweight_fail", "selfweight_ratio",
                            "t_first_s", "t50_s", "t90_s", "dissipated_J"})
      EXPECT_EQ(summary(straight, key), summary(resumed, key)) << key;
    EXPECT_NEAR(summary(straight, "energy_error"), summary(resumed, "energy_error"), 1e-9);
    EXPECT_EQ(entries(dir + "/a/breaks.dump"), entries(dir + "/b/breaks.dump"));
    EXPECT_GT(entries(dir + "/a/breaks.dump"), 0);
    const auto xa = positions(dir + "/a/wall.end.dump"), xb = positions(dir + "/b/wall.end.dump");
    ASSERT_EQ(xa.size(), 1697u);    // the wall's masses and the projectile
    ASSERT_EQ(xa.size(), xb.size());
    double worst = 0.0;
    for (const auto &[id, x] : xa) {
      const auto it = xb.find(id);
      ASSERT_NE(it, xb.end()) << "atom " << id;
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(x[c] - it->second[c]));
    }
    // relative to the wall's length, 0.73 m
    EXPECT_LT(worst / 0.73, 1e-9);
    std::string ignored;
    run("rm -rf " + dir, ignored);
  }
}

// bad input: a resume file that is not there, restart and resume together, the peer with the
// cement's self-weight check
TEST(LargeWallPeer, BadInputIsAnError)
{
  const std::string dir = fresh_dir();
  int status = 0;
  std::string out = scene(dir, 1, "-var resume nothing.restart", &status);
  EXPECT_NE(status, 0);
  EXPECT_NE(out.find("no restart file nothing.restart"), std::string::npos) << out;
  out = scene(dir, 1, "-var resume a.restart -var restart b.restart", &status);
  EXPECT_NE(status, 0);
  EXPECT_NE(out.find("give the variable restart or resume, not both"), std::string::npos) << out;
  out = scene(dir, 1, "-var peer bpm", &status);
  EXPECT_NE(status, 0);
  EXPECT_NE(out.find("give -var selfweight no"), std::string::npos) << out;
  out = scene(dir, 1, "-var peer cement", &status);
  EXPECT_NE(status, 0);
  EXPECT_NE(out.find("the variable peer must be none or bpm"), std::string::npos) << out;
  std::string ignored;
  run("rm -rf " + dir, ignored);
}

// the peer: bond and pair bpm/spring in place of cement and bumper on the same wall, struck as
// the cement wall is, on 1 and 2 ranks: bonds break, nearly all near the impact, as many as
// BPM's own records
TEST(LargeWallPeer, BpmPeerBreaksNearTheImpact)
{
  double broken[2] = {0.0, 0.0};
  for (int np : {1, 2}) {
    SCOPED_TRACE("np " + std::to_string(np));
    const std::string dir = fresh_dir();
    const std::string out = scene(dir, np, std::string(SMALL_WALL) + "-var peer bpm -var selfweight no");
    ASSERT_NE(out.find("SUMMARY "), std::string::npos) << out;
    EXPECT_NE(out.find("SUMMARY scene large_wall_scene peer bpm "), std::string::npos) << out;
    // BPM's styles, not the cement's: no set report, no ledger
    EXPECT_EQ(out.find("Bond cement: set "), std::string::npos) << out;
    EXPECT_EQ(summary(out, "energy_error"), -1.0);
    EXPECT_GT(summary(out, "cement_bonds"), 3000.0);
    EXPECT_LT(summary(out, "p1_df"), 1e-9);
    EXPECT_NE(out.find("projectile_hit yes"), std::string::npos) << out;
    broken[np - 1] = summary(out, "broken_bonds");
    EXPECT_GT(broken[np - 1], 10.0);
    EXPECT_GT(summary(out, "near_impact_fraction"), 0.9);
    EXPECT_GE(summary(out, "fragments"), 1.0);
    // BPM's own records (bond bpm/spring store/local): one per broken bond
    EXPECT_EQ(static_cast<double>(entries(dir + "/large_wall_scene/breaks.dump")), broken[np - 1]);
    std::string ignored;
    run("rm -rf " + dir, ignored);
  }
  // about the same breaks on 1 and 2 ranks (the trajectories part by rounding only)
  EXPECT_NEAR(broken[0], broken[1], 0.05 * broken[0]);
}

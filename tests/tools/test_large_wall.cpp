/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement: inputs/large_wall.in at a small size (10,600 masses), on
   1 and 2 MPI ranks: the wall is built in LAMMPS from the molecule
   template (create_atoms mol on a lattice, create_bonds many for the
   cement). Counts against the geometry, energy at rest, and the committed
   template is what cement-build writes today.
------------------------------------------------------------------------- */

#include "shell_run.h"

#include "gtest/gtest.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace {

using CementTest::run;

double value(const std::string &out, const std::string &key)
{
  return CementTest::tagged_value(out, "LARGE_WALL ", key);
}

// the file without its comment lines
std::string body(const std::string &path)
{
  std::ifstream in(path);
  std::string line, out;
  while (std::getline(in, line))
    if (line.rfind("#", 0) != 0) out += line + "\n";
  return out;
}

}    // namespace

TEST(LargeWall, TemplateIsCurrent)
{
  char tmpl[] = "/tmp/cement_large_wall_XXXXXX";
  const std::string dir = mkdtemp(tmpl);
  std::string out;
  ASSERT_EQ(run(std::string(CEMENT_BUILD_EXE) + " lego --format molecule --hybrid --quiet -o " + dir +
                    "/lego.mol", out), 0) << out;
  const std::string src = std::string(CEMENT_SOURCE_DIR) + "/inputs/atoms/lego.mol";
  EXPECT_EQ(body(dir + "/lego.mol"), body(src)) << "regenerate " << src;
  EXPECT_EQ(body(dir + "/lego.mol.coeffs"), body(src + ".coeffs")) << "regenerate " << src;
  // and the single atoms read by inputs/atom_vibrate.in
  for (const char *atom : {"cube", "parallelepiped", "lego", "hexagonal-compact", "hexagonal-stackable",
                           "triple-hexagonal", "slat", "helix"}) {
    ASSERT_EQ(run(std::string(CEMENT_BUILD_EXE) + " " + atom + " --quiet -o " + dir + "/" + atom + ".data", out), 0);
    const std::string s = std::string(CEMENT_SOURCE_DIR) + "/inputs/atoms/" + atom + ".data";
    EXPECT_EQ(body(dir + "/" + atom + ".data"), body(s)) << "regenerate " << s;
    EXPECT_EQ(body(dir + "/" + atom + ".data.coeffs"), body(s + ".coeffs")) << "regenerate " << s;
  }
}

// inputs/atom_vibrate.in: a struck atom rings down back to its shape (energy above the prestress
// back to ~0), for a cubic, a hexagonal and the flat atom
TEST(AtomVibrate, StruckAtomReturnsToItsShape)
{
  for (const char *atom : {"cube", "triple-hexagonal", "slat"}) {
    std::string out;
    std::ostringstream cmd;
    cmd << "cd /tmp && " << LMP_EXECUTABLE << " -nocite -log none -echo none -in " << CEMENT_SOURCE_DIR
        << "/inputs/atom_vibrate.in -var dir " << CEMENT_SOURCE_DIR << "/inputs/atoms -var atom " << atom;
    ASSERT_EQ(run(cmd.str(), out), 0) << out;
    std::istringstream in(out);
    std::string line, tok;
    double strike = NAN, final = NAN, ke = NAN;
    while (std::getline(in, line))
      if (line.rfind("ATOM_VIBRATE ", 0) == 0) {
        std::istringstream w(line);
        while (w >> tok) {
          if (tok == "excess_after_strike") w >> strike;
          else if (tok == "excess_final") w >> final;
          else if (tok == "ke_strike") w >> ke;
        }
      }
    ASSERT_FALSE(std::isnan(strike)) << out;
    EXPECT_GT(strike, 0.1 * ke) << atom;          // the strike did deform it
    EXPECT_LT(final, 1e-3 * strike) << atom;     // and it came back
  }
}

TEST(LargeWall, SmallWallOnOneAndTwoRanks)
{
  const int nx = 10, ny = 2, nz = 10, nmol = nx * ny * nz;
  double cement_energy[2] = {0.0, 0.0};
  for (int np : {1, 2}) {
    std::string out;
    std::ostringstream cmd;
    cmd << "cd /tmp && mpirun -np " << np << " " << LMP_EXECUTABLE
        << " -nocite -log none -echo none -in " << CEMENT_SOURCE_DIR << "/inputs/large_wall.in"
        << " -var dir " << CEMENT_SOURCE_DIR << "/inputs/atoms -var nx " << nx << " -var ny " << ny
        << " -var nz " << nz;
    ASSERT_EQ(run(cmd.str(), out), 0) << out;
    // no warning (ghost cutoff, lost atoms, ...) but the one of a run 0 without an integrator
    std::istringstream lines(out);
    for (std::string l; std::getline(lines, l);)
      if (l.find("WARNING") != std::string::npos)
        EXPECT_NE(l.find("No fixes with time integration"), std::string::npos) << l;
    EXPECT_EQ(value(out, "masses"), 53 * nmol);
    EXPECT_EQ(value(out, "molecules"), nmol);
    EXPECT_EQ(value(out, "links"), 192 * nmol);
    // one cement bond per pair of facing masses: 3 x 3 on the x faces (2 x 2 cells), 5 x 3 on
    // the y faces (4 x 2) and on the top / bottom faces (4 x 2)
    const int faces_x = (nx - 1) * ny * nz, faces_y = nx * (ny - 1) * nz, faces_z = nx * ny * (nz - 1);
    EXPECT_EQ(value(out, "cement"), 9 * faces_x + 15 * faces_y + 15 * faces_z);
    // at rest: the links hold only the prestress, the new cement bonds sit at their rest length
    // (no force) and hold their bound energy (negative: k2 z2^2/4 - k3 z3^2/4 to break each)
    EXPECT_NEAR(value(out, "elinks"), value(out, "prestress"), 1e-9 * value(out, "prestress"));
    EXPECT_LT(value(out, "fmax"), 1e-9);
    EXPECT_LT(value(out, "ecement"), 0.0);
    cement_energy[np - 1] = value(out, "ecement");
  }
  EXPECT_NEAR(cement_energy[0], cement_energy[1], 1e-9 * std::abs(cement_energy[0]));
}

// inputs/atom_drop.in: a tilted atom dropped on fix ground comes to rest on the ground with its
// shape (the elastic energy above the prestress is only the small sag of a block in gravity)
TEST(AtomDrop, DroppedAtomComesToRest)
{
  for (const char *atom : {"cube", "triple-hexagonal"}) {
    std::string out;
    std::ostringstream cmd;
    cmd << "cd /tmp && " << LMP_EXECUTABLE << " -nocite -log none -echo none -in " << CEMENT_SOURCE_DIR
        << "/inputs/atom_drop.in -var dir " << CEMENT_SOURCE_DIR << "/inputs/atoms -var atom " << atom;
    ASSERT_EQ(run(cmd.str(), out), 0) << out;
    std::istringstream in(out);
    std::string line, tok;
    double still = NAN, ke = NAN, zlow = NAN, excess = NAN, prestress = NAN;
    while (std::getline(in, line))
      if (line.rfind("ATOM_DROP ", 0) == 0) {
        std::istringstream w(line);
        while (w >> tok) {
          if (tok == "first_still_time") w >> still;
          else if (tok == "ke_final") w >> ke;
          else if (tok == "zlow_final") w >> zlow;
          else if (tok == "excess_final") w >> excess;
          else if (tok == "prestress") w >> prestress;
        }
      }
    ASSERT_FALSE(std::isnan(prestress)) << out;
    EXPECT_GT(still, 0.0) << atom;                 // it came to rest within the 3 s
    EXPECT_LT(ke, 1e-6) << atom;
    EXPECT_LT(zlow, 0.0) << atom;                  // resting on the ground: a small penetration
    EXPECT_GT(zlow, -1e-4) << atom;
    EXPECT_GE(excess, 0.0) << atom;
    EXPECT_LT(excess, 0.25 * prestress) << atom;
  }
}

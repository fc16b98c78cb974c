/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// Walls built by physical assembly (inputs/wall_assembly.in through
// inputs/scene_wall.in -var construction assembled): a small Lego wall (2 rows x 3 atoms) is
// built row by row, each row settling on bumpers and the ground before its cement is set; then
// it stands 0.2 s under gravity without the projectile. Asserted: no cement bond breaks (1 and 2
// ranks), the set check reports no pair that will not hold at any set, the set changes no force
// and moves nothing (P1: the motion over 0.02 s after the last set is no larger than before it),
// and the rest lengths are the settled distances (P2: from the data file's Cement Bonds section,
// against the distances of the atoms written with them; the gap is the assembly's 1 cm, not the
// written geometry's 2 mm).
#include "cement_test.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

using namespace CementTest;

namespace {

std::string assembled_wall_input(const std::string &tag,
                                 const std::string &script = "inputs/fig15_lego_wall.in")
{
  const std::string out = std::string(CEMENT_BINARY_DIR) + "/tests/scenes_out/" + tag;
  return "variable out index " + out + "\nvariable builder index " + CEMENT_BINARY_DIR +
         "/cement-build\nvariable frames index 0\nvariable construction index assembled\n"
         "variable rows index 2\nvariable columns index 3\nvariable speed index 0\n"
         "variable t_strike index 0.2\nshell cd " + source_path("") +
         "\ninclude " + script + "\nwrite_data " + out + "/standing.data nocoeff\n";
}

// the number after `key ` in the SUMMARY line
double summary_value(const std::string &output, const std::string &key)
{
  const auto pos = output.find("SUMMARY scene");
  if (pos == std::string::npos) return NAN;
  const std::string line = output.substr(pos, output.find('\n', pos) - pos);
  const auto k = line.find(" " + key + " ");
  if (k == std::string::npos) return NAN;
  return std::stod(line.substr(k + key.size() + 2));
}

// the small wall of `script` (2 rows x 3 atoms of `masses` masses) assembled and standing; the
// shortest rest length (the settled gap) between gap_lo and gap_hi
void check_small_wall(const std::string &script, const std::string &tag, int masses,
                      double gap_lo, double gap_hi)
{
  std::string output;
  ASSERT_EQ(run_lmp(assembled_wall_input(tag, script), output,
                    std::string("LAMMPS_PLUGIN_PATH=") + CEMENT_BINARY_DIR),
            0)
      << output;

  // every set: the cement adds no force (r0 set) and no pushed pair will not hold
  static const std::regex set_line(
      "Bond cement: set ([0-9]+) bonds at the set-up; largest cement force at the set "
      "([-+0-9.eE]+) \\(force units\\); ([0-9]+) cement pairs inside the pair style's reach "
      "\\(largest pair force ([-+0-9.eE]+)\\), ([0-9]+) of them will not hold");
  int sets = 0;
  for (std::sregex_iterator it(output.begin(), output.end(), set_line), end; it != end; ++it) {
    ++sets;
    EXPECT_GT(std::stod((*it)[1]), 0.0);
    EXPECT_EQ(std::stod((*it)[2]), 0.0) << (*it)[0];
    EXPECT_EQ(std::stoi((*it)[5]), 0) << (*it)[0];
  }
  EXPECT_EQ(sets, 2);    // one set per row

  // P1: no force changes at a set; the wall moves no more after the last set than before it
  static const std::regex asm_line(
      "assembled: ([0-9]+) masses, ([0-9]+) cement bonds, largest force change at a set "
      "([-+0-9.eE]+) N, largest move over [0-9.eE+-]+ s before the last set ([-+0-9.eE]+) m, "
      "after it ([-+0-9.eE]+) m");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(output, m, asm_line)) << output;
  const double df = std::stod(m[3]), before = std::stod(m[4]), after = std::stod(m[5]);
  std::printf("assembled small wall: %s cement bonds, force change %g N, move before %g m, "
              "after %g m\n",
              std::string(m[2]).c_str(), df, before, after);
  EXPECT_EQ(std::stoi(m[1]), 6 * masses);
  EXPECT_LT(df, 1e-12);
  EXPECT_LT(after, 1e-4);             // m, over 0.02 s: the wall is at rest
  EXPECT_LE(after, before + 1e-6);    // the set added no motion to what the settle left

  // standing 0.2 s after the set: nothing breaks, nothing slides or turns
  EXPECT_EQ(summary_value(output, "broken_bonds"), 0.0);
  EXPECT_EQ(summary_value(output, "fragments"), 1.0);
  EXPECT_LT(std::fabs(summary_value(output, "slide_m")), 1e-3);
  EXPECT_LT(std::fabs(summary_value(output, "yaw_deg")), 0.1);

  // P2: the Cement Bonds section of the data file written after standing: rest lengths against
  // the distances of the two atoms (the wall rested 0.2 s more: the weight of the upper row and
  // the load shared with the bumpers move them by a little only)
  std::ifstream in(std::string(CEMENT_BINARY_DIR) + "/tests/scenes_out/" + tag + "/standing.data");
  ASSERT_TRUE(in.good());
  std::map<long, std::vector<double>> x;
  std::vector<std::vector<double>> cement;    // id1, id2, r0
  std::string line, section;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (std::isalpha(static_cast<unsigned char>(line[0]))) {
      section = line.substr(0, line.find(" #"));
      while (!section.empty() && section.back() == ' ') section.pop_back();
      continue;
    }
    std::istringstream s(line);
    if (section == "Atoms") {
      long id, mol, type;
      double a, b, c;
      if (s >> id >> mol >> type >> a >> b >> c) x[id] = {a, b, c};
    } else if (section.rfind("Cement Bonds", 0) == 0) {
      long id, partner;
      double r0, state;
      s >> id;
      while (s >> partner >> r0 >> state)
        if (partner > 0) cement.push_back({double(id), double(partner), r0});
    }
  }
  ASSERT_FALSE(cement.empty());
  double worst = 0.0, shortest = 1e30;
  for (const auto &c : cement) {
    ASSERT_TRUE(x.count(long(c[0])) && x.count(long(c[1])));
    const auto &a = x[long(c[0])], &b = x[long(c[1])];
    const double r = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                               (a[2] - b[2]) * (a[2] - b[2]));
    worst = std::max(worst, std::fabs(r - c[2]) / c[2]);
    shortest = std::min(shortest, c[2]);
  }
  std::printf("%zu cement bonds: largest |r - r0| / r0 = %g, shortest r0 %g m\n", cement.size(),
              worst, shortest);
  EXPECT_LT(worst, 0.01);
  // the settled gap of the assembly (the bumper threshold, compressed by the weight), not the
  // written 2 mm
  EXPECT_GT(shortest, gap_lo);
  EXPECT_LT(shortest, gap_hi);
}

}    // namespace

TEST(WallAssembly, SmallLegoWallStandsAfterTheSet)
{
  // bumper threshold and gap 1 cm
  check_small_wall("inputs/fig15_lego_wall.in", "wall_assembly_lego", 53, 0.008, 0.0101);
}

TEST(WallAssembly, SmallHexaWallStandsAfterTheSet)
{
  // bumper threshold and side gap 22 mm; the rows rest on their nesting masses
  check_small_wall("inputs/fig14_hexa_wall.in", "wall_assembly_hexa", 52, 0.018, 0.0221);
}

TEST(WallAssembly, SmallLegoWallStandsOnTwoRanks)
{
  std::string output;
  ASSERT_EQ(run_lmp(assembled_wall_input("wall_assembly_small_np2"), output,
                    std::string("LAMMPS_PLUGIN_PATH=") + CEMENT_BINARY_DIR, 2),
            0)
      << output;
  EXPECT_EQ(summary_value(output, "broken_bonds"), 0.0) << output;
  EXPECT_EQ(summary_value(output, "fragments"), 1.0);
}

// rigid atoms of an assembled wall (-var atoms rigid): the wall is built of deformable atoms at
// build_dt (fix rigid takes no atoms created later), then each atom becomes one rigid body, its
// links off, and the strike runs at dt (here 1 ms, 5 times Figure 14's build_dt): the small hexa
// wall stands as the deformable one does, with the same cement (the same sets, the same bonds)
TEST(WallAssembly, RigidAtomsOfAnAssembledWallStand)
{
  const auto run = [&](const std::string &tag, const std::string &vars) {
    std::string output;
    EXPECT_EQ(run_lmp(vars + assembled_wall_input(tag, "inputs/fig14_hexa_wall.in"), output,
                      std::string("LAMMPS_PLUGIN_PATH=") + CEMENT_BINARY_DIR),
              0)
        << output;
    return output;
  };
  const std::string rigid =
      run("wall_assembly_rigid", "variable atoms index rigid\nvariable dt index 1e-3\n");
  const std::string deformable = run("wall_assembly_deformable", "");
  // the construction is the deformable one: the same cement at its sets
  static const std::regex asm_line("assembled: ([0-9]+) masses, ([0-9]+) cement bonds");
  std::smatch mr, md;
  ASSERT_TRUE(std::regex_search(rigid, mr, asm_line)) << rigid;
  ASSERT_TRUE(std::regex_search(deformable, md, asm_line)) << deformable;
  EXPECT_EQ(mr[2], md[2]);
  // then the strike's model: 6 rigid bodies (fix rigid's count), at 1 ms
  const auto made = rigid.find("6 rigid bodies with");
  EXPECT_NE(made, std::string::npos) << rigid;
  EXPECT_GT(made, rigid.find("assembled: ")) << "fix rigid is made after the assembly";
  EXPECT_NE(rigid.find("atom_model rigid"), std::string::npos);
  EXPECT_NE(rigid.find(" dt_s 1e-3 "), std::string::npos);
  EXPECT_EQ(summary_value(rigid, "broken_bonds"), 0.0) << rigid;
  EXPECT_EQ(summary_value(rigid, "fragments"), 1.0);
  EXPECT_LT(std::fabs(summary_value(rigid, "slide_m")), 1e-3);
  EXPECT_LT(std::fabs(summary_value(rigid, "yaw_deg")), 0.1);
}

// a bad choice is a LAMMPS error naming the variable and what it may be
TEST(WallAssembly, BadChoicesAreErrors)
{
  const std::string out = std::string(CEMENT_BINARY_DIR) + "/tests/scenes_out/wall_assembly_bad";
  const auto run = [&](const std::string &vars) {
    std::string output;
    const int rc = run_lmp("variable out index " + out + "\nvariable builder index " +
                               CEMENT_BINARY_DIR + "/cement-build\nvariable frames index 0\n" +
                               "variable rows index 1\nvariable columns index 2\n" + vars +
                               "shell cd " + source_path("") +
                               "\ninclude inputs/fig15_lego_wall.in\n",
                           output, std::string("LAMMPS_PLUGIN_PATH=") + CEMENT_BINARY_DIR);
    EXPECT_NE(rc, 0) << output;
    return output;
  };
  EXPECT_NE(run("variable construction index built\n")
                .find("ERROR: the variable construction must be written or assembled"),
            std::string::npos);
  EXPECT_NE(run("variable construction index assembled\nvariable bumpers index all\n")
                .find("ERROR: construction assembled needs bumpers atoms"),
            std::string::npos);
  // the outcome tool's variables (tools/scene_outcome.py)
  for (const char *bad :
       {"dt_factor -0.5", "member -2", "track -1", "build_dt 0", "build_dt -1e-4"}) {
    const std::string b(bad), name = b.substr(0, b.find(' '));
    EXPECT_NE(run("variable " + name + " index" + b.substr(b.find(' ')) + "\n")
                  .find("ERROR: the variable " + name + " must be"),
              std::string::npos)
        << bad;
  }
}

// the walls of Figures 14 and 15 assembled: they stand 0.2 s (nothing breaks, nothing moves),
// and struck they come apart as the figures (the measured figures: doc/scenes.md)
TEST(WallAssembly, FigureWallsStandThenAreStruck)
{
  const auto run = [&](const std::string &script, const std::string &tag,
                       const std::string &vars) {
    std::string output;
    const std::string out = std::string(CEMENT_BINARY_DIR) + "/tests/scenes_out/" + tag;
    EXPECT_EQ(run_lmp("variable out index " + out + "\nvariable builder index " +
                          CEMENT_BINARY_DIR + "/cement-build\nvariable frames index 0\n" +
                          "variable construction index assembled\n" + vars + "shell cd " +
                          source_path("") + "\ninclude " + script + "\n",
                      output, std::string("LAMMPS_PLUGIN_PATH=") + CEMENT_BINARY_DIR),
              0)
        << output;
    // every set: no pair that will not hold; P1: no force changed at any set
    static const std::regex bad_set("[1-9][0-9]* of them will not hold");
    EXPECT_FALSE(std::regex_search(output, bad_set)) << script;
    EXPECT_NE(output.find("Bond cement: set "), std::string::npos) << script;
    EXPECT_NE(output.find("largest force change at a set 0 N"), std::string::npos) << output;
    return output;
  };
  const std::string standing = "variable speed index 0\nvariable t_strike index 0.2\n";
  for (const char *script : {"inputs/fig14_hexa_wall.in", "inputs/fig15_lego_wall.in"}) {
    const auto out = run(script, "wall_assembly_standing", standing);
    EXPECT_EQ(summary_value(out, "broken_bonds"), 0.0) << script;
    EXPECT_EQ(summary_value(out, "fragments"), 1.0) << script;
    EXPECT_LT(std::fabs(summary_value(out, "slide_m")), 1e-3) << script;
    EXPECT_LT(std::fabs(summary_value(out, "yaw_deg")), 0.1) << script;
  }
  // Figure 14: slides and turns on the frictionless ground
  const auto hexa = run("inputs/fig14_hexa_wall.in", "wall_assembly_fig14", "");
  EXPECT_GT(summary_value(hexa, "slide_m"), 0.05);
  EXPECT_GT(std::fabs(summary_value(hexa, "yaw_deg")), 10.0);
  EXPECT_GT(summary_value(hexa, "bottom_row_move_m"), 0.05);
  // Figure 15: the bottom row holds, the upper rows come apart
  const auto lego = run("inputs/fig15_lego_wall.in", "wall_assembly_fig15", "");
  EXPECT_LT(summary_value(lego, "bottom_row_move_m"), 1e-3);
  EXPECT_GE(summary_value(lego, "fragments"), 3.0);
  EXPECT_GT(summary_value(lego, "broken_bonds"), 300.0);    // of ~3000 cement bonds
}

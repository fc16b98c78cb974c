/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// The paper's column scenes (Luciani & Godard 1997, Figures 11, 12, 13): the full
// scripts inputs/column.in (via the fig1x.in cements) run in the LAMMPS library, and the
// outcomes are asserted from the counted fragments (bond-connected pieces, compute
// cement/fragments bonds: aggregate/atom's IDs): Figure 11 stays in one piece, Figure 12
// breaks into about 3 pieces, Figure 13 into (nearly) single atoms, with the same column and
// the same pendulum; at the scene's timestep and at half of it. The 2-rank case is
// tests/lammps/mpi_scenes.cpp.
#include "column_scene.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

using namespace CementTest;

TEST(Scenes, ColumnsFigures11To13)
{
  const auto f11 = run_column("fig11", "1e-4", "dt1");
  const auto f12 = run_column("fig12", "1e-4", "dt1");
  const auto f13 = run_column("fig13", "1e-4", "dt1");
  std::printf("fragments %g %g %g, broken %g %g %g of %g\n", f11.fragments, f12.fragments,
              f13.fragments, f11.broken, f12.broken, f13.broken, f11.cement_bonds);
  expect_paper_outcomes(f11, f12, f13, "dt 1e-4");
}

TEST(Scenes, ColumnsFigures11To13HalfTimestep)
{
  const auto f11 = run_column("fig11", "5e-5", "dt2");
  const auto f12 = run_column("fig12", "5e-5", "dt2");
  const auto f13 = run_column("fig13", "5e-5", "dt2");
  std::printf("fragments %g %g %g, broken %g %g %g of %g\n", f11.fragments, f12.fragments,
              f13.fragments, f11.broken, f12.broken, f13.broken, f11.cement_bonds);
  expect_paper_outcomes(f11, f12, f13, "dt 5e-5");
}

TEST(Scenes, ColumnSummaryLineAndPictures)
{
  // the wrapper inputs/fig12.in, with pictures: SUMMARY line, frames, history
  const std::string out = std::string(CEMENT_BINARY_DIR) + "/tests/scenes_out/pictures";
  std::string output;
  const int rc = run_lmp("variable out index " + out + "\nvariable builder index " +
                             CEMENT_BINARY_DIR + "/cement-build\nvariable t_strike index 0.1\n" +
                             "shell cd " + source_path("") + "\ninclude inputs/fig12.in\n",
                         output, std::string("LAMMPS_PLUGIN_PATH=") + CEMENT_BINARY_DIR);
  ASSERT_EQ(rc, 0) << output;
  const auto pos = output.find("SUMMARY scene fig12 cement fig12");
  ASSERT_NE(pos, std::string::npos) << output;
  const std::string summary = output.substr(pos, output.find('\n', pos) - pos);
  for (const char *key : {"broken_bonds", "fragments", "wall_s", "sim_s_per_wall_s", "t_first_s",
                          "t50_s", "t90_s", "energy_error", "dissipated_J", "atom_model"})
    EXPECT_NE(summary.find(std::string(" ") + key + " "), std::string::npos) << key << ": " << summary;
  // the numbers of the strike's records are numbers (0.1 s: no break yet, times -1)
  for (const char *key : {"t_first_s", "t50_s", "t90_s", "energy_error", "dissipated_J"}) {
    const auto at = summary.find(std::string(" ") + key + " ");
    if (at == std::string::npos) continue;
    std::istringstream value(summary.substr(at + std::string(key).size() + 2));
    double v = NAN;
    value >> v;
    EXPECT_TRUE(value && std::isfinite(v)) << key << ": " << summary;
  }
  std::ifstream frame(out + "/frame.001000.png", std::ios::binary);
  EXPECT_TRUE(frame.good()) << "no picture in " << out;
  std::ifstream hist(out + "/history.txt");
  EXPECT_TRUE(hist.good());
  // tools/plot_scene.sh, called by the script (gnuplot-nox is installed by tools/setup.sh)
  std::ifstream plot(out + "/history.png", std::ios::binary);
  EXPECT_TRUE(plot.good()) << "no plot in " << out << "\n" << output;
}

TEST(Scenes, ColumnBadCementIsAnError)
{
  auto *lmp = make_lammps();
  command(lmp, "variable cement index fig99");
  command(lmp, "variable frames index 0");
  command(lmp, std::string("variable out index ") + CEMENT_BINARY_DIR + "/tests/scenes_out/bad");
  command(lmp, std::string("variable builder index ") + CEMENT_BINARY_DIR + "/cement-build");
  const auto err = error_of(lmp, "include " + source_path("inputs/column.in"));
  EXPECT_NE(err.find("fig99"), std::string::npos) << err;
  delete lmp;
}

namespace {

// inputs/column.in with the given variables (one "name value" per line), to t_strike; the caller
// deletes the instance
LAMMPS_NS::LAMMPS *column_with(const std::string &tag, const std::string &vars)
{
  std::istringstream lines(vars);
  std::string line, presets;
  while (std::getline(lines, line))
    if (!line.empty())
      presets += "variable " + line.substr(0, line.find(' ')) + " index" +
          line.substr(line.find(' ')) + "\n";
  return run_input_scene("inputs/column.in", tag, presets);
}

// the strike's records of inputs/ledger_end.in: finite, in order, inside the strike
void expect_break_times(LAMMPS_NS::LAMMPS *lmp, double t_strike)
{
  const double t1 = equal(lmp, "v_t_first_s"), t50 = equal(lmp, "v_t50_s"),
               t90 = equal(lmp, "v_t90_s");
  EXPECT_TRUE(std::isfinite(t1) && std::isfinite(t50) && std::isfinite(t90));
  EXPECT_GT(t1, 0.2);    // the pendulum takes ~0.33 s to swing down to the column
  EXPECT_LE(t1, t50);
  EXPECT_LE(t50, t90);
  EXPECT_LE(t90, t_strike);
}

}    // namespace

TEST(Scenes, ColumnRigidAtomsStayRigidAndBreakCement)
{
  // rigid atoms: each atom one body of fix rigid, its links off, the cement unchanged
  const std::string tag = "rigid_fig12";
  auto *lmp = column_with(tag, "cement fig12\natoms rigid\ndt 1e-4\nt_strike 0.45\n");
  const double blocks = equal(lmp, "v_blocks");
  const double broken = equal(lmp, "c_nb");
  const double cement_bonds = equal(lmp, "v_cement_bonds");
  const double fragments = equal(lmp, "v_nfrag");
  const double energy_error = equal(lmp, "v_energy_error");
  expect_break_times(lmp, 0.45);
  const auto x = gather(lmp, "x");
  delete lmp;

  // the masses as built (the bodies are made from them at the first run), by atom ID
  std::ifstream data(std::string(CEMENT_BINARY_DIR) + "/tests/scenes_out/" + tag + "/column.data");
  std::string line;
  while (std::getline(data, line) && line.rfind("Atoms", 0) != 0) {}
  std::map<int, std::vector<std::vector<double>>> by_molecule;    // molecule -> {id, x, y, z}
  while (std::getline(data, line)) {
    if (line.empty()) continue;
    std::istringstream s(line);
    double id, mol, type, px, py, pz;
    if (!(s >> id >> mol >> type >> px >> py >> pz)) break;    // the next section
    if (mol <= blocks) by_molecule[static_cast<int>(mol)].push_back({id, px, py, pz});
  }
  ASSERT_EQ(by_molecule.size(), static_cast<size_t>(blocks));
  double worst = 0.0, moved = 0.0;
  for (const auto &m : by_molecule) {
    const auto &a = m.second;
    for (size_t i = 0; i < a.size(); ++i) {
      const auto ii = 3 * (static_cast<size_t>(a[i][0]) - 1);
      moved = std::max(moved, std::fabs(x[ii + 2] - a[i][3]));
      for (size_t j = i + 1; j < a.size(); ++j) {
        const auto jj = 3 * (static_cast<size_t>(a[j][0]) - 1);
        const double built = std::sqrt(std::pow(a[i][1] - a[j][1], 2) +
                                       std::pow(a[i][2] - a[j][2], 2) + std::pow(a[i][3] - a[j][3], 2));
        const double now = std::sqrt(std::pow(x[ii] - x[jj], 2) + std::pow(x[ii + 1] - x[jj + 1], 2) +
                                     std::pow(x[ii + 2] - x[jj + 2], 2));
        worst = std::max(worst, std::fabs(now - built));
      }
    }
  }
  std::printf("rigid atoms: %g of %g cement bonds broken, %g fragments, largest change of a "
              "distance inside an atom %g m (masses moved up to %g m), energy error %g\n",
              broken, cement_bonds, fragments, worst, moved, energy_error);
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(moved, 0.01);    // the atoms did move (fell, turned): the check is not trivial
  EXPECT_GT(broken, 0.0);
  EXPECT_LT(broken, cement_bonds + 1);
  EXPECT_GE(fragments, 2.0);
  EXPECT_LT(energy_error, 5e-3);    // the ledger closes with rigid bodies too (measured 3.4e-4)
}

TEST(Scenes, ColumnLedgerClosesOverTheStrike)
{
  // the strike's energy ledger (inputs/ledger_begin.in): KE + PE + compute cement/dissipated
  // (links, bumpers, floor) + the air of fix viscous, integrated in the script; the air made
  // strong enough to matter. It closes, to an error that falls with the timestep.
  double error[2], spent[2], air[2];
  const char *dts[2] = {"5e-5", "2.5e-5"};
  for (int k = 0; k < 2; ++k) {
    auto *lmp = column_with(std::string("ledger_") + std::to_string(k),
                            std::string("cement fig12\nt_strike 0.45\nair 1e-3\ndt ") + dts[k] + "\n");
    const double scale = equal(lmp, "v_lg_escale");
    error[k] = equal(lmp, "v_energy_error");
    spent[k] = equal(lmp, "v_dissipated_J") / scale;
    air[k] = equal(lmp, "v_lg_airdiss") / scale;
    expect_break_times(lmp, 0.45);
    EXPECT_GT(equal(lmp, "c_nb"), 0.0);
    delete lmp;
    std::printf("dt %s: energy error over the strike %g of the bob's energy; damping, friction "
                "and air took %g of it, the air alone %g\n", dts[k], error[k], spent[k], air[k]);
  }
  EXPECT_LT(error[0], 1e-3);
  EXPECT_LT(error[1], error[0]);
  EXPECT_GT(spent[0], 100 * error[0]);    // the ledger's dissipated part is needed to close it
  EXPECT_GT(air[0], 10 * error[0]);       // and so is the air
}

TEST(Scenes, RecordsSurviveWriteData)
{
  // the strike's records live in fix vector (inputs/ledger_begin.in); write_data after the
  // scene inits LAMMPS outside a run, which made fix vector recompute its rows from step 0
  // (the run command resets update->endstep): 4Feb2025 stopped with "Failed to reallocate",
  // 4Jul2026 shrank them to one row and every record read back row 1's value
  // (tools/lammps-patches/*/...fix-vector-keeps-its-rows-at-an-init-outside-a-run.patch)
  const std::string tag = "records_write_data";
  auto *lmp = column_with(tag, "cement fig12\nt_strike 0.35\nframes 0\n");
  const double rows = equal(lmp, "v_lg_rows");
  ASSERT_GT(rows, 100.0);
  const std::string mid = "f_lg_e[" + std::to_string(static_cast<int>(rows / 2)) + "][1]";
  const std::string last = "f_lg_brk[" + std::to_string(static_cast<int>(rows)) + "]";
  const double e_mid = equal(lmp, mid), brk_last = equal(lmp, last),
               first = equal(lmp, "f_lg_e[1][1]"), t1 = equal(lmp, "v_t_first_s");
  ASSERT_NE(e_mid, first);    // the records are not all alike: the test can fail
  command(lmp, "write_data " + scene_out(tag) + "/after.data nocoeff");
  EXPECT_EQ(equal(lmp, mid), e_mid);
  EXPECT_EQ(equal(lmp, last), brk_last);
  EXPECT_EQ(equal(lmp, "v_t_first_s"), t1);
  // and a run after it appends to them
  command(lmp, "run 100 post no");
  EXPECT_EQ(equal(lmp, mid), e_mid);
  EXPECT_EQ(equal(lmp, last), brk_last);
  delete lmp;
}

TEST(Scenes, ColumnBadChoicesAreErrors)
{
  for (const char *bad : {"atoms soft", "bumpers some", "contact 95", "dt_factor 0", "member -1", "track -0.01"}) {
    auto *lmp = make_lammps();
    commands(lmp, std::string("variable frames index 0\nvariable out index ") + CEMENT_BINARY_DIR +
                      "/tests/scenes_out/bad_choice\nvariable builder index " + CEMENT_BINARY_DIR +
                      "/cement-build\nvariable inputs index " + source_path("inputs") +
                      "\nvariable " + std::string(bad).replace(std::string(bad).find(' '), 1, " index "));
    const auto err = error_of(lmp, "include " + source_path("inputs/column.in"));
    const std::string name = std::string(bad).substr(0, std::string(bad).find(' '));
    EXPECT_NE(err.find("the variable " + name + " must be"), std::string::npos) << err;
    delete lmp;
  }
}

// The paper's column scenes (Luciani & Godard 1997, Figures 11, 12, 13; issue 6): the full
// scripts inputs/column.in (via the fig1x.in cements) run in the LAMMPS library, and the
// outcomes are asserted from the counted fragments (bond-connected pieces, compute
// aggregate/atom + compute chunk/atom compress yes): Figure 11 stays in one piece, Figure 12
// breaks into about 3 pieces, Figure 13 into (nearly) single atoms, with the same column and
// the same pendulum; at the scene's timestep and at half of it. The 2-rank case is
// tests/lammps/mpi_scenes.cpp.
#include "column_scene.h"

#include <cstdio>

using namespace CementTest;

TEST(Scenes, ColumnsFigures11To13)
{
  const auto f11 = run_column("fig11", "5e-5", "dt1");
  const auto f12 = run_column("fig12", "5e-5", "dt1");
  const auto f13 = run_column("fig13", "5e-5", "dt1");
  std::printf("fragments %g %g %g, broken %g %g %g of %g\n", f11.fragments, f12.fragments,
              f13.fragments, f11.broken, f12.broken, f13.broken, f11.cement_bonds);
  expect_paper_outcomes(f11, f12, f13, "dt 5e-5");
}

TEST(Scenes, ColumnsFigures11To13HalfTimestep)
{
  const auto f11 = run_column("fig11", "2.5e-5", "dt2");
  const auto f12 = run_column("fig12", "2.5e-5", "dt2");
  const auto f13 = run_column("fig13", "2.5e-5", "dt2");
  std::printf("fragments %g %g %g, broken %g %g %g of %g\n", f11.fragments, f12.fragments,
              f13.fragments, f11.broken, f12.broken, f13.broken, f11.cement_bonds);
  expect_paper_outcomes(f11, f12, f13, "dt 2.5e-5");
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
  for (const char *key : {"broken_bonds", "fragments", "wall_s", "sim_s_per_wall_s"})
    EXPECT_NE(summary.find(key), std::string::npos) << summary;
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

/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// fix dt/advisor: the stable-timestep advisor and the non-finite guard.
#include "cement_test.h"

#include "gmock/gmock.h"

#include <cmath>
#include <cstdio>
#include <string>

using namespace CementTest;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

// two unit masses on one link of stiffness k, stretched by 0.1
std::string pair_of_masses(double k, const std::string &bond = "viscoelastic")
{
  std::string s = "units si\natom_style bond\natom_modify map array\nboundary m m m\n"
                  "region box block -5 5 -5 5 -5 5\n"
                  "create_box 1 box bond/types 1 extra/bond/per/atom 1\nmass 1 1.0\n"
                  "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 1.1 0 0\n";
  const double kk = (bond == "harmonic") ? k / 2 : k;
  s += "bond_style " + bond + "\nbond_coeff 1 " + std::to_string(kk) + " 1.0\n";
  s += "create_bonds single/bond 1 1 2\n";
  return s;
}

// a run of 5000 steps of `atoms` at timestep dt with fix dt/advisor's guard every step, printing
// "RATIO <expr at the end / expr at the start>" (thermo has etotal: expr may use it); the input
// of a separate lmp process
std::string ratio_run(const std::string &atoms, double dt, const std::string &expr)
{
  return "plugin load " + std::string(CEMENT_PLUGIN) + "\n" + atoms + "timestep " +
      std::to_string(dt) + "\nfix 1 all nve\nfix adv all dt/advisor check 1\n" +
      "variable q equal " + expr + "\nthermo_style custom step etotal v_q\nthermo 1000\nrun 0\n" +
      "variable q0 equal $q\nrun 5000\nprint \"RATIO $(v_q/v_q0)\"\n";
}

// the RATIO printed by a ratio_run, or NaN if it printed none (stopped before)
double printed_ratio(const std::string &out)
{
  const auto pos = out.find("\nRATIO ");    // the print's line, not a message that says ratio
  return (pos == std::string::npos) ? std::nan("") : std::stod(out.substr(pos + 7));
}

}    // namespace

class FixDtAdvisor : public LammpsTest {};

TEST_F(FixDtAdvisor, TwoMassesExactLimit)
{
  const double k = 400.0, limit = 2.0 / std::sqrt(k / 0.5);
  for (const char *style : {"viscoelastic", "harmonic"}) {
    restart_instance();
    commands(pair_of_masses(k, style));
    commands("fix adv all dt/advisor\nthermo_style custom step f_adv f_adv[2] f_adv[3]\nrun 0 post no");
    EXPECT_NEAR(equal("f_adv"), limit, 1e-9 * limit) << style;
    EXPECT_NEAR(equal("f_adv[2]"), std::sqrt(k / 0.5), 1e-6) << style;
  }
}

TEST_F(FixDtAdvisor, HybridBondStyleWithCement)
{
  // two masses, a viscoelastic link (k = 400) and, under hybrid, a cement bond (k1 = k2 = 400):
  // the cement's single() has extra values, which BondHybrid::single() of LAMMPS 4Feb2025
  // cannot copy; the advisor must not go through it
  commands("units si\natom_style bond\natom_modify map array\nboundary f f f\n"
           "region box block -5 5 -5 5 -5 5\n"
           "create_box 1 box bond/types 2 extra/bond/per/atom 2\nmass 1 1.0\n"
           "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 1.05 0 0\n"
           "bond_style hybrid viscoelastic cement\nbond_coeff 1 viscoelastic 400.0 1.0\n"
           "bond_coeff 2 cement zones 400 400 400 1.0 0.2 0.02\n"
           "create_bonds single/bond 1 1 2\ncreate_bonds single/bond 2 1 2\n"
           "fix adv all dt/advisor\nrun 0 post no");
  // 800 N/m in all between two unit masses: omega^2 = 800 / 0.5
  EXPECT_NEAR(equal("f_adv"), 2.0 / std::sqrt(800.0 / 0.5), 1e-6);
}

TEST_F(FixDtAdvisor, ChainIsConservativeAndClose)
{
  // 12 unit masses in a line, nearest neighbours linked: true limit 2/omega_max with
  // omega_max^2 = 2 k/m (1 + cos(pi/N)); the advisor's bound is below it and within 2 %
  const int N = 12;
  const double k = 100.0;
  std::string s = "units si\natom_style bond\natom_modify map array\nboundary f f f\n"
                  "region box block -1 20 -5 5 -5 5\n"
                  "create_box 1 box bond/types 1 extra/bond/per/atom 2\nmass 1 1.0\n";
  for (int i = 0; i < N; ++i) s += "create_atoms 1 single " + std::to_string(i) + " 0 0\n";
  s += "bond_style viscoelastic\nbond_coeff 1 100.0 1.0\n";
  for (int i = 1; i < N; ++i)
    s += "create_bonds single/bond 1 " + std::to_string(i) + " " + std::to_string(i + 1) + "\n";
  commands(s + "fix adv all dt/advisor\nrun 0 post no");
  const double exact = 2.0 / std::sqrt(2 * k * (1 + std::cos(M_PI / N)));
  EXPECT_LE(equal("f_adv"), exact);
  EXPECT_GT(equal("f_adv"), 0.98 * exact);
}

TEST_F(FixDtAdvisor, PairsInRangeCountAsContacts)
{
  // pair_style harmonic/cut, E = k (rc - r)^2: stiffness 2k for every pair within the cutoff
  commands("units si\natom_style atomic\natom_modify map array\nregion box block -5 5 -5 5 -5 5\n"
           "create_box 1 box\nmass 1 1.0\ncreate_atoms 1 single 0 0 0\n"
           "create_atoms 1 single 0.9 0 0\npair_style harmonic/cut\npair_coeff 1 1 50.0 1.0\n"
           "fix adv all dt/advisor\nrun 0 post no");
  EXPECT_NEAR(equal("f_adv"), 2.0 / std::sqrt(100.0 / 0.5), 1e-6);
}

TEST_F(FixDtAdvisor, GroundContactCounts)
{
  // one unit mass on fix ground: omega^2 = max(kn, kt) / m
  commands("units si\natom_style atomic\natom_modify map array\nboundary p p f\n"
           "region box block -5 5 -5 5 0 5\ncreate_box 1 box\nmass 1 2.0\n"
           "create_atoms 1 single 0 0 0.5\n"
           "fix floor all ground plane z 0.0 kn 800 kt 200 mu_s 0.5 mu_d 0.4\n"
           "fix adv all dt/advisor fix floor\nrun 0 post no");
  EXPECT_NEAR(equal("f_adv"), 2.0 / std::sqrt(800.0 / 2.0), 1e-12);
}

TEST(FixDtAdvisorRuns, StableBelowLimitWarnedAndStoppedAbove)
{
  const double k = 400.0, limit = 2.0 / std::sqrt(k / 0.5);
  auto scene = [&](double factor) { return ratio_run(pair_of_masses(k), factor * limit, "etotal"); };
  std::string out;
  // 0.9 x the limit: no warning, energy bounded (velocity-Verlet's shadow-energy oscillation only)
  int rc = run_lmp(scene(0.9), out, "env -u LAMMPS_PLUGIN_PATH");
  EXPECT_EQ(rc, 0) << out;
  EXPECT_THAT(out, Not(HasSubstr("above the stable limit")));
  const double ratio = printed_ratio(out);
  ASSERT_FALSE(std::isnan(ratio)) << out;
  EXPECT_GT(ratio, 0.2);
  EXPECT_LT(ratio, 5.0);
  // 1.1 x the limit: the warning at set-up, then a clear error naming the atom, not a NaN run
  rc = run_lmp(scene(1.1), out, "env -u LAMMPS_PLUGIN_PATH");
  EXPECT_NE(rc, 0);
  EXPECT_THAT(out, HasSubstr("is above the stable limit"));
  EXPECT_THAT(out, ::testing::ContainsRegex("ERROR: Atom [12] has a speed that carries it further than "
                                            "the ghost cutoff in one step"));
}

TEST_F(FixDtAdvisor, BadInput)
{
  commands(pair_of_masses(100.0));
  EXPECT_THAT(error_of("fix a all dt/advisor warn 0"), HasSubstr("warn = 0 is out of range"));
  EXPECT_THAT(error_of("fix a all dt/advisor check -3"), HasSubstr("check = -3 is out of range"));
  EXPECT_THAT(error_of("fix a all dt/advisor every 3"), HasSubstr("Unknown fix dt/advisor keyword: every"));
  EXPECT_THAT(error_of("fix a all dt/advisor warn"), HasSubstr("Illegal fix dt/advisor warn"));
  restart_instance();
  commands(pair_of_masses(100.0));
  EXPECT_THAT(error_of("fix a all dt/advisor fix nope\nrun 0"), HasSubstr("fix ID nope does not exist"));
  restart_instance();
  commands(pair_of_masses(100.0));
  EXPECT_THAT(error_of("fix n all nve\nfix a all dt/advisor fix n\nrun 0"),
              HasSubstr("does not expose a stiffness 'kn'"));
}

// ---- nothing to advise on; stiffnesses that are not finite numbers ---------------------

TEST(FixDtAdvisorRuns, NothingToAdviseOnWarnsOnce)
{
  // two free masses: no bond, no pair, no fix: the limit is unbounded (inf), said once
  std::string out;
  const std::string input = "units si\natom_style atomic\nboundary f f f\n"
                            "region box block -5 5 -5 5 -5 5\ncreate_box 1 box\nmass 1 1.0\n"
                            "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 1 0 0\n"
                            "fix 1 all nve\nfix adv all dt/advisor\nrun 10\nrun 10\n"
                            "print \"LIMIT $(f_adv) RATIO $(f_adv[4])\"\n";
  ASSERT_EQ(run_lmp(input, out), 0) << out;
  const std::string warning = "Fix dt/advisor adv: nothing to advise on: no bond, no pair within "
                              "its cutoff and no fix named with the 'fix' keyword puts a stiffness "
                              "or a damping on the 2 atoms of group all";
  EXPECT_THAT(out, HasSubstr(warning));
  EXPECT_EQ(out.find(warning), out.rfind(warning));    // once
  EXPECT_THAT(out, HasSubstr("LIMIT inf RATIO 0"));
}

TEST_F(FixDtAdvisor, NonFiniteStiffnessOverMassNamesTheAtom)
{
  commands(pair_of_masses(1e300) + "mass 1 1e-20\nfix a all dt/advisor\n");
  EXPECT_THAT(error_of("run 0 post no"),
              ::testing::ContainsRegex("Fix dt/advisor a: at atom [12] the sum of stiffness over "
                                       "mass \\(omega\\^2\\) is inf, not a finite number"));
}

// ---- damping counted (the dashpots of bonds, pairs and grounds) ---------------------------------

namespace {
// two unit masses on a viscoelastic link k = 400 with its dashpot gamma, stretched by 0.1 (r0 1),
// or, r0 = 0, the zero-length link: the linear oscillator m_eff s'' = -k s - gamma s' exactly
// (with r0 > 0 the run's growth above the limit stops when the masses cross: r >= 0 bounds it)
std::string damped_pair(double gamma, double r0 = 1.0)
{
  char g[32];
  std::snprintf(g, sizeof(g), "%.17g", gamma);
  return "units si\natom_style bond\natom_modify map array\nboundary m m m\n"
         "comm_modify vel yes cutoff 2.0\nregion box block -5 5 -5 5 -5 5\n"
         "create_box 1 box bond/types 1 extra/bond/per/atom 1\nmass 1 1.0\n"
         "create_atoms 1 single 0 0 0\ncreate_atoms 1 single " + std::to_string(r0 + 0.1) +
         " 0 0\nbond_style viscoelastic\nbond_coeff 1 400.0 " + std::to_string(r0) + " " +
         std::string(g) + "\n"
         "create_bonds single/bond 1 1 2\n";
}
}    // namespace

TEST_F(FixDtAdvisor, DampedPairLimit)
{
  // relative motion: m_eff = 0.5, omega^2 = k/m_eff = 800, damping rate c = gamma/m_eff;
  // the limit of LAMMPS's velocity-Verlet is 2 (sqrt(1 + zeta^2) - zeta) / omega
  const double w = std::sqrt(800.0);
  for (double zeta : {0.5, 2.0, 5.0}) {
    restart_instance();
    const double gamma = 2.0 * zeta * w * 0.5;
    commands(damped_pair(gamma) + "fix adv all dt/advisor\nrun 0 post no");
    const double exact = 2.0 * (std::sqrt(1.0 + zeta * zeta) - zeta) / w;
    EXPECT_NEAR(equal("f_adv"), exact, 1e-9 * exact) << "zeta " << zeta;
    EXPECT_NEAR(equal("f_adv[2]"), w, 1e-9 * w);
    EXPECT_NEAR(equal("f_adv[5]"), zeta, 1e-9 * zeta);
    EXPECT_NEAR(equal("f_adv[6]"), gamma / 0.5, 1e-9 * gamma);
  }
}

TEST_F(FixDtAdvisor, DampingOfPairsAndGroundsCounts)
{
  // pair_style bumper k = 500, gamma = 3 between two unit masses in contact: w^2 = 1000, c = 6
  commands("units si\natom_style atomic\natom_modify map array\ncomm_modify vel yes\n"
           "region box block -5 5 -5 5 -5 5\ncreate_box 1 box\nmass 1 1.0\n"
           "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 0.9 0 0\n"
           "pair_style bumper 1.0\npair_coeff 1 1 500 1.0 3.0\n"
           "fix adv all dt/advisor\nrun 0 post no");
  EXPECT_NEAR(equal("f_adv"), 4.0 / (6.0 + std::sqrt(36.0 + 4000.0)), 1e-9);
  // fix ground kn 800 gamma_n 40 under one mass of 2: w^2 = 400, c = 20 (named with 'fix')
  restart_instance();
  commands("units si\natom_style atomic\natom_modify map array\nboundary p p f\n"
           "region box block -5 5 -5 5 0 5\ncreate_box 1 box\nmass 1 2.0\n"
           "create_atoms 1 single 0 0 0.5\n"
           "fix floor all ground plane z 0.0 kn 800 gamma_n 40 kt 200 gamma_t 10 mu_s 0.5 mu_d 0.4\n"
           "fix adv all dt/advisor fix floor\nrun 0 post no");
  EXPECT_NEAR(equal("f_adv"), 4.0 / (20.0 + std::sqrt(400.0 + 1600.0)), 1e-9);
}

TEST_F(FixDtAdvisor, UndampedLimitUnchangedByZeroGamma)
{
  // gamma = 0 is no damping: the limit is exactly that of the spring alone
  commands(damped_pair(0.0) + "fix adv all dt/advisor\nrun 0 post no");
  EXPECT_EQ(equal("f_adv"), 2.0 / std::sqrt(400.0 / 0.5));
  EXPECT_EQ(equal("f_adv[5]"), 0.0);
}

TEST(FixDtAdvisorRuns, DampedPairBoundedBelowTheLimitAndBlowsUpAbove)
{
  // zeta = 2 (twice critical, as Figure 15's links): the undamped limit is 4.2 x too large
  const double w = std::sqrt(800.0), zeta = 2.0, gamma = 2.0 * zeta * w * 0.5;
  const double limit = 2.0 * (std::sqrt(1.0 + zeta * zeta) - zeta) / w;
  auto scene = [&](double factor) {
    return ratio_run(damped_pair(gamma, 0.0), factor * limit, "abs(x[2]-x[1])");
  };
  std::string out;
  // 0.95 x: no warning, the stretch has decayed
  int rc = run_lmp(scene(0.95), out, "env -u LAMMPS_PLUGIN_PATH");
  EXPECT_EQ(rc, 0) << out;
  EXPECT_THAT(out, Not(HasSubstr("above the stable limit")));
  ASSERT_FALSE(std::isnan(printed_ratio(out))) << out;
  EXPECT_LT(printed_ratio(out), 1e-3);
  // 1.05 x: the warning, then the stretch grows (alternating sign) until the guard stops it
  rc = run_lmp(scene(1.05), out, "env -u LAMMPS_PLUGIN_PATH");
  EXPECT_THAT(out, HasSubstr("is above the stable limit"));
  EXPECT_THAT(out, HasSubstr("damping ratio 2)"));
  if (rc == 0) {
    ASSERT_FALSE(std::isnan(printed_ratio(out))) << out;
    EXPECT_GT(printed_ratio(out), 1e6) << out;
  } else {
    EXPECT_THAT(out, ::testing::ContainsRegex("ERROR: Atom [12] has a"));
  }
}

TEST(FixDtAdvisorRuns, Figure15WallWarnedAt2e4NotAtItsTimestep)
{
  // inputs/fig15_lego_wall.in (links 1.8 times critical, gamma 1.8 N s/m on 1 g masses): it blows up
  // at dt = 2e-4 s in the first row's settling (ScenesFarAboveTheLimitStopWithTheCause); the
  // advisor warns there, and not at the scene's 1e-4 (5e-5 before 22 Dec 2026). Short settling and
  // strike: only the set-ups' warnings are looked at.
  auto scene = [&](const std::string &dt, const std::string &tag) {
    return "variable dt index " + dt + "\nvariable frames index 0\nvariable t_strike index 0.002\n"
           "variable asm_t_row index 0.002\nvariable asm_t_check index 0.002\n"
           "variable out index " + scene_out(tag) + "\nvariable builder index " +
           std::string(CEMENT_BINARY_DIR) + "/cement-build\nvariable inputs index " +
           source_path("inputs") + "\ninclude " + source_path("inputs/fig15_lego_wall.in") +
           "\nprint \"ADVISOR_LIMIT $(f_adv:%.8g)\"\n";
  };
  std::string out;
  run_lmp(scene("2e-4", "fig15_advisor_2e-4"), out);
  EXPECT_THAT(out, ::testing::ContainsRegex("WARNING: Timestep 0.0002 is above the stable limit "
                                            "0.000[0-9]+ of this scene"));
  ASSERT_EQ(run_lmp(scene("1e-4", "fig15_advisor_1e-4"), out), 0) << out;
  EXPECT_THAT(out, Not(HasSubstr("above the stable limit")));
  const auto pos = out.find("ADVISOR_LIMIT ");
  ASSERT_NE(pos, std::string::npos) << out;
  const double limit = std::stod(out.substr(pos + 14));
  EXPECT_GT(limit, 1e-4);
  EXPECT_LT(limit, 2e-4);
}

TEST(FixDtAdvisorRuns, ScenesFarAboveTheLimitStopWithTheCause)
{
  // a timestep far too large, with the scenes' guard every 10 steps: the run blows up within
  // a few steps; the advisor guards every step of a run it warned about and stops it with the
  // cause and the timestep to use, before LAMMPS's "Too many neighbor bins" or "Lost atoms"
  struct Case {
    const char *script, *dt, *tag;
  };
  for (const Case &c : {Case{"inputs/fig12.in", "1e-2", "fig12_dt_1e-2"},
                        Case{"inputs/fig12.in", "1e-3", "fig12_dt_1e-3"},
                        Case{"inputs/fig15_lego_wall.in", "2e-4", "fig15_dt_2e-4"}}) {
    const std::string input = std::string("variable dt index ") + c.dt +
        "\nvariable frames index 0\nvariable out index " + scene_out(c.tag) +
        "\nvariable builder index " + CEMENT_BINARY_DIR + "/cement-build\nvariable inputs index " +
        source_path("inputs") + "\ninclude " + source_path(c.script) + "\n";
    std::string out;
    EXPECT_NE(run_lmp(input, out), 0) << c.tag;
    EXPECT_THAT(out, ::testing::ContainsRegex("ERROR: Atom [0-9]+ has a (speed|force) that (carries|throws) "
                                              "it further than the ghost cutoff in (one|the next) step "
                                              "at step [0-9]+: the run cannot go on: it blew up, the "
                                              "timestep [0-9.e-]+ is above the stable limit "
                                              "0.000[0-9]+ of this scene \\(stiffest at atom [0-9]+\\); "
                                              "use timestep <= [0-9.e-]+"))
        << c.tag << "\n" << out;
    EXPECT_THAT(out, Not(HasSubstr("neighbor bins"))) << c.tag;
    EXPECT_THAT(out, Not(HasSubstr("Lost atoms"))) << c.tag;
  }
}

TEST_F(FixDtAdvisor, NonFiniteDampingOverMassNamesTheAtom)
{
  commands(damped_pair(1e300) + "mass 1 1e-20\nfix a all dt/advisor\n");
  EXPECT_THAT(error_of("run 0 post no"),
              ::testing::ContainsRegex("Fix dt/advisor a: at atom [12] the sum of damping over "
                                       "mass \\(the damping rate c\\) is inf, not a finite number"));
}

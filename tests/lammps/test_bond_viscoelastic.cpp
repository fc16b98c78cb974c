/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// LAMMPS-driven tests of bond_style viscoelastic (SPEC 1.1).
#include "cement_test.h"

#include "atom.h"
#include "force.h"
#include "bond.h"

#include "gmock/gmock.h"

#include <cmath>
#include <iostream>
#include <string>

using namespace CementTest;
using ::testing::HasSubstr;
using ::testing::MatchesRegex;

namespace {

// A cube of 8 unit masses, edge a, perturbed by `jiggle`: 12 edges (type 1) and 4 body
// diagonals (type 2), as the paper's cube atom.
std::string cube(double a, double jiggle, const std::string &boundary = "f f f")
{
  std::string s = "units si\natom_style bond\natom_modify map array\nboundary " + boundary + "\n";
  s += "region box block -2 3 -2 3 -2 3\n";
  s += "create_box 1 box bond/types 2 extra/bond/per/atom 6 extra/special/per/atom 12\n";
  s += "mass 1 1.0\n";
  int n = 0;
  for (int iz = 0; iz < 2; ++iz)
    for (int iy = 0; iy < 2; ++iy)
      for (int ix = 0; ix < 2; ++ix) {
        ++n;
        const double j1 = jiggle * std::sin(1.3 * n), j2 = jiggle * std::cos(2.1 * n),
                     j3 = jiggle * std::sin(0.7 * n + 1);
        s += "create_atoms 1 single " + std::to_string(ix * a + j1) + " " +
            std::to_string(iy * a + j2) + " " + std::to_string(iz * a + j3) + " units box\n";
      }
  // atom n = 1 + ix + 2 iy + 4 iz
  const int edges[12][2] = {{1, 2}, {3, 4}, {5, 6}, {7, 8}, {1, 3}, {2, 4},
                            {5, 7}, {6, 8}, {1, 5}, {2, 6}, {3, 7}, {4, 8}};
  for (auto &e : edges)
    s += "create_bonds single/bond 1 " + std::to_string(e[0]) + " " + std::to_string(e[1]) +
        " special no\n";
  const int diag[4][2] = {{1, 8}, {2, 7}, {3, 6}, {4, 5}};
  for (auto &e : diag)
    s += "create_bonds single/bond 2 " + std::to_string(e[0]) + " " + std::to_string(e[1]) +
        " special no\n";
  s += "special_bonds lj/coul 0 1 1\n";    // recomputes the special list once
  return s;
}

const double K = 500.0, A = 1.0;
const double DIAG0 = 1.02 * std::sqrt(3.0);    // prestress: diagonals 2% long (struts)

}    // namespace

class BondViscoelastic : public LammpsTest {};

TEST_F(BondViscoelastic, EqualsHarmonicWithHalfK)
{
  // forces, energy and virial identical to bond_style harmonic with K = k/2
  std::vector<double> f_ve, f_h;
  double e_ve = 0, e_h = 0, p_ve = 0, p_h = 0;
  for (int pass = 0; pass < 2; ++pass) {
    restart_instance();
    commands(cube(A, 0.05));
    if (pass == 0) {
      command("bond_style viscoelastic");
      command("bond_coeff 1 " + std::to_string(K) + " 1.0");
      command("bond_coeff 2 " + std::to_string(K) + " " + std::to_string(DIAG0));
    } else {
      command("bond_style harmonic");
      command("bond_coeff 1 " + std::to_string(K / 2) + " 1.0");
      command("bond_coeff 2 " + std::to_string(K / 2) + " " + std::to_string(DIAG0));
    }
    commands("compute p all pressure NULL virial\nthermo_style custom step pe c_p\nrun 0 post no");
    (pass == 0 ? f_ve : f_h) = gather(lmp, "f");
    (pass == 0 ? e_ve : e_h) = equal("pe");
    (pass == 0 ? p_ve : p_h) = equal("c_p");
  }
  ASSERT_EQ(f_ve.size(), 24u);
  for (size_t i = 0; i < f_ve.size(); ++i) EXPECT_NEAR(f_ve[i], f_h[i], 1e-12 * K);
  EXPECT_NEAR(e_ve, e_h, 1e-12 * std::fabs(e_h));
  EXPECT_GT(e_h, 0.0);
  EXPECT_NEAR(p_ve, p_h, 1e-12 * std::fabs(p_h));
}

TEST_F(BondViscoelastic, NewtonBondOnOffAgree)
{
  std::vector<double> f[2];
  for (int newton = 0; newton < 2; ++newton) {
    restart_instance();
    command(newton ? "newton on on" : "newton on off");
    commands(cube(A, 0.05, "p p p"));
    commands("comm_modify vel yes\nbond_style viscoelastic\nbond_coeff 1 500 1.0 2.0\n"
             "bond_coeff 2 500 1.6 2.0\nvelocity all create 1e24 4928 loop geom\nrun 0 post no");
    f[newton] = gather(lmp, "f");
  }
  for (size_t i = 0; i < f[0].size(); ++i) EXPECT_NEAR(f[0][i], f[1][i], 1e-12);
}

TEST_F(BondViscoelastic, SingleMatchesCompute)
{
  // compute bond/local calls single(): its energies and forces must match compute()
  commands(cube(A, 0.07));
  commands("comm_modify vel yes\nbond_style viscoelastic\nbond_coeff 1 500 1.0 3.0\n"
           "bond_coeff 2 700 0.0 1.5\nvelocity all create 1e24 991 loop geom\n"
           "compute bl all bond/local engpot force fx fy fz\n"
           "compute esum all reduce sum c_bl[1] inputs local\n"
           "thermo_style custom step pe c_esum\nrun 0 post no");
  EXPECT_NEAR(equal("c_esum"), equal("pe"), 1e-12 * equal("pe"));
}

TEST_F(BondViscoelastic, ZeroLengthCoincidentMassesNoNaN)
{
  commands("units si\natom_style bond\natom_modify map array\nregion box block -1 1 -1 1 -1 1\n"
           "create_box 1 box bond/types 1 extra/bond/per/atom 1\nmass 1 1.0\n"
           "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 0 0 0\n"
           "comm_modify vel yes\nbond_style viscoelastic\nbond_coeff 1 100 0.0 2.0\n"
           "create_bonds single/bond 1 1 2\nvelocity all set 0.1 0.2 0.3 sum no\n"
           "set atom 2 vx -0.1 vy -0.2 vz -0.3\nfix 1 all nve\nrun 10 post no");
  const auto x = gather(lmp, "x");
  for (double c : x) EXPECT_TRUE(std::isfinite(c));
  EXPECT_TRUE(std::isfinite(equal("pe")));
  // the isotropic link keeps the centre of mass at rest and damps the relative motion
  EXPECT_NEAR(x[0] + x[3], 0.0, 1e-14);
}

TEST_F(BondViscoelastic, NoSecularEnergyDriftUndampedCube)
{
  // mean total energy of the last tenth of 1e5 steps within 1e-6 of the first tenth's
  commands(cube(A, 0.05));
  command("bond_style viscoelastic");
  command("bond_coeff 1 500 1.0");
  command("bond_coeff 2 500 " + std::to_string(DIAG0));
  commands("velocity all create 3e23 12345 loop geom mom yes rot yes\ntimestep 5e-4\nfix 1 all nve\n"
           "variable etot equal etotal\n"
           "fix avg all ave/time 1 10000 10000 v_etot\nthermo 10000\n"
           "run 10000 post no");
  const double first = equal("f_avg");
  command("run 80000 post no");
  command("run 10000 post no");
  const double last = equal("f_avg");
  EXPECT_GT(first, 0.0);
  EXPECT_NEAR(last, first, 1e-6 * std::fabs(first));
  std::cout << "[ MEASURED ] mean energy, last tenth vs first tenth of 1e5 steps: relative "
            << std::fabs(last - first) / std::fabs(first) << "\n";
}

TEST_F(BondViscoelastic, DampedDecayRateMatchesAnalytic)
{
  // two unit masses on one damped link: the envelope of r - r0 decays as exp(-gamma t/(2 m_eff))
  const double k = 400.0, gamma = 0.8, m = 1.0, meff = m / 2, dt = 1e-4;
  commands("units si\natom_style bond\natom_modify map array\nregion box block -2 3 -2 2 -2 2\n"
           "create_box 1 box bond/types 1 extra/bond/per/atom 1\nmass 1 1.0\n"
           "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 1.1 0 0\ncomm_modify vel yes\n"
           "bond_style viscoelastic\n");
  command("bond_coeff 1 " + std::to_string(k) + " 1.0 " + std::to_string(gamma));
  commands("create_bonds single/bond 1 1 2\nfix 1 all nve\ntimestep " + std::to_string(dt) +
           "\nvariable dr equal x[2]-x[1]-1.0\nthermo_style custom step v_dr\nrun 0 post no");
  // sample the stretch every step over ~12 periods, fit the log of the peaks
  std::vector<double> tpk, lpk;
  double prev2 = equal("v_dr"), prev1 = prev2;
  const int nsteps = static_cast<int>(12 * 2 * M_PI / std::sqrt(k / meff) / dt);
  for (int s = 1; s <= nsteps; ++s) {
    command("run 1 pre no post no");
    const double cur = equal("v_dr");
    if (prev1 > prev2 && prev1 >= cur && prev1 > 0) {
      tpk.push_back((s - 1) * dt);
      lpk.push_back(std::log(prev1));
    }
    prev2 = prev1;
    prev1 = cur;
  }
  ASSERT_GE(tpk.size(), 8u);
  double st = 0, sl = 0, stt = 0, stl = 0;
  const double n = tpk.size();
  for (size_t i = 0; i < tpk.size(); ++i) {
    st += tpk[i];
    sl += lpk[i];
    stt += tpk[i] * tpk[i];
    stl += tpk[i] * lpk[i];
  }
  const double slope = (n * stl - st * sl) / (n * stt - st * st);
  EXPECT_NEAR(slope, -gamma / (2 * meff), 0.01 * gamma / (2 * meff));
  std::cout << "[ MEASURED ] damped envelope rate " << slope << " vs analytic "
            << -gamma / (2 * meff) << "\n";
}

TEST_F(BondViscoelastic, BadInputClearErrors)
{
  const std::string setup = cube(A, 0.0) + "bond_style viscoelastic\n";
  commands(setup);
  EXPECT_THAT(error_of("bond_coeff 1 500"), HasSubstr("expected 'bond_coeff T k r0 [gamma]'"));
  EXPECT_THAT(error_of("bond_coeff 1 500 1.0 0.1 7"), HasSubstr("got 5 args"));
  EXPECT_THAT(error_of("bond_coeff 1 -5 1.0"), HasSubstr("k = -5 is out of range"));
  EXPECT_THAT(error_of("bond_coeff 1 5 -1.0"), HasSubstr("r0 = -1.0 is out of range"));
  EXPECT_THAT(error_of("bond_coeff 1 5 1.0 -2"), HasSubstr("gamma = -2 is out of range"));
  EXPECT_THAT(error_of("bond_coeff 1 nan 1.0"), HasSubstr("Expected floating point"));
  EXPECT_THAT(error_of("bond_coeff 3 5 1.0"), HasSubstr("Numeric index 3 is out of bounds"));
  restart_instance();
  commands(setup + "bond_coeff * 500 1.0 0.5\n");
  EXPECT_THAT(error_of("run 0"), HasSubstr("comm_modify vel yes"));
}

TEST(BondViscoelasticPlugin, MissingPluginIsAClearError)
{
  std::string out;
  int rc = run_lmp("units si\natom_style bond\nbond_style viscoelastic\n", out, "env -u LAMMPS_PLUGIN_PATH");
  EXPECT_NE(rc, 0);
  EXPECT_THAT(out, HasSubstr("Unrecognized bond style 'viscoelastic'"));
  rc = run_lmp("plugin load /nonexistent/cementplugin.so\n", out, "env -u LAMMPS_PLUGIN_PATH");
  EXPECT_THAT(out, HasSubstr("/nonexistent/cementplugin.so"));
}

TEST(BondViscoelasticPlugin, LoadsFromPluginPathAndByName)
{
  // LAMMPS_PLUGIN_PATH: loaded at start-up, listed by `plugin list`
  std::string out;
  int rc = run_lmp("plugin list\n", out, std::string("LAMMPS_PLUGIN_PATH=") + CEMENT_BINARY_DIR);
  EXPECT_EQ(rc, 0) << out;
  EXPECT_THAT(out, HasSubstr("bond style plugin viscoelastic"));
  // plugin load: LAMMPS prints each style's info, which carries the package version
  rc = run_lmp(std::string("plugin load ") + CEMENT_PLUGIN + "\nplugin list\n", out,
               "env -u LAMMPS_PLUGIN_PATH");
  EXPECT_EQ(rc, 0) << out;
  EXPECT_THAT(out, MatchesRegex("(.|\n)*Loading plugin: CEMENT v[0-9]+\\.[0-9]+\\.[0-9]+ bond style "
                                "viscoelastic(.|\n)*"));
  EXPECT_THAT(out, HasSubstr("bond style plugin viscoelastic"));
}

// ---- fix adapt and restart files are checked as bond_coeff is ---------------------------

namespace {

const char *TWO_MASSES = "units si\natom_style bond\natom_modify map array\nboundary f f f\n"
                         "comm_modify vel yes\nregion box block -5 5 -5 5 -5 5\n"
                         "create_box 1 box bond/types 1 extra/bond/per/atom 1\nmass 1 1.0\n"
                         "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 1.1 0 0\n"
                         "bond_style viscoelastic\nbond_coeff 1 432.125 1.0625 3.0625\n"
                         "create_bonds single/bond 1 1 2\nfix 1 all nve\n";

}    // namespace

TEST_F(BondViscoelastic, FixAdaptCheckedAsBondCoeff)
{
  commands(TWO_MASSES);
  // a valid change works
  commands("variable kk equal 1000\nfix ad all adapt 1 bond viscoelastic k 1 v_kk\nrun 0 post no");
  EXPECT_NEAR(equal("fx[1]"), 1000 * 0.0375, 1e-9);
  // a bad one is named as bond_coeff names it, before it reaches a force
  EXPECT_THAT(error_of("variable kk delete\nvariable kk equal -1\nrun 0 post no"),
              HasSubstr("Bond viscoelastic type 1 (as changed since bond_coeff, e.g. by fix "
                        "adapt): k = -1 is out of range (must be finite and >= 0)"));
  restart_instance();
  commands(TWO_MASSES);
  EXPECT_THAT(error_of("variable rr equal 1e200*1e200\n"
                       "fix ad all adapt 1 bond viscoelastic r0 1 v_rr\nrun 0 post no"),
              HasSubstr("r0 = inf is out of range"));
  // during a run: the step where it goes wrong
  restart_instance();
  commands(TWO_MASSES);
  EXPECT_THAT(error_of("variable gg equal 3-step\n"
                       "fix ad all adapt 1 bond viscoelastic gamma 1 v_gg\nrun 10 post no"),
              HasSubstr("gamma = -1 is out of range"));
  // switching the damping on without ghost velocities
  restart_instance();
  commands(std::string(TWO_MASSES) + "comm_modify vel no\nbond_coeff 1 432.125 1.0625 0\n");
  EXPECT_THAT(error_of("variable gg equal 2\n"
                       "fix ad all adapt 1 bond viscoelastic gamma 1 v_gg\nrun 0 post no"),
              HasSubstr("gamma = 2 > 0 (bond type 1) needs the velocities of ghost atoms"));
}

TEST_F(BondViscoelastic, RestartCoefficientsCheckedAsBondCoeff)
{
  const std::string file = std::string(CEMENT_BINARY_DIR) + "/bond_viscoelastic_corrupt.restart";
  const struct {
    double from, to;
    const char *message;
  } cases[] = {
      {432.125, -1.0, "Bond viscoelastic type 1 in the restart file: k = -1 is out of range"},
      {1.0625, std::nan(""), "Bond viscoelastic type 1 in the restart file: r0 = nan is out of "
                             "range (must be finite and >= 0)"},
      {3.0625, HUGE_VAL, "Bond viscoelastic type 1 in the restart file: gamma = inf is out of "
                         "range"},
  };
  for (const auto &c : cases) {
    restart_instance();
    commands(std::string(TWO_MASSES) + "write_restart " + file);
    ASSERT_TRUE(patch_double(file, c.from, c.to));
    restart_instance();
    EXPECT_THAT(error_of("read_restart " + file), HasSubstr(c.message));
  }
  // untouched, it reads back and runs
  restart_instance();
  commands(std::string(TWO_MASSES) + "write_restart " + file);
  restart_instance();
  commands("read_restart " + file + "\nfix 1 all nve\nrun 0 post no");
  EXPECT_NEAR(equal("fx[1]"), 432.125 * 0.0375, 1e-9);
  std::remove(file.c_str());
}

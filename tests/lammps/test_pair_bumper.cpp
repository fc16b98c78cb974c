/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// LAMMPS-driven tests of pair_style bumper (SPEC 1.3).
#include "cement_test.h"

#include "bumper.h"

#include "gmock/gmock.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

using namespace CementTest;
using ::testing::HasSubstr;

namespace {

// Two masses m1 (at the origin) and m2 (at L + gap) on the x axis, approaching at relative
// speed 1 (each at 1/2); the bumper between them has k, L = 1, gamma.
// `style` is "bumper" or "gran" (pair_style gran/hooke, the same normal law, see below).
std::string two_masses(double m1, double m2, const std::string &atom_style = "atomic")
{
  std::string s = "units si\natom_style " + atom_style +
      "\natom_modify map array\nboundary f f f\ncomm_modify vel yes\n"
      "region box block -5 5 -5 5 -5 5\ncreate_box 2 box\n"
      "create_atoms 1 single 0 0 0\ncreate_atoms 2 single 1.01 0 0\n";
  if (atom_style == "sphere")
    s += "set type * diameter 1.0\nset type 1 mass " + num(m1) + "\nset type 2 mass " + num(m2) + "\n";
  else
    s += "mass 1 " + num(m1) + "\nmass 2 " + num(m2) + "\n";
  s += "velocity all set 0 0 0\nset atom 1 vx 0.5\nset atom 2 vx -0.5\n"
       "variable vrel equal vx[2]-vx[1]\n";
  return s;
}

// Runs the collision set up in `lmp` to its end (until the masses have parted); returns the
// coefficient of restitution, and the largest relative deviation of the total energy from its
// initial value along the way (chunks of `chunk` steps).
double collide(LAMMPS_NS::LAMMPS *lmp, double k, double meff, double dt, double *drift = nullptr,
               int chunk = 0)
{
  const double tc = CementKernel::bumper_contact_time(k, meff);
  const int nsteps = static_cast<int>((tc + 0.05) / dt) + 1;    // gap 0.01 each way, and margin
  command(lmp, "timestep " + num(dt));
  command(lmp, "fix nve all nve");
  command(lmp, "thermo 0");
  command(lmp, "run 0 post no");
  const double vin = -equal(lmp, "v_vrel");
  if (drift) {
    const double e0 = equal(lmp, "etotal");
    double worst = 0.0;
    for (int done = 0; done < nsteps; done += chunk) {
      command(lmp, "run " + std::to_string(chunk) + " pre no post no");
      worst = std::max(worst, std::fabs(equal(lmp, "etotal") - e0) / e0);
    }
    *drift = worst;
  } else {
    command(lmp, "run " + std::to_string(nsteps) + " post no");
  }
  EXPECT_GT(equal(lmp, "x[2]-x[1]"), 1.0);    // parted
  EXPECT_EQ(equal(lmp, "pe"), 0.0);
  return equal(lmp, "v_vrel") / vin;
}

// A jiggled cloud of 27 masses of two types, many pairs overlapping, moving.
std::string cloud(const std::string &boundary = "p p p")
{
  std::string s = "units si\natom_style atomic\natom_modify map array\nboundary " + boundary +
      "\ncomm_modify vel yes\nregion box block 0 3 0 3 0 3\ncreate_box 2 box\n";
  int n = 0;
  for (int iz = 0; iz < 3; ++iz)
    for (int iy = 0; iy < 3; ++iy)
      for (int ix = 0; ix < 3; ++ix) {
        ++n;
        const double jx = 0.15 * std::sin(1.3 * n), jy = 0.15 * std::cos(2.1 * n),
                     jz = 0.15 * std::sin(0.7 * n + 1);
        s += "create_atoms " + std::to_string(1 + n % 2) + " single " + num(ix + 0.5 + jx) + " " +
            num(iy + 0.5 + jy) + " " + num(iz + 0.5 + jz) + " units box\n";
      }
  s += "mass 1 1.0\nmass 2 2.5\nvelocity all create 1e23 4928 loop geom\n";
  return s;
}

const std::string CLOUD_PAIR = "pair_style bumper 1.3\npair_coeff 1 1 1000 1.1 5.0\n"
                               "pair_coeff 2 2 400 0.9 2.0 1.2\n";

}    // namespace

class PairBumper : public LammpsTest {};

// ---- the head-on collision --------------------------------------------------------------------

TEST_F(PairBumper, RestitutionMatchesTextbookFormulaAtSmallDamping)
{
  // while the clamp barely matters (zeta <= 0.05), e = exp(-pi zeta / sqrt(1 - zeta^2)) within 1%
  const double k = 1000.0, m1 = 1.0, m2 = 3.0, meff = m1 * m2 / (m1 + m2);
  for (double zeta : {0.02, 0.05}) {
    restart_instance();
    const double gamma = zeta * 2.0 * std::sqrt(k * meff);
    commands(two_masses(m1, m2) + "pair_style bumper 1.2\npair_coeff * * " + num(k) + " 1.0 " +
             num(gamma));
    const double e = collide(lmp, k, meff, CementKernel::bumper_contact_time(k, meff) / 4000);
    const double e_lin = CementKernel::bumper_restitution_linear(k, gamma, meff);
    printf("[ measured ] zeta = %g: e = %.6f, textbook %.6f (%+.2e)\n", zeta, e, e_lin, e / e_lin - 1);
    EXPECT_NEAR(e, e_lin, 0.01 * e_lin) << "zeta=" << zeta;
    EXPECT_LT(e, 1.0);
  }
}

TEST_F(PairBumper, RestitutionMatchesClampedFormulaAtAnyDamping)
{
  // where the clamp matters, the exact restitution of the clamped bumper (kernels/bumper.h)
  const double k = 1000.0, m1 = 1.0, m2 = 3.0, meff = m1 * m2 / (m1 + m2);
  for (double zeta : {0.05, 0.2, 0.5}) {
    restart_instance();
    const double gamma = zeta * 2.0 * std::sqrt(k * meff);
    commands(two_masses(m1, m2) + "pair_style bumper 1.2\npair_coeff * * " + num(k) + " 1.0 " +
             num(gamma));
    const double e = collide(lmp, k, meff, CementKernel::bumper_contact_time(k, meff) / 4000);
    const double e_cl = CementKernel::bumper_restitution_clamped(k, gamma, meff);
    printf("[ measured ] zeta = %g: e = %.6f, clamped %.6f (%+.2e), textbook %.6f\n", zeta, e, e_cl,
           e / e_cl - 1, CementKernel::bumper_restitution_linear(k, gamma, meff));
    EXPECT_NEAR(e, e_cl, 2e-3 * e_cl) << "zeta=" << zeta;
    // and the momentum is conserved
    EXPECT_NEAR(equal("mass[1]*vx[1]+mass[2]*vx[2]"), 0.5 * m1 - 0.5 * m2, 1e-12);
  }
}

TEST_F(PairBumper, ExactlyElasticWithoutDamping)
{
  // gamma = 0: energy conserved to 1e-8 all through the collision at dt = contact time / 17000
  const double k = 1000.0, m1 = 1.0, m2 = 3.0, meff = m1 * m2 / (m1 + m2);
  commands(two_masses(m1, m2) + "pair_style bumper 1.2\npair_coeff * * 1000 1.0\n");
  double drift = 1.0;
  const double e = collide(lmp, k, meff, CementKernel::bumper_contact_time(k, meff) / 17000, &drift, 250);
  printf("[ measured ] gamma = 0: largest |dE|/E over the collision %.2e, e - 1 = %.2e\n", drift, e - 1);
  EXPECT_LT(drift, 1e-8);
  EXPECT_NEAR(e, 1.0, 1e-8);
}

// ---- the built-ins where they coincide ----------------------------------------------------------

TEST_F(PairBumper, EqualsHarmonicCutWithoutDamping)
{
  // harmonic/cut: E = K (rc - r)^2, so K = k/2, rc = L; forces, energy and virial agree
  std::vector<double> f[2];
  double e[2], p[2];
  for (int pass = 0; pass < 2; ++pass) {
    restart_instance();
    commands(cloud());
    if (pass == 0)
      commands("pair_style bumper 1.3\npair_coeff 1 1 1000 1.1\npair_coeff 2 2 400 0.9\n"
               "pair_coeff 1 2 700 1.2");
    else
      commands("pair_style harmonic/cut\npair_coeff 1 1 500 1.1\npair_coeff 2 2 200 0.9\n"
               "pair_coeff 1 2 350 1.2");
    commands("compute p all pressure NULL virial\nthermo_style custom step pe c_p\nrun 0 post no");
    f[pass] = gather(lmp, "f");
    e[pass] = equal("pe");
    p[pass] = equal("c_p");
  }
  ASSERT_EQ(f[0].size(), 81u);
  double fmax = 0.0;
  for (size_t i = 0; i < f[0].size(); ++i) {
    EXPECT_NEAR(f[0][i], f[1][i], 1e-10);
    fmax = std::max(fmax, std::fabs(f[1][i]));
  }
  EXPECT_GT(fmax, 10.0);    // the cloud does overlap
  EXPECT_NEAR(e[0], e[1], 1e-12 * e[1]);
  EXPECT_NEAR(p[0], p[1], 1e-12 * std::fabs(p[1]));
}

TEST_F(PairBumper, CollisionAgreesWithGranHookeWithoutFriction)
{
  // gran/hooke's normal force kn delta - m_eff gamma_n v_n (limit_damping: clamped at 0) is the
  // bumper with kn = k, gamma_n = gamma / m_eff, diameters L, no tangential force (kt = xmu = 0)
  const double k = 1000.0, m1 = 1.0, m2 = 3.0, meff = m1 * m2 / (m1 + m2);
  for (double gamma : {0.0, 6.0, 20.0}) {
    double e[2], x[2][2];
    for (int pass = 0; pass < 2; ++pass) {
      restart_instance();
      commands(two_masses(m1, m2, "sphere"));
      if (pass == 0)
        commands("pair_style bumper 1.0\npair_coeff * * " + num(k) + " 1.0 " + num(gamma));
      else
        commands("pair_style gran/hooke " + num(k) + " 0.0 " + num(gamma / meff) +
                 " 0.0 0.0 0 limit_damping\npair_coeff * *");
      e[pass] = collide(lmp, k, meff, 1e-5);
      x[pass][0] = equal("x[1]");
      x[pass][1] = equal("x[2]");
    }
    EXPECT_NEAR(e[0], e[1], 1e-12) << "gamma=" << gamma;
    EXPECT_NEAR(x[0][0], x[1][0], 1e-12);
    EXPECT_NEAR(x[0][1], x[1][1], 1e-12);
  }
}

// ---- the invariances -------------------------------------------------------------------------------

TEST_F(PairBumper, NewtonPairOnOffAgree)
{
  std::vector<double> f[2];
  double e[2], p[2];
  for (int newton = 0; newton < 2; ++newton) {
    restart_instance();
    command(newton ? "newton on" : "newton off");
    commands(cloud() + CLOUD_PAIR);
    commands("compute p all pressure NULL virial\nthermo_style custom step pe c_p\n"
             "fix 1 all nve\nrun 20 post no");
    f[newton] = gather(lmp, "f");
    e[newton] = equal("pe");
    p[newton] = equal("c_p");
  }
  for (size_t i = 0; i < f[0].size(); ++i) EXPECT_NEAR(f[0][i], f[1][i], 1e-10);
  EXPECT_NEAR(e[0], e[1], 1e-12 * e[1]);
  EXPECT_NEAR(p[0], p[1], 1e-12 * std::fabs(p[1]));
}

TEST_F(PairBumper, SingleMatchesCompute)
{
  // compute pair/local calls single(): energies sum to pe; on one pair, force and extras
  commands(cloud() + CLOUD_PAIR +
           "compute pl all pair/local eng\ncompute esum all reduce sum c_pl inputs local\n"
           "thermo_style custom step pe c_esum\nrun 0 post no");
  EXPECT_GT(equal("pe"), 0.0);
  EXPECT_NEAR(equal("c_esum"), equal("pe"), 1e-12 * equal("pe"));

  restart_instance();
  commands(two_masses(1.0, 3.0) + "pair_style bumper 1.2\npair_coeff * * 1000 1.0 20.0\n"
           "set atom 2 x 0.9 y 0.1\ncompute pl all pair/local dist force p1 p2\n"
           "compute d all reduce sum c_pl[1] inputs local\ncompute fn all reduce sum c_pl[2] inputs local\n"
           "compute p1 all reduce sum c_pl[3] inputs local\ncompute p2 all reduce sum c_pl[4] inputs local\n"
           "thermo_style custom step c_d c_fn c_p1 c_p2\nrun 0 post no");
  const double r = std::sqrt(0.81 + 0.01), vn = -0.9 / r;    // v_2 - v_1 = -1 along x
  const double fexp = 1000.0 * (1.0 - r) - 20.0 * vn;
  EXPECT_NEAR(equal("c_d"), r, 1e-14);
  EXPECT_NEAR(equal("c_fn"), fexp, 1e-10);
  EXPECT_NEAR(equal("fx[1]"), -fexp * 0.9 / r, 1e-10);
  EXPECT_NEAR(equal("c_p1"), 1.0 - r, 1e-14);
  EXPECT_NEAR(equal("c_p2"), vn, 1e-14);
}

TEST_F(PairBumper, RestartAndDataFileRoundTrips)
{
  // run 0 after the run: the damping then sees full-step velocities, as after a restart
  commands(cloud() + CLOUD_PAIR + "fix 1 all nve\nrun 10 post no\nrun 0 post no\n");
  const auto f0 = gather(lmp, "f");
  const double e0 = equal("pe");
  commands("write_restart /tmp/pair_bumper_test.restart\n"
           "write_data /tmp/pair_bumper_test.data pair ij");
  for (const char *how : {"read_restart /tmp/pair_bumper_test.restart",
                          "units si\natom_style atomic\natom_modify map array\n"
                          "comm_modify vel yes\npair_style bumper 1.3\n"
                          "read_data /tmp/pair_bumper_test.data"}) {
    restart_instance();
    commands(how);
    command("run 0 post no");
    const auto f1 = gather(lmp, "f");
    ASSERT_EQ(f0.size(), f1.size());
    for (size_t i = 0; i < f0.size(); ++i) EXPECT_NEAR(f0[i], f1[i], 1e-12) << how;
    EXPECT_NEAR(equal("pe"), e0, 1e-14 * e0);
  }
  std::remove("/tmp/pair_bumper_test.restart");
  std::remove("/tmp/pair_bumper_test.data");
}

TEST_F(PairBumper, MixingRule)
{
  // unlike types: k and gamma in series (2 a b / (a + b)), L the mean, cutoff the mean
  commands(two_masses(1.0, 3.0) +
           "pair_style bumper 2.0\npair_coeff 1 1 1000 1.0 10.0\npair_coeff 2 2 250 1.4 40.0 1.6\n"
           "set atom 2 x 1.1\nvelocity all set 0 0 0\nrun 0 post no");
  // k_12 = 400, L_12 = 1.2, at r = 1.1: F = 40, pushing atom 1 to -x
  EXPECT_NEAR(equal("fx[1]"), -40.0, 1e-10);
  EXPECT_NEAR(equal("pe"), 0.5 * 400.0 * 0.01, 1e-12);
  // write_data ... pair ij shows the mixed coefficients
  command("write_data /tmp/pair_bumper_mix.data pair ij");
  FILE *fp = fopen("/tmp/pair_bumper_mix.data", "r");
  ASSERT_NE(fp, nullptr);
  std::string text;
  char line[512];
  while (fgets(line, sizeof(line), fp)) text += line;
  fclose(fp);
  std::remove("/tmp/pair_bumper_mix.data");
  EXPECT_THAT(text, HasSubstr("\n1 2 400 1.2 16 1.8\n"));
}

TEST_F(PairBumper, FixAdaptChangesCoefficients)
{
  commands(two_masses(1.0, 3.0) + "pair_style bumper 1.5\npair_coeff * * 1000 1.0\n"
           "set atom 2 x 0.9\nvelocity all set 0 0 0\nvariable kk equal 3000\nvariable LL equal 1.2\n"
           "fix ad all adapt 1 pair bumper k * * v_kk pair bumper L * * v_LL\nrun 0 post no");
  EXPECT_NEAR(equal("fx[2]"), 3000.0 * 0.3, 1e-10);
  // a threshold beyond the cutoff is refused
  EXPECT_THAT(error_of("variable LL delete\nvariable LL equal 1.6\nrun 1 post no"),
              HasSubstr("smaller than the threshold L = 1.6"));
}

TEST_F(PairBumper, CoincidentMassesNoNaN)
{
  commands(two_masses(1.0, 1.0) + "pair_style bumper 1.2\npair_coeff * * 1000 1.0 5.0\n"
           "set atom 2 x 0.0\nvelocity all set 0 0 0\nrun 0 post no");
  EXPECT_EQ(equal("fx[1]"), 0.0);
  EXPECT_NEAR(equal("pe"), 500.0, 1e-12);
  commands("set atom 2 x 1e-9\ntimestep 1e-3\nfix 1 all nve\nrun 5 post no");
  for (double c : gather(lmp, "x")) EXPECT_TRUE(std::isfinite(c));
  EXPECT_GT(equal("x[2]-x[1]"), 1e-3);    // pushed apart
}

// ---- the ways a scene limits its bumpers ------------------------------------------------------------

TEST_F(PairBumper, NeighModifyExcludeMoleculeIntra)
{
  // molecule 1 = atoms 1, 2; molecule 2 = atoms 3, 4; on a line 0.5 apart, L = 1: only the
  // pairs across molecules (2-3 at 0.5, 1-3 and 2-4 at 1.0: nothing, 1-4: nothing) bump
  commands("units si\natom_style bond\natom_modify map array\nboundary f f f\n"
           "region box block -5 5 -5 5 -5 5\ncreate_box 1 box\nmass 1 1.0\n"
           "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 0.5 0 0\n"
           "create_atoms 1 single 1.0 0 0\ncreate_atoms 1 single 1.5 0 0\n"
           "set atom 1*2 mol 1\nset atom 3*4 mol 2\n"
           "pair_style bumper 1.2\npair_coeff * * 1000 1.0\nrun 0 post no");
  // without the exclusion: 1-2, 2-3, 3-4 at 0.5 (500 N each)
  EXPECT_NEAR(equal("fx[1]"), -500.0, 1e-10);
  EXPECT_NEAR(equal("pe"), 3 * 0.5 * 1000 * 0.25, 1e-10);
  commands("neigh_modify exclude molecule/intra all\nrun 0 post no");
  EXPECT_NEAR(equal("fx[1]"), 0.0, 1e-12);
  EXPECT_NEAR(equal("fx[2]"), -500.0, 1e-10);
  EXPECT_NEAR(equal("fx[3]"), 500.0, 1e-10);
  EXPECT_NEAR(equal("fx[4]"), 0.0, 1e-12);
  EXPECT_NEAR(equal("pe"), 0.5 * 1000 * 0.25, 1e-10);
}

TEST_F(PairBumper, SpecialBondsWeightTheBumperBetweenBondedMasses)
{
  const std::string scene =
      "units si\natom_style bond\natom_modify map array\nboundary f f f\n"
      "region box block -5 5 -5 5 -5 5\ncreate_box 1 box bond/types 1 extra/bond/per/atom 1 "
      "extra/special/per/atom 2\nmass 1 1.0\n"
      "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 0.8 0 0\n"
      "bond_style zero\nbond_coeff 1\ncreate_bonds single/bond 1 1 2\n"
      "pair_style bumper 1.2\npair_coeff * * 1000 1.0\n";
  for (double w : {0.0, 0.5, 1.0}) {
    restart_instance();
    commands(scene + "special_bonds lj " + num(w) + " 1 1\nrun 0 post no");
    EXPECT_NEAR(equal("fx[2]"), w * 200.0, 1e-10) << "w=" << w;
    EXPECT_NEAR(equal("pe"), w * 0.5 * 1000 * 0.04, 1e-10) << "w=" << w;
  }
}

TEST_F(PairBumper, TurningABondOffKeepsTheExclusionUntilSpecialIsUpdated)
{
  // a bond turned off (or set to type 0) leaves the pair in the special list: the bumper stays
  // excluded until the list is rebuilt (here delete_bonds ... special)
  commands("units si\natom_style bond\natom_modify map array\nboundary f f f\n"
           "region box block -5 5 -5 5 -5 5\ncreate_box 1 box bond/types 1 extra/bond/per/atom 1 "
           "extra/special/per/atom 2\nmass 1 1.0\n"
           "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 0.8 0 0\n"
           "bond_style zero\nbond_coeff 1\ncreate_bonds single/bond 1 1 2\n"
           "special_bonds lj 0 1 1\npair_style bumper 1.2\npair_coeff * * 1000 1.0\n"
           "run 0 post no");
  EXPECT_NEAR(equal("fx[2]"), 0.0, 1e-12);
  commands("delete_bonds all bond 1\nrun 0 post no");
  EXPECT_NEAR(equal("fx[2]"), 0.0, 1e-12);
  commands("delete_bonds all bond 1 remove special\nrun 0 post no");
  EXPECT_NEAR(equal("fx[2]"), 200.0, 1e-10);
}

TEST_F(PairBumper, BrokenBpmBondLetsTheMassesBumpAgain)
{
  // bpm/spring breaks bonds (type 0) and its fix update/special/bonds takes the pair out of the
  // special list: bumper excluded while bonded (special lj 0), acting after the break
  commands("units si\natom_style bond\natom_modify map array\nboundary f f f\nnewton on off\n"
           "comm_modify vel yes\nregion box block -5 5 -5 5 -5 5\n"
           "create_box 1 box bond/types 1 extra/bond/per/atom 1 extra/special/per/atom 2\n"
           "mass 1 1.0\ncreate_atoms 1 single 0 0 0\ncreate_atoms 1 single 0.8 0 0\n"
           "special_bonds lj 0 1 1 coul 1 1 1\n"
           "bond_style bpm/spring\nbond_coeff 1 100.0 0.05 0.0\ncreate_bonds single/bond 1 1 2\n"
           "pair_style bumper 1.2\npair_coeff * * 1000 1.0\n"
           "compute nb all nbond/atom\ncompute nbsum all reduce sum c_nb\n"
           "thermo_style custom step pe c_nbsum\nrun 0 post no");
  EXPECT_EQ(equal("c_nbsum"), 2.0);
  EXPECT_NEAR(equal("fx[2]"), 0.0, 1e-12);    // the bond is at rest, the bumper excluded
  // pull apart: kinetic energy 0.25 J against 100 * (0.05 * 0.8)^2 / 2 = 0.08 J to break
  commands("set atom 1 vx -0.5\nset atom 2 vx 0.5\ntimestep 1e-3\nfix 1 all nve\nrun 200 post no");
  EXPECT_EQ(equal("c_nbsum"), 0.0);    // broken
  // put them back at 0.8: the bumper pushes again, 1000 * 0.2
  commands("unfix 1\nset atom 1 x 0 vx 0\nset atom 2 x 0.8 vx 0\nrun 0 post no");
  EXPECT_NEAR(equal("fx[2]"), 200.0, 1e-10);
  EXPECT_NEAR(equal("fx[1]"), -200.0, 1e-10);
}

TEST_F(PairBumper, HybridOverlay)
{
  // bumpers among type 1 only, overlaid on harmonic/cut for all: the sum of the two, and no
  // bumper across types
  std::vector<double> f[3];
  const std::string styles[3] = {
      "pair_style hybrid/overlay bumper 1.3 harmonic/cut\npair_coeff 1 1 bumper 1000 1.1 5.0\n"
      "pair_coeff * * harmonic/cut 50 1.0",
      "pair_style bumper 1.3\npair_coeff 1 1 1000 1.1 5.0\npair_coeff 2 2 0 1.0\npair_coeff 1 2 0 1.0",
      "pair_style harmonic/cut\npair_coeff * * 50 1.0"};
  for (int pass = 0; pass < 3; ++pass) {
    restart_instance();
    commands(cloud() + styles[pass] + "\nrun 0 post no");
    f[pass] = gather(lmp, "f");
  }
  double fmax = 0.0;
  for (size_t i = 0; i < f[0].size(); ++i) {
    EXPECT_NEAR(f[0][i], f[1][i] + f[2][i], 1e-10);
    fmax = std::max(fmax, std::fabs(f[1][i]));
  }
  EXPECT_GT(fmax, 10.0);
}

TEST(PairBumperInput, HeadOnInputAgreesWithGranHookeAndTheory)
{
  // inputs/bumper_headon.in: the shipped comparison runs and says what the tests say
  std::ifstream in(source_path("inputs/bumper_headon.in"));
  ASSERT_TRUE(in.good());
  std::stringstream text;
  text << in.rdbuf();
  std::string out;
  const int rc = run_lmp("variable zeta index 0.3\n" + text.str(), out);
  ASSERT_EQ(rc, 0) << out;
  const std::regex line("RESULT (bumper|gran): zeta = 0.3: e = ([0-9.]+); clamped bumper ([0-9.]+); "
                        "textbook linear dashpot ([0-9.]+)");
  double e[2] = {-1, -1}, e_cl = 0, e_lin = 0;
  for (auto it = std::sregex_iterator(out.begin(), out.end(), line); it != std::sregex_iterator(); ++it) {
    e[(*it)[1] == "bumper" ? 0 : 1] = std::stod((*it)[2]);
    e_cl = std::stod((*it)[3]);
    e_lin = std::stod((*it)[4]);
  }
  ASSERT_GT(e[0], 0.0) << out;
  ASSERT_GT(e[1], 0.0) << out;
  EXPECT_EQ(e[0], e[1]);
  const double k = 1000.0, meff = 0.75, gamma = 0.3 * 2 * std::sqrt(k * meff);
  EXPECT_NEAR(e_cl, CementKernel::bumper_restitution_clamped(k, gamma, meff), 1e-6);
  EXPECT_NEAR(e_lin, CementKernel::bumper_restitution_linear(k, gamma, meff), 1e-6);
  EXPECT_NEAR(e[0], e_cl, 2e-3 * e_cl);
}

// ---- bad input -----------------------------------------------------------------------------------

TEST_F(PairBumper, BadInputClearErrors)
{
  const std::string setup = two_masses(1.0, 1.0);
  commands(setup);
  EXPECT_THAT(error_of("pair_style bumper"), HasSubstr("expected 'pair_style bumper Rc'"));
  EXPECT_THAT(error_of("pair_style bumper 1.0 2.0"), HasSubstr("got 2 args"));
  EXPECT_THAT(error_of("pair_style bumper -1"), HasSubstr("Rc = -1 is out of range"));
  EXPECT_THAT(error_of("pair_style bumper 0"), HasSubstr("Rc = 0 is out of range"));
  EXPECT_THAT(error_of("pair_style bumper 1e400"), HasSubstr("Floating point number 1e400"));
  restart_instance();
  commands(setup + "pair_style bumper 1.5\n");
  EXPECT_THAT(error_of("pair_coeff * * 1000"), HasSubstr("expected 'pair_coeff I J k L [gamma [cutoff]]'"));
  EXPECT_THAT(error_of("pair_coeff * * 1000 1.0 1 1.2 7"), HasSubstr("got 7 args"));
  EXPECT_THAT(error_of("pair_coeff * * -5 1.0"), HasSubstr("k = -5 is out of range (must be finite and >= 0)"));
  EXPECT_THAT(error_of("pair_coeff * * 1e400 1.0"), HasSubstr("Floating point number 1e400"));
  EXPECT_THAT(error_of("pair_coeff * * 5 0"), HasSubstr("L = 0 is out of range (must be finite and > 0)"));
  EXPECT_THAT(error_of("pair_coeff * * 5 -1.0"), HasSubstr("L = -1.0 is out of range"));
  EXPECT_THAT(error_of("pair_coeff * * 5 1.0 -2"), HasSubstr("gamma = -2 is out of range (must be finite and >= 0)"));
  EXPECT_THAT(error_of("pair_coeff * * 5 1.0 1 0"), HasSubstr("cutoff = 0 is out of range (must be finite and > 0)"));
  EXPECT_THAT(error_of("pair_coeff * * 5 1.0 1 -3"), HasSubstr("cutoff = -3 is out of range"));
  EXPECT_THAT(error_of("pair_coeff * * nan 1.0"), HasSubstr("Expected floating point"));
  EXPECT_THAT(error_of("pair_coeff 3 3 5 1.0"), HasSubstr("Numeric index 3 is out of bounds"));
  // the cutoff must reach the threshold: the global one, a pair's own, and after a change
  EXPECT_THAT(error_of("pair_coeff * * 5 2.0"),
              HasSubstr("the cutoff 1.5 is smaller than the threshold L = 2.0"));
  EXPECT_THAT(error_of("pair_coeff * * 5 1.0 0 0.9"),
              HasSubstr("the cutoff 0.9 is smaller than the threshold L = 1.0"));
  restart_instance();
  commands(setup + "pair_style bumper 1.5\npair_coeff * * 5 1.2\npair_style bumper 1.0\n");
  EXPECT_THAT(error_of("run 0"), HasSubstr("the cutoff 1 is smaller than the threshold L = 1.2"));
  // damping without ghost velocities
  restart_instance();
  commands(setup + "comm_modify vel no\npair_style bumper 1.5\npair_coeff * * 5 1.0 0.5\n");
  EXPECT_THAT(error_of("run 0"), HasSubstr("use 'comm_modify vel yes'"));
  // a type left without coefficients
  restart_instance();
  commands(setup + "pair_style bumper 1.5\npair_coeff 1 1 5 1.0\n");
  EXPECT_THAT(error_of("run 0"), HasSubstr("All pair coeffs are not set"));
}

// ---- fix adapt, restart files and derived quantities are checked as pair_coeff is ------

TEST_F(PairBumper, FixAdaptCheckedAsPairCoeff)
{
  const std::string setup = two_masses(1.0, 3.0) +
      "pair_style bumper 1.5\npair_coeff * * 1000 1.0\nset atom 2 x 0.9\nvelocity all set 0 0 0\n"
      "fix nve all nve\n";
  const struct {
    const char *param, *types, *value, *message;
  } cases[] = {
      {"k", "* *", "-1", "Pair bumper types 1 1 (as changed since pair_coeff: by fix adapt or a "
                         "new global cutoff): k = -1 is out of range (must be finite and >= 0)"},
      {"k", "2 2", "1e200*1e200", "Pair bumper types 2 2 (as changed since pair_coeff: by fix "
                                  "adapt or a new global cutoff): k = inf is out of range"},
      {"L", "1 1", "0", "Pair bumper types 1 1 (as changed since pair_coeff: by fix adapt or a "
                        "new global cutoff): L = 0 is out of range (must be finite and > 0)"},
      {"gamma", "1 2", "-0.5", "Pair bumper types 1 2 (as changed since pair_coeff: by fix adapt "
                               "or a new global cutoff): gamma = -0.5 is out of range"},
      // a stiffness whose full-overlap energy k L^2 / 2 overflows
      {"k", "* *", "1e308*10", "k = inf is out of range"},
  };
  for (const auto &c : cases) {
    restart_instance();
    commands(setup);
    EXPECT_THAT(error_of(std::string("variable v equal ") + c.value + "\nfix ad all adapt 1 pair bumper " +
                         c.param + " " + c.types + " v_v\nrun 0 post no"),
                HasSubstr(c.message))
        << c.param << " " << c.value;
  }
  // mid-run: at the step where the variable goes negative
  restart_instance();
  commands(setup);
  EXPECT_THAT(error_of("variable v equal 1000-400*step\nfix ad all adapt 1 pair bumper k * * v_v\n"
                       "run 10 post no"),
              HasSubstr("k = -200 is out of range"));
  // damping switched on by fix adapt needs ghost velocities as pair_coeff's does
  restart_instance();
  commands(setup + "comm_modify vel no\n");
  EXPECT_THAT(error_of("variable v equal 5\nfix ad all adapt 1 pair bumper gamma 1 1 v_v\n"
                       "run 0 post no"),
              HasSubstr("Pair style bumper with gamma = 5 > 0 (types 1 1) needs the velocities of "
                        "ghost atoms"));
}

TEST_F(PairBumper, RestartCoefficientsCheckedAsPairCoeff)
{
  const std::string file = std::string(CEMENT_BINARY_DIR) + "/pair_bumper_corrupt.restart";
  const std::string setup = two_masses(1.0, 3.0) +
      "pair_style bumper 1.375\npair_coeff 1 1 1234.5 1.0625 7.625\npair_coeff 2 2 1000 1.0\n"
      "write_restart " + file + "\n";
  const struct {
    double from, to;
    const char *message;
  } cases[] = {
      {1234.5, std::nan(""), "Pair bumper types 1 1 in the restart file: k = nan is out of range "
                             "(must be finite and >= 0)"},
      {1.0625, -1.0, "Pair bumper types 1 1 in the restart file: L = -1 is out of range"},
      {7.625, HUGE_VAL, "Pair bumper types 1 1 in the restart file: gamma = inf is out of range"},
      {1.375, 0.0, "Pair_style bumper in the restart file: cutoff Rc = 0 is out of range"},
  };
  for (const auto &c : cases) {
    restart_instance();
    commands(setup);
    ASSERT_TRUE(patch_double(file, c.from, c.to));
    restart_instance();
    EXPECT_THAT(error_of("read_restart " + file), HasSubstr(c.message));
  }
  std::remove(file.c_str());
}

TEST_F(PairBumper, HugeFiniteStiffnessesMixWithoutOverflow)
{
  // k = 1e200 per type: 2 k1 k2 / (k1 + k2) overflowed to inf (a NaN force at contact); the
  // series mixing now gives 1e200 and the force is k (L - r)
  commands(two_masses(1.0, 1.0) +
           "pair_style bumper 1.5\npair_coeff 1 1 1e200 1.0\npair_coeff 2 2 1e200 1.0\n"
           "set atom 2 x 0.9\nvelocity all set 0 0 0\nrun 0 post no");
  EXPECT_NEAR(equal("fx[2]") / 1e200, 0.1, 1e-12);
  EXPECT_TRUE(std::isfinite(equal("pe")));
  // and what cannot be a finite number is refused, naming the types
  restart_instance();
  commands(two_masses(1.0, 1.0) + "pair_style bumper 1.5\n");
  EXPECT_THAT(error_of("pair_coeff * * 1e300 1e10 0 1e10"),
              HasSubstr("k = 1e300 with L = 1e10 overflows: the force k L = inf"));
  EXPECT_THAT(error_of("pair_coeff * * 1 1 0 1e200"),
              HasSubstr("cutoff = 1e200 is out of range (must be <= 1e+154: its square overflows)"));
  EXPECT_THAT(error_of("pair_style bumper 1e160"),
              HasSubstr("cutoff Rc = 1e160 is out of range (must be <= 1e+154"));
}

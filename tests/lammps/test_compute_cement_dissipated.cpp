/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// LAMMPS-driven tests of compute cement/dissipated and the dissipation ledgers of bond_style
// viscoelastic and pair_style bumper (the "energy error" of a scene):
// E_kin + E_pot + dissipated is constant up to the integration error, which shrinks with dt.
#include "cement_test.h"

#include "bumper.h"

#include "gmock/gmock.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

using namespace CementTest;
using ::testing::HasSubstr;

namespace {

// What one run of a scene gives: the ledger at the start, its largest deviation over every step
// of the run, and the compute's values at the end.
struct Ledger {
  double e0 = 0.0;     // ke + pe + dissipated at the start
  double dev = 0.0;    // max |ke + pe + dissipated - e0| over all steps
  double total = 0.0, bonds = 0.0, pairs = 0.0, ground = 0.0;
  double ke = 0.0, pe = 0.0;
};

// `scene` defines the system, the styles and the integrator; the ledger is recorded at every
// step by fix vector, so that the run is one run (no set-up in between)
Ledger run_ledger(LAMMPS_NS::LAMMPS *lmp, const std::string &scene, double dt, int nsteps,
                  const std::string &extra = "")
{
  commands(lmp, scene);
  commands(lmp, "compute d all cement/dissipated\ntimestep " + num(dt) +
               "\nvariable led equal ke+pe+c_d\nthermo_style custom step ke pe c_d\n" + extra +
               "run 0 post no");
  Ledger l;
  l.e0 = equal(lmp, "v_led");
  commands(lmp, "fix hist all vector 1 v_led\nrun " + std::to_string(nsteps) + " post no");
  l.dev = std::max(equal(lmp, "max(f_hist)") - l.e0, l.e0 - equal(lmp, "min(f_hist)"));
  l.total = equal(lmp, "c_d");
  l.bonds = equal(lmp, "c_d[2]");
  l.pairs = equal(lmp, "c_d[3]");
  l.ground = equal(lmp, "c_d[4]");
  l.ke = equal(lmp, "ke");
  l.pe = equal(lmp, "pe");
  return l;
}

// Two unit masses joined by a damped link (k = 100, gamma = 2), mass 2 at (x2, y2); velocities
// +-(vx, vy) so that the centre of mass stays put.
std::string link_pair(double x2, double y2, double r0, double vx = 0.0, double vy = 0.0,
                      const std::string &newton = "on")
{
  return "units si\natom_style bond\natom_modify map array\nnewton " + newton +
      "\nboundary f f f\nregion box block -50 50 -50 50 -50 50\n"
      "create_box 1 box bond/types 1 extra/bond/per/atom 1\nmass 1 1.0\n"
      "create_atoms 1 single 0 0 0\ncreate_atoms 1 single " + num(x2) + " " + num(y2) +
      " 0\ncomm_modify vel yes\nbond_style viscoelastic\nbond_coeff 1 100.0 " + num(r0) +
      " 2.0\ncreate_bonds single/bond 1 1 2\ngroup one id 1\ngroup two id 2\n"
      "velocity one set " + num(vx) + " " + num(vy) + " 0 sum no\n"
      "velocity two set " + num(-vx) + " " + num(-vy) + " 0 sum no\nfix 1 all nve\n";
}

// Two unit masses meeting head-on at 1 m/s each (mu = 1/2, E0 = 1 J) through bumpers
// k = 1000, L = 1, damping gamma.
const double BUMP_K = 1000.0, BUMP_MU = 0.5, BUMP_V0 = 2.0;
std::string bumper_pair(double gamma)
{
  return "units si\natom_style atomic\natom_modify map array\nboundary f f f\n"
         "region box block -3 3 -3 3 -3 3\ncreate_box 1 box\nmass 1 1.0\n"
         "create_atoms 1 single -0.6 0 0\ncreate_atoms 1 single 0.6 0 0\ncomm_modify vel yes\n"
         "pair_style bumper 1.5\npair_coeff 1 1 1000.0 1.0 " + num(gamma) +
      "\ngroup one id 1\ngroup two id 2\nvelocity one set 1.0 0 0 sum no\n"
      "velocity two set -1.0 0 0 sum no\nfix 1 all nve\n";
}

// A periodic 4x4x4 block: damped links between nearest neighbours (type 1, viscoelastic) and
// damped bumpers between all masses closer than 1.1, halved between linked masses by
// special_bonds; shaken. Pairs and links cross the periodic boundaries: with newton off the
// ghost copies take their half of the ledger. The links stretch beyond the pair cutoff: the
// ghost cutoff must follow, or a link finds the wrong image of its partner.
std::string block(const std::string &newton, const std::string &bonds, const std::string &pairs)
{
  return "units si\natom_style bond\natom_modify map array\nnewton " + newton +
      "\nboundary p p p\nlattice sc 1.0\nregion box block 0 4 0 4 0 4\n"
      "create_box 1 box bond/types 2 extra/bond/per/atom 6 extra/special/per/atom 30\n"
      "create_atoms 1 box\nmass 1 1.0\ndisplace_atoms all random 0.05 0.05 0.05 4321 units box\n"
      "comm_modify vel yes cutoff 2.0\n" + bonds + "\n" + pairs +
      "\nspecial_bonds lj 0 1 1\ncreate_bonds many all all 1 0.85 1.15\n"
      "special_bonds lj 0.5 1 1\nvelocity all create 2e23 87287 loop geom\nfix 1 all nve\n";
}

}    // namespace

class ComputeCementDissipated : public LammpsTest {};

TEST_F(ComputeCementDissipated, DampedLinkReleasedFromStretch)
{
  // released at rest from r = 1.2 (r0 = 1): E0 = k 0.2^2 / 2 = 2 J, all of it dissipated
  const double e0 = 0.5 * 100.0 * 0.2 * 0.2;
  double dev[2];
  for (int pass = 0; pass < 2; ++pass) {
    restart_instance();
    const double dt = pass ? 5e-4 : 1e-3;
    const Ledger l = run_ledger(lmp, link_pair(1.2, 0.0, 1.0), dt, static_cast<int>(10.0 / dt));
    EXPECT_NEAR(l.e0, e0, 1e-12);
    dev[pass] = l.dev;
    // at rest (decay rate gamma / (2 m_eff) = 2 /s, 10 s): the link took it all
    EXPECT_LT(l.ke + l.pe, 1e-12 * e0);
    EXPECT_NEAR(l.total, e0, std::max(l.dev, 1e-12 * e0));
    EXPECT_EQ(l.bonds, l.total);
    EXPECT_EQ(l.pairs, 0.0);
    EXPECT_EQ(l.ground, 0.0);
    std::fprintf(stderr, "link, dt %g: ledger error %.3g of %.3g J; dissipated - E0 = %.3g\n", dt,
                 l.dev, e0, l.total - e0);
  }
  // measured: 6.7e-5 J at dt = 1e-3, 1.7e-5 J at 5e-4: second order (the plain dt P per step
  // would leave dt P / 4, first order, see the doc)
  EXPECT_LT(dev[0], 2e-4 * e0);
  EXPECT_GT(dev[0], 0.0);
  EXPECT_GT(dev[0] / dev[1], 3.0);
}

TEST_F(ComputeCementDissipated, DampedLinkSpinning)
{
  // thrown sideways: the link stretches and spins. A zero-length link damps all of dv and the
  // pair comes to rest; a link of finite length damps only the radial part, the spin stays.
  for (double r0 : {0.0, 0.8}) {
    double dev[2], e0 = 0.0;
    for (int pass = 0; pass < 2; ++pass) {
      restart_instance();
      const double dt = pass ? 5e-4 : 1e-3;
      const Ledger l =
          run_ledger(lmp, link_pair(1.2, 0.3, r0, 0.5, 3.0), dt, static_cast<int>(10.0 / dt));
      e0 = l.e0;
      dev[pass] = l.dev;
      if (r0 == 0.0) {
        EXPECT_LT(l.ke + l.pe, 1e-12 * e0);
        EXPECT_NEAR(l.total, e0, l.dev);
      } else {
        EXPECT_GT(l.ke, 0.5 * l.total);
      }
      EXPECT_GT(l.total, 0.2 * e0);
      std::fprintf(stderr, "spinning link r0 = %g, dt %g: ledger error %.3g of %.4g J\n", r0, dt,
                   l.dev, e0);
    }
    if (r0 == 0.0) {
      // measured: 2.1e-3 J at dt = 1e-3, 5.3e-4 J at 5e-4 (of 85.75 J): second order
      EXPECT_LT(dev[0], 1e-4 * e0);
      EXPECT_GT(dev[0] / dev[1], 3.0);
    } else {
      // measured: 1.7e-2 J at dt = 1e-3, 8.4e-3 J at 5e-4 (of 18.8 J): first order, as the
      // direction of the damping turns within a step (a bounded error, no drift: the doc)
      EXPECT_LT(dev[0], 2e-3 * e0);
      EXPECT_GT(dev[0] / dev[1], 1.8);
    }
  }
}

TEST_F(ComputeCementDissipated, DampedBumperCollision)
{
  // head-on: the energy lost is 0.5 mu v0^2 (1 - e^2), e the measured restitution
  for (double gamma : {10.0, 40.0}) {
    double dev[2], e = 0.0;
    for (int pass = 0; pass < 2; ++pass) {
      restart_instance();
      const double dt = pass ? 5e-5 : 1e-4;
      const Ledger l = run_ledger(lmp, bumper_pair(gamma), dt, static_cast<int>(0.4 / dt),
                                  "variable vrel equal vx[2]-vx[1]\n");
      const double e0 = 0.5 * BUMP_MU * BUMP_V0 * BUMP_V0;
      EXPECT_NEAR(l.e0, e0, 1e-12);
      e = equal("v_vrel") / BUMP_V0;
      ASSERT_GT(e, 0.0);    // they parted
      ASSERT_LT(e, 1.0);
      EXPECT_EQ(l.pe, 0.0);
      EXPECT_NEAR(l.total, e0 * (1.0 - e * e), l.dev);
      EXPECT_EQ(l.pairs, l.total);
      dev[pass] = l.dev;
      std::fprintf(stderr,
                   "bumpers gamma %g, dt %g: e = %.5f, ledger error %.3g of %.3g J, "
                   "dissipated %.6f vs 0.5 mu v0^2 (1 - e^2) = %.6f\n",
                   gamma, dt, e, l.dev, e0, l.total, e0 * (1.0 - e * e));
    }
    // measured: 1.0e-3 / 5.0e-4 J (gamma 10), 4.0e-3 / 2.0e-3 J (gamma 40): first order, the
    // damping force jumps at the first contact
    EXPECT_LT(dev[0], 2e-4 * gamma);
    EXPECT_GT(dev[0] / dev[1], 1.8);
    // the restitution is that of the clamped bumper (kernels/bumper.h): the damped bumper
    // never pulls, and the ledger counts what the clamp loses (gamma 40: clamped early)
    EXPECT_NEAR(e, CementKernel::bumper_restitution_clamped(BUMP_K, gamma, BUMP_MU), 2e-3);
  }
}

TEST_F(ComputeCementDissipated, DumbbellSlidingOnTheGround)
{
  // a damped dumbbell thrown onto the ground with gravity: it bounces, slides, rocks and stops.
  // The ledger holds the links' share and the ground's (friction + dashpots).
  const std::string scene =
      "units si\natom_style bond\natom_modify map array\nboundary p p f\n"
      "region box block -5 5 -1 1 -1 1\ncreate_box 1 box bond/types 1 extra/bond/per/atom 1\n"
      "mass 1 1.0\ncreate_atoms 1 single 0 0 0.05 units box\n"
      "create_atoms 1 single 0.12 0 0.08 units box\ncomm_modify vel yes\n"
      "bond_style viscoelastic\nbond_coeff 1 1000.0 0.1 2.0\ncreate_bonds single/bond 1 1 2\n"
      "velocity all set 1.5 0 0.3\nfix g all gravity 9.81 vector 0 0 -1\nfix_modify g energy yes\n"
      "fix floor all ground plane z 0 kn 1e4 gamma_n 10 kt 1e4 gamma_t 10 mu_s 0.5 mu_d 0.4\n"
      "fix_modify floor energy yes\nfix 1 all nve\n";
  double dev[2], total = 0.0;
  for (int pass = 0; pass < 2; ++pass) {
    restart_instance();
    const double dt = pass ? 5e-5 : 1e-4;
    const Ledger l = run_ledger(lmp, scene, dt, static_cast<int>(1.5 / dt));
    dev[pass] = l.dev;
    total = l.total;
    EXPECT_NEAR(l.ground, equal("f_floor[5]") + equal("f_floor[6]"), 1e-12 * l.ground);
    EXPECT_GT(equal("f_floor[5]"), 0.1 * l.total);    // it slid
    EXPECT_GT(l.bonds, 0.01 * l.total);               // and the link shook
    EXPECT_NEAR(l.total, l.bonds + l.ground, 1e-12 * l.total);
    EXPECT_GT(l.total, 0.5 * (l.e0 - l.pe));
    std::fprintf(stderr,
                 "dumbbell, dt %g: ledger error %.3g of %.4g J dissipated (links %.4g, ground "
                 "%.4g)\n",
                 dt, l.dev, l.total, l.bonds, l.ground);
  }
  // measured: 7.1e-5 J at dt = 1e-4, 3.2e-5 J at 5e-5, of 3.89 J dissipated
  EXPECT_LT(dev[0], 5e-5 * total);
  EXPECT_GT(dev[0] / dev[1], 1.8);
}

TEST_F(ComputeCementDissipated, AirOfFixViscousByTheDocRecipe)
{
  // fix viscous keeps no ledger: doc/compute_cement_dissipated.rst integrates its power
  // P = gamma sum v^2 in the script, E_air = dt (sum_0^N P_k - P_0 / 4 - 3 P_N / 4). The spinning
  // zero-length link (second order by itself) in air, until it rests.
  const std::string air = "fix air all viscous 0.3\n"
                          "variable v2 atom vx*vx+vy*vy+vz*vz\n"
                          "compute v2 all reduce sum v_v2\n"
                          "variable Pair equal 0.3*c_v2\n"
                          "thermo_style custom step ke pe c_d v_Pair\n"
                          "run 0 post no\n"
                          "variable s0 equal $(step)\n"
                          "variable P0 equal $(v_Pair:%.17g)\n"
                          "fix Pair all ave/time 1 1 1 v_Pair ave running\n"
                          "variable Eair equal (f_Pair*(step-v_s0+1)-0.25*v_P0-0.75*v_Pair)*dt\n"
                          "variable led equal ke+pe+c_d+v_Eair\n";
  double dev[2], e0 = 0.0;
  for (int pass = 0; pass < 2; ++pass) {
    restart_instance();
    const double dt = pass ? 5e-4 : 1e-3;
    // run_ledger's own v_led (without the air) is replaced by the one with it
    const Ledger l = run_ledger(lmp, link_pair(1.2, 0.3, 0.0, 0.5, 3.0), dt,
                                static_cast<int>(10.0 / dt), air);
    e0 = l.e0;
    dev[pass] = l.dev;
    const double eair = equal("v_Eair");
    EXPECT_GT(eair, 0.02 * e0);    // the air did its share
    EXPECT_LT(l.ke + l.pe, 1e-10 * e0);
    EXPECT_NEAR(l.total + eair, e0, l.dev);
    std::fprintf(stderr, "link in air, dt %g: ledger error %.3g of %.4g J (air %.4g J)\n", dt,
                 l.dev, e0, eair);
  }
  // measured: 2.2e-3 J at dt = 1e-3, 5.5e-4 J at 5e-4: second order (the plain trapezoid of
  // the P_k would give 4.0e-3 and 2.6e-3 J, the plain sum 2.2e-2 and 1.2e-2 J: first order)
  EXPECT_LT(dev[0], 1e-4 * e0);
  EXPECT_GT(dev[0] / dev[1], 3.0);
}

TEST_F(ComputeCementDissipated, RespaLevels)
{
  // a damped link released from a stretch and a third mass bumping into it: with rRESPA the
  // link (inner level, dt / 2) and the bumpers (outer level, dt) count with their own timestep
  const std::string scene =
      "units si\natom_style bond\natom_modify map array\nboundary f f f\n"
      "region box block -5 5 -5 5 -5 5\ncreate_box 1 box bond/types 1 extra/bond/per/atom 1\n"
      "mass 1 1.0\ncreate_atoms 1 single 0 0 0\ncreate_atoms 1 single 1.2 0 0\n"
      "create_atoms 1 single 2.7 0 0\ncomm_modify vel yes\nbond_style viscoelastic\n"
      "bond_coeff 1 100.0 1.0 2.0\ncreate_bonds single/bond 1 1 2\npair_style bumper 1.5\n"
      "pair_coeff 1 1 1000.0 1.0 10.0\nspecial_bonds lj 0 1 1\ngroup three id 3\n"
      "velocity three set -1 0 0 sum no\nfix 1 all nve\n";
  const Ledger verlet = run_ledger(lmp, scene, 1e-4, 30000);
  restart_instance();
  const Ledger respa = run_ledger(lmp, scene + "run_style respa 2 2 bond 1 pair 2\n", 2e-4, 15000);
  EXPECT_NEAR(respa.e0, 2.5, 1e-12);
  EXPECT_GT(respa.pairs, 0.02 * respa.e0);    // the bumpers worked
  // measured: 3.3e-4 J with rRESPA, 1.3e-4 J with velocity-Verlet at the inner timestep
  EXPECT_LT(respa.dev, 3e-4 * respa.e0);
  EXPECT_NEAR(respa.bonds, verlet.bonds, 1e-3 * verlet.bonds);
  EXPECT_NEAR(respa.pairs, verlet.pairs, 1e-2 * verlet.pairs);
  std::fprintf(stderr, "rRESPA: ledger error %.3g of %.3g J (velocity-Verlet at dt / 2: %.3g)\n",
               respa.dev, respa.e0, verlet.dev);
}

TEST_F(ComputeCementDissipated, NewtonOnOffAgree)
{
  const std::string bonds = "bond_style viscoelastic\nbond_coeff * 200.0 1.0 1.0";
  const std::string pairs = "pair_style bumper 1.2\npair_coeff 1 1 800.0 1.1 2.0";
  Ledger l[2];
  for (int newton = 0; newton < 2; ++newton) {
    restart_instance();
    l[newton] = run_ledger(lmp, block(newton ? "on" : "off", bonds, pairs), 1e-3, 500);
  }
  EXPECT_GT(l[1].bonds, 0.01 * l[1].e0);
  EXPECT_GT(l[1].pairs, 0.01 * l[1].e0);
  EXPECT_NEAR(l[0].bonds, l[1].bonds, 1e-10 * l[1].bonds);
  EXPECT_NEAR(l[0].pairs, l[1].pairs, 1e-10 * l[1].pairs);
  // and the ledger closes in the many-body scene (special_bonds halves some bumpers); measured
  // 0.52 J of 724 J (0.24 J at dt = 5e-4; undamped, the energy error is 0.046 J)
  EXPECT_LT(l[1].dev, 1.5e-3 * l[1].e0);
  std::fprintf(stderr, "block: ledger error %.3g of %.4g J; dissipated links %.6g bumpers %.6g\n",
               l[1].dev, l[1].e0, l[1].bonds, l[1].pairs);
}

TEST_F(ComputeCementDissipated, FindsTheStylesInsideHybrid)
{
  // the same block with every style split in two halves under hybrid: the same ledger
  const std::string bonds = "bond_style viscoelastic\nbond_coeff * 200.0 1.0 1.0";
  const std::string pairs = "pair_style bumper 1.2\npair_coeff 1 1 800.0 1.1 2.0";
  const std::string hbonds = "bond_style hybrid viscoelastic cement\n"
                             "bond_coeff 1 viscoelastic 200.0 1.0 1.0\n"
                             "bond_coeff 2 cement zones 50 50 50 1 0.2 0.02";
  const std::string hpairs = "pair_style hybrid/overlay bumper 1.2 bumper 1.2\n"
                             "pair_coeff 1 1 bumper 1 400.0 1.1 1.0\n"
                             "pair_coeff 1 1 bumper 2 400.0 1.1 1.0";
  Ledger plain, hybrid;
  plain = run_ledger(lmp, block("on", bonds, pairs), 1e-3, 300);
  restart_instance();
  hybrid = run_ledger(lmp, block("on", hbonds, hpairs), 1e-3, 300);
  EXPECT_GT(plain.pairs, 0.0);
  EXPECT_NEAR(hybrid.bonds, plain.bonds, 1e-9 * plain.bonds);
  EXPECT_NEAR(hybrid.pairs, plain.pairs, 1e-9 * plain.pairs);
}

TEST_F(ComputeCementDissipated, PicksUpBondCementInsideHybrid)
{
  // two independent damped pairs released from a stretch, one held by a viscoelastic link, one
  // by cement (its own ledger, extract("dissipated") of bond_style cement): under bond_style
  // hybrid the bond share is the sum of what each style gives alone
  auto scene = [](const std::string &style, const std::string &coeff1, const std::string &coeff2) {
    return "units si\natom_style bond\natom_modify map array\nboundary f f f\n"
           "region box block -5 5 -5 5 -5 5\n"
           "create_box 1 box bond/types 2 extra/bond/per/atom 1\nmass 1 1.0\n"
           "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 1.2 0 0\n"
           "create_atoms 1 single 0 3 0\ncreate_atoms 1 single 1.2 3 0\ncomm_modify vel yes\n"
           "bond_style " + style + "\nbond_coeff 1 " + coeff1 + "\nbond_coeff 2 " + coeff2 +
        "\ncreate_bonds single/bond 1 1 2\ncreate_bonds single/bond 2 3 4\nfix 1 all nve\n";
  };
  const std::string link = "100.0 1.0 2.0", cement = "zones 100 100 100 1.0 0.5 0.1 gamma 2.0";
  // each style alone: the other pair is undamped
  const Ledger a = run_ledger(lmp, scene("viscoelastic", link, "100.0 1.0"), 1e-3, 1000);
  restart_instance();
  const Ledger b = run_ledger(lmp, scene("cement", "zones 100 100 100 1.0 0.5 0.1", cement), 1e-3, 1000);
  restart_instance();
  const Ledger h = run_ledger(lmp, scene("hybrid viscoelastic cement", "viscoelastic " + link,
                                         "cement " + cement), 1e-3, 1000);
  EXPECT_GT(a.bonds, 0.5);
  EXPECT_GT(b.bonds, 0.5);
  EXPECT_NEAR(h.bonds, a.bonds + b.bonds, 1e-10 * h.bonds);
  // the ledger closes with both
  EXPECT_LT(h.dev, 2e-4 * h.bonds);    // measured 1.3e-4 J of 3.92 J
  std::fprintf(stderr, "hybrid viscoelastic + cement: dissipated %.6g + %.6g, ledger error %.3g\n",
               a.bonds, b.bonds, h.dev);
}

// bond_style cement keeps the same second-order ledger as the links: a damped cement pair
// released from a stretch within its cohesion zone (r - r0 = 0.15 < z2/2 = 0.25: k2 = 100,
// E0 = 1.125 J above the bottom of the well) comes to rest having dissipated E0
TEST_F(ComputeCementDissipated, DampedCementReleasedFromStretch)
{
  auto scene = [](const std::string &newton) {
    return "units si\natom_style bond\natom_modify map array\nnewton " + newton +
           "\nboundary f f f\nregion box block -5 5 -5 5 -5 5\n"
           "create_box 1 box bond/types 1 extra/bond/per/atom 1\nmass 1 1.0\n"
           "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 1.15 0 0\ncomm_modify vel yes\n"
           "bond_style cement\nbond_coeff 1 zones 100 100 100 1.0 0.5 0.1 gamma 2.0\n"
           "create_bonds single/bond 1 1 2\nfix 1 all nve\n";
  };
  const double e_well = 0.5 * 100.0 * 0.15 * 0.15;
  double dev[2];
  for (int pass = 0; pass < 2; ++pass) {
    restart_instance();
    const double dt = pass ? 5e-4 : 1e-3;
    const Ledger l = run_ledger(lmp, scene("on"), dt, static_cast<int>(10.0 / dt));
    dev[pass] = l.dev;
    EXPECT_LT(l.ke, 1e-12);
    EXPECT_NEAR(l.total, e_well, std::max(l.dev, 1e-12));    // the energy above the well's bottom
    EXPECT_EQ(l.bonds, l.total);
    std::fprintf(stderr, "cement, dt %g: ledger error %.3g of %.3g J; dissipated - E0 = %.3g\n", dt,
                 l.dev, e_well, l.total - e_well);
  }
  EXPECT_GT(dev[0], 0.0);
  EXPECT_LT(dev[0], 2e-4 * e_well);
  EXPECT_GT(dev[0] / dev[1], 3.0);    // second order
  // newton_bond off: the same to rounding
  restart_instance();
  const Ledger on = run_ledger(lmp, scene("on"), 1e-3, 2000);
  restart_instance();
  const Ledger off = run_ledger(lmp, scene("off"), 1e-3, 2000);
  EXPECT_NEAR(off.total, on.total, 1e-12 * on.total);
}

TEST_F(ComputeCementDissipated, NothingAtSetupOrMinimization)
{
  // a moving damped pair: run 0 and minimize take no time, the ledger does not move
  commands(link_pair(1.2, 0.0, 1.0, 0.5, 0.0) +
           "compute d all cement/dissipated\nthermo_style custom step pe c_d\nrun 0 post no\n"
           "run 0 post no");
  EXPECT_EQ(equal("c_d"), 0.0);
  commands("min_style cg\nminimize 0 1e-10 20 100");
  EXPECT_EQ(equal("c_d"), 0.0);
  command("run 10 post no");
  EXPECT_GT(equal("c_d"), 0.0);
  // undamped styles and no style at all contribute nothing
  restart_instance();
  commands("units si\natom_style bond\nregion box block -5 5 -5 5 -5 5\n"
           "create_box 1 box bond/types 1 extra/bond/per/atom 1\nmass 1 1.0\n"
           "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 1.2 0 0\n"
           "bond_style harmonic\nbond_coeff 1 50 1.0\ncreate_bonds single/bond 1 1 2\n"
           "compute d all cement/dissipated\nfix 1 all nve\nrun 100 post no");
  EXPECT_EQ(equal("c_d"), 0.0);
}

TEST_F(ComputeCementDissipated, StartsAgainAfterReadRestart)
{
  // documented: the style ledgers are not in restart files (bond and pair styles write them
  // from rank 0 only); after read_restart the ledger closes again from its new start
  const std::string file = std::string(CEMENT_BINARY_DIR) + "/cement_dissipated.restart";
  commands(link_pair(1.2, 0.0, 1.0) + "compute d0 all cement/dissipated\ntimestep 1e-3\n"
           "thermo_style custom step pe c_d0\nrun 500 post no\nwrite_restart " + file);
  EXPECT_GT(equal("c_d0"), 0.5);
  restart_instance();
  commands("read_restart " + file + "\ncomm_modify vel yes\nfix 1 all nve\n"
           "compute d0 all cement/dissipated\nthermo_style custom step pe c_d0\nrun 0 post no");
  EXPECT_EQ(equal("c_d0"), 0.0);
  const Ledger l = run_ledger(lmp, "", 1e-3, 2000);
  EXPECT_GT(l.total, 0.1 * l.e0);
  EXPECT_LT(l.dev, 1e-4 * l.e0);
  std::remove(file.c_str());
}

TEST_F(ComputeCementDissipated, BadInput)
{
  commands(link_pair(1.2, 0.0, 1.0) + "group mobile id 1");
  EXPECT_THAT(error_of("compute d mobile cement/dissipated"),
              HasSubstr("Compute cement/dissipated: group 'mobile' is not allowed"));
  restart_instance();
  commands(link_pair(1.2, 0.0, 1.0));
  EXPECT_THAT(error_of("compute d all cement/dissipated bonds"),
              HasSubstr("Compute cement/dissipated: unknown keyword 'bonds'"));
}

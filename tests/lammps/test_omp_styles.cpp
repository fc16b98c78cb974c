/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// The OPENMP forms of the styles (lammps-package/OPENMP, `-sf omp` / `suffix omp`) against the
// plain ones, step by step: the same forces to 1e-12 relative, the same energies and ledgers,
// with 1 and 2 threads, newton_bond on and off, alone and under bond_style hybrid. Skipped when
// the LAMMPS of the build has no OPENMP package.
#include "cement_test.h"

#include "bond.h"
#include "pair.h"
#include "force.h"
#include "fix.h"
#include "info.h"
#include "modify.h"
#include "lammps.h"
#include "thr_omp.h"

#include "gtest/gtest.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace CementTest;

namespace {

// A 5x5x5 lattice of 10 g masses, spacing 2 cm, jiggled and moving: nearest neighbours linked
// by bond type 1 (damped, r0 = the spacing), face diagonals by type 2 (zero-length, damped,
// soft), body diagonals by type 3 (for a cement, which some break; none for other styles);
// newton_bond as given. `styles` defines bond_style and its coefficients.
std::string lattice(const std::string &newton, const std::string &styles)
{
  const bool cemented = styles.find("cement") != std::string::npos;
  return "units si\natom_style bond\natom_modify map array\nnewton on " + newton +
      "\nboundary f f f\ncomm_modify vel yes cutoff 0.1\nlattice sc 0.02\n"
      "region box block -1 6 -1 6 -1 6\ncreate_box 2 box bond/types 3 "
      "extra/bond/per/atom 30 extra/special/per/atom 30\n"
      "region in block 0 4.5 0 4.5 0 4.5\ncreate_atoms 1 region in\nmass * 0.01\n"
      "displace_atoms all random 0.001 0.001 0.001 4321 units box\n" +
      "pair_style zero 0.1\npair_coeff * *\nspecial_bonds lj/coul 0 1 1\n" + styles +
      "\ncreate_bonds many all all 1 0.015 0.025\ncreate_bonds many all all 2 0.025 0.03\n" +
      (cemented ? "create_bonds many all all 3 0.031 0.038\n" : "") +
      "velocity all create 1e20 87287 loop geom\ntimestep 1e-4\nfix 1 all nve\nthermo 0\n";
}

const char *VISCOELASTIC = "bond_style viscoelastic\nbond_coeff 1 500 0.02 0.3\n"
                           "bond_coeff 2 50 0 0.1\nbond_coeff 3 0 0 0";

const char *VISCOELASTIC_HYBRID =
    "bond_style hybrid viscoelastic cement\nbond_coeff 1 viscoelastic 500 0.02 0.3\n"
    "bond_coeff 2 viscoelastic 50 0 0.1\n"
    "bond_coeff 3 cement zones 500 500 500 set 0.002 0.0004 gamma 0.05";

bool have_openmp()
{
  return LAMMPS_NS::Info::has_package("OPENMP");
}

// the largest |f_omp - f_plain| over the largest |f_plain|, step by step for `steps` steps
struct Lockstep {
  double max_rel_force = 0.0;
  double max_rel_energy = 0.0;
};

// the plain style on `scene` against the OPENMP form on `omp_scene` (the same, by default)
Lockstep lockstep(const std::string &scene, const char *omp_style, int nthreads, int steps,
                  const std::vector<std::string> &values, const std::string &omp_scene = "")
{
  // one after the other (two instances must not coexist: LAMMPS 4 Feb 2025 registers a plugin's
  // styles in the first instance that loads it only), each step's forces and values kept
  struct Record {
    std::vector<std::vector<double>> f, v;
  };
  auto run = [&](bool accelerated) {
    Record rec;
    auto *lmp = make_lammps();
    commands(lmp, accelerated ? "package omp " + std::to_string(nthreads) + "\nsuffix omp\n" +
                      (omp_scene.empty() ? scene : omp_scene)
                              : scene);
    if (accelerated) {
      // (a sub-style of bond_style hybrid goes by its name without the suffix)
      const std::string name(omp_style), plain_name = name.substr(0, name.rfind("/omp"));
      LAMMPS_NS::ThrOMP *thr = nullptr;
      if (auto *b = lmp->force->bond_match(name)) thr = dynamic_cast<LAMMPS_NS::ThrOMP *>(b);
      else if (auto *b = lmp->force->bond_match(plain_name))
        thr = dynamic_cast<LAMMPS_NS::ThrOMP *>(b);
      else if (auto *p = lmp->force->pair_match(name, 1))
        thr = dynamic_cast<LAMMPS_NS::ThrOMP *>(p);
      bool fix_found = false;
      for (auto *f : lmp->modify->get_fix_list()) fix_found = fix_found || name == f->style;
      EXPECT_TRUE(thr != nullptr || fix_found) << omp_style << " not in use";
    }
    for (int s = 0; s < steps; ++s) {
      command(lmp, "run 1 post no");
      rec.f.push_back(gather(lmp, "f"));
      std::vector<double> vals;
      for (const auto &v : values) vals.push_back(equal(lmp, v));
      rec.v.push_back(vals);
    }
    delete lmp;
    return rec;
  };
  const Record a = run(false), b = run(true);
  Lockstep r;
  for (int s = 0; s < steps; ++s) {
    double fmax = 0.0, dmax = 0.0;
    for (size_t i = 0; i < a.f[s].size(); ++i) {
      fmax = std::max(fmax, std::fabs(a.f[s][i]));
      dmax = std::max(dmax, std::fabs(a.f[s][i] - b.f[s][i]));
    }
    r.max_rel_force = std::max(r.max_rel_force, dmax / fmax);
    for (size_t m = 0; m < values.size(); ++m)
      r.max_rel_energy = std::max(r.max_rel_energy, std::fabs(a.v[s][m] - b.v[s][m]) /
                                                        std::max(std::fabs(a.v[s][m]), 1e-300));
  }
  return r;
}

}    // namespace

TEST(OmpStyles, BondViscoelasticMatchesThePlainStyle)
{
  if (!have_openmp()) GTEST_SKIP() << "LAMMPS without its OPENMP package";
  for (const char *styles : {VISCOELASTIC, VISCOELASTIC_HYBRID})
    for (const char *newton : {"on", "off"})
      for (const int nthreads : {1, 2}) {
        const std::string scene =
            lattice(newton, styles) + "compute d all cement/dissipated\n"
                                      "compute p all pressure NULL bond\nrun 0 post no\n";
        const auto r = lockstep(scene, "viscoelastic/omp", nthreads, 20, {"ebond", "c_d", "c_p"});
        const std::string what = std::string(styles).substr(0, 30) + ", newton_bond " + newton +
            ", " + std::to_string(nthreads) + " threads";
        EXPECT_LT(r.max_rel_force, 1e-12) << what;
        EXPECT_LT(r.max_rel_energy, 1e-12) << what;
      }
}

namespace {

// A jiggled, shaken periodic 5x5x5 block of masses of two types, neighbours overlapping: bumpers
// between all pairs (mixed between the types), damped or not, with friction or without
std::string cloud(const std::string &newton, const std::string &coeffs)
{
  return "units si\natom_style atomic\natom_modify map array\nnewton " + newton +
      "\nboundary p p p\ncomm_modify vel yes\nlattice sc 1.0\nregion box block 0 5 0 5 0 5\n"
      "create_box 2 box\ncreate_atoms 1 box\nset type 1 type/fraction 2 0.4 1234\n"
      "displace_atoms all random 0.1 0.1 0.1 4321 units box\nmass 1 1.0\nmass 2 2.0\n"
      "pair_style bumper 1.4\n" + coeffs +
      "\nvelocity all create 3e23 87287 loop geom\ntimestep 1e-3\nfix 1 all nve\nthermo 0\n"
      "compute d all cement/dissipated\ncompute p all pressure NULL pair\nrun 0 post no\n";
}

const char *BUMPER_DAMPED = "pair_coeff 1 1 800.0 1.1 2.0\npair_coeff 2 2 500.0 1.2 4.0 1.3";
const char *BUMPER_ELASTIC = "pair_coeff 1 1 800.0 1.1\npair_coeff 2 2 500.0 1.2 0.0 1.3";
const char *BUMPER_FRICTION =
    "pair_coeff 1 1 800.0 1.1 2.0 kt 600.0 gamma_t 1.0 mu_s 0.6 mu_d 0.4\n"
    "pair_coeff 2 2 500.0 1.2 4.0 1.3 kt 400.0 gamma_t 2.0 mu_s 0.4 mu_d 0.3";

}    // namespace

TEST(OmpStyles, PairBumperMatchesThePlainStyle)
{
  if (!have_openmp()) GTEST_SKIP() << "LAMMPS without its OPENMP package";
  for (const char *coeffs : {BUMPER_DAMPED, BUMPER_ELASTIC, BUMPER_FRICTION})
    for (const char *newton : {"on", "off"})
      for (const int nthreads : {1, 2}) {
        // (the friction's ledger, c_d[5], never decreases: compared as the rest)
        const auto r = lockstep(cloud(newton, coeffs), "bumper/omp", nthreads, 40,
                                {"pe", "c_d", "c_d[5]", "c_p"});
        const std::string what = std::string(coeffs).substr(0, 40) + ", newton " + newton +
            ", " + std::to_string(nthreads) + " threads";
        EXPECT_LT(r.max_rel_force, 1e-12) << what;
        EXPECT_LT(r.max_rel_energy, 1e-12) << what;
      }
}

namespace {

// 200 unit masses falling, sliding and bouncing on fix ground (plane or sphere), with friction;
// a tenth of them on breakable foundations that a push breaks
std::string on_the_ground(const std::string &geometry)
{
  return "units si\natom_style atomic\natom_modify map array\nboundary p p f\n"
         "region box block 0 10 0 10 -1 3\ncreate_box 1 box\nmass 1 1.0\n"
         "region air block 0 10 0 10 0.001 0.2\ncreate_atoms 1 random 200 8765 air overlap 0.1\n"
         "group low id <= 20\n"
         "set group low z 0.0\nvelocity all create 2e23 4321 loop geom\n"
         "fix g all gravity 9.81 vector 0 0 -1\n"
         "fix floor all ground " + geometry +
         " kn 1e5 gamma_n 300 kt 1e5 gamma_t 600 mu_s 0.6 mu_d 0.4 foundation low 2e3 2e3 0.002 "
         "0.0004\nfix_modify floor energy yes\nfix 1 all nve\ntimestep 1e-4\nthermo 0\n"
         "compute d all cement/dissipated\nvelocity low set 2 0 0 sum yes\nrun 0 post no\n";
}

}    // namespace

// compute cement/dissipated books fix ground's ledger, plain and omp (it once matched the style's
// name with a pattern LAMMPS's style match does not know, and booked none)
TEST(OmpStyles, TheLedgerHoldsFixGroundPlainAndOmp)
{
  for (const bool omp : {false, true}) {
    if (omp && !have_openmp()) continue;
    auto *lmp = make_lammps();
    // (on_the_ground() defines compute d, cement/dissipated)
    commands(lmp, (omp ? "package omp 2\nsuffix omp\n" : "") + on_the_ground("plane z 0") +
                      "run 300 post no");
    const double ground = equal(lmp, "f_floor[5]+f_floor[6]");
    EXPECT_GT(ground, 0.0);
    EXPECT_NEAR(equal(lmp, "c_d[4]"), ground, 1e-12 * ground) << (omp ? "omp" : "plain");
    EXPECT_NEAR(equal(lmp, "c_d[6]"), equal(lmp, "f_floor[5]"), 1e-12 * ground);
    EXPECT_NEAR(equal(lmp, "c_d"), ground, 1e-12 * ground);    // nothing else dissipates here
    delete lmp;
  }
}

TEST(OmpStyles, FixGroundMatchesThePlainStyle)
{
  if (!have_openmp()) GTEST_SKIP() << "LAMMPS without its OPENMP package";
  for (const char *geometry : {"plane z 0", "sphere 5 5 1000 1000"})
    for (const int nthreads : {1, 2}) {
      const auto r = lockstep(on_the_ground(geometry), "ground/omp", nthreads, 200,
                              {"f_floor", "f_floor[1]", "f_floor[2]", "f_floor[5]", "f_floor[6]",
                               "f_floor[7]", "c_d", "c_d[4]"});    // (c_d[4]: the ground's share)
      const std::string what = std::string(geometry) + ", " + std::to_string(nthreads) + " threads";
      EXPECT_LT(r.max_rel_force, 1e-12) << what;
      EXPECT_LT(r.max_rel_energy, 1e-12) << what;
    }
}

namespace {

// A 10 x 2 x 2 bar of unit masses cemented to its nearest neighbours (instant set, damped), weaker
// across its middle, its ends pulled apart at 0.1 m/s: its bonds break in the middle over the
// run, one record each (bond_style cement store/local brk 1); newton_bond as given
std::string bar(const std::string &newton, const std::string &style)
{
  std::string s = "newton on " + newton +
      "\nunits si\natom_style bond\natom_modify map array\nboundary f f f\n"
      "comm_modify vel yes cutoff 2.0\nlattice sc 1.0\nregion box block -2 18 -2 4 -2 4\n"
      "create_box 1 box bond/types 2 extra/bond/per/atom 6 extra/special/per/atom 12\n"
      "mass 1 1.0\npair_style zero 1.1\npair_coeff * *\n" + style +
      "\nspecial_bonds lj/coul 0 1 1\n";
  for (int iz = 0; iz < 2; ++iz)
    for (int iy = 0; iy < 2; ++iy)
      for (int ix = 0; ix < 10; ++ix)
        s += "create_atoms 1 single " + std::to_string(ix) + " " + std::to_string(iy) + " " +
            std::to_string(iz) + " units box\n";
  return s + "region left block -0.1 4.5 -0.1 1.1 -0.1 1.1 units box\n"
             "region right block 4.5 9.1 -0.1 1.1 -0.1 1.1 units box\n"
             "group left region left\ngroup right region right\n"
             "create_bonds many left left 1 0.99 1.01\ncreate_bonds many right right 1 0.99 1.01\n"
             "create_bonds many left right 2 0.99 1.01\n"
             "region e0 block -0.1 0.1 -0.1 1.1 -0.1 1.1 units box\n"
             "region e1 block 8.9 9.1 -0.1 1.1 -0.1 1.1 units box\n"
             "group e0 region e0\ngroup e1 region e1\ngroup inner subtract all e0 e1\n"
             "displace_atoms inner random 0.01 0.01 0.01 1234 units box\n"
             "compute nb all cement/breaks\nfix m0 e0 move linear -0.1 0 0\n"
             "fix m1 e1 move linear 0.1 0 0\nfix 1 inner nve\ntimestep 1e-3\nthermo 0\n"
             "compute d all cement/dissipated\nrun 0 post no\n";
}

const char *CEMENT = "bond_style cement store/local brk 1\n"
                     "bond_coeff 1 zones 500 500 500 set 0.2 0.02 widths relative gamma 0.5\n"
                     "bond_coeff 2 zones 500 500 500 set 0.05 0.01 widths relative gamma 0.5";
const char *CEMENT_HYBRID =
    "bond_style hybrid cement store/local brk 1 viscoelastic\n"
    "bond_coeff 1 viscoelastic 500 1.0 0.5\n"
    "bond_coeff 2 cement zones 500 500 500 set 0.05 0.01 widths relative gamma 0.5";

// the break records (fix brk's rows: step, time, id1, id2, x, y, z, zone), written by a dump
// local at every step (the fix holds each step's rows until the next)
std::string dump_records(const std::string &file)
{
  return "dump rec all local 1 " + file + " f_brk[*]\ndump_modify rec format float %.17g\n";
}

}    // namespace

TEST(OmpStyles, BondCementMatchesThePlainStyleAndBreaksTheSameBonds)
{
  if (!have_openmp()) GTEST_SKIP() << "LAMMPS without its OPENMP package";
  for (const char *style : {CEMENT, CEMENT_HYBRID})
    for (const char *newton : {"on", "off"})
      for (const int nthreads : {1, 2}) {
        const std::string what = std::string(style).substr(0, 28) + ", newton_bond " + newton +
            ", " + std::to_string(nthreads) + " threads";
        // step by step for 50 steps, then the whole 1500 steps of the pull: the same breaks
        const auto r = lockstep(bar(newton, style), "cement/omp", nthreads, 50,
                                {"ebond", "c_d", "c_nb"});
        EXPECT_LT(r.max_rel_force, 1e-12) << what;
        EXPECT_LT(r.max_rel_energy, 1e-12) << what;
        const std::string fa = std::string(CEMENT_BINARY_DIR) + "/omp_breaks_plain.dump",
                          fb = std::string(CEMENT_BINARY_DIR) + "/omp_breaks_omp.dump";
        auto *plain = make_lammps();
        commands(plain, bar(newton, style) + dump_records(fa) + "run 1500 post no");
        const double nb_plain = equal(plain, "c_nb");
        delete plain;    // (the dump closed; and one instance at a time, as above)
        auto *omp = make_lammps();
        commands(omp, "package omp " + std::to_string(nthreads) + "\nsuffix omp\n" +
                          bar(newton, style) + dump_records(fb) + "run 1500 post no");
        EXPECT_EQ(equal(omp, "c_nb"), nb_plain) << what;
        delete omp;
        const auto ra = read_dump_local(fa), rb = read_dump_local(fb);
        // the middle broke; the same bonds at the same steps, from the same zones, at the same
        // places (to the rounding that summing the threads' forces brings into the positions)
        EXPECT_GT(ra.size(), 3u) << what;
        ASSERT_EQ(ra.size(), rb.size()) << what;
        for (size_t k = 0; k < ra.size(); ++k)
          for (size_t c = 0; c < ra[k].size(); ++c) {
            if (c >= 4 && c <= 6) EXPECT_NEAR(ra[k][c], rb[k][c], 1e-9) << what << ", record " << k;
            else EXPECT_EQ(ra[k][c], rb[k][c]) << what << ", record " << k << ", column " << c;
          }
        std::remove(fa.c_str());
        std::remove(fb.c_str());
      }
}


// The history follows each bond when `delete_bonds ... remove` closes the gap a broken bond
// leaves in an atom's bond list (the atom's last bond moves into the freed slot). Here the
// middle bonds are made first, so that they are the first of their atoms' bonds, and break:
// removed, every atom's other bonds move. From there the OPENMP form must go on as the plain
// style does without the removal: the same forces, energy, ledger and count of breaks.
TEST(OmpStyles, BondCementAfterRemovingBrokenBondsMatchesThePlainStyleWithout)
{
  if (!have_openmp()) GTEST_SKIP() << "LAMMPS without its OPENMP package";
  const std::string later = "create_bonds many left left 1 0.99 1.01\n"
                            "create_bonds many right right 1 0.99 1.01\n";
  const std::string middle = "create_bonds many left right 2 0.99 1.01\n";
  for (const char *newton : {"on", "off"}) {
    std::string scene = bar(newton, CEMENT);
    const auto at = scene.find(later + middle);
    ASSERT_NE(at, std::string::npos) << "the bar's bonds are made in another order";
    scene.replace(at, later.size() + middle.size(), middle + later);
    // the 4 middle bonds break at about step 1150 (their zone 3 ends at 1.06 r0)
    scene += "run 1250 post no\n";
    // (delete_bonds removes the bonds of type <= 0 between atoms of its group: the middle's;
    // the type 2 it turns off first are broken already)
    const std::string removed = scene + "group mid id 5 6 15 16 25 26 35 36\n"
                                        "delete_bonds mid bond 2 remove\n";
    {    // atom 5 held 5-6 (the middle), 5-15 and 5-25 in that order: 5-25 moved into slot 0
      auto *lmp = make_lammps();
      commands(lmp, removed);
      EXPECT_EQ(equal(lmp, "c_nb"), 4.0) << newton;
      EXPECT_EQ(equal(lmp, "bonds"), 72.0) << newton;
      delete lmp;
    }
    for (const int nthreads : {1, 2}) {
      const std::string what = std::string("newton_bond ") + newton + ", " +
          std::to_string(nthreads) + " threads";
      const auto r = lockstep(scene, "cement/omp", nthreads, 50, {"ebond", "c_d", "c_nb"},
                              removed);
      EXPECT_LT(r.max_rel_force, 1e-12) << what;
      EXPECT_LT(r.max_rel_energy, 1e-12) << what;
    }
  }
}

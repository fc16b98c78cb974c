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

Lockstep lockstep(const std::string &scene, const char *omp_style, int nthreads, int steps,
                  const std::vector<std::string> &values)
{
  auto *plain = make_lammps();
  auto *omp = make_lammps();
  commands(plain, scene);
  commands(omp, "package omp " + std::to_string(nthreads) + "\nsuffix omp\n" + scene);
  // (a sub-style of bond_style hybrid goes by its name without the suffix)
  const std::string name(omp_style), plain_name = name.substr(0, name.rfind("/omp"));
  LAMMPS_NS::ThrOMP *thr = nullptr;
  if (auto *b = omp->force->bond_match(name)) thr = dynamic_cast<LAMMPS_NS::ThrOMP *>(b);
  else if (auto *b = omp->force->bond_match(plain_name)) thr = dynamic_cast<LAMMPS_NS::ThrOMP *>(b);
  else if (auto *p = omp->force->pair_match(name, 1)) thr = dynamic_cast<LAMMPS_NS::ThrOMP *>(p);
  bool fix_found = false;
  for (auto *f : omp->modify->get_fix_list()) fix_found = fix_found || name == f->style;
  EXPECT_TRUE(thr != nullptr || fix_found) << omp_style << " not in use";
  Lockstep r;
  for (int s = 0; s < steps; ++s) {
    command(plain, "run 1 post no");
    command(omp, "run 1 post no");
    const auto fa = gather(plain, "f"), fb = gather(omp, "f");
    double fmax = 0.0, dmax = 0.0;
    for (size_t i = 0; i < fa.size(); ++i) {
      fmax = std::max(fmax, std::fabs(fa[i]));
      dmax = std::max(dmax, std::fabs(fa[i] - fb[i]));
    }
    r.max_rel_force = std::max(r.max_rel_force, dmax / fmax);
    for (const auto &v : values) {
      const double a = equal(plain, v), b = equal(omp, v);
      r.max_rel_energy = std::max(r.max_rel_energy, std::fabs(a - b) / std::max(std::fabs(a), 1e-300));
    }
  }
  delete plain;
  delete omp;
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


/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// bond_style cement off the shipped demos: valid input that crashed, files that lost
// data, nonsense that was accepted, counts under the wrong zone. Each case of the issue is a
// test here; the error texts are asserted so that a message cannot silently lose its cause.
#include "cement_test.h"
#include "cement_history_scene.h"

#include "cement_law.h"

#include "gmock/gmock.h"

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace CementTest;
using namespace CementKernel;
using ::testing::HasSubstr;

namespace {


std::string slurp(const std::string &file)
{
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void spit(const std::string &file, const std::string &text)
{
  std::ofstream out(file, std::ios::binary);
  out << text;
}

}    // namespace

class BondCementEdges : public LammpsTest {};

// ---------------------------------------------------------------------------------------------
// crashes: each was a segfault or memory corruption before

// minimize as the first run: FixBondHistory makes its bond store only in post_neighbor(), which
// a minimization never calls (fix CEMENT_HISTORY adds min_post_neighbor)
TEST_F(BondCementEdges, MinimizeAsTheFirstRun)
{
  for (const std::string style : {"cement", "hybrid cement"}) {
    const std::string coeff = style == "cement" ? "zones 500 500 500 1.0 0.2 0.02"
                                                : "cement zones 500 500 500 1.0 0.2 0.02";
    restart_instance();
    commands(pair_of_masses(1.05, style, coeff));
    command("minimize 0 1e-12 200 2000");
    EXPECT_NEAR(equal("v_r"), 1.0, 1e-6) << style;    // relaxed to r0
    EXPECT_EQ(equal("c_nb"), 0.0);
    commands("fix 1 all nve\nrun 10 post no");
    EXPECT_NEAR(equal("v_r"), 1.0, 1e-6) << style;
  }
  // a set network: minimized, then run; the rest lengths are captured by the minimization
  restart_instance();
  commands(history_scene(1));
  command("minimize 0 1e-10 50 500");
  command("run 20 post no");
  EXPECT_GE(equal("c_nb"), 0.0);
}

// a bond written in mode stateless in a separated state (14) read into mode irreversible: its
// first evaluation breaks it, counted under zone 4 (it was free), not past the end of the counts
TEST_F(BondCementEdges, SeparatedStateReadIntoIrreversibleBreaksAsFromZoneFour)
{
  const std::string data = CEMENT_BINARY_DIR "/tests/cement_separated.data";
  const std::string restart = CEMENT_BINARY_DIR "/tests/cement_separated.restart";
  commands(pair_of_masses(1.0, "cement mode stateless", "zones 500 500 500 set 0.2 0.02"));
  commands("thermo_modify lost/bond ignore\nrun 0 post no");
  commands("set atom 2 x 2.0\nrun 0 post no");    // r = 2.5 > r2 = 1.22: separated
  EXPECT_EQ(equal("c_nb[5]"), 1.0);              // one separation
  command("write_data " + data);
  command("write_restart " + restart);
  EXPECT_THAT(slurp(data), HasSubstr(" 2 1 14"));    // partner 2, r0 1, state 14

  // the data file
  restart_instance();
  const CementRecipe recipe = cement_bonds_recipe(data);
  commands("units si\natom_style bond\natom_modify map array\nboundary f f f\n"
           "bond_style cement\n" + recipe.fixes + "read_data " + data + recipe.keywords +
           "\ncompute nb all cement/breaks\ncompute ct all count/type bond\n"
           "thermo_style custom step c_nb c_ct\nrun 0 post no");
  EXPECT_EQ(equal("c_nb[4]"), 1.0);
  EXPECT_EQ(equal("c_nb"), 1.0);
  EXPECT_EQ(equal("c_ct"), 1.0);

  // the restart file, into a new bond_style cement in mode irreversible
  restart_instance();
  commands("read_restart " + restart + "\nbond_style cement mode irreversible\n"
           "bond_coeff 1 zones 500 500 500 set 0.2 0.02\n"
           "compute nb all cement/breaks\ncompute ct all count/type bond\n"
           "thermo_style custom step c_nb c_ct\nrun 0 post no");
  EXPECT_EQ(equal("c_nb[4]"), 1.0);
  EXPECT_EQ(equal("c_ct"), 1.0);
  std::remove(data.c_str());
  std::remove(restart.c_str());
}

// the style's internal fixes: a user's unfix is noticed, never a use after free
TEST_F(BondCementEdges, UnfixOfInternalFixesIsAnError)
{
  commands(pair_of_masses(1.0, "cement", "zones 500 500 500 set 0.2 0.02"));
  command("run 1 post no");
  command("unfix BOND_CEMENT_HISTORY");
  EXPECT_THAT(error_of("run 1 post no"), HasSubstr("its fix BOND_CEMENT_HISTORY was deleted (unfix)"));
  EXPECT_THAT(error_of("compute bl all bond/local dist b1\nrun 0 post no"),
              HasSubstr("was deleted (unfix)"));

  restart_instance();
  commands("newton on off\n" +
           pair_of_masses(1.0, "cement special/update yes", "zones 500 500 500 set 0.2 0.02") +
           "special_bonds lj 0 1 1 coul 1 1 1\n");
  command("run 1 post no");
  command("unfix BOND_CEMENT_HISTORY_SPECIAL");
  EXPECT_THAT(error_of("run 1 post no"),
              HasSubstr("its fix UPDATE_SPECIAL_BONDS (BOND_CEMENT_HISTORY_SPECIAL) was deleted"));
}

// compute bond/local through bond_style hybrid: b1-b4 as without hybrid (the LAMMPS built by
// tools/setup.sh is patched), and on a LAMMPS without the patch no extra values, LAMMPS's own
// error instead of BondHybrid::copy_svector's crash
TEST_F(BondCementEdges, BondLocalThroughHybrid)
{
  const auto values = [&](const std::string &style, const std::string &coeff) {
    restart_instance();
    commands(pair_of_masses(1.1, style, coeff) +
             "compute bl all bond/local dist engpot b1 b2 b3\n"
             "compute s all reduce sum c_bl[1] c_bl[2] c_bl[3] c_bl[4] c_bl[5] inputs local\n"
             "thermo_style custom step c_s[1] c_s[2] c_s[3] c_s[4] c_s[5]\nrun 0 post no");
    std::vector<double> v;
    for (int k = 1; k <= 5; ++k) v.push_back(equal("c_s[" + std::to_string(k) + "]"));
    return v;
  };
  const auto plain = values("cement", "zones 500 500 500 1.0 0.2 0.02");
  const auto hybrid = values("hybrid cement", "cement zones 500 500 500 1.0 0.2 0.02");
  ASSERT_EQ(plain.size(), hybrid.size());
  for (size_t k = 0; k < plain.size(); ++k) EXPECT_DOUBLE_EQ(plain[k], hybrid[k]) << k;
  EXPECT_NEAR(plain[0], 1.1, 1e-12);    // dist
  EXPECT_EQ(plain[2], 1.0);             // b1 = r0
  EXPECT_EQ(plain[3], 2.0);             // b2 = zone

  setenv("CEMENT_TEST_UNBOUNDED_HYBRID", "1", 1);
  restart_instance();
  commands(pair_of_masses(1.1, "hybrid cement", "cement zones 500 500 500 1.0 0.2 0.02"));
  const std::string err = error_of("compute bl all bond/local dist b1\nrun 0 post no");
  unsetenv("CEMENT_TEST_UNBOUNDED_HYBRID");
  EXPECT_THAT(err, HasSubstr("does not have extra field requested by compute bond/local"));
}

// a restart file whose coefficients are corrupt: checked as bond_coeff checks them
TEST_F(BondCementEdges, CorruptRestartCoefficientsAreAnError)
{
  const std::string file = CEMENT_BINARY_DIR "/tests/cement_corrupt.restart";
  // a node law with a recognisable value, k1 of a zones law likewise
  commands(pair_of_masses(1.0, "cement", "nodes 3 -0.1 123.456 0.1 -5 0.2 0"));
  command("write_restart " + file);
  const std::string good = slurp(file);
  const double marker = 123.456;
  const std::string key(reinterpret_cast<const char *>(&marker), sizeof(double));
  const auto at = good.find(key);
  ASSERT_NE(at, std::string::npos);
  // a law in the restart file (doc/bond_cement.rst, Restart info): the ints kind, relative,
  // set, N, then the doubles r0, gamma, k1, k2, k3, z2, z3, d_1, F_1, ...: F_1 is the marker,
  // N the int 8 doubles before it
  const std::ptrdiff_t n_from_f0 = -static_cast<std::ptrdiff_t>(8 * sizeof(double) + sizeof(int));
  const auto corrupt = [&](std::ptrdiff_t offset, const void *bytes, size_t size) {
    std::string bad = good;
    bad.replace(at + offset, size, reinterpret_cast<const char *>(bytes), size);
    spit(file, bad);
    restart_instance();
    return error_of("read_restart " + file + "\nrun 0 post no");
  };
  const int huge = 100000000;
  EXPECT_THAT(corrupt(n_from_f0, &huge, sizeof(int)),
              HasSubstr("Bond cement: read_restart type 1: N = 100000000 nodes is out of range"));
  const double nan = std::nan("");
  EXPECT_THAT(corrupt(0, &nan, sizeof(double)), HasSubstr("bad node law: node values must be finite"));
  std::remove(file.c_str());
}

// ---------------------------------------------------------------------------------------------
// non-finite numbers: derived quantities are checked, not only the inputs

TEST_F(BondCementEdges, OverflowingLawsAreAnError)
{
  commands(pair_of_masses(1.0, "cement", "zones 500 500 500 1.0 0.2 0.02"));
  EXPECT_THAT(error_of("bond_coeff 1 nodes 2 -1e308 1e308 1e308 0"), HasSubstr("overflows"));
  EXPECT_THAT(error_of("bond_coeff 1 nodes 3 0 0 1e-300 1e300 1 0"), HasSubstr("slope overflows"));
  EXPECT_THAT(error_of("bond_coeff 1 zones 500 1e300 500 1.0 1e10 0.02"),
              HasSubstr("the cohesive strength k2 z2 overflows"));
  EXPECT_THAT(error_of("bond_coeff 1 zones 500 500 500 1e308 1e308 0.02"),
              HasSubstr("the break distance r0 + z2 + z3 overflows"));
  EXPECT_THAT(error_of("bond_coeff 1 zones 500 500 500 1.0 0.2 0.02 gamma 1e400"),
              HasSubstr("gamma"));
}

// ---------------------------------------------------------------------------------------------
// accepted nonsense

TEST_F(BondCementEdges, NonsenseIsRefused)
{
  commands(pair_of_masses(1.0, "cement", "zones 500 500 500 1.0 0.2 0.02"));
  // a fixed rest length 0 with relative widths: zones of width 0, born broken
  EXPECT_THAT(error_of("bond_coeff 1 zones 500 500 500 0 0.2 0.02 widths relative"),
              HasSubstr("born broken"));
  EXPECT_THAT(error_of("bond_coeff 1 nodes 2 -0.1 5 0.2 0 r0 0 widths relative"),
              HasSubstr("born broken"));
  // an entry name defined twice in a cement file
  const std::string twice = CEMENT_BINARY_DIR "/tests/cement_twice.cement";
  spit(twice, "# UNITS: si\na zones 500 500 500 0.2 0.02 relative\n"
              "b zones 500 500 500 0.2 0.02 relative\na zones 1 1 1 0.2 0.02 relative\n");
  EXPECT_THAT(error_of("bond_coeff 1 file " + twice + " b"),
              HasSubstr("entry defined twice (names must be unique)"));
  std::remove(twice.c_str());

  // a rest length captured as 0 on coincident masses with relative widths
  restart_instance();
  commands(pair_of_masses(0.0, "cement", "zones 500 500 500 set 0.2 0.02 widths relative"));
  EXPECT_THAT(error_of("run 0 post no"), HasSubstr("sets its rest length to 0 (the two masses "
                                                   "coincide) with widths relative to it"));

  // bond_write: a set law has no curve of its own; a fixed law's curve is the law
  restart_instance();
  commands(pair_of_masses(1.0, "cement", "zones 500 500 500 set 0.2 0.02"));
  const std::string table = CEMENT_BINARY_DIR "/tests/cement_bond_write.table";
  EXPECT_THAT(error_of("bond_write 1 50 0.5 1.5 " + table + " CEMENT"),
              HasSubstr("sets its rest length per bond (r0 set)"));
  std::remove(table.c_str());
  restart_instance();
  commands(pair_of_masses(1.0, "cement", "zones 500 400 300 1.0 0.2 0.02"));
  command("bond_write 1 11 0.7 1.2 " + table + " CEMENT");
  std::ifstream in(table);
  std::string line;
  int rows = 0;
  const CementZones z = cement_zones_relative(1.0, 0.2, 0.02, 500, 400, 300);
  while (std::getline(in, line)) {
    std::istringstream row(line);
    int i;
    double r, e, f;
    if (!(row >> i >> r >> e >> f)) continue;
    double e_law;
    int zone;
    const double f_law = cement_force(z, r, e_law, zone);
    EXPECT_NEAR(f, f_law, 1e-9 * 500) << "r = " << r;
    EXPECT_NEAR(e, e_law, 1e-9 * 500) << "r = " << r;
    ++rows;
  }
  EXPECT_EQ(rows, 11);
  std::remove(table.c_str());
}

// angles over bonds that can break would still act across a broken bond
TEST_F(BondCementEdges, AnglesWithBreakableBondsAreRefused)
{
  commands("units si\natom_style angle\natom_modify map array\nboundary f f f\n"
           "region box block -3 3 -3 3 -1 1\n"
           "create_box 1 box bond/types 1 angle/types 1 extra/bond/per/atom 2 "
           "extra/angle/per/atom 1 extra/special/per/atom 4\nmass 1 1.0\n"
           "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 1 0 0\ncreate_atoms 1 single 0 1 0\n"
           "bond_style cement\nbond_coeff 1 zones 500 500 500 1.0 0.2 0.02\n"
           "angle_style harmonic\nangle_coeff 1 10 90\n"
           "create_bonds single/bond 1 1 2\ncreate_bonds single/bond 1 1 3\n"
           "create_bonds single/angle 1 2 1 3\n");
  EXPECT_THAT(error_of("run 0 post no"),
              HasSubstr("Bond cement: cannot be used with angles, dihedrals or impropers"));
}

// ---------------------------------------------------------------------------------------------
// accounting: the zone a break is counted under is the zone of the step before

// a fixed-r0 law without zone 3 (z3 = 0), first seen in zone 1, pulled slowly through zone 2
// (on the fast path, about 100 steps): a break from zone 2
TEST_F(BondCementEdges, SlowPullWithoutZoneThreeBreaksFromZoneTwo)
{
  commands(pair_of_masses(0.95, "cement", "zones 500 50 0 1.0 0.2 0"));
  commands("velocity all set 0 0 0\nset atom 2 vx 1\nset atom 1 vx -1\n"
          "fix 1 all nve\nrun 400 post no");
  EXPECT_GT(equal("v_r"), 1.2);
  EXPECT_EQ(equal("c_nb"), 1.0);
  EXPECT_EQ(equal("c_nb[2]"), 1.0);
  EXPECT_EQ(equal("c_nb[1]"), 0.0);
}

// an instant-set bond compressed into zone 1, then thrown past r2 in one step: from zone 1
TEST_F(BondCementEdges, InstantSetJumpFromZoneOnePastR2BreaksFromZoneOne)
{
  commands(pair_of_masses(1.0, "cement", "zones 500 500 500 set 0.2 0.02 widths relative"));
  command("run 0 post no");                                  // r0 captured: 1.0
  commands("set atom 2 x 0.4\nrun 0 post no");                // r = 0.9 < r0: zone 1
  commands("set atom 2 x 1.5\nrun 0 post no");                // r = 2.0 > r2 = 1.22
  EXPECT_EQ(equal("c_nb"), 1.0);
  EXPECT_EQ(equal("c_nb[1]"), 1.0);
  // and the same on a fixed-r0 law's fast path: first seen at r0 (zone 2), then 2 -> 1 there
  restart_instance();
  commands(pair_of_masses(1.0, "cement", "zones 500 500 500 1.0 0.2 0.02"));
  command("run 0 post no");
  commands("set atom 2 x 0.55\nrun 0 post no");    // r = 1.05: zone 2
  commands("set atom 2 x 0.45\nrun 0 post no");    // r = 0.95: zone 1, on the fast path
  commands("set atom 2 x 1.5\nrun 0 post no");     // broken
  EXPECT_EQ(equal("c_nb[1]"), 1.0);
  EXPECT_EQ(equal("c_nb[2]"), 0.0);
}

// ---------------------------------------------------------------------------------------------
// data lost without a word

// 26 cement bonds per mass (a 3D network with diagonals) through write_data and read_data
TEST_F(BondCementEdges, DataFileRoundTripWith26BondsPerMass)
{
  const std::string data = CEMENT_BINARY_DIR "/tests/cement_26.data";
  const std::string dump = CEMENT_BINARY_DIR "/tests/cement_26.dump";
  const std::string scene =
      "newton on off\nunits si\natom_style bond\natom_modify map array\nboundary p p p\n"
      "lattice sc 1.0\nregion box block 0 4 0 4 0 4\n"
      "create_box 1 box bond/types 1 extra/bond/per/atom 26 extra/special/per/atom 60\n"
      "create_atoms 1 box\nmass 1 1.0\npair_style zero 2.0\npair_coeff * *\n"
      "comm_modify cutoff 3.5\nbond_style cement\n"
      "bond_coeff 1 zones 800 500 300 set 0.2 0.05 widths relative\n"
      "special_bonds lj/coul 0 1 1\ncreate_bonds many all all 1 0.99 1.74\n"
      "compute nb all cement/breaks\ncompute ct all count/type bond\n"
      "thermo_style custom step pe c_nb c_ct\n"
      "displace_atoms all random 0.03 0.03 0.03 4821 units box\nrun 0 post no\n"
      "velocity all create 1e-3 4928 loop geom\nfix 1 all nve\ntimestep 1e-3\n";
  commands(scene);
  command("run 20 post no");
  EXPECT_EQ(equal("bonds"), 64 * 13);    // 26 neighbours, each bond once
  const BondTable at_write = bond_table(lmp, dump);
  command("write_data " + data);
  // every line fits read_data's 255 characters, and some atom has all its bonds written
  std::ifstream in(data);
  std::string line;
  size_t longest = 0;
  while (std::getline(in, line)) longest = std::max(longest, line.size());
  EXPECT_LE(longest, 254u);
  const CementRecipe recipe = cement_bonds_recipe(data);
  EXPECT_GE(recipe.sections, 4);    // 26 bonds, 4 a line (newton off: the lower ID writes 13+)

  restart_instance();
  commands("newton on off\nunits si\natom_style bond\natom_modify map array\nboundary p p p\n"
           "bond_style cement\npair_style zero 2.0\ncomm_modify cutoff 3.5\n" + recipe.fixes +
           "read_data " + data + recipe.keywords + "\n"
           "compute nb all cement/breaks\ncompute ct all count/type bond\n"
           "thermo_style custom step pe c_nb c_ct\nfix 1 all nve\ntimestep 1e-3\n");
  const BondTable back = bond_table(lmp, dump);
  ASSERT_EQ(back.size(), at_write.size());
  for (const auto &[key, row] : at_write) {
    const auto it = back.find(key);
    ASSERT_NE(it, back.end());
    EXPECT_EQ(it->second[2], row[2]) << key.first << "-" << key.second;    // r0 to the bit
    EXPECT_EQ(it->second[3], row[3]) << key.first << "-" << key.second;    // zone
  }
  std::remove(data.c_str());
  std::remove(dump.c_str());
}

// break records: a dump local of them with another period is an error; those not yet dumped
// survive a restart
TEST_F(BondCementEdges, BreakRecordsAreNeverDropped)
{
  const auto scene = [](int every) {
    std::string s = history_scene(1);
    s.replace(s.find("bond_style cement mode irreversible"), 35,
              "bond_style cement mode irreversible store/local brk " + std::to_string(every));
    return s;
  };
  commands(scene(1));
  const std::string dump = CEMENT_BINARY_DIR "/tests/cement_records.dump";
  command("dump d all local 10 " + dump + " f_brk[1] f_brk[3] f_brk[4]");
  EXPECT_THAT(error_of("run 10 post no"),
              HasSubstr("dump d writes these break records every 10 steps, but they are released "
                        "every 1 steps"));

  const std::string restart = CEMENT_BINARY_DIR "/tests/cement_records.restart";
  const std::string dump2 = CEMENT_BINARY_DIR "/tests/cement_records2.dump";
  restart_instance();
  commands(scene(30) + "dump d all local 30 " + dump + " f_brk[1] f_brk[3] f_brk[4]\n");
  command("run 45 post no");
  const double before = equal("c_nb");
  command("write_restart " + restart);
  command("run 45 post no");
  const double through = equal("c_nb");
  ASSERT_GT(through, before);
  command("undump d");
  const size_t rows_through = read_dump_local(dump).size();
  EXPECT_EQ(static_cast<double>(rows_through), through);    // one record per break

  restart_instance();
  commands("read_restart " + restart + "\ncomm_modify cutoff 2.5\ncompute nb all cement/breaks\n"
           "dump d all local 30 " + dump2 + " f_brk[1] f_brk[3] f_brk[4]\nfix 1 all nve\n");
  command("run 45 post no");
  command("undump d");
  EXPECT_EQ(equal("c_nb"), through);
  // dumped before the restart (steps 0-30) + after it (31-90): every break once
  size_t before_rows = 0;
  for (const auto &rec : read_dump_local(dump))
    if (rec[0] <= 30) ++before_rows;
  const auto after = read_dump_local(dump2);
  EXPECT_EQ(static_cast<double>(before_rows + after.size()), through);
  for (const auto &rec : after) EXPECT_GT(rec[0], 30.0);
  for (const auto &f : {dump, dump2, restart}) std::remove(f.c_str());
}

// an intact bond whose partner leaves the ghost cutoff within one step (faster than the cement
// can see it stretch: 19 m in the first step) still stops the run with LAMMPS's error: only
// broken bonds are skipped. One already beyond it at a run's set-up (moved there by `set`) is
// the cement's own error, naming the comm_modify cutoff it needs.
// Run as `mpirun -np 2 lmp` (an error on one rank aborts both).
TEST(BondCementEdgesTwoRanks, IntactBondBeyondTheGhostCutoffIsStillAnError)
{
  const auto scene = [](const std::string &move) {
    return "units si\natom_style bond\natom_modify map array\nboundary f f f\n"
           "comm_modify cutoff 3.0\nprocessors 2 1 1\n"
           "region box block -2 30 -2 2 -2 2\n"
           "create_box 1 box bond/types 1 extra/bond/per/atom 1\nmass 1 1.0\n"
           "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 1 0 0\n"
           "bond_style cement\nbond_coeff 1 zones 500 500 500 1.0 0.2 0.02\n"
           "create_bonds single/bond 1 1 2\n"
           "velocity all set 0 0 0\n"
           "fix jump all move variable NULL NULL NULL NULL NULL NULL\n"
           "run 0 post no\nunfix jump\n" +
        move + "\nfix 1 all nve\nrun 5 post no\n";
  };
  std::string out;
  int rc = run_lmp(scene("set atom 2 vx 1.9e9"), out, "", 2);
  EXPECT_NE(rc, 0) << out;
  EXPECT_THAT(out, HasSubstr("Bond atoms 1 2 missing")) << out;

  rc = run_lmp(scene("set atom 2 x 20"), out, "", 2);
  EXPECT_NE(rc, 0) << out;
  EXPECT_THAT(out, HasSubstr("Bond cement: bond 1-2 (type 1) is 20 long at the set-up, beyond the "
                             "ghost atom cutoff 3 (its atoms would miss each other): use "
                             "'comm_modify cutoff 20.001'")) << out;
}

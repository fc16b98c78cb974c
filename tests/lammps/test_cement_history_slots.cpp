/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// The history of each cement bond (its rest length and state) follows that bond when LAMMPS
// closes the gap a removed bond leaves in an atom's bond list: `delete_bonds ... remove` and
// `delete_atoms ... bond yes` move the atom's last bond into the freed slot. Each test here
// removes a bond that is not the last one of its atom and checks, through input commands
// only, that every remaining bond keeps its own rest length and state, that a bond made
// afterwards sets at its own length, and that restart and data files carry the right values.
#include "cement_test.h"
#include "cement_history_scene.h"

#include "cement_law.h"

#include "fix.h"
#include "modify.h"

#include "gmock/gmock.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <array>
#include <cstdio>
#include <string>
#include <vector>

using namespace CementTest;

namespace {


// r0 set at each bond's own length (instant set), widths relative to it: z2 = 0.2 r0,
// z3 = 0.02 r0, k1 = k2 = k3 = 500
const std::string SET_COEFF = "zones 500 500 500 set 0.2 0.02 widths relative";
// a fixed rest length 1.0, the same widths (r2 = 1.22)
const std::string FIXED_COEFF = "zones 500 500 500 1.0 0.2 0.02 widths relative";

// the scene of the first tests: atom 1 at x = 0 holds bond 1-2 (set at 0.95) in slot 0 and
// bond 1-3 (set at 0.9) in slot 1; atom 2 is then pulled to x = 2, which breaks 1-2
std::string broken_first_bond(const std::string &newton_bond, double extra_atom_y = 0.0)
{
  std::vector<Position> at = {{0.0, 0.0, 0.0}, {0.95, 0.0, 0.0}, {-0.9, 0.0, 0.0}};
  if (extra_atom_y != 0.0) at.push_back({0.0, extra_atom_y, 0.0});    // atom 4, unbonded
  return star(newton_bond, "", SET_COEFF, at, {2, 3}) + "set atom 2 x 2.0\nrun 0 post no\n";
}

// remove the broken bond 1-2 (type 0): atom 1's bond 1-3 moves from slot 1 into slot 0
const std::string REMOVE_1_2 = "group pair id 1 2\ndelete_bonds pair multi remove\n";

std::string dump_file(const std::string &tag)
{
  return CEMENT_BINARY_DIR "/tests/cement_slots_" + tag + ".dump";
}

// every force component of the atoms `ids` is 0 (to 1e-12), from the last run (by ID:
// gather() needs consecutive IDs, which delete_atoms leaves behind)
void expect_no_force(LAMMPS_NS::LAMMPS *lmp, const std::vector<int> &ids)
{
  for (int id : ids)
    for (const char *f : {"fx", "fy", "fz"}) {
      const double force = equal(lmp, std::string(f) + "[" + std::to_string(id) + "]");
      EXPECT_NEAR(force, 0.0, 1e-12) << f << " of atom " << id;
    }
}

// bond lo-hi of the table is at rest at its own set length r0: rest length r0, zone 2, no force
void expect_at_rest(const BondTable &table, int lo, int hi, double r0)
{
  const auto it = table.find({lo, hi});
  ASSERT_NE(it, table.end()) << "no bond " << lo << "-" << hi;
  EXPECT_NEAR(it->second[2], r0, 1e-14) << "rest length of " << lo << "-" << hi;
  EXPECT_EQ(it->second[3], 2.0) << "zone of " << lo << "-" << hi;
  EXPECT_NEAR(it->second[1], 0.0, 1e-12) << "force of " << lo << "-" << hi;
}

}    // namespace

class CementHistorySlots : public LammpsTest {};

// ---------------------------------------------------------------------------------------------
// delete_bonds ... remove

TEST_F(CementHistorySlots, RemovingABrokenBondLeavesTheMovedBondItsOwnHistory)
{
  // without the fix 1-3 reads the removed bond's history: rest 0.95, zone 1, 25 N on atom 3
  for (const std::string newton : {"on", "off"}) {
    SCOPED_TRACE("newton_bond " + newton);
    restart_instance();
    commands(broken_first_bond(newton));
    ASSERT_EQ(equal("c_nb"), 1.0);
    commands(REMOVE_1_2);
    ASSERT_EQ(equal("bonds"), 1.0);
    const BondTable table = bond_table(lmp, dump_file("remove"));
    EXPECT_EQ(table.size(), 1u);
    expect_at_rest(table, 1, 3, 0.9);
    expect_no_force(lmp, {1, 2, 3});
    EXPECT_EQ(equal("c_nb"), 1.0);
    std::remove(dump_file("remove").c_str());
  }
}

// ---------------------------------------------------------------------------------------------
// delete_atoms ... bond yes

TEST_F(CementHistorySlots, DeletingAPartnerAtomLeavesTheOtherBondsTheirRestLengths)
{
  // without the fix 1-5 takes 1-2's slot and rest 0.90: rests 0.90 0.93 0.96, 1-5 pulls 45 N
  const std::vector<Position> at = {
      {0.0, 0.0, 0.0}, {0.90, 0.0, 0.0}, {-0.93, 0.0, 0.0}, {0.0, 0.96, 0.0}, {0.0, -0.99, 0.0}};
  for (const std::string newton : {"on", "off"}) {
    SCOPED_TRACE("newton_bond " + newton);
    restart_instance();
    commands(star(newton, "", SET_COEFF, at, {2, 3, 4, 5}));
    commands("group gone id 2\ndelete_atoms group gone bond yes");
    ASSERT_EQ(equal("atoms"), 4.0);
    ASSERT_EQ(equal("bonds"), 3.0);
    const BondTable table = bond_table(lmp, dump_file("delete_atoms"));
    std::vector<double> rest;
    for (const auto &[key, row] : table) rest.push_back(row[2]);
    std::sort(rest.begin(), rest.end());
    EXPECT_THAT(rest, ::testing::Pointwise(::testing::DoubleNear(1e-14),
                                           std::vector<double>{0.93, 0.96, 0.99}));
    expect_at_rest(table, 1, 3, 0.93);
    expect_at_rest(table, 1, 4, 0.96);
    expect_at_rest(table, 1, 5, 0.99);
    expect_no_force(lmp, {1, 3, 4, 5});
    EXPECT_EQ(equal("c_nb"), 0.0);
    std::remove(dump_file("delete_atoms").c_str());
  }
}

// ---------------------------------------------------------------------------------------------
// fix bond/break, during a run

TEST_F(CementHistorySlots, FixBondBreakDuringARunLeavesTheShiftedBondItsOwnHistory)
{
  // fix bond/break removes bond 1-2 (slot 0) at step 1 and shifts 1-3 into slot 0, with no init
  // between: the next force computation already reads 1-3 by its partner (by slot it read rest
  // 0.95, zone 1, and pushed atom 3 with 25 N). Atom 2 is pulled to 1.15: beyond the fix's 1.1,
  // within the cement's reach (r2 = 1.22 x 0.95 = 1.159), so the cement itself does not break
  for (const std::string newton : {"on", "off"}) {
    SCOPED_TRACE("newton_bond " + newton);
    restart_instance();
    commands(star(newton, "", SET_COEFF, {{0.0, 0.0, 0.0}, {0.95, 0.0, 0.0}, {-0.9, 0.0, 0.0}},
                  {2, 3}));
    commands("set atom 2 x 1.15\nfix bb all bond/break 1 1 1.1\nrun 1 post no");
    ASSERT_EQ(equal("bonds"), 1.0);
    EXPECT_EQ(equal("f_bb[2]"), 1.0);    // broken by the fix, over the run
    expect_no_force(lmp, {1, 2, 3});
    EXPECT_EQ(equal("c_nb"), 0.0);
    commands("unfix bb");
    const BondTable table = bond_table(lmp, dump_file("bond_break"));
    EXPECT_EQ(table.size(), 1u);
    expect_at_rest(table, 1, 3, 0.9);
    std::remove(dump_file("bond_break").c_str());
  }
}

TEST_F(CementHistorySlots, ABondBrokenByFixBondBreakAndMadeAgainByFixBondCreateSetsAnew)
{
  // (see broken_and_made_again()) without the tidy at the new bond list the new bond read the
  // removed one's rest length 0.95 (and pulled 40 N at 1.03); with another bond made at the
  // break, the number of bonds is the same before and after it
  for (const std::string newton : {"on", "off"})
    for (const bool another : {false, true}) {
      SCOPED_TRACE("newton_bond " + newton + (another ? ", another bond made at the break" : ""));
      restart_instance();
      commands(broken_and_made_again(newton, another));
      ASSERT_EQ(equal("f_bb[2]"), 1.0);
      ASSERT_EQ(equal("f_bc[2]"), another ? 2.0 : 1.0);
      ASSERT_EQ(equal("bonds"), another ? 3.0 : 2.0);
      commands("unfix bb\nunfix bc\nunfix mv");
      const BondTable table = bond_table(lmp, dump_file("bond_create"));
      const auto it = table.find({1, 2});
      ASSERT_NE(it, table.end());
      EXPECT_NEAR(it->second[2], 1.06, 1e-9) << "rest length of the new bond 1-2";
      expect_at_rest(table, 1, 3, 0.9);
      if (another) expect_at_rest(table, 4, 5, 1.0);
      std::remove(dump_file("bond_create").c_str());
    }
}

// ---------------------------------------------------------------------------------------------
// a bond made after a removal

TEST_F(CementHistorySlots, ABondMadeAfterARemovalSetsAtItsOwnLength)
{
  // without the fix 1-4 gets slot 1's stale history of 1-3: rest 0.9, not 1.05, pulls 15 N
  for (const std::string newton : {"on", "off"})
    for (const std::string between : {"", "run 0 post no\n"}) {
      SCOPED_TRACE("newton_bond " + newton + (between.empty() ? ", no run" : ", a run") +
                   " between the removal and create_bonds");
      restart_instance();
      commands(broken_first_bond(newton, 1.05));
      commands(REMOVE_1_2 + between + "create_bonds single/bond 1 1 4");
      ASSERT_EQ(equal("bonds"), 2.0);
      const BondTable table = bond_table(lmp, dump_file("create"));
      EXPECT_EQ(table.size(), 2u);
      expect_at_rest(table, 1, 4, 1.05);
      expect_at_rest(table, 1, 3, 0.9);
      expect_no_force(lmp, {1, 2, 3, 4});
      std::remove(dump_file("create").c_str());
    }
}

// ---------------------------------------------------------------------------------------------
// restart and data files written after a removal

TEST_F(CementHistorySlots, RestartAfterARemovalKeepsTheRestLengths)
{
  // without the fix the file holds 1-3 with the removed bond's rest 0.95: read back, 25 N
  const std::string file = CEMENT_BINARY_DIR "/tests/cement_slots.restart";
  for (const std::string newton : {"on", "off"}) {
    SCOPED_TRACE("newton_bond " + newton);
    restart_instance();
    commands(broken_first_bond(newton));
    commands(REMOVE_1_2 + "write_restart " + file + "\nclear\nread_restart " + file + "\n"
             "pair_style zero 3.5\npair_coeff * *\n"
             "compute nb all cement/breaks\nthermo_style custom step pe c_nb\n");
    ASSERT_EQ(equal("bonds"), 1.0);
    const BondTable table = bond_table(lmp, dump_file("restart"));
    EXPECT_EQ(table.size(), 1u);
    expect_at_rest(table, 1, 3, 0.9);
    expect_no_force(lmp, {1, 2, 3});
    EXPECT_EQ(equal("c_nb"), 1.0);    // the break count goes on
    std::remove(file.c_str());
    std::remove(dump_file("restart").c_str());
  }
}

TEST_F(CementHistorySlots, DataFileAfterARemovalKeepsTheRestLengths)
{
  // without the fix Cement Bonds names 1-3 with the removed bond's 0.95: read back, 25 N
  const std::string data = CEMENT_BINARY_DIR "/tests/cement_slots.data";
  for (const std::string newton : {"on", "off"}) {
    SCOPED_TRACE("newton_bond " + newton);
    restart_instance();
    commands(broken_first_bond(newton));
    commands(REMOVE_1_2 + "write_data " + data);
    const CementRecipe recipe = cement_bonds_recipe(data);
    ASSERT_EQ(recipe.sections, 1);
    restart_instance();
    commands("newton on " + newton + "\nunits si\natom_style bond\natom_modify map array\n"
             "boundary f f f\nbond_style cement\npair_style zero 3.5\n" + recipe.fixes +
             "read_data " + data + recipe.keywords + "\npair_coeff * *\n");
    ASSERT_EQ(equal("bonds"), 1.0);
    const BondTable table = bond_table(lmp, dump_file("data"));
    EXPECT_EQ(table.size(), 1u);
    expect_at_rest(table, 1, 3, 0.9);
    expect_no_force(lmp, {1, 2, 3});
    std::remove(data.c_str());
    std::remove(dump_file("data").c_str());
  }
}

// ---------------------------------------------------------------------------------------------
// mode stateless: the separated state travels with its bond
//
// Atom 1 at the origin, 2 at x = 1, 3 at y = 1 (atom 1 stays first in LAMMPS's spatial sort,
// so that with newton_bond off too the bond list reads atom 1's copies); bonds 1-2 (slot 0)
// and 1-3 (slot 1) of a fixed rest length 1.0, at rest; one of them is pulled beyond
// r2 = 1.22 (zone 4: separated); then the intact bond 1-2 is removed (delete_bonds multi
// turns it off, remove closes the gap), so that 1-3 moves into slot 0. c_nb[5] counts
// separations (a bond reaching zone 4), c_nb[6] re-assemblies (a separated bond back in
// zone 2 or 1).

TEST_F(CementHistorySlots, StatelessSeparatedBondMovedByARemovalStaysSeparated)
{
  // without the fix 1-3 takes 1-2's unseparated state: a second separation is counted
  const std::vector<Position> at = {{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}};
  for (const std::string newton : {"on", "off"}) {
    SCOPED_TRACE("newton_bond " + newton);
    restart_instance();
    commands(star(newton, "mode stateless", FIXED_COEFF, at, {2, 3}));
    commands("set atom 3 y 1.5\nrun 0 post no");
    ASSERT_EQ(equal("c_nb[5]"), 1.0);
    commands(REMOVE_1_2 + "run 0 post no");
    ASSERT_EQ(equal("bonds"), 1.0);
    EXPECT_EQ(equal("c_nb[5]"), 1.0);    // still the one separation
    EXPECT_EQ(equal("c_nb[6]"), 0.0);
    // pushed back to rest: its one re-assembly
    commands("set atom 3 y 1.0\nrun 0 post no");
    EXPECT_EQ(equal("c_nb[5]"), 1.0);
    EXPECT_EQ(equal("c_nb[6]"), 1.0);
    expect_no_force(lmp, {1, 2, 3});
  }
}

TEST_F(CementHistorySlots, StatelessBondMovedByARemovalInheritsNoSeparation)
{
  // without the fix 1-3 takes 1-2's separated state: a false re-assembly is counted at rest
  const std::vector<Position> at = {{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}};
  for (const std::string newton : {"on", "off"}) {
    SCOPED_TRACE("newton_bond " + newton);
    restart_instance();
    commands(star(newton, "mode stateless", FIXED_COEFF, at, {2, 3}));
    commands("set atom 2 x 1.5\nrun 0 post no");
    ASSERT_EQ(equal("c_nb[5]"), 1.0);
    commands(REMOVE_1_2 + "run 0 post no");
    ASSERT_EQ(equal("bonds"), 1.0);
    EXPECT_EQ(equal("c_nb[5]"), 1.0);
    EXPECT_EQ(equal("c_nb[6]"), 0.0);    // 1-3 never separated: nothing re-assembled
    expect_no_force(lmp, {1, 2, 3});
    // pulled beyond r2, 1-3 separates for the first time
    commands("set atom 3 y 1.5\nrun 0 post no");
    EXPECT_EQ(equal("c_nb[5]"), 2.0);
    EXPECT_EQ(equal("c_nb[6]"), 0.0);
  }
}

// ---------------------------------------------------------------------------------------------
// the history's memory follows the atoms that hold cement bonds

TEST_F(CementHistorySlots, KeepsHistoriesOnlyForTheAtomsThatHoldCement)
{
  // 12,000 masses, of which a layer of 400 is cemented (800 bonds, newton_bond on: each bond
  // held at one of its atoms): the history's memory follows the layer, not the 12,000 masses
  // x 6 bond slots that a history per slot keeps (a double and half a byte each)
  commands("units si\natom_style bond\natom_modify map array\nboundary p p f\nlattice sc 1.0\n"
           "region box block 0 20 0 20 -1 31\n"
           "create_box 1 box bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 6\n"
           "region block block 0 20 0 20 0 29.5\ncreate_atoms 1 region block\nmass 1 1.0\n"
           "region bottom block INF INF INF INF -0.5 0.5\ngroup layer region bottom\n"
           "pair_style zero 1.1\npair_coeff * *\ncomm_modify cutoff 1.5\nbond_style cement\n"
           "bond_coeff 1 " + SET_COEFF + "\nspecial_bonds lj/coul 0 1 1\n"
           "create_bonds many layer layer 1 0.99 1.01\nrun 0 post no");
  ASSERT_EQ(equal("count(all)"), 12000.0);
  ASSERT_EQ(equal("count(layer)"), 400.0);
  ASSERT_EQ(equal("bonds"), 800.0);    // periodic in x and y: 2 bonds a mass
  const auto histories = lmp->modify->get_fix_by_style("^CEMENT_HISTORY$");
  ASSERT_EQ(histories.size(), 1u);
  const double bytes = histories[0]->memory_usage();
  const double per_slot = 12000.0 * 6 * (sizeof(double) + 0.5);
  EXPECT_LT(bytes, 0.25 * per_slot) << bytes << " bytes";
  // at least an entry (partner, state, rest length) for each of the 800 bonds
  EXPECT_GT(bytes, 800.0 * (sizeof(LAMMPS_NS::tagint) + 1 + sizeof(double))) << bytes;
  // and every bond set at its own length, at rest
  EXPECT_NEAR(equal("pe"), -800.0 * CementKernel::cement_break_energy(
                                        CementKernel::cement_zones_relative(1.0, 0.2, 0.02, 500.0,
                                                                            500.0, 500.0)),
              1e-9);
}

// ---------------------------------------------------------------------------------------------
// what a restart file brings back of the history is checked

TEST_F(CementHistorySlots, CorruptHistoryInARestartFileIsAnError)
{
  // atom 1's history in the file (a count of values, then partner, state, r0 per bond) made
  // unusable: a NaN rest length, a state no bond has, a count that is not 3 per bond; read
  // back, each is an error naming the atom and the value, not a NaN force, a state the law does
  // not know or values read out of place
  const std::string file = CEMENT_BINARY_DIR "/tests/cement_slots_corrupt.restart";
  const double d = 1.05 - 0.1;
  const double r0 = std::sqrt(d * d);    // the bond's length as the style computes it
  const std::string scene =
      "units si\natom_style bond\natom_modify map array\nboundary f f f\n"
      "region box block -3 3 -3 3 -3 3\ncreate_box 1 box bond/types 1 extra/bond/per/atom 2\n"
      "mass 1 1.0\ncreate_atoms 1 single 0.1 0 0\ncreate_atoms 1 single 1.05 0 0\n"
      "pair_style zero 3.5\npair_coeff * *\nbond_style cement\nbond_coeff 1 " + SET_COEFF + "\n"
      "create_bonds single/bond 1 1 2\nrun 0 post no\nwrite_restart " + file + "\n";
  // the field's place before r0 (in doubles), the value written there, what the error says
  const struct {
    int before;
    double value;
    const char *says;
  } cases[] = {{0, std::nan(""), "rest length nan"}, {1, 99.0, "state 99"},
               {3, 5.0, "4 values (expected 3 per bond"}};
  for (const auto &field : cases) {
    SCOPED_TRACE(field.says);
    restart_instance();
    commands(scene);
    std::string bytes;
    {
      std::ifstream in(file, std::ios::binary);
      bytes.assign(std::istreambuf_iterator<char>(in), {});
    }
    const std::string pattern(reinterpret_cast<const char *>(&r0), sizeof(double));
    const auto at = bytes.find(pattern);
    ASSERT_NE(at, std::string::npos);
    ASSERT_EQ(bytes.find(pattern, at + 1), std::string::npos);    // the entry's only
    bytes.replace(at - field.before * sizeof(double), sizeof(double),
                  std::string(reinterpret_cast<const char *>(&field.value), sizeof(double)));
    {
      std::ofstream out(file, std::ios::binary | std::ios::trunc);
      out << bytes;
    }
    restart_instance();
    const std::string message = error_of("read_restart " + file + "\npair_style zero 3.5\n"
                                         "pair_coeff * *\nrun 0 post no");
    EXPECT_THAT(message, ::testing::HasSubstr("corrupt restart file?"));
    EXPECT_THAT(message, ::testing::HasSubstr(field.says));
    EXPECT_THAT(message, ::testing::HasSubstr("history of atom 1"));
  }
  std::remove(file.c_str());
}

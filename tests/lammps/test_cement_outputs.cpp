/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// The outputs people expect from a cement scene: the set check of bond_style cement
// (property P1, cement_set_report.h), compute cement/damage/atom, compute cement/fragments, the
// named columns of the break records, and the scenes' output folders.
#include "cement_test.h"

#include "bond.h"
#include "force.h"
#include "lammps.h"

#include "gmock/gmock.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

using namespace CementTest;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

// two unit masses 1.0 m apart, cemented (set), with a bumper of threshold L and stiffness k
// between them; special_bonds lj `w`: whether the pair acts across the cemented pair
std::string pair_scene(double L, double k, const std::string &w, const std::string &extra = "")
{
  return "units si\natom_style bond\natom_modify map array\nboundary f f f\n"
         "region box block -5 5 -5 5 -5 5\n"
         "create_box 1 box bond/types 1 extra/bond/per/atom 1 extra/special/per/atom 2\n"
         "mass 1 1.0\ncreate_atoms 1 single 0 0 0\ncreate_atoms 1 single 1.0 0 0\n"
         "special_bonds lj " + w + " 1 1\n"
         "pair_style bumper 1.5\npair_coeff 1 1 " + num(k) + " " + num(L) + " 0.0\n" + extra +
         "bond_style cement\nbond_coeff 1 zones 500 500 500 set 0.1 0.02 widths relative\n"
         "create_bonds single/bond 1 1 2\nfix 1 all nve\nthermo_style custom step pe\nrun 0 post no\n";
}

// the set report's figures, as bond_style cement's extract("set_check") gives them
std::vector<double> set_figures(LAMMPS_NS::LAMMPS *lmp)
{
  int dim = -1;
  auto *v = static_cast<double *>(lmp->force->bond->extract("set_check", dim));
  if (!v || dim != 1) return {};
  return {v[0], v[1], v[2], v[3], v[4], v[5]};
}

// "Bond cement: set N bonds ...; K cement pairs ..." of an output: {N, F, K, F2}
std::vector<double> set_line(const std::string &output)
{
  static const std::regex line("Bond cement: set ([0-9]+) bonds at the set-up; largest "
                               "cement force at the set ([-+0-9.eE]+) \\(force units\\); "
                               "([0-9]+) cement pairs inside the pair style's reach \\(largest "
                               "pair force ([-+0-9.eE]+)\\), ([0-9]+) of them will not hold, ([0-9]+) more at risk");
  std::smatch m;
  if (!std::regex_search(output, m, line)) return {};
  return {std::stod(m[1]), std::stod(m[2]), std::stod(m[3]), std::stod(m[4]), std::stod(m[5]),
          std::stod(m[6])};
}

// a simple-cubic block of unit masses 1 m apart, nearest neighbours cemented (set), bumpers of
// threshold L acting across the cement (special_bonds lj 1)
std::string block_scene(double L, const std::string &newton)
{
  return "units si\natom_style bond\natom_modify map array\nnewton on " + newton + "\n"
         "boundary f f f\nlattice sc 1.0\nregion box block -0.5 5.5 -0.5 2.5 -0.5 2.5\n"
         "create_box 1 box bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 12\n"
         "create_atoms 1 box\nmass 1 1.0\nspecial_bonds lj 0 1 1\n"
         "pair_style bumper 1.5\npair_coeff 1 1 1000 " + num(L) + " 0.0\ncomm_modify cutoff 2.5\n"
         "bond_style cement\nbond_coeff 1 zones 500 500 500 set 0.1 0.02 widths relative\n"
         "create_bonds many all all 1 0.99 1.01\nspecial_bonds lj 1 1 1\n"
         "variable nb equal bonds\nthermo_style custom step pe\nrun 0 post no\n"
         "print \"BONDS ${nb}\"\n";
}

double after(const std::string &output, const std::string &key)
{
  const auto at = output.find(key + " ");
  if (at == std::string::npos) return NAN;
  return std::atof(output.c_str() + at + key.size() + 1);
}

}    // namespace

class CementOutputs : public LammpsTest {};

// ---------------------------------------------------------------------------------------------
// the set check

TEST_F(CementOutputs, SetCheckSoundSceneReportsNoForce)
{
  // threshold 0.9 m < the rest length 1.0 m: no pair force across the cement at the set
  commands(pair_scene(0.9, 1000.0, "1"));
  const auto fig = set_figures(lmp);
  ASSERT_EQ(fig.size(), 6u);
  EXPECT_EQ(fig[0], 1.0);    // one bond set
  EXPECT_EQ(fig[1], 0.0);    // an instant-set law: no force at the set
  EXPECT_EQ(fig[2], 0.0);
  EXPECT_EQ(fig[3], 0.0);
  EXPECT_EQ(fig[4], 0.0);
  EXPECT_EQ(fig[5], 0.0);

  std::string output;
  ASSERT_EQ(run_lmp(pair_scene(0.9, 1000.0, "1"), output), 0) << output;
  EXPECT_THAT(output, HasSubstr("Bond cement: set 1 bonds at the set-up; largest cement "
                                "force at the set 0 (force units); 0 cement pairs"));
  EXPECT_THAT(output, Not(HasSubstr("WARNING")));
}

TEST_F(CementOutputs, SetCheckWarnsWhenTheBumperPushesAcrossTheCement)
{
  // threshold 1.2 m > rest length 1.0 m, k 1000 N/m: 200 N pushes the pair apart at the set,
  // 150 N in the middle of the cohesion zone (1.05 m) against a strength of 500 x 0.1 / 2 = 25 N
  std::string output;
  ASSERT_EQ(run_lmp(pair_scene(1.2, 1000.0, "1"), output), 0) << output;
  const auto fig = set_line(output);
  ASSERT_EQ(fig.size(), 6u) << output;
  EXPECT_EQ(fig[0], 1.0);
  EXPECT_EQ(fig[2], 1.0);
  EXPECT_NEAR(fig[3], 200.0, 1e-9);
  EXPECT_EQ(fig[4], 1.0);
  EXPECT_THAT(output, HasSubstr("WARNING: Bond cement: 1 cement pairs set inside the pair "
                                "style's reach will not hold"));
  EXPECT_THAT(output, HasSubstr("bond 1-2 (type 1) set at r = 1: pair force 200 there and 150 in "
                                "the middle of the cohesion zone"));
  EXPECT_THAT(output, HasSubstr("pair threshold 1.2, against the cement's strength 25 and reach "
                                "r1 = 1.1"));

  // a weak bumper (threshold 1.02 m, 100 N/m: 2 N at the set, none at 1.05 m): the cement holds
  // (the pair's force is then what it was before the set, e.g. a weight the pair carries)
  commands(pair_scene(1.02, 100.0, "1"));
  auto weak = set_figures(lmp);
  ASSERT_EQ(weak.size(), 6u);
  EXPECT_EQ(weak[2], 1.0);
  EXPECT_NEAR(weak[3], 2.0, 1e-9);
  EXPECT_EQ(weak[4], 0.0);
  ASSERT_EQ(run_lmp(pair_scene(1.02, 100.0, "1"), output), 0) << output;
  EXPECT_THAT(output, HasSubstr("1 cement pairs inside the pair style's reach (largest pair force "
                                "2), 0 of them will not hold, 0 more at risk"));
  EXPECT_THAT(output, Not(HasSubstr("WARNING")));
  // a weak bumper that still pushes at the cement's reach (threshold 1.15 m > r1 = 1.1 m,
  // 10 N/m: 1.5 N at the set): the cement out-pulls it 3 mm out, the set holds
  restart_instance();
  commands(pair_scene(1.15, 10.0, "1"));
  EXPECT_EQ(set_figures(lmp)[2], 1.0);
  EXPECT_EQ(set_figures(lmp)[4], 0.0);
  EXPECT_EQ(set_figures(lmp)[5], 0.0);
  // a stiff bumper whose threshold is inside the cohesion zone (1.09 m < r1, 1e5 N/m: 9000 N at
  // the set against a strength of 25 N): an equilibrium exists near 1.09 m, but from rest the
  // push throws the masses beyond the reach
  restart_instance();
  commands(pair_scene(1.09, 1e5, "1"));
  EXPECT_EQ(set_figures(lmp)[4], 1.0);
  // the work criterion on both sides of its edge: the push k (L - r) against the tent's pull,
  // k = k2 = 500 N/m, L inside the cohesion zone: from rest the masses reach r1 = 1.1 m only if
  // the push's whole work k (L - r0)^2 / 2 exceeds the pull's work to r1, k2 z2^2 / 4 = 1.25 J,
  // i.e. L - r0 > sqrt(0.005) = 0.0707 m; at risk above half that work, L - r0 > 0.05 m
  for (const double L : {1.04, 1.06, 1.08}) {
    restart_instance();
    commands(pair_scene(L, 500.0, "1"));
    EXPECT_EQ(set_figures(lmp)[4], L > 1.0707 ? 1.0 : 0.0) << L;
    EXPECT_EQ(set_figures(lmp)[5], L > 1.05 && L < 1.0707 ? 1.0 : 0.0) << L;
  }
  ASSERT_EQ(run_lmp(pair_scene(1.06, 500.0, "1"), output), 0) << output;
  EXPECT_THAT(output, HasSubstr("0 of them will not hold, 1 more at risk"));
  EXPECT_THAT(output, Not(HasSubstr("WARNING")));    // at risk: reported, not warned about
}

TEST_F(CementOutputs, SetCheckFollowsSpecialBondsAndExclusions)
{
  // the scenes' special_bonds lj 0: the bumper does not act across the cement
  commands(pair_scene(1.2, 1000.0, "0"));
  EXPECT_EQ(set_figures(lmp)[2], 0.0);
  restart_instance();
  commands(pair_scene(1.2, 1000.0, "1", "neigh_modify exclude type 1 1\n"));
  EXPECT_EQ(set_figures(lmp)[2], 0.0);
}

TEST_F(CementOutputs, SetCheckReportsTheForceOfAFixedLawAtItsFirstEvaluation)
{
  // a fixed rest length 1.0 m, bonded at 1.05 m: in the rising cohesion tent, -k2 (r - r0)
  commands("units si\natom_style bond\natom_modify map array\nboundary f f f\n"
           "region box block -5 5 -5 5 -5 5\n"
           "create_box 1 box bond/types 1 extra/bond/per/atom 1 extra/special/per/atom 2\n"
           "mass 1 1.0\ncreate_atoms 1 single 0 0 0\ncreate_atoms 1 single 1.05 0 0\n"
           "pair_style zero 1.5\npair_coeff * *\nspecial_bonds lj 0 1 1\n"
           "bond_style cement\nbond_coeff 1 zones 500 500 500 1.0 0.2 0.02\n"
           "create_bonds single/bond 1 1 2\nrun 0 post no\n");
  const auto fig = set_figures(lmp);
  ASSERT_EQ(fig.size(), 6u);
  EXPECT_EQ(fig[0], 1.0);
  EXPECT_NEAR(fig[1], 500.0 * 0.05, 1e-9);
  EXPECT_EQ(fig[2], 0.0);
  // a second run sets nothing: the figures stay those of the last set
  commands("run 0 post no");
  EXPECT_NEAR(set_figures(lmp)[1], 25.0, 1e-9);
}

TEST_F(CementOutputs, SetCheckSameOnOneAndTwoRanksNewtonOnOff)
{
  for (const char *newton : {"on", "off"}) {
    std::vector<double> ref;
    for (int np : {1, 2}) {
      std::string output;
      ASSERT_EQ(run_lmp(block_scene(1.2, newton), output, "", np), 0) << output;
      const auto fig = set_line(output);
      ASSERT_EQ(fig.size(), 6u) << output;
      const double nbonds = after(output, "BONDS");
      EXPECT_EQ(fig[0], nbonds) << newton << " np " << np;    // every bond set once
      EXPECT_EQ(fig[2], nbonds) << newton << " np " << np;    // and every one pushed
      EXPECT_NEAR(fig[3], 200.0, 1e-6);
      EXPECT_EQ(fig[4], nbonds) << newton << " np " << np;
      EXPECT_THAT(output, HasSubstr("will not hold: from rest, the pair pushes them beyond"));
      if (ref.empty()) ref = fig;
      else EXPECT_EQ(fig, ref) << newton;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// compute cement/damage/atom

namespace {
// three masses on a line; the bond 1-2 is made beyond r2 (broken at the set-up), 2-3 at rest;
// then mass 1 is moved far beyond the ghost cutoff, to the other processor's side
std::string damage_scene(const std::string &newton)
{
  return "units si\natom_style bond\natom_modify map array\nnewton on " + newton + "\n"
         "boundary f f f\nprocessors * 1 1\nregion box block -5 5 -5 5 -5 5\n"
         "create_box 1 box bond/types 1 extra/bond/per/atom 2 extra/special/per/atom 4\n"
         "mass 1 1.0\ncreate_atoms 1 single -0.75 0 0\ncreate_atoms 1 single 0.75 0 0\n"
         "create_atoms 1 single 1.75 0 0\npair_style zero 1.5\npair_coeff * *\n"
         "comm_modify cutoff 2.5\nspecial_bonds lj 0 1 1\n"
         "bond_style cement\nbond_coeff 1 zones 500 500 500 1.0 0.1 0.02\n"
         "create_bonds single/bond 1 1 2\ncreate_bonds single/bond 1 2 3\n"
         "compute nb all cement/breaks\ncompute dmg all cement/damage/atom\n"
         "compute sd all reduce sum c_dmg\nthermo_style custom step c_nb c_sd\nrun 0 post no\n"
         "set atom 1 x -4.5\nrun 0 post no\n"
         "print \"DAMAGE $(C_dmg[1]) $(C_dmg[2]) $(C_dmg[3]) SUM $(c_sd) BROKEN $(c_nb)\"\n";
}
}    // namespace

TEST_F(CementOutputs, DamageCountsBrokenBondsAtBothAtoms)
{
  for (const char *newton : {"on", "off"})
    for (int np : {1, 2}) {
      std::string output;
      ASSERT_EQ(run_lmp(damage_scene(newton), output, "", np), 0) << output;
      const auto at = output.find("DAMAGE ");
      ASSERT_NE(at, std::string::npos) << output;
      std::istringstream in(output.substr(at + 7));
      double d1 = -1, d2 = -1, d3 = -1, sum = -1, broken = -1;
      std::string skip;
      in >> d1 >> d2 >> d3 >> skip >> sum >> skip >> broken;
      EXPECT_EQ(broken, 1.0) << newton << " np " << np;
      EXPECT_EQ(d1, 1.0) << newton << " np " << np;
      EXPECT_EQ(d2, 1.0) << newton << " np " << np;
      EXPECT_EQ(d3, 0.0) << newton << " np " << np;
      EXPECT_EQ(sum, 2.0) << newton << " np " << np;
    }
}

TEST_F(CementOutputs, DamageOfAPulledBlockIsTwiceTheBreaks)
{
  commands("units si\natom_style bond\natom_modify map array\nboundary f f f\nlattice sc 1.0\n"
           "region box block -0.5 5.5 -0.5 2.5 -0.5 2.5\n"
           "create_box 1 box bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 12\n"
           "create_atoms 1 box\nmass 1 1.0\nspecial_bonds lj 0 1 1\n"
           "pair_style zero 1.5\npair_coeff * *\ncomm_modify cutoff 2.5\n"
           "bond_style cement\nbond_coeff 1 zones 500 500 500 set 0.1 0.02 widths relative\n"
           "create_bonds many all all 1 0.99 1.01\n"
           "compute nb all cement/breaks\ncompute dmg all cement/damage/atom\n"
           "compute sd all reduce sum c_dmg\ncompute mx all reduce max c_dmg\n"
           "thermo_style custom step c_nb c_sd c_mx\nrun 0 post no\n"
           "region right block 2.6 INF INF INF INF INF\ngroup right region right\n"
           "velocity right set 5 0 0\nfix 1 all nve\ntimestep 1e-3\nrun 100 post no\n");
  const double nb = equal("c_nb");
  EXPECT_EQ(nb, 9.0);    // the 3 x 3 bonds across the plane x = 2.5
  EXPECT_EQ(equal("c_sd"), 2.0 * nb);
  EXPECT_EQ(equal("c_mx"), 1.0);

  // the broken bonds (type 0) are kept in restart files: the same damage read back
  const std::string file = CEMENT_BINARY_DIR "/tests/cement_damage.restart";
  commands("write_restart " + file + "\nclear\nread_restart " + file + "\n"
           "pair_style zero 1.5\npair_coeff * *\n"
           "compute dmg all cement/damage/atom\ncompute sd all reduce sum c_dmg\n"
           "compute mx all reduce max c_dmg\nthermo_style custom step c_sd c_mx\nrun 0 post no\n");
  EXPECT_EQ(equal("c_sd"), 18.0);
  EXPECT_EQ(equal("c_mx"), 1.0);
  std::remove(file.c_str());
}

// ---------------------------------------------------------------------------------------------
// compute cement/fragments

namespace {
// three bonded pieces on a line: masses 1+1+3 = 5 (IDs 1-3), 3+3 = 6 (IDs 4-5), 1 (ID 6)
std::string fragments_scene(const std::string &dump)
{
  return "units si\natom_style bond\natom_modify map array\nboundary f f f\n"
         "processors * 1 1\nregion box block -5 5 -5 5 -5 5\n"
         "create_box 2 box bond/types 1 extra/bond/per/atom 2 extra/special/per/atom 4\n"
         "mass 1 1.0\nmass 2 3.0\n"
         "create_atoms 1 single -4 0 0\ncreate_atoms 1 single -3 0 0\ncreate_atoms 2 single -2 0 0\n"
         "create_atoms 2 single 0.5 0 0\ncreate_atoms 2 single 1.5 0 0\ncreate_atoms 1 single 4 0 0\n"
         "pair_style zero 1.5\npair_coeff * *\ncomm_modify cutoff 2.5\nspecial_bonds lj 0 1 1\n"
         "bond_style harmonic\nbond_coeff 1 100 1.0\ncreate_bonds many all all 1 0.99 1.01\n"
         "compute agg all aggregate/atom 1e-6\ncompute frag all cement/fragments c_agg largest 4\n"
         "thermo_style custom step c_frag c_frag[1] c_frag[2] c_frag[3] c_frag[4]\n" +
      (dump.empty() ? "" : "dump fr all local 1 " + dump + " c_frag[1] c_frag[2] c_frag[3]\n" +
                                "fix hist all ave/histo 1 1 1 0.0 10.0 10 c_frag[3] mode vector "
                                "kind local file " + dump + ".histo\n") +
      "run 0 post no\n"
      "print \"FRAGMENTS $(c_frag) $(c_frag[1]) $(c_frag[2]) $(c_frag[3]) $(c_frag[4])\"\n";
}
}    // namespace

TEST_F(CementOutputs, FragmentsCountAndMassesOfKnownPieces)
{
  const std::string file = CEMENT_BINARY_DIR "/tests/cement_fragments.dump";
  commands(fragments_scene(file));
  EXPECT_EQ(equal("c_frag"), 3.0);
  EXPECT_EQ(equal("c_frag[1]"), 6.0);
  EXPECT_EQ(equal("c_frag[2]"), 5.0);
  EXPECT_EQ(equal("c_frag[3]"), 1.0);
  EXPECT_EQ(equal("c_frag[4]"), 0.0);    // fewer fragments than asked for
  commands("undump fr");
  const auto rows = read_dump_local(file);
  ASSERT_EQ(rows.size(), 3u);
  // fragment ID (the lowest atom ID, aggregate/atom's), atoms, mass; by decreasing mass
  EXPECT_EQ(rows[0], (std::vector<double>{4, 2, 6}));
  EXPECT_EQ(rows[1], (std::vector<double>{1, 3, 5}));
  EXPECT_EQ(rows[2], (std::vector<double>{6, 1, 1}));
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_THAT(text, HasSubstr("ITEM: ENTRIES c_frag[1] c_frag[2] c_frag[3]"));
  std::remove(file.c_str());
  // the mass histogram by LAMMPS's fix ave/histo on the local array: bins of 1 kg from 0 to
  // 10 kg, one count each in [1, 2), [5, 6), [6, 7)
  commands("unfix hist");
  std::ifstream histo(file + ".histo");
  std::vector<double> counts;
  double total = -1;
  for (std::string line; std::getline(histo, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    std::vector<double> v;
    for (double x; in >> x;) v.push_back(x);
    if (v.size() == 6) total = v[2];    // TimeStep Nbins Total Missing Min Max
    if (v.size() == 4) counts.push_back(v[2]);
  }
  EXPECT_EQ(total, 3.0);
  EXPECT_EQ(counts, (std::vector<double>{0, 1, 0, 0, 0, 1, 1, 0, 0, 0}));
  std::remove((file + ".histo").c_str());

  // on 2 ranks (the pieces on both sides of x = 0, the middle one across it): the same
  std::string output;
  ASSERT_EQ(run_lmp(fragments_scene(""), output, "", 2), 0) << output;
  EXPECT_THAT(output, HasSubstr("FRAGMENTS 3 6 5 1 0"));
}

// "bonds": the IDs made from the bonds alone (no neighbour list) are aggregate/atom's with a
// cutoff that joins no unbonded pair, on the whole box and on a group that cuts a piece in two,
// with newton_bond on and off, on 1 and 2 ranks (the pieces on both sides of x = 0)
namespace {
std::string fragments_from_bonds(const std::string &newton)
{
  return "newton on " + newton + "\n" + fragments_scene("") +
      "group most id 1 3 4 5 6\n"    // without atom 2: piece 1-3 falls in two
      "compute aggm most aggregate/atom 1e-6\n"
      "compute fb all cement/fragments bonds largest 4\ncompute fbm most cement/fragments bonds\n"
      "variable d atom abs(c_fb-c_agg)+abs(c_fbm-c_aggm)\ncompute dmax all reduce max v_d\n"
      "compute ids all reduce sum c_fb c_fbm\n"
      "thermo_style custom step c_fb c_fbm c_dmax c_ids[1] c_ids[2]\nrun 0 post no\n"
      "print \"BONDS $(c_fb) $(c_fb[1]) $(c_fb[2]) $(c_fbm) $(c_dmax) $(c_ids[1]) $(c_ids[2])\"\n";
}
}    // namespace

TEST_F(CementOutputs, FragmentsFromTheBondsAreAggregateAtomIDs)
{
  for (const std::string newton : {"on", "off"}) {
    commands(fragments_from_bonds(newton));
    EXPECT_EQ(equal("c_fb"), 3.0) << newton;
    EXPECT_EQ(equal("c_fb[1]"), 6.0) << newton;
    EXPECT_EQ(equal("c_fb[2]"), 5.0) << newton;
    EXPECT_EQ(equal("c_fbm"), 4.0) << newton;    // {1}, {3}, {4, 5}, {6}
    EXPECT_EQ(equal("c_dmax"), 0.0) << newton;
    // the IDs themselves: 1 1 1 4 4 6 (sum 17); in the group 1 0 3 4 4 6 (18)
    EXPECT_EQ(equal("c_ids[1]"), 17.0) << newton;
    EXPECT_EQ(equal("c_ids[2]"), 18.0) << newton;
    std::string output;
    ASSERT_EQ(run_lmp(fragments_from_bonds(newton), output, "", 2), 0) << output;
    EXPECT_THAT(output, HasSubstr("BONDS 3 6 5 4 0 17 18")) << newton;
    restart_instance();
  }
}

TEST_F(CementOutputs, FragmentsClearErrors)
{
  commands("units si\natom_style bond\nregion box block 0 1 0 1 0 1\ncreate_box 1 box\nmass 1 1.0\n"
           "compute ke all ke/atom\ncompute t all temp\n");
  EXPECT_THAT(error_of("compute f all cement/fragments c_nothing\nrun 0"),
              HasSubstr("compute nothing does not exist"));
  restart_instance();
  commands("units si\natom_style bond\nregion box block 0 1 0 1 0 1\ncreate_box 1 box\nmass 1 1.0\n"
           "compute t all temp\n");
  EXPECT_THAT(error_of("compute f all cement/fragments c_t\nrun 0"),
              HasSubstr("does not give a per-atom vector"));
  restart_instance();
  commands("units si\natom_style bond\nregion box block 0 1 0 1 0 1\ncreate_box 1 box\nmass 1 1.0\n");
  EXPECT_THAT(error_of("compute f all cement/fragments v_x"), HasSubstr("must be c_ID"));
  restart_instance();
  commands("units si\natom_style bond\nregion box block 0 1 0 1 0 1\ncreate_box 1 box\nmass 1 1.0\n");
  EXPECT_THAT(error_of("compute f all cement/fragments c_agg largest 0"),
              HasSubstr("largest 0 is out of range"));
}

// ---------------------------------------------------------------------------------------------
// the break records name their columns in a dump local's header

TEST_F(CementOutputs, BreakRecordsNameTheirColumns)
{
  const std::string file = CEMENT_BINARY_DIR "/tests/cement_named_records.dump";
  const std::string scene =
      "units si\natom_style bond\natom_modify map array\nboundary f f f\n"
      "region box block -5 5 -5 5 -5 5\n"
      "create_box 1 box bond/types 1 extra/bond/per/atom 1 extra/special/per/atom 2\n"
      "mass 1 1.0\ncreate_atoms 1 single 0 0 0\ncreate_atoms 1 single 1.0 0 0\n"
      "pair_style zero 1.5\npair_coeff * *\nspecial_bonds lj 0 1 1\n"
      "bond_style cement store/local brk 1\nbond_coeff 1 zones 500 500 500 set 0.1 0.02 widths relative\n"
      "create_bonds single/bond 1 1 2\nvelocity all set 0 0 0\nset atom 2 vx 5.0\n"
      "fix 1 all nve\ntimestep 1e-3\n";
  commands(scene + "dump d all local 1 " + file + " f_brk[*]\nrun 100 post no\nundump d\n");
  {
    std::ifstream in(file);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_THAT(text, HasSubstr("ITEM: ENTRIES step time id1 id2 x y z zone\n"));
    EXPECT_EQ(read_dump_local(file).size(), 1u);
  }
  // a name of the user's own (dump_modify colname) is kept, the others named
  restart_instance();
  commands(scene + "dump d all local 1 " + file + " f_brk[3] f_brk[4] f_brk[8]\n"
           "dump_modify d colname 3 from_zone\nrun 100 post no\nundump d\n");
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_THAT(text, HasSubstr("ITEM: ENTRIES id1 id2 from_zone\n"));
  std::remove(file.c_str());
}

// ---------------------------------------------------------------------------------------------
// the scenes' output folders: LAMMPS's `shell mkdir` makes nested folders itself and takes
// every argument as a folder, so `shell mkdir -p DIR` made a folder named "-p"

TEST(CementScenes, NoScriptAsksShellMkdirForDashP)
{
  for (const auto &entry : std::filesystem::directory_iterator(source_path("inputs"))) {
    if (entry.path().extension() != ".in") continue;
    std::ifstream in(entry.path());
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      EXPECT_FALSE(std::regex_search(line, std::regex("shell\\s+mkdir\\s+-p")))
          << entry.path() << ":" << n << ": " << line;
    }
  }
}

TEST(CementScenes, SceneLeavesNoDashPFolderAndMakesItsNestedOutput)
{
  namespace fs = std::filesystem;
  const fs::path work = fs::path(CEMENT_BINARY_DIR) / "tests" / "scene_mkdir";
  fs::remove_all(work);
  fs::create_directories(work);
  const fs::path out = work / "a" / "b" / "hanging_cubes";
  std::string output;
  // the whole scene (about 1 s), from another working directory
  const int rc = run_lmp("shell cd " + work.string() +
                             "\nvariable out index " + out.string() + "\ninclude " +
                             source_path("inputs/hanging_cubes.in") + "\n",
                         output, "LAMMPS_PLUGIN_PATH=" CEMENT_BINARY_DIR);
  EXPECT_EQ(rc, 0) << output;
  EXPECT_TRUE(fs::is_directory(out)) << output;
  EXPECT_FALSE(fs::exists(work / "-p"));
  EXPECT_FALSE(fs::exists(fs::path(source_path("")) / "-p"));
  fs::remove_all(work);
}

/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// LAMMPS-driven tests of bond_style cement and compute cement/breaks.
#include "cement_test.h"
#include "cement_history_scene.h"

#include "cement_law.h"

#include "gmock/gmock.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace CementTest;
using namespace CementKernel;
using ::testing::HasSubstr;

namespace {


// a jiggled simple-cubic block nx x ny x nz of unit masses, nearest neighbours cemented
std::string block(int nx, int ny, int nz, const std::string &boundary, const std::string &coeffs)
{
  return "units si\natom_style bond\natom_modify map array\nboundary " + boundary + "\n"
         "lattice sc 1.0\nregion box block 0 " + std::to_string(nx) + " 0 " + std::to_string(ny) +
         " 0 " + std::to_string(nz) + "\n"
         "create_box 1 box bond/types 2 extra/bond/per/atom 6 extra/special/per/atom 12\n"
         "create_atoms 1 box\nmass 1 1.0\npair_style zero 1.1\npair_coeff * *\ncomm_modify cutoff 2.5\n" + coeffs +
         "special_bonds lj/coul 0 1 1\n"
         "create_bonds many all all 1 0.99 1.01\ncompute ct all count/type bond\n" +
      (coeffs.find("bond_style cement") != std::string::npos
           ? "compute nb all cement/breaks\nthermo_style custom step pe c_nb c_ct\n"
           : "thermo_style custom step pe c_ct\n");
}

const double R0 = 1.0, K = 500.0;
const CementZones FIG11 = cement_zones_relative(R0, 0.20, 0.02, K, K, K);

double law(const CementZones &p, double r)
{
  double e;
  int z;
  return cement_force(p, r, e, z);
}

}    // namespace

// what a script reading a cement data file back needs before read_data
const std::string DATA_HEAD = "units si\natom_style bond\natom_modify map array\nboundary p p p\n"
                              "bond_style cement\npair_style zero 1.1\ncomm_modify cutoff 2.5\n";

class BondCement : public LammpsTest {
 protected:
  double r() { return equal("v_r"); }
  double fx2() { return equal("v_f"); }
};

// ---------------------------------------------------------------------------------------------
// two masses pulled apart at constant speed, then pushed back

TEST_F(BondCement, PulledApartFollowsLawBreaksOnceAtR2NeverReforms)
{
  const double v = 0.4, dt = 1e-3, r2 = cement_break_distance(FIG11);
  commands(pair_of_masses(0.9, "cement", "zones 500 500 500 1.0 0.2 0.02 widths relative"));
  commands("fix pull all move variable NULL NULL NULL NULL NULL NULL\nunfix pull\n"
           "group a1 id 1\ngroup a2 id 2\n"
           "fix m1 a1 move linear " + num(-v / 2) + " 0 0\nfix m2 a2 move linear " + num(v / 2) +
           " 0 0\nrun 0 post no");
  int broke_at = -1;
  double rprev = r();
  for (int s = 1; s <= 1100; ++s) {
    command("run 1 pre no post no");
    const double rs = r();
    if (broke_at < 0 && rs >= r2) {
      broke_at = s;
      EXPECT_LT(rprev, r2);    // the first step at or beyond r2
    }
    if (broke_at < 0) {
      ASSERT_NEAR(fx2(), law(FIG11, rs), 1e-9 * K) << "step " << s << " r=" << rs;
      ASSERT_EQ(equal("c_nb"), 0.0);
    } else {
      ASSERT_EQ(fx2(), 0.0) << "step " << s;
      ASSERT_EQ(equal("c_nb"), 1.0);
      ASSERT_EQ(equal("c_ct"), 1.0);    // one type-0 bond
      ASSERT_EQ(equal("pe"), 0.0);
    }
    rprev = rs;
  }
  ASSERT_GT(broke_at, 0);
  EXPECT_NEAR(0.9 + v * dt * broke_at, r2, v * dt);
  // push back through every zone: no force, no re-forming
  commands("unfix m1\nunfix m2\nfix m1 a1 move linear " + num(v) + " 0 0\nfix m2 a2 move linear " +
           num(-v) + " 0 0\nrun 0 post no");
  for (int s = 1; s <= 600; ++s) {
    command("run 1 pre no post no");
    ASSERT_EQ(fx2(), 0.0) << "r=" << r();
  }
  EXPECT_LT(r(), 0.9);
  EXPECT_EQ(equal("c_nb"), 1.0);
  EXPECT_EQ(equal("c_ct"), 1.0);
}

TEST_F(BondCement, StatelessFeelsZoneThreeBarrierAndNeverBreaks)
{
  const double v = 0.4;
  commands(pair_of_masses(0.9, "cement mode stateless",
                          "zones 500 500 500 1.0 0.2 0.02 widths relative"));
  commands("group a1 id 1\ngroup a2 id 2\nthermo_modify lost/bond ignore\n"
           "fix m1 a1 move linear " + num(-v / 2) + " 0 0\nfix m2 a2 move linear " + num(v / 2) +
           " 0 0\nrun 0 post no");
  for (int s = 1; s <= 1100; ++s) {
    command("run 1 pre no post no");
    ASSERT_NEAR(fx2(), law(FIG11, r()), 1e-9 * K);
  }
  EXPECT_GT(r(), 1.3);
  commands("unfix m1\nunfix m2\nfix m1 a1 move linear " + num(v / 2) + " 0 0\nfix m2 a2 move linear " +
           num(-v / 2) + " 0 0\nrun 0 post no");
  double fmax3 = 0.0;
  for (int s = 1; s <= 1100; ++s) {
    command("run 1 pre no post no");
    const double rs = r(), fs = fx2();
    ASSERT_NEAR(fs, law(FIG11, rs), 1e-9 * K) << "r=" << rs;
    if (rs > 1.2 && rs < 1.22) fmax3 = std::max(fmax3, fs);
  }
  // the barrier: repulsive, up to k3 z3 / 2 = 5 N
  EXPECT_NEAR(fmax3, 0.5 * K * 0.02, 0.5 * K * 0.02 * 0.05);
  EXPECT_EQ(equal("c_nb"), 0.0);
  EXPECT_EQ(equal("c_ct"), 0.0);
  // it separated once (reached zone 4) and was pushed back through the barrier once
  EXPECT_LT(r(), 1.0);
  EXPECT_EQ(equal("c_nb[5]"), 1.0);
  EXPECT_EQ(equal("c_nb[6]"), 1.0);
  EXPECT_EQ(equal("c_nb[1]+c_nb[2]+c_nb[3]+c_nb[4]"), 0.0);
}

TEST_F(BondCement, InstantSetTakesTheBondsOwnLength)
{
  // set: a bond made at 0.95 is at rest there, zero force, energy -(break energy)
  commands(pair_of_masses(0.95, "cement", "zones 500 500 500 set 0.2 0.02 widths relative"));
  commands("compute bl all bond/local dist engpot force b1 b2 b3 b4\n"
           "compute r0 all reduce max c_bl[4] inputs local\ncompute zn all reduce max c_bl[5] inputs local\n"
           "thermo_style custom step pe c_r0 c_zn\nrun 0 post no");
  EXPECT_NEAR(fx2(), 0.0, 1e-12);
  const CementZones p = cement_zones_relative(0.95, 0.2, 0.02, K, K, K);
  EXPECT_NEAR(equal("pe"), -cement_break_energy(p), 1e-12);
  EXPECT_NEAR(equal("c_r0"), 0.95, 1e-14);
  EXPECT_EQ(equal("c_zn"), 2.0);
  // the rest length stays: moved to 1.0 the bond pulls with the law of r0 = 0.95
  commands("set atom 2 x 0.525\nrun 0 post no");
  EXPECT_NEAR(fx2(), law(p, 1.0), 1e-9 * K);
  EXPECT_NEAR(equal("c_r0"), 0.95, 1e-14);
}

// The per-bond arrays (state, rest length, fast path) follow the bond list, and must be read
// again at each of its builds, even one of the same length: LAMMPS resets neighbor->ncalls at
// each run's set-up. Here a bond breaks, another is made in its place between two `run 0`
// (one bond in the list both times): it is set at its own length, not taken for the broken one.
TEST_F(BondCement, ABondMadeInPlaceOfABrokenOneIsSetAtItsOwnLength)
{
  commands("units si\natom_style bond\natom_modify map array\nboundary f f f\n"
           "region box block -3 3 -1 1 -1 1\n"
           "create_box 1 box bond/types 1 extra/bond/per/atom 2\nmass 1 1.0\n"
           "create_atoms 1 single -0.5 0 0\ncreate_atoms 1 single 0.5 0 0\nbond_style cement\n"
           "bond_coeff 1 zones 500 500 500 set 0.2 0.02 widths relative\n"
           "create_bonds single/bond 1 1 2\ncompute nb all cement/breaks\n"
           "compute bl all bond/local dist b1\ncompute r0 all reduce max c_bl[2] inputs local\n"
           "variable f equal fx[2]\nthermo_style custom step pe c_nb v_f c_r0\n"
           "run 0 post no\nset atom 2 x 2.0\nrun 0 post no\n");
  ASSERT_EQ(equal("c_nb"), 1.0);
  commands("set atom 2 x 0.4\ncreate_bonds single/bond 1 1 2\nrun 0 post no");
  const CementZones p = cement_zones_relative(0.9, 0.2, 0.02, K, K, K);
  EXPECT_NEAR(equal("pe"), -cement_break_energy(p), 1e-12);
  EXPECT_NEAR(fx2(), 0.0, 1e-12);
  EXPECT_NEAR(equal("c_r0"), 0.9, 1e-14);
  commands("set atom 2 x 0.45\nrun 0 post no");
  EXPECT_NEAR(fx2(), law(p, 0.95), 1e-9 * K);
  EXPECT_EQ(equal("c_nb"), 1.0);
}

TEST_F(BondCement, NewCoefficientsBetweenRunsReachTheFastPath)
{
  // the loop reads each bond's rest length, cohesion width and slopes from a per-bond cache
  // (FastBond, rebuilt with the bond list and after new coefficients): a bond_coeff between runs
  // must reach the force, for a fixed and for a set rest length, in the stop zone (k1) and in the
  // cohesion zone (k2)
  for (const char *rest : {"1.0", "set"}) {
    SCOPED_TRACE(rest);
    TearDown();
    SetUp();
    commands(pair_of_masses(1.0, "cement", std::string("zones 500 300 500 ") + rest + " 0.2 0.02"));
    commands("run 0 post no");
    const CementZones before{1.0, 0.2, 0.02, 500, 300, 500};
    const CementZones after{1.0, 0.2, 0.02, 1000, 600, 500};
    for (const double r : {0.95, 1.05}) {    // zone 1, zone 2
      commands("set atom 2 x " + std::to_string(0.5 * r) + "\nset atom 1 x " +
               std::to_string(-0.5 * r) + "\nbond_coeff 1 zones 500 300 500 " + rest +
               " 0.2 0.02\nrun 0 post no");
      EXPECT_NEAR(fx2(), law(before, r), 1e-9 * K) << "r " << r;
      commands(std::string("bond_coeff 1 zones 1000 600 500 ") + rest + " 0.2 0.02\nrun 0 post no");
      EXPECT_NEAR(fx2(), law(after, r), 1e-9 * K) << "r " << r;
      EXPECT_NE(law(after, r), law(before, r));
    }
  }
}

// ---------------------------------------------------------------------------------------------
// a jiggled periodic block: every zone present, some bonds broken on the first evaluation

namespace {
const char *BLOCK_COEFFS = "bond_style cement\n"
                           "bond_coeff 1 zones 800 500 300 set 0.2 0.05 widths relative\n"
                           "bond_coeff 2 zones 500 500 500 1.0 0.2 0.02\n";
const char *JIGGLE = "run 0 post no\ndisplace_atoms all random 0.15 0.15 0.15 48213 units box\n"
                     "change_box all x scale 1.1 y scale 1.1 z scale 1.1 remap\n";
}    // namespace

TEST_F(BondCement, NewtonBondOnOffAgree)
{
  std::vector<double> f[2];
  double pe[2], nb[2], ct[2];
  for (int newton = 0; newton < 2; ++newton) {
    restart_instance();
    command(newton ? "newton on on" : "newton on off");
    commands(block(4, 3, 3, "p p p", BLOCK_COEFFS));
    commands(JIGGLE);
    command("run 0 post no");
    f[newton] = gather(lmp, "f");
    pe[newton] = equal("pe");
    nb[newton] = equal("c_nb");
    ct[newton] = equal("c_ct");
  }
  ASSERT_EQ(f[0].size(), 36u * 3);
  double fmax = 0.0;
  for (size_t i = 0; i < f[0].size(); ++i) {
    EXPECT_NEAR(f[0][i], f[1][i], 1e-10);
    fmax = std::max(fmax, std::fabs(f[0][i]));
  }
  EXPECT_GT(fmax, 1.0);
  EXPECT_NEAR(pe[0], pe[1], 1e-10);
  EXPECT_GT(nb[0], 0.0);    // the jiggle broke some bonds
  EXPECT_EQ(nb[0], nb[1]);
  EXPECT_EQ(nb[0], ct[0]);  // the running count is the number of type-0 bonds
  EXPECT_EQ(nb[1], ct[1]);
}

// The fast path reads each bond's atoms from its own entry, copied from the bond list when the
// list is built (FastBond in bond_cement.h): atoms sorted in memory (atom_modify sort, at
// neighbor builds) must not leave a stale copy. A vibrating, partly broken block, 60 steps with
// a list rebuilt at every step and the atoms sorted every 5, against the same without sorting.
TEST_F(BondCement, AtomSortingKeepsTheForcesOnTheirAtoms)
{
  std::vector<double> x[2], f[2];
  double nb[2];
  for (int sorted = 0; sorted < 2; ++sorted) {
    restart_instance();
    command("newton on off");
    commands(block(4, 3, 3, "p p p", BLOCK_COEFFS));
    commands(JIGGLE);
    command(sorted ? "atom_modify sort 5 0.5" : "atom_modify sort 0 0");
    commands("velocity all create 0.5 8761 loop geom\nneigh_modify every 1 delay 0 check no\n"
             "fix nve all nve\ntimestep 0.001\nrun 60 post no\n");
    x[sorted] = gather(lmp, "x");
    f[sorted] = gather(lmp, "f");
    nb[sorted] = equal("c_nb");
  }
  ASSERT_EQ(x[0].size(), 36u * 3);
  double fmax = 0.0;
  for (size_t i = 0; i < x[0].size(); ++i) {
    EXPECT_NEAR(x[0][i], x[1][i], 1e-9);    // the same motion but for the order of the sums
    EXPECT_NEAR(f[0][i], f[1][i], 1e-6);
    fmax = std::max(fmax, std::fabs(f[0][i]));
  }
  EXPECT_GT(fmax, 1.0);
  EXPECT_EQ(nb[0], nb[1]);
}

TEST_F(BondCement, SingleMatchesComputeAndReportsZones)
{
  commands(block(4, 3, 3, "p p p", BLOCK_COEFFS));
  commands(JIGGLE);
  commands("compute bl all bond/local engpot dist b1 b2 b3 b4\n"
           "compute esum all reduce sum c_bl[1] inputs local\n"
           "thermo_style custom step pe c_esum\nrun 0 post no\nrun 0 post no");
  EXPECT_NEAR(equal("c_esum"), equal("pe"), 1e-12 * std::fabs(equal("pe")));
  EXPECT_LT(equal("pe"), 0.0);
  // each bond's zone and extension agree with its distance and captured r0 (= 1.0)
  command("dump d all local 1 " CEMENT_BINARY_DIR "/tests/cement_single.dump c_bl[*]");
  command("dump_modify d format float %.17g");
  command("run 0 post no");
  command("undump d");
  int nrows = 0, zones_seen[5] = {0, 0, 0, 0, 0};
  for (const auto &row : read_dump_local(CEMENT_BINARY_DIR "/tests/cement_single.dump")) {
    ASSERT_EQ(row.size(), 6u);
    const double e = row[0], d = row[1], r0 = row[2], zone = row[3], ext = row[4], strain = row[5];
    EXPECT_NEAR(r0, 1.0, 1e-12);
    const CementZones p = cement_zones_relative(r0, 0.2, 0.05, 800, 500, 300);
    double ek;
    int zk;
    cement_force(p, d, ek, zk);
    EXPECT_EQ(zone, zk);
    EXPECT_NEAR(e, ek, 1e-12);
    EXPECT_NEAR(ext, d - r0, 1e-12);
    EXPECT_NEAR(strain, (d - r0) / r0, 1e-12);
    zones_seen[zk]++;
    ++nrows;
  }
  EXPECT_GT(nrows, 50);
  EXPECT_GT(zones_seen[1], 0);
  EXPECT_GT(zones_seen[2], 0);
  EXPECT_GT(zones_seen[3], 0);
}

TEST_F(BondCement, RestartKeepsCapturedRestLengthsAndBrokenBonds)
{
  const std::string file = CEMENT_BINARY_DIR "/tests/cement_restart.bin";
  commands(block(4, 3, 3, "p p p", BLOCK_COEFFS));
  // set at the jiggled positions (rest lengths differ per bond), then stretch the block by 8%
  commands("displace_atoms all random 0.12 0.12 0.12 48213 units box\nrun 0 post no\n"
           "change_box all x scale 1.15 y scale 1.15 z scale 1.15 remap\n"
           "displace_atoms all random 0.1 0.1 0.1 7781 units box\nrun 0 post no");
  const auto f_before = gather(lmp, "f");
  const double pe = equal("pe"), ct = equal("c_ct");
  EXPECT_GT(ct, 0.0);
  command("write_restart " + file);
  restart_instance();
  commands("read_restart " + file + "\ncompute ct all count/type bond\n"
           "thermo_style custom step pe c_ct\nrun 0 post no");
  const auto f_after = gather(lmp, "f");
  ASSERT_EQ(f_before.size(), f_after.size());
  for (size_t i = 0; i < f_before.size(); ++i) EXPECT_NEAR(f_before[i], f_after[i], 1e-12);
  EXPECT_NEAR(equal("pe"), pe, 1e-12 * std::fabs(pe));
  EXPECT_EQ(equal("c_ct"), ct);
  std::remove(file.c_str());
}

TEST_F(BondCement, DataFileKeepsCoefficientsDropsBrokenBonds)
{
  const std::string file = CEMENT_BINARY_DIR "/tests/cement_roundtrip.data";
  commands(block(4, 3, 3, "p p p",
                 "bond_style cement\nbond_coeff 1 zones 800 500 300 1.0 0.2 0.05\n"
                 "bond_coeff 2 nodes 4 -1 800 0 0 0.1 -20 0.3 0 r0 1.1 widths relative gamma 0\n"));
  commands(JIGGLE);
  command("run 0 post no");
  const auto f_before = gather(lmp, "f");
  const double pe = equal("pe"), ct = equal("c_ct");
  const double nbonds = equal("bonds");
  EXPECT_GT(ct, 0.0);
  command("write_data " + file);
  restart_instance();
  commands("units si\natom_style bond\natom_modify map array\nboundary p p p\n"
           "bond_style cement\npair_style zero 1.1\ncomm_modify cutoff 2.5\nread_data " + file + "\n"
           "compute ct all count/type bond\nthermo_style custom step pe c_ct\nrun 0 post no");
  const auto f_after = gather(lmp, "f");
  ASSERT_EQ(f_before.size(), f_after.size());
  for (size_t i = 0; i < f_before.size(); ++i) EXPECT_NEAR(f_before[i], f_after[i], 1e-10);
  EXPECT_NEAR(equal("pe"), pe, 1e-10 * std::fabs(pe));
  EXPECT_EQ(equal("c_ct"), 0.0);                 // broken bonds are not written ...
  EXPECT_EQ(equal("bonds"), nbonds - ct);           // ... they are gone, for ever
  std::remove(file.c_str());
}

// ---------------------------------------------------------------------------------------------
// the history of the set cement through data files and restarts (cement_history_scene.h)

namespace {
// the two tables hold the same bonds with the same energy, force, rest length and zone
void expect_same_bonds(const BondTable &a, const BondTable &b, double tol, const std::string &what)
{
  ASSERT_EQ(a.size(), b.size()) << what;
  for (const auto &[key, ra] : a) {
    const auto it = b.find(key);
    ASSERT_NE(it, b.end()) << what << ": bond " << key.first << "-" << key.second;
    const auto &rb = it->second;
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(ra[c], rb[c], tol) << what << ": bond " << key.first << "-" << key.second
                                     << " column " << c;
    EXPECT_EQ(ra[3], rb[3]) << what << ": zone of bond " << key.first << "-" << key.second;
  }
}
}    // namespace

class BondCementDataFile : public LammpsTest,
                           public ::testing::WithParamInterface<std::tuple<int, int>> {};

// captured at jiggled positions, stretched and compressed, run 50 steps (4 bonds broke), written
// to a data file, read back by a fresh LAMMPS with the recipe: bond by bond the same rest
// lengths, zones, forces and energies, at once and 50 steps on, as the run that went on
TEST_P(BondCementDataFile, KeepsCapturedRestLengthsBondByBond)
{
  const int newton_write = std::get<0>(GetParam()), newton_read = std::get<1>(GetParam());
  const std::string tag = std::to_string(newton_write) + std::to_string(newton_read);
  const std::string data = CEMENT_BINARY_DIR "/tests/cement_history_" + tag + ".data";
  const std::string dump = CEMENT_BINARY_DIR "/tests/cement_history_" + tag + ".dump";
  commands(history_scene(newton_write));
  command("run 50 post no");
  const BondTable at_write = bond_table(lmp, dump);
  const double broken = equal("c_ct");
  command("write_data " + data);
  command("run 50 post no");
  const BondTable went_on = bond_table(lmp, dump);
  const auto f_went_on = gather(lmp, "f");
  const double pe_went_on = equal("pe"), nb_went_on = equal("c_nb"), ct_went_on = equal("c_ct");

  // the table covers every zone; rest lengths differ from bond to bond
  int zones[5] = {0, 0, 0, 0, 0};
  double r0min = 1e30, r0max = 0.0;
  for (const auto &[key, row] : at_write) {
    zones[static_cast<int>(row[3])]++;
    r0min = std::min(r0min, row[2]);
    r0max = std::max(r0max, row[2]);
  }
  EXPECT_GT(zones[1], 0);
  EXPECT_GT(zones[2], 0);
  EXPECT_GT(zones[3], 0);
  EXPECT_GT(r0max - r0min, 0.05);
  EXPECT_GT(broken, 0.0);
  EXPECT_GT(ct_went_on, broken);    // more broke after the data file was written
  EXPECT_EQ(at_write.size(), 108u - broken);

  const int ncol = cement_bonds_columns(data);
  ASSERT_GT(ncol, 0) << "write_data wrote no Cement Bonds section";
  EXPECT_EQ(ncol % 3, 0);
  restart_instance();
  commands(read_back(newton_read, data));
  expect_same_bonds(at_write, bond_table(lmp, dump), 1e-12, "read back");
  command("run 50 post no");
  expect_same_bonds(went_on, bond_table(lmp, dump), 1e-12, "50 steps on");
  const auto f = gather(lmp, "f");
  ASSERT_EQ(f.size(), f_went_on.size());
  for (size_t i = 0; i < f.size(); ++i) EXPECT_NEAR(f[i], f_went_on[i], 1e-12);
  EXPECT_NEAR(equal("pe"), pe_went_on, 1e-12 * std::fabs(pe_went_on));
  // broken bonds are not in data files: both the count and the type-0 bonds start from 0
  EXPECT_EQ(equal("c_nb"), nb_went_on - broken);
  EXPECT_EQ(equal("c_ct"), ct_went_on - broken);
  std::remove(data.c_str());
  std::remove(dump.c_str());
}

INSTANTIATE_TEST_SUITE_P(NewtonBondWrittenAndRead, BondCementDataFile,
                         ::testing::Combine(::testing::Values(0, 1), ::testing::Values(0, 1)));

// the same under bond_style hybrid, the cement beside (undamped) viscoelastic links on the
// diagonals, compared by the forces on the atoms
TEST_F(BondCement, DataFileKeepsCapturedRestLengthsUnderHybrid)
{
  const std::string data = CEMENT_BINARY_DIR "/tests/cement_history_hybrid.data";
  const std::string coeffs = "bond_coeff 1 cement zones 800 500 300 set 0.2 0.05 widths relative\n"
                             "bond_coeff 2 viscoelastic 20 1.414 0\n";
  std::string scene = history_scene(0);
  scene.replace(scene.find("extra/bond/per/atom 6 extra/special/per/atom 12"), 47,
                "extra/bond/per/atom 18 extra/special/per/atom 40");
  const auto style = scene.find("bond_style cement");
  scene.replace(style, scene.find("special_bonds") - style,
                "bond_style hybrid viscoelastic cement\n" + coeffs);
  scene.replace(scene.find("pair_style zero 1.1"), 19, "pair_style zero 1.5");    // for the diagonals
  scene.replace(scene.find("create_bonds many"), 0, "create_bonds many all all 2 1.40 1.42\n");
  commands(scene);
  command("run 50 post no");
  const double broken = equal("c_ct");
  command("write_data " + data);
  command("run 50 post no");
  const auto f_went_on = gather(lmp, "f");
  const double pe_went_on = equal("pe"), ct_went_on = equal("c_ct");
  EXPECT_GT(broken, 0.0);
  EXPECT_GT(ct_went_on, broken);
  EXPECT_GT(equal("bonds"), 200.0);    // the diagonals too

  const int ncol = cement_bonds_columns(data);
  ASSERT_GT(ncol, 0);
  restart_instance();
  std::string back = read_back(0, data);
  back.replace(back.find("bond_style cement mode irreversible"), 35,
               "bond_style hybrid viscoelastic cement");
  back.replace(back.find("pair_style zero 1.1"), 19, "pair_style zero 1.5");
  back.replace(back.find("compute nb"), 0, coeffs);    // hybrid writes no coefficients
  commands(back);
  command("run 50 post no");
  const auto f = gather(lmp, "f");
  ASSERT_EQ(f.size(), f_went_on.size());
  double fmax = 0.0;
  for (size_t i = 0; i < f.size(); ++i) {
    EXPECT_NEAR(f[i], f_went_on[i], 1e-12);
    fmax = std::max(fmax, std::fabs(f[i]));
  }
  EXPECT_GT(fmax, 10.0);
  EXPECT_NEAR(equal("pe"), pe_went_on, 1e-12 * std::fabs(pe_went_on));
  EXPECT_EQ(equal("c_ct"), ct_went_on - broken);
  std::remove(data.c_str());
}

// The zones 1 <-> 2 live in the style's per-list cache and reach the per-atom history before a
// file is written: under bond_style hybrid too, where the style's list is a sub-list. The same
// block plain and under hybrid (its viscoelastic type unused: the same bonds, the same motion)
// writes the same "Cement Bonds" sections, states 1 and 2 among them.
TEST_F(BondCement, DataFileStatesAreTheSameUnderHybrid)
{
  std::string sections[2];
  for (int hybrid = 0; hybrid < 2; ++hybrid) {
    restart_instance();
    std::string scene = history_scene(0);
    if (hybrid) {
      const auto style = scene.find("bond_style cement");
      scene.replace(style, scene.find("special_bonds") - style,
                    "bond_style hybrid viscoelastic cement\n"
                    "bond_coeff 1 cement zones 800 500 300 set 0.2 0.05 widths relative\n"
                    "bond_coeff 2 viscoelastic 20 1.414 0\n");
    }
    commands(scene);
    const std::string data =
        CEMENT_BINARY_DIR "/tests/cement_states_hybrid" + std::to_string(hybrid) + ".data";
    commands("run 30 post no\nwrite_data " + data);
    std::ifstream in(data);
    std::string line;
    bool inside = false;
    while (std::getline(in, line)) {
      if (line.rfind("Cement Bonds", 0) == 0) inside = true;
      else if (inside && !line.empty() && !std::isdigit(static_cast<unsigned char>(line[0])))
        inside = false;
      if (inside && !line.empty() && std::isdigit(static_cast<unsigned char>(line[0])))
        sections[hybrid] += line + "\n";
    }
    std::remove(data.c_str());
  }
  ASSERT_FALSE(sections[0].empty());
  EXPECT_EQ(sections[0], sections[1]);
  // both zones are there: each row is an ID, then partner, r0, state per bond
  int nzone[3] = {0, 0, 0};
  std::istringstream rows(sections[0]);
  for (std::string row; std::getline(rows, row);) {
    std::istringstream values(row);
    double id, partner, r0, state;
    values >> id;
    while (values >> partner >> r0 >> state)
      if (partner > 0 && state >= 1 && state <= 2) nzone[static_cast<int>(state)]++;
  }
  EXPECT_GT(nzone[1], 0);
  EXPECT_GT(nzone[2], 0);
}

TEST_F(BondCement, DataFileWithoutRecipeIsAClearErrorOrSetsAgain)
{
  const std::string data = CEMENT_BINARY_DIR "/tests/cement_norecipe.data";
  const std::string dump = CEMENT_BINARY_DIR "/tests/cement_norecipe.dump";
  commands(history_scene(1));
  command("run 20 post no");
  command("write_data " + data);
  const std::string nofix = data + ".nofix";
  command("write_data " + nofix + " nofix");
  // before any run nothing is captured: no section, the data file reads as any other
  restart_instance();
  const std::string scene = history_scene(1);
  commands(scene.substr(0, scene.find("displace_atoms")));    // the network, never computed
  const std::string fresh = data + ".fresh";
  command("write_data " + fresh);
  EXPECT_EQ(cement_bonds_columns(fresh), 0);
  EXPECT_EQ(cement_bonds_columns(nofix), 0);

  // read_data without 'fix ... NULL "Cement Bonds"': LAMMPS stops at the section, whose
  // comment in the file says how to read it
  const std::string head = DATA_HEAD;
  restart_instance();
  EXPECT_THAT(error_of(head + "read_data " + data),
              HasSubstr("Unknown identifier in data file: Cement Bonds"));
  {
    std::ifstream in(data);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_THAT(text, HasSubstr("read with fix ID all property/atom d2_cement_bonds " +
                                std::to_string(cement_bonds_columns(data)) + " writedata no"));
  }
  // written with nofix: the bonds set again at their length when next computed (at rest)
  restart_instance();
  commands(head + "read_data " + nofix);
  const BondTable table = bond_table(lmp, dump);
  EXPECT_GT(table.size(), 90u);
  for (const auto &[key, row] : table) {
    EXPECT_LE(row[3], 2.0) << key.first << "-" << key.second;    // at r0: zone 1 or 2
    EXPECT_NEAR(row[1], 0.0, 1e-12) << key.first << "-" << key.second;
  }
  for (const auto &f : {data, nofix, fresh, dump}) std::remove(f.c_str());
}

TEST_F(BondCement, DataFileBadRecipeClearErrors)
{
  const std::string data = CEMENT_BINARY_DIR "/tests/cement_badrecipe.data";
  commands(history_scene(1));
  command("run 20 post no");
  command("write_data " + data);
  const std::string nofix = data + ".nofix";
  command("write_data " + nofix + " nofix");
  const int ncol = cement_bonds_columns(data);
  ASSERT_GT(ncol, 3);
  const CementRecipe full = cement_bonds_recipe(data);
  ASSERT_GE(full.sections, 1);
  const std::string head = DATA_HEAD;
  // the recipe with the first section's fix and keyword as given, the others as written
  const std::string first_fix = full.fixes.substr(0, full.fixes.find('\n') + 1);
  const std::string other_fixes = full.fixes.substr(first_fix.size());
  const std::string first_kw = " fix cement_bonds NULL \"Cement Bonds\"";
  const std::string other_kws = full.keywords.substr(full.keywords.find(first_kw) + first_kw.size());
  const auto read_with = [&](const std::string &fix, const std::string &file,
                             const std::string &section) {
    restart_instance();
    return error_of(head + fix + "\n" + other_fixes + "read_data " + file +
                    " fix cement_bonds NULL " + section + other_kws + "\nrun 0 post no");
  };
  const auto recipe = [](int n) {
    return "fix cement_bonds all property/atom d2_cement_bonds " + std::to_string(n) +
        " writedata no";
  };
  EXPECT_EQ(read_with(recipe(ncol), data, "\"Cement Bonds\""), "");    // the recipe works
  // an array too small or too large for the section
  for (int n : {ncol - 3, ncol + 3})
    EXPECT_THAT(read_with(recipe(n), data, "\"Cement Bonds\""),
                HasSubstr("Incorrect format in Cement Bonds section of data file"))
        << n;
  // the wrong section for the array
  EXPECT_THAT(read_with(recipe(ncol), data, "Velocities"),
              HasSubstr("Custom data section name Velocities for fix cement_bonds collides"));
  // a section from another data file: bad entries, or bonds that are not here;
  // a copy of the data file with `from` replaced by `to` in the Cement Bonds row of atom `id`
  const auto edited = [&](const std::string &id, const std::string &from, const std::string &to) {
    std::ifstream in(data);
    const std::string out = data + ".edited";
    std::ofstream o(out);
    std::string line;
    int section = 0;
    while (std::getline(in, line)) {
      if (line.rfind("Cement Bonds", 0) == 0) section++;
      if (section == 1 && line.rfind(id + " ", 0) == 0 && line.find(from) != std::string::npos)
        line.replace(line.find(from), from.size(), to);
      o << line << "\n";
    }
    return out;
  };
  const std::string fix = recipe(ncol);
  // the first row with a bond, "ID partner r0 state ...": a state 7, r0 < 0, the atom itself as
  // partner
  {
    std::ifstream in(data);
    std::string line, id, partner = "0", r0, state;
    while (std::getline(in, line) && line.rfind("Cement Bonds", 0) != 0) {}
    std::getline(in, line);
    while (partner == "0" && std::getline(in, line)) {
      std::istringstream row(line);
      row >> id >> partner >> r0 >> state;
    }
    ASSERT_NE(partner, "0");
    const std::string entry = " " + partner + " " + r0 + " " + state;
    EXPECT_THAT(read_with(fix, edited(id, entry, " " + partner + " " + r0 + " 7"),
                          "\"Cement Bonds\""),
                HasSubstr("bad entry in section Cement Bonds (cement_bonds) of atom " + id));
    EXPECT_THAT(read_with(fix, edited(id, entry, " " + partner + " -1 " + state),
                          "\"Cement Bonds\""),
                HasSubstr("r0 -1"));
    EXPECT_THAT(read_with(fix, edited(id, entry, " " + id + " " + r0 + " " + state),
                          "\"Cement Bonds\""),
                HasSubstr("names the bond " + id + "-" + id + ", which is not a cement bond here"));
  }
  {
    // a bond named twice: a row whose second bond is replaced by a copy of its first
    std::ifstream in(data);
    std::string line, id, p1 = "0", r1, s1, p2, r2, s2;
    while (std::getline(in, line) && line.rfind("Cement Bonds", 0) != 0) {}
    std::getline(in, line);
    while (std::getline(in, line) && !line.empty()) {
      std::istringstream row(line);
      row >> id >> p1 >> r1 >> s1 >> p2 >> r2 >> s2;
      if (p1 != "0" && p2 != "0") break;
    }
    ASSERT_NE(p2, "0") << "no row with two bonds";
    const std::string second = " " + p2 + " " + r2 + " " + s2;
    EXPECT_THAT(read_with(fix, edited(id, second, " " + p1 + " " + r1 + " " + s1),
                          "\"Cement Bonds\""),
                HasSubstr("names the bond " + id + "-" + p1 + " twice"));
  }
  std::remove((data + ".edited").c_str());
  // a property cement_bonds of the wrong kind, however it came: integers, not 3 per bond
  for (const auto &[prop, says] :
       {std::make_pair("i2_cement_bonds 3", "found an integer array"),
        std::make_pair("d2_cement_bonds 4", "found an array of 4 values"),
        std::make_pair("d_cement_bonds", "found a vector")}) {
    restart_instance();
    EXPECT_THAT(error_of(head + "fix cement_bonds all property/atom " + prop + "\nread_data " +
                         nofix + "\nrun 0 post no"),
                HasSubstr(says))
        << prop;
  }
  std::remove(nofix.c_str());
  std::remove(data.c_str());
}

// the break counts go on across write_restart / read_restart: equal to the number of type-0
// bonds and to the uninterrupted run at the same later step; in stateless mode the separations
// and re-assemblies too
TEST_F(BondCement, RestartKeepsBreakCounts)
{
  const std::string file = CEMENT_BINARY_DIR "/tests/cement_counts.restart";
  const char *names[6] = {"from zone 1", "from zone 2", "from zone 3", "from zone 4",
                          "separations", "re-assemblies"};
  const auto counts = [&] {
    std::vector<double> c;
    for (int k = 1; k <= 6; ++k) c.push_back(equal("c_nb[" + std::to_string(k) + "]"));
    c.push_back(equal("c_ct"));
    return c;
  };
  for (const auto &[mode, newton] : {std::make_pair("irreversible", 1),
                                     std::make_pair("irreversible", 0),
                                     std::make_pair("stateless", 1)}) {
    const bool stateless = std::string(mode) == "stateless";
    restart_instance();
    commands(history_scene(newton, mode));
    command("run 50 post no");
    const auto at_restart = counts();
    command("write_restart " + file);
    command("run 150 post no");
    const auto went_on = counts();
    if (stateless) {
      EXPECT_GT(at_restart[4], 0.0);
      EXPECT_GT(went_on[4], at_restart[4]);
      EXPECT_EQ(went_on[6], 0.0);
    } else {
      EXPECT_GT(at_restart[2], 0.0);
      EXPECT_GT(went_on[2], at_restart[2]);
      EXPECT_EQ(went_on[0] + went_on[1] + went_on[2] + went_on[3], went_on[6]);
    }

    restart_instance();
    commands("read_restart " + file + "\ncompute nb all cement/breaks\n"
             "compute ct all count/type bond\nthermo_style custom step pe c_nb c_ct\n" +
             (stateless ? "thermo_modify lost/bond ignore\n" : "") +
             "fix 1 all nve\nrun 0 post no");
    const auto read = counts();
    for (int k = 0; k < 7; ++k)
      EXPECT_EQ(read[k], at_restart[k]) << mode << " newton " << newton << " at the restart: "
                                        << (k < 6 ? names[k] : "type-0 bonds");
    command("run 150 post no");
    const auto later = counts();
    for (int k = 0; k < 7; ++k)
      EXPECT_EQ(later[k], went_on[k]) << mode << " newton " << newton << " 150 steps on: "
                                      << (k < 6 ? names[k] : "type-0 bonds");
    EXPECT_EQ(equal("c_nb"), stateless ? 0.0 : equal("c_ct"));
  }
  std::remove(file.c_str());
}

TEST_F(BondCement, UndampedVibratingPairNoSecularDrift)
{
  // k1 != k2: the pair crosses the kink at r0 every half period
  commands(pair_of_masses(0.97, "cement", "zones 800 500 500 1.0 0.2 0.02"));
  commands("fix 1 all nve\nvariable etot equal etotal\n"
           "fix avg all ave/time 1 10000 10000 v_etot\nthermo 10000\nrun 10000 post no");
  const double first = equal("f_avg");
  command("run 80000 post no");
  command("run 10000 post no");
  const double last = equal("f_avg");
  // velocity-Verlet across the kink: the mean energy wanders by ~1e-5 of the vibration
  // energy over 1e5 steps at omega dt = 0.04 (measured 6e-6), without a trend
  const double scale = 0.5 * 800 * 0.03 * 0.03;    // the vibration energy
  EXPECT_NEAR(last, first, 3e-5 * scale);
  EXPECT_EQ(equal("c_nb"), 0.0);
  // it did vibrate, through both zones
  EXPECT_NEAR(first, -cement_break_energy({1.0, 0.2, 0.02, 800, 500, 500}) + scale, 1e-3 * scale);
}

TEST_F(BondCement, DampingDissipatesWhileBonded)
{
  commands(pair_of_masses(0.97, "cement", "zones 800 500 500 1.0 0.2 0.02 gamma 2.0"));
  commands("comm_modify vel yes\nfix 1 all nve\nrun 2000 post no");
  const CementZones p{1.0, 0.2, 0.02, 800, 500, 500};
  // decays towards rest: the energy approaches -(break energy)
  EXPECT_NEAR(equal("etotal"), -cement_break_energy(p), 1e-3);
  EXPECT_NEAR(r(), 1.0, 1e-3);
}

// ---------------------------------------------------------------------------------------------
// against the built-ins

TEST_F(BondCement, EqualsHarmonicWithHalfKNearR0)
{
  // k1 = k2 = k, |r - r0| < z2/2: F = -k (r - r0), as harmonic with K = k/2
  std::vector<double> f[2];
  double pe[2], p[2];
  for (int pass = 0; pass < 2; ++pass) {
    restart_instance();
    commands(block(4, 3, 3, "p p p",
                   pass == 0 ? "bond_style cement\nbond_coeff * zones 500 500 80 1.0 0.5 0.05\n"
                             : "bond_style harmonic\nbond_coeff * 250 1.0\n"));
    commands("displace_atoms all random 0.05 0.05 0.05 9921 units box\n"
             "compute p all pressure NULL virial\nthermo_style custom step pe c_p\nrun 0 post no");
    f[pass] = gather(lmp, "f");
    pe[pass] = equal("pe");
    p[pass] = equal("c_p");
  }
  double fmax = 0.0;
  for (size_t i = 0; i < f[0].size(); ++i) {
    EXPECT_NEAR(f[0][i], f[1][i], 1e-11 * K);
    fmax = std::max(fmax, std::fabs(f[1][i]));
  }
  EXPECT_GT(fmax, 5.0);
  EXPECT_NEAR(p[0], p[1], 1e-10 * std::fabs(p[1]));
  // energies differ by the constant -(break energy) per bond
  const double eb = cement_break_energy({1.0, 0.5, 0.05, 500, 500, 80});
  EXPECT_NEAR(pe[0] - pe[1], -108 * eb, 1e-9);
}

TEST_F(BondCement, NodeLawEqualsBondStyleTable)
{
  // the node law: a stop, a cohesive ramp, a steep rise to a repulsive tent, free at d = 0.2
  const double dn[5] = {-0.5, 0.0, 0.1, 0.15, 0.2};
  const double fn[5] = {300.0, 0.0, -40.0, 6.0, 0.0};
  CementNodes q;
  q.n = 5;
  for (int i = 0; i < 5; ++i) q.d[i] = dn[i], q.f[i] = fn[i];
  ASSERT_EQ(cement_nodes_finalize(q), nullptr);
  const double rlo = 0.6, rhi = 1.19;
  const int npts = 2000;
  const std::string table = CEMENT_BINARY_DIR "/tests/cement_nodes.table";
  {
    std::ofstream out(table);
    out << "# node law of NodeLawEqualsBondStyleTable\n\nCEMENT\nN " << npts << "\n\n";
    out.precision(17);
    for (int i = 0; i < npts; ++i) {
      const double rr = rlo + (rhi - rlo) * i / (npts - 1);
      double e;
      int seg;
      const double ff = cement_nodes_force(q, rr - 1.0, e, seg);
      out << i + 1 << " " << rr << " " << e << " " << ff << "\n";
    }
  }
  std::string coeffs = "bond_coeff * nodes 5";
  for (int i = 0; i < 5; ++i) coeffs += " " + num(dn[i]) + " " + num(fn[i]);
  coeffs += " r0 1.0";
  std::vector<double> f[2];
  double pe[2];
  for (int pass = 0; pass < 2; ++pass) {
    restart_instance();
    commands(block(4, 3, 3, "p p p",
                   pass == 0 ? "bond_style cement\n" + coeffs + "\n"
                             : "bond_style table linear 20000\nbond_coeff * " + table + " CEMENT\n"));
    commands("displace_atoms all random 0.06 0.06 0.06 733 units box\nrun 0 post no");
    f[pass] = gather(lmp, "f");
    pe[pass] = equal("pe");
  }
  // the table resamples the curve (splines of 2000 points onto 20000): equal to its resolution
  double fmax = 0.0, dmax = 0.0;
  for (size_t i = 0; i < f[0].size(); ++i) {
    fmax = std::max(fmax, std::fabs(f[0][i]));
    dmax = std::max(dmax, std::fabs(f[0][i] - f[1][i]));
  }
  EXPECT_GT(fmax, 5.0);
  EXPECT_LT(dmax, 1e-6 * fmax);    // measured 4e-8
  EXPECT_NEAR(pe[0], pe[1], 1e-6 * std::fabs(pe[0]));
  std::remove(table.c_str());
}

namespace {
// two masses pulled apart at 0.4 m/s with `style`; returns the separation at the step the
// bond broke (bond count dropped / type-0 count rose), -1 if it never did
double break_separation(LAMMPS_NS::LAMMPS *lmp, const std::string &setup, const std::string &broken)
{
  commands(lmp, setup);
  commands(lmp, "group a1 id 1\ngroup a2 id 2\nfix m1 a1 move linear -0.2 0 0\n"
                "fix m2 a2 move linear 0.2 0 0\nvariable r equal x[2]-x[1]\ntimestep 1e-3\n"
                "thermo_style custom step v_r\nrun 0 post no");
  for (int s = 1; s <= 1500; ++s) {
    command(lmp, "run 1 pre no post no");
    if (equal(lmp, broken) > 0.5) return equal(lmp, "v_r");
  }
  return -1.0;
}
const std::string TWO = "units si\natom_modify map array\nboundary f f f\n"
                        "region box block -3 3 -3 3 -3 3\n";
}    // namespace

TEST_F(BondCement, QuarticAndBpmSpringBreakAtTheirOwnStrains)
{
  // the same pull, three styles (inputs/cement_tension.in shows them side by side)
  const double dr = 0.4e-3;
  const double rc_cement = break_separation(
      lmp,
      TWO + "atom_style bond\ncreate_box 1 box bond/types 1 extra/bond/per/atom 1\nmass 1 1\n"
            "create_atoms 1 single -0.5 0 0\ncreate_atoms 1 single 0.5 0 0\nbond_style cement\n"
            "bond_coeff 1 zones 500 500 500 set 0.2 0.02 widths relative\n"
            "create_bonds single/bond 1 1 2\ncompute ct all count/type bond\n",
      "c_ct");
  EXPECT_NEAR(rc_cement, 1.22, dr * 1.01);
  restart_instance();
  const double rc_quartic = break_separation(
      lmp,
      TWO + "atom_style bond\ncreate_box 1 box bond/types 1 extra/bond/per/atom 1\nmass 1 1\n"
            "create_atoms 1 single -0.5 0 0\ncreate_atoms 1 single 0.5 0 0\n"
            "pair_style lj/cut 1.1224620483\npair_coeff * * 1.0 1.0\n"
            "special_bonds lj/coul 1 1 1\nbond_style quartic\nbond_coeff 1 1200 -0.55 0.25 1.3 34.6878\n"
            "create_bonds single/bond 1 1 2 special no\ncompute ct all count/type bond\n",
      "c_ct");
  EXPECT_NEAR(rc_quartic, 1.3, dr * 1.01);
  restart_instance();
  const double rc_bpm = break_separation(
      lmp,
      TWO + "atom_style bond\nnewton on off\ncomm_modify vel yes\n"
            "create_box 1 box bond/types 1 extra/bond/per/atom 1 extra/special/per/atom 1\n"
            "mass 1 1\ncreate_atoms 1 single -0.5 0 0\ncreate_atoms 1 single 0.5 0 0\n"
            "special_bonds lj 0 1 1 coul 1 1 1\nbond_style bpm/spring\nbond_coeff 1 500 0.15 0\n"
            "create_bonds single/bond 1 1 2\ncompute nb all nbond/atom\n"
            "compute nbs all reduce sum c_nb\nvariable gone equal 2-c_nbs\n",
      "v_gone");
  EXPECT_NEAR(rc_bpm, 1.15, dr * 1.01);
}

TEST_F(BondCement, PhysicalConstructionP1P2P3)
{
  // inputs/cement_construction.in: settle three cube atoms, set the cement, lift the top off
  std::ifstream in(source_path("inputs/cement_construction.in"));
  std::stringstream script;
  script << in.rdbuf();
  command("variable dir index " + source_path("inputs"));
  commands(script.str());
  const double eb = cement_break_energy({0.0, 0.05, 0.005, 5000, 5000, 5000});
  EXPECT_EQ(equal("v_p2_nbonds"), 8.0);                    // 4 contacts per interface
  EXPECT_LT(equal("v_p1_df"), 1e-12);                      // P1: no force when it sets
  EXPECT_NEAR(equal("v_p2_energy"), -8 * eb, 1e-12);       // P2: every bond at rest, r = r0
  EXPECT_LT(equal("v_p1_dx"), 1e-5);                       // P1: the column holds still
  EXPECT_EQ(equal("v_p3_broken"), 4.0);                    // the top interface broke
  EXPECT_EQ(equal("v_p3_type0"), 4.0);                     // P3: and stays broken
  EXPECT_EQ(equal("v_p3_left"), 4.0);
  EXPECT_NEAR(equal("v_p3_etop"), -4 * eb, 1e-3 * eb);     // only the lower interface holds
}

// ---------------------------------------------------------------------------------------------
// files, records, ghosts, errors

TEST_F(BondCement, PaperCementsFromPotentialFile)
{
  commands(pair_of_masses(1.0, "cement", "zones 1 1 1 1 1 1"));
  for (const auto &c : {std::make_tuple("fig11", 500.0, 0.2), std::make_tuple("fig12", 500.0, 0.1),
                        std::make_tuple("fig13", 100.0, 0.1)}) {
    command(std::string("bond_coeff 1 file luciani_godard_1997.cement ") + std::get<0>(c) +
            " r0 0.8");
    command("run 0 post no");
    const auto p = cement_zones_relative(0.8, std::get<2>(c), 0.02, std::get<1>(c),
                                         std::get<1>(c), std::get<1>(c));
    EXPECT_NEAR(fx2(), law(p, 1.0), 1e-12 * K) << std::get<0>(c);
    EXPECT_NEAR(equal("pe"), [&] {
      double e;
      int z;
      cement_force(p, 1.0, e, z);
      return e;
    }(), 1e-12) << std::get<0>(c);
  }
  // the fig12 nodes entry is the same law as fig12, for any r0
  for (double r0 : {0.8, 0.95}) {
    command("bond_coeff 1 file luciani_godard_1997.cement fig12 r0 " + num(r0));
    command("run 0 post no");
    const double fz = fx2(), ez = equal("pe");
    command("bond_coeff 1 file luciani_godard_1997.cement fig12_nodes r0 " + num(r0));
    command("run 0 post no");
    EXPECT_NEAR(fx2(), fz, 1e-12 * K);
    EXPECT_NEAR(equal("pe"), ez, 1e-12);
  }
}

TEST_F(BondCement, BreakRecordsThroughDumpLocal)
{
  const std::string file = CEMENT_BINARY_DIR "/tests/cement_breaks.dump";
  commands(block(4, 3, 3, "p p p", BLOCK_COEFFS));
  commands("bond_style cement store/local brk 1\n"
           "bond_coeff 1 zones 800 500 300 set 0.2 0.05 widths relative\n"
           "bond_coeff 2 zones 500 500 500 1.0 0.2 0.02\n"
           "dump d all local 1 " + file + " f_brk[1] f_brk[2] f_brk[3] f_brk[4] f_brk[5] "
           "f_brk[6] f_brk[7] f_brk[8]\ndump_modify d first yes\n");
  commands(JIGGLE);
  commands("timestep 1e-3\nfix 1 all nve\nrun 5 post no\nundump d");
  const double nb = equal("c_nb");
  EXPECT_GT(nb, 0.0);
  EXPECT_EQ(nb, equal("c_ct"));
  int rows = 0;
  for (const auto &rec : read_dump_local(file)) {
    ASSERT_EQ(rec.size(), 8u);
    const double step = rec[0], time = rec[1], id1 = rec[2], id2 = rec[3], zone = rec[7];
    EXPECT_LT(id1, id2);
    EXPECT_GE(id1, 1);
    EXPECT_LE(id2, 36);
    EXPECT_NEAR(time, step * 1e-3, 1e-12);
    EXPECT_GE(zone, 1);
    EXPECT_LE(zone, 4);
    ++rows;
  }
  EXPECT_EQ(rows, nb);    // one record per break
  std::remove(file.c_str());
}

// The zone a bond breaks from is its zone at the evaluation before: a visit to zone 3 that ends
// back in zone 2 must be forgotten, a stay in zone 3 remembered, within one run (no re-neighbouring:
// the fast path's watched list) and across runs (the history), for the 4-zone law and for a node
// law with a fixed rest length (both evaluated without reading the state in zones 1 and 2).
TEST_F(BondCement, BreakRecordsTheZoneOfTheStepBefore)
{
  const std::string file = CEMENT_BINARY_DIR "/tests/cement_from_zone.dump";
  const std::string laws[2] = {"zones 500 500 500 1.0 0.2 0.02 widths relative",
                               "nodes 6 -1.0 500 0 0 0.1 -50 0.2 0 0.21 5 0.22 0 r0 1.0"};
  // r - r0 at steps 1, 2, 3 (r1 - r0 = 0.2, r2 - r0 = 0.22): zone 3 then 2 then 4, or 2, 3, 4
  const char *paths[2] = {"(step==1)*0.21+(step==2)*0.1+(step>=3)*0.3",
                          "(step==1)*0.1+(step==2)*0.21+(step>=3)*0.3"};
  const int expected[2] = {ZONE_COHESION, ZONE_ANTIREASSEMBLY};
  for (const auto &coeff : laws) {
    for (int within_run = 0; within_run < 2; ++within_run) {
      for (int k = 0; k < 2; ++k) {
        restart_instance();
        commands(pair_of_masses(1.0, "cement store/local brk 1", coeff));
        commands("neigh_modify every 1000 delay 1000 check no\ngroup a2 id 2\n"
                 "dump d all local 1 " + file + " f_brk[1] f_brk[2] f_brk[3] f_brk[4] f_brk[5] "
                 "f_brk[6] f_brk[7] f_brk[8]\ndump_modify d first yes\n"
                 "variable dx equal \"" + std::string(paths[k]) + "\"\n"
                 "fix m a2 move variable v_dx NULL NULL NULL NULL NULL\n");
        if (within_run) {
          command("run 3 post no");
        } else {
          for (int s = 0; s < 3; ++s) command("run 1 post no");
        }
        command("undump d");
        const std::string what = coeff + (within_run ? " (one run)" : " (runs of 1 step)") +
            " path " + paths[k];
        EXPECT_EQ(equal("c_nb"), 1.0) << what;
        EXPECT_EQ(equal("c_nb[" + std::to_string(expected[k]) + "]"), 1.0) << what;
        const auto rec = read_dump_local(file);
        ASSERT_EQ(rec.size(), 1u) << what;
        EXPECT_EQ(rec[0][0], 3.0) << what;    // the step of the break
        EXPECT_EQ(rec[0][7], expected[k]) << what;
        std::remove(file.c_str());
      }
    }
  }
}

TEST_F(BondCement, GhostCutoffTooShortSaysWhichCommModifyCutoff)
{
  // periodic: bonds cross the boundary, r2 = 1.5 must fit in the ghost cutoff
  commands("units si\natom_style bond\natom_modify map array\nboundary p p p\nlattice sc 1.0\n"
           "region box block 0 4 0 4 0 4\ncreate_box 1 box bond/types 1 extra/bond/per/atom 6 "
           "extra/special/per/atom 12\ncreate_atoms 1 box\nmass 1 1\n"
           "pair_style zero 1.05\npair_coeff * *\nneighbor 0.1 bin\ncomm_modify cutoff 1.2\n"
           "bond_style cement\nbond_coeff 1 zones 500 500 500 1.0 0.4 0.1\n"
           "special_bonds lj/coul 0 1 1\n");
  const auto err = error_of("create_bonds many all all 1 0.99 1.01");
  EXPECT_THAT(err, HasSubstr("breaks at r2 = 1.5"));
  EXPECT_THAT(err, HasSubstr("comm_modify cutoff 1.6"));
  restart_instance();
  commands("units si\natom_style bond\natom_modify map array\nboundary p p p\nlattice sc 1.0\n"
           "region box block 0 4 0 4 0 4\ncreate_box 1 box bond/types 1 extra/bond/per/atom 6 "
           "extra/special/per/atom 12\ncreate_atoms 1 box\nmass 1 1\n"
           "pair_style zero 1.05\npair_coeff * *\nneighbor 0.1 bin\ncomm_modify cutoff 1.6\n"
           "bond_style cement\nbond_coeff 1 zones 500 500 500 1.0 0.4 0.1\n"
           "special_bonds lj/coul 0 1 1\ncreate_bonds many all all 1 0.99 1.01\n");
  EXPECT_EQ(error_of("run 0 post no"), "");
  EXPECT_EQ(equal("bonds"), 192.0);
}

TEST_F(BondCement, BadInputClearErrors)
{
  commands(pair_of_masses(1.0, "cement", "zones 500 500 500 1.0 0.2 0.02"));
  const auto E = [&](const std::string &c) { return error_of(c); };
  EXPECT_THAT(E("bond_coeff 1"), HasSubstr("expected 'bond_coeff T zones"));
  EXPECT_THAT(E("bond_coeff 1 zones 500 500 500 1.0 0.2"), HasSubstr("got 7 args"));
  EXPECT_THAT(E("bond_coeff 1 zones -1 500 500 1.0 0.2 0.02"), HasSubstr("k1 = -1 is out of range"));
  EXPECT_THAT(E("bond_coeff 1 zones 500 -2 500 1.0 0.2 0.02"), HasSubstr("k2 = -2 is out of range"));
  EXPECT_THAT(E("bond_coeff 1 zones 500 500 -3 1.0 0.2 0.02"), HasSubstr("k3 = -3 is out of range"));
  EXPECT_THAT(E("bond_coeff 1 zones 500 500 500 -1 0.2 0.02"), HasSubstr("r0 = -1 is out of range"));
  EXPECT_THAT(E("bond_coeff 1 zones 500 500 500 1.0 0 0.02"), HasSubstr("z2 = 0 is out of range"));
  EXPECT_THAT(E("bond_coeff 1 zones 500 500 500 1.0 0.2 -0.1"), HasSubstr("z3 = -0.1 is out of range"));
  EXPECT_THAT(E("bond_coeff 1 zones 500 500 500 1.0 0.2 0.02 gamma -1"),
              HasSubstr("gamma = -1 is out of range"));
  EXPECT_THAT(E("bond_coeff 1 zones 500 500 500 1.0 0.2 0.02 widths fraction"),
              HasSubstr("widths fraction is unknown"));
  EXPECT_THAT(E("bond_coeff 1 zones 500 500 500 1.0 0.2 0.02 r0 1"),
              HasSubstr("keyword r0 is unknown or not allowed here"));
  EXPECT_THAT(E("bond_coeff 1 zones 500 500 500 1.0 0.2 0.02 gamma"),
              HasSubstr("keyword gamma needs a value"));
  EXPECT_THAT(E("bond_coeff 1 zones x 500 500 1.0 0.2 0.02"), HasSubstr("Expected floating point"));
  EXPECT_THAT(E("bond_coeff 2 zones 500 500 500 1.0 0.2 0.02"), HasSubstr("Numeric index 2 is out of bounds"));
  EXPECT_THAT(E("bond_coeff 1 spline 1 2"), HasSubstr("law spline is unknown"));
  EXPECT_THAT(E("bond_coeff 1 nodes 1 0 0"), HasSubstr("N = 1 nodes is out of range (must be 2 to 32)"));
  EXPECT_THAT(E("bond_coeff 1 nodes 3 0 0 0.2 -1"), HasSubstr("3 nodes need 6 values, got 4"));
  EXPECT_THAT(E("bond_coeff 1 nodes 3 -0.1 5 0.2 -1 0.1 0"),
              HasSubstr("bad node law: node distances must not decrease"));
  EXPECT_THAT(E("bond_coeff 1 nodes 2 -0.2 5 -0.1 0"), HasSubstr("must lie beyond the rest length"));
  EXPECT_THAT(E("bond_coeff 1 nodes 2 -0.2 5 0.1 0 r0 -2"), HasSubstr("r0 = -2 is out of range"));
  EXPECT_THAT(E("bond_coeff 1 file luciani_godard_1997.cement fig14"),
              HasSubstr("entry fig14 not found in cement file luciani_godard_1997.cement"));
  EXPECT_THAT(E("bond_coeff 1 file no_such_file.cement fig11"), HasSubstr("no_such_file.cement"));
  EXPECT_THAT(E("bond_coeff 1 file luciani_godard_1997.cement fig11 widths absolute"),
              HasSubstr("keyword widths is unknown or not allowed here"));
  {
    // malformed entries of a cement file
    const std::string bad = CEMENT_BINARY_DIR "/tests/cement_bad.cement";
    std::ofstream out(bad);
    out << "# UNITS: si\nshort zones 500 500 500 0.2 relative\n"
           "backwards nodes 3 absolute\n0.0 0.0\n0.2 -5\n0.1 0\n"
           "oddwidth zones 500 500 500 0.2 0.02 percent\n";
    out.close();
    EXPECT_THAT(E("bond_coeff 1 file " + bad + " short"),
                HasSubstr("a zones entry needs 'NAME zones k1 k2 k3 z2 z3 relative|absolute'"));
    std::ofstream out2(bad);
    out2 << "# UNITS: si\nbackwards nodes 3 absolute\n0.0 0.0\n0.2 -5\n0.1 0\n"
            "oddwidth zones 500 500 500 0.2 0.02 percent\n";
    out2.close();
    EXPECT_THAT(E("bond_coeff 1 file " + bad + " backwards"),
                HasSubstr("bad node law: node distances must not decrease"));
    EXPECT_THAT(E("bond_coeff 1 file " + bad + " oddwidth"),
                HasSubstr("widths must be relative or absolute"));
    std::remove(bad.c_str());
  }
  EXPECT_THAT(E("bond_style cement mode sticky"), HasSubstr("mode sticky is unknown"));
  EXPECT_THAT(E("bond_style cement store/local brk 0"), HasSubstr("N = 0 is out of range"));
  EXPECT_THAT(E("bond_style cement flavour 1"), HasSubstr("keyword flavour is unknown"));
  // damping without ghost velocities
  restart_instance();
  commands(pair_of_masses(1.0, "cement", "zones 500 500 500 1.0 0.2 0.02 gamma 0.5"));
  EXPECT_THAT(error_of("run 0"), HasSubstr("use 'comm_modify vel yes'"));
  // a file in other units
  restart_instance();
  commands("units lj\natom_style bond\nregion box block -3 3 -1 1 -1 1\n"
           "create_box 1 box bond/types 1 extra/bond/per/atom 1\nbond_style cement\n");
  EXPECT_THAT(error_of("bond_coeff 1 file luciani_godard_1997.cement fig11"), HasSubstr("si"));
  // compute without the bond style
  restart_instance();
  commands("units si\natom_style bond\nregion box block -3 3 -1 1 -1 1\n"
           "create_box 1 box bond/types 1 extra/bond/per/atom 1\nmass 1 1\nbond_style harmonic\n"
           "bond_coeff 1 1 1\ncompute nb all cement/breaks\nthermo_style custom step c_nb\n");
  EXPECT_THAT(error_of("run 0"), HasSubstr("needs bond_style cement"));
}

// special/update yes: a broken cement bond leaves the special lists, so that bumpers (excluded
// between bonded masses by special_bonds lj 0) act between the two masses again
namespace {
std::string rebound_scene(const std::string &special_update)
{
  return "units si\natom_style bond\natom_modify map array\nnewton on off\nboundary f f f\n"
         "region box block -5 5 -5 5 -5 5\n"
         "create_box 1 box bond/types 1 extra/bond/per/atom 1 extra/special/per/atom 2\n"
         "mass 1 1.0\ncreate_atoms 1 single 0 0 0\ncreate_atoms 1 single 1.0 0 0\n"
         "special_bonds lj 0 1 1 coul 1 1 1\n"
         "pair_style bumper 1.0\npair_coeff 1 1 1e4 0.9\n"
         "bond_style cement special/update " + special_update + "\n"
         "bond_coeff 1 zones 500 500 500 1.0 0.1 0.02\n"
         "create_bonds single/bond 1 1 2\n"
         "compute nb all cement/breaks\nthermo_style custom step c_nb\n"
         "velocity all set 0 0 0\nset atom 1 vx -2.0\nset atom 2 vx 2.0\n"
         "fix 1 all nve\ntimestep 1e-4\nrun 2000 post no\n"
         "set atom 1 vx 2.0\nset atom 2 vx -2.0\nrun 8000 post no\n";
}
}    // namespace

TEST(BondCementSpecial, BrokenPairsBumpAgainWithSpecialUpdate)
{
  for (const char *flag : {"yes", "no"}) {
    auto *lmp = make_lammps();
    commands(lmp, rebound_scene(flag));
    EXPECT_EQ(equal(lmp, "c_nb"), 1.0) << flag;
    const double dx = equal(lmp, "x[2]-x[1]");
    if (std::string(flag) == "yes")
      EXPECT_GT(dx, 0.5) << "the bumper must turn the masses back";    // bounced
    else
      EXPECT_LT(dx, -0.5) << "without the update the pair stays excluded";    // passed through
    delete lmp;
  }
}

TEST(BondCementSpecial, SpecialUpdateNeedsNewtonOffAndWeights)
{
  auto *lmp = make_lammps();
  std::string s = rebound_scene("yes");
  s.replace(s.find("newton on off"), 13, "newton on on");
  EXPECT_THAT(error_of(lmp, s), HasSubstr("special/update yes needs newton_bond off"));
  delete lmp;
  lmp = make_lammps();
  s = rebound_scene("yes");
  const std::string weights = "special_bonds lj 0 1 1 coul 1 1 1";
  s.replace(s.find(weights), weights.size(), "special_bonds lj 0 0 0");
  EXPECT_THAT(error_of(lmp, s), HasSubstr("needs 'special_bonds lj 0 1 1 coul 1 1 1'"));
  delete lmp;
  lmp = make_lammps();
  EXPECT_THAT(error_of(lmp, "units si\natom_style bond\nbond_style cement special/update maybe"),
              HasSubstr("Expected boolean parameter"));
  delete lmp;
}

/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// bond_style cement on 1 and 2 MPI ranks: a bar in tension breaks the same bonds at
// the same steps, with newton_bond on and off, and also when the bar (and its weak plane)
// straddles the periodic boundary. Run as `mpirun -np 2`: rank 0 first runs each scene alone
// (MPI_COMM_SELF), then both ranks run it together; the break records are compared.
#include "cement_test.h"
#include "cement_history_scene.h"

#include "comm.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace CementTest;

namespace {

using Record = std::array<double, 8>;    // step time id1 id2 x y z zone

struct Outcome {
  std::vector<Record> records;
  double nbreaks = -1, ntype0 = -1, nseparations = -1;
  int nprocs = 0;
};

// a 10 x 2 x 2 bar of unit masses, cemented (instant set) to its nearest neighbours; the bonds
// across the middle plane are weaker (type 2). Both end layers are pulled apart at 0.1 m/s.
// `shift` moves the bar along x in a periodic box so that the middle plane lies on the boundary.
std::string scene(int newton, double shift, const std::string &dump, bool stateless = false)
{
  const bool periodic = shift != 0.0;
  std::string s = std::string("newton on ") + (newton ? "on" : "off") + "\n";
  s += "units si\natom_style bond\natom_modify map array\n";
  s += periodic ? "boundary p p p\n" : "boundary f f f\n";
  s += "comm_modify vel yes cutoff 2.0\nprocessors * 1 1\nlattice sc 1.0\n"
       "region box block -2 18 -2 4 -2 4\n"
       "create_box 1 box bond/types 2 extra/bond/per/atom 6 extra/special/per/atom 12\n"
       "mass 1 1.0\npair_style zero 1.1\npair_coeff * *\n"
       "bond_style cement store/local brk 1" + std::string(stateless ? " mode stateless" : "") + "\n"
       "bond_coeff 1 zones 500 500 500 set 0.2 0.02 widths relative gamma 0.5\n"
       "bond_coeff 2 zones 500 500 500 set 0.05 0.01 widths relative gamma 0.5\n"
       "special_bonds lj/coul 0 1 1\n";
  // one by one, so that the atom IDs do not depend on the number of processors
  for (int iz = 0; iz < 2; ++iz)
    for (int iy = 0; iy < 2; ++iy)
      for (int ix = 0; ix < 10; ++ix)
        s += "create_atoms 1 single " + std::to_string(ix) + " " + std::to_string(iy) + " " +
            std::to_string(iz) + " units box\n";
  s += "region left block -0.1 4.5 -0.1 1.1 -0.1 1.1 units box\n"
       "region right block 4.5 9.1 -0.1 1.1 -0.1 1.1 units box\n"
       "group left region left\ngroup right region right\n"
       "create_bonds many left left 1 0.99 1.01\ncreate_bonds many right right 1 0.99 1.01\n"
       "create_bonds many left right 2 0.99 1.01\n"
       "region e0 block -0.1 0.1 -0.1 1.1 -0.1 1.1 units box\n"
       "region e1 block 8.9 9.1 -0.1 1.1 -0.1 1.1 units box\n"
       "group e0 region e0\ngroup e1 region e1\ngroup inner subtract all e0 e1\n";
  if (periodic) s += "displace_atoms all move " + std::to_string(shift) + " 0 0 units box\n";
  if (stateless) s += "thermo_modify lost/bond ignore\n";
  s += "compute nb all cement/breaks\ncompute ct all count/type bond\n"
       "thermo_style custom step pe c_nb c_ct\nthermo 500\n"
       "dump d all local 1 " + dump + " f_brk[*]\ndump_modify d format float %.17g\n"
       "fix m0 e0 move linear -0.1 0 0\nfix m1 e1 move linear 0.1 0 0\nfix 1 inner nve\n"
       "timestep 1e-3\nrun 1500 post no\n";
  return s;
}

Outcome run_scene(MPI_Comm comm, int newton, double shift, const std::string &dump,
                  bool stateless = false)
{
  Outcome out;
  auto *lmp = make_lammps(comm);
  commands(lmp, scene(newton, shift, dump, stateless));
  out.nprocs = lmp->comm->nprocs;
  out.nbreaks = equal(lmp, "c_nb");
  out.nseparations = equal(lmp, "c_nb[5]");
  out.ntype0 = equal(lmp, "c_ct");
  delete lmp;    // closes the dump
  int me;
  MPI_Comm_rank(comm, &me);
  if (me == 0) {
    for (const auto &row : read_dump_local(dump)) {
      Record r{};
      for (size_t c = 0; c < r.size() && c < row.size(); ++c) r[c] = row[c];
      out.records.push_back(r);
    }
    std::remove(dump.c_str());
    std::sort(out.records.begin(), out.records.end(), [](const Record &a, const Record &b) {
      return std::make_tuple(a[0], a[2], a[3]) < std::make_tuple(b[0], b[2], b[3]);
    });
  }
  return out;
}

std::string dump_name(int np, int newton, double shift)
{
  return std::string(CEMENT_BINARY_DIR) + "/tests/mpi_cement_" + std::to_string(np) + "_" +
      std::to_string(newton) + "_" + std::to_string(static_cast<int>(shift)) + ".dump";
}

}    // namespace

class BondCementMPI : public ::testing::TestWithParam<std::tuple<int, double>> {};

TEST_P(BondCementMPI, SameBreaksOnOneAndTwoRanks)
{
  const int newton = std::get<0>(GetParam());
  const double shift = std::get<1>(GetParam());
  int me, np;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm_size(MPI_COMM_WORLD, &np);
  ASSERT_EQ(np, 2) << "run this test with mpirun -np 2";
  Outcome serial;
  if (me == 0) serial = run_scene(MPI_COMM_SELF, newton, shift, dump_name(1, newton, shift));
  MPI_Barrier(MPI_COMM_WORLD);
  const Outcome parallel = run_scene(MPI_COMM_WORLD, newton, shift, dump_name(2, newton, shift));
  if (me != 0) return;
  EXPECT_EQ(serial.nprocs, 1);
  EXPECT_EQ(parallel.nprocs, 2);
  // the weak middle plane (4 bonds) broke, and only it
  ASSERT_EQ(serial.records.size(), 4u);
  EXPECT_EQ(serial.nbreaks, 4.0);
  EXPECT_EQ(serial.ntype0, 4.0);
  EXPECT_EQ(parallel.nbreaks, 4.0);
  EXPECT_EQ(parallel.ntype0, 4.0);
  ASSERT_EQ(parallel.records.size(), serial.records.size());
  for (size_t i = 0; i < serial.records.size(); ++i) {
    const auto &a = serial.records[i], &b = parallel.records[i];
    EXPECT_EQ(a[0], b[0]) << "break " << i << ": step";
    EXPECT_EQ(a[2], b[2]) << "break " << i << ": id1";
    EXPECT_EQ(a[3], b[3]) << "break " << i << ": id2";
    EXPECT_EQ(a[7], b[7]) << "break " << i << ": zone";
    // the bond across the middle plane: ids of x = 4 and x = 5 atoms
    EXPECT_NEAR(std::fmod(a[4] + 40.0, 20.0), std::fmod(4.5 + shift + 40.0, 20.0), 0.5);
    EXPECT_GT(a[0], 100);
  }
}

INSTANTIATE_TEST_SUITE_P(NewtonAndPeriodicBoundary, BondCementMPI,
                         ::testing::Combine(::testing::Values(0, 1), ::testing::Values(0.0, 15.0)));

TEST(BondCementMPIPeriodic, BarAcrossBoundaryBreaksLikeTheFreeBar)
{
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  const Outcome free_bar = run_scene(MPI_COMM_WORLD, 0, 0.0, dump_name(2, 0, 0) + ".free");
  const Outcome wrapped = run_scene(MPI_COMM_WORLD, 0, 15.0, dump_name(2, 0, 15) + ".wrap");
  if (me != 0) return;
  ASSERT_EQ(free_bar.records.size(), 4u);
  ASSERT_EQ(wrapped.records.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(free_bar.records[i][0], wrapped.records[i][0], 1.0);    // same step (rounding)
    EXPECT_EQ(free_bar.records[i][2], wrapped.records[i][2]);
    EXPECT_EQ(free_bar.records[i][3], wrapped.records[i][3]);
  }
}

// the captured rest lengths travel with the atoms: set at one place, moved by half the box (every
// atom changes processor), the stretched block gives the same forces as before the move
TEST(BondCementMPIMigration, RestLengthsMoveWithTheAtoms)
{
  auto *lmp = make_lammps(MPI_COMM_WORLD);
  commands(lmp, "units si\natom_style bond\natom_modify map array\nboundary p p p\n"
                "comm_modify cutoff 2.0\nlattice sc 1.0\nregion box block 0 6 0 3 0 3\n"
                "create_box 1 box bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 12\n"
                "create_atoms 1 box\nmass 1 1.0\npair_style zero 1.1\npair_coeff * *\n"
                "bond_style cement\nbond_coeff 1 zones 800 500 300 set 0.2 0.05 widths relative\n"
                "special_bonds lj/coul 0 1 1\ncreate_bonds many all all 1 0.99 1.01\n"
                "displace_atoms all random 0.1 0.1 0.1 5523 units box\nrun 0 post no\n"
                "change_box all x scale 1.1 y scale 1.1 z scale 1.1 remap\nrun 0 post no");
  const auto f_before = gather(lmp, "f");
  const double pe_before = equal(lmp, "pe");
  commands(lmp, "displace_atoms all move 3.3 0 0 units box\nrun 0 post no");
  const auto f_after = gather(lmp, "f");
  const double pe_after = equal(lmp, "pe");
  EXPECT_EQ(lmp->comm->nprocs, 2);
  delete lmp;
  ASSERT_EQ(f_before.size(), f_after.size());
  double fmax = 0.0;
  for (size_t i = 0; i < f_before.size(); ++i) {
    EXPECT_NEAR(f_before[i], f_after[i], 1e-10);
    fmax = std::max(fmax, std::fabs(f_before[i]));
  }
  EXPECT_GT(fmax, 1.0);    // stretched: had the rest lengths been set again, forces would be 0
  EXPECT_NEAR(pe_before, pe_after, 1e-10 * std::fabs(pe_before));
}

// Removing the broken bonds (delete_bonds ... remove) changes nothing, on 2 ranks: the bar is
// set off the lattice, and its weak bonds are made first, so that they sit in the first bond
// slots of their atoms, and their removal moves the intact bonds held after them into their
// slots. The intact bonds keep their own rest lengths and states (not the removed ones'): the
// forces right after the removal and 300 steps on are those of the same run without it.
TEST(BondCementMPIRemoval, RemovingBrokenBondsChangesNothing)
{
  for (int newton = 0; newton < 2; ++newton) {
    SCOPED_TRACE("newton_bond " + std::to_string(newton));
    std::string s = scene(newton, 0.0, dump_name(2, newton, 0) + ".rm");
    const std::string weak = "create_bonds many left right 2 0.99 1.01\n";
    const auto at = s.find(weak);
    ASSERT_NE(at, std::string::npos);
    s.erase(at, weak.size());
    s.insert(s.find("create_bonds many left left"), weak);
    // set off the lattice: every bond its own rest length (a moved bond read with another's
    // history pulls at rest)
    s.insert(s.find("compute nb all"), "displace_atoms all random 0.05 0.05 0.05 8123 units box\n");
    std::vector<double> f[2][2];
    double pe[2][2], nbonds[2][2], nbroken[2] = {0.0, 0.0};
    for (int remove = 0; remove < 2; ++remove) {
      auto *lmp = make_lammps(MPI_COMM_WORLD);
      commands(lmp, s);
      EXPECT_EQ(lmp->comm->nprocs, 2);
      nbroken[remove] = equal(lmp, "c_nb");
      if (remove) commands(lmp, "delete_bonds all bond 2 remove");
      commands(lmp, "run 0 post no");
      f[remove][0] = gather(lmp, "f");
      pe[remove][0] = equal(lmp, "pe");
      nbonds[remove][0] = equal(lmp, "bonds");
      commands(lmp, "run 300 post no");
      f[remove][1] = gather(lmp, "f");
      pe[remove][1] = equal(lmp, "pe");
      nbonds[remove][1] = equal(lmp, "bonds");
      delete lmp;
    }
    ASSERT_GE(nbroken[0], 4.0);    // the weak plane at least
    EXPECT_EQ(nbroken[1], nbroken[0]);
    EXPECT_EQ(nbonds[1][0], nbonds[0][0] - nbroken[0]);    // type-0 bonds are counted until removed
    for (int when = 0; when < 2; ++when) {
      ASSERT_EQ(f[0][when].size(), f[1][when].size());
      double fmax = 0.0;
      for (size_t i = 0; i < f[0][when].size(); ++i) {
        EXPECT_NEAR(f[1][when][i], f[0][when][i], 1e-9) << "component " << i << ", " << when;
        fmax = std::max(fmax, std::fabs(f[0][when][i]));
      }
      EXPECT_GT(fmax, 0.1) << when;    // the bar is loaded: a wrong rest length shows
      EXPECT_NEAR(pe[1][when], pe[0][when], 1e-9 * std::max(1.0, std::fabs(pe[0][when])));
    }
  }
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me == 0)
    for (int newton = 0; newton < 2; ++newton)
      std::remove((dump_name(2, newton, 0) + ".rm").c_str());
}

// fix bond/break and fix bond/create in one run (broken_and_made_again(), the star split between
// the ranks: bond 1-3 crosses them): the bond made again sets anew, the other keeps its own
TEST(BondCementMPIRemoval, ABondMadeAgainDuringARunSetsAnew)
{
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  const std::string dump = CEMENT_BINARY_DIR "/tests/mpi_bond_create.dump";
  for (const std::string newton : {"on", "off"})
    for (const bool another : {false, true}) {
      SCOPED_TRACE("newton_bond " + newton + (another ? ", another bond made at the break" : ""));
      auto *lmp = make_lammps(MPI_COMM_WORLD);
      commands(lmp, broken_and_made_again(newton, another));
      EXPECT_EQ(lmp->comm->nprocs, 2);
      EXPECT_EQ(equal(lmp, "f_bb[2]"), 1.0);
      EXPECT_EQ(equal(lmp, "f_bc[2]"), another ? 2.0 : 1.0);
      commands(lmp, "unfix bb\nunfix bc\nunfix mv");
      const BondTable table = bond_table(lmp, dump);
      delete lmp;
      ASSERT_EQ(table.size(), another ? 3u : 2u);
      EXPECT_NEAR(table.at({1, 2})[2], 1.06, 1e-9) << "rest length of the new bond 1-2";
      EXPECT_NEAR(table.at({1, 3})[2], 0.9, 1e-14) << "rest length of 1-3";
      EXPECT_NEAR(table.at({1, 3})[1], 0.0, 1e-12) << "force of 1-3";
    }
  if (me == 0) std::remove(dump.c_str());
}

// stateless: nothing breaks, the weak plane separates (4 bonds reach zone 4), counted once on
// 1 and 2 ranks, newton_bond off and on
TEST(BondCementMPIStateless, SeparationsCountedOnce)
{
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  for (int newton = 0; newton < 2; ++newton) {
    Outcome serial;
    if (me == 0) serial = run_scene(MPI_COMM_SELF, newton, 0.0, dump_name(1, newton, 1) + ".sl", true);
    MPI_Barrier(MPI_COMM_WORLD);
    const Outcome parallel = run_scene(MPI_COMM_WORLD, newton, 0.0, dump_name(2, newton, 1) + ".sl", true);
    if (me != 0) continue;
    EXPECT_EQ(serial.nbreaks, 0.0);
    EXPECT_EQ(serial.ntype0, 0.0);
    EXPECT_EQ(serial.records.size(), 0u);
    EXPECT_EQ(serial.nseparations, 4.0) << "newton " << newton;
    EXPECT_EQ(parallel.nseparations, 4.0) << "newton " << newton;
    EXPECT_EQ(parallel.nbreaks, 0.0);
  }
}

// the history of the set cement from 1 rank to 2 (cement_history_scene.h): rank 0 alone runs the
// network 50 steps and writes a data file and a restart file, then goes on 150 steps; both
// ranks read each file back and must find the same bonds (data file: rest lengths, zones,
// forces, energies bond by bond) and the same break counts (restart file), at once and 150
// steps on
namespace {
struct History {
  BondTable at_write, went_on;
  std::vector<double> counts_at_write, counts_went_on;    // c_nb[1..6], c_ct
};

std::vector<double> counts(LAMMPS_NS::LAMMPS *lmp)
{
  std::vector<double> c;
  for (int k = 1; k <= 6; ++k) c.push_back(equal(lmp, "c_nb[" + std::to_string(k) + "]"));
  c.push_back(equal(lmp, "c_ct"));
  return c;
}

History serial_history(int newton, const std::string &mode, const std::string &data,
                       const std::string &restart, const std::string &dump)
{
  History h;
  auto *lmp = make_lammps(MPI_COMM_SELF);
  commands(lmp, history_scene(newton, mode));
  command(lmp, "run 50 post no");
  h.at_write = bond_table(lmp, dump);
  h.counts_at_write = counts(lmp);
  command(lmp, "write_data " + data);
  command(lmp, "write_restart " + restart);
  command(lmp, "run 150 post no");
  h.went_on = bond_table(lmp, dump);
  h.counts_went_on = counts(lmp);
  delete lmp;
  return h;
}

// to 1e-12, relative to the value beyond 1 (forces up to ~50 N)
void expect_same_bonds(const BondTable &a, const BondTable &b, const std::string &what)
{
  ASSERT_EQ(a.size(), b.size()) << what;
  ASSERT_GT(a.size(), 50u) << what;
  for (const auto &[key, ra] : a) {
    const auto it = b.find(key);
    ASSERT_NE(it, b.end()) << what << ": bond " << key.first << "-" << key.second;
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(ra[c], it->second[c], 1e-12 * std::max(1.0, std::fabs(ra[c])))
          << what << ": bond " << key.first << "-" << key.second << " column " << c;
    EXPECT_EQ(ra[3], it->second[3]) << what << ": zone of " << key.first << "-" << key.second;
  }
}
}    // namespace

class BondCementMPIHistory : public ::testing::TestWithParam<std::tuple<int, std::string>> {};

TEST_P(BondCementMPIHistory, DataFileAndRestartFromOneRankToTwo)
{
  const int newton = std::get<0>(GetParam());
  const std::string mode = std::get<1>(GetParam());
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  const std::string base = std::string(CEMENT_BINARY_DIR) + "/tests/mpi_cement_history_" + mode +
      std::to_string(newton);
  const std::string data = base + ".data", restart = base + ".restart", dump = base + ".dump";
  History serial;
  if (me == 0) serial = serial_history(newton, mode, data, restart, dump);
  MPI_Barrier(MPI_COMM_WORLD);

  // the data file, read back with the recipe (written with newton_bond as set, read with the
  // other setting: the bonds change hands)
  auto *lmp = make_lammps(MPI_COMM_WORLD);
  commands(lmp, read_back(1 - newton, data, mode));    // (the file is written: every rank reads)
  const BondTable read = bond_table(lmp, dump + "2");
  command(lmp, "run 150 post no");
  const BondTable later = bond_table(lmp, dump + "2");
  EXPECT_EQ(lmp->comm->nprocs, 2);
  delete lmp;

  // the restart file: the break counts go on
  lmp = make_lammps(MPI_COMM_WORLD);
  commands(lmp, "read_restart " + restart + "\ncompute nb all cement/breaks\n"
                "compute ct all count/type bond\nthermo_style custom step pe c_nb c_ct\n" +
                (mode == "stateless" ? "thermo_modify lost/bond ignore\n" : "") +
                "fix 1 all nve\nrun 0 post no");
  const auto counts_read = counts(lmp);
  command(lmp, "run 150 post no");
  const auto counts_later = counts(lmp);
  delete lmp;

  if (me != 0) return;
  ASSERT_GT(cement_bonds_columns(data), 0);
  expect_same_bonds(serial.at_write, read, "data file read on 2 ranks");
  // 150 steps on, the 2-rank trajectory differs from the 1-rank one by rounding (sums in
  // another order): measured 1.4e-12 on a force of 23 N
  expect_same_bonds(serial.went_on, later, "150 steps on, 2 ranks");
  const int counted = (mode == "stateless") ? 4 : 2;    // separations : breaks from zone 3
  EXPECT_GT(serial.counts_at_write[counted], 0.0);
  EXPECT_GT(serial.counts_went_on[counted], serial.counts_at_write[counted]);
  for (int k = 0; k < 7; ++k) {
    EXPECT_EQ(counts_read[k], serial.counts_at_write[k]) << "restart read on 2 ranks, count " << k;
    EXPECT_EQ(counts_later[k], serial.counts_went_on[k]) << "150 steps on, 2 ranks, count " << k;
  }
  if (mode != "stateless")
    EXPECT_EQ(counts_later[0] + counts_later[1] + counts_later[2] + counts_later[3], counts_later[6]);
  for (const auto &f : {data, restart, dump, dump + "2"}) std::remove(f.c_str());
}

INSTANTIATE_TEST_SUITE_P(NewtonAndMode, BondCementMPIHistory,
                         ::testing::Combine(::testing::Values(0, 1),
                                            ::testing::Values(std::string("irreversible"),
                                                              std::string("stateless"))));

// Fragments part far beyond the ghost cutoff on two ranks with LAMMPS's defaults (thermo_modify
// lost/bond error): broken bonds stay in the topology as type 0 and never count as lost bonds
// Two cemented blocks, the right one pulled 18 m away onto the other rank.
TEST(BondCementMPIPart, FragmentsPartWithLammpsDefaults)
{
  std::string s = "units si\natom_style bond\natom_modify map array\nboundary f f f\n"
                  "comm_modify cutoff 2.0\nprocessors 2 1 1\nlattice sc 1.0\n"
                  "region box block -2 30 -2 4 -2 4\n"
                  "create_box 1 box bond/types 2 extra/bond/per/atom 6 extra/special/per/atom 12\n"
                  "mass 1 1.0\npair_style zero 1.1\npair_coeff * *\n"
                  "bond_style cement\nbond_coeff 1 zones 500 500 500 set 0.2 0.02 widths relative\n"
                  "bond_coeff 2 zones 500 500 500 set 0.05 0.01 widths relative\n"
                  "special_bonds lj/coul 0 1 1\n";
  for (int iz = 0; iz < 2; ++iz)
    for (int iy = 0; iy < 2; ++iy)
      for (int ix = 0; ix < 4; ++ix)
        s += "create_atoms 1 single " + std::to_string(ix) + " " + std::to_string(iy) + " " +
            std::to_string(iz) + " units box\n";
  s += "region left block -0.1 1.5 -0.1 1.1 -0.1 1.1 units box\n"
       "region right block 1.5 3.1 -0.1 1.1 -0.1 1.1 units box\n"
       "group left region left\ngroup right region right\n"
       "create_bonds many left left 1 0.99 1.01\ncreate_bonds many right right 1 0.99 1.01\n"
       "create_bonds many left right 2 0.99 1.01\n"
       "compute nb all cement/breaks\ncompute ct all count/type bond\n"
       "variable gap equal xcm(right,x)-xcm(left,x)\n"
       "thermo_style custom step c_nb c_ct v_gap\nthermo 100\n"
       "fix pull right move linear 6 0 0\ntimestep 1e-3\nrun 3000 post no\n";
  auto *lmp = make_lammps(MPI_COMM_WORLD);
  commands(lmp, s);
  EXPECT_EQ(lmp->comm->nprocs, 2);
  // the blocks part far beyond the ghost cutoff (2): with partial_flag 0 this run stopped with
  // "Bond atoms 2 3 missing on proc 0 at step 2334" (measured)
  EXPECT_GT(equal(lmp, "v_gap"), 19.0);
  EXPECT_EQ(equal(lmp, "c_nb"), 4.0);     // the four bonds between them, and no other
  EXPECT_EQ(equal(lmp, "c_ct"), 4.0);
  delete lmp;
}

/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement: the files written by cement-build, read back by LAMMPS
   (the lmp executable, bond_style viscoelastic from the plugin through
   LAMMPS_PLUGIN_PATH): counts, energy at rest = the prestress, a
   perturbed atom relaxes back to its one shape, molecule files.
------------------------------------------------------------------------- */

#include "atom_check.h"
#include "geometry.h"
#include "network.h"
#include "assembly.h"

#include "shell_run.h"

#include "gtest/gtest.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

using namespace CementBuild;

namespace {

using CementTest::run;

std::string scratch_dir()
{
  char tmpl[] = "/tmp/cement_build_lmp_XXXXXX";
  const char *d = mkdtemp(tmpl);
  return d ? std::string(d) : std::string("/tmp");
}

int lmp(const std::string &dir, const std::string &input, std::string &output)
{
  const std::string in = dir + "/in.test";
  { std::ofstream(in) << input; }
  return run("cd " + dir + " && " LMP_EXECUTABLE " -nocite -log none -echo none -in in.test", output);
}

// value after "KEY " on a line starting with "CB "
double value(const std::string &out, const std::string &key)
{
  return CementTest::tagged_value(out, "CB ", key);
}

// positions by atom ID from the Atoms section of a data file
std::map<int, Vec3> read_atoms(const std::string &path)
{
  std::ifstream in(path);
  std::string line;
  std::map<int, Vec3> x;
  bool atoms = false;
  while (std::getline(in, line)) {
    if (line.rfind("Atoms", 0) == 0) {
      atoms = true;
      std::getline(in, line);
      continue;
    }
    if (!atoms) continue;
    if (line.empty()) break;
    std::istringstream w(line);
    int id, mol, type;
    double a, b, c;
    if (w >> id >> mol >> type >> a >> b >> c) x[id] = Vec3(a, b, c);
  }
  return x;
}

const char *preamble = R"LMP(units si
atom_style bond
atom_modify map array
boundary m m m
)LMP";

// at rest after read-back: counts, link energy, largest force, molecules (on a "CB" line)
const std::string report_at_rest = R"LMP(special_bonds lj/coul 0 1 1
pair_style zero 0.05
pair_coeff * *
compute mol all property/atom mol
compute nmol all reduce max c_mol
thermo_style custom step atoms bonds ebond fmax c_nmol
run 0 post no
print "CB atoms $(atoms) bonds $(bonds) ebond $(ebond:%.17g) fmax $(fmax:%.6g) molecules $(c_nmol) cement ${cb_cement_type} types ${cb_bond_types}"
)LMP";

std::string forces_block(const std::string &file)
{
  return std::string("read_data ") + file + "\n" + R"LMP(bond_style viscoelastic
include )LMP" + file + R"LMP(.coeffs
bond_coeff ${cb_cement_type} 0.0 0.0
)LMP" + report_at_rest;
}

Atom built(const std::string &name)
{
  AtomParams p;
  p.prestress = default_prestress(name);
  Atom a = make_atom(name, p);
  relax(a);
  move_to_origin(a);
  return a;
}

}    // namespace

TEST(BuilderLammps, EveryAtomReadBackAtRest)
{
  const std::string dir = scratch_dir();
  std::string out;
  for (const auto &name : atom_names()) {
    ASSERT_EQ(run(std::string(CEMENT_BUILD_EXE) + " " + name + " --quiet -o " + dir + "/" + name + ".data", out), 0) << out;
    ASSERT_EQ(lmp(dir, preamble + forces_block(name + ".data"), out), 0) << out;
    const Atom a = built(name);
    const AtomReport r = analyse_atom(a);
    EXPECT_EQ(value(out, "atoms"), a.nmasses()) << name;
    EXPECT_EQ(value(out, "bonds"), a.nlinks()) << name;
    EXPECT_EQ(value(out, "molecules"), 1) << name;
    EXPECT_EQ(value(out, "cement"), a.types.size() + 1) << name;
    // at rest: the energy is the prestress only, and no force
    EXPECT_NEAR(value(out, "ebond"), r.energy, 1e-9 * r.energy + 1e-15) << name;
    EXPECT_LT(value(out, "fmax"), 1e-9 * 500.0 * a.spacing) << name;
    if (default_prestress(name) > 0.0) EXPECT_GT(value(out, "ebond"), 0.0) << name;
  }
}

TEST(BuilderLammps, PerturbedAtomRelaxesToOneShape)
{
  const std::string dir = scratch_dir();
  std::string out;
  for (const std::string name : {"cube", "lego", "triple-hexagonal"}) {
    ASSERT_EQ(run(std::string(CEMENT_BUILD_EXE) + " " + name + " --quiet -o " + dir + "/a.data", out), 0) << out;
    for (int seed : {1234, 98765}) {
      const std::string input = preamble + forces_block("a.data") +
          "displace_atoms all random 0.002 0.002 0.002 " + std::to_string(seed) + " units box\n" +
          "min_style cg\nminimize 0.0 1e-16 100000 1000000\n" +
          "print \"CB relaxed $(ebond:%.17g) fmax $(fmax:%.6g)\"\nwrite_data b.data nocoeff\n";
      ASSERT_EQ(lmp(dir, input, out), 0) << out;
      const auto ref = read_atoms(dir + "/a.data");
      const auto now = read_atoms(dir + "/b.data");
      ASSERT_EQ(ref.size(), now.size());
      double worst = 0.0;
      for (const auto &[i, xi] : ref)
        for (const auto &[j, xj] : ref)
          if (i < j)
            worst = std::max(worst, std::abs((now.at(i) - now.at(j)).norm() - (xi - xj).norm()));
      // the same shape (pairwise distances) as written, far below the 10% perturbation
      EXPECT_LT(worst, 1e-6 * 0.02) << name << " seed " << seed;
      EXPECT_NEAR(value(out, "relaxed"), value(out, "ebond"), 1e-7 * value(out, "ebond")) << name;
    }
  }
}

TEST(BuilderLammps, MoleculeFileAndWall)
{
  const std::string dir = scratch_dir();
  std::string out;
  ASSERT_EQ(run(std::string(CEMENT_BUILD_EXE) + " lego --format molecule --quiet -o " + dir + "/lego.mol", out), 0) << out;
  const Atom lego = built("lego");
  const std::string input = std::string(preamble) + R"LMP(region box block -0.1 0.1 -0.1 0.1 -0.1 0.1
create_box 1 box bond/types 3 extra/bond/per/atom 12 extra/special/per/atom 20
mass 1 0.01
molecule lego lego.mol
create_atoms 0 single 0 0 0 mol lego 1 rotate 0 0 0 1 units box
create_atoms 0 single 0 0 0.05 mol lego 1 rotate 90 0 0 1 units box
bond_style viscoelastic
include lego.mol.coeffs
bond_coeff 3 0.0 0.0
)LMP" + report_at_rest;
  ASSERT_EQ(lmp(dir, input, out), 0) << out;
  EXPECT_EQ(value(out, "atoms"), 2 * 53);
  EXPECT_EQ(value(out, "bonds"), 2 * 192);
  EXPECT_EQ(value(out, "molecules"), 2);
  const double e = analyse_atom(lego).energy;
  EXPECT_NEAR(value(out, "ebond"), 2 * e, 1e-9 * e);
  EXPECT_LT(value(out, "fmax"), 1e-9);

  // a hexagonal wall data file with --hybrid coefficients, read with bond_style hybrid
  ASSERT_EQ(run(std::string(CEMENT_BUILD_EXE) + " wall --of hexa --rows 5 --columns 6 --hybrid --quiet -o " + dir + "/wall.data", out), 0) << out;
  const std::string wall = std::string(preamble) + R"LMP(read_data wall.data
bond_style hybrid viscoelastic cement
include wall.data.coeffs
bond_coeff ${cb_cement_type} cement zones 0 0 0 set 0.1 0 widths relative
)LMP" + report_at_rest;
  ASSERT_EQ(lmp(dir, wall, out), 0) << out;
  const Atom t = built("triple-hexagonal");
  EXPECT_EQ(value(out, "atoms"), 30 * 52);
  EXPECT_EQ(value(out, "bonds"), 30 * t.nlinks());
  EXPECT_EQ(value(out, "molecules"), 30);
  EXPECT_NEAR(value(out, "ebond"), 30 * analyse_atom(t).energy, 1e-8 * 30 * analyse_atom(t).energy);
}

// the executable itself: --help, and a bad input gives status 1, the message, and no file
TEST(BuilderLammps, ExecutableStatusAndBondCoeffsInData)
{
  const std::string dir = scratch_dir();
  std::string out;
  EXPECT_EQ(run(std::string(CEMENT_BUILD_EXE) + " --help", out), 0);
  EXPECT_NE(out.find("usage: cement-build"), std::string::npos);
  EXPECT_EQ(run(std::string(CEMENT_BUILD_EXE) + " cube --spacing -1 -o " + dir + "/bad.data", out), 1);
  EXPECT_NE(out.find("cement-build: error: --spacing -1 is out of range (allowed range 1e-09 to 1e+06 m)"),
            std::string::npos) << out;
  EXPECT_NE(access((dir + "/bad.data").c_str(), F_OK), 0);

  // --cement-types 0: the coefficients are in the data file (Bond Coeffs), no include needed
  ASSERT_EQ(run(std::string(CEMENT_BUILD_EXE) + " lego --cement-types 0 --quiet -o " + dir + "/lego.data", out), 0) << out;
  const std::string input = std::string(preamble) + R"LMP(bond_style viscoelastic
read_data lego.data
special_bonds lj/coul 0 1 1
pair_style zero 0.05
pair_coeff * *
thermo_style custom step atoms bonds ebond fmax
run 0 post no
print "CB atoms $(atoms) bonds $(bonds) ebond $(ebond:%.17g) fmax $(fmax:%.6g)"
)LMP";
  ASSERT_EQ(lmp(dir, input, out), 0) << out;
  const double e = analyse_atom(built("lego")).energy;
  EXPECT_EQ(value(out, "bonds"), 192);
  EXPECT_NEAR(value(out, "ebond"), e, 1e-9 * e);
}

// a molecule file with --diameter feeds fix pour (atom_style hybrid bond sphere): whole atoms,
// one molecule ID each, randomly oriented, each at rest with its prestress
TEST(BuilderLammps, FixPourInsertsWholeAtoms)
{
  const std::string dir = scratch_dir();
  std::string out;
  ASSERT_EQ(run(std::string(CEMENT_BUILD_EXE) + " cube --format molecule --diameter 0.01 --quiet -o " + dir + "/cube.mol", out), 0) << out;
  const std::string input = R"LMP(units si
atom_style hybrid bond sphere
atom_modify map array
boundary f f f
region box block -0.2 0.2 -0.2 0.2 0 0.6
create_box 1 box bond/types 3 extra/bond/per/atom 10 extra/special/per/atom 10
mass 1 0.01
bond_style viscoelastic
include cube.mol.coeffs
bond_coeff 3 0 0
special_bonds lj/coul 0 1 1
pair_style zero 0.05
pair_coeff * *
comm_modify vel yes cutoff 0.06
molecule cube cube.mol
region slab block -0.15 0.15 -0.15 0.15 0.3 0.55
fix pour all pour 10 0 4767548 region slab mol cube diam one 0.05
fix move all nve
fix g all gravity 9.81 vector 0 0 -1
compute mol all property/atom mol
compute nmol all reduce max c_mol
timestep 1e-4
thermo_style custom step atoms bonds ebond c_nmol
run 10 post no
print "CB atoms $(atoms) bonds $(bonds) molecules $(c_nmol) ebond $(ebond:%.17g)"
)LMP";
  ASSERT_EQ(lmp(dir, input, out), 0) << out;
  EXPECT_EQ(value(out, "atoms"), 80);
  EXPECT_EQ(value(out, "bonds"), 160);
  EXPECT_EQ(value(out, "molecules"), 10);
  const double e = analyse_atom(built("cube")).energy;
  EXPECT_NEAR(value(out, "ebond"), 10 * e, 1e-6 * e);
}

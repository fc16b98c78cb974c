/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement: the builders' limits. Large atoms are relaxed
   and checked with sparse matrices (and agree with the dense path where
   both run); what cannot fit is refused at once with the memory it would
   need; files are written whole or not at all (an older file stays byte
   for byte, -o and --coeffs may not name one file); an option that does
   not apply is an error; a number out of range is not "not a number".
------------------------------------------------------------------------- */

#include "atom_check.h"
#include "cli.h"
#include "geometry.h"
#include "network.h"
#include "size.h"
#include "sparse.h"
#include "writer.h"

#include "gtest/gtest.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

using namespace CementBuild;

namespace {

std::string scratch_dir()
{
  char tmpl[] = "/tmp/cement_build_limits_XXXXXX";
  const char *d = mkdtemp(tmpl);
  return d ? std::string(d) : std::string("/tmp");
}

std::string slurp(const std::string &path)
{
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void spit(const std::string &path, const std::string &text)
{
  std::ofstream(path, std::ios::binary) << text;
}

bool exists(const std::string &path)
{
  struct stat st;
  return ::lstat(path.c_str(), &st) == 0;
}

// every name in dir (hidden ones too), sorted, one per line
std::string listing(const std::string &dir)
{
  std::string out;
  if (FILE *p = popen(("ls -A " + dir).c_str(), "r")) {
    char buf[512];
    while (fgets(buf, sizeof(buf), p)) out += buf;
    pclose(p);
  }
  return out;
}

int cli(const std::vector<std::string> &args, std::string &out, std::string &err)
{
  std::ostringstream o, e;
  const int rc = run_cli(args, o, e);
  out = o.str();
  err = e.str();
  return rc;
}

int cli(const std::vector<std::string> &args, std::string &err)
{
  std::string out;
  return cli(args, out, err);
}

AtomParams cells(int nx, int ny, int nz, double prestress = 0.02)
{
  AtomParams p;
  p.nx = nx;
  p.ny = ny;
  p.nz = nz;
  p.prestress = prestress;
  return p;
}

}    // namespace

// ---- 1. large atoms: sparse, in seconds, and refused at once when they cannot fit -----------------

TEST(BuilderLarge, ThirtyCubedBlockIsBuiltAndChecked)
{
  // (3N)^2 doubles would be 64 GB: this is the sparse path, end to end through the command line
  const std::string dir = scratch_dir();
  std::string out, err;
  ASSERT_EQ(cli({"parallelepiped", "--cells", "30", "30", "30", "-o", dir + "/p.data"}, out, err), 0) << err;
  EXPECT_NE(out.find("parallelepiped: 29791 masses, 194490 links"), std::string::npos) << out;
  EXPECT_NE(out.find("86490 x edge"), std::string::npos) << out;
  EXPECT_NE(out.find("108000 x body diagonal"), std::string::npos) << out;
  EXPECT_NE(out.find("stiffness (sparse): 6 zero modes, 0 negative"), std::string::npos) << out;
  const std::string data = slurp(dir + "/p.data");
  EXPECT_NE(data.find("\n29791 atoms\n194490 bonds\n"), std::string::npos);
  EXPECT_NE(slurp(dir + "/p.data.coeffs").find("variable cb_masses equal 29791"), std::string::npos);
  // at rest: the largest force printed is below the check's bound (1e-8 k a = 1e-7 N)
  const auto at = out.find("largest force ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_LT(std::strtod(out.c_str() + at + 14, nullptr), 1e-7);
}

TEST(BuilderLarge, SparseRelaxationAndModesAgreeWithTheDenseOnes)
{
  // 4 x 4 x 4 cells (125 masses) and the Lego: small enough for the dense path (relax() and
  // analyse_atom() take it), run through the sparse functions as well
  for (const std::string name : {"parallelepiped", "lego"}) {
    const AtomParams p = cells(4, 4, 4);
    Atom dense = make_atom(name, p), sparse = dense;
    ASSERT_LE(dense.nmasses(), kDenseMaxMasses);
    relax(dense);
    relax_sparse(sparse);
    // the same shape (up to a rigid motion): every link the same length
    double worst = 0.0;
    for (const Link &l : dense.links)
      worst = std::max(worst, std::abs((dense.x[l.i] - dense.x[l.j]).norm() -
                                       (sparse.x[l.i] - sparse.x[l.j]).norm()));
    EXPECT_LT(worst, 1e-10 * p.spacing) << name;
    const ModeReport m = stiffness_modes(stiffness_matrix(dense, positions(dense)));
    ASSERT_EQ(m.zero, 6) << name;
    const SparseModeReport s = sparse_modes(sparse, positions(sparse));
    EXPECT_TRUE(s.converged) << name;
    EXPECT_NEAR(s.lambda_max, m.lambda_max, 1e-6 * m.lambda_max) << name;
    // LOBPCG's Rayleigh quotient is an upper bound of the 7th eigenvalue, accurate to ~1e-4
    EXPECT_GE(s.lambda_min_nonrigid, m.lambda_min_nonzero * (1.0 - 1e-9)) << name;
    EXPECT_NEAR(s.lambda_min_nonrigid, m.lambda_min_nonzero, 1e-2 * m.lambda_min_nonzero) << name;
  }
}

TEST(BuilderLarge, SparseCheckFindsTheMechanismsWithoutPrestress)
{
  // 8 x 8 x 8 cells, 729 masses (the sparse path): without prestress the block has mechanisms,
  // and the check finds one (inside the zero band) without any dense matrix
  const std::string dir = scratch_dir();
  std::string err;
  EXPECT_EQ(cli({"parallelepiped", "--cells", "8", "8", "8", "--prestress", "0", "-o", dir + "/p.data"}, err), 1);
  EXPECT_NE(err.find("parallelepiped is not rigid"), std::string::npos) << err;
  EXPECT_NE(err.find("at least 7 zero modes"), std::string::npos) << err;
  EXPECT_NE(err.find("need --prestress > 0"), std::string::npos) << err;
  EXPECT_EQ(listing(dir), "");
  // and with prestress it is rigid
  Atom a = make_atom("parallelepiped", cells(8, 8, 8));
  ASSERT_GT(a.nmasses(), kDenseMaxMasses);
  relax(a);
  const AtomReport r = analyse_atom(a);
  EXPECT_TRUE(r.sparse);
  EXPECT_NO_THROW(check_atom(a, r));
  EXPECT_EQ(r.modes.zero, 6);
  EXPECT_EQ(r.modes.negative, 0);
}

TEST(BuilderLarge, LongHelixOnTheSparsePathIsRigid)
{
  // 450 masses (the largest allowed): the sparse path, 6 zero modes
  AtomParams p;
  p.prestress = 0.0;
  p.helix_masses = 450;
  Atom h = make_atom("helix", p);
  relax(h);
  const AtomReport r = analyse_atom(h);
  EXPECT_TRUE(r.sparse);
  EXPECT_NO_THROW(check_atom(h, r));
  EXPECT_EQ(h.nlinks(), 3 * 450 - 6 + 450 - 4);
}

TEST(BuilderLarge, SizesAreKnownBeforeAnythingIsBuilt)
{
  // exact mass counts from the options alone, in floating point (no overflow)
  EXPECT_EQ(estimate_size("parallelepiped", cells(30, 30, 30), 1).atom_masses, 29791.0);
  EXPECT_EQ(estimate_size("lego", cells(4, 2, 2), 1).atom_masses, 53.0);
  EXPECT_EQ(estimate_size("lego", cells(4, 2, 2), 24).written_masses, 24.0 * 53.0);
  for (const auto &name : atom_names()) {
    const AtomParams p = cells(3, 2, 5);
    EXPECT_EQ(estimate_size(name, p, 1).atom_masses, make_atom(name, p).nmasses()) << name;
  }
  const BuildSize huge = estimate_size("parallelepiped", cells(100000, 100000, 100000), 1);
  EXPECT_GT(huge.atom_masses, 1e15);
  // the builder's own limit, whatever the machine
  try {
    check_size(huge, std::numeric_limits<double>::infinity(), "parallelepiped");
    FAIL() << "not refused";
  } catch (const BuildError &e) {
    EXPECT_NE(std::string(e.what()).find("more than the builder's limit of 1000000 masses"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("it would need about"), std::string::npos) << e.what();
  }
  // the machine's memory: a 50^3 block (132,651 masses, ~1 GB) does not fit in 100 MB
  const BuildSize fifty = estimate_size("parallelepiped", cells(50, 50, 50), 1);
  try {
    check_size(fifty, 100e6, "parallelepiped --cells 50 50 50");
    FAIL() << "not refused";
  } catch (const BuildError &e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("132651 masses"), std::string::npos) << m;
    EXPECT_NE(m.find("GB of memory"), std::string::npos) << m;
    EXPECT_NE(m.find("more than the 100 MB available"), std::string::npos) << m;
  }
  EXPECT_NO_THROW(check_size(estimate_size("parallelepiped", cells(30, 30, 30), 1), 1e9, "30^3"));
  // the estimate is not below what was measured (30^3: 210 MB resident)
  EXPECT_GT(estimate_size("parallelepiped", cells(30, 30, 30), 1).bytes, 210e6);
  // the library refuses it too (make_atom), before allocating anything
  EXPECT_THROW(make_atom("parallelepiped", cells(100000, 100000, 100000)), BuildError);
}

TEST(BuilderLarge, TooLargeIsRefusedAtOnceWithTheMemoryItNeeds)
{
  const std::string dir = scratch_dir();
  std::string err;
  for (const std::vector<std::string> &args :
       {std::vector<std::string>{"parallelepiped", "--cells", "1000", "1000", "1000"},
        std::vector<std::string>{"lego", "--cells", "100", "100", "100"},
        std::vector<std::string>{"wall", "--of", "lego", "--rows", "1000000", "--columns", "1000000"},
        std::vector<std::string>{"column", "--blocks", "1000000"}}) {
    std::vector<std::string> a = args;
    a.push_back("-o");
    a.push_back(dir + "/x.data");
    EXPECT_EQ(cli(a, err), 1) << args[0];
    EXPECT_NE(err.find("it would need about"), std::string::npos) << err;
    EXPECT_NE(err.find("B of memory"), std::string::npos) << err;
  }
  EXPECT_EQ(listing(dir), "");
}

// ---- 2. files: whole or not at all -----------------------------------------------------------------

TEST(BuilderOutputs, CoeffsNamingTheDataFileIsRefused)
{
  const std::string dir = scratch_dir();
  const std::string out = dir + "/x.data";
  ASSERT_EQ(::mkdir((dir + "/sub").c_str(), 0755), 0);
  std::string err;
  // the file does not exist yet: the same canonical path, however it is spelled
  for (const std::string &coeffs : {out, dir + "/./x.data", dir + "/sub/../x.data", dir + "//x.data"}) {
    EXPECT_EQ(cli({"cube", "-o", out, "--coeffs", coeffs}, err), 1) << coeffs;
    EXPECT_NE(err.find("-o '" + out + "' and --coeffs '" + coeffs + "' name the same file"), std::string::npos) << err;
    EXPECT_EQ(listing(dir), "sub\n") << coeffs;
  }
  // relative spellings against an absolute one
  {
    char cwd[4096];
    ASSERT_NE(getcwd(cwd, sizeof(cwd)), nullptr);
    ASSERT_EQ(chdir(dir.c_str()), 0);
    EXPECT_EQ(cli({"cube", "-o", "x.data", "--coeffs", dir + "/x.data"}, err), 1);
    EXPECT_NE(err.find("name the same file"), std::string::npos) << err;
    EXPECT_EQ(cli({"cube", "-o", "sub/../x.data", "--coeffs", "./x.data"}, err), 1);
    EXPECT_NE(err.find("name the same file"), std::string::npos) << err;
    ASSERT_EQ(chdir(cwd), 0);
  }
  // existing files: through a symbolic link and a hard link, and the old data file is untouched
  const std::string old = "old data, not a LAMMPS file\n\x01\x02 binary too\n";
  spit(out, old);
  ASSERT_EQ(::symlink(out.c_str(), (dir + "/link.data").c_str()), 0);
  ASSERT_EQ(::link(out.c_str(), (dir + "/hard.data").c_str()), 0);
  for (const std::string &coeffs : {out, dir + "/link.data", dir + "/hard.data"}) {
    EXPECT_EQ(cli({"cube", "-o", out, "--coeffs", coeffs}, err), 1) << coeffs;
    EXPECT_NE(err.find("name the same file"), std::string::npos) << err;
    EXPECT_EQ(slurp(out), old);
  }
  EXPECT_EQ(listing(dir), "hard.data\nlink.data\nsub\nx.data\n");
  // the library's writer refuses it too
  EXPECT_THROW(write_files_atomically({{"-o", out, "a"}, {"--coeffs", dir + "/sub/../x.data", "b"}}), BuildError);
  EXPECT_EQ(slurp(out), old);
}

TEST(BuilderOutputs, FailureLeavesAnOlderDataFileByteIdentical)
{
  const std::string dir = scratch_dir();
  const std::string out = dir + "/keep.data", coeffs = dir + "/keep.data.coeffs";
  const std::string old = std::string("LAMMPS data file written before\n\0 with a NUL\n", 44);
  const std::string old_coeffs = "old coeffs\n";
  ASSERT_EQ(::mkdir((dir + "/adir").c_str(), 0755), 0);
  ASSERT_EQ(::symlink((dir + "/nowhere").c_str(), (dir + "/dangling").c_str()), 0);
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      // bad --coeffs paths (the data file could have been written: it is not)
      {{"cube", "-o", out, "--coeffs", dir + "/adir"}, "(--coeffs): it names a folder"},
      {{"cube", "-o", out, "--coeffs", dir + "/adir/"}, "(--coeffs): it names a folder"},
      {{"cube", "-o", out, "--coeffs", dir + "/missing/c"}, "(--coeffs): its folder '" + dir + "/missing' does not exist"},
      {{"cube", "-o", out, "--coeffs", out + "/c"}, "(--coeffs): '" + out + "' is not a folder"},
      {{"cube", "-o", out, "--coeffs", "/dev/null"}, "(--coeffs): it exists and is not a regular file"},
      {{"cube", "-o", out, "--coeffs", dir + "/dangling"}, "(--coeffs): it is a symbolic link to nothing"},
      {{"cube", "-o", out, "--coeffs", ""}, "--coeffs needs a file name, got ''"},
      // failures of the build itself
      {{"cube", "-o", out, "--prestress", "0"}, "cube is not rigid"},
      {{"parallelepiped", "--cells", "8", "8", "8", "--prestress", "0", "-o", out}, "not rigid"},
      {{"cube", "-o", out, "--spacing", "nan"}, "--spacing needs a number"},
      {{"parallelepiped", "--cells", "1000", "1000", "1000", "-o", out}, "it would need about"},
      {{"cube", "-o", out, "--rows", "2"}, "--rows does not apply to cube"},
      {{"cube", "-o", out, "--coeffs", out}, "name the same file"},
  };
  for (const Case &c : cases) {
    spit(out, old);
    spit(coeffs, old_coeffs);
    std::string err;
    EXPECT_EQ(cli(c.args, err), 1) << c.message;
    EXPECT_NE(err.find(c.message), std::string::npos) << "expected '" << c.message << "' in: " << err;
    EXPECT_EQ(slurp(out), old) << c.message;
    EXPECT_EQ(slurp(coeffs), old_coeffs) << c.message;
    // nothing else in the folder: no temporary, no backup
    EXPECT_EQ(listing(dir), "adir\ndangling\nkeep.data\nkeep.data.coeffs\n") << c.message;
  }
  // and a good build replaces both, leaving nothing else behind
  std::string err;
  ASSERT_EQ(cli({"cube", "-o", out, "--quiet"}, err), 0) << err;
  EXPECT_NE(slurp(out).find("8 atoms"), std::string::npos);
  EXPECT_NE(slurp(coeffs).find("cb_masses equal 8"), std::string::npos);
  EXPECT_EQ(listing(dir), "adir\ndangling\nkeep.data\nkeep.data.coeffs\n");
}

TEST(BuilderOutputs, SymbolicLinkedOutputKeepsItsLink)
{
  // an output that is a symbolic link: the file it points to is replaced, the link stays
  const std::string dir = scratch_dir();
  ASSERT_EQ(::mkdir((dir + "/real").c_str(), 0755), 0);
  spit(dir + "/real/x.data", "old\n");
  ASSERT_EQ(::symlink("real/x.data", (dir + "/x.data").c_str()), 0);
  std::string err;
  ASSERT_EQ(cli({"cube", "-o", dir + "/x.data", "--coeffs", dir + "/x.coeffs", "--quiet"}, err), 0) << err;
  struct stat st;
  ASSERT_EQ(::lstat((dir + "/x.data").c_str(), &st), 0);
  EXPECT_TRUE(S_ISLNK(st.st_mode));
  EXPECT_NE(slurp(dir + "/real/x.data").find("8 atoms"), std::string::npos);
  EXPECT_EQ(listing(dir + "/real"), "x.data\n");
}

// ---- 3. options that do not apply -----------------------------------------------------------------

TEST(BuilderOptions, OptionsThatDoNotApplyAreErrors)
{
  const std::string dir = scratch_dir();
  const std::string out = dir + "/x.data";
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"cube", "--cells", "2", "2", "2"}, "--cells does not apply to cube (it is for parallelepiped, lego and wedge"},
      {{"helix", "--cells", "2", "2", "2"}, "--cells does not apply to helix"},
      {{"wall", "--of", "hexa", "--cells", "2", "2", "2"}, "--cells does not apply to wall --of triple-hexagonal"},
      {{"column", "--cells", "2", "2", "2"}, "--cells does not apply to column"},
      {{"lego", "--masses", "10"}, "--masses does not apply to lego (it is for helix"},
      {{"wall", "--masses", "10"}, "--masses does not apply to wall --of lego"},
      {{"slat", "--prestress", "0.01"}, "--prestress does not apply to slat (it is for atoms with prestressed links"},
      {{"wall", "--of", "slat", "--prestress", "0"}, "--prestress does not apply to wall --of slat"},
      {{"cube", "--blocks", "2"}, "--blocks does not apply to cube (it is for column)"},
      {{"wall", "--blocks", "2"}, "--blocks does not apply to wall --of lego (it is for column)"},
      {{"cube", "--rows", "2"}, "--rows does not apply to cube (it is for wall)"},
      {{"column", "--columns", "2"}, "--columns does not apply to column (it is for wall)"},
      {{"lego", "--of", "cube"}, "--of does not apply to lego (it is for wall"},
      {{"column", "--of", "lego"}, "--of does not apply to column (it is for wall; a column is made of triple-hexagonal atoms)"},
      {{"column", "--stagger"}, "--stagger does not apply to column (it is for wall)"},
      {{"cube", "--format", "molecule", "--margin", "0.1"}, "--margin does not apply to --format molecule"},
      {{"cube", "--format", "molecule", "--extra-bonds", "4"}, "--extra-bonds does not apply to --format molecule"},
      {{"cube", "--format", "molecule", "--extra-specials", "4"}, "--extra-specials does not apply to --format molecule"},
      {{"cube", "--diameter", "0.01"}, "--diameter does not apply to --format data (it is for molecule files"},
      {{"cube", "--rows", "2", "--rows", "3"}, "--rows is given twice"},
      {{"cube", "-o", out, "--output", out + "2"}, "-o (--output) is given twice"},
      {{"cube", "--quiet", "--quiet"}, "--quiet is given twice"},
  };
  for (const Case &c : cases) {
    std::vector<std::string> args = c.args;
    if (std::find(args.begin(), args.end(), "-o") == args.end()) {
      args.push_back("-o");
      args.push_back(out);
    }
    std::string err;
    EXPECT_EQ(cli(args, err), 1) << c.message;
    EXPECT_NE(err.find("cement-build: error: " + c.message), std::string::npos)
        << "expected '" << c.message << "' in: " << err;
  }
  EXPECT_EQ(listing(dir), "");
  // and the ones that do apply are accepted
  std::string err;
  for (const std::vector<std::string> &args :
       {std::vector<std::string>{"wall", "--of", "lego", "--cells", "2", "2", "1", "--rows", "1", "--columns", "2"},
        std::vector<std::string>{"wall", "--of", "helix", "--masses", "10", "--rows", "1", "--columns", "1"},
        std::vector<std::string>{"column", "--blocks", "2", "--gap", "0.001", "--prestress", "0.03"},
        std::vector<std::string>{"cube", "--format", "molecule", "--diameter", "0.01", "--gap", "0"},
        std::vector<std::string>{"slat", "--margin", "0.1", "--extra-bonds", "0", "--extra-specials", "10"}}) {
    std::vector<std::string> a = args;
    a.insert(a.end(), {"-o", out, "--quiet"});
    EXPECT_EQ(cli(a, err), 0) << args[0] << ": " << err;
  }
}

// ---- 4. numbers: not a number, or out of range (with the range) -----------------------------------

TEST(BuilderOptions, NumbersOutOfRangeAreNotCalledNotNumbers)
{
  const std::string dir = scratch_dir();
  const std::string out = dir + "/x.data";
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      // integers: not integers
      {{"wall", "--rows", "2.5"}, "--rows needs an integer, got '2.5'"},
      {{"wall", "--rows", "two"}, "--rows needs an integer, got 'two'"},
      {{"wall", "--rows", ""}, "--rows needs an integer, got ''"},
      {{"wall", "--rows", "1e3"}, "--rows needs an integer, got '1e3'"},
      {{"wall", "--rows", "0x10"}, "--rows needs an integer, got '0x10'"},
      {{"wall", "--rows", " 3"}, "--rows needs an integer, got ' 3'"},
      {{"parallelepiped", "--cells", "4", "2", "x"}, "--cells NZ needs an integer, got 'x'"},
      {{"parallelepiped", "--cells", "4", "2", "-o", out}, "--cells NZ needs an integer, got '-o'"},
      {{"-o", out, "parallelepiped", "--cells", "4", "2"}, "--cells needs 3 integers NX NY NZ, got 2"},
      // integers: out of range, with the range
      {{"wall", "--rows", "99999999999999999999999"}, "--rows 99999999999999999999999 is out of range (allowed range 1 to 1000000)"},
      {{"wall", "--rows", "2147483648"}, "--rows 2147483648 is out of range (allowed range 1 to 1000000)"},
      {{"wall", "--columns", "-3"}, "--columns -3 is out of range (allowed range 1 to 1000000)"},
      {{"wall", "--columns", "0"}, "--columns 0 is out of range (allowed range 1 to 1000000)"},
      {{"parallelepiped", "--cells", "4", "2", "0"}, "--cells NZ 0 is out of range (allowed range 1 to 100000)"},
      {{"parallelepiped", "--cells", "100001", "1", "1"}, "--cells NX 100001 is out of range (allowed range 1 to 100000)"},
      {{"helix", "--masses", "4"}, "--masses 4 is out of range (allowed range 5 to 450)"},
      {{"helix", "--masses", "451"}, "--masses 451 is out of range (allowed range 5 to 450)"},
      {{"column", "--blocks", "-1"}, "--blocks -1 is out of range (allowed range 1 to 1000000)"},
      {{"cube", "--cement-types", "101"}, "--cement-types 101 is out of range (allowed range 0 to 100)"},
      {{"cube", "--extra-bonds", "-1"}, "--extra-bonds -1 is out of range (allowed range 0 to 1000)"},
      {{"cube", "--extra-specials", "1001"}, "--extra-specials 1001 is out of range (allowed range 0 to 1000)"},
      // reals: not numbers
      {{"cube", "--spacing", "nan"}, "--spacing needs a number, got 'nan'"},
      {{"cube", "--mass", "NaN"}, "--mass needs a number, got 'NaN'"},
      {{"cube", "--k", "5N"}, "--k needs a number, got '5N'"},
      {{"cube", "--gamma", ""}, "--gamma needs a number, got ''"},
      {{"wall", "--gap", "a bit"}, "--gap needs a number, got 'a bit'"},
      // reals: out of range (inf, overflow, negative, zero, underflow), with the range
      {{"cube", "--spacing", "inf"}, "--spacing inf is out of range (allowed range 1e-09 to 1e+06 m)"},
      {{"cube", "--spacing", "1e400"}, "--spacing 1e400 is out of range (allowed range 1e-09 to 1e+06 m)"},
      {{"cube", "--spacing", "1e-400"}, "--spacing 1e-400 is out of range (allowed range 1e-09 to 1e+06 m)"},
      {{"cube", "--spacing", "0"}, "--spacing 0 is out of range"},
      {{"cube", "--mass", "-1"}, "--mass -1 is out of range (allowed range 1e-30 to 1e+30 kg)"},
      {{"cube", "--mass", "-inf"}, "--mass -inf is out of range"},
      {{"cube", "--k", "0"}, "--k 0 is out of range (allowed range 1e-30 to 1e+30 N/m)"},
      {{"cube", "--k", "1e31"}, "--k 1e31 is out of range"},
      {{"cube", "--gamma", "-0.1"}, "--gamma -0.1 is out of range (allowed range 0 to 1e+30 N s/m)"},
      {{"cube", "--gamma", "inf"}, "--gamma inf is out of range"},
      {{"cube", "--prestress", "-0.01"}, "--prestress -0.01 is out of range (allowed range 0 to 0.5, 0.5 excluded"},
      {{"cube", "--prestress", "0.5"}, "--prestress 0.5 is out of range (allowed range 0 to 0.5, 0.5 excluded"},
      {{"cube", "--prestress", "inf"}, "--prestress inf is out of range"},
      {{"wall", "--gap", "-1e-9"}, "--gap -1e-9 is out of range (allowed range 0 to 0.2; i.e. up to 10 link lengths"},
      {{"wall", "--gap", "0.3"}, "--gap 0.3 is out of range (allowed range 0 to 0.2"},
      {{"wall", "--spacing", "1", "--gap", "11"}, "--gap 11 is out of range (allowed range 0 to 10"},
      {{"wall", "--spacing", "1e-5"}, "--gap 0.002 (the default) is out of range (allowed range 0 to 0.0001"},
      {{"cube", "--margin", "0"}, "--margin 0 is out of range (allowed range 0 to 20, 0 excluded"},
      {{"cube", "--margin", "-1"}, "--margin -1 is out of range"},
      {{"cube", "--margin", "1e400"}, "--margin 1e400 is out of range"},
      {{"cube", "--format", "molecule", "--diameter", "-0.01"}, "--diameter -0.01 is out of range (allowed range 0 to 0.2, 0 excluded"},
      {{"cube", "--format", "molecule", "--diameter", "nan"}, "--diameter needs a number, got 'nan'"},
  };
  for (const Case &c : cases) {
    std::vector<std::string> args = c.args;
    if (std::find(args.begin(), args.end(), "-o") == args.end()) {
      args.push_back("-o");
      args.push_back(out);
    }
    std::string err;
    EXPECT_EQ(cli(args, err), 1) << c.message;
    EXPECT_NE(err.find("cement-build: error: " + c.message), std::string::npos)
        << "expected '" << c.message << "' in: " << err;
    EXPECT_EQ(err.find("needs an integer, got '2147483648'"), std::string::npos);
  }
  EXPECT_EQ(listing(dir), "");
  // the ends of the ranges are accepted
  std::string err;
  for (const std::vector<std::string> &args :
       {std::vector<std::string>{"helix", "--masses", "5"}, std::vector<std::string>{"cube", "--prestress", "0.49"},
        std::vector<std::string>{"cube", "--gamma", "0", "--cement-types", "0", "--extra-bonds", "0"},
        std::vector<std::string>{"wall", "--gap", "0.19", "--rows", "1", "--columns", "1"},
        std::vector<std::string>{"cube", "--spacing", "1e-9", "--k", "1e30", "--mass", "1e-30"}}) {
    std::vector<std::string> a = args;
    a.insert(a.end(), {"-o", out, "--quiet"});
    EXPECT_EQ(cli(a, err), 0) << args[0] << " " << args[1] << ": " << err;
  }
}

TEST(BuilderOptions, HelpIsTrue)
{
  std::ostringstream o, e;
  ASSERT_EQ(run_cli({"--help"}, o, e), 0);
  const std::string h = o.str();
  // every option the parser knows is in the help, with the ranges enforced above
  for (const char *opt : {"--output", "--format", "--coeffs", "--spacing", "--mass", "--k ", "--gamma",
                          "--prestress", "--cells", "--masses", "--blocks", "--rows", "--columns", "--of",
                          "--gap", "--stagger", "--cement-types", "--extra-bonds", "--extra-specials",
                          "--margin", "--hybrid", "--diameter", "--quiet", "--help"})
    EXPECT_NE(h.find(opt), std::string::npos) << opt;
  for (const char *range : {"5 to 450", "0 to 0.5 (0.5 excluded)", "1 to 100000 each", "0 to 100",
                            "1e-9 to 1e6", "at most 1e6 masses", "does not apply"})
    EXPECT_NE(h.find(range), std::string::npos) << range;
}

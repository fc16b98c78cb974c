/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement test fixture and the MPI-aware GoogleTest main().
------------------------------------------------------------------------- */

#include "cement_test.h"

#include "comm.h"
#include "exceptions.h"
#include "input.h"
#include "library.h"
#include "variable.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

using namespace LAMMPS_NS;

namespace CementTest {

LAMMPS *make_lammps(MPI_Comm comm, bool load_plugin)
{
  const bool verbose = std::getenv("CEMENT_TEST_VERBOSE") != nullptr;
  LAMMPS::argv args = {"cement_test", "-log", "none", "-nocite", "-echo", verbose ? "screen" : "none"};
  if (!verbose) {
    args.emplace_back("-screen");
    args.emplace_back("none");
  }
  auto *lmp = new LAMMPS(args, comm);
  if (load_plugin) command(lmp, std::string("plugin load ") + CEMENT_PLUGIN);
  return lmp;
}

void command(LAMMPS *lmp, const std::string &line)
{
  lmp->input->one(line);
}

void commands(LAMMPS *lmp, const std::string &block)
{
  std::istringstream in(block);
  std::string line;
  while (std::getline(in, line)) {
    const auto start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line[start] == '#') continue;
    lmp->input->one(line);
  }
}

double equal(LAMMPS *lmp, const std::string &formula)
{
  return lmp->input->variable->compute_equal(formula);
}

std::string error_of(LAMMPS *lmp, const std::string &block)
{
  try {
    commands(lmp, block);
  } catch (LAMMPSAbortException &e) {
    return e.what();
  } catch (LAMMPSException &e) {
    return e.what();
  }
  return "";
}

std::vector<double> gather(LAMMPS *lmp, const char *name, int count)
{
  const auto natoms = static_cast<int>(lammps_get_natoms(lmp));
  std::vector<double> data(static_cast<size_t>(natoms) * count);
  lammps_gather_atoms(lmp, const_cast<char *>(name), 1, count, data.data());
  return data;
}

SceneResult run_scene(MPI_Comm comm, const std::string &block,
                      const std::vector<std::string> &formulas)
{
  auto *lmp = make_lammps(comm);
  commands(lmp, block);
  SceneResult r;
  r.nprocs = lmp->comm->nprocs;
  r.x = gather(lmp, "x");
  for (const auto &f : formulas) r.values.push_back(equal(lmp, f));
  delete lmp;
  return r;
}

void run_serial_then_parallel(const std::string &block, const std::vector<std::string> &formulas,
                              SceneResult &serial, SceneResult &parallel)
{
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me == 0) serial = run_scene(MPI_COMM_SELF, block, formulas);
  MPI_Barrier(MPI_COMM_WORLD);
  parallel = run_scene(MPI_COMM_WORLD, block, formulas);
}

double max_abs_diff(const std::vector<double> &a, const std::vector<double> &b)
{
  if (a.size() != b.size()) return std::numeric_limits<double>::infinity();
  double m = 0.0;
  for (size_t i = 0; i < a.size(); ++i) m = std::max(m, std::fabs(a[i] - b[i]));
  return m;
}

std::vector<std::vector<double>> read_dump_local(const std::string &file)
{
  std::vector<std::vector<double>> rows;
  std::ifstream in(file);
  std::string line;
  bool body = false;
  while (std::getline(in, line)) {
    if (line.rfind("ITEM:", 0) == 0) {
      body = line.rfind("ITEM: ENTRIES", 0) == 0;
      continue;
    }
    if (!body) continue;
    std::istringstream ss(line);
    std::vector<double> row;
    double value;
    while (ss >> value) row.push_back(value);
    rows.push_back(row);
  }
  return rows;
}

std::string num(double x)
{
  char buf[64];
  snprintf(buf, sizeof(buf), "%.17g", x);
  return buf;
}

std::string source_path(const std::string &rel)
{
  return std::string(CEMENT_SOURCE_DIR) + "/" + rel;
}

std::string two_type_block(const std::string &newton)
{
  return "units si\n"
         "atom_style atomic\n"
         "atom_modify map array\n"
         "comm_modify vel yes\n"
         "newton " + newton + "\n"
         "boundary p p p\n"
         "lattice sc 1.0\n"
         "region box block 0 6 0 6 0 6\n"
         "create_box 2 box\n"
         "region blk block 0 6 0 6 0 6\n"
         "create_atoms 1 region blk\n"
         "set type 1 type/fraction 2 0.4 1234\n"
         "displace_atoms all random 0.1 0.1 0.1 4321 units box\n"
         "mass 1 1.0\n"
         "mass 2 2.0\n";
}

std::string pressed_friction_block()
{
  return "units si\natom_style bond\natom_modify map array\nboundary p p p\ncomm_modify vel yes\n"
         "lattice sc 1.0\nregion box block 0 6 0 6 0 6\n"
         "create_box 2 box bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 12\n"
         "create_atoms 1 box\nregion half block 3 6 INF INF INF INF\nset region half type 2\n"
         "mass * 1.0\npair_style bumper 1.2\n"
         "pair_coeff 1 1 500 1.05 0.5 kt 300 gamma_t 0.3 mu_s 0.5 mu_d 0.4\n"
         "pair_coeff 2 2 300 1.1 0.0\npair_coeff 1 2 400 1.08 0.2\nbond_style viscoelastic\n"
         "bond_coeff 1 500 1.0 0.5\nspecial_bonds lj/coul 0 1 1\n"
         "region corner block -0.1 2.1 -0.1 2.1 -0.1 2.1 units box\ngroup corner region corner\n"
         "create_bonds many corner corner 1 0.99 1.01\n"
         "displace_atoms all random 0.02 0.02 0.02 1234 units box\n"
         "velocity all create 1e20 4928 loop geom\nfix 1 all nve\ntimestep 1e-3\n"
         "neighbor 0.3 bin\nthermo 0\n";
}

std::vector<BlockRuns> block_on_one_and_two_ranks(const std::string &scene,
                                                  const std::vector<std::string> &formulas)
{
  int me, np;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm_size(MPI_COMM_WORLD, &np);
  EXPECT_EQ(np, 2) << "run this test with mpirun -np 2";
  if (np != 2) return {};
  std::vector<BlockRuns> runs;
  for (const char *newton : {"on", "off"}) {
    BlockRuns r;
    r.newton = newton;
    run_serial_then_parallel(two_type_block(newton) + scene, formulas, r.serial, r.parallel);
    if (me == 0) {
      EXPECT_EQ(r.serial.nprocs, 1);
      EXPECT_EQ(r.parallel.nprocs, 2);
      EXPECT_EQ(r.serial.x.size(), 216u * 3) << "newton " << newton;
      EXPECT_LT(max_abs_diff(r.serial.x, r.parallel.x), 1e-10) << "newton " << newton;
    }
    runs.push_back(r);
  }
  return runs;
}

std::string scene_out(const std::string &tag)
{
  return std::string(CEMENT_BINARY_DIR) + "/tests/scenes_out/" + tag;
}

LAMMPS_NS::LAMMPS *run_input_scene(const std::string &script, const std::string &tag,
                                   const std::string &presets)
{
  auto *lmp = make_lammps();
  command(lmp, "variable frames index 0");
  command(lmp, "variable out index " + scene_out(tag));
  command(lmp, std::string("variable builder index ") + CEMENT_BINARY_DIR + "/cement-build");
  commands(lmp, presets);
  command(lmp, "variable inputs index " + source_path("inputs"));
  command(lmp, "include " + source_path(script));
  return lmp;
}

int run_lmp(const std::string &input, std::string &output, const std::string &extra_env, int nprocs)
{
  char tmpl[] = "/tmp/cement_test_XXXXXX";
  const int fd = mkstemp(tmpl);
  if (fd < 0) return -1;
  FILE *fp = fdopen(fd, "w");
  fputs(input.c_str(), fp);
  fclose(fp);
  std::string cmd;
  // this test process is an MPI singleton: the PMIx/Open MPI variables it was given would make
  // a child mpirun believe it is part of this job (it then starts nothing); keep only ours
  if (nprocs > 1)
    cmd = "for v in $(env | cut -d= -f1 | grep -E '^(PMIX_|OMPI_)' | grep -vE "
          "'^OMPI_(ALLOW_RUN_AS_ROOT|ALLOW_RUN_AS_ROOT_CONFIRM|MCA_rmaps_base_oversubscribe)$'); "
          "do unset $v; done; ";
  cmd += extra_env + " ";
  if (nprocs > 1) cmd += "mpirun -np " + std::to_string(nprocs) + " ";
  cmd += std::string(LMP_EXECUTABLE) + " -nocite -log none -in " + tmpl + " 2>&1";
  FILE *pipe = popen(cmd.c_str(), "r");
  output.clear();
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) output.append(buf.data(), n);
  const int status = pclose(pipe);
  std::remove(tmpl);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/* ---------------------------------------------------------------------- */

bool patch_double(const std::string &file, double from, double to)
{
  std::FILE *fp = std::fopen(file.c_str(), "r+b");
  if (!fp) return false;
  std::string data;
  char buf[4096];
  for (size_t n; (n = std::fread(buf, 1, sizeof(buf), fp)) > 0;) data.append(buf, n);
  const auto at = data.find(std::string(reinterpret_cast<const char *>(&from), sizeof(double)));
  const bool found = at != std::string::npos;
  if (found) {
    std::fseek(fp, static_cast<long>(at), SEEK_SET);
    std::fwrite(&to, sizeof(double), 1, fp);
  }
  std::fclose(fp);
  return found;
}

}    // namespace CementTest

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  // only rank 0 reports, as LAMMPS's own MPI tests do
  if (me != 0) {
    auto &listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  const int rv = RUN_ALL_TESTS();
  int any = rv, all = 0;
  MPI_Allreduce(&any, &all, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return all;
}

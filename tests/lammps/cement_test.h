/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement test fixture: a LAMMPS instance with the CEMENT plugin
   loaded, driven through the C++ library interface, in the spirit of
   LAMMPS's own unittest/testing/core.h.
------------------------------------------------------------------------- */

#ifndef CEMENT_TEST_H
#define CEMENT_TEST_H

#include "lammps.h"

#include "gtest/gtest.h"

#include <mpi.h>
#include <string>
#include <vector>

namespace CementTest {

// A LAMMPS instance on `comm` with the plugin loaded (unless load_plugin is false);
// output goes nowhere unless CEMENT_TEST_VERBOSE is set in the environment.
LAMMPS_NS::LAMMPS *make_lammps(MPI_Comm comm = MPI_COMM_WORLD, bool load_plugin = true);

// Run one command, or a block of commands one per line ('#' comments and blank lines allowed).
void command(LAMMPS_NS::LAMMPS *lmp, const std::string &line);
void commands(LAMMPS_NS::LAMMPS *lmp, const std::string &block);

// Evaluate an equal-style formula, e.g. "pe", "c_broken", "v_x".
double equal(LAMMPS_NS::LAMMPS *lmp, const std::string &formula);

// Run the block and return the LAMMPS error message it raised ("" if none).
std::string error_of(LAMMPS_NS::LAMMPS *lmp, const std::string &block);

// Per-atom quantity ("x", "v", "f") of every atom, ordered by atom ID, on every rank.
std::vector<double> gather(LAMMPS_NS::LAMMPS *lmp, const char *name, int count = 3);

// Run the lmp executable (with the plugin path set) on an input text; returns its exit code
// and fills `output` with what it printed.
int run_lmp(const std::string &input, std::string &output, const std::string &extra_env = "",
            int nprocs = 1);

// One run of a scene: the processor count, the positions of all atoms (ordered by ID) and the
// values of the requested equal-style formulas at the end.
struct SceneResult {
  int nprocs = 0;
  std::vector<double> x;
  std::vector<double> values;
};
SceneResult run_scene(MPI_Comm comm, const std::string &block,
                      const std::vector<std::string> &formulas = {});

// The 1-vs-N-ranks check of every MPI test: the scene on rank 0 alone (MPI_COMM_SELF), then on
// all ranks. `serial` is filled on rank 0 only; the two LAMMPS instances never coexist.
void run_serial_then_parallel(const std::string &block, const std::vector<std::string> &formulas,
                              SceneResult &serial, SceneResult &parallel);

// The block of the pair styles' MPI tests: a jiggled 6x6x6 simple-cubic block of masses of two
// types (2 of 5 type 2; masses 1 and 2), periodic so that pairs also cross the boundaries, with
// ghost velocities and the given newton setting ("on" or "off"); the caller adds the pair
// style, the velocities and the run.
std::string two_type_block(const std::string &newton);

// A pressed periodic 6x6x6 block of unit masses on a unit lattice (atom_style bond, every mass
// within the bumpers' threshold of its six neighbours; friction on the type 1 pairs, type 2 on
// the half x > 3, a bonded corner whose pairs special_bonds masks), displaced and moving at
// random, with nve; the caller adds `newton` before it and the runs after it. The restart
// tests of the friction's history on 1 and 2 ranks.
std::string pressed_friction_block();

// The 1-vs-2-ranks check of that block, for newton on and off: two_type_block(newton) + `scene`
// run on rank 0 alone, then on both ranks (run_serial_then_parallel). On rank 0 it expects 1
// and 2 processors and the same positions of the 216 atoms to 1e-10; the caller checks the
// values of `formulas`. Call on both ranks of a 2-rank world; the runs are filled on rank 0.
struct BlockRuns {
  std::string newton;
  SceneResult serial, parallel;
};
std::vector<BlockRuns> block_on_one_and_two_ranks(const std::string &scene,
                                                  const std::vector<std::string> &formulas);

// Largest |a_i - b_i| (infinite if the sizes differ).
double max_abs_diff(const std::vector<double> &a, const std::vector<double> &b);

// The entries of a `dump local` file, one row of numbers per entry, all snapshots in order.
std::vector<std::vector<double>> read_dump_local(const std::string &file);

// Overwrite the first stored double equal to `from` in a (restart) file with `to`; false if no
// such double is there (the tests that corrupt one coefficient of a restart file).
bool patch_double(const std::string &file, double from, double to);

// A number written in full precision (%.17g) for an input line.
std::string num(double x);

// Path of a file in the source tree, e.g. source_path("potentials/cement.fig11").
std::string source_path(const std::string &rel);

// The folder a scene run by the tests writes into: <build>/tests/scenes_out/TAG.
std::string scene_out(const std::string &tag);

// A LAMMPS instance that has run the scene `script` of the source tree (e.g. "inputs/column.in")
// as the tests run the scenes: no frames, its files in scene_out(tag), this build's cement-build,
// ${inputs} the source tree's inputs/, and `presets` (commands, e.g. 'variable dt index 1e-4')
// before the script. The caller reads the outcomes and deletes the instance.
LAMMPS_NS::LAMMPS *run_input_scene(const std::string &script, const std::string &tag,
                                   const std::string &presets = "");

class LammpsTest : public ::testing::Test {
 protected:
  LAMMPS_NS::LAMMPS *lmp = nullptr;
  void SetUp() override { lmp = make_lammps(); }
  void TearDown() override
  {
    delete lmp;
    lmp = nullptr;
  }
  void command(const std::string &line) { CementTest::command(lmp, line); }
  void commands(const std::string &block) { CementTest::commands(lmp, block); }
  double equal(const std::string &formula) { return CementTest::equal(lmp, formula); }
  std::string error_of(const std::string &block) { return CementTest::error_of(lmp, block); }
  // a fresh instance (after an error the old one is not trusted)
  void restart_instance()
  {
    delete lmp;
    lmp = make_lammps();
  }
};

}    // namespace CementTest

#endif

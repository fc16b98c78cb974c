/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// The bad-input suite, 2-rank part: the cases of tests/bad_input/*.cases with
// `ranks: 2`, each in a LAMMPS instance on both ranks of MPI_COMM_WORLD (the serial ones are in
// test_bad_input.cpp). Format and assertions: bad_input_runner.h, tests/bad_input/README.md.
#include "bad_input_runner.h"

using namespace BadInput;

namespace {

std::vector<Case> parallel_cases()
{
  env_setup();
  static const std::vector<Case> all = load_cases();
  std::vector<Case> out;
  for (const auto &c : all)
    if (c.ranks == 2 && c.command.empty()) out.push_back(c);
  return out;
}

}    // namespace

TEST(BadInputSuite, RunsOnTwoRanks)
{
  int nprocs = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  EXPECT_EQ(nprocs, 2) << "the ranks: 2 cases must run on 2 MPI ranks";
}

class BadInputCase2 : public ::testing::TestWithParam<Case> {};

TEST_P(BadInputCase2, RaisesAClearErrorOnBothRanks)
{
  run_lammps_case(GetParam(), MPI_COMM_WORLD);
}

GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(BadInputCase2);
INSTANTIATE_TEST_SUITE_P(Cases, BadInputCase2, ::testing::ValuesIn(parallel_cases()),
                         [](const ::testing::TestParamInfo<Case> &info) {
                           static const auto names = test_names(parallel_cases());
                           return names[info.index];
                         });

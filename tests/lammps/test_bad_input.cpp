/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// The bad-input suite, serial part: every case of tests/bad_input/*.cases without
// `ranks: 2` (those run in mpi_bad_input.cpp), LAMMPS cases and builder cases (`command:`).
// Each LAMMPS case runs in a fresh instance in a fresh temporary folder (its working directory),
// with the index variable CASES = tests/bad_input; a case may write files there and corrupt them
// with `shell sh ${CASES}/setups/corrupt.sh ...`, or have a header line `prepare: SHELL` run
// there before its script. The format and what is asserted: bad_input_runner.h (its head) and
// tests/bad_input/README.md.
//   Run one case:   lammps_test_bad_input --gtest_filter='*bond_coeff_zones_k1_nan*'
//   List them:      lammps_test_bad_input --gtest_list_tests
#include "bad_input_runner.h"

#include <set>

using namespace BadInput;

namespace {

const std::vector<Case> &all_cases()
{
  static const std::vector<Case> cases = load_cases();
  return cases;
}

std::vector<Case> serial_cases()
{
  env_setup();
  std::vector<Case> out;
  for (const auto &c : all_cases())
    if (c.ranks == 1) out.push_back(c);
  return out;
}

}    // namespace

// the case files themselves: parseable, unique names, enough of them
TEST(BadInputSuite, CaseFilesParse)
{
  std::vector<std::string> problems;
  load_cases(&problems);
  for (const auto &p : problems) ADD_FAILURE() << p;
}

TEST(BadInputSuite, CaseNamesAreUnique)
{
  std::map<std::string, std::string> first;    // sanitized name -> where
  for (const auto &c : all_cases()) {
    const std::string key = sanitize(c.name);
    auto it = first.find(key);
    if (it != first.end())
      ADD_FAILURE() << "case name '" << c.name << "' at " << c.where() << " is also at "
                    << it->second << " (names are compared as test names: letters and digits)";
    else
      first[key] = c.where();
  }
}

TEST(BadInputSuite, AtLeast200Cases)
{
  std::map<std::string, int> per_file;
  int serial = 0, parallel = 0, builder = 0;
  for (const auto &c : all_cases()) {
    per_file[c.file]++;
    if (!c.command.empty()) builder++;
    else if (c.ranks == 2) parallel++;
    else serial++;
  }
  std::string summary;
  for (const auto &[f, n] : per_file) summary += " " + f + "=" + std::to_string(n);
  printf("bad-input cases: %zu (serial LAMMPS %d, 2-rank %d, builder %d):%s\n", all_cases().size(),
         serial, parallel, builder, summary.c_str());
  EXPECT_GE(all_cases().size(), 200u) << summary;
}

class BadInputCase : public ::testing::TestWithParam<Case> {};

TEST_P(BadInputCase, RaisesAClearError)
{
  const Case &c = GetParam();
  if (!c.command.empty())
    run_builder_case(c);
  else
    run_lammps_case(c, MPI_COMM_WORLD);
}

GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(BadInputCase);
INSTANTIATE_TEST_SUITE_P(Cases, BadInputCase, ::testing::ValuesIn(serial_cases()),
                         [](const ::testing::TestParamInfo<Case> &info) {
                           static const auto names = test_names(serial_cases());
                           return names[info.index];
                         });

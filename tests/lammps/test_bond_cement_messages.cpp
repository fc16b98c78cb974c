/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// The warnings of bond_style cement that a new user needs: a separated state of mode stateless
// read into mode irreversible, and bonds broken during minimize; and the hybrid sub-styles it
// mixes with, named at bond_style (the errors themselves are in tests/bad_input).
#include "cement_test.h"

#include "gmock/gmock.h"

#include <filesystem>
#include <string>

#include <unistd.h>

using namespace CementTest;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

// two unit masses r apart on the x axis, bonded by a 4-zone cement of rest length 1 m
// (r1 = 1.2 m, r2 = 1.22 m) in `mode`
std::string pair_of_masses(double r, const std::string &mode)
{
  return "units si\n"
         "atom_style bond\n"
         "atom_modify map array\n"
         "boundary f f f\n"
         "region box block -3 3 -2 2 -2 2\n"
         "create_box 1 box bond/types 1 extra/bond/per/atom 1 extra/special/per/atom 1\n"
         "mass 1 1.0\n"
         "create_atoms 1 single 0 0 0\n"
         "create_atoms 1 single " +
      num(r) +
      " 0 0\n"
      "pair_style zero 1.0\n"
      "pair_coeff * *\n"
      "bond_style cement mode " +
      mode +
      "\n"
      "bond_coeff 1 zones 500 500 500 1.0 0.2 0.02\n"
      "create_bonds single/bond 1 1 2\n"
      "compute brk all cement/breaks\n"
      "thermo_style custom step pe c_brk[1]\n";
}

}    // namespace

TEST(BondCementMessages, SeparatedStateReadIntoIrreversibleIsWarnedAbout)
{
  // stateless: the bond, 1.5 m long, is separated (state 14) at its first evaluation; written to
  // a data file and read back in mode irreversible, it breaks at the next run (beyond r2)
  const std::string data =
      (std::filesystem::temp_directory_path() / ("cement_sep_" + std::to_string(getpid()) + ".data"))
          .string();
  std::string output;
  ASSERT_EQ(run_lmp(pair_of_masses(1.5, "stateless") + "run 0\nwrite_data " + data + "\n", output),
            0)
      << output;
  const auto read_back = [&data](const std::string &mode) {
    return "units si\n"
           "atom_style bond\n"
           "atom_modify map array\n"
           "boundary f f f\n"
           "fix cement_bonds all property/atom d2_cement_bonds 3 writedata no\n"
           "pair_style zero 1.0\n"
           "bond_style cement mode " +
        mode + "\nread_data " + data +
        " fix cement_bonds NULL \"Cement Bonds\"\n"
        "compute brk all cement/breaks\n"
        "thermo_style custom step pe c_brk[4]\n"
        "run 0\n"
        "print \"BROKEN $(c_brk[4])\"\n";
  };
  ASSERT_EQ(run_lmp(read_back("irreversible"), output), 0) << output;
  EXPECT_THAT(output, HasSubstr("WARNING: Bond cement: 1 bonds hold a separated state of mode "
                                "stateless, read into mode irreversible"));
  EXPECT_THAT(output, HasSubstr("BROKEN 1"));

  // read back in the mode that wrote it: no warning, no break
  ASSERT_EQ(run_lmp(read_back("stateless"), output), 0) << output;
  EXPECT_THAT(output, Not(HasSubstr("separated state")));
  EXPECT_THAT(output, HasSubstr("BROKEN 0"));
  std::filesystem::remove(data);
}

TEST(BondCementMessages, BondsBrokenDuringMinimizeAreWarnedAbout)
{
  // 1.215 m: in the second half of the anti-reassembly zone, whose force pushes the masses apart
  // to r2, where the bond breaks
  std::string output;
  ASSERT_EQ(run_lmp(pair_of_masses(1.215, "irreversible") +
                        "minimize 0 1e-12 1000 10000\n"
                        "print \"BROKEN $(c_brk[3])\"\n",
                    output),
            0)
      << output;
  EXPECT_THAT(output, HasSubstr("WARNING: Bond cement: 1 cement bonds broke during minimize"));
  EXPECT_THAT(output, HasSubstr("BROKEN 1"));

  // in the cohesion zone the minimization pulls the masses back to rest: nothing breaks
  ASSERT_EQ(run_lmp(pair_of_masses(1.1, "irreversible") + "minimize 0 1e-12 1000 10000\n", output),
            0)
      << output;
  EXPECT_THAT(output, Not(HasSubstr("broke during minimize")));
}

TEST(BondCementMessages, HybridWithStylesThatKeepBrokenBondsRuns)
{
  for (const std::string styles : {"cement viscoelastic", "viscoelastic cement"}) {
    std::string output;
    const std::string input = pair_of_masses(1.0, "irreversible") + "bond_style hybrid " + styles +
        "\nbond_coeff 1 cement zones 500 500 500 1.0 0.2 0.02\n";
    EXPECT_EQ(run_lmp(input, output), 0) << output;
    EXPECT_THAT(output, Not(HasSubstr("ERROR")));
  }
}

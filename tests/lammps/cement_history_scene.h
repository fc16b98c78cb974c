/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   The set cement network whose history (captured rest lengths, states,
   break counts) must survive data files and restarts, shared by
   the serial test (test_bond_cement.cpp) and the 2-rank one
   (mpi_bond_cement.cpp): the script, the read-back recipe of
   doc/bond_cement.rst, and the bond-by-bond table to compare; the star
   of bonds whose slots LAMMPS moves (test_cement_history_slots.cpp,
   mpi_bond_cement.cpp).
------------------------------------------------------------------------- */

#ifndef CEMENT_TEST_HISTORY_SCENE_H
#define CEMENT_TEST_HISTORY_SCENE_H

#include "cement_test.h"

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace CementTest {

// two unit masses on the x axis, `r` apart, one bond of type 1 of bond style `style` with
// coefficients `coeff`; compute nb (cement/breaks), ct (count/type bond), v_r, v_f (shared by
// the cement tests)
inline std::string pair_of_masses(double r, const std::string &style, const std::string &coeff)
{
  return "units si\natom_style bond\natom_modify map array\nboundary f f f\n"
         "region box block -3 3 -1 1 -1 1\n"
         "create_box 1 box bond/types 1 extra/bond/per/atom 1\nmass 1 1.0\n"
         "create_atoms 1 single " + num(-0.5 * r) + " 0 0\ncreate_atoms 1 single " +
      num(0.5 * r) + " 0 0\n" + "bond_style " + style + "\nbond_coeff 1 " + coeff +
      "\ncreate_bonds single/bond 1 1 2\n"
      "compute nb all cement/breaks\ncompute ct all count/type bond\n"
      "variable r equal x[2]-x[1]\nvariable f equal fx[2]\n"
      "thermo_style custom step pe ke etotal c_nb c_ct\ntimestep 1e-3\n";
}

// a 4 x 3 x 3 periodic block of unit masses, cemented to their nearest neighbours with
// 'r0 set' (type 1) and set at jiggled positions, so that every bond has its own rest length;
// then stretched by 12% along x and compressed by 5% along y (zones 1 to 3, breaks from zone
// 3 after ~40 steps), with thermal velocities and fix nve
inline std::string history_scene(int newton_bond, const std::string &mode = "irreversible")
{
  return std::string("newton on ") + (newton_bond ? "on" : "off") +
      "\nunits si\natom_style bond\natom_modify map array\nboundary p p p\nlattice sc 1.0\n"
      "region box block 0 4 0 3 0 3\n"
      "create_box 1 box bond/types 2 extra/bond/per/atom 6 extra/special/per/atom 12\n"
      "create_atoms 1 box\nmass 1 1.0\npair_style zero 1.1\npair_coeff * *\n"
      "comm_modify cutoff 2.5\nbond_style cement mode " + mode + "\n"
      "bond_coeff 1 zones 800 500 300 set 0.2 0.05 widths relative\n"
      "bond_coeff 2 zones 500 500 500 1.0 0.2 0.02\nspecial_bonds lj/coul 0 1 1\n"
      "create_bonds many all all 1 0.99 1.01\n"
      "compute nb all cement/breaks\ncompute ct all count/type bond\n"
      "thermo_style custom step pe c_nb c_ct\n" +
      (mode == "stateless" ? "thermo_modify lost/bond ignore\n" : "") +
      "displace_atoms all random 0.05 0.05 0.05 48213 units box\nrun 0 post no\n"
      "change_box all x scale 1.12 y scale 0.95 remap\n"
      "displace_atoms all random 0.05 0.05 0.05 7781 units box\n"
      "velocity all create 1e-3 4928 loop geom\nfix 1 all nve\ntimestep 1e-3\n";
}

// the number N of 'fix ID all property/atom d2_cement_bonds N' that write_data put into the
// comment of the Cement Bonds section (0: no such section)
inline int cement_bonds_columns(const std::string &data_file)
{
  std::ifstream in(data_file);
  std::string line;
  const std::string key = "d2_cement_bonds ";
  while (std::getline(in, line))
    if (line.rfind("Cement Bonds", 0) == 0) {
      const auto at = line.find(key);
      return at == std::string::npos ? -1 : std::stoi(line.substr(at + key.size()));
    }
  return 0;
}

// a fresh LAMMPS reads the data file back with the recipe of doc/bond_cement.rst
// The fixes and read_data keywords that read back every "Cement Bonds" section of a data file
// ("Cement Bonds", "Cement Bonds 2", ...), from the comment write_data puts on each section's
// line: "Cement Bonds 2 # ... property/atom d2_cement_bonds_2 12 writedata no"
struct CementRecipe {
  std::string fixes, keywords;
  int sections = 0;
};
inline CementRecipe cement_bonds_recipe(const std::string &data_file)
{
  CementRecipe r;
  std::ifstream in(data_file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("Cement Bonds", 0) != 0) continue;
    const auto hash = line.find(" #");
    const std::string section = line.substr(0, hash);
    const auto at = line.find("property/atom d2_");
    if (hash == std::string::npos || at == std::string::npos) continue;
    std::istringstream rest(line.substr(at + 17));
    std::string name, n;
    rest >> name >> n;
    r.fixes += "fix " + name + " all property/atom d2_" + name + " " + n + " writedata no\n";
    r.keywords += " fix " + name + " NULL \"" + section + "\"";
    r.sections++;
  }
  return r;
}

inline std::string read_back(int newton_bond, const std::string &data_file,
                             const std::string &mode = "irreversible")
{
  const CementRecipe recipe = cement_bonds_recipe(data_file);
  return std::string("newton on ") + (newton_bond ? "on" : "off") +
      "\nunits si\natom_style bond\natom_modify map array\nboundary p p p\n"
      "bond_style cement mode " + mode + "\npair_style zero 1.1\ncomm_modify cutoff 2.5\n" +
      recipe.fixes + "read_data " + data_file + recipe.keywords + "\n"
      "compute nb all cement/breaks\ncompute ct all count/type bond\n"
      "thermo_style custom step pe c_nb c_ct\n" +
      (mode == "stateless" ? "thermo_modify lost/bond ignore\n" : "") +
      "fix 1 all nve\ntimestep 1e-3\n";
}

// energy, force, rest length and zone of every unbroken bond, by its atom IDs (lower first),
// from single() through compute bond/local; complete on rank 0 only
using Position = std::array<double, 3>;

// unit masses at `at` (IDs 1, 2, ... in order) in a closed box, pair_style zero 3.5 (every mass
// a ghost of every other), one cement bond type, bonds 1-p for each p of `partners` made in
// that order (so that atom 1 holds them in slots 0, 1, ...; with newton_bond off their
// partners hold a copy each), set by a first run 0. compute nb = cement/breaks.
inline std::string star(const std::string &newton_bond, const std::string &style_args,
                        const std::string &coeff, const std::vector<Position> &at,
                        const std::vector<int> &partners)
{
  std::string s = "newton on " + newton_bond + "\nunits si\natom_style bond\n"
                  "atom_modify map array\nboundary f f f\nregion box block -3 3 -3 3 -3 3\n"
                  "create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 8\n"
                  "mass 1 1.0\n";
  for (const Position &p : at)
    s += "create_atoms 1 single " + num(p[0]) + " " + num(p[1]) + " " + num(p[2]) + "\n";
  s += "pair_style zero 3.5\npair_coeff * *\nbond_style cement" +
      (style_args.empty() ? std::string() : " " + style_args) + "\nbond_coeff 1 " + coeff + "\n";
  for (int p : partners) s += "create_bonds single/bond 1 1 " + std::to_string(p) + "\n";
  s += "compute nb all cement/breaks\nthermo_style custom step pe c_nb\n";
  if (style_args.find("stateless") != std::string::npos) s += "thermo_modify lost/bond ignore\n";
  return s + "run 0 post no\n";
}

// fix bond/break and fix bond/create in one run on the star of bonds 1-2 (set at 0.95, slot 0)
// and 1-3 (set at 0.9): 1-2 is removed at step 1 (atom 2 pulled to 1.15, beyond the fix's 1.1,
// short of the cement's r2 = 1.159), atom 2 comes back at 1 m/s and 1-2 is made again at step 9
// at 1.06, where it must set anew: fix bb and bc count 1 each. With `another`, atoms 4 and 5,
// 1.0 apart, are bonded by fix bond/create at step 1 too: the number of bonds does not change
// at the break (fix bc counts 2)
inline std::string broken_and_made_again(const std::string &newton_bond, bool another = false)
{
  std::vector<Position> at = {{0.0, 0.0, 0.0}, {0.95, 0.0, 0.0}, {-0.9, 0.0, 0.0}};
  if (another) {
    at.push_back({0.0, 1.5, 0.0});
    at.push_back({0.0, 2.5, 0.0});
  }
  return star(newton_bond, "", "zones 500 500 500 set 0.2 0.02 widths relative", at, {2, 3}) +
      "set atom 2 x 1.15\ngroup two id 2\ntimestep 0.01\nfix mv two move linear -1 0 0\n"
      "fix bb all bond/break 1 1 1.1\nfix bc all bond/create 1 1 1 1.06 1\nrun 12 post no\n";
}

using BondRow = std::array<double, 4>;
using BondTable = std::map<std::pair<int, int>, BondRow>;
inline BondTable bond_table(LAMMPS_NS::LAMMPS *lmp, const std::string &dump)
{
  commands(lmp, "compute bt_id all property/local batom1 batom2\n"
                "compute bt all bond/local engpot force b1 b2\n"
                "dump bt all local 1 " + dump + " c_bt_id[1] c_bt_id[2] c_bt[1] c_bt[2] c_bt[3] "
                "c_bt[4]\ndump_modify bt format float %.17g\nrun 0 post no\nundump bt\n"
                "uncompute bt\nuncompute bt_id");
  BondTable table;
  for (const auto &row : read_dump_local(dump)) {
    if (row.size() != 6) continue;
    const int a = static_cast<int>(row[0]), b = static_cast<int>(row[1]);
    table[{std::min(a, b), std::max(a, b)}] = {row[2], row[3], row[4], row[5]};
  }
  return table;
}

}    // namespace CementTest

#endif

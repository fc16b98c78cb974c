/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   The "Cement Bonds" sections of a data file, read back into the bond
   history of bond_style cement, and the check of what a history holds
   (from a restart file, a data file or an earlier run). Not a style.

   write_data writes the captured rest lengths and states (fix CEMENT_HISTORY)
   as sections "Cement Bonds", "Cement Bonds 2", ..., each one line per atom
   with at most BONDS_PER_SECTION bonds: read_data reads lines of at most 255
   characters, and an atom may have any number of cement bonds. read_data
   reads each section into the array of a user's fix property/atom
   (d2_cement_bonds, d2_cement_bonds_2, ...; doc/bond_cement.rst), which
   import() takes into the history at the next init, then clears.
------------------------------------------------------------------------- */

#ifndef LMP_CEMENT_DATA_SECTION_H
#define LMP_CEMENT_DATA_SECTION_H

#include <string>

namespace LAMMPS_NS {
class LAMMPS;
class FixBondHistory;

namespace CementDataSection {
  // 4 bonds of at most 48 characters (" partner r0 state": 20 + 25 + 3) after an ID of at most 20
  constexpr int BONDS_PER_SECTION = 4;
  constexpr int MAX_SECTIONS = 64;    // 256 bonds per atom: far more than bond_per_atom allows here

  // section m (0-based): its name in the data file and the name of its per-atom array
  std::string section_name(int m);
  std::string array_name(int m);

  // the rows of every section read by read_data, into `history` (collective)
  void import(LAMMPS *lmp, FixBondHistory *history, const int *setflag);

  // every rest length and state the history holds is usable (collective): a corrupt restart
  // file is an error naming the atom, not a crash
  void check_history(LAMMPS *lmp, FixBondHistory *history, const int *setflag);
}    // namespace CementDataSection

}    // namespace LAMMPS_NS

#endif

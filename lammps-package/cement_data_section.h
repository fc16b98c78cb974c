/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#ifndef LMP_CEMENT_DATA_SECTION_H
#define LMP_CEMENT_DATA_SECTION_H

#include "pointers.h"

#include <string>

namespace LAMMPS_NS {

// The "Cement Bonds" sections of a data file (doc/bond_cement.rst, "Restart, data file info"):
// the rest lengths and states of bond_style cement's history, written through fix
// CEMENT_HISTORY's write_data_section_*(), one line per atom of at most BONDS_PER_SECTION bonds
// (read_data reads lines of at most 255 characters), each bond once, named by its partner's ID.
// read_data reads them into a user's fix property/atom arrays, which import() takes into the
// history at the next init, then clears.
class CementDataSection : protected Pointers {
 public:
  // 4 bonds of at most 48 characters (" partner r0 state": 20 + 25 + 3) after an ID of at most 20
  static constexpr int BONDS_PER_SECTION = 4;
  static constexpr int MAX_SECTIONS = 64;    // 256 bonds per atom: far more than LAMMPS allows

  CementDataSection(class LAMMPS *lmp, class FixBondHistory *history);

  // section m (0-based): its name in the data file and the name of its per-atom array
  static std::string section_name(int m);
  static std::string array_name(int m);

  // the number of sections write_data is to write: as many as the atom with the most bonds worth
  // writing needs (a bond computed at least once, if `relevant`: some type sets its rest length,
  // or stateless mode), 0 if none. Collective
  int count_sections(bool relevant);
  // write_data's steps for section mth (FixCementHistory's write_data_section_*())
  void size(int mth, int &nx, int &ny);
  void pack(int mth, double **buf);
  void keyword(int mth, FILE *fp);
  void write(FILE *fp, int n, double **buf);

  // the rows of every section read by read_data, into the history (collective)
  void import();
  // every rest length and state the history holds is usable (collective): a corrupt restart
  // file is an error naming the bond, not a crash; a separated state in mode irreversible
  // (`stateless` 0) a warning
  void check_history(int stateless);

 private:
  class FixBondHistory *history;
  int nsections = 0;     // sections to write
  int max_bonds = 0;     // bonds written for the atom with the most
  int ncol = 0;          // values per atom in the current section: 3 per bond
  bigint nwritten = 0;   // bonds written
  bool written_here(int i, int m);
  int bonds_in_section(int mth) const;
};

}    // namespace LAMMPS_NS

#endif

/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(CEMENT_HISTORY,FixCementHistory);
// clang-format on
#else

#ifndef LMP_FIX_CEMENT_HISTORY_H
#define LMP_FIX_CEMENT_HISTORY_H

#include "fix_bond_history.h"

namespace LAMMPS_NS {

// The per-bond history of bond_style cement (rest length, state): LAMMPS's FixBondHistory,
// created by BondCement::init_style() (never by a user), plus what FixBondHistory does not keep:
//  - restart files: the break counts of compute cement/breaks, summed over all processors;
//  - data files: a "Cement Bonds" section, one line per atom "ID  partner-ID r0 state ...",
//    each bond once, keyed by the partner's atom ID (slot order does not survive a data file).
//    It is read back by a user's fix property/atom d2_cement_bonds, which BondCement imports.
// See doc/bond_cement.rst (Restart, data file info).
class FixCementHistory : public FixBondHistory {
 public:
  FixCementHistory(class LAMMPS *, int, char **);
  void post_run() override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  void write_data_section_size(int, int &, int &) override;
  void write_data_section_pack(int, double **) override;
  void write_data_section_keyword(int, FILE *) override;
  void write_data_section(int, FILE *, int, double **, int) override;

  // set by the bond style: its break counts, and whether states matter in a data file
  // (some type sets its rest length, or stateless mode)
  class BondCement *bond;
  int data_relevant;
  void update_wd_section();

  // the break counts of the restart file, summed over its processors (taken by the bond style)
  int counts_restored;
  double restart_counts[6];

 private:
  int ncol;            // values per atom in the data section: 3 per bond
  bigint nwritten;     // bonds written to the data section
  int written_here(int i, int m) const;
};

}    // namespace LAMMPS_NS

#endif
#endif

/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(CEMENT_HISTORY,FixCementHistory);
// clang-format on
#else

#ifndef LMP_FIX_CEMENT_HISTORY_H
#define LMP_FIX_CEMENT_HISTORY_H

#include "fix_bond_history.h"

#include <vector>

namespace LAMMPS_NS {

// The per-bond history of bond_style cement (rest length, state): LAMMPS's FixBondHistory,
// created by BondCement::init_style() (never by a user), plus what FixBondHistory does not keep:
//  - minimization: FixBondHistory has no min_post_neighbor(), so its bond store would never be
//    made when minimize is the first run;
//  - restart files: the break counts of compute cement/breaks, summed over all processors;
//  - data files: sections "Cement Bonds", "Cement Bonds 2", ..., one line per atom
//    "ID  partner-ID r0 state ..." (at most 4 bonds a line: read_data's line limit), each bond
//    once, keyed by the partner's atom ID (slot order does not survive a data file). They are
//    read back by a user's fix property/atom per section (cement_data_section.h).
// See doc/bond_cement.rst (Restart, data file info).
// The bond style's per-bond state cache for the current bond list (see BondCement::bond_state):
// zones 1 <-> 2 are kept there only, and copied into the history before atoms migrate or a
// file is written, so that the per-atom history knows them exactly.
struct CementStateCache {
  const unsigned char *state = nullptr;
  int nbondlist = -1;      // the list the cache was built for: its length and
  bigint ncalls = -1;      // neighbor->ncalls then
  int full_list = 0;       // 0 under bond_style hybrid (the cache indexes the sub-style's list)
};

class FixCementHistory : public FixBondHistory {
 public:
  FixCementHistory(class LAMMPS *, int, char **);
  ~FixCementHistory() override;
  int setmask() override;
  void pre_exchange() override;
  void min_pre_exchange() override { pre_exchange(); }
  void min_post_neighbor() override { post_neighbor(); }
  void setup(int) override;
  void min_setup(int) override;
  void post_run() override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  void write_data_section_size(int, int &, int &) override;
  void write_data_section_pack(int, double **) override;
  void write_data_section_keyword(int, FILE *) override;
  void write_data_section(int, FILE *, int, double **, int) override;

  // set by the bond style: its break counts (CementBreaks::count[1..6]), its state cache,
  // whether states matter in a data file (some type sets its rest length, or stateless mode),
  // and a flag this fix raises when it is deleted (a user's unfix), so that the style notices
  const double *break_counts;
  const std::vector<double> *records;    // break records not yet released (store/local)
  const CementStateCache *state_cache;
  int data_relevant;
  int *deleted_flag;
  void update_wd_section();

  // the break counts of the restart file, summed over its processors (taken by the bond style)
  int counts_restored;
  double restart_counts[6];
  std::vector<double> restart_records;    // and its unreleased break records (8 values each)

 private:
  int ncol;            // values per atom in the current data section: 3 per bond
  int max_bonds;       // bonds written for the atom with the most
  int bonds_in_section(int mth) const;
  bigint nwritten;     // bonds written to the data section
  int written_here(int i, int m) const;
};

}    // namespace LAMMPS_NS

#endif
#endif

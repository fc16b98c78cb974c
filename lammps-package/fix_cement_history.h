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

#include "cement_breaks.h"
#include "cement_data_section.h"

namespace LAMMPS_NS {

// The bond style's per-bond state cache for the current bond list (see BondCement::bond_state):
// zones 1 <-> 2 are kept there only, and copied into the history before atoms migrate or a
// file is written, so that the per-atom history knows them exactly.
struct CementStateCache {
  const unsigned char *state = nullptr;
  int nbondlist = -1;    // the list the cache was built for: its length and
  bigint ncalls = -1;    // neighbor->ncalls then
  int full_list = 0;     // 0 under bond_style hybrid (the cache indexes the sub-style's list)
};

// The per-bond history of bond_style cement (rest length, state): LAMMPS's FixBondHistory,
// made by BondCement::init_style(), plus what it does not keep: minimization (its bond store
// is made in post_neighbor() only), the breaks' counts and records in restart files, the
// "Cement Bonds" data file sections (doc/bond_cement.rst, "Restart, data file info"). It also
// reports the set after each set-up and at the end of each run.
class FixCementHistory : public FixBondHistory {
 public:
  FixCementHistory(class LAMMPS *, int, char **);
  ~FixCementHistory() override;
  int setmask() override;
  void pre_exchange() override;
  void min_pre_exchange() override { pre_exchange(); }
  void min_post_neighbor() override { post_neighbor(); }
  // set by a bond style whose bond list is built elsewhere (cement/kk: LAMMPS's KOKKOS topology
  // build can leave the host's row pointers neighbor->bondlist unset), run before the history
  // reads them (post_neighbor, pre_exchange)
  void (*prepare_bondlist)(void *) = nullptr;
  void *prepare_bondlist_arg = nullptr;
  void post_neighbor() override
  {
    if (prepare_bondlist) prepare_bondlist(prepare_bondlist_arg);
    FixBondHistory::post_neighbor();
  }
  void setup(int) override;
  void min_setup(int vflag) override { setup(vflag); }
  void post_run() override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  void write_data_section_size(int, int &, int &) override;
  void write_data_section_pack(int mth, double **buf) override { data.pack(mth, buf); }
  void write_data_section_keyword(int mth, FILE *fp) override { data.keyword(mth, fp); }
  void write_data_section(int, FILE *fp, int n, double **buf, int) override
  {
    data.write(fp, n, buf);
  }

  // set by the bond style: its breaks and set report, its state cache, whether states matter
  // in a data file (some type sets its rest length, or stateless mode), and a flag this fix
  // raises when it is deleted (a user's unfix), so that the style notices
  class CementBreaks *breaks;
  class CementSetReport *set_report;
  const CementStateCache *state_cache;
  int data_relevant;
  int *deleted_flag;
  void update_wd_section() { wd_section = data.count_sections(data_relevant); }

  CementDataSection data;
  // what the restart file held for the breaks, until the bond style takes it (restored)
  bool restored;
  CementBreaks::Saved saved;
};

}    // namespace LAMMPS_NS

#endif
#endif

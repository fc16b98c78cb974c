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
#include "cement_law.h"
#include "cement_set_report.h"
#include "cement_state.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

// The bond style's per-bond state cache for its current bond list (see BondCement::bond_state;
// under bond_style hybrid, the sub-style's list): zones 1 <-> 2 are kept there only, and copied
// into the history before atoms migrate or a file is written, so that the per-atom history
// knows them exactly.
struct CementStateCache {
  const unsigned char *state = nullptr;
  unsigned char *stored = nullptr;    // the state the history holds
  const CementKernel::CementFastBond *fast = nullptr;    // the atoms of each bond
  int nbondlist = -1;    // the list the cache was built for: its length and
  bigint built = -1;     // FixCementHistory::list_builds() then
  int nlocal = -1, nghost = -1;    // the atoms then (create_atoms, delete_atoms move them)
};

// The per-bond history of bond_style cement (rest length, state), per atom: each owned atom
// that holds cement bonds has a row of entries in a pool, one entry per bond, named by the
// partner's ID (not by the bond's slot: LAMMPS's delete_bonds remove, delete_atoms bond yes and
// fix bond/break move bonds between slots and tell only the fixes of style BOND_HISTORY, whose
// layout FixBondHistory fixes). Rows travel with their atoms (exchange, sort, restart).
// BondCement::init_style() makes it; the style reads it at each new bond list into its own
// per-bond arrays (for its bonds only: FixBondHistory's copies for the whole list and for
// bond_style hybrid's sub-list are not made). Plus what FixBondHistory does not
// keep: the breaks' counts and records in restart files, the "Cement Bonds" data file sections
// (doc/bond_cement.rst, "Restart, data file info"). It also reports the set after each set-up
// and at the end of each run.
class FixCementHistory : public FixBondHistory {
 public:
  FixCementHistory(class LAMMPS *, int, char **);
  ~FixCementHistory() override;
  int setmask() override
  {
    return FixBondHistory::setmask() | FixConst::MIN_PRE_EXCHANGE | FixConst::MIN_POST_NEIGHBOR;
  }
  void post_constructor() override {}    // no fix property/atom: the rows below
  double memory_usage() override;

  // the history of bond slot m of owned atom i: rest length and state (0 and 0 if it has none)
  void history(int i, int m, double &r0, int &state) const
  {
    const int e = entry(i, atom->bond_atom[i][m]);
    r0 = e < 0 ? 0.0 : rest_pool[e];
    state = e < 0 ? 0 : state_pool[e];
  }
  int state(int i, int m) const
  {
    double r0;
    int value;
    history(i, m, r0, value);
    return value;
  }
  // both at once
  void store(int i, int m, double r0, int state);
  // the state only (an entry made with rest length r0 if the bond has none)
  void store_state(int i, int m, int state, double r0);
  // a broken bond's history is done: its entry goes (a bond made later between the same two
  // atoms is a new bond)
  void forget(int i, int m);
  // room for rows for `rows` more atoms, of `entries` entries each, so that the set (every
  // bond's first evaluation) grows the pool once
  void reserve(int rows, int entries);
  bool has_row(int i) const { return row[i] >= 0; }
  // at each new bond list, when bonds may have been removed during the run: the entries of the
  // bonds gone go, so that a bond made again between the same two atoms is new. Always while a
  // fix of LAMMPS that changes bonds during a run is defined (bond/break, bond/create,
  // bond/swap, bond/react: topology_fixes, set at init: a break and a creation in one step
  // leave atom->nbonds as it was), else when atom->nbonds changed
  bool topology_fixes = false;
  void tidy_at_new_list()
  {
    if (topology_fixes || atom->nbonds != nbonds_tidied) tidy_all();
  }

  // the per-atom part (Atom::GROW and RESTART callbacks)
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

  void pre_exchange() override;
  void min_pre_exchange() override { pre_exchange(); }
  void min_post_neighbor() override { post_neighbor(); }
  // set by a bond style whose bond list is built elsewhere (cement/kk: LAMMPS's KOKKOS topology
  // build can leave the host's row pointers neighbor->bondlist unset), run after each build of
  // the whole list (post_neighbor), when the style is to read its rows later
  void (*prepare_bondlist)(void *) = nullptr;
  void *prepare_bondlist_arg = nullptr;
  // the length of the whole bond list at its last build (under bond_style hybrid), and the
  // number of builds so far
  int whole_list_size() const { return nwhole; }
  bigint list_builds() const { return nbuilds; }
  void post_neighbor() override;
  void setup_post_neighbor() override { post_neighbor(); }
  // the set report: the bonds set by the set-up's force computation, reported after it
  void setup(int) override
  {
    if (set_report) set_report->report("set-up");
  }
  void min_setup(int vflag) override { setup(vflag); }
  void post_run() override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  void write_data_section_size(int, int &, int &) override;
  void write_data_section_pack(int, double **) override;
  void write_data_section_keyword(int, FILE *) override;
  void write_data_section(int, FILE *, int, double **, int) override;

  // set by the bond style: its breaks and set report, its state cache, whether states matter
  // in a data file (some type sets its rest length, or stateless mode), and a flag this fix
  // raises when it is deleted (a user's unfix), so that the style notices
  class CementBreaks *breaks;
  class CementSetReport *set_report;
  const CementStateCache *state_cache;
  int data_relevant;
  int *deleted_flag;
  // what the restart file held for the breaks, until the bond style takes it (restored)
  bool restored;
  CementBreaks::Saved saved;

  // The "Cement Bonds" sections of a data file (doc/bond_cement.rst, "Restart, data file info"):
  // one line per atom of at most BONDS_PER_SECTION bonds (read_data reads lines of at most 255
  // characters: 4 bonds of " partner r0 state", 20 + 25 + 3, after an ID of 20), each bond once,
  // named by its partner's ID. read_data reads them into a user's fix property/atom arrays,
  // which import_data_sections() takes into the history at the next init, then clears.
  static constexpr int BONDS_PER_SECTION = 4;
  static constexpr int MAX_SECTIONS = 64;    // 256 bonds per atom: far more than LAMMPS allows
  static std::string section_name(int m);    // section m (0-based) and its per-atom array
  static std::string array_name(int m);
  // the sections write_data is to write: as many as the atom with the most bonds worth writing
  // needs (a bond computed at least once, if data_relevant), 0 if none. Collective
  void update_wd_section();
  void import_data_sections();
  // every rest length and state held is usable (collective): a corrupt restart file is an error
  // naming the bond, not a crash; a separated state in mode irreversible a warning
  void check_states(int stateless);

 private:
  // the rows: atom i's in row[i] (-1: none), `width` entries each, entry e = row * width + c:
  // partner ID (0: free), state, rest length. Rows are taken when an atom's bond first stores
  // a state and given back when its last entry goes; the width grows to the most cement bonds
  // an atom holds
  int *row = nullptr;
  int nmax_row = 0;
  int width = 0, maxrows = 0, nused = 0;    // rows [0, nused) handed out at least once
  std::vector<int> free_rows;
  tagint *partner_pool = nullptr;
  unsigned char *state_pool = nullptr;
  double *rest_pool = nullptr;
  int entry(int i, tagint partner) const
  {
    if (row[i] < 0) return -1;
    const int first = row[i] * width;
    for (int e = first; e < first + width; e++)
      if (partner_pool[e] == partner) return e;
    return -1;
  }
  int new_entry(int i, tagint partner);    // a free entry of i's row (taken, widened, tidied)
  void clear_entry(int e)
  {
    partner_pool[e] = 0;
    state_pool[e] = 0;
    rest_pool[e] = 0.0;
  }
  int take_row(int i);
  void release_row(int i);
  void resize_pool(int rows, int entries);
  int entries_of(int i) const;
  int pack_entries(int i, double *buf) const;
  void tidy(int i);    // entries whose partner holds no cement bond with i any more go
  void tidy_all();      // every owned atom's
  bigint nbonds_tidied = -1;    // atom->nbonds at the last tidy_all()
  // what unpack_restart() found unusable, reported by check_states()
  bigint restart_bad = 0;
  std::string restart_problem;
  int nwhole = 0;
  bigint nbuilds = 0;
  int max_bonds = 0;     // bonds written for the atom with the most
  int ncol = 0;          // values per atom in the current section: 3 per bond
  bigint nwritten = 0;   // bonds written
  std::vector<std::vector<char>> given;    // import: per owned atom and slot, set by some row
  bool written_here(int i, int m);
  int bonds_in_section(int mth) const    // property/atom needs a column at least
  {
    return MAX(1, MIN(BONDS_PER_SECTION, max_bonds - mth * BONDS_PER_SECTION));
  }
  static void import_rows(int, char *, void *);
};

}    // namespace LAMMPS_NS

#endif
#endif

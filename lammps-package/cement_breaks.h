/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#ifndef LMP_CEMENT_BREAKS_H
#define LMP_CEMENT_BREAKS_H

#include "atom.h"
#include "pointers.h"

#include <vector>

namespace LAMMPS_NS {

// Calls fn(a, m, k) for the copy of bond i1-i2 (of a type `accept` takes) held in the bond list
// of each of its two atoms that this processor owns: a the local index, m the slot in a's bond
// list, k = 0 for i1 and 1 for i2 (the style, its breaks and its history find a bond's slots
// this way).
// the first slot of owned atom a's bond list holding a bond to `partner` of a type `accept`
// takes, or -1
template <class A> int bond_slot_if(const Atom *atom, int a, tagint partner, A &&accept)
{
  for (int m = 0; m < atom->num_bond[a]; m++)
    if (atom->bond_atom[a][m] == partner && accept(atom->bond_type[a][m])) return m;
  return -1;
}
template <class A, class F>
void for_each_owned_copy_if(Atom *atom, int i1, int i2, A &&accept, F &&fn)
{
  const tagint t[2] = {atom->tag[i1], atom->tag[i2]};
  for (int k = 0; k < 2; k++) {
    const int a = atom->map(t[k]);
    if (a < 0 || a >= atom->nlocal) continue;
    const int m = bond_slot_if(atom, a, t[1 - k], accept);
    if (m >= 0) fn(a, m, k);
  }
}
template <class F> void for_each_owned_copy(Atom *atom, int i1, int i2, int type, F &&fn)
{
  for_each_owned_copy_if(atom, i1, i2, [type](int t) { return t == type; }, fn);
}

// What a break of bond_style cement does besides stopping the force: the bond turns type 0 (as
// bond_style quartic does), the pair leaves the special lists (special/update yes), the break is
// counted by the zone the bond came from and recorded (store/local). Owned by BondCement.
class CementBreaks : protected Pointers {
 public:
  CementBreaks(class LAMMPS *, const char *id_prefix);
  ~CementBreaks() override;

  // counted on this processor: [1..4] breaks by the zone the bond came from (irreversible);
  // [5] separations (a bond reached zone 4) and [6] re-assemblies (a separated bond back in
  // zone 2 or 1: the zone-3 barrier failed), both in stateless mode. [0] unused.
  enum { NCOUNTS = 6, NSEPARATIONS = 5, NREASSEMBLIES = 6 };
  double count[NCOUNTS + 1];

  // bond_style keywords store/local fix-ID N and special/update yes|no, and their restart
  void set_store_local(const char *id, int every);
  void set_special_update(int flag);
  void write_restart_settings(FILE *);
  void read_restart_settings(FILE *);
  void init();
  void add_record_fix();    // once the box exists (for the dumps defined before the run)
  void break_bond(int lo, int hi, int type, int from_zone);    // tag[lo] < tag[hi]
  // the breaks of a minimization: counted from its init, warned about at its end
  void start_minimize() { nbroken_before_minimize = count[1] + count[2] + count[3] + count[4]; }
  void end_minimize();

  // The counts (summed over all processors) and the records not yet released (gathered) as the
  // values of a restart record: collective, the values on processor 0. Fix CEMENT_HISTORY
  // writes them (Bond::write_restart() runs on processor 0 only, which cannot sum them) and
  // reads them back with unpack(), checked; restore() takes them at the next init.
  struct Saved {
    double count[NCOUNTS] = {0.0};
    std::vector<double> records;
  };
  std::vector<double> restart_values();
  static void unpack(const double *values, Saved &saved, class Error *error);
  void restore(const Saved &saved);

 private:
  char *id_records;    // the user's store/local fix-ID
  int records_every;
  class FixCementBreakRecords *records;
  double nbroken_before_minimize = 0.0;
  int special;
  char *id_dummy_special, *id_special;
  class FixUpdateSpecialBonds *fix_special;
  void init_special_update();
};

}    // namespace LAMMPS_NS

#endif

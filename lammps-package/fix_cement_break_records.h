/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(CEMENT/BREAK/RECORDS,FixCementBreakRecords);
// clang-format on
#else

#ifndef LMP_FIX_CEMENT_BREAK_RECORDS_H
#define LMP_FIX_CEMENT_BREAK_RECORDS_H

#include "fix.h"

#include <vector>

namespace LAMMPS_NS {

// The break records of bond_style cement (keyword store/local fix-ID N): one row per break,
// step time id1 id2 x y z zone, a local array for dump local every N steps, made by the bond
// style under the user's fix-ID. Unlike fix STORE/LOCAL no record is lost: each release holds
// every row since the previous one, a dump of another period is an error, and unreleased rows
// are kept in restart files by fix CEMENT_HISTORY (doc/bond_cement.rst, store/local).
class FixCementBreakRecords : public Fix {
 public:
  static constexpr int NRECORD = 8;    // step time id1 id2 x y z zone
  static const char *const column_names[NRECORD];

  FixCementBreakRecords(class LAMMPS *, int, char **);
  int setmask() override { return FixConst::END_OF_STEP; }
  void init() override;
  void end_of_step() override;
  double memory_usage() override;

  void add(const double *row) { pending.insert(pending.end(), row, row + NRECORD); }
  int every() const { return nevery_release; }
  // the rows made since the last release, which fix CEMENT_HISTORY keeps in restart files and
  // gives back (restore(): released with the next ones)
  const std::vector<double> &unreleased() const { return pending; }
  void restore(const std::vector<double> &v)
  {
    pending.insert(pending.begin(), v.begin(), v.end());
  }

 private:
  int nevery_release;
  std::vector<double> pending;     // rows made since the last release
  std::vector<double> released;    // the rows dumps see now
  std::vector<double *> rows;      // array_local: row pointers into `released`
  void release();
};

}    // namespace LAMMPS_NS

#endif
#endif

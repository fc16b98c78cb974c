/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#ifndef LMP_CEMENT_SET_REPORT_H
#define LMP_CEMENT_SET_REPORT_H

#include "cement_law.h"
#include "pointers.h"

namespace LAMMPS_NS {

// The paper's property P1 (setting the cement adds no force, section 5.1), checked when each
// cement bond is first evaluated ("set"): the cement's own force there, and the pair style's
// across the same two masses, which may push them beyond the cement's reach (doc/bond_cement.rst,
// "The set check"). bond_style cement calls first_evaluation(); fix CEMENT_HISTORY calls
// report() after each set-up and at the end of each run.
class CementSetReport : protected Pointers {
 public:
  CementSetReport(class LAMMPS *lmp) : Pointers(lmp) {}

  // bond i1-i2 (local or ghost indices) of `type` and law `law`, evaluated for the first time at
  // distance r with rest length r0
  void first_evaluation(int i1, int i2, int type, const CementKernel::CementLaw &law, double r0,
                        double r);

  // all processors: the line about the bonds set since the last report, then start again
  void report(const char *when);

  // the last report's figures, over all processors (also for the tests: extract("set_check"))
  // [0] bonds set, [1] largest |cement force| at the set, [2] cement pairs a pair style pushes
  // across at the set, [3] largest such pair force (positive = repulsive), [4] how many of those
  // will not hold (released at rest, the pair pushes them beyond the cement's reach), [5] how
  // many more are at risk (the push does more than half the work the cement's pull can take)
  double last[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};

 private:
  double nset = 0.0, fcement_max = 0.0, npushed = 0.0, nfailing = 0.0, natrisk = 0.0;
  enum { HOLDS = 0, AT_RISK = 1, FAILS_TWO_BODY = 2 };
  // the pair pushed hardest on this processor: force, tags, type, r, r0, reach, strength,
  // threshold, the pair force in the middle of the cohesion zone (where the cement pulls
  // hardest); the worst over all processors is named in the warning
  enum { FPAIR, TAG1, TAG2, TYPE, R, R0, REACH, STRENGTH, THRESHOLD, FMID, FAILS, NWORST };
  double worst[NWORST] = {0.0};
  double pair_force(int i1, int i2, double r, double &threshold) const;
  double pair_force_at(int i1, int i2, double r, double fnow) const;
};

}    // namespace LAMMPS_NS

#endif

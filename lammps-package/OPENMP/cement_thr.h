/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   CEMENT package, OPENMP forms: what the threaded styles share besides
   LAMMPS's ThrOMP.
------------------------------------------------------------------------- */

#ifndef LMP_CEMENT_THR_H
#define LMP_CEMENT_THR_H

#include <vector>

namespace LAMMPS_NS {
namespace CementThr {

// One value per thread, summed in thread order after the parallel region: the same sum for the
// same partition of the work, whatever order the threads finish in.
class PerThread {
 public:
  void reset(int nthreads) { v.assign(nthreads, 0.0); }
  double &operator[](int tid) { return v[tid]; }
  double sum() const
  {
    double s = 0.0;
    for (double x : v) s += x;
    return s;
  }

 private:
  std::vector<double> v;
};

}    // namespace CementThr
}    // namespace LAMMPS_NS

#endif

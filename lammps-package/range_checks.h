/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   The range check of one coefficient where it is read (pair_coeff,
   bond_coeff, read_restart, fix adapt through init_one()/init_style()),
   with the message every style of the package gives: the coefficient as
   typed (or its value) and the allowed range; and the collective error of
   a check made on some processors only. Not a style. Call with FLERR, so
   that the error names the caller's line.
------------------------------------------------------------------------- */

#ifndef LMP_RANGE_CHECKS_H
#define LMP_RANGE_CHECKS_H

#include "comm.h"
#include "error.h"
#include "lammps.h"

#include <cmath>
#include <string>

namespace LAMMPS_NS {
namespace RangeCheck {

  // "WHO: NAME = SHOWN is out of range (must be finite and >= 0)" unless value is
  inline void finite_nonnegative(Error *error, const char *file, int line, const std::string &who,
                                 const char *name, double value, const std::string &shown)
  {
    if (!std::isfinite(value) || value < 0.0)
      error->all(file, line, "{}: {} = {} is out of range (must be finite and >= 0)", who, name,
                 shown);
  }

  // the same for "> 0"
  inline void finite_positive(Error *error, const char *file, int line, const std::string &who,
                              const char *name, double value, const std::string &shown)
  {
    if (!std::isfinite(value) || value <= 0.0)
      error->all(file, line, "{}: {} = {} is out of range (must be finite and > 0)", who, name,
                 shown);
  }

  // a collective error with the message of the lowest processor that has one (`mine`, empty on
  // the others): what a check made on some processors only (a file read on processor 0, the
  // atoms each owns) turns into an error on all
  inline void error_all_from_any(LAMMPS *lmp, const char *file, int line, const std::string &mine)
  {
    const int nprocs = lmp->comm->nprocs;
    int any = mine.empty() ? nprocs : lmp->comm->me, from = nprocs;
    MPI_Allreduce(&any, &from, 1, MPI_INT, MPI_MIN, lmp->world);
    if (from == nprocs) return;
    std::string msg = mine;
    int len = msg.size();
    MPI_Bcast(&len, 1, MPI_INT, from, lmp->world);
    msg.resize(len);
    MPI_Bcast(&msg[0], len, MPI_CHAR, from, lmp->world);
    lmp->error->all(file, line, msg);
  }

}    // namespace RangeCheck
}    // namespace LAMMPS_NS

#endif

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
   typed (or its value) and the allowed range. Not a style. Call with
   FLERR, so that the error names the caller's line.
------------------------------------------------------------------------- */

#ifndef LMP_RANGE_CHECKS_H
#define LMP_RANGE_CHECKS_H

#include "error.h"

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

}    // namespace RangeCheck
}    // namespace LAMMPS_NS

#endif

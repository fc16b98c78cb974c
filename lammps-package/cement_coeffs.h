/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#ifndef LMP_CEMENT_COEFFS_H
#define LMP_CEMENT_COEFFS_H

#include "pointers.h"

#include "cement_law.h"

#include <string>

namespace LAMMPS_NS {

using CementKernel::CementLaw;    // one bond type's law (kernels/cement_law.h)

// The coefficients of bond_style cement: one CementLaw per bond type, read from a bond_coeff
// line (zones, nodes or a named entry of a cement file), checked, written back to data files
// and restart files. The one check serves bond_coeff, read_restart and fix adapt alike.
class CementCoeffs : protected Pointers {
 public:
  CementCoeffs(class LAMMPS *lmp) : Pointers(lmp) {}

  // bond_coeff T zones|nodes|file ... (arg[0] is T): the law, checked
  CementLaw parse(int narg, char **arg);

  // every value of a law in range, and the quantities derived from it finite (the strength,
  // the energy to break, the node slopes); `who` begins the message ("Bond cement: bond_coeff 2")
  void check(const CementLaw &law, const std::string &who);

  // the line write_data writes for type `type` (its bond_coeff arguments, full precision)
  static std::string data_line(int type, const CementLaw &law);

  // A law as values, in restart files and between processors (never struct bytes; the layout:
  // doc/bond_cement.rst, "Restart, data file info"). read_restart() reads one on processor 0,
  // sends it to all and checks it.
  static void write_restart(FILE *fp, const CementLaw &law);
  CementLaw read_restart(FILE *fp, int type);
  void broadcast(CementLaw &law);    // from processor 0

 private:
  void rest_length(CementLaw &, const std::string &who, const char *value);
  void parse_keywords(CementLaw &, int narg, char **arg, int iarg, const std::string &who,
                      bool allow_r0, bool allow_widths);
  void read_file_entry(CementLaw &, const char *file, const char *entry);
};

}    // namespace LAMMPS_NS

#endif

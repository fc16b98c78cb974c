/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement builders: the cement-build command line. run_cli() is the
   whole tool (main() only forwards to it), so the tests can drive it.
------------------------------------------------------------------------- */

#ifndef CEMENT_BUILD_CLI_H
#define CEMENT_BUILD_CLI_H

#include <iosfwd>
#include <string>
#include <vector>

namespace CementBuild {

std::string usage();

// Run cement-build on args (without the program name). Returns the exit status: 0 on success,
// 1 on bad input or an unwritable output (message on err, nothing written), 0 for --help.
int run_cli(const std::vector<std::string> &args, std::ostream &out, std::ostream &err);

}    // namespace CementBuild

#endif

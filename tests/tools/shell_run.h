/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement builder tests: run a shell command (cement-build, lmp) and
   read the values a LAMMPS script prints on its own tagged lines.
------------------------------------------------------------------------- */

#ifndef CEMENT_TEST_SHELL_RUN_H
#define CEMENT_TEST_SHELL_RUN_H

#include "gtest/gtest.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace CementTest {

// Runs cmd in a shell (stderr with stdout into output); returns its exit status (-1 if killed).
inline int run(const std::string &cmd, std::string &output)
{
  FILE *pipe = popen((cmd + " 2>&1").c_str(), "r");
  output.clear();
  if (!pipe) return -1;
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) output.append(buf.data(), n);
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The number after "KEY" on the first line of out that starts with prefix ("CB ", ...);
// a test failure and NaN when there is none.
inline double tagged_value(const std::string &out, const std::string &prefix, const std::string &key)
{
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(prefix, 0) != 0) continue;
    std::istringstream w(line);
    std::string tok;
    while (w >> tok)
      if (tok == key && (w >> tok)) return std::strtod(tok.c_str(), nullptr);
  }
  ADD_FAILURE() << "no '" << key << "' on a '" << prefix << "' line in:\n" << out;
  return NAN;
}

}    // namespace CementTest

#endif

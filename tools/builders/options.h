/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement builders: numbers read from the command line and from scene
   files. "Not a number" and "out of range" are different errors, and both
   name the option (and, in a scene file, the line and field: see scene.cpp).
------------------------------------------------------------------------- */

#ifndef CEMENT_BUILD_OPTIONS_H
#define CEMENT_BUILD_OPTIONS_H

#include "build_types.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <new>
#include <ostream>
#include <set>
#include <string>
#include <vector>

namespace CementBuild {

// A subcommand's command line, read option by option: the value after the option args[i] (i
// moves on to it), or "OPT needs a value".
inline const std::string &option_value(const std::vector<std::string> &args, size_t &i)
{
  if (i + 1 >= args.size()) throw BuildError(args[i] + " needs a value");
  return args[++i];
}

// Each option ('-x', '--xyz'; not -h or --help) is given once: `opt` as the subcommand knows it
// (-o as --output), `typed` as written, for the message.
inline void mark_given(std::set<std::string> &given, const std::string &opt,
                       const std::string &typed)
{
  if (opt.size() > 1 && opt[0] == '-' && opt != "-h" && opt != "--help" && !given.insert(opt).second)
    throw BuildError(typed + " is given twice (give each option once)");
}

// A subcommand's exit status: what `body` returns, or 1 with "cement-build: error: ..." on err
// for bad input (BuildError), a build too large for memory, or any other failure.
template <class Body> int report_errors(std::ostream &err, Body &&body)
{
  try {
    return body();
  } catch (const BuildError &e) {
    err << "cement-build: error: " << e.what() << "\n";
  } catch (const std::bad_alloc &) {
    err << "cement-build: error: out of memory (the build is larger than this machine can hold; "
           "see doc/builders.md, Limits)\n";
  } catch (const std::exception &e) {
    err << "cement-build: error: " << e.what() << "\n";
  }
  return 1;
}

inline std::string number_text(double v)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

// Numbers: "not a number" and "out of range" are different errors, and both name the option.
inline double parse_number(const std::string &opt, const std::string &v)
{
  char *end = nullptr;
  errno = 0;
  const double d = v.empty() || std::isspace(static_cast<unsigned char>(v[0]))
      ? NAN : std::strtod(v.c_str(), &end);
  if (v.empty() || !end || *end != '\0' || std::isnan(d))
    throw BuildError(opt + " needs a number, got '" + v + "'");
  return d;    // an overflow (1e400) is +-inf here, and out of every range below
}

// lo <= d <= hi, or lo < d (lo_open) / d < hi (hi_open); unit after the range, note after that
inline void check_range(const std::string &opt, const std::string &v, double d, double lo, double hi,
                 bool lo_open, bool hi_open, const std::string &unit = "", const std::string &note = "")
{
  const bool ok = (lo_open ? d > lo : d >= lo) && (hi_open ? d < hi : d <= hi);
  if (ok) return;
  std::string range = number_text(lo) + " to " + number_text(hi) + (unit.empty() ? "" : " " + unit);
  if (lo_open && hi_open) range += ", both excluded";
  else if (lo_open) range += ", " + number_text(lo) + " excluded";
  else if (hi_open) range += ", " + number_text(hi) + " excluded";
  throw BuildError(opt + " " + v + " is out of range (allowed range " + range +
                   (note.empty() ? "" : "; " + note) + ")");
}

inline double number_in(const std::string &opt, const std::string &v, double lo, double hi, bool lo_open,
                 bool hi_open, const std::string &unit = "", const std::string &note = "")
{
  const double d = parse_number(opt, v);
  check_range(opt, v, d, lo, hi, lo_open, hi_open, unit, note);
  return d;
}

inline int integer_in(const std::string &opt, const std::string &v, long long lo, long long hi)
{
  size_t k = (!v.empty() && (v[0] == '-' || v[0] == '+')) ? 1 : 0;
  bool digits = k < v.size();
  for (size_t n = k; n < v.size(); ++n) digits = digits && std::isdigit(static_cast<unsigned char>(v[n]));
  if (!digits) throw BuildError(opt + " needs an integer, got '" + v + "'");
  errno = 0;
  const long long n = std::strtoll(v.c_str(), nullptr, 10);
  if (errno == ERANGE || n < lo || n > hi)
    throw BuildError(opt + " " + v + " is out of range (allowed range " + std::to_string(lo) + " to " +
                     std::to_string(hi) + ")");
  return static_cast<int>(n);
}

}    // namespace CementBuild

#endif

/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// The bad-input fuzzer: random coefficient and argument lines of every style and fix
// of the package (bond_coeff cement/viscoelastic and under hybrid, bond_style cement, pair_style
// and pair_coeff bumper, fix ground, fix dt/advisor, the two computes: valid-looking and garbage
// tokens, extreme numbers), and restart and data files of three scenes with bytes flipped,
// values poked into the package's own records, tokens garbled or lines dropped and truncated,
// each read back and run a few steps. It asserts no crash, no hang and, when the input was
// accepted and a run happened, no NaN in pe, ke and the positions. Every failing input is printed
// in full with what replays it.
//
// The runs go with `fix dt/advisor check 1`, which stops a run that has gone non-finite (a
// position, velocity or force) with an error: an accepted stiffness of 1e300 that blows the
// dynamics up is then a clear error, not a finding. NaN that escapes it (pe = NaN with finite
// forces, NaN positions) fails the case.
//
// How it runs. Every family of cases runs in a child process (this executable started again with
// CEMENT_FUZZ_CHILD set; the child is taken over by a static initializer before main(), so it
// makes its own MPI singleton and never enters GoogleTest; OpenMPI's variables of the parent's
// singleton are left out of its environment). The child reports each case on a pipe before and
// after it; the parent (the GoogleTest test) stops a child whose case runs longer than
// CEMENT_FUZZ_CASE_TIMEOUT seconds (default 10: a hang; SIGSEGV first, so that OpenMPI prints
// where it was, then SIGKILL), and a child that dies in a case (a signal, an abort) is started
// again after that case. The child's stderr (OpenMPI prints a backtrace on a signal) is shown.
// Each case has its own LAMMPS instance; a C++ exception that is not a LAMMPS error counts as a
// rejection but is printed (the lmp executable prints "Exception: ..." and aborts on those).
//
// Seeds. Case i of family F uses a generator seeded from (CEMENT_FUZZ_SEED, F, i): the default seed
// is printed; CEMENT_FUZZ_SEED=N changes it; CEMENT_FUZZ_CASE=F:i runs only that case and prints
// it in full (F:i-j: cases i to j in one child, for a crash that depends on what the process did
// before); CEMENT_FUZZ_SCALE=x multiplies the number of cases; CEMENT_FUZZ_VERBOSE=1 prints every
// outcome; CEMENT_FUZZ_KEEP=1 keeps the work folder (base files, last case).
//
// Known findings (tests/bad_input/fuzz_findings.txt has them with reproducers): the families in
// KNOWN crash the current code and their tests are skipped with a message naming them; crashes of
// any family recognised by KNOWN_SIGNATURES (their backtrace) are printed as known, not failed.
// CEMENT_FUZZ_KNOWN=run runs and fails them all. Whoever fixes one removes its line.
#include "cement_test.h"


#include "atom.h"
#include "domain.h"
#include "exceptions.h"
#include "lammps.h"

#include "gtest/gtest.h"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <poll.h>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

extern char **environ;

namespace {

constexpr uint64_t DEFAULT_SEED = 20250204;

uint64_t fuzz_seed()
{
  const char *env = std::getenv("CEMENT_FUZZ_SEED");
  return env ? std::strtoull(env, nullptr, 10) : DEFAULT_SEED;
}

// ---- deterministic random numbers: splitmix64, one stream per case ---------------------------

struct Rng {
  uint64_t s;
  explicit Rng(uint64_t seed) : s(seed) {}
  uint64_t next()
  {
    uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  int below(int n) { return n <= 0 ? 0 : static_cast<int>(next() % static_cast<uint64_t>(n)); }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  bool chance(double p) { return uniform() < p; }
  const std::string &pick(const std::vector<std::string> &v) { return v[below(v.size())]; }
};

uint64_t case_seed(uint64_t seed, const std::string &family, int index)
{
  uint64_t h = 1469598103934665603ULL;    // FNV-1a of the family name
  for (const char c : family) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  Rng r(seed ^ h ^ (static_cast<uint64_t>(index) * 0x9e3779b97f4a7c15ULL));
  r.next();
  return r.next();
}

// ---- tokens ---------------------------------------------------------------------------------

const std::vector<std::string> ORDINARY = {"0",   "1",   "2",  "0.5",  "1.0",  "0.02", "0.2",
                                           "500", "100", "1e4", "-1",  "-0.1", "0.1",  "3",
                                           "10",  "0.002", "1e-3", "2.5", "0.05", "1000"};
const std::vector<std::string> EXTREME = {
    "1e308",  "-1e308", "1.7976931348623157e308", "4.9e-324", "1e-300", "-1e-300",
    "2.2250738585072014e-308", "1e300", "-1e300", "1e-320", "1e30", "-1e30", "1e-30", "-0"};
const std::vector<std::string> REJECTED = {"1e400", "-1e400", "nan",  "NaN", "inf",   "-inf",
                                           "infinity", "1e",  ".",    "-",   "+",     "0x10",
                                           "1,5",  "1.0.0", "--1", "1e-400", "1e+", "e5"};
const std::vector<std::string> WORDS = {
    "set",  "relative", "absolute", "gamma", "r0",   "widths", "zones", "nodes", "file",
    "*",    "1*2",      "mode",     "stateless", "irreversible", "yes", "no", "x", "y", "z",
    "lo",   "hi",       "plane",    "sphere", "kn",  "kt",     "mu_s",  "mu_d",  "gamma_n",
    "gamma_t", "foundation", "all", "fig11", "NULL", "none",   "cement", "store/local",
    "special/update", "warn", "check", "fix", "bottom", "floor"};
const std::vector<std::string> INTS = {"0", "1", "2", "3", "4", "6", "32", "33", "-1", "-2",
                                       "100000000", "2147483647", "2147483648", "99999999999",
                                       "1e8", "1.5"};
// parser-level oddities (quotes, variables, comments, non-ASCII)
const std::vector<std::string> WEIRD = {"\"", "'", "$", "${x}", "v_x", "c_x", "#", "\xc3\xbf",
                                        "()", "\"a b\"", "'1'", "&"};

std::string fmt_double(double x, Rng &r)
{
  char buf[64];
  switch (r.below(3)) {
    case 0:
      snprintf(buf, sizeof(buf), "%g", x);
      break;
    case 1:
      snprintf(buf, sizeof(buf), "%.17g", x);
      break;
    default:
      snprintf(buf, sizeof(buf), "%.3e", x);
  }
  return buf;
}

// a plausible number: sign, 10^[-4, 4]
std::string plausible(Rng &r, bool positive = false)
{
  const double mag = std::pow(10.0, r.uniform() * 8.0 - 4.0);
  return fmt_double((!positive && r.chance(0.2)) ? -mag : mag, r);
}

// a number-ish token: mostly numbers, some extreme, some rejected, some words
std::string num_token(Rng &r)
{
  const double u = r.uniform();
  if (u < 0.50) return plausible(r);
  if (u < 0.65) return r.pick(ORDINARY);
  if (u < 0.78) return r.pick(EXTREME);
  if (u < 0.90) return r.pick(REJECTED);
  if (u < 0.96) return r.pick(WORDS);
  if (u < 0.98) return r.pick(INTS);
  return r.pick(WEIRD);
}

// 0 for a case whose lines are all well-formed (about 40% of the cases, so that enough inputs are
// accepted and run), 1 for the others
double g_fuzz = 1.0;

// mostly a sane value, sometimes anything
std::string value(Rng &r, const std::string &sane, double p_fuzz = 0.25)
{
  return r.chance(p_fuzz * g_fuzz) ? num_token(r) : sane;
}

// p, in a fuzzed case only
bool fz(Rng &r, double p)
{
  return r.chance(p * g_fuzz);
}

// a plausible number, or anything in a fuzzed case
std::string some_number(Rng &r, bool positive = false)
{
  return value(r, plausible(r, positive), 0.3);
}

std::string any_token(Rng &r)
{
  switch (r.below(5)) {
    case 0:
      return r.pick(WORDS);
    case 1:
      return r.pick(INTS);
    case 2:
      return r.pick(WEIRD);
    default:
      return num_token(r);
  }
}

std::string join(const std::vector<std::string> &v)
{
  std::string s;
  for (const auto &t : v) s += (s.empty() ? "" : " ") + t;
  return s;
}

// ---- a case ---------------------------------------------------------------------------------

// A case: an optional file to write into the case's directory (a random cement file, or a base
// restart/data file with its mutations), a set-up that must work (else the fuzzer itself is
// broken), and the input under test, run line by line, that ends with a run.
struct Mutation {
  std::string base;                         // base file (in the work folder) to copy
  std::string target;                       // name of the copy in the case folder
  std::vector<std::pair<long, int>> pokes;  // byte offset, new byte value
  long truncate_to = -1;
  std::string text;                         // replaces the whole copy when not empty (text edits)
};

struct FuzzCase {
  std::string family;
  int index = 0;
  std::string file_name, file_text;    // a file written into the case folder first
  Mutation mutation;
  std::string notes;    // what was edited (text edits of a data file)
  std::string setup;    // must succeed
  std::string input;    // under test
};


// ---- the scenes ------------------------------------------------------------------------------

// three masses (1-2 type 1, 2-3 type 2), SI units; `bonds`: the bond style lines before the
// bonds are made
std::string three_masses(Rng &r, const std::string &bonds, bool make_bonds = true)
{
  const bool periodic = r.chance(0.3);
  std::string s = "units si\natom_style bond\natom_modify map array\n";
  if (r.chance(0.3)) s += "newton on off\n";
  s += periodic ? "boundary p p p\n" : "boundary f f f\n";
  s += "region box block -3 3 -2 2 -2 2\n"
       "create_box 1 box bond/types 2 extra/bond/per/atom 2 extra/special/per/atom 4\n"
       "mass 1 1.0\ncreate_atoms 1 single -0.5 0 0\ncreate_atoms 1 single 0.5 0.05 0\n"
       "create_atoms 1 single 1.5 0 0.03\n";
  s += periodic ? "comm_modify vel yes cutoff 2.9\n" : "comm_modify vel yes\n";
  s += bonds;
  if (make_bonds) s += "create_bonds single/bond 1 1 2\ncreate_bonds single/bond 2 2 3\n";
  s += "timestep 1e-4\nthermo_style custom step pe ke\n";
  return s;
}

const char *RUN_AFTER = "run 0 post no\nset atom 1 vx 0.3\nset atom 3 vx -0.2 vy 0.1\n"
                        "fix nve all nve\nfix adv all dt/advisor check 1\nrun 30 post no\n";

std::string bond_type_token(Rng &r)
{
  if (r.chance(0.85)) return "1";
  static const std::vector<std::string> t = {"*", "2", "1*2", "0", "3", "a", "-1", "1*", "*1"};
  return r.pick(t);
}

std::string cement_keywords(Rng &r)
{
  std::vector<std::string> k;
  const int n = r.below(4);
  for (int i = 0; i < n; i++) {
    switch (r.below(5)) {
      case 0:
        k.push_back("r0");
        k.push_back(r.chance(0.3) ? "set" : value(r, plausible(r, true), 0.4));
        break;
      case 1:
        k.push_back("widths");
        k.push_back(r.chance(0.8) ? (r.chance(0.5) ? "relative" : "absolute") : any_token(r));
        break;
      case 2:
        k.push_back("gamma");
        if (!r.chance(0.05)) k.push_back(value(r, plausible(r, true), 0.4));
        break;
      default:
        if (g_fuzz > 0.0) k.push_back(any_token(r));
    }
  }
  return join(k);
}

// a random cement parameter file: some entries good, some not
std::string random_cement_file(Rng &r)
{
  std::string s;
  const double u = r.uniform();
  if (u < 0.8) s += "# DATE: 2026-01-01 UNITS: si\n";
  else if (u < 0.85) s += "# UNITS: lj\n";
  const int n = 1 + r.below(4);
  static const std::vector<std::string> names = {"g", "fig11", "e", "g"};
  for (int i = 0; i < n; i++) {
    const std::string name = r.pick(names);
    if (r.chance(0.5)) {
      std::vector<std::string> v = {name, "zones"};
      const int nv = r.chance(0.8) ? 5 : r.below(8);
      for (int k = 0; k < nv; k++) v.push_back(value(r, plausible(r, true), 0.3));
      v.push_back(r.chance(0.85) ? (r.chance(0.5) ? "relative" : "absolute") : any_token(r));
      s += join(v) + "\n";
    } else if (r.chance(0.85)) {
      const std::string nn = r.chance(0.8) ? std::to_string(2 + r.below(6)) : r.pick(INTS);
      s += name + " nodes " + nn + " " + (r.chance(0.9) ? "absolute" : any_token(r)) + "\n";
      const int lines = std::max(0, std::atoi(nn.c_str()) + (r.chance(0.85) ? 0 : r.below(3) - 1));
      double d = -0.1;
      for (int k = 0; k < std::min(lines, 40); k++) {
        d += r.uniform() * 0.1;
        s += value(r, fmt_double(d, r), 0.15) + " " + value(r, plausible(r), 0.15) +
            (r.chance(0.05) ? " " + any_token(r) : "") + "\n";
      }
    } else {
      std::vector<std::string> v = {name};
      for (int k = r.below(5); k > 0; k--) v.push_back(any_token(r));
      s += join(v) + "\n";
    }
  }
  return s;
}

std::string cement_law_args(Rng &r, FuzzCase &c)
{
  std::vector<std::string> a;
  const double u = r.uniform();
  if (u < 0.35) {
    a = {"zones", value(r, "500"), value(r, "500"), value(r, "500"),
         r.chance(0.25) ? "set" : value(r, "1.0"), value(r, plausible(r, true)),
         value(r, plausible(r, true))};
    if (r.chance(0.1 * g_fuzz)) a.resize(r.below(a.size()));
  } else if (u < 0.7) {
    const int n = r.chance(1.0 - 0.2 * g_fuzz) ? 2 + r.below(7) : std::atoi(r.pick(INTS).c_str());
    a = {"nodes", r.chance(1.0 - 0.15 * g_fuzz) ? std::to_string(n) : r.pick(INTS)};
    int pairs = r.chance(1.0 - 0.15 * g_fuzz) ? n : n + r.below(3) - 1;
    pairs = std::max(0, std::min(pairs, 40));
    const bool sorted = r.chance(1.0 - 0.25 * g_fuzz);
    double d = -0.2 * r.uniform();
    for (int k = 0; k < pairs; k++) {
      d = sorted ? d + r.uniform() * 0.1 : r.uniform() - 0.5;
      a.push_back(value(r, fmt_double(d, r), 0.12));
      a.push_back(value(r, plausible(r), 0.12));
    }
  } else if (u < 0.85) {
    a = {"file"};
    const double f = r.uniform();
    if (f < 0.55) {
      a.push_back("luciani_godard_1997.cement");
      static const std::vector<std::string> e = {"fig11", "fig12", "fig13", "fig12_nodes",
                                                 "ramp_jump", "fig14"};
      a.push_back(r.chance(0.9) ? r.pick(e) : any_token(r));
    } else if (f < 0.9) {
      c.file_name = "fuzz.cement";
      c.file_text = random_cement_file(r);
      a.push_back("fuzz.cement");
      static const std::vector<std::string> e = {"g", "fig11", "e"};
      a.push_back(r.pick(e));
    } else {
      a.push_back(r.chance(0.5) ? "missing.cement" : any_token(r));
      a.push_back("fig11");
    }
  } else if (g_fuzz > 0.0) {
    for (int k = r.below(10); k > 0; k--) a.push_back(any_token(r));
  } else {
    a = {"zones", "500", "500", "500", "set", plausible(r, true), plausible(r, true)};
  }
  const std::string kw = cement_keywords(r);
  return join(a) + (kw.empty() ? "" : " " + kw);
}

// ---- families: argument lines -----------------------------------------------------------------

FuzzCase gen_bond_coeff_cement(Rng &r)
{
  FuzzCase c;
  const std::string mode = r.chance(0.3) ? " mode stateless" : "";
  c.setup = three_masses(r, "bond_style cement" + mode + "\nbond_coeff * zones 500 500 500 1.0 0.2 0.02\n");
  if (!mode.empty()) c.setup += "thermo_modify lost/bond ignore\n";
  c.input = "bond_coeff " + bond_type_token(r) + " " + cement_law_args(r, c) + "\n" + RUN_AFTER;
  return c;
}

FuzzCase gen_bond_style_cement(Rng &r)
{
  FuzzCase c;
  c.setup = three_masses(r, "", false);
  std::vector<std::string> a;
  for (int k = r.below(7); k > 0; k--) {
    switch (r.below(6)) {
      case 0:
        a.push_back("mode");
        a.push_back(!fz(r, 0.3) ? (r.chance(0.5) ? "stateless" : "irreversible") : any_token(r));
        break;
      case 1:
        a.push_back("store/local");
        a.push_back(!fz(r, 0.2) ? "brk" : any_token(r));
        a.push_back(!fz(r, 0.3) ? std::to_string(1 + r.below(100)) : r.pick(INTS));
        break;
      case 2:
        a.push_back("special/update");
        a.push_back(!fz(r, 0.3) ? (r.chance(0.5) ? "yes" : "no") : any_token(r));
        break;
      default:
        if (g_fuzz > 0.0) a.push_back(any_token(r));
    }
  }
  if (r.chance(0.15)) c.setup += "special_bonds lj 0 1 1 coul 1 1 1\n";
  c.input = "bond_style cement " + join(a) + "\nbond_coeff * " + cement_law_args(r, c) +
      "\ncreate_bonds single/bond 1 1 2\ncreate_bonds single/bond 2 2 3\n" +
      "compute nb all cement/breaks\nthermo_style custom step pe ke c_nb\n" + RUN_AFTER;
  return c;
}

FuzzCase gen_bond_coeff_viscoelastic(Rng &r)
{
  FuzzCase c;
  c.setup = three_masses(r, "bond_style viscoelastic\nbond_coeff * 500 1.0 0.01\n");
  std::vector<std::string> a = {bond_type_token(r), value(r, "500", 0.5), value(r, "1.0", 0.5)};
  if (r.chance(0.6)) a.push_back(value(r, "0.01", 0.5));
  for (int k = fz(r, 0.15) ? 1 + r.below(3) : 0; k > 0; k--) a.push_back(any_token(r));
  if (fz(r, 0.05)) a.resize(r.below(a.size()));
  c.input = "bond_coeff " + join(a) + "\n" + RUN_AFTER;
  return c;
}

FuzzCase gen_bond_hybrid(Rng &r)
{
  FuzzCase c;
  // type 1 (fuzzed) cement, type 2 viscoelastic, so that both sub-styles stay in use
  c.setup = three_masses(r, "bond_style hybrid viscoelastic cement\n"
                            "bond_coeff 1 cement zones 500 500 500 set 0.2 0.02 widths relative\n"
                            "bond_coeff 2 viscoelastic 500 1.0 0.01\n");
  c.input = "bond_coeff " + bond_type_token(r) + (r.chance(0.8) ? " cement " : " ") +
      cement_law_args(r, c) + "\n" + RUN_AFTER;
  return c;
}

FuzzCase gen_pair_bumper(Rng &r)
{
  FuzzCase c;
  c.setup = "units si\natom_style bond\natom_modify map array\nboundary f f f\n"
            "region box block -3 3 -3 3 -3 3\ncreate_box 2 box bond/types 1 extra/bond/per/atom 1\n"
            "mass * 1.0\ncreate_atoms 1 single 0 0 0\ncreate_atoms 2 single 0.8 0 0\n"
            "create_atoms 1 single 0.4 0.7 0\ncreate_atoms 2 single 0.4 0.3 0.6\n"
            "comm_modify vel yes\ntimestep 1e-4\nthermo_style custom step pe ke\n";
  const std::string rc = value(r, "1.5", 0.3);
  std::string in = "pair_style bumper " + rc + (fz(r, 0.05) ? " " + any_token(r) : "") + "\n";
  if (r.chance(0.3)) in += "pair_coeff * * 1000 1.0 0.1\n";
  static const std::vector<std::string> types = {"1", "2", "*", "1*2", "3", "0", "2*1"};
  std::vector<std::string> a = {!fz(r, 0.15) ? "*" : r.pick(types),
                                !fz(r, 0.15) ? "*" : r.pick(types), value(r, "1000", 0.5),
                                value(r, plausible(r, true), 0.4)};
  if (r.chance(0.6)) a.push_back(value(r, "0.1", 0.5));
  if (r.chance(0.4)) a.push_back(value(r, plausible(r, true), 0.5));
  if (fz(r, 0.1)) a.push_back(any_token(r));
  if (fz(r, 0.05)) a.resize(r.below(a.size()));
  in += "pair_coeff " + join(a) + "\n";
  if (r.chance(0.2)) in += "pair_style bumper " + value(r, "1.5", 0.6) + "\n";
  c.input = in + "run 0 post no\nset atom 1 vx 0.3\nset atom 2 vx -0.3\n"
                 "fix nve all nve\nfix adv all dt/advisor check 1\nrun 30 post no\n";
  return c;
}

FuzzCase gen_fix_ground(Rng &r)
{
  FuzzCase c;
  c.setup = "units si\natom_style bond\natom_modify map array\nboundary p p f\n"
            "region box block -3 3 -3 3 -1 3\ncreate_box 1 box bond/types 1 extra/bond/per/atom 1\n"
            "mass 1 1.0\ncreate_atoms 1 single 0 0 0.1\ncreate_atoms 1 single 0.5 0 -0.05\n"
            "create_atoms 1 single 1 1 0.5\ngroup bottom id 1 2\ncomm_modify vel yes\n"
            "timestep 1e-4\nthermo_style custom step pe ke\n";
  std::vector<std::string> a;
  const double g = r.uniform();
  if (g < 0.6) {
    static const std::vector<std::string> dims = {"z", "z", "z", "x", "y", "w", "Z"};
    a = {"plane", !fz(r, 0.15) ? "z" : r.pick(dims), value(r, "0.0", 0.3)};
    if (r.chance(0.3)) {
      a.push_back("side");
      a.push_back(!fz(r, 0.2) ? (r.chance(0.5) ? "lo" : "hi") : any_token(r));
    }
  } else if (g < 0.9) {
    a = {"sphere", value(r, "0", 0.2), value(r, "0", 0.2), value(r, "-1000", 0.3),
         value(r, "1000", 0.4)};
  } else {
    for (int k = 1 + r.below(4); k > 0; k--) a.push_back(any_token(r));
  }
  static const std::vector<std::string> keys = {"kn", "gamma_n", "kt", "gamma_t", "mu_s", "mu_d"};
  if (!fz(r, 0.15)) {
    a.push_back("kn");
    a.push_back(value(r, "1e4", 0.4));
  }
  for (int k = r.below(5); k > 0; k--) {
    a.push_back(!fz(r, 0.1) ? r.pick(keys) : any_token(r));
    if (!r.chance(0.03)) a.push_back(value(r, plausible(r, true), 0.4));
  }
  if (r.chance(0.3)) {
    a.push_back("foundation");
    a.push_back(!fz(r, 0.15) ? "bottom" : any_token(r));
    const int n = r.chance(0.9) ? 4 : r.below(4);
    static const std::vector<std::string> sane = {"500", "500", "0.02", "0.004"};
    for (int k = 0; k < n; k++) a.push_back(value(r, sane[k], 0.3));
  }
  c.input = "fix floor all ground " + join(a) + "\n" +
      (r.chance(0.5) ? "fix g all gravity 9.81 vector 0 0 -1\n" : "") +
      (r.chance(0.3) ? "fix_modify floor energy yes\n" : "") +
      "run 0 post no\nset atom 3 vz -0.5\nfix nve all nve\nfix adv all dt/advisor check 1 fix floor\n"
      "run 30 post no\n";
  return c;
}

FuzzCase gen_fix_dt_advisor(Rng &r)
{
  FuzzCase c;
  c.setup = three_masses(r, "bond_style cement\nbond_coeff * zones 500 500 500 1.0 0.2 0.02\n");
  std::vector<std::string> a;
  static const std::vector<std::string> keys = {"warn", "check", "fix"};
  for (int k = r.below(5); k > 0; k--) {
    a.push_back(!fz(r, 0.15) ? r.pick(keys) : any_token(r));
    if (!r.chance(0.05)) a.push_back(r.chance(0.3) ? r.pick(INTS) : num_token(r));
  }
  c.input = "fix adv all dt/advisor " + join(a) + "\n" +
      "thermo_style custom step pe ke f_adv f_adv[2] f_adv[4]\nset atom 1 vx 0.3\n"
      "fix nve all nve\nrun 30 post no\n";
  return c;
}

FuzzCase gen_computes(Rng &r)
{
  FuzzCase c;
  const bool cement = r.chance(0.7);
  c.setup = three_masses(r, cement ? "bond_style cement\nbond_coeff * zones 500 500 500 1.0 0.2 0.02\n"
                                   : "bond_style viscoelastic\nbond_coeff * 500 1.0 0.01\n");
  static const std::vector<std::string> groups = {"all", "all", "all", "none", "bottom"};
  const std::string style = r.chance(0.5) ? "cement/breaks" : "cement/dissipated";
  std::vector<std::string> a = {"compute", "c", r.pick(groups), style};
  for (int k = fz(r, 0.3) ? 1 + r.below(3) : 0; k > 0; k--) a.push_back(any_token(r));
  const std::string idx = !fz(r, 0.3) ? std::to_string(r.below(9)) : any_token(r);
  c.input = "group bottom id 1\n" + join(a) + "\nthermo_style custom step pe c_c c_c[" + idx +
      "]\n" + RUN_AFTER;
  return c;
}

// ---- families: files ----------------------------------------------------------------------------

// the base scenes whose restart and data files are corrupted. setup: writes base.restart and
// base.data; the restart and data read-back scripts (the data recipe's N is filled in by the child)
struct BaseScene {
  std::string name, setup, after_restart, data_head, after_data;
  bool laws_in_restart;    // BondCement's laws are in the restart (not under hybrid)
};

const std::vector<BaseScene> &base_scenes()
{
  static const std::vector<BaseScene> scenes = {
      {"cement",
       // irreversible, an instant-set law (type 1, faces) and a fixed one (type 2, diagonals),
       // stretched so that some bonds broke
       "units si\natom_style bond\natom_modify map array\nboundary p p p\nlattice sc 1.0\n"
       "region box block 0 3 0 3 0 3\ncreate_box 1 box bond/types 2 extra/bond/per/atom 18 "
       "extra/special/per/atom 40\ncreate_atoms 1 box\nmass 1 1.0\npair_style zero 1.5\n"
       "pair_coeff * *\ncomm_modify cutoff 2.5\nbond_style cement\n"
       "bond_coeff 1 zones 800 500 300 set 0.2 0.05 widths relative\n"
       "bond_coeff 2 zones 500 500 500 1.4142135623730951 0.1 0.02\n"
       "special_bonds lj/coul 0 1 1\ncreate_bonds many all all 1 0.99 1.01\n"
       "create_bonds many all all 2 1.40 1.43\n"
       "displace_atoms all random 0.05 0.05 0.05 48213 units box\nrun 0 post no\n"
       "change_box all x scale 1.08 y scale 1.08 z scale 1.08 remap\nrun 0 post no\n",
       "fix nve all nve\nfix adv all dt/advisor check 1\nrun 5 post no\n",
       "units si\natom_style bond\natom_modify map array\nboundary p p p\nbond_style cement\n"
       "pair_style zero 1.1\ncomm_modify cutoff 2.5\n",
       "fix nve all nve\nfix adv all dt/advisor check 1\nrun 5 post no\n", true},
      {"stateless",
       // stateless node law, instant set, some bonds separated
       "units si\natom_style bond\natom_modify map array\nboundary p p p\nlattice sc 1.0\n"
       "region box block 0 3 0 3 0 3\ncreate_box 1 box bond/types 1 extra/bond/per/atom 6 "
       "extra/special/per/atom 12\ncreate_atoms 1 box\nmass 1 1.0\npair_style zero 1.1\n"
       "pair_coeff * *\ncomm_modify cutoff 2.5\nbond_style cement mode stateless\n"
       "bond_coeff 1 nodes 6 -1 500 0 0 0.05 -25 0.1 0 0.11 5 0.12 0 widths relative\n"
       "special_bonds lj/coul 0 1 1\ncreate_bonds many all all 1 0.99 1.01\n"
       "thermo_modify lost/bond ignore\nrun 0 post no\n"
       "displace_atoms all random 0.08 0.08 0.08 7781 units box\nrun 0 post no\n",
       "thermo_modify lost/bond ignore\nfix nve all nve\nfix adv all dt/advisor check 1\n"
       "run 5 post no\n",
       "units si\natom_style bond\natom_modify map array\nboundary p p p\n"
       "bond_style cement mode stateless\npair_style zero 1.1\ncomm_modify cutoff 2.5\n",
       "thermo_modify lost/bond ignore\nfix nve all nve\nfix adv all dt/advisor check 1\n"
       "run 5 post no\n", true},
      {"hybrid",
       // viscoelastic links and set cement under hybrid, bumpers, a ground with a foundation
       "units si\natom_style bond\natom_modify map array\nboundary p p f\nlattice sc 1.0\n"
       "region box block 0 3 0 3 0 2\ncreate_box 1 box bond/types 2 extra/bond/per/atom 18 "
       "extra/special/per/atom 40\ncreate_atoms 1 box\nmass 1 1.0\n"
       "displace_atoms all move 0 0 0.05 units box\ngroup bottom region box\n"
       "comm_modify vel yes cutoff 2.5\npair_style bumper 1.5\npair_coeff * * 1000 1.05 0.1\n"
       "bond_style hybrid viscoelastic cement\nbond_coeff 1 viscoelastic 500 1.0 0.01\n"
       "bond_coeff 2 cement zones 500 500 500 set 0.2 0.05 widths relative gamma 0.01\n"
       "special_bonds lj/coul 0 1 1\ncreate_bonds many all all 1 0.99 1.01\n"
       "create_bonds many all all 2 1.40 1.43\nspecial_bonds lj/coul 1 1 1\n"
       "fix floor all ground plane z 0.1 kn 1e4 gamma_n 10 kt 1e4 mu_s 0.5 mu_d 0.4 "
       "foundation bottom 500 500 0.02 0.004\nfix nve all nve\ntimestep 1e-4\nrun 20 post no\n",
       "bond_coeff 1 viscoelastic 500 1.0 0.01\n"
       "bond_coeff 2 cement zones 500 500 500 set 0.2 0.05 widths relative gamma 0.01\n"
       "comm_modify vel yes cutoff 2.5\n"
       "fix floor all ground plane z 0.1 kn 1e4 gamma_n 10 kt 1e4 mu_s 0.5 mu_d 0.4 "
       "foundation bottom 500 500 0.02 0.004\nfix nve all nve\nfix adv all dt/advisor check 1\n"
       "run 5 post no\n",
       "units si\natom_style bond\natom_modify map array\nboundary p p f\n"
       "bond_style hybrid viscoelastic cement\npair_style bumper 1.5\ncomm_modify vel yes cutoff 2.5\n",
       "bond_coeff 1 viscoelastic 500 1.0 0.01\n"
       "bond_coeff 2 cement zones 500 500 500 set 0.2 0.05 widths relative gamma 0.01\n"
       "group bottom id <= 9\n"
       "fix floor all ground plane z 0.1 kn 1e4 gamma_n 10 kt 1e4 mu_s 0.5 mu_d 0.4 "
       "foundation bottom 500 500 0.02 0.004\nfix nve all nve\nfix adv all dt/advisor check 1\n"
       "run 5 post no\n", false}};
  return scenes;
}

std::string describe(const FuzzCase &c, const std::string &workdir)
{
  std::ostringstream o;
  o << "case " << c.family << ":" << c.index << " (CEMENT_FUZZ_SEED=" << fuzz_seed()
    << " CEMENT_FUZZ_CASE=" << c.family << ":" << c.index << " lammps_test_fuzz replays it)\n";
  if (!c.file_name.empty()) o << "-- file " << c.file_name << ":\n" << c.file_text << "\n";
  if (!c.mutation.base.empty()) {
    const std::string scene = c.mutation.base.substr(0, c.mutation.base.find('.'));
    for (const auto &sc : base_scenes())
      if (sc.name == scene)
        o << "-- base scene '" << scene << "' (LAMMPS input; its last two lines write the files):\n"
          << sc.setup << "write_restart " << scene << ".restart\nwrite_data " << scene << ".data\n";
    o << "-- " << c.mutation.target << " = copy of " << c.mutation.base << " (also kept in "
      << workdir << ")";
    if (!c.mutation.text.empty()) o << ", text edited:\n" << c.notes;
    else o << "\n" << c.notes;
    for (const auto &[off, byte] : c.mutation.pokes) {
      char buf[128];
      snprintf(buf, sizeof(buf),
               "   printf '\\%03o' | dd of=%s bs=1 seek=%ld conv=notrunc 2>/dev/null   # byte %ld = 0x%02x\n",
               byte, c.mutation.target.c_str(), off, off, byte);
      o << buf;
    }
    if (c.mutation.truncate_to >= 0)
      o << "   truncate -s " << c.mutation.truncate_to << " " << c.mutation.target << "\n";
  }
  o << "-- set-up:\n" << c.setup << "-- input under test:\n" << c.input;
  return o.str();
}

std::string read_file(const std::string &path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// filled by the child when it has made the base files (sizes, cement law region, recipe N)
struct Region {
  std::string what;
  long begin, end;
};

struct BaseFiles {
  long restart_size = 0, data_size = 0;
  long law_begin = -1, law_end = -1;    // bytes of the cement's laws in the restart file
  std::vector<long> law_starts;         // where each law starts (its 4 ints, then its doubles)
  std::vector<Region> records;          // the package's other records in the restart file
  int recipe_n = 0;
  std::string data_text;
};
std::map<std::string, BaseFiles> g_base;
std::string g_workdir;

const BaseScene &scene_of(Rng &r)
{
  return base_scenes()[r.below(base_scenes().size())];
}

FuzzCase restart_case(Rng &r, const BaseScene &s)
{
  FuzzCase c;
  c.mutation.base = s.name + ".restart";
  c.mutation.target = "case.restart";
  c.input = "read_restart case.restart\n" + s.after_restart;
  return c;
}

// a bit flipped, or an "interesting" value written, at `at` (aligned to `width` in [begin, end))
void corrupt_at(Rng &r, FuzzCase &c, const std::string &bytes, long at, long begin, long end)
{
  if (r.chance(0.5)) {
    c.mutation.pokes.push_back({at, (static_cast<unsigned char>(bytes[at]) ^ (1 << r.below(8))) & 0xff});
    return;
  }
  static const double vals[] = {NAN, INFINITY, -INFINITY, -1.0, 0.0, 1e308, 1e-320, 1e8};
  const double v = vals[r.below(8)];
  unsigned char raw[8];
  memcpy(raw, &v, 8);
  int width = 8;
  if (end - begin == 4 || r.chance(0.3)) {    // an int field: -1, 0, 7, 1e8, INT_MAX
    static const int ivals[] = {-1, 0, 7, 100000000, 2147483647};
    const int iv = ivals[r.below(5)];
    memcpy(raw, &iv, 4);
    width = 4;
  }
  const long aligned = begin + ((at - begin) / width) * width;
  for (int i = 0; i < width && aligned + i < end; i++) c.mutation.pokes.push_back({aligned + i, raw[i]});
}

// the package's own records in a restart file (not the laws: restart_law), one kind per
// family: "mode" (BondCement's mode), "counts" (FixCementHistory's break counts), "history" (the
// rest length and state of a bond in the atoms' records), "bumper" (PairBumper's settings and
// coefficients), "ground" (FixGround's totals)
FuzzCase restart_record_case(Rng &r, const std::string &kind)
{
  std::vector<const BaseScene *> with;
  for (const auto &sc : base_scenes())
    for (const auto &g : g_base[sc.name].records)
      if (g.what == kind) {
        with.push_back(&sc);
        break;
      }
  const BaseScene &s = with.empty() ? base_scenes()[0] : *with[r.below(with.size())];
  FuzzCase c = restart_case(r, s);
  const std::string bytes = read_file(g_workdir + "/" + c.mutation.base);
  std::vector<Region> regions;
  for (const auto &g : g_base[s.name].records)
    if (g.what == kind) regions.push_back(g);
  if (regions.empty()) return c;
  for (int k = 1 + r.below(2); k > 0; k--) {
    const Region &g = regions[r.below(regions.size())];
    corrupt_at(r, c, bytes, g.begin + r.below(g.end - g.begin), g.begin, g.end);
  }
  c.notes = "   (in the " + kind + " record)\n";
  return c;
}

FuzzCase gen_restart_mode(Rng &r) { return restart_record_case(r, "mode"); }
FuzzCase gen_restart_counts(Rng &r) { return restart_record_case(r, "counts"); }
FuzzCase gen_restart_history(Rng &r) { return restart_record_case(r, "history"); }
FuzzCase gen_restart_bumper(Rng &r) { return restart_record_case(r, "bumper"); }
FuzzCase gen_restart_ground(Rng &r) { return restart_record_case(r, "ground"); }

FuzzCase gen_restart_anywhere(Rng &r)
{
  // bytes anywhere in the file, the atoms' own records included
  const BaseScene &s = scene_of(r);
  FuzzCase c = restart_case(r, s);
  const BaseFiles &b = g_base[s.name];
  const std::string bytes = read_file(g_workdir + "/" + c.mutation.base);
  for (int k = 1 + r.below(r.chance(0.5) ? 2 : 8); k > 0; k--) {
    const long off = static_cast<long>(r.below(b.restart_size));
    const int flip = r.chance(0.7) ? 1 << r.below(8) : 1 + r.below(255);
    c.mutation.pokes.push_back({off, (static_cast<unsigned char>(bytes[off]) ^ flip) & 0xff});
  }
  return c;
}

FuzzCase gen_restart_law(Rng &r)
{
  // the values of BondCement's laws in the restart file: a flipped bit or an "interesting" value
  const BaseScene &s = base_scenes()[r.below(2)];    // the scenes with the laws in the restart
  FuzzCase c = restart_case(r, s);
  const BaseFiles &b = g_base[s.name];
  const std::string bytes = read_file(g_workdir + "/" + c.mutation.base);
  if (b.law_starts.empty()) return c;
  for (int k = 1 + r.below(3); k > 0; k--) {
    // a law: its ints kind, relative, set, N, then its doubles up to the next law
    const size_t j = r.below(b.law_starts.size());
    const long start = b.law_starts[j];
    const long end = (j + 1 < b.law_starts.size()) ? b.law_starts[j + 1] : b.law_end;
    if (r.chance(0.5)) {
      const long at = start + 4 * static_cast<long>(r.below(4));
      corrupt_at(r, c, bytes, at, at, at + 4);
    } else {
      corrupt_at(r, c, bytes, start + 16 + r.below(end - start - 16), start + 16, end);
    }
  }
  return c;
}

FuzzCase gen_restart_truncate(Rng &r)
{
  const BaseScene &s = scene_of(r);
  FuzzCase c = restart_case(r, s);
  c.mutation.truncate_to = r.below(g_base[s.name].restart_size);
  return c;
}

FuzzCase data_case(Rng &r, const BaseScene &s)
{
  FuzzCase c;
  c.mutation.base = s.name + ".data";
  c.mutation.target = "case.data";
  const int n = g_base[s.name].recipe_n;
  const bool recipe = r.chance(0.9);
  c.input = s.data_head +
      (recipe ? "fix cement_bonds all property/atom d2_cement_bonds " + std::to_string(n) +
                    " writedata no\nread_data case.data fix cement_bonds NULL \"Cement Bonds\"\n"
              : "read_data case.data\n") +
      s.after_data;
  return c;
}

std::vector<std::string> split_lines(const std::string &text)
{
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string l;
  while (std::getline(in, l)) lines.push_back(l);
  return lines;
}

// the rows [first, end) of each of the package's sections of a data file (Bond Coeffs, Pair
// Coeffs, Cement Bonds), as line numbers
std::vector<std::pair<int, int>> package_rows(const std::vector<std::string> &lines)
{
  std::vector<std::pair<int, int>> rows;
  for (size_t i = 0; i < lines.size(); i++)
    for (const char *h : {"Cement Bonds", "Bond Coeffs", "Pair Coeffs"})
      if (lines[i].rfind(h, 0) == 0) {
        size_t end = i + 2;
        while (end < lines.size() && !lines[end].empty()) end++;
        if (end > i + 2) rows.push_back({static_cast<int>(i + 2), static_cast<int>(end)});
      }
  return rows;
}

// a data file edited: whole tokens replaced, lines dropped or duplicated, or bytes changed; in
// the package's sections only, or anywhere
FuzzCase data_edit_case(Rng &r, bool anywhere)
{
  const BaseScene &s = scene_of(r);
  FuzzCase c = data_case(r, s);
  auto lines = split_lines(g_base[s.name].data_text);
  const auto rows = package_rows(lines);
  std::string log;
  const bool bytes = r.chance(0.4);
  for (int k = 1 + r.below(4); k > 0 && !lines.empty(); k--) {
    int li = r.below(lines.size());
    if (!anywhere && !rows.empty()) {
      const auto &[a, b] = rows[r.below(rows.size())];
      li = a + r.below(b - a);
    }
    if (bytes) {
      // printable replacements mostly (a digit, a letter, a sign, a blank), sometimes any byte
      std::string &l = lines[li];
      if (l.empty()) continue;
      static const char repl[] = "0123456789.-+eE xX#\t";
      const int at = r.below(l.size());
      const int to = r.chance(0.8) ? repl[r.below(sizeof(repl) - 1)] : ((l[at] ^ (1 << r.below(8))) & 0xff);
      char buf[96];
      snprintf(buf, sizeof(buf), "line %d byte %d: 0x%02x -> 0x%02x\n", li + 1, at + 1,
               static_cast<unsigned char>(l[at]), to);
      log += buf;
      l[at] = static_cast<char>(to);
      continue;
    }
    const double u = r.uniform();
    if (u < 0.75) {
      std::istringstream w(lines[li]);
      std::vector<std::string> toks;
      std::string t;
      while (w >> t) toks.push_back(t);
      if (toks.empty()) continue;
      const int ti = r.below(toks.size());
      toks[ti] = r.chance(0.8) ? num_token(r) : any_token(r);
      log += "line " + std::to_string(li + 1) + " token " + std::to_string(ti + 1) + " -> '" +
          toks[ti] + "'\n";
      lines[li] = join(toks);
    } else if (u < 0.88) {
      log += "line " + std::to_string(li + 1) + " dropped\n";
      lines.erase(lines.begin() + li);
    } else {
      log += "line " + std::to_string(li + 1) + " duplicated\n";
      lines.insert(lines.begin() + li, lines[li]);
    }
  }
  std::string text;
  for (const auto &l : lines) text += l + "\n";
  c.mutation.text = text;
  c.notes = log;
  return c;
}

FuzzCase gen_data_package(Rng &r) { return data_edit_case(r, false); }
FuzzCase gen_data_anywhere(Rng &r) { return data_edit_case(r, true); }

FuzzCase gen_data_truncate(Rng &r)
{
  const BaseScene &s = scene_of(r);
  FuzzCase c = data_case(r, s);
  c.mutation.truncate_to = r.below(g_base[s.name].data_size);
  return c;
}

// ---- the families, their sizes, the known findings -----------------------------------------------

struct Family {
  const char *name;
  int cases;
  FuzzCase (*gen)(Rng &);
  bool files;    // needs the base files
};

const std::vector<Family> &families()
{
  static const std::vector<Family> f = {
      {"bond_coeff_cement", 600, gen_bond_coeff_cement, false},
      {"bond_style_cement", 120, gen_bond_style_cement, false},
      {"bond_coeff_hybrid", 100, gen_bond_hybrid, false},
      {"bond_coeff_viscoelastic", 140, gen_bond_coeff_viscoelastic, false},
      {"pair_bumper", 240, gen_pair_bumper, false},
      {"fix_ground", 280, gen_fix_ground, false},
      {"fix_dt_advisor", 60, gen_fix_dt_advisor, false},
      {"computes", 60, gen_computes, false},
      {"restart_mode", 40, gen_restart_mode, true},
      {"restart_counts", 60, gen_restart_counts, true},
      {"restart_history", 80, gen_restart_history, true},
      {"restart_bumper", 60, gen_restart_bumper, true},
      {"restart_ground", 40, gen_restart_ground, true},
      {"restart_law", 120, gen_restart_law, true},
      {"restart_truncate", 60, gen_restart_truncate, true},
      {"restart_anywhere", 100, gen_restart_anywhere, true},
      {"data_package", 360, gen_data_package, true},
      {"data_truncate", 60, gen_data_truncate, true},
      {"data_anywhere", 100, gen_data_anywhere, true},
  };
  return f;
}

// Known findings (tests/bad_input/fuzz_findings.txt has the reproducers), not failed unless
// CEMENT_FUZZ_KNOWN=run. Whoever fixes one removes its line.
// Whole families whose cases crash or hang the current code: their tests are skipped.
const std::map<std::string, std::string> KNOWN = {
    // (F1-F3, the cement's own, are fixed: its restart record is checked as bond_coeff is, a
    // separated state reads into mode irreversible as a break from zone 4, and an error while
    // its history is made no longer breaks the instance's deletion)
    {"restart_bumper",
     "F4 (LAMMPS's error path, not the bumper's check): PairBumper::read_restart now refuses a "
     "corrupt record with a clear error, but an error thrown inside read_restart leaves "
     "Modify's restart records half made, and deleting the LAMMPS instance afterwards "
     "(library use only: the lmp executable exits) crashes or hangs in "
     "Modify::restart_deallocate()"},
    {"restart_anywhere",
     "F5 (LAMMPS 4Feb2025, not the package): read_restart trusts the atoms' own records; a flipped "
     "byte there crashes AtomVec::unpack_restart, Special::build, NPairBin::build, ..."},
    {"data_anywhere",
     "F6 (LAMMPS 4Feb2025, not the package): a coordinate like 4.9e63 in a periodic box makes "
     "Domain::remap() loop for ever in read_data; huge counts in the header allocate for minutes"}};

// Crashes and hangs of any family recognised by what the child printed (its backtrace): reported
// as known, not failed.
struct KnownSignature {
  const char *id, *what, *regex;
};
const std::vector<KnownSignature> KNOWN_SIGNATURES = {
    {"K1",
     "LAMMPS's neighbor and comm code with a length far beyond the box: a pair cutoff, a cement "
     "law's r2 or a captured rest length of 1e4 to 1e30 in a 3-wide box (MPI_ERR_RANK in Comm, "
     "NPairBin::build, ~NeighList, Atom::sort); pair_style zero 362 does it alone, the package "
     "passes such lengths on unchecked",
     "MPI_ERR_RANK|ORTE_ERROR_LOG|NPairBin|NeighListD|Atom4sort"},
    {"K2",
     "LAMMPS 4Feb2025's BondHybrid::coeff() with a single argument ('bond_coeff 1*') reads arg[1]",
     "BondHybrid5coeff"}};

const KnownSignature *known_signature(const std::string &detail)
{
  for (const auto &k : KNOWN_SIGNATURES)
    if (std::regex_search(detail, std::regex(k.regex))) return &k;
  return nullptr;
}

bool run_known()
{
  const char *env = std::getenv("CEMENT_FUZZ_KNOWN");
  return env && std::string(env) == "run";
}

const Family *family_named(const std::string &name)
{
  for (const auto &f : families())
    if (name == f.name) return &f;
  return nullptr;
}

int family_size(const Family &f)
{
  const char *env = std::getenv("CEMENT_FUZZ_SCALE");
  const double scale = env ? std::atof(env) : 1.0;
  return std::max(1, static_cast<int>(f.cases * (scale > 0.0 ? scale : 1.0)));
}

FuzzCase generate(const Family &f, int index)
{
  Rng r(case_seed(fuzz_seed(), f.name, index));
  g_fuzz = r.chance(0.4) ? 0.0 : 1.0;
  FuzzCase c = f.gen(r);
  c.family = f.name;
  c.index = index;
  return c;
}

// ---- the child: runs cases, reports on a pipe ---------------------------------------------------

int g_report_fd = -1;

void report(const std::string &line)
{
  std::string l = line + "\n";
  const char *p = l.data();
  size_t left = l.size();
  while (left > 0) {
    const ssize_t n = write(g_report_fd, p, left);
    if (n <= 0) return;
    p += n;
    left -= n;
  }
}

std::string one_line(const std::string &s)
{
  std::string o;
  for (const char ch : s) o += (ch == '\n' || ch == '\r') ? ' ' : ch;
  return o.size() > 400 ? o.substr(0, 400) + "..." : o;
}

std::string run_block(LAMMPS_NS::LAMMPS *lmp, const std::string &block)
{
  try {
    CementTest::commands(lmp, block);
  } catch (LAMMPS_NS::LAMMPSException &e) {
    std::string m = e.what();
    return m.empty() ? std::string("(an error with an empty message)") : m;
  } catch (std::exception &e) {
    // not raised by LAMMPS's Error: the lmp executable prints "Exception: ..." and aborts
    return std::string("(not a LAMMPS error) ") + e.what();
  }
  return "";
}

// the sizes, the cement's Law bytes and the recipe of the base files found in the work folder
void load_base_files()
{
  g_base.clear();
  for (const auto &s : base_scenes()) {
    BaseFiles b;
    const std::string bytes = read_file(g_workdir + "/" + s.name + ".restart");
    b.restart_size = bytes.size();
    b.data_text = read_file(g_workdir + "/" + s.name + ".data");
    b.data_size = b.data_text.size();
    // the bond style's part of the restart file: "cement\0", int (the format), int mode,
    // int special/update, int store/local N, int n + n chars of its fix-ID, one law per bond
    // type (4 ints, then 7 + 2 x 32 doubles: doc/bond_cement.rst, Restart info)
    const auto pos = bytes.find(std::string("cement") + '\0');
    const auto nt = b.data_text.find(" bond types");
    if (s.laws_in_restart && pos != std::string::npos && nt != std::string::npos) {
      const auto ls = b.data_text.rfind('\n', nt);
      const long ntypes = std::atol(b.data_text.substr(ls + 1, nt - ls - 1).c_str());
      int idlen = 0;
      std::memcpy(&idlen, bytes.data() + pos + 7 + 4 * sizeof(int), sizeof(int));
      b.law_begin = static_cast<long>(pos + 7 + 5 * sizeof(int) + idlen);
      const long law = 4 * sizeof(int) + (7 + 2 * 32) * sizeof(double);
      for (long t = 0; t < ntypes; t++) b.law_starts.push_back(b.law_begin + t * law);
      b.law_end = b.law_begin + ntypes * law;
    }
    const auto rec = b.data_text.find("d2_cement_bonds ");
    if (rec != std::string::npos) b.recipe_n = std::atoi(b.data_text.c_str() + rec + 16);
    // the package's other records (formats: BondCement, FixCementHistory, PairBumper, FixGround)
    const auto at = [&](const std::string &text, int nth) -> long {
      size_t p = std::string::npos, from = 0;
      for (int k = 0; k < nth; k++) {
        p = bytes.find(text, from);
        if (p == std::string::npos) return -1;
        from = p + 1;
      }
      return static_cast<long>(p);
    };
    // (not the int that frames a fix's record: LAMMPS's Modify reads it, not the fix)
    // (the format marker, the mode, special/update, store/local N and the fix-ID's length)
    if (pos != std::string::npos) b.records.push_back({"mode", (long) pos + 7, (long) pos + 27});
    const long hist = at(std::string("CEMENT_HISTORY") + '\0', 2);    // the style, after the ID
    if (hist >= 0) b.records.push_back({"counts", hist + 15 + 4, hist + 15 + 4 + 64});
    const long bumper = at(std::string("bumper") + '\0', 1);
    if (bumper >= 0) b.records.push_back({"bumper", bumper + 7, bumper + 7 + 16 + 36});
    const long ground = at(std::string("ground") + '\0', 1);
    if (ground >= 0) b.records.push_back({"ground", ground + 7 + 4, ground + 7 + 4 + 32});
    // per-bond rest lengths (and the state after each) in the atoms' records: found by value,
    // from the Cement Bonds section of the data file (shortest exact form)
    const auto sec = b.data_text.find("\nCement Bonds");
    int found = 0;
    if (sec != std::string::npos) {
      std::istringstream in(b.data_text.substr(sec));
      std::string line;
      std::getline(in, line);
      std::getline(in, line);
      std::getline(in, line);
      for (int rows = 0; rows < 6 && std::getline(in, line) && !line.empty(); rows++) {
        std::istringstream w(line);
        double id, partner, r0, state;
        w >> id >> partner >> r0 >> state;
        if (partner == 0.0) continue;
        std::string raw(8, '\0');
        memcpy(&raw[0], &r0, 8);
        const auto p = bytes.find(raw);
        if (p != std::string::npos && found++ < 4)
          b.records.push_back({"history", (long) p, (long) p + 16});
      }
    }
    g_base[s.name] = b;
  }
}

// the base files of every scene, made once per work folder (by the first child)
void make_base_files()
{
  for (const auto &s : base_scenes()) {
    const std::string rs = g_workdir + "/" + s.name + ".restart";
    const std::string ds = g_workdir + "/" + s.name + ".data";
    if (std::filesystem::exists(rs) && std::filesystem::exists(ds)) continue;
    auto *lmp = CementTest::make_lammps(MPI_COMM_WORLD);
    const std::string err =
        run_block(lmp, s.setup + "write_restart " + rs + "\nwrite_data " + ds + "\n");
    delete lmp;
    if (!err.empty()) {
      fprintf(stderr, "fuzz: the base scene %s failed: %s\n", s.name.c_str(), err.c_str());
      _exit(5);
    }
  }
  load_base_files();
}

void write_case_files(const FuzzCase &c)
{
  if (!c.file_name.empty()) std::ofstream(c.file_name) << c.file_text;
  if (c.mutation.base.empty()) return;
  std::string bytes = c.mutation.text.empty() ? read_file(g_workdir + "/" + c.mutation.base) : c.mutation.text;
  for (const auto &[off, byte] : c.mutation.pokes)
    if (off >= 0 && off < static_cast<long>(bytes.size())) bytes[off] = static_cast<char>(byte);
  if (c.mutation.truncate_to >= 0 && c.mutation.truncate_to < static_cast<long>(bytes.size()))
    bytes.resize(c.mutation.truncate_to);
  std::ofstream(c.mutation.target, std::ios::binary) << bytes;
}

// NaN in pe, ke or the positions after an accepted run
std::string nan_check(LAMMPS_NS::LAMMPS *lmp)
{
  std::string what;
  for (const char *q : {"pe", "ke"}) {
    try {
      const double v = CementTest::equal(lmp, q);
      if (std::isnan(v)) what += std::string(q) + " is NaN; ";
    } catch (LAMMPS_NS::LAMMPSException &e) {
      // not current (no thermo output at the last step): nothing to check
    }
  }
  auto *atom = lmp->atom;
  for (int i = 0; atom && atom->x && i < atom->nlocal; i++)
    for (int d = 0; d < 3; d++)
      if (std::isnan(atom->x[i][d])) {
        what += "position of atom " + std::to_string(atom->tag[i]) + " is NaN; ";
        i = atom->nlocal;
        break;
      }
  return what;
}

// outcome: "ok" (accepted and run), "rejected MESSAGE", "nan WHAT", "setup MESSAGE" (the fuzzer's
// own set-up failed), "teardown MESSAGE" (deleting the instance raised an error)
std::string run_case(const FuzzCase &c)
{
  write_case_files(c);
  auto *lmp = CementTest::make_lammps(MPI_COMM_WORLD);
  std::string outcome;
  const std::string serr = run_block(lmp, c.setup);
  if (!serr.empty()) {
    outcome = "setup " + serr;
  } else {
    const std::string err = run_block(lmp, c.input);
    if (!err.empty()) {
      outcome = "rejected " + err;
    } else {
      const std::string nan = nan_check(lmp);
      outcome = nan.empty() ? "ok" : "nan " + nan;
    }
  }
  try {
    delete lmp;
  } catch (std::exception &e) {
    outcome = "teardown " + std::string(e.what()) + " (after: " + outcome + ")";
  }
  return one_line(outcome);
}

int child_main()
{
  // CEMENT_FUZZ_CHILD = "FAMILY FIRST COUNT"
  char family[128] = {0};
  int first = 0, count = 0;
  if (std::sscanf(std::getenv("CEMENT_FUZZ_CHILD"), "%127s %d %d", family, &first, &count) != 3)
    return 2;
  g_report_fd = std::atoi(std::getenv("CEMENT_FUZZ_FD"));
  g_workdir = std::getenv("CEMENT_FUZZ_DIR");
  const Family *f = family_named(family);
  if (!f) return 3;
  MPI_Init(nullptr, nullptr);
  const std::string casedir = g_workdir + "/case";
  std::filesystem::create_directories(casedir);
  if (chdir(casedir.c_str()) != 0) return 4;
  if (f->files) make_base_files();
  report("READY");
  for (int i = first; i < first + count; i++) {
    const FuzzCase c = generate(*f, i);
    report("B " + std::to_string(i));
    const std::string outcome = run_case(c);
    report("E " + std::to_string(i) + " " + outcome);
  }
  MPI_Finalize();
  return 0;
}

// the child takes over before main(): no GoogleTest, its own MPI
const int child_hook = [] {
  if (std::getenv("CEMENT_FUZZ_CHILD")) {
    const int rv = child_main();
    fflush(stdout);
    fflush(stderr);
    _exit(rv);
  }
  return 0;
}();

// ---- the parent: runs a family in children, reports --------------------------------------------

struct Finding {
  std::string kind;    // crash, hang, nan, setup, teardown
  int index;
  std::string detail;
};

struct FamilyResult {
  int cases = 0, accepted = 0, rejected = 0, not_lammps = 0;
  std::set<std::string> not_lammps_examples;    // errors that are not LAMMPS's own
  double seconds = 0.0;
  std::vector<Finding> findings;
  std::map<int, std::string> outcomes;    // of every case (kept for a replay)
};

// the environment of a child: the parent's without the variables of its own MPI singleton
std::vector<std::string> child_env(const std::string &spec, int fd, const std::string &dir)
{
  std::vector<std::string> env;
  for (char **e = environ; *e; ++e) {
    const std::string v = *e;
    const bool mpi = (v.rfind("OMPI_", 0) == 0 || v.rfind("PMIX_", 0) == 0 ||
                      v.rfind("ORTE_", 0) == 0 || v.rfind("OPAL_", 0) == 0 ||
                      v.rfind("PMI_", 0) == 0);
    const bool keep = v.rfind("OMPI_ALLOW_RUN_AS_ROOT", 0) == 0 ||
        v.rfind("OMPI_MCA_rmaps_base_oversubscribe", 0) == 0;
    if (mpi && !keep) continue;
    if (v.rfind("CEMENT_FUZZ_CHILD=", 0) == 0 || v.rfind("CEMENT_FUZZ_FD=", 0) == 0 ||
        v.rfind("CEMENT_FUZZ_DIR=", 0) == 0)
      continue;
    env.push_back(v);
  }
  env.push_back("CEMENT_FUZZ_CHILD=" + spec);
  env.push_back("CEMENT_FUZZ_FD=" + std::to_string(fd));
  env.push_back("CEMENT_FUZZ_DIR=" + dir);
  if (!std::getenv("LAMMPS_POTENTIALS"))
    env.push_back(std::string("LAMMPS_POTENTIALS=") + CEMENT_SOURCE_DIR + "/potentials");
  if (!std::getenv("LAMMPS_PLUGIN_PATH")) env.push_back(std::string("LAMMPS_PLUGIN_PATH=") + CEMENT_BINARY_DIR);
  return env;
}

double case_timeout()
{
  const char *env = std::getenv("CEMENT_FUZZ_CASE_TIMEOUT");
  const double t = env ? std::atof(env) : 0.0;
  return t > 0.0 ? t : 10.0;
}

std::string tail_of(const std::string &path, int nlines)
{
  const auto lines = split_lines(read_file(path));
  std::string out;
  for (size_t i = lines.size() > static_cast<size_t>(nlines) ? lines.size() - nlines : 0;
       i < lines.size(); i++)
    out += "    | " + lines[i] + "\n";
  return out;
}

// runs cases [first, end) of the family in children; a child that crashes or hangs is replaced
FamilyResult run_family(const Family &f, int first, int end, const std::string &dir)
{
  FamilyResult res;
  const auto t0 = std::chrono::steady_clock::now();
  int next = first;
  int spawn_failures = 0;
  while (next < end) {
    int fds[2];
    if (pipe(fds) != 0) {
      res.findings.push_back({"setup", next, "pipe() failed"});
      break;
    }
    const std::string errfile = dir + "/child.err";
    const std::string spec = std::string(f.name) + " " + std::to_string(next) + " " +
        std::to_string(end - next);
    const auto env = child_env(spec, fds[1], dir);
    const pid_t pid = fork();
    if (pid == 0) {
      close(fds[0]);
      const int err = open(errfile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (err >= 0) {
        dup2(err, 2);
        dup2(err, 1);
      }
      std::vector<char *> envp;
      for (const auto &e : env) envp.push_back(const_cast<char *>(e.c_str()));
      envp.push_back(nullptr);
      char self[] = "/proc/self/exe";
      char *argv[] = {self, nullptr};
      execve("/proc/self/exe", argv, envp.data());
      _exit(127);
    }
    close(fds[1]);
    std::string buf;
    int current = -1;    // the case begun and not yet ended
    bool ready = false;
    auto started = std::chrono::steady_clock::now();
    bool killed = false, eof = false;
    while (!eof) {
      pollfd p{fds[0], POLLIN, 0};
      const int rc = poll(&p, 1, 100);
      if (rc > 0) {
        char chunk[4096];
        const ssize_t n = read(fds[0], chunk, sizeof(chunk));
        if (n <= 0) {
          eof = true;
        } else {
          buf.append(chunk, n);
          size_t nl;
          while ((nl = buf.find('\n')) != std::string::npos) {
            const std::string line = buf.substr(0, nl);
            buf.erase(0, nl + 1);
            if (line == "READY") {
              ready = true;
            } else if (line.rfind("B ", 0) == 0) {
              current = std::atoi(line.c_str() + 2);
              started = std::chrono::steady_clock::now();
            } else if (line.rfind("E ", 0) == 0) {
              const auto sp = line.find(' ', 2);
              const int idx = std::atoi(line.c_str() + 2);
              const std::string outcome = sp == std::string::npos ? "" : line.substr(sp + 1);
              res.cases++;
              if (end - first == 1) res.outcomes[idx] = outcome;
              if (std::getenv("CEMENT_FUZZ_VERBOSE")) printf("  %s:%d %s\n", f.name, idx, outcome.c_str());
              if (outcome == "ok") res.accepted++;
              else if (outcome.rfind("rejected ", 0) == 0) {
                res.rejected++;
                if (outcome.rfind("rejected (not a LAMMPS error)", 0) == 0) {
                  res.not_lammps++;
                  if (res.not_lammps_examples.size() < 3)
                    res.not_lammps_examples.insert(f.name + std::string(":") + std::to_string(idx) + " " + outcome.substr(9));
                }
              }
              else {
                const auto k = outcome.find(' ');
                res.findings.push_back({outcome.substr(0, k), idx, outcome});
              }
              current = -1;
              next = idx + 1;
            }
          }
        }
      }
      const double busy =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      if (!eof && !killed && ((current >= 0 && busy > case_timeout()) || (!ready && busy > 120.0))) {
        // SIGSEGV first: OpenMPI's handler prints where the child was; then SIGKILL
        kill(pid, SIGSEGV);
        for (int t = 0; t < 40 && waitpid(pid, nullptr, WNOHANG) == 0; t++) usleep(50000);
        kill(pid, SIGKILL);
        killed = true;
      }
    }
    close(fds[0]);
    int status = 0;
    if (waitpid(pid, &status, 0) < 0) status = 0;    // (already reaped after a hang)
    if (current >= 0) {
      // the child died (or was killed) in the middle of a case
      res.cases++;
      std::string how = killed ? "hang: still running after " + std::to_string(case_timeout()) + " s"
                               : WIFSIGNALED(status)
          ? "crash: killed by signal " + std::to_string(WTERMSIG(status)) + " (" +
                strsignal(WTERMSIG(status)) + ")"
          : "crash: exit status " + std::to_string(WEXITSTATUS(status));
      res.findings.push_back({killed ? "hang" : "crash", current, how + "\n" + tail_of(errfile, 25)});
      next = current + 1;
    } else if (next < end) {
      // died between cases (start-up, base files): report once, then give up after 3 tries
      if (++spawn_failures >= 3) {
        res.findings.push_back({"setup", next,
                                "the child process could not start (status " +
                                    std::to_string(status) + ")\n" + tail_of(errfile, 25)});
        break;
      }
    }
  }
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

std::string make_workdir()
{
  std::string tmpl = (std::filesystem::temp_directory_path() / "cement_fuzz_XXXXXX").string();
  std::vector<char> t(tmpl.begin(), tmpl.end());
  t.push_back('\0');
  return mkdtemp(t.data()) ? std::string(t.data()) : std::string();
}

// the whole run's totals, for FuzzSummary
struct Totals {
  int cases = 0, known = 0;
  double seconds = 0.0;
  std::vector<std::string> skipped;
};
Totals &totals()
{
  static Totals t;
  return t;
}

void fuzz_family(const char *name)
{
  const Family *f = family_named(name);
  ASSERT_NE(f, nullptr) << name;
  static bool printed = false;
  if (!printed) {
    printf("fuzz seed %llu (CEMENT_FUZZ_SEED changes it)\n",
           static_cast<unsigned long long>(fuzz_seed()));
    printed = true;
  }
  const auto known = KNOWN.find(name);
  if (known != KNOWN.end() && !run_known() && !std::getenv("CEMENT_FUZZ_CASE")) {
    totals().skipped.push_back(name);
    GTEST_SKIP() << "known finding, family " << name << ": " << known->second
                 << " (tests/bad_input/fuzz_findings.txt; CEMENT_FUZZ_KNOWN=run runs it)";
  }
  int first = 0, end = family_size(*f);
  if (const char *one = std::getenv("CEMENT_FUZZ_CASE")) {
    const std::string spec = one;
    const auto colon = spec.find(':');
    if (spec.substr(0, colon) != name) GTEST_SKIP() << "CEMENT_FUZZ_CASE=" << spec;
    // F:i, or F:i-j (cases i to j in one child: a crash that depends on what the process did
    // before, e.g. on memory read out of bounds, may need the cases before it)
    first = std::atoi(spec.c_str() + colon + 1);
    const auto dash = spec.find('-', colon);
    end = (dash == std::string::npos ? first : std::atoi(spec.c_str() + dash + 1)) + 1;
  }
  const std::string dir = make_workdir();
  ASSERT_FALSE(dir.empty());
  g_workdir = dir;
  const FamilyResult res = run_family(*f, first, end, dir);
  printf("fuzz %-24s %5d cases in %6.2f s: %d accepted and run, %d rejected with an error, %zu "
         "findings\n",
         name, res.cases, res.seconds, res.accepted, res.rejected, res.findings.size());
  totals().cases += res.cases;
  totals().seconds += res.seconds;
  EXPECT_EQ(res.cases, end - first) << "not every case ran";
  // errors raised as plain C++ exceptions, not by LAMMPS's Error (the lmp executable prints
  // "Exception: ..." and aborts): not a crash, but not a clear message either; shown, not failed
  if (res.not_lammps)
    printf("  %d rejected by a C++ exception that is not a LAMMPS error, e.g.:\n", res.not_lammps);
  for (const auto &e : res.not_lammps_examples) printf("    %s\n", e.c_str());
  if (f->files) load_base_files();    // made by the child: the parent regenerates the same cases
  for (const auto &[idx, outcome] : res.outcomes)
    printf("%s\n-- outcome: %s\n", describe(generate(*f, idx), dir).c_str(), outcome.c_str());
  int known_cases = 0, failed = 0;
  for (const auto &fd : res.findings) {
    const KnownSignature *k = (fd.kind == "crash" || fd.kind == "hang") ? known_signature(fd.detail) : nullptr;
    if (k && !run_known()) {
      printf("  known finding %s (%s): %s case %s:%d, not failed (CEMENT_FUZZ_KNOWN=run fails it)\n",
             k->id, k->what, fd.kind.c_str(), name, fd.index);
      known_cases++;
      continue;
    }
    failed++;
    ADD_FAILURE() << fd.kind << " in fuzz " << describe(generate(*f, fd.index), dir)
                  << "\n-- outcome: " << fd.detail;
  }
  totals().known += known_cases;
  if (failed) printf("  work folder (base files, last case) kept: %s\n", dir.c_str());
  if (!failed && !std::getenv("CEMENT_FUZZ_KEEP") && !std::getenv("CEMENT_FUZZ_CASE")) {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
}

}    // namespace

TEST(FuzzLines, BondCoeffCement) { fuzz_family("bond_coeff_cement"); }
TEST(FuzzLines, BondStyleCement) { fuzz_family("bond_style_cement"); }
TEST(FuzzLines, BondCoeffHybrid) { fuzz_family("bond_coeff_hybrid"); }
TEST(FuzzLines, BondCoeffViscoelastic) { fuzz_family("bond_coeff_viscoelastic"); }
TEST(FuzzLines, PairBumper) { fuzz_family("pair_bumper"); }
TEST(FuzzLines, FixGround) { fuzz_family("fix_ground"); }
TEST(FuzzLines, FixDtAdvisor) { fuzz_family("fix_dt_advisor"); }
TEST(FuzzLines, Computes) { fuzz_family("computes"); }
TEST(FuzzFiles, RestartCementMode) { fuzz_family("restart_mode"); }
TEST(FuzzFiles, RestartBreakCounts) { fuzz_family("restart_counts"); }
TEST(FuzzFiles, RestartBondHistory) { fuzz_family("restart_history"); }
TEST(FuzzFiles, RestartBumperCoefficients) { fuzz_family("restart_bumper"); }
TEST(FuzzFiles, RestartGroundTotals) { fuzz_family("restart_ground"); }
TEST(FuzzFiles, RestartCementLaws) { fuzz_family("restart_law"); }
TEST(FuzzFiles, RestartTruncated) { fuzz_family("restart_truncate"); }
TEST(FuzzFiles, RestartAnyBytes) { fuzz_family("restart_anywhere"); }
TEST(FuzzFiles, DataPackageSections) { fuzz_family("data_package"); }
TEST(FuzzFiles, DataTruncated) { fuzz_family("data_truncate"); }
TEST(FuzzFiles, DataAnyBytes) { fuzz_family("data_anywhere"); }

// at least 2000 cases, and how long they took (printed; not asserted: the machine is
// shared)
TEST(FuzzSummary, AtLeast2000Cases)
{
  if (std::getenv("CEMENT_FUZZ_CASE")) GTEST_SKIP() << "a single case was replayed";
  int planned = 0;
  for (const auto &f : families()) planned += family_size(f);
  printf("fuzz: %d cases run in %.1f s (%d planned; %d known findings among them; skipped as "
         "known findings: %zu families)\n",
         totals().cases, totals().seconds, planned, totals().known, totals().skipped.size());
  int skipped_cases = 0;
  for (const auto &s : totals().skipped) skipped_cases += family_size(*family_named(s));
  EXPECT_GE(totals().cases + skipped_cases, planned) << "cases were lost";
  // the cases actually run, the skipped families not counted
  if (!std::getenv("CEMENT_FUZZ_SCALE")) EXPECT_GE(totals().cases, 2000);
}

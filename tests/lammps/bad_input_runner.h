/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement bad-input suite: the case files and the runner
   shared by test_bad_input.cpp (1 rank, builder cases) and mpi_bad_input.cpp
   (2 ranks). The format of tests/bad_input/*.cases (also in
   tests/bad_input/README.md):

     === short unique case name
     expect: REGEX       ECMAScript regex, searched in the LAMMPS error message
                         (the text after "ERROR: " up to " (file.cpp:line)", not
                         the echoed input line) or in a builder's output
     ranks: 2            optional, default 1 (2: run by mpi_bad_input on 2 ranks)
     prepare: SHELL      optional: /bin/sh command run in the case's temporary
                         directory before the script (on rank 0; must succeed)
     command: SHELL      optional: a builder case, run by /bin/sh in a fresh
                         temporary directory with the build folder (where
                         cement-build is) on PATH; must exit non-zero (1..125);
                         no script part
     ---
     LAMMPS input lines (the plugin is already loaded)

   Lines before the first "=== " of a file, and '#' lines in a header, are
   comments. Each LAMMPS case runs in a fresh LAMMPS instance whose working
   directory is a fresh temporary directory (so a script may write_restart or
   write_data and then corrupt the file with `shell` commands, e.g. with
   ${CASES}/setups/corrupt.sh); the index variable CASES holds the
   tests/bad_input source folder (`include ${CASES}/setups/NAME.in`). The
   script is written to case.in there and run with `include case.in`.

   A case passes when: LAMMPS raised an error (an exception: LAMMPS is built
   with exceptions), the message matches `expect`, it is not a bare generic
   message (generic_message() below), it shows no NaN that the input did not
   contain, the positions and velocities of the atoms left behind are not
   NaN (unless the error is itself about non-finite values), and deleting
   the instance afterwards raises no further error. On 2
   ranks, both ranks must raise it (an error->one on one rank would leave the
   other one waiting: reported, then MPI_Abort). Every case has a wall-clock
   bound (CEMENT_BAD_INPUT_TIMEOUT seconds, default 60): a case still running
   then is reported as a hang and the process exits. CEMENT_BAD_INPUT_SHOW=1
   prints every case's message.
------------------------------------------------------------------------- */

#ifndef CEMENT_BAD_INPUT_RUNNER_H
#define CEMENT_BAD_INPUT_RUNNER_H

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
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

namespace BadInput {

struct Case {
  std::string name, expect, command, prepare, script;
  std::string file;    // the .cases file it came from (file name only)
  int line = 0;        // line of its "=== " in that file
  int ranks = 1;
  std::string where() const { return file + ":" + std::to_string(line); }
};

// what GoogleTest prints for a case (instead of its bytes)
inline void PrintTo(const Case &c, std::ostream *os)
{
  *os << c.where() << " '" << c.name << "'";
}

inline std::string cases_dir()
{
  return std::string(CEMENT_SOURCE_DIR) + "/tests/bad_input";
}

inline std::string trim(const std::string &s)
{
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

// every case of every tests/bad_input/*.cases file (sorted by file name); what is wrong with
// the files goes to problems
inline std::vector<Case> load_cases(std::vector<std::string> *problems = nullptr)
{
  std::vector<Case> cases;
  std::vector<std::string> bad;
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (const auto &entry : std::filesystem::directory_iterator(cases_dir(), ec))
    if (entry.path().extension() == ".cases") files.push_back(entry.path());
  if (ec) bad.push_back("cannot list " + cases_dir() + ": " + ec.message());
  std::sort(files.begin(), files.end());
  for (const auto &path : files) {
    std::ifstream in(path);
    const std::string fname = path.filename().string();
    std::string line;
    int lineno = 0;
    Case *cur = nullptr;
    bool in_header = false;
    const auto finish = [&]() {
      if (!cur) return;
      const std::string at = fname + ":" + std::to_string(cur->line);
      // (a builder case, `command:`, has no script: its '---' may be left out)
      if (in_header && cur->command.empty())
        bad.push_back(at + ": case '" + cur->name + "' has no '---' line");
      if (cur->name.empty()) bad.push_back(at + ": case without a name");
      if (cur->expect.empty()) bad.push_back(at + ": case '" + cur->name + "' has no expect:");
      if (!cur->command.empty() && !trim(cur->script).empty())
        bad.push_back(at + ": builder case '" + cur->name + "' has a script part");
      if (cur->command.empty() && trim(cur->script).empty())
        bad.push_back(at + ": case '" + cur->name + "' has neither a script nor a command:");
      try {
        std::regex re(cur->expect, std::regex::ECMAScript);
      } catch (std::regex_error &e) {
        bad.push_back(at + ": case '" + cur->name + "': bad expect regex: " + e.what());
      }
    };
    while (std::getline(in, line)) {
      ++lineno;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.rfind("=== ", 0) == 0) {
        finish();
        cases.emplace_back();
        cur = &cases.back();
        cur->name = trim(line.substr(4));
        cur->file = fname;
        cur->line = lineno;
        in_header = true;
        continue;
      }
      if (!cur) continue;    // the file's preamble
      if (in_header) {
        const std::string t = trim(line);
        if (t == "---") {
          in_header = false;
          continue;
        }
        if (t.empty() || t[0] == '#') continue;
        const auto colon = t.find(':');
        const std::string key = colon == std::string::npos ? t : trim(t.substr(0, colon));
        const std::string value = colon == std::string::npos ? "" : trim(t.substr(colon + 1));
        if (key == "expect")
          cur->expect = value;
        else if (key == "command")
          cur->command = value;
        else if (key == "prepare")
          cur->prepare = value;
        else if (key == "ranks") {
          cur->ranks = std::atoi(value.c_str());
          if (cur->ranks != 1 && cur->ranks != 2)
            bad.push_back(fname + ":" + std::to_string(lineno) + ": ranks must be 1 or 2");
        } else
          bad.push_back(fname + ":" + std::to_string(lineno) + ": unknown header line '" + t +
                        "' (expected expect:, ranks:, prepare:, command: or ---)");
        continue;
      }
      cur->script += line + "\n";
    }
    finish();
  }
  if (problems) *problems = bad;
  return cases;
}

// a GoogleTest name: letters, digits and '_' only
inline std::string sanitize(const std::string &name)
{
  std::string out;
  for (const char c : name) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return out.empty() ? std::string("unnamed") : out;
}

// the names GoogleTest shows, made unique (CaseNamesAreUnique fails on a collision)
inline std::vector<std::string> test_names(const std::vector<Case> &cases)
{
  std::vector<std::string> names;
  std::map<std::string, int> seen;
  for (const auto &c : cases) {
    std::string n = sanitize(c.name);
    const int k = seen[n]++;
    if (k) n += "_dup" + std::to_string(k);
    names.push_back(n);
  }
  return names;
}

// what LAMMPS said: "ERROR: TEXT (src/x.cpp:123)\n..." or "ERROR on proc N: TEXT (...)" -> TEXT
inline std::string core_message(const std::string &what)
{
  std::string s = what;
  static const std::regex head("^ERROR( on proc [0-9]+)?: ");
  std::smatch m;
  if (std::regex_search(s, m, head)) s = m.suffix().str();
  static const std::regex tail(" \\([^()\\s]+:[0-9]+\\)\\s*(\\n|$)");
  if (std::regex_search(s, m, tail)) s = s.substr(0, m.position(0));
  return trim(s);
}

// a message that names no cause: LAMMPS's bare "Illegal X command", "Incorrect args for ..."
inline bool generic_message(const std::string &core)
{
  static const std::vector<std::regex> generic = {
      std::regex("^Illegal [A-Za-z_/]+( [A-Za-z_/]+)? command\\.?$"),
      std::regex("^Incorrect args for [a-z_ /]+\\.?$"),
      std::regex("^Incorrect number of args\\.?$"),
      std::regex("^Invalid [a-z_ ]+ command\\.?$"),
      std::regex("^(Unknown )?error\\.?$", std::regex::icase),
      std::regex("^Segmentation fault", std::regex::icase),
      std::regex("^terminate called", std::regex::icase)};
  if (core.size() < 16) return true;
  for (const auto &re : generic)
    if (std::regex_search(core, re)) return true;
  return false;
}

inline bool mentions_nan(const std::string &text)
{
  static const std::regex nan("(^|[^A-Za-z])[-+]?nan([^A-Za-z]|$)", std::regex::icase);
  return std::regex_search(text, nan);
}

inline bool about_nonfinite(const std::string &core)
{
  static const std::regex re("non-finite|not finite|nan|inf", std::regex::icase);
  return std::regex_search(core, re);
}

// a case that runs longer than this is a hang: reported, then the process exits
inline int case_timeout()
{
  const char *env = std::getenv("CEMENT_BAD_INPUT_TIMEOUT");
  const int t = env ? std::atoi(env) : 0;
  return t > 0 ? t : 60;
}

class Watchdog {
 public:
  Watchdog(const std::string &what, int seconds) :
      thread([this, what, seconds] {
        std::unique_lock<std::mutex> lock(mutex);
        if (!cv.wait_for(lock, std::chrono::seconds(seconds), [this] { return done; })) {
          fprintf(stderr, "\nbad-input case %s still running after %d s: a hang (fails)\n",
                  what.c_str(), seconds);
          fflush(stderr);
          _exit(3);
        }
      })
  {
  }
  ~Watchdog()
  {
    {
      std::lock_guard<std::mutex> lock(mutex);
      done = true;
    }
    cv.notify_all();
    thread.join();
  }

 private:
  std::mutex mutex;
  std::condition_variable cv;
  bool done = false;
  std::thread thread;
};

// a fresh temporary directory, made the working directory of every rank of comm while it lives
class TempDir {
 public:
  explicit TempDir(MPI_Comm comm_) : comm(comm_)
  {
    MPI_Comm_rank(comm, &me);
    char buf[4096] = {0};
    old = std::filesystem::current_path().string();
    if (me == 0) {
      std::string tmpl = (std::filesystem::temp_directory_path() / "cement_bad_XXXXXX").string();
      std::vector<char> t(tmpl.begin(), tmpl.end());
      t.push_back('\0');
      if (mkdtemp(t.data())) snprintf(buf, sizeof(buf), "%s", t.data());
    }
    MPI_Bcast(buf, sizeof(buf), MPI_CHAR, 0, comm);
    path = buf;
    if (!path.empty() && chdir(path.c_str()) != 0) path.clear();
  }
  ~TempDir()
  {
    if (chdir(old.c_str()) != 0) perror("chdir");
    MPI_Barrier(comm);
    std::error_code ec;
    if (me == 0 && !path.empty()) std::filesystem::remove_all(path, ec);
  }
  std::string path;

 private:
  MPI_Comm comm;
  int me = 0;
  std::string old;
};

inline std::string env_setup()
{
  // what ctest sets (tests/CMakeLists.txt), for a run of the binary by hand
  setenv("LAMMPS_POTENTIALS", (std::string(CEMENT_SOURCE_DIR) + "/potentials").c_str(), 0);
  setenv("LAMMPS_PLUGIN_PATH", CEMENT_BINARY_DIR, 0);
  return "";
}

// runs cmd with /bin/sh (stderr into the output); its exit status, 128 + N if killed by signal N
inline int shell(const std::string &cmd, std::string &output)
{
  FILE *pipe = popen(("( " + cmd + " ) 2>&1").c_str(), "r");
  output.clear();
  if (!pipe) return -1;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof(buf), pipe)) > 0) output.append(buf, n);
  const int status = pclose(pipe);
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

inline std::string shell_quote(const std::string &s)
{
  std::string out = "'";
  for (const char c : s) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// the regex, the generic-message and the NaN checks of one error text
inline void check_message(const Case &c, const std::string &core, const std::string &input)
{
  std::regex re;
  try {
    re = std::regex(c.expect, std::regex::ECMAScript);
  } catch (std::regex_error &e) {
    FAIL() << c.where() << ": bad expect regex '" << c.expect << "': " << e.what();
  }
  EXPECT_TRUE(std::regex_search(core, re))
      << c.where() << ": the message does not match expect: " << c.expect << "\n  message: " << core;
  EXPECT_FALSE(generic_message(core))
      << c.where() << ": a bare generic message names no cause: " << core;
  if (!mentions_nan(input))
    EXPECT_FALSE(mentions_nan(core)) << c.where() << ": a NaN the input did not contain: " << core;
}

// a builder case: /bin/sh in a fresh temporary directory, the build folder first on PATH
inline void run_builder_case(const Case &c)
{
  const std::string exe = std::string(CEMENT_BINARY_DIR) + "/cement-build";
  ASSERT_TRUE(std::filesystem::exists(exe)) << "cement-build is not built: " << exe;
  TempDir dir(MPI_COMM_SELF);
  ASSERT_FALSE(dir.path.empty()) << "no temporary directory";
  {
    std::ofstream out(dir.path + "/case.sh");
    out << c.command << "\n";
  }
  std::string output;
  const int timeout = case_timeout();
  const int status = shell("cd " + shell_quote(dir.path) + " && PATH=" +
                               shell_quote(CEMENT_BINARY_DIR) + ":\"$PATH\" CASES=" +
                               shell_quote(cases_dir()) + " timeout -k 5 " +
                               std::to_string(timeout) + " /bin/sh case.sh",
                           output);
  SCOPED_TRACE(c.where() + ": command: " + c.command);
  if (std::getenv("CEMENT_BAD_INPUT_SHOW")) printf("  %s: %s\n", c.name.c_str(), trim(output).c_str());
  ASSERT_NE(status, 0) << "the builder accepted the bad input; output:\n" << output;
  ASSERT_NE(status, 124) << "the builder ran longer than " << timeout << " s (a hang)";
  ASSERT_NE(status, 127) << "command not found:\n" << output;
  ASSERT_LT(status, 126) << "the builder was killed (status " << status
                         << ": a crash, not a clear error); output:\n" << output;
  check_message(c, trim(output), c.command);
}

struct Outcome {
  std::string what;    // the exception's text, "" if none
  bool abort = false;  // LAMMPSAbortException (error->one)
};

inline Outcome run_block(LAMMPS_NS::LAMMPS *lmp, const std::string &block)
{
  Outcome o;
  try {
    CementTest::commands(lmp, block);
  } catch (LAMMPS_NS::LAMMPSAbortException &e) {
    o.what = e.what();
    o.abort = true;
  } catch (LAMMPS_NS::LAMMPSException &e) {
    o.what = e.what();
  }
  return o;
}

// NaN among the positions and velocities of the atoms owned here (not the forces: after an error
// at init they have not been computed, and their memory holds whatever it held)
inline bool atoms_have_nan(LAMMPS_NS::LAMMPS *lmp)
{
  auto *atom = lmp->atom;
  if (!atom || !lmp->domain || !lmp->domain->box_exist) return false;
  for (double **a : {atom->x, atom->v}) {
    if (!a) continue;
    for (int i = 0; i < atom->nlocal; i++)
      for (int d = 0; d < 3; d++)
        if (std::isnan(a[i][d])) return true;
  }
  return false;
}

// Waits for every rank of comm at most `seconds`; false if some rank never came (it hangs in a
// collective call that the others left by an exception)
inline bool all_ranks_arrive(MPI_Comm comm, double seconds)
{
  MPI_Request req;
  MPI_Ibarrier(comm, &req);
  const auto start = std::chrono::steady_clock::now();
  int done = 0;
  while (!done) {
    MPI_Test(&req, &done, MPI_STATUS_IGNORE);
    if (done) break;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > seconds)
      return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

// a LAMMPS case on all ranks of comm; the assertions are made on rank 0 with what every rank saw
inline void run_lammps_case(const Case &c, MPI_Comm comm)
{
  int me = 0, nprocs = 1;
  MPI_Comm_rank(comm, &me);
  MPI_Comm_size(comm, &nprocs);
  Watchdog watchdog(c.where() + " '" + c.name + "'", case_timeout());
  TempDir dir(comm);
  ASSERT_FALSE(dir.path.empty()) << "no temporary directory";
  int prepared = 0;
  std::string prep_out;
  if (me == 0) {
    std::ofstream(dir.path + "/case.in") << c.script;
    prepared = c.prepare.empty() ? 0 : shell("CASES=" + shell_quote(cases_dir()) + " " + c.prepare,
                                             prep_out);
  }
  MPI_Bcast(&prepared, 1, MPI_INT, 0, comm);
  if (me == 0) ASSERT_EQ(prepared, 0) << c.where() << ": prepare failed:\n" << prep_out;
  if (prepared) return;

  auto *lmp = CementTest::make_lammps(comm);
  const Outcome o =
      run_block(lmp, "variable CASES index \"" + cases_dir() + "\"\ninclude case.in");
  if (nprocs > 1 && !all_ranks_arrive(comm, 20.0)) {
    // one rank raised an error->one while the other waits in a collective call: nothing can
    // end that but MPI_Abort (the lmp executable would do the same, after printing the message)
    fprintf(stderr,
            "\nbad-input case %s '%s': rank %d left the case with '%s' while another rank is still "
            "in it (an error raised on one rank only, error->one): aborting\n",
            c.where().c_str(), c.name.c_str(), me, core_message(o.what).c_str());
    fflush(stderr);
    MPI_Abort(MPI_COMM_WORLD, 4);
  }
  const int nan_local = atoms_have_nan(lmp) ? 1 : 0;
  int nan_any = 0;
  MPI_Allreduce(&nan_local, &nan_any, 1, MPI_INT, MPI_MAX, comm);
  int raised_local = o.what.empty() ? 0 : 1, raised_all = 0;
  MPI_Allreduce(&raised_local, &raised_all, 1, MPI_INT, MPI_MIN, comm);
  // after the error the instance must still go away cleanly (as `clear` or the end of lmp would)
  std::string teardown;
  try {
    delete lmp;
  } catch (std::exception &e) {
    teardown = e.what();
  }

  if (me != 0) return;
  SCOPED_TRACE(c.where() + " '" + c.name + "'");
  ASSERT_FALSE(o.what.empty()) << "no error: the bad input was accepted";
  EXPECT_EQ(teardown, "") << "deleting the LAMMPS instance after the error raised another one";
  EXPECT_EQ(raised_all, 1) << "the error was not raised on every rank";
  const std::string core = core_message(o.what);
  if (std::getenv("CEMENT_BAD_INPUT_SHOW")) printf("  %s: %s\n", c.name.c_str(), core.c_str());
  check_message(c, core, c.prepare + "\n" + c.script);
  if (!about_nonfinite(core))
    EXPECT_EQ(nan_any, 0) << "NaN in the positions or velocities after: " << core;
}

}    // namespace BadInput

#endif

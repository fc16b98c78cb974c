/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#include "fix_cement_break_records.h"

#include "comm.h"
#include "dump.h"
#include "error.h"
#include "output.h"
#include "update.h"

#include <cstdlib>
#include <cstring>
#include <map>
#include <string>

using namespace LAMMPS_NS;

namespace {
// Dump keeps the field names of a dump local (e.g. "f_brk[1]") protected; a derived class may
// name the member, and the member pointer applies to any Dump (as hybrid_substyles.h does)
struct DumpAccess : public Dump {
  static constexpr std::map<std::string, int> Dump::*key2col_of = &DumpAccess::key2col;
  static constexpr std::vector<std::string> Dump::*keyword_user_of = &DumpAccess::keyword_user;
};
}    // namespace

// the names of the columns, in the header of a dump local (ITEM: ENTRIES step time ...)
const char *const FixCementBreakRecords::column_names[NRECORD] = {"step", "time", "id1", "id2",
                                                                  "x",    "y",    "z",   "zone"};

/* ---------------------------------------------------------------------- */

FixCementBreakRecords::FixCementBreakRecords(LAMMPS *_lmp, int narg, char **arg) :
    Fix(_lmp, narg, arg), nevery_release(0)
{
  if (narg != 4)
    error->all(FLERR, "Illegal fix CEMENT/BREAK/RECORDS command: made by bond_style cement");
  nevery_release = utils::inumeric(FLERR, arg[3], false, lmp);
  if (nevery_release <= 0)
    error->all(FLERR, "Fix CEMENT/BREAK/RECORDS: N = {} is out of range (must be > 0)", arg[3]);
  local_flag = 1;
  size_local_cols = NRECORD;
  size_local_rows = 0;
  local_freq = nevery_release;
  array_local = nullptr;
}

/* ----------------------------------------------------------------------
   a dump local of these records every M != N steps would miss the rows of
   the releases between two of its snapshots (M a multiple of N), or see
   none (LAMMPS refuses M not a multiple of N): the periods must be equal.
   The dump's header names the columns (step time id1 id2 x y z zone) where
   the user gave no name of their own (dump_modify colname): Modify::init()
   runs before Output::init(), where the dump assembles its header.
------------------------------------------------------------------------- */

void FixCementBreakRecords::init()
{
  const std::string mine = std::string("f_") + id;
  for (int i = 0; i < output->ndump; i++) {
    Dump *dump = output->dump[i];
    if (strcmp(dump->style, "local") != 0) continue;
    bool uses = false;
    auto &names = dump->*DumpAccess::keyword_user_of;
    for (const auto &field : dump->*DumpAccess::key2col_of) {
      if (field.first == mine || field.first.rfind(mine + "[", 0) == 0) uses = true;
      if (field.first.rfind(mine + "[", 0) != 0) continue;
      const int k = atoi(field.first.c_str() + mine.size() + 1);
      const auto col = static_cast<std::size_t>(field.second);
      if (k >= 1 && k <= NRECORD && col < names.size() && names[col].empty())
        names[col] = column_names[k - 1];
    }
    if (!uses) continue;
    if (output->every_dump[i] != nevery_release)
      error->all(FLERR, "Bond cement: store/local {} {}: dump {} writes these break records every "
                 "{} steps, but they are released every {} steps: use the same period in both",
                 id, nevery_release, dump->id,
                 output->every_dump[i] ? std::to_string(output->every_dump[i]) : "variable",
                 nevery_release);
  }
}

/* ----------------------------------------------------------------------
   released at the end of a step that is a multiple of N, never at a run's
   set-up: a dump writes a given step once, so rows released by the set-up
   of a second run at the same step would never be written. Rows made at a
   set-up (a bond born beyond r2) go out with the next release.
------------------------------------------------------------------------- */

void FixCementBreakRecords::end_of_step()
{
  if (update->ntimestep % nevery_release == 0) release();
}

/* ---------------------------------------------------------------------- */

void FixCementBreakRecords::release()
{
  released.swap(pending);
  pending.clear();
  size_local_rows = static_cast<int>(released.size() / NRECORD);
  rows.resize(size_local_rows);
  for (int r = 0; r < size_local_rows; r++) rows[r] = &released[(size_t) r * NRECORD];
  array_local = rows.empty() ? nullptr : rows.data();
}

/* ---------------------------------------------------------------------- */

double FixCementBreakRecords::memory_usage()
{
  return (double) (pending.capacity() + released.capacity()) * sizeof(double) +
      (double) rows.capacity() * sizeof(double *);
}

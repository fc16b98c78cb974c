/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#include "cement_breaks.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_cement_break_records.h"
#include "fix_update_special_bonds.h"
#include "force.h"
#include "modify.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;

static constexpr int WITH_RECORDS = 100;    // the restart format NCOUNTS + 100: records follow

/* ---------------------------------------------------------------------- */

CementBreaks::CementBreaks(LAMMPS *_lmp, const char *id_prefix) :
    Pointers(_lmp), id_records(nullptr), records_every(0), records(nullptr), special(0),
    id_dummy_special(nullptr), id_special(nullptr), fix_special(nullptr)
{
  for (double &c : count) c = 0.0;
  id_special = utils::strdup(std::string(id_prefix) + "_SPECIAL");
}

/* ---------------------------------------------------------------------- */

CementBreaks::~CementBreaks()
{
  if (modify->nfix && id_dummy_special && modify->get_fix_by_id(id_dummy_special))
    modify->delete_fix(id_dummy_special);
  delete[] id_records;
  delete[] id_dummy_special;
  delete[] id_special;
}

/* ---------------------------------------------------------------------- */

void CementBreaks::set_store_local(const char *id, int every)
{
  delete[] id_records;
  id_records = utils::strdup(id);
  records_every = every;
  records = nullptr;
}

/* ----------------------------------------------------------------------
   a placeholder keeps the place of fix UPDATE_SPECIAL_BONDS in the fix list
   until init makes it (the order of the fixes matters to LAMMPS)
------------------------------------------------------------------------- */

void CementBreaks::set_special_update(int flag)
{
  special = flag;
  if (special && !id_dummy_special && !fix_special) {
    id_dummy_special = utils::strdup(std::string(id_special) + "_DUMMY");
    modify->add_fix(fmt::format("{} all DUMMY ", id_dummy_special));
  }
}

/* ---------------------------------------------------------------------- */

void CementBreaks::write_restart_settings(FILE *fp)
{
  const int flags[3] = {special, records_every,
                        id_records ? static_cast<int>(strlen(id_records)) + 1 : 0};
  fwrite(flags, sizeof(int), 3, fp);
  if (flags[2]) fwrite(id_records, sizeof(char), flags[2], fp);
}

/* ---------------------------------------------------------------------- */

void CementBreaks::read_restart_settings(FILE *fp)
{
  int flags[3] = {0, 0, 0};
  if (comm->me == 0) utils::sfread(FLERR, flags, sizeof(int), 3, fp, nullptr, error);
  MPI_Bcast(flags, 3, MPI_INT, 0, world);
  if ((flags[0] != 0 && flags[0] != 1) || flags[1] < 0 || flags[2] < 0 || flags[2] > 256 ||
      (flags[2] > 0) != (flags[1] > 0))
    error->all(FLERR, "Bond cement: read_restart: settings are corrupt (special/update {}, "
               "store/local every {}, fix-ID length {})", flags[0], flags[1], flags[2]);
  std::string id(flags[2], '\0');
  if (flags[2]) {
    if (comm->me == 0) utils::sfread(FLERR, &id[0], sizeof(char), flags[2], fp, nullptr, error);
    MPI_Bcast(&id[0], flags[2], MPI_CHAR, 0, world);
    if (id.back() != '\0' || !utils::is_id(id.c_str()))
      error->all(FLERR, "Bond cement: read_restart: store/local fix-ID is corrupt");
  }
  set_special_update(flags[0]);
  if (flags[2]) set_store_local(id.c_str(), flags[1]);
}

/* ---------------------------------------------------------------------- */

void CementBreaks::add_record_fix()
{
  if (!id_records) return;
  Fix *ifix = modify->get_fix_by_id(id_records);
  if (!ifix)
    ifix = modify->add_fix(
        fmt::format("{} all CEMENT/BREAK/RECORDS {}", id_records, records_every));
  records = dynamic_cast<FixCementBreakRecords *>(ifix);
  if (!records)
    error->all(FLERR, "Bond cement: store/local {}: fix {} exists and is of style {}, not the "
               "cement's break records: choose another fix-ID", id_records, id_records,
               ifix->style);
  if (records->every() != records_every)
    error->all(FLERR, "Bond cement: store/local {} {}: fix {} exists with period {}: unfix it or "
               "use the same period", id_records, records_every, id_records, records->every());
}

/* ----------------------------------------------------------------------
   the fixes the breaks need, made or found, and a check that a user's unfix
   did not remove them since they were made (their pointers would dangle)
------------------------------------------------------------------------- */

void CementBreaks::init()
{
  if (records && modify->get_fix_by_id(id_records) != records) records = nullptr;
  add_record_fix();
  if (special) init_special_update();
}

/* ----------------------------------------------------------------------
   special/update yes: breaks update the special lists through LAMMPS's own
   fix update/special/bonds (as BPM does), which needs newton_bond off and
   special weights lj 0 1 1, coul 1 1 1
------------------------------------------------------------------------- */

void CementBreaks::init_special_update()
{
  if (force->newton_bond)
    error->all(FLERR, "Bond cement: special/update yes needs newton_bond off: use 'newton on off'");
  const double *lj = force->special_lj, *coul = force->special_coul;
  if (lj[1] != 0.0 || lj[2] != 1.0 || lj[3] != 1.0 || coul[1] != 1.0 || coul[2] != 1.0 ||
      coul[3] != 1.0)
    error->all(FLERR, "Bond cement: special/update yes needs 'special_bonds lj 0 1 1 coul 1 1 1' "
               "(bonded pairs excluded from the pair style until their bond breaks)");
  auto fixes = modify->get_fix_by_style("UPDATE_SPECIAL_BONDS");
  if (fix_special) {    // made here before: it must still be there
    if (std::find(fixes.begin(), fixes.end(), fix_special) != fixes.end()) return;
    error->all(FLERR, "Bond cement: special/update yes: its fix UPDATE_SPECIAL_BONDS ({}) was "
               "deleted (unfix); it is internal to bond_style cement: never unfix it", id_special);
  }
  const std::string command = fmt::format("{} all UPDATE_SPECIAL_BONDS", id_special);
  const bool placeholder = id_dummy_special && modify->get_fix_by_id(id_dummy_special);
  if (!fixes.empty())
    fix_special = dynamic_cast<FixUpdateSpecialBonds *>(fixes[0]);
  else if (placeholder)
    fix_special = dynamic_cast<FixUpdateSpecialBonds *>(
        modify->replace_fix(id_dummy_special, command, 1));
  else
    fix_special = dynamic_cast<FixUpdateSpecialBonds *>(modify->add_fix(command));
  if (id_dummy_special && modify->get_fix_by_id(id_dummy_special))
    modify->delete_fix(id_dummy_special);
  delete[] id_dummy_special;
  id_dummy_special = nullptr;
}

/* ----------------------------------------------------------------------
   break the bond lo-hi (tag[lo] < tag[hi]) for ever: type 0 in the owned
   copies on this processor (as bond_style quartic; see partial_flag in
   BondCement()). Counted and recorded once over all processors: at the
   copy of the lower-ID atom (newton_bond off) or at the only copy
------------------------------------------------------------------------- */

void CementBreaks::break_bond(int lo, int hi, int type, int from_zone)
{
  // the pair leaves the special lists, so that bumpers act between the two masses again; a
  // processor holding two copies of the bond (periodic, one processor thick) reports it once
  if (fix_special && !(lo >= atom->nlocal && atom->map(atom->tag[lo]) < atom->nlocal))
    fix_special->add_broken_bond(lo, hi);

  int counted = 0;
  for_each_owned_copy(atom, lo, hi, type, [&](int a, int m, int k) {
    atom->bond_type[a][m] = 0;
    if (force->newton_bond || k == 0) counted = 1;
  });
  if (!counted) return;

  count[from_zone] += 1.0;
  if (!records) return;
  double **x = atom->x;
  const double row[FixCementBreakRecords::NRECORD] = {
      static_cast<double>(update->ntimestep),
      update->atime + (update->ntimestep - update->atimestep) * update->dt,
      static_cast<double>(atom->tag[lo]), static_cast<double>(atom->tag[hi]),
      0.5 * (x[lo][0] + x[hi][0]), 0.5 * (x[lo][1] + x[hi][1]), 0.5 * (x[lo][2] + x[hi][2]),
      static_cast<double>(from_zone)};
  records->add(row);
}

/* ----------------------------------------------------------------------
   breaks in a minimization are irreversible, but on no path the masses take
------------------------------------------------------------------------- */

void CementBreaks::end_minimize()
{
  const double mine = count[1] + count[2] + count[3] + count[4] - nbroken_before_minimize;
  double nbroken = 0.0;
  MPI_Allreduce(&mine, &nbroken, 1, MPI_DOUBLE, MPI_SUM, world);
  if (nbroken > 0.0 && comm->me == 0)
    error->warning(FLERR, "Bond cement: {:.0f} cement bonds broke during minimize, for ever, on no "
                   "path the masses would take: minimize before the cement is set, or relax with "
                   "a damped run", nbroken);
}

/* ----------------------------------------------------------------------
   the format (NCOUNTS + WITH_RECORDS), the counts, the number of records
   twice (n, -n-1: a corrupt count is told before it is used), the records
------------------------------------------------------------------------- */

std::vector<double> CementBreaks::restart_values()
{
  std::vector<double> values(1 + NCOUNTS, (double) (NCOUNTS + WITH_RECORDS));
  MPI_Allreduce(&count[1], &values[1], NCOUNTS, MPI_DOUBLE, MPI_SUM, world);

  const std::vector<double> none;
  const std::vector<double> &mine = records ? records->unreleased() : none;
  const int n = static_cast<int>(mine.size());
  std::vector<int> sizes(comm->nprocs), displs(comm->nprocs);
  MPI_Gather(&n, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, world);
  int total = 0;
  for (int p = 0; p < comm->nprocs && comm->me == 0; p++) {
    displs[p] = total;
    total += sizes[p];
  }
  std::vector<double> rows(total);
  MPI_Gatherv(mine.data(), n, MPI_DOUBLE, rows.data(), sizes.data(), displs.data(), MPI_DOUBLE, 0,
              world);
  const double nrec = (double) (total / FixCementBreakRecords::NRECORD);
  values.push_back(nrec);
  values.push_back(-nrec - 1.0);
  values.insert(values.end(), rows.begin(), rows.end());
  return values;
}

/* ----------------------------------------------------------------------
   files of earlier versions hold the counts only (format NCOUNTS)
------------------------------------------------------------------------- */

void CementBreaks::unpack(const double *values, Saved &saved, Error *error)
{
  if (values[0] != NCOUNTS && values[0] != NCOUNTS + WITH_RECORDS)
    error->all(FLERR, "Bond cement: corrupt restart file (format {}, expected {} or {})",
               values[0], (int) NCOUNTS, NCOUNTS + WITH_RECORDS);
  for (int k = 0; k < NCOUNTS; k++) {
    const double c = values[1 + k];
    if (!(c >= 0.0 && c <= 9.0e15) || c != std::floor(c))
      error->all(FLERR, "Bond cement: corrupt restart file (break count {} = {})", k + 1, c);
    saved.count[k] = c;
  }
  saved.records.clear();
  if (values[0] != NCOUNTS + WITH_RECORDS) return;
  const double n = values[1 + NCOUNTS];
  if (!(n >= 0.0 && n <= 1e12) || n != std::floor(n) || values[2 + NCOUNTS] != -n - 1.0)
    error->all(FLERR, "Bond cement: corrupt restart file ({} break records)", n);
  const double *rows = values + 3 + NCOUNTS;
  saved.records.assign(rows, rows + static_cast<bigint>(n) * FixCementBreakRecords::NRECORD);
}

/* ----------------------------------------------------------------------
   after read_restart: the counts go on from the file's (held on processor 0,
   summed by compute cement/breaks like the counts made here), the records
   are released with the next ones
------------------------------------------------------------------------- */

void CementBreaks::restore(const Saved &saved)
{
  for (int k = 1; k <= NCOUNTS; k++) count[k] = (comm->me == 0) ? saved.count[k - 1] : 0.0;
  if (saved.records.empty() || comm->me != 0) return;
  if (records)
    records->restore(saved.records);
  else
    error->warning(FLERR, "Bond cement: the restart file holds {} break records not yet dumped, "
                   "and no store/local fix takes them: they are dropped",
                   saved.records.size() / FixCementBreakRecords::NRECORD);
}

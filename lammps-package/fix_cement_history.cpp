/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   fix CEMENT_HISTORY: the per-bond history of bond_style cement. LAMMPS's
   FixBondHistory (rest length and state per bond slot of each atom, which
   travel with the atoms and are kept in restart files) plus the break
   counts in restart files and a "Cement Bonds" data file section. Made by
   BondCement::init_style(); see doc/bond_cement.rst.
------------------------------------------------------------------------- */

#include "fix_cement_history.h"

#include "bond_cement.h"
#include "cement_breaks.h"
#include "cement_data_section.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "neighbor.h"

#include <cmath>

using namespace LAMMPS_NS;

static constexpr int NCOUNTS = 6;         // CementBreaks::count[1..6]
static constexpr int WITH_RECORDS = 100;   // format NCOUNTS + 100: break records follow
static constexpr int RECORD_SIZE = 8;      // FixCementBreakRecords::NRECORD

/* ---------------------------------------------------------------------- */

FixCementHistory::FixCementHistory(LAMMPS *_lmp, int narg, char **arg) :
    FixBondHistory(_lmp, narg, arg), break_counts(nullptr), records(nullptr), state_cache(nullptr), data_relevant(0),
    deleted_flag(nullptr), counts_restored(0), ncol(0), max_bonds(0), nwritten(0)
{
  setflag = nullptr;    // set by the bond style (FixBondHistory leaves it unset)
  for (double &c : restart_counts) c = 0.0;
  wd_section = 0;    // until some cement bond has a state worth writing
}

/* ---------------------------------------------------------------------- */

FixCementHistory::~FixCementHistory()
{
  if (deleted_flag) *deleted_flag = 1;
}

/* ---------------------------------------------------------------------- */

int FixCementHistory::setmask()
{
  return FixBondHistory::setmask() | FixConst::MIN_PRE_EXCHANGE | FixConst::MIN_POST_NEIGHBOR;
}

/* ----------------------------------------------------------------------
   the zones 1 <-> 2 of the bond style's state cache into the history (the
   bond store and the per-atom arrays of the owned copies), before atoms
   migrate and the bond list is rebuilt: every other change of state was
   stored when it happened. This history is made with update_flag 0 (the
   style writes the per-atom arrays itself), so FixBondHistory's own
   pre_exchange() copies nothing
------------------------------------------------------------------------- */

void FixCementHistory::pre_exchange()
{
  const CementStateCache *c = state_cache;
  if (!c || !c->state || !c->full_list || !bondstore || c->ncalls != neighbor->ncalls ||
      c->nbondlist != neighbor->nbondlist)
    return;
  int **bondlist = neighbor->bondlist;
  double **stored = atom->darray[index];
  for (int n = 0; n < c->nbondlist; n++) {
    const int now = c->state[n];
    const double was = bondstore[n][1];
    if (!((now == 1 || now == 2) && (was == 1.0 || was == 2.0) && was != now)) continue;
    bondstore[n][1] = now;
    const int type = bondlist[n][2];
    if (type <= 0) continue;
    for_each_owned_copy(atom, bondlist[n][0], bondlist[n][1], type,
                        [&](int a, int m, int) { stored[a][m * ndata + 1] = now; });
  }
}

/* ----------------------------------------------------------------------
   bond i's slot m goes to the data section: a cement bond (type > 0; broken
   bonds are not written to data files) that has been computed (state != 0),
   once per bond: at its only copy (newton_bond on) or the lower-ID atom's
------------------------------------------------------------------------- */

int FixCementHistory::written_here(int i, int m) const
{
  const int type = atom->bond_type[i][m];
  if (type <= 0 || !setflag || !setflag[type]) return 0;
  if (!force->newton_bond && atom->bond_atom[i][m] < atom->tag[i]) return 0;
  return atom->darray[index][i][m * ndata + 1] != 0.0;
}

/* ----------------------------------------------------------------------
   write_data writes the sections only when they hold something a data file
   would otherwise lose: a captured rest length (set) or a state (stateless)
   of a bond computed at least once; as many sections as the atom with the
   most such bonds needs (CementDataSection::BONDS_PER_SECTION per section).
   Collective; called at every init (the bond style's init_style) and after
   every run (for write_data noinit)
------------------------------------------------------------------------- */

void FixCementHistory::update_wd_section()
{
  int nmax = 0;
  if (data_relevant)
    for (int i = 0; i < atom->nlocal; i++) {
      int count = 0;
      for (int m = 0; m < atom->num_bond[i]; m++) count += written_here(i, m);
      nmax = MAX(nmax, count);
    }
  int all;
  MPI_Allreduce(&nmax, &all, 1, MPI_INT, MPI_MAX, world);
  max_bonds = all;
  constexpr int per = CementDataSection::BONDS_PER_SECTION;
  wd_section = (all + per - 1) / per;
}

/* ---------------------------------------------------------------------- */

void FixCementHistory::post_run()
{
  update_wd_section();
  if (auto *bond = dynamic_cast<BondCement *>(force->bond_match("cement")))
    bond->set_check.report("run");
}

/* ----------------------------------------------------------------------
   the set check (cement_set_check.h): the bonds set by the set-up's force
   computation, reported after it (all processors)
------------------------------------------------------------------------- */

void FixCementHistory::setup(int)
{
  if (auto *bond = dynamic_cast<BondCement *>(force->bond_match("cement")))
    bond->set_check.report("set-up");
}

void FixCementHistory::min_setup(int vflag)
{
  setup(vflag);
}

/* ----------------------------------------------------------------------
   FixBondHistory's record, then the break counts summed over all
   processors: Modify::write_restart() calls this on every processor
   (Bond::write_restart() runs on processor 0 only, which cannot sum them)
------------------------------------------------------------------------- */

void FixCementHistory::write_restart(FILE *fp)
{
  pre_exchange();    // as FixBondHistory::write_restart()

  double counts[NCOUNTS] = {0.0};
  if (break_counts) MPI_Allreduce(&break_counts[1], counts, NCOUNTS, MPI_DOUBLE, MPI_SUM, world);

  // the unreleased break records of every processor, gathered on proc 0
  const int mine = records ? static_cast<int>(records->size()) : 0;
  std::vector<int> sizes(comm->nprocs), displs(comm->nprocs);
  MPI_Gather(&mine, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, world);
  int total = 0;
  for (int p = 0; p < comm->nprocs && comm->me == 0; p++) {
    displs[p] = total;
    total += sizes[p];
  }
  std::vector<double> rows(total);
  MPI_Gatherv(records ? records->data() : nullptr, mine, MPI_DOUBLE, rows.data(), sizes.data(),
              displs.data(), MPI_DOUBLE, 0, world);

  if (comm->me == 0) {
    // stored_flag, the format (NCOUNTS + WITH_RECORDS), the counts, the number of records
    // twice (n, -n-1: a corrupt count is told before it is used), the records
    std::vector<double> list = {(double) stored_flag, (double) (NCOUNTS + WITH_RECORDS)};
    list.insert(list.end(), counts, counts + NCOUNTS);
    const double nrec = (double) (total / RECORD_SIZE);
    list.push_back(nrec);
    list.push_back(-nrec - 1.0);
    list.insert(list.end(), rows.begin(), rows.end());
    int size = static_cast<int>(list.size() * sizeof(double));
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list.data(), sizeof(double), list.size(), fp);
  }
}

/* ---------------------------------------------------------------------- */

void FixCementHistory::restart(char *buf)
{
  auto *list = (double *) buf;
  if (list[0] != 0.0 && list[0] != 1.0)
    error->all(FLERR, "Bond style cement: corrupt restart file (history flag {})", list[0]);
  stored_flag = static_cast<int>(list[0]);
  // files of earlier versions hold the counts only (format NCOUNTS)
  if (list[1] != NCOUNTS && list[1] != NCOUNTS + WITH_RECORDS)
    error->all(FLERR, "Bond style cement: corrupt restart file (format {}, expected {} or {})",
               list[1], NCOUNTS, NCOUNTS + WITH_RECORDS);
  for (int k = 0; k < NCOUNTS; k++) {
    const double c = list[2 + k];
    if (!(c >= 0.0 && c <= 9.0e15) || c != std::floor(c))
      error->all(FLERR, "Bond style cement: corrupt restart file (break count {} = {})", k + 1, c);
    restart_counts[k] = c;
  }
  restart_records.clear();
  if (list[1] == NCOUNTS + WITH_RECORDS) {
    const double n = list[2 + NCOUNTS];
    if (!(n >= 0.0 && n <= 1e12) || n != std::floor(n) || list[3 + NCOUNTS] != -n - 1.0)
      error->all(FLERR, "Bond style cement: corrupt restart file ({} break records)", n);
    const double *rows = list + 4 + NCOUNTS;
    restart_records.assign(rows, rows + static_cast<bigint>(n) * RECORD_SIZE);
  }
  counts_restored = 1;
}

/* ----------------------------------------------------------------------
   section mth ("Cement Bonds", "Cement Bonds 2", ...): one row per owned
   atom, ID then 3 values per bond (partner ID, rest length, state) for the
   atom's bonds mth*B to mth*B + B - 1 (B = BONDS_PER_SECTION) of those
   written, padded with zeros (partner 0: none). Collective
------------------------------------------------------------------------- */

void FixCementHistory::write_data_section_size(int mth, int &nx, int &ny)
{
  if (mth == 0) {
    if (wd_section > CementDataSection::MAX_SECTIONS)
      error->all(FLERR,
                 "Bond style cement: an atom has {} cement bonds with a captured state, more than "
                 "the {} the Cement Bonds sections of a data file can hold: use write_restart",
                 max_bonds, CementDataSection::MAX_SECTIONS * CementDataSection::BONDS_PER_SECTION);
    pre_exchange();    // the zones 1 <-> 2 of the bond style's cache into the history
    bigint n = 0;
    for (int i = 0; i < atom->nlocal; i++)
      for (int m = 0; m < atom->num_bond[i]; m++) n += written_here(i, m);
    MPI_Allreduce(&n, &nwritten, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  }
  ncol = 3 * bonds_in_section(mth);
  nx = atom->nlocal;
  ny = 1 + ncol;
}

/* ---------------------------------------------------------------------- */

int FixCementHistory::bonds_in_section(int mth) const
{
  constexpr int per = CementDataSection::BONDS_PER_SECTION;
  return MAX(1, MIN(per, max_bonds - mth * per));    // property/atom needs a column at least
}

/* ---------------------------------------------------------------------- */

void FixCementHistory::write_data_section_pack(int mth, double **buf)
{
  const int first = mth * CementDataSection::BONDS_PER_SECTION;
  const int last = first + bonds_in_section(mth);
  double **stored = atom->darray[index];
  for (int i = 0; i < atom->nlocal; i++) {
    buf[i][0] = ubuf(atom->tag[i]).d;
    int col = 1, k = 0;
    for (int m = 0; m < atom->num_bond[i]; m++) {
      if (!written_here(i, m)) continue;
      if (k >= first && k < last) {
        buf[i][col++] = ubuf(atom->bond_atom[i][m]).d;
        buf[i][col++] = stored[i][m * ndata];
        buf[i][col++] = stored[i][m * ndata + 1];
      }
      k++;
    }
    for (; col <= ncol; col++) buf[i][col] = (col % 3 == 1) ? ubuf((tagint) 0).d : 0.0;
  }
}

/* ----------------------------------------------------------------------
   only called by proc 0; the recipe goes into the log (with the first
   section) and, as each section's comment (which read_data ignores), into
   the file itself
------------------------------------------------------------------------- */

void FixCementHistory::write_data_section_keyword(int mth, FILE *fp)
{
  using CementDataSection::array_name;
  using CementDataSection::section_name;
  utils::print(fp, "\n{} # ID then partner-ID r0 state per bond; read with fix ID all "
                   "property/atom d2_{} {} writedata no\n\n",
               section_name(mth), array_name(mth), ncol);
  if (mth != 0) return;
  std::string fixes, keywords;
  for (int m = 0; m < wd_section; m++) {
    fixes += fmt::format("  fix {} all property/atom d2_{} {} writedata no\n", array_name(m),
                         array_name(m), 3 * bonds_in_section(m));
    keywords += fmt::format(" fix {} NULL \"{}\"", array_name(m), section_name(m));
  }
  utils::logmesg(lmp,
                 "Bond style cement: wrote the rest lengths and states of {} cement bonds to {} "
                 "section(s) 'Cement Bonds'. To read them back, before read_data:\n{}"
                 "  read_data FILE{}\n",
                 nwritten, wd_section, fixes, keywords);
}

/* ----------------------------------------------------------------------
   full precision ({} is the shortest exact form); only called by proc 0
------------------------------------------------------------------------- */

void FixCementHistory::write_data_section(int /*mth*/, FILE *fp, int n, double **buf,
                                          int /*index*/)
{
  for (int i = 0; i < n; i++) {
    std::string line = fmt::format("{}", (tagint) ubuf(buf[i][0]).i);
    for (int col = 1; col <= ncol; col += 3)
      line += fmt::format(" {} {} {}", (tagint) ubuf(buf[i][col]).i, buf[i][col + 1],
                          static_cast<int>(buf[i][col + 2]));
    utils::print(fp, line + "\n");
  }
}

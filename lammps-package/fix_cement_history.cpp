/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#include "fix_cement_history.h"

#include "cement_set_report.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "neighbor.h"
#include "update.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

FixCementHistory::FixCementHistory(LAMMPS *_lmp, int narg, char **arg) :
    FixBondHistory(_lmp, narg, arg), breaks(nullptr), set_report(nullptr), state_cache(nullptr),
    data_relevant(0), deleted_flag(nullptr), data(_lmp, this), restored(false)
{
  setflag = nullptr;    // set by the bond style (FixBondHistory leaves it unset)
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
  if (prepare_bondlist) prepare_bondlist(prepare_bondlist_arg);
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

/* ---------------------------------------------------------------------- */

void FixCementHistory::post_run()
{
  update_wd_section();
  if (set_report) set_report->report("run");
  if (breaks && update->whichflag == 2) breaks->end_minimize();
}

/* ----------------------------------------------------------------------
   the set report: the bonds set by the set-up's force computation,
   reported after it (all processors)
------------------------------------------------------------------------- */

void FixCementHistory::setup(int)
{
  if (set_report) set_report->report("set-up");
}

/* ----------------------------------------------------------------------
   FixBondHistory's stored_flag, then the breaks' restart values (summed and
   gathered over all processors: Modify::write_restart() calls this on every
   processor, Bond::write_restart() runs on processor 0 only)
------------------------------------------------------------------------- */

void FixCementHistory::write_restart(FILE *fp)
{
  pre_exchange();    // as FixBondHistory::write_restart()
  std::vector<double> list = {(double) stored_flag};
  if (breaks) {
    const std::vector<double> values = breaks->restart_values();
    list.insert(list.end(), values.begin(), values.end());
  } else {    // a user's own fix: no breaks (the counts-only format)
    list.resize(2 + CementBreaks::NCOUNTS, 0.0);
    list[1] = CementBreaks::NCOUNTS;
  }
  if (comm->me != 0) return;
  int size = static_cast<int>(list.size() * sizeof(double));
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list.data(), sizeof(double), list.size(), fp);
}

/* ---------------------------------------------------------------------- */

void FixCementHistory::restart(char *buf)
{
  auto *list = (double *) buf;
  if (list[0] != 0.0 && list[0] != 1.0)
    error->all(FLERR, "Bond cement: corrupt restart file (history flag {})", list[0]);
  stored_flag = static_cast<int>(list[0]);
  CementBreaks::unpack(list + 1, saved, error);
  restored = true;
}

/* ---------------------------------------------------------------------- */

void FixCementHistory::write_data_section_size(int mth, int &nx, int &ny)
{
  if (mth == 0) pre_exchange();    // the zones 1 <-> 2 of the bond style's cache into the history
  data.size(mth, nx, ny);
}

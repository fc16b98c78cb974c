/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)

   fix CEMENT_HISTORY: the per-bond history of bond_style cement. LAMMPS's
   FixBondHistory (rest length and state per bond slot of each atom, which
   travel with the atoms and are kept in restart files) plus the break
   counts in restart files and a "Cement Bonds" data file section. Made by
   BondCement::init_style(); see doc/bond_cement.rst.
------------------------------------------------------------------------- */

#include "fix_cement_history.h"

#include "bond_cement.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"

#include <cmath>

using namespace LAMMPS_NS;

static constexpr int NCOUNTS = 6;    // BondCement::nbreaks_local[1..6]

/* ---------------------------------------------------------------------- */

FixCementHistory::FixCementHistory(LAMMPS *_lmp, int narg, char **arg) :
    FixBondHistory(_lmp, narg, arg), bond(nullptr), data_relevant(0), counts_restored(0), ncol(0),
    nwritten(0)
{
  setflag = nullptr;    // set by the bond style (FixBondHistory leaves it unset)
  for (double &c : restart_counts) c = 0.0;
  wd_section = 0;    // until some cement bond has a state worth writing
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
   write_data writes the section only when it holds something a data file
   would otherwise lose: a captured rest length (set) or a state (stateless)
   of a bond computed at least once. Collective; called at every init (the
   bond style's init_style) and after every run (for write_data noinit)
------------------------------------------------------------------------- */

void FixCementHistory::update_wd_section()
{
  int any = 0;
  if (data_relevant)
    for (int i = 0; i < atom->nlocal && !any; i++)
      for (int m = 0; m < atom->num_bond[i]; m++)
        if (written_here(i, m)) {
          any = 1;
          break;
        }
  MPI_Allreduce(&any, &wd_section, 1, MPI_INT, MPI_MAX, world);
}

/* ---------------------------------------------------------------------- */

void FixCementHistory::post_run()
{
  update_wd_section();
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
  if (bond) MPI_Allreduce(&bond->nbreaks_local[1], counts, NCOUNTS, MPI_DOUBLE, MPI_SUM, world);

  if (comm->me == 0) {
    double list[2 + NCOUNTS];
    list[0] = stored_flag;
    list[1] = NCOUNTS;
    for (int k = 0; k < NCOUNTS; k++) list[2 + k] = counts[k];
    int size = (2 + NCOUNTS) * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 2 + NCOUNTS, fp);
  }
}

/* ---------------------------------------------------------------------- */

void FixCementHistory::restart(char *buf)
{
  auto *list = (double *) buf;
  stored_flag = static_cast<int>(list[0]);
  const int n = static_cast<int>(list[1]);
  if (n != NCOUNTS)
    error->all(FLERR, "Bond style cement: the restart file holds {} break counts, expected {}", n,
               NCOUNTS);
  for (int k = 0; k < NCOUNTS; k++) restart_counts[k] = list[2 + k];
  counts_restored = 1;
}

/* ----------------------------------------------------------------------
   the "Cement Bonds" section: one row per owned atom, ID then 3 values per
   bond (partner ID, rest length, state), as many bonds as the atom with the
   most, padded with zeros (partner 0: none). Collective
------------------------------------------------------------------------- */

void FixCementHistory::write_data_section_size(int /*mth*/, int &nx, int &ny)
{
  int nmax = 0;
  bigint n = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    int count = 0;
    for (int m = 0; m < atom->num_bond[i]; m++) count += written_here(i, m);
    nmax = MAX(nmax, count);
    n += count;
  }
  int all;
  MPI_Allreduce(&nmax, &all, 1, MPI_INT, MPI_MAX, world);
  MPI_Allreduce(&n, &nwritten, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  ncol = 3 * MAX(all, 1);    // fix property/atom arrays need at least one column
  nx = atom->nlocal;
  ny = 1 + ncol;
}

/* ---------------------------------------------------------------------- */

void FixCementHistory::write_data_section_pack(int /*mth*/, double **buf)
{
  double **stored = atom->darray[index];
  for (int i = 0; i < atom->nlocal; i++) {
    buf[i][0] = ubuf(atom->tag[i]).d;
    int col = 1;
    for (int m = 0; m < atom->num_bond[i]; m++) {
      if (!written_here(i, m)) continue;
      buf[i][col++] = ubuf(atom->bond_atom[i][m]).d;
      buf[i][col++] = stored[i][m * ndata];
      buf[i][col++] = stored[i][m * ndata + 1];
    }
    for (; col <= ncol; col++) buf[i][col] = (col % 3 == 1) ? ubuf((tagint) 0).d : 0.0;
  }
}

/* ----------------------------------------------------------------------
   only called by proc 0; the recipe goes into the log and, as the section's
   comment (which read_data ignores), into the file itself
------------------------------------------------------------------------- */

void FixCementHistory::write_data_section_keyword(int /*mth*/, FILE *fp)
{
  utils::print(fp, "\nCement Bonds # ID then partner-ID r0 state per bond; read with fix ID all "
                   "property/atom d2_cement_bonds {} writedata no\n\n",
               ncol);
  utils::logmesg(lmp,
                 "Bond style cement: wrote the rest lengths and states of {} cement bonds to "
                 "section 'Cement Bonds' ({} values per atom). To read them back, before "
                 "read_data:\n  fix cement_bonds all property/atom d2_cement_bonds {} writedata no\n"
                 "  read_data FILE fix cement_bonds NULL \"Cement Bonds\"\n",
                 nwritten, ncol, ncol);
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

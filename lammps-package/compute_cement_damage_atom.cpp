/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   compute cement/damage/atom: broken bonds per atom. See
   doc/compute_cement_damage_atom.rst.
------------------------------------------------------------------------- */

#include "compute_cement_damage_atom.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "update.h"

#include <vector>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

ComputeCementDamageAtom::ComputeCementDamageAtom(LAMMPS *_lmp, int narg, char **arg) :
    Compute(_lmp, narg, arg), nmax(0), damage(nullptr)
{
  if (narg != 3)
    error->all(FLERR,
               "Illegal compute cement/damage/atom command: expected 'compute ID group "
               "cement/damage/atom', got {} args",
               narg);
  if (!atom->molecular)
    error->all(FLERR, "Compute cement/damage/atom needs an atom style with bonds");
  peratom_flag = 1;
  size_peratom_cols = 0;
}

/* ---------------------------------------------------------------------- */

ComputeCementDamageAtom::~ComputeCementDamageAtom()
{
  memory->destroy(damage);
}

/* ----------------------------------------------------------------------
   each broken bond once at the atom that stores it (both atoms with
   newton_bond off); with newton_bond on its partner is counted where it
   is owned: the partners that are not owned here are sent to every
   processor (a broken bond's partner may be far beyond the ghost cutoff,
   so a reverse communication would not reach it). Breaks across
   processors are few, so this stays small.
------------------------------------------------------------------------- */

void ComputeCementDamageAtom::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  if (atom->nmax > nmax) {
    memory->destroy(damage);
    nmax = atom->nmax;
    memory->create(damage, nmax, "cement/damage/atom:damage");
    vector_atom = damage;
  }
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) damage[i] = 0.0;

  int *num_bond = atom->num_bond;
  int **bond_type = atom->bond_type;
  tagint **bond_atom = atom->bond_atom;
  const int newton_bond = force->newton_bond;
  std::vector<tagint> elsewhere;    // partners of broken bonds not owned here (newton_bond on)
  for (int i = 0; i < nlocal; i++) {
    for (int m = 0; m < num_bond[i]; m++) {
      if (bond_type[i][m] != 0) continue;
      damage[i] += 1.0;
      if (!newton_bond) continue;
      const int j = atom->map(bond_atom[i][m]);
      if (j >= 0 && j < nlocal) damage[j] += 1.0;
      else elsewhere.push_back(bond_atom[i][m]);
    }
  }

  if (newton_bond && comm->nprocs > 1) {
    int n = static_cast<int>(elsewhere.size());
    std::vector<int> counts(comm->nprocs), displs(comm->nprocs, 0);
    MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
    for (int p = 1; p < comm->nprocs; p++) displs[p] = displs[p - 1] + counts[p - 1];
    std::vector<tagint> all(displs.back() + counts.back());
    MPI_Allgatherv(elsewhere.data(), n, MPI_LMP_TAGINT, all.data(), counts.data(), displs.data(),
                   MPI_LMP_TAGINT, world);
    for (const tagint t : all) {
      const int j = atom->map(t);
      if (j >= 0 && j < nlocal) damage[j] += 1.0;
    }
  }

  int *mask = atom->mask;
  for (int i = 0; i < nlocal; i++)
    if (!(mask[i] & groupbit)) damage[i] = 0.0;
}

/* ---------------------------------------------------------------------- */

double ComputeCementDamageAtom::memory_usage()
{
  return (double) nmax * sizeof(double);
}

/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   compute cement/fragments: fragment counts and masses from per-atom
   fragment IDs. See doc/compute_cement_fragments.rst.
------------------------------------------------------------------------- */

#include "compute_cement_fragments.h"

#include "arg_info.h"
#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <map>

using namespace LAMMPS_NS;

static constexpr int NCOLS = 3;    // fragment ID, atoms, mass

/* ---------------------------------------------------------------------- */

ComputeCementFragments::ComputeCementFragments(LAMMPS *_lmp, int narg, char **arg) :
    Compute(_lmp, narg, arg), ids(nullptr), nlargest(10), computed(-1), from_bonds(false), nmax(0),
    fragment_id(nullptr)
{
  if (narg != 4 && narg != 6)
    error->all(FLERR,
               "Illegal compute cement/fragments command: expected 'compute ID group "
               "cement/fragments c_ID [largest N]', got {} args",
               narg);
  if (strcmp(arg[3], "bonds") == 0) {
    from_bonds = true;
  } else {
    ArgInfo argi(arg[3], ArgInfo::COMPUTE);
    if (argi.get_type() != ArgInfo::COMPUTE || argi.get_dim() != 0)
      error->all(FLERR,
                 "Compute cement/fragments: {} must be c_ID of a per-atom vector compute of "
                 "fragment IDs (e.g. compute aggregate/atom) or 'bonds'",
                 arg[3]);
    id_ids = argi.get_name();
  }
  if (narg == 6) {
    if (strcmp(arg[4], "largest") != 0)
      error->all(FLERR, "Compute cement/fragments: unknown keyword {} (allowed: largest)", arg[4]);
    nlargest = utils::inumeric(FLERR, arg[5], false, lmp);
    if (nlargest < 1 || nlargest > 1000000)
      error->all(FLERR, "Compute cement/fragments: largest {} is out of range (1 to 1000000)",
                 arg[5]);
  }
  scalar_flag = vector_flag = local_flag = 1;
  size_vector = nlargest;
  extscalar = extvector = 0;
  size_local_rows = 0;
  size_local_cols = NCOLS;
  vector = new double[size_vector];
  for (int i = 0; i < size_vector; i++) vector[i] = 0.0;
  if (from_bonds) {
    peratom_flag = 1;
    size_peratom_cols = 0;
    comm_forward = comm_reverse = 1;
  }
}

/* ---------------------------------------------------------------------- */

ComputeCementFragments::~ComputeCementFragments()
{
  delete[] vector;
  memory->destroy(fragment_id);
}

/* ---------------------------------------------------------------------- */

void ComputeCementFragments::init()
{
  computed = -1;
  if (from_bonds) {
    if (atom->tag_enable == 0 || !atom->molecular)
      error->all(FLERR, "Compute cement/fragments bonds needs atom IDs and bonds (a molecular "
                 "atom style)");
    if (group->dynamic[igroup])
      error->all(FLERR, "Compute cement/fragments bonds does not take a dynamic group");
    ids = this;
    return;
  }
  ids = modify->get_compute_by_id(id_ids);
  if (!ids)
    error->all(FLERR, "Compute cement/fragments: compute {} does not exist", id_ids);
  if (!ids->peratom_flag || ids->size_peratom_cols != 0)
    error->all(FLERR,
               "Compute cement/fragments: compute {} (style {}) does not give a per-atom vector "
               "of fragment IDs (use compute aggregate/atom, cluster/atom or fragment/atom)",
               id_ids, ids->style);
  computed = -1;
}

/* ----------------------------------------------------------------------
   "bonds": the fragment ID of every atom of the group, the lowest atom ID of
   the atoms joined to it by chains of bonds of non-zero type (a broken cement
   bond has type 0); 0 outside the group. The iteration of LAMMPS's compute
   aggregate/atom, whose IDs these are when its cutoff joins no unbonded pair
   (aggregate/atom 1e-6 in the scenes), without the full neighbour list it
   builds at each call for that cutoff
------------------------------------------------------------------------- */

static constexpr int MAXLOOP = 100;    // as compute aggregate/atom

void ComputeCementFragments::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  if (atom->nmax > nmax) {
    memory->destroy(fragment_id);
    nmax = atom->nmax;
    memory->create(fragment_id, nmax, "cement/fragments:fragment_id");
    vector_atom = fragment_id;
  }
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const tagint *tag = atom->tag;
  const int *mask = atom->mask;
  const int *num_bond = atom->num_bond;
  int **bond_type = atom->bond_type;
  tagint **bond_atom = atom->bond_atom;
  for (int i = 0; i < nall; i++) fragment_id[i] = (mask[i] & groupbit) ? tag[i] : 0.0;

  int counter = 0;
  while (counter < MAXLOOP) {
    comm->forward_comm(this);
    ++counter;
    // bonds stored on one side only: the ghosts' lower IDs back to their owners
    if (force->newton_bond) comm->reverse_comm(this);
    int change = 0;
    while (true) {
      int done = 1;
      for (int i = 0; i < nlocal; i++) {
        if (!(mask[i] & groupbit)) continue;
        for (int b = 0; b < num_bond[i]; b++) {
          if (bond_type[i][b] == 0) continue;
          const int k = atom->map(bond_atom[i][b]);
          if (k < 0 || !(mask[k] & groupbit) || fragment_id[i] == fragment_id[k]) continue;
          fragment_id[i] = fragment_id[k] = std::min(fragment_id[i], fragment_id[k]);
          done = 0;
        }
      }
      if (!done) change = 1;
      if (done) break;
    }
    int anychange = 0;
    MPI_Allreduce(&change, &anychange, 1, MPI_INT, MPI_MAX, world);
    if (!anychange) break;
  }
  if (comm->me == 0 && counter >= MAXLOOP)
    error->warning(FLERR, "Compute cement/fragments bonds did not converge after {} iterations",
                   MAXLOOP);
}

int ComputeCementFragments::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  for (int i = 0; i < n; i++) buf[i] = fragment_id[list[i]];
  return n;
}

void ComputeCementFragments::unpack_forward_comm(int n, int first, double *buf)
{
  // a ghost takes its owner's ID only when it is lower
  for (int i = 0; i < n; i++) fragment_id[first + i] = std::min(buf[i], fragment_id[first + i]);
}

int ComputeCementFragments::pack_reverse_comm(int n, int first, double *buf)
{
  for (int i = 0; i < n; i++) buf[i] = fragment_id[first + i];
  return n;
}

void ComputeCementFragments::unpack_reverse_comm(int n, int *list, double *buf)
{
  for (int i = 0; i < n; i++) fragment_id[list[i]] = std::min(buf[i], fragment_id[list[i]]);
}

/* ----------------------------------------------------------------------
   per fragment (the atoms of the group with the same ID > 0): atoms and
   mass on this processor, then all of them on every processor, merged
   (each processor sends one entry per fragment it holds atoms of)
------------------------------------------------------------------------- */

void ComputeCementFragments::gather()
{
  if (!ids) init();
  // once per step for the scalar, vector and local array together (LAMMPS clears the
  // compute's invoked flag when the atoms may have moved)
  if (computed == update->ntimestep && (ids->invoked_flag & Compute::INVOKED_PERATOM)) return;
  computed = update->ntimestep;
  if (!(ids->invoked_flag & Compute::INVOKED_PERATOM)) {
    ids->compute_peratom();
    ids->invoked_flag |= Compute::INVOKED_PERATOM;
  }
  const double *id_of = ids->vector_atom;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  std::map<double, std::pair<double, double>> mine;    // ID -> (atoms, mass)
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit) || id_of[i] <= 0.0) continue;
    const double m = atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
    auto &entry = mine[id_of[i]];
    entry.first += 1.0;
    entry.second += m;
  }
  std::vector<double> send;
  send.reserve(mine.size() * NCOLS);
  for (const auto &e : mine) {
    send.push_back(e.first);
    send.push_back(e.second.first);
    send.push_back(e.second.second);
  }
  const int nprocs = comm->nprocs;
  int n = static_cast<int>(send.size());
  std::vector<int> counts(nprocs), displs(nprocs, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int p = 1; p < nprocs; p++) displs[p] = displs[p - 1] + counts[p - 1];
  std::vector<double> all(displs.back() + counts.back());
  MPI_Allgatherv(send.data(), n, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE,
                 world);

  std::map<double, std::pair<double, double>> merged;
  for (size_t k = 0; k + NCOLS <= all.size(); k += NCOLS) {
    auto &entry = merged[all[k]];
    entry.first += all[k + 1];
    entry.second += all[k + 2];
  }
  // by decreasing mass, then increasing ID: the same order on every processor and every run
  std::vector<std::array<double, NCOLS>> frag;
  frag.reserve(merged.size());
  for (const auto &e : merged) frag.push_back({e.first, e.second.first, e.second.second});
  std::stable_sort(frag.begin(), frag.end(),
                   [](const std::array<double, NCOLS> &a, const std::array<double, NCOLS> &b) {
                     return a[2] > b[2];
                   });
  rows.clear();
  for (const auto &f : frag) rows.insert(rows.end(), f.begin(), f.end());
}

/* ---------------------------------------------------------------------- */

double ComputeCementFragments::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  gather();
  scalar = static_cast<double>(rows.size() / NCOLS);
  return scalar;
}

/* ---------------------------------------------------------------------- */

void ComputeCementFragments::compute_vector()
{
  invoked_vector = update->ntimestep;
  gather();
  const int nfrag = static_cast<int>(rows.size() / NCOLS);
  for (int i = 0; i < size_vector; i++) vector[i] = (i < nfrag) ? rows[(size_t) i * NCOLS + 2] : 0.0;
}

/* ----------------------------------------------------------------------
   every fragment once over all processors: the rows on processor 0
------------------------------------------------------------------------- */

void ComputeCementFragments::compute_local()
{
  invoked_local = update->ntimestep;
  gather();
  const int nfrag = (comm->me == 0) ? static_cast<int>(rows.size() / NCOLS) : 0;
  row_ptr.resize(nfrag);
  for (int i = 0; i < nfrag; i++) row_ptr[i] = &rows[(size_t) i * NCOLS];
  size_local_rows = nfrag;
  array_local = nfrag ? row_ptr.data() : nullptr;
}

/* ---------------------------------------------------------------------- */

double ComputeCementFragments::memory_usage()
{
  return (double) rows.capacity() * sizeof(double) + (double) row_ptr.capacity() * sizeof(double *) +
      (double) nmax * sizeof(double);
}

/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   the friction history of pair_style bumper/kk: LAMMPS's fix
   neigh/history/kk, with room for every atom's partners reserved after
   each neighbour-list build, and its restart through the arrays it keeps.
   Made by PairBumperKokkos::init_style() (not a style of the input).
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_BUMPER_HISTORY_KOKKOS_H
#define LMP_PAIR_BUMPER_HISTORY_KOKKOS_H

#include "atom.h"
#include "fix_neigh_history_kokkos.h"
#include "neigh_list_kokkos.h"
#include "pair_bumper.h"

#include <cstring>

namespace LAMMPS_NS {

// FixNeighHistoryKokkos (LAMMPS 4 Jul 2026) marks every listed pair as a partner after a build
// (its post_neighbor() stores the neighbour's index where the plain fix stores 0), and when an
// atom has more partners than it has room for at the next exchange, it grows its arrays but
// goes on writing through the device views of the old ones: the partners beyond the old room
// are lost, and with them the contacts' history (seen as tangential springs reset after a
// neighbour-list build). Here the room is made beforehand: after each build, at least the
// number of listed pairs each atom is part of, the most partners it can have at the next
// exchange.
// Its restart is the plain fix's (FixNeighHistory), which reads and writes the host's per-atom
// arrays: here they are the host sides of its DualViews, brought up to date first (copy_arrays()
// of an atom onto itself syncs them to the host and marks them changed there, the one public way
// in); and the plain fix's unpack_restart() would put an atom's partners into memory pages of its
// own, which the KOKKOS fix never reads: here they go into its arrays.
template <class DeviceType> class FixBumperHistoryKokkos : public FixNeighHistoryKokkos<DeviceType> {
 public:
  FixBumperHistoryKokkos(class LAMMPS *lmp, int narg, char **arg) :
      FixNeighHistoryKokkos<DeviceType>(lmp, narg, arg)
  {
  }

  static Fix *creator(class LAMMPS *lmp, int narg, char **arg)
  {
    return new FixBumperHistoryKokkos<DeviceType>(lmp, narg, arg);
  }

  // between runs, not the pre_exchange() of the write_restart command (as the plain style's)
  void write_restart(FILE *fp) override
  {
    static_cast<PairBumper *>(this->pair)->write_history_restart(this, fp);
  }

  int size_restart(int i) override
  {
    this->copy_arrays(i, i, 0);
    return FixNeighHistory::size_restart(i);
  }

  int pack_restart(int i, double *buf) override
  {
    this->copy_arrays(i, i, 0);
    return FixNeighHistory::pack_restart(i, buf);
  }

  void unpack_restart(int nlocal, int nth) override
  {
    double **extra = this->atom->extra;
    int m = 0;
    for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
    m++;
    const int n = static_cast<int>(extra[nlocal][m++]);
    if (n > this->maxpartner) {
      this->maxpartner = n + 8;
      this->grow_arrays(this->atom->nmax);
    }
    this->copy_arrays(nlocal, nlocal, 0);
    this->npartner[nlocal] = n;
    for (int p = 0; p < n; p++) {
      this->partner[nlocal][p] = static_cast<tagint>(ubuf(extra[nlocal][m++]).i);
      memcpy(&this->valuepartner[nlocal][this->dnum * p], &extra[nlocal][m], this->dnumbytes);
      m += this->dnum;
    }
  }

  void post_neighbor() override
  {
    FixNeighHistoryKokkos<DeviceType>::post_neighbor();
    auto *k_list = static_cast<NeighListKokkos<DeviceType> *>(this->pair->list);
    auto d_numneigh = k_list->d_numneigh;
    auto d_neighbors = k_list->d_neighbors;
    auto d_ilist = k_list->d_ilist;
    const int inum = this->pair->list->inum;
    const int nlocal = this->atom->nlocal;
    Kokkos::View<int *, DeviceType> count("bumper/kk:partners", nlocal > 0 ? nlocal : 1);
    Kokkos::parallel_for(
        Kokkos::RangePolicy<DeviceType>(0, inum), KOKKOS_LAMBDA(const int ii) {
          const int i = d_ilist[ii];
          const int jnum = d_numneigh[i];
          Kokkos::atomic_add(&count(i), jnum);
          for (int jj = 0; jj < jnum; jj++) {
            const int j = d_neighbors(i, jj) & NEIGHMASK;
            if (j < nlocal) Kokkos::atomic_add(&count(j), 1);
          }
        });
    int most = 0;
    Kokkos::parallel_reduce(
        Kokkos::RangePolicy<DeviceType>(0, nlocal),
        KOKKOS_LAMBDA(const int i, int &m) {
          if (count(i) > m) m = count(i);
        },
        Kokkos::Max<int>(most));
    if (most > this->maxpartner) {
      this->maxpartner = most + 8;
      this->grow_arrays(this->atom->nmax);
    }
  }
};

}    // namespace LAMMPS_NS

#endif

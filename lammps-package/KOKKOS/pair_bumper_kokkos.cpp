/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   pair_style bumper/kk: pair_style bumper (without friction) on a Kokkos
   device. See doc/pair_bumper.rst and doc/accelerated.md.
------------------------------------------------------------------------- */

#include "pair_bumper_kokkos.h"

#include "bumper.h"

#include "atom_kokkos.h"
#include "atom_masks.h"
#include "error.h"
#include "force.h"
#include "kokkos.h"
#include "memory_kokkos.h"
#include "neigh_list_kokkos.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

template <class DeviceType>
PairBumperKokkos<DeviceType>::PairBumperKokkos(LAMMPS *lmp) : PairBumper(lmp), need_dup(0)
{
  kokkosable = 1;
  atomKK = (AtomKokkos *) atom;
  execution_space = ExecutionSpaceFromDevice<DeviceType>::space;
  datamask_read = X_MASK | V_MASK | F_MASK | TYPE_MASK | ENERGY_MASK | VIRIAL_MASK;
  datamask_modify = F_MASK | ENERGY_MASK | VIRIAL_MASK;
  for (double &s : special_lj) s = 1.0;
}

/* ---------------------------------------------------------------------- */

template <class DeviceType> PairBumperKokkos<DeviceType>::~PairBumperKokkos()
{
  if (copymode) return;
  if (allocated) {
    memoryKK->destroy_kokkos(k_eatom, eatom);
    memoryKK->destroy_kokkos(k_vatom, vatom);
    eatom = nullptr;
    vatom = nullptr;
  }
}

/* ---------------------------------------------------------------------- */

template <class DeviceType> void PairBumperKokkos<DeviceType>::allocate()
{
  PairBumper::allocate();
  const int n = atom->ntypes;
  k_param = Kokkos::DualView<ParamKK **, Kokkos::LayoutRight, DeviceType>("PairBumper::param",
                                                                          n + 1, n + 1);
  d_param = k_param.template view<DeviceType>();
}

/* ----------------------------------------------------------------------
   the host's checks and neighbour request, then that request for KOKKOS:
   a half list (each pair once, its force added to both atoms)
------------------------------------------------------------------------- */

template <class DeviceType> void PairBumperKokkos<DeviceType>::init_style()
{
  // before the host's init_style(), which would make the history fix of the plain style
  if (any_friction())
    error->all(FLERR, "Pair style bumper/kk: friction (mu_s > 0) is not available on KOKKOS "
               "(its per-pair history is not on the device):\nuse pair_style bumper or bumper/omp "
               "in a run without -sf kk");
  PairBumper::init_style();

  neighflag = lmp->kokkos->neighflag;
  if (neighflag == FULL)
    error->all(FLERR, "Pair style bumper/kk needs a half neighbour list: use 'package kokkos neigh "
               "half' (or -pk kokkos neigh half)");
  auto request = neighbor->find_request(this);
  request->set_kokkos_host(std::is_same_v<DeviceType, LMPHostType> &&
                           !std::is_same_v<DeviceType, LMPDeviceType>);
  request->set_kokkos_device(std::is_same_v<DeviceType, LMPDeviceType>);
}

/* ----------------------------------------------------------------------
   the host's mixing and checks, then the type pair's coefficients to the
   device (pair_coeff, read_restart, fix adapt: all reach init_one())
------------------------------------------------------------------------- */

template <class DeviceType> double PairBumperKokkos<DeviceType>::init_one(int i, int j)
{
  const double cutone = PairBumper::init_one(i, j);
  const ParamKK p{k[i][j], L[i][j], gamma[i][j], Lsq[i][j]};
  k_param.view_host()(i, j) = p;
  k_param.view_host()(j, i) = p;
  k_param.modify_host();
  return cutone;
}

/* ---------------------------------------------------------------------- */

template <class DeviceType> void PairBumperKokkos<DeviceType>::compute(int eflag_in, int vflag_in)
{
  ev_init(eflag_in, vflag_in, 0);

  if (eflag_atom) {
    memoryKK->destroy_kokkos(k_eatom, eatom);
    memoryKK->create_kokkos(k_eatom, eatom, maxeatom, "pair:eatom");
    d_eatom = k_eatom.template view<DeviceType>();
  }
  if (vflag_atom) {
    memoryKK->destroy_kokkos(k_vatom, vatom);
    memoryKK->create_kokkos(k_vatom, vatom, maxvatom, "pair:vatom");
    d_vatom = k_vatom.template view<DeviceType>();
  }

  atomKK->sync(execution_space, datamask_read);
  k_param.template sync<DeviceType>();
  if (eflag_in || vflag_in) atomKK->modified(execution_space, datamask_modify);
  else atomKK->modified(execution_space, F_MASK);

  x = atomKK->k_x.template view<DeviceType>();
  v = atomKK->k_v.template view<DeviceType>();
  f = atomKK->k_f.template view<DeviceType>();
  type = atomKK->k_type.template view<DeviceType>();
  nlocal = atom->nlocal;
  for (int m = 0; m < 4; m++) special_lj[m] = force->special_lj[m];

  auto *k_list = static_cast<NeighListKokkos<DeviceType> *>(list);
  d_numneigh = k_list->d_numneigh;
  d_neighbors = k_list->d_neighbors;
  d_ilist = k_list->d_ilist;
  const int inum = list->inum;

  need_dup = lmp->kokkos->need_dup<DeviceType>();
  if (need_dup) {
    dup_f = Kokkos::Experimental::create_scatter_view<KKScatterSum, KKScatterDuplicated>(f);
    dup_eatom = Kokkos::Experimental::create_scatter_view<KKScatterSum, KKScatterDuplicated>(d_eatom);
    dup_vatom = Kokkos::Experimental::create_scatter_view<KKScatterSum, KKScatterDuplicated>(d_vatom);
  } else {
    ndup_f = Kokkos::Experimental::create_scatter_view<KKScatterSum, KKScatterNonDuplicated>(f);
    ndup_eatom =
        Kokkos::Experimental::create_scatter_view<KKScatterSum, KKScatterNonDuplicated>(d_eatom);
    ndup_vatom =
        Kokkos::Experimental::create_scatter_view<KKScatterSum, KKScatterNonDuplicated>(d_vatom);
  }

  copymode = 1;
  double power;
  if (neighflag == HALFTHREAD)
    power = force->newton_pair ? launch<HALFTHREAD, 1>(inum) : launch<HALFTHREAD, 0>(inum);
  else
    power = force->newton_pair ? launch<HALF, 1>(inum) : launch<HALF, 0>(inum);

  if (need_dup) {
    Kokkos::Experimental::contribute(f, dup_f);
    if (eflag_atom) Kokkos::Experimental::contribute(d_eatom, dup_eatom);
    if (vflag_atom) Kokkos::Experimental::contribute(d_vatom, dup_vatom);
  }

  if (vflag_fdotr) pair_virial_fdotr_compute(this);
  copymode = 0;

  if (eflag_atom) {
    k_eatom.template modify<DeviceType>();
    k_eatom.sync_host();
  }
  if (vflag_atom) {
    k_vatom.template modify<DeviceType>();
    k_vatom.sync_host();
  }

  // the ledger as the plain style books it (PairBumper::book())
  LoopSums sums;
  sums.power = power;
  book(sums);

  if (need_dup) {
    dup_f = {};
    dup_eatom = {};
    dup_vatom = {};
  }
}

/* ----------------------------------------------------------------------
   the loop, compiled for each case as the plain style's: the tallies when
   asked for, the damped law when some type pair has gamma > 0; returns the
   dashpots' power (this processor's part)
------------------------------------------------------------------------- */

template <class DeviceType>
template <int NEIGHFLAG, int NEWTON_PAIR>
double PairBumperKokkos<DeviceType>::launch(int inum)
{
  if (evflag)
    return damping ? launch_one<NEIGHFLAG, NEWTON_PAIR, 1, 1>(inum)
                   : launch_one<NEIGHFLAG, NEWTON_PAIR, 1, 0>(inum);
  return damping ? launch_one<NEIGHFLAG, NEWTON_PAIR, 0, 1>(inum)
                 : launch_one<NEIGHFLAG, NEWTON_PAIR, 0, 0>(inum);
}

template <class DeviceType>
template <int NEIGHFLAG, int NEWTON_PAIR, int EVFLAG, int DAMPING>
double PairBumperKokkos<DeviceType>::launch_one(int inum)
{
  typedef Kokkos::RangePolicy<DeviceType, TagPairBumperCompute<NEIGHFLAG, NEWTON_PAIR, EVFLAG, DAMPING>>
      Policy;
  if (!EVFLAG && !DAMPING) {
    Kokkos::parallel_for(Policy(0, inum), *this);
    return 0.0;
  }
  EV_FLOAT ev;
  Kokkos::parallel_reduce(Policy(0, inum), *this, ev);
  if (EVFLAG) {
    if (eflag_global) eng_vdwl += static_cast<double>(ev.evdwl);
    if (vflag_global)
      for (int n = 0; n < 6; n++) virial[n] += static_cast<double>(ev.v[n]);
  }
  return static_cast<double>(ev.ecoul);
}

/* ----------------------------------------------------------------------
   the pairs of atom i: the plain style's bump() (pair_bumper_impl.h), term
   for term
------------------------------------------------------------------------- */

template <class DeviceType>
template <int NEIGHFLAG, int NEWTON_PAIR, int EVFLAG, int DAMPING>
KOKKOS_INLINE_FUNCTION void PairBumperKokkos<DeviceType>::operator()(
    TagPairBumperCompute<NEIGHFLAG, NEWTON_PAIR, EVFLAG, DAMPING>, const int &ii, EV_FLOAT &ev) const
{
  // the forces: duplicated per thread on the OpenMP back-end, atomic on a GPU, plain on one thread
  auto v_f = ScatterViewHelper<NeedDup_v<NEIGHFLAG, DeviceType>, decltype(dup_f),
                               decltype(ndup_f)>::get(dup_f, ndup_f);
  auto a_f = v_f.template access<AtomicDup_v<NEIGHFLAG, DeviceType>>();

  const int i = d_ilist[ii];
  const int itype = type[i];
  const double xi = x(i, 0), yi = x(i, 1), zi = x(i, 2);
  const int jnum = d_numneigh[i];
  double fi[3] = {0.0, 0.0, 0.0};

  for (int jj = 0; jj < jnum; jj++) {
    int j = d_neighbors(i, jj);
    // a pair of weight 0 is skipped before its position is read: it would add a force of 0
    const double factor_lj = special_lj[sbmask(j)];
    if (factor_lj == 0.0) continue;
    j &= NEIGHMASK;

    const double delx = xi - x(j, 0);
    const double dely = yi - x(j, 1);
    const double delz = zi - x(j, 2);
    const double rsq = delx * delx + dely * dely + delz * delz;
    const ParamKK &c = d_param(itype, type[j]);
    if (rsq >= c.Lsq) continue;

    double fpair, ebump;
    if (DAMPING && c.gamma != 0.0) {
      const double dxdv = delx * (v(i, 0) - v(j, 0)) + dely * (v(i, 1) - v(j, 1)) +
          delz * (v(i, 2) - v(j, 2));
      double pdamp;
      ebump = factor_lj *
          CementKernel::bumper_pair(CementKernel::Bumper{c.k, c.L, c.gamma}, rsq, dxdv, fpair,
                                    &pdamp);
      // counted once over all processors, as the energy
      ev.ecoul += (NEWTON_PAIR || j < nlocal) ? factor_lj * pdamp : 0.5 * factor_lj * pdamp;
    } else {
      ebump = factor_lj * CementKernel::bumper_pair_elastic(c.k, c.L, rsq, fpair);
    }
    fpair *= factor_lj;

    fi[0] += delx * fpair;
    fi[1] += dely * fpair;
    fi[2] += delz * fpair;
    if (NEWTON_PAIR || j < nlocal) {
      a_f(j, 0) -= delx * fpair;
      a_f(j, 1) -= dely * fpair;
      a_f(j, 2) -= delz * fpair;
    }
    if (EVFLAG) ev_tally<NEIGHFLAG, NEWTON_PAIR>(ev, i, j, ebump, fpair, delx, dely, delz);
  }
  a_f(i, 0) += fi[0];
  a_f(i, 1) += fi[1];
  a_f(i, 2) += fi[2];
}

template <class DeviceType>
template <int NEIGHFLAG, int NEWTON_PAIR, int EVFLAG, int DAMPING>
KOKKOS_INLINE_FUNCTION void PairBumperKokkos<DeviceType>::operator()(
    TagPairBumperCompute<NEIGHFLAG, NEWTON_PAIR, EVFLAG, DAMPING> tag, const int &ii) const
{
  EV_FLOAT ev;
  this->operator()(tag, ii, ev);
}

/* ----------------------------------------------------------------------
   Pair::ev_tally(), term for term
------------------------------------------------------------------------- */

template <class DeviceType>
template <int NEIGHFLAG, int NEWTON_PAIR>
KOKKOS_INLINE_FUNCTION void PairBumperKokkos<DeviceType>::ev_tally(EV_FLOAT &ev, int i, int j,
                                                                  double epair, double fpair,
                                                                  double delx, double dely,
                                                                  double delz) const
{
  if (eflag_either) {
    if (eflag_global) {
      if (NEWTON_PAIR) ev.evdwl += epair;
      else {
        const double epairhalf = 0.5 * epair;
        if (i < nlocal) ev.evdwl += epairhalf;
        if (j < nlocal) ev.evdwl += epairhalf;
      }
    }
    if (eflag_atom) {
      auto v_eatom = ScatterViewHelper<NeedDup_v<NEIGHFLAG, DeviceType>, decltype(dup_eatom),
                                       decltype(ndup_eatom)>::get(dup_eatom, ndup_eatom);
      auto a_eatom = v_eatom.template access<AtomicDup_v<NEIGHFLAG, DeviceType>>();
      const double epairhalf = 0.5 * epair;
      if (NEWTON_PAIR || i < nlocal) a_eatom[i] += epairhalf;
      if (NEWTON_PAIR || j < nlocal) a_eatom[j] += epairhalf;
    }
  }

  if (vflag_either) {
    const double vt[6] = {delx * delx * fpair, dely * dely * fpair, delz * delz * fpair,
                          delx * dely * fpair, delx * delz * fpair, dely * delz * fpair};
    if (vflag_global) {
      if (NEWTON_PAIR) {
        for (int n = 0; n < 6; n++) ev.v[n] += vt[n];
      } else {
        if (i < nlocal)
          for (int n = 0; n < 6; n++) ev.v[n] += 0.5 * vt[n];
        if (j < nlocal)
          for (int n = 0; n < 6; n++) ev.v[n] += 0.5 * vt[n];
      }
    }
    if (vflag_atom) {
      auto v_vatom = ScatterViewHelper<NeedDup_v<NEIGHFLAG, DeviceType>, decltype(dup_vatom),
                                       decltype(ndup_vatom)>::get(dup_vatom, ndup_vatom);
      auto a_vatom = v_vatom.template access<AtomicDup_v<NEIGHFLAG, DeviceType>>();
      if (NEWTON_PAIR || i < nlocal)
        for (int n = 0; n < 6; n++) a_vatom(i, n) += 0.5 * vt[n];
      if (NEWTON_PAIR || j < nlocal)
        for (int n = 0; n < 6; n++) a_vatom(j, n) += 0.5 * vt[n];
    }
  }
}

/* ---------------------------------------------------------------------- */

namespace LAMMPS_NS {
template class PairBumperKokkos<LMPDeviceType>;
#ifdef LMP_KOKKOS_GPU
template class PairBumperKokkos<LMPHostType>;
#endif
}    // namespace LAMMPS_NS

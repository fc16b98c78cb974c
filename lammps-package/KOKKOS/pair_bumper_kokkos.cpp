/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   pair_style bumper/kk: pair_style bumper on a Kokkos device.
   See doc/pair_bumper.rst and doc/accelerated.md.
------------------------------------------------------------------------- */

#include "pair_bumper_kokkos.h"

#include "bumper.h"

#include "atom_kokkos.h"
#include "atom_masks.h"
#include "error.h"
#include "force.h"
#include "kokkos.h"
#include "memory_kokkos.h"
#include "modify.h"
#include "neigh_list_kokkos.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "pair_bumper_history_kokkos.h"
#include "update.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

template <class DeviceType>
PairBumperKokkos<DeviceType>::PairBumperKokkos(LAMMPS *lmp) :
    PairBumper(lmp), need_dup(0), fix_historyKK(nullptr), dynamics(0), advance(0), dt_kk(0.0)
{
  kokkosable = 1;
  atomKK = (AtomKokkos *) atom;
  execution_space = ExecutionSpaceFromDevice<DeviceType>::space;
  datamask_read = X_MASK | V_MASK | F_MASK | TYPE_MASK | TAG_MASK | ENERGY_MASK | VIRIAL_MASK;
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
   a half list (each pair once, its force added to both atoms); with
   friction the history fix of KOKKOS, made before the host's init_style()
   (which would make the plain one)
------------------------------------------------------------------------- */

template <class DeviceType> void PairBumperKokkos<DeviceType>::init_style()
{
  if (any_friction()) {
    if (force->newton_pair)
      error->all(FLERR, "Pair style bumper/kk with friction (mu_s > 0) needs newton_pair off: "
                 "LAMMPS's fix neigh/history/kk, which keeps the contacts' history, requires it");
    if (!fix_history) {
      if (modify->get_fix_by_id(HISTORY_ID))
        error->all(FLERR, "Pair style bumper/kk with friction: fix {} exists already; only one "
                   "pair_style bumper with friction per run", HISTORY_ID);
      // (a fix of the package's own, pair_bumper_history_kokkos.h, not a style of the input)
      const std::string style = (execution_space == Device) ? "BUMPER_HISTORY/KK/DEVICE"
                                                            : "BUMPER_HISTORY/KK/HOST";
      (*modify->fix_map)[style] = &FixBumperHistoryKokkos<DeviceType>::creator;
      fix_history = dynamic_cast<FixNeighHistory *>(modify->add_fix(
          fmt::format("{} all {} {}", HISTORY_ID, style, (int) NHISTORY), 0));
      fix_history->pair = this;
    }
    fix_historyKK = static_cast<FixNeighHistoryKokkos<DeviceType> *>(fix_history);
  }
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
  const ParamKK p{k[i][j],  L[i][j],       gamma[i][j], Lsq[i][j],
                  kt[i][j], gamma_t[i][j], mu_s[i][j],  mu_d[i][j]};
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
  tag = atomKK->k_tag.template view<DeviceType>();
  nlocal = atom->nlocal;
  // as the plain style: the histories advance and the ledger books only in the steps of a run
  dynamics = (update->whichflag == 1);
  advance = dynamics && !update->setupflag;
  dt_kk = update->dt * dt_level;
  if (friction) {
    fix_historyKK->k_firstflag.template sync<DeviceType>();
    fix_historyKK->k_firstvalue.template sync<DeviceType>();
    d_firsttouch = fix_historyKK->k_firstflag.template view<DeviceType>();
    d_firsthist = fix_historyKK->k_firstvalue.template view<DeviceType>();
  }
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
  LoopSums sums;
  if (neighflag == HALFTHREAD)
    sums = force->newton_pair ? launch<HALFTHREAD, 1>(inum) : launch<HALFTHREAD, 0>(inum);
  else
    sums = force->newton_pair ? launch<HALF, 1>(inum) : launch<HALF, 0>(inum);
  if (friction) {
    fix_historyKK->k_firstflag.template modify<DeviceType>();
    fix_historyKK->k_firstvalue.template modify<DeviceType>();
  }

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
  book(sums);

  if (need_dup) {
    dup_f = {};
    dup_eatom = {};
    dup_vatom = {};
  }
}

/* ----------------------------------------------------------------------
   the loop, compiled for each case as the plain style's: the tallies when
   asked for, the damped law when some type pair has gamma > 0, the friction
   when some has mu_s > 0 (its damping is per type pair); returns this
   processor's part of what the pairs dissipated
------------------------------------------------------------------------- */

template <class DeviceType>
template <int NEIGHFLAG, int NEWTON_PAIR>
PairBumper::LoopSums PairBumperKokkos<DeviceType>::launch(int inum)
{
  if (friction)
    return evflag ? launch_one<NEIGHFLAG, NEWTON_PAIR, 1, 1, 1>(inum)
                  : launch_one<NEIGHFLAG, NEWTON_PAIR, 0, 1, 1>(inum);
  if (evflag)
    return damping ? launch_one<NEIGHFLAG, NEWTON_PAIR, 1, 1, 0>(inum)
                   : launch_one<NEIGHFLAG, NEWTON_PAIR, 1, 0, 0>(inum);
  return damping ? launch_one<NEIGHFLAG, NEWTON_PAIR, 0, 1, 0>(inum)
                 : launch_one<NEIGHFLAG, NEWTON_PAIR, 0, 0, 0>(inum);
}

template <class DeviceType>
template <int NEIGHFLAG, int NEWTON_PAIR, int EVFLAG, int DAMPING, int FRICTION>
PairBumper::LoopSums PairBumperKokkos<DeviceType>::launch_one(int inum)
{
  typedef Kokkos::RangePolicy<DeviceType,
                              TagPairBumperCompute<NEIGHFLAG, NEWTON_PAIR, EVFLAG, DAMPING, FRICTION>>
      Policy;
  LoopSums sums;
  if (!EVFLAG && !DAMPING && !FRICTION) {
    Kokkos::parallel_for(Policy(0, inum), *this);
    return sums;
  }
  EvBumper ev;
  Kokkos::parallel_reduce(Policy(0, inum), *this, ev);
  if (EVFLAG) {
    if (eflag_global) eng_vdwl += static_cast<double>(ev.evdwl);
    if (vflag_global)
      for (int n = 0; n < 6; n++) virial[n] += static_cast<double>(ev.v[n]);
  }
  sums.power = static_cast<double>(ev.ecoul);
  sums.contact = static_cast<double>(ev.contact);
  sums.slipped = static_cast<double>(ev.slipped);
  return sums;
}

/* ----------------------------------------------------------------------
   the pairs of atom i: the plain style's bump() (pair_bumper_impl.h), term
   for term
------------------------------------------------------------------------- */

template <class DeviceType>
template <int NEIGHFLAG, int NEWTON_PAIR, int EVFLAG, int DAMPING, int FRICTION>
KOKKOS_INLINE_FUNCTION void PairBumperKokkos<DeviceType>::operator()(
    TagPairBumperCompute<NEIGHFLAG, NEWTON_PAIR, EVFLAG, DAMPING, FRICTION>, const int &ii,
    EvBumper &ev) const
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
    if (FRICTION && c.mu_s != 0.0) {
      contact_with_friction<NEIGHFLAG, NEWTON_PAIR, EVFLAG>(i, j, jj, c, delx, dely, delz, rsq,
                                                            fi, ev);
      continue;
    }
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
template <int NEIGHFLAG, int NEWTON_PAIR, int EVFLAG, int DAMPING, int FRICTION>
KOKKOS_INLINE_FUNCTION void PairBumperKokkos<DeviceType>::operator()(
    TagPairBumperCompute<NEIGHFLAG, NEWTON_PAIR, EVFLAG, DAMPING, FRICTION> t, const int &ii) const
{
  EvBumper ev;
  this->operator()(t, ii, ev);
}

/* ----------------------------------------------------------------------
   a listed pair of a type pair with friction: the plain style's step
   (kernels/bumper.h, bumper_friction_leave() and _step()), its history at
   (i, jj) of fix neigh/history/kk, the state and the stored energy times
   sigma (the header says why); with friction the special_bonds weights are
   0 or 1 (PairBumper::init_style()), and the masked pairs are not listed
------------------------------------------------------------------------- */

template <class DeviceType>
template <int NEIGHFLAG, int NEWTON_PAIR, int EVFLAG>
KOKKOS_INLINE_FUNCTION void PairBumperKokkos<DeviceType>::contact_with_friction(
    int i, int j, int jj, const ParamKK &c, double delx, double dely, double delz, double rsq,
    double fi[3], EvBumper &ev) const
{
  auto v_f = ScatterViewHelper<NeedDup_v<NEIGHFLAG, DeviceType>, decltype(dup_f),
                               decltype(ndup_f)>::get(dup_f, ndup_f);
  auto a_f = v_f.template access<AtomicDup_v<NEIGHFLAG, DeviceType>>();
  // the history through the view (its layout is the device's: LayoutLeft on a GPU)
  int &touch = d_firsttouch(i, jj);
  double h[NHISTORY];
  for (int m = 0; m < NHISTORY; m++) h[m] = touch ? d_firsthist(i, NHISTORY * jj + m) : 0.0;
  const double sigma = (tag[i] < tag[j]) ? 1.0 : -1.0;
  // counted once over all processors, as the energy
  const double share = (NEWTON_PAIR || j < nlocal) ? 1.0 : 0.5;
  const double dv[3] = {v(i, 0) - v(j, 0), v(i, 1) - v(j, 1), v(i, 2) - v(j, 2)};
  if (rsq >= c.Lsq) {
    if (CementKernel::bumper_friction_leave(dv, dt_kk, advance, sigma, share, h, touch, ev.contact))
      for (int m = 0; m < NHISTORY; m++) d_firsthist(i, NHISTORY * jj + m) = 0.0;
    return;
  }

  const CementKernel::GroundContact law = CementKernel::bumper_friction_law(
      CementKernel::Bumper{c.k, c.L, c.gamma},
      CementKernel::BumperFriction{c.kt, c.gamma_t, c.mu_s, c.mu_d});
  const double dx[3] = {delx, dely, delz};
  CementKernel::GroundForce gf;
  CementKernel::bumper_friction_step(law, c.L, dx, rsq, dv, dt_kk, dynamics, advance, sigma, share,
                                     h, touch, gf, ev.contact, ev.slipped);
  for (int m = 0; m < NHISTORY; m++) d_firsthist(i, NHISTORY * jj + m) = h[m];

  const double *fc = gf.f;
  fi[0] += fc[0];
  fi[1] += fc[1];
  fi[2] += fc[2];
  if (NEWTON_PAIR || j < nlocal) {
    a_f(j, 0) -= fc[0];
    a_f(j, 1) -= fc[1];
    a_f(j, 2) -= fc[2];
  }
  if (EVFLAG) ev_tally_xyz<NEIGHFLAG, NEWTON_PAIR>(ev, i, j, gf.energy, fc, delx, dely, delz);
}

/* ----------------------------------------------------------------------
   single() reads a pair's friction history through the host's neighbour
   list, which KOKKOS does not build
------------------------------------------------------------------------- */

template <class DeviceType>
double PairBumperKokkos<DeviceType>::single(int i, int j, int itype, int jtype, double rsq,
                                            double factor_coul, double factor_lj, double &fforce)
{
  if (friction && mu_s[itype][jtype] > 0.0)
    error->one(FLERR, "Pair style bumper/kk: single() (compute pair/local, ...) of a type pair "
               "with friction is not available on KOKKOS: use pair_style bumper for it");
  return PairBumper::single(i, j, itype, jtype, rsq, factor_coul, factor_lj, fforce);
}

/* ----------------------------------------------------------------------
   Pair::ev_tally() and Pair::ev_tally_xyz(), term for term: the pair's
   virial from its central force fpair del, or from its force fi on i
------------------------------------------------------------------------- */

template <class DeviceType>
template <int NEIGHFLAG, int NEWTON_PAIR>
KOKKOS_INLINE_FUNCTION void PairBumperKokkos<DeviceType>::ev_tally(EV_FLOAT &ev, int i, int j,
                                                                  double epair, double fpair,
                                                                  double delx, double dely,
                                                                  double delz) const
{
  const double vt[6] = {delx * delx * fpair, dely * dely * fpair, delz * delz * fpair,
                        delx * dely * fpair, delx * delz * fpair, dely * delz * fpair};
  tally<NEIGHFLAG, NEWTON_PAIR>(ev, i, j, epair, vt);
}

template <class DeviceType>
template <int NEIGHFLAG, int NEWTON_PAIR>
KOKKOS_INLINE_FUNCTION void PairBumperKokkos<DeviceType>::ev_tally_xyz(EV_FLOAT &ev, int i, int j,
                                                                      double epair,
                                                                      const double fi[3],
                                                                      double delx, double dely,
                                                                      double delz) const
{
  const double vt[6] = {delx * fi[0], dely * fi[1], delz * fi[2],
                        delx * fi[1], delx * fi[2], dely * fi[2]};
  tally<NEIGHFLAG, NEWTON_PAIR>(ev, i, j, epair, vt);
}

template <class DeviceType>
template <int NEIGHFLAG, int NEWTON_PAIR>
KOKKOS_INLINE_FUNCTION void PairBumperKokkos<DeviceType>::tally(EV_FLOAT &ev, int i, int j,
                                                               double epair,
                                                               const double vt[6]) const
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

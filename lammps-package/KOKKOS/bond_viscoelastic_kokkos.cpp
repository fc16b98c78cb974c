/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   bond_style viscoelastic/kk: bond_style viscoelastic on a Kokkos device.
   See doc/bond_viscoelastic.rst and doc/accelerated.md.
------------------------------------------------------------------------- */

#include "bond_viscoelastic_kokkos.h"

#include "atom_kokkos.h"
#include "atom_masks.h"
#include "force.h"
#include "kokkos.h"
#include "memory_kokkos.h"
#include "neighbor_kokkos.h"
#include "suffix.h"
#include "update.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

template <class DeviceType>
BondViscoelasticKokkos<DeviceType>::BondViscoelasticKokkos(LAMMPS *lmp) :
    BondViscoelastic(lmp), neighflag(HALF), need_dup(0)
{
  kokkosable = 1;
  suffix_flag |= Suffix::KOKKOS;
  atomKK = (AtomKokkos *) atom;
  neighborKK = (NeighborKokkos *) neighbor;
  execution_space = ExecutionSpaceFromDevice<DeviceType>::space;
  datamask_read = X_MASK | V_MASK | F_MASK | ENERGY_MASK | VIRIAL_MASK;
  datamask_modify = F_MASK | ENERGY_MASK | VIRIAL_MASK;
}

/* ---------------------------------------------------------------------- */

template <class DeviceType> BondViscoelasticKokkos<DeviceType>::~BondViscoelasticKokkos()
{
  if (!copymode) atom_tally.destroy(memoryKK, eatom, vatom);
}

/* ----------------------------------------------------------------------
   the host's checks, then the coefficients to the device (after bond_coeff,
   read_restart and every change of fix adapt: all reach init_style())
------------------------------------------------------------------------- */

template <class DeviceType> void BondViscoelasticKokkos<DeviceType>::init_style()
{
  BondViscoelastic::init_style();

  const int n = atom->nbondtypes;
  if ((int) k_k.extent(0) != n + 1) {
    k_k = DAT::tdual_kkfloat_1d("BondViscoelastic::k", n + 1);
    k_r0 = DAT::tdual_kkfloat_1d("BondViscoelastic::r0", n + 1);
    k_gamma = DAT::tdual_kkfloat_1d("BondViscoelastic::gamma", n + 1);
    d_k = k_k.template view<DeviceType>();
    d_r0 = k_r0.template view<DeviceType>();
    d_gamma = k_gamma.template view<DeviceType>();
  }
  for (int i = 1; i <= n; i++) {
    k_k.view_host()[i] = k[i];
    k_r0.view_host()[i] = r0[i];
    k_gamma.view_host()[i] = gamma[i];
  }
  k_k.modify_host();
  k_r0.modify_host();
  k_gamma.modify_host();
  k_k.template sync<DeviceType>();
  k_r0.template sync<DeviceType>();
  k_gamma.template sync<DeviceType>();
}

/* ---------------------------------------------------------------------- */

template <class DeviceType> void BondViscoelasticKokkos<DeviceType>::compute(int eflag_in, int vflag_in)
{
  ev_init(eflag_in, vflag_in, 0);

  atom_tally.prepare(memoryKK, eflag_atom, vflag_atom, maxeatom, maxvatom, eatom, vatom, d_eatom,
                     d_vatom);
  tally_flags = {eflag_either, eflag_global, eflag_atom, vflag_either, vflag_global, vflag_atom};

  // as the plain style: undamped links read no velocity
  bool damped = false;
  for (int t = 1; t <= atom->nbondtypes; ++t) damped = damped || (setflag[t] && gamma[t] != 0.0);

  x = atomKK->k_x.template view<DeviceType>();
  v = atomKK->k_v.template view<DeviceType>();
  f = atomKK->k_f.template view<DeviceType>();
  neighborKK->k_bondlist.template sync<DeviceType>();
  bondlist = neighborKK->k_bondlist.template view<DeviceType>();
  const int nbondlist = neighborKK->nbondlist;
  nlocal = atom->nlocal;

  // a bond list is not a neighbour list, but its forces need the same care: HALF (one thread)
  // adds them directly, HALFTHREAD into a copy per thread (OpenMP) or atomically (a GPU)
  neighflag = (lmp->kokkos->neighflag == HALF) ? HALF : HALFTHREAD;
  need_dup = (neighflag == HALFTHREAD) &&
      std::is_same_v<NeedDup_v<HALFTHREAD, DeviceType>, KKScatterDuplicated>;
  if (need_dup) dup_f = Kokkos::Experimental::create_scatter_view<KKScatterSum, KKScatterDuplicated>(f);
  else ndup_f = Kokkos::Experimental::create_scatter_view<KKScatterSum, KKScatterNonDuplicated>(f);

  copymode = 1;
  const double power = (neighflag == HALF) ? launch_newton<HALF>(nbondlist, damped)
                                           : launch_newton<HALFTHREAD>(nbondlist, damped);
  if (need_dup) Kokkos::Experimental::contribute(f, dup_f);
  copymode = 0;
  if (need_dup) dup_f = {};

  atom_tally.to_host(eflag_atom, vflag_atom);

  if (update->whichflag == 1) ledger.add(power, update->setupflag ? 0.0 : update->dt * dt_level);
}

/* ----------------------------------------------------------------------
   the loop over the bond list: a reduction when there is anything to sum
   (tallies, or the dashpots' power), else a plain for; returns the power
------------------------------------------------------------------------- */

template <class DeviceType>
template <int NEIGHFLAG>
double BondViscoelasticKokkos<DeviceType>::launch_newton(int nbondlist, bool damped)
{
  if (evflag) {
    if (force->newton_bond)
      return damped ? launch<NEIGHFLAG, 1, 1, 1>(nbondlist) : launch<NEIGHFLAG, 1, 1, 0>(nbondlist);
    return damped ? launch<NEIGHFLAG, 0, 1, 1>(nbondlist) : launch<NEIGHFLAG, 0, 1, 0>(nbondlist);
  }
  if (force->newton_bond)
    return damped ? launch<NEIGHFLAG, 1, 0, 1>(nbondlist) : launch<NEIGHFLAG, 1, 0, 0>(nbondlist);
  return damped ? launch<NEIGHFLAG, 0, 0, 1>(nbondlist) : launch<NEIGHFLAG, 0, 0, 0>(nbondlist);
}

template <class DeviceType>
template <int NEIGHFLAG, int NEWTON_BOND, int EVFLAG, int DAMPED>
double BondViscoelasticKokkos<DeviceType>::launch(int nbondlist)
{
  typedef Kokkos::RangePolicy<DeviceType,
                              TagBondViscoelasticCompute<NEIGHFLAG, NEWTON_BOND, EVFLAG, DAMPED>>
      Policy;
  if (!EVFLAG && !DAMPED) {
    Kokkos::parallel_for(Policy(0, nbondlist), *this);
    return 0.0;
  }
  EV_FLOAT ev;
  Kokkos::parallel_reduce(Policy(0, nbondlist), *this, ev);
  if (EVFLAG) {
    if (eflag_global) energy += static_cast<double>(ev.evdwl);
    if (vflag_global)
      for (int n = 0; n < 6; n++) virial[n] += static_cast<double>(ev.v[n]);
  }
  return static_cast<double>(ev.ecoul);
}

/* ---------------------------------------------------------------------- */

template <class DeviceType>
template <int NEIGHFLAG, int NEWTON_BOND, int EVFLAG, int DAMPED>
KOKKOS_INLINE_FUNCTION void BondViscoelasticKokkos<DeviceType>::operator()(
    TagBondViscoelasticCompute<NEIGHFLAG, NEWTON_BOND, EVFLAG, DAMPED>, const int &n,
    EV_FLOAT &ev) const
{
  auto v_f = ScatterViewHelper<NeedDup_v<NEIGHFLAG, DeviceType>, decltype(dup_f),
                               decltype(ndup_f)>::get(dup_f, ndup_f);
  auto a_f = v_f.template access<AtomicDup_v<NEIGHFLAG, DeviceType>>();
  const int i1 = bondlist(n, 0), i2 = bondlist(n, 1), type = bondlist(n, 2);
  const CementKernel::ViscoelasticLink law{d_k[type], d_r0[type], d_gamma[type]};
  double dx[3], fi[3], ebond = 0.0;
  for (int d = 0; d < 3; d++) dx[d] = x(i1, d) - x(i2, d);

  // the plain style's link(): the same kernel calls, hence the same force bit for bit
  if (DAMPED && law.gamma != 0.0) {
    double dv[3], pdamp;
    for (int d = 0; d < 3; d++) dv[d] = v(i1, d) - v(i2, d);
    ebond = CementKernel::link_compute(law, dx, dv, fi, &pdamp);
    // counted once over all processors, as the energy
    if (NEWTON_BOND) ev.ecoul += pdamp;
    else ev.ecoul += 0.5 * pdamp * ((i1 < nlocal) + (i2 < nlocal));
  } else {
    CementKernel::link_spring(law, dx, fi, EVFLAG ? &ebond : nullptr);
  }

  bond_add_forces_kokkos<NEWTON_BOND>(a_f, nlocal, i1, i2, fi[0], fi[1], fi[2]);

  // Bond::ev_tally_xyz(): the isotropic damping of a zero-length link is not central
  if (EVFLAG) {
    const double vt[6] = {dx[0] * fi[0], dx[1] * fi[1], dx[2] * fi[2],
                          dx[0] * fi[1], dx[0] * fi[2], dx[1] * fi[2]};
    bond_ev_tally_kokkos<NEWTON_BOND>(ev, tally_flags, nlocal, i1, i2, ebond, vt, d_eatom, d_vatom);
  }
}

/* ---------------------------------------------------------------------- */

template <class DeviceType>
template <int NEIGHFLAG, int NEWTON_BOND, int EVFLAG, int DAMPED>
KOKKOS_INLINE_FUNCTION void BondViscoelasticKokkos<DeviceType>::operator()(
    TagBondViscoelasticCompute<NEIGHFLAG, NEWTON_BOND, EVFLAG, DAMPED> tag, const int &n) const
{
  EV_FLOAT ev;
  this->operator()(tag, n, ev);
}

/* ---------------------------------------------------------------------- */

namespace LAMMPS_NS {
template class BondViscoelasticKokkos<LMPDeviceType>;
#ifdef LMP_KOKKOS_GPU
template class BondViscoelasticKokkos<LMPHostType>;
#endif
}    // namespace LAMMPS_NS

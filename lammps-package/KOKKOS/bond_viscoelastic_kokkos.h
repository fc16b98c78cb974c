/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#ifdef BOND_CLASS
// clang-format off
BondStyle(viscoelastic/kk,BondViscoelasticKokkos<LMPDeviceType>);
BondStyle(viscoelastic/kk/device,BondViscoelasticKokkos<LMPDeviceType>);
BondStyle(viscoelastic/kk/host,BondViscoelasticKokkos<LMPHostType>);
// clang-format on
#else

#ifndef LMP_BOND_VISCOELASTIC_KOKKOS_H
#define LMP_BOND_VISCOELASTIC_KOKKOS_H

#include "bond_tally_kokkos.h"
#include "bond_viscoelastic.h"
#include "kokkos_type.h"

#include <type_traits>

namespace LAMMPS_NS {

template <int NEIGHFLAG, int NEWTON_BOND, int EVFLAG, int DAMPED> struct TagBondViscoelasticCompute {};

// bond_style viscoelastic on a Kokkos device, as LAMMPS's bond_style harmonic/kk: one bond per
// work item, the energy, virial and the dashpots' power reduced; the forces added as LAMMPS's
// KOKKOS pair styles add them (a scatter view): into one copy of the force array per thread on
// the OpenMP back-end with more than one thread (summed after the loop), atomically on a GPU,
// directly on one thread (harmonic/kk adds them atomically everywhere, which costs it a factor 4
// to 7 against harmonic/omp on a CPU: doc/accelerated.md).
// The law is the plain style's (kernels/viscoelastic_link.h), so that a bond gives the same force
// bit for bit; the coefficients are checked on the host (BondViscoelastic) and copied to the
// device at every init (fix adapt changes them through reinit()).
template <class DeviceType> class BondViscoelasticKokkos : public BondViscoelastic {
 public:
  typedef DeviceType device_type;
  typedef ArrayTypes<DeviceType> AT;
  // the reduction: EV_FLOAT's evdwl and v[] are the energy and virial; its ecoul, which a bond
  // never tallies, carries the dashpots' power
  typedef EV_FLOAT value_type;

  BondViscoelasticKokkos(class LAMMPS *);
  ~BondViscoelasticKokkos() override;
  void compute(int, int) override;
  void init_style() override;

  template <int NEIGHFLAG, int NEWTON_BOND, int EVFLAG, int DAMPED>
  KOKKOS_INLINE_FUNCTION void
  operator()(TagBondViscoelasticCompute<NEIGHFLAG, NEWTON_BOND, EVFLAG, DAMPED>, const int &,
             EV_FLOAT &) const;
  template <int NEIGHFLAG, int NEWTON_BOND, int EVFLAG, int DAMPED>
  KOKKOS_INLINE_FUNCTION void
  operator()(TagBondViscoelasticCompute<NEIGHFLAG, NEWTON_BOND, EVFLAG, DAMPED>, const int &) const;

 protected:
  // the kernels compute in double: the /kk form needs LAMMPS's default KOKKOS precision
  static_assert(std::is_same<KK_FLOAT, double>::value && std::is_same<KK_ACC_FLOAT, double>::value,
                "bond_style viscoelastic/kk needs KOKKOS in double precision (KOKKOS_PREC=double)");

  class NeighborKokkos *neighborKK;

  typename AT::t_kkfloat_1d_3_lr_randomread x;
  typename AT::t_kkfloat_1d_3_randomread v;
  typename AT::t_kkacc_1d_3 f;
  typename AT::t_int_2d_lr bondlist;

  typedef typename KKDevice<DeviceType>::value KKDeviceType;
  // the forces' scatter view: duplicated (OpenMP, several threads) or not (one thread: plain
  // additions; a GPU: atomic ones)
  int neighflag, need_dup;
  KKScatterView<KK_ACC_FLOAT *[3], typename DAT::t_kkacc_1d_3::array_layout, KKDeviceType,
                KKScatterSum, KKScatterDuplicated>
      dup_f;
  KKScatterView<KK_ACC_FLOAT *[3], typename DAT::t_kkacc_1d_3::array_layout, KKDeviceType,
                KKScatterSum, KKScatterNonDuplicated>
      ndup_f;
  BondAtomTallyKokkos<DeviceType> atom_tally;
  typename BondAtomTallyKokkos<DeviceType>::EAtom d_eatom;
  typename BondAtomTallyKokkos<DeviceType>::VAtom d_vatom;
  BondTallyFlags tally_flags;

  int nlocal;

  DAT::tdual_kkfloat_1d k_k, k_r0, k_gamma;
  typename AT::t_kkfloat_1d d_k, d_r0, d_gamma;

  template <int NEIGHFLAG, int NEWTON_BOND, int EVFLAG, int DAMPED> double launch(int nbondlist);
  template <int NEIGHFLAG> double launch_newton(int nbondlist, bool damped);
};

}    // namespace LAMMPS_NS

#endif
#endif

/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(bumper/kk,PairBumperKokkos<LMPDeviceType>);
PairStyle(bumper/kk/device,PairBumperKokkos<LMPDeviceType>);
PairStyle(bumper/kk/host,PairBumperKokkos<LMPHostType>);
// clang-format on
#else

#ifndef LMP_PAIR_BUMPER_KOKKOS_H
#define LMP_PAIR_BUMPER_KOKKOS_H

#include "kokkos_type.h"
#include "pair_bumper.h"
#include "fix_neigh_history_kokkos.h"
#include "pair_kokkos.h"

#include <type_traits>

namespace LAMMPS_NS {

template <int NEIGHFLAG, int NEWTON_PAIR, int EVFLAG, int DAMPING, int FRICTION>
struct TagPairBumperCompute {};

// pair_style bumper on a Kokkos device, as LAMMPS's KOKKOS pair styles with a loop of their own
// (pair_gran_hooke_history_kokkos, pair_eam_kokkos): one atom i of a half neighbour list per
// work item, its pairs' forces added to a scatter view (duplicated per thread on the OpenMP
// back-end, atomic on a GPU, plain on one thread), the energy, virial and dashpots' power
// reduced. The law is the plain style's (kernels/bumper.h), so that a pair gives the same force
// bit for bit; the coefficients are checked on the host (PairBumper) and copied to the device by
// init_one() (fix adapt changes them through reinit()). The friction's per-pair history is kept
// by LAMMPS's FixNeighHistoryKokkos (as pair gran/hooke/history/kk keeps its shear), which needs
// newton_pair off and hands a pair's history to its partner with every value negated: the
// vectors (spring, forces) change sign as they should, and the two scalars that must not (the
// stick/slide state and the stored energy) are kept multiplied by sigma = +1 if the list's atom
// has the smaller tag, -1 if not, which the negation turns into the partner's sigma.
template <class DeviceType> class PairBumperKokkos : public PairBumper {
 public:
  typedef DeviceType device_type;
  typedef ArrayTypes<DeviceType> AT;
  // the reduction: EV_FLOAT's evdwl and v[] are the energy and virial; its ecoul, which a bumper
  // never tallies, carries the dashpots' power; with friction, what the contacts dissipated over
  // the step and its slip part (PairBumper::LoopSums)
  struct EvBumper : EV_FLOAT {
    KK_ACC_FLOAT contact, slipped;
    KOKKOS_INLINE_FUNCTION EvBumper() : contact(0.0), slipped(0.0) {}
    KOKKOS_INLINE_FUNCTION void operator+=(const EvBumper &o)
    {
      EV_FLOAT::operator+=(o);
      contact += o.contact;
      slipped += o.slipped;
    }
  };
  typedef EvBumper value_type;

  PairBumperKokkos(class LAMMPS *);
  ~PairBumperKokkos() override;
  void compute(int, int) override;
  void init_style() override;
  double init_one(int, int) override;
  double single(int, int, int, int, double, double, double, double &) override;

  template <int NEIGHFLAG, int NEWTON_PAIR, int EVFLAG, int DAMPING, int FRICTION>
  KOKKOS_INLINE_FUNCTION void
  operator()(TagPairBumperCompute<NEIGHFLAG, NEWTON_PAIR, EVFLAG, DAMPING, FRICTION>, const int &,
             EvBumper &) const;
  template <int NEIGHFLAG, int NEWTON_PAIR, int EVFLAG, int DAMPING, int FRICTION>
  KOKKOS_INLINE_FUNCTION void
  operator()(TagPairBumperCompute<NEIGHFLAG, NEWTON_PAIR, EVFLAG, DAMPING, FRICTION>,
             const int &) const;

  // Pair::ev_tally() on the device (a central force: F_i = fpair del)
  template <int NEIGHFLAG, int NEWTON_PAIR>
  KOKKOS_INLINE_FUNCTION void ev_tally(EV_FLOAT &ev, int i, int j, double epair, double fpair,
                                       double delx, double dely, double delz) const;

  // Pair::ev_tally_xyz() on the device (a pair with friction: F_i = fi)
  template <int NEIGHFLAG, int NEWTON_PAIR>
  KOKKOS_INLINE_FUNCTION void ev_tally_xyz(EV_FLOAT &ev, int i, int j, double epair,
                                           const double fi[3], double delx, double dely,
                                           double delz) const;
  // what both add: the energy and the pair's virial vt
  template <int NEIGHFLAG, int NEWTON_PAIR>
  KOKKOS_INLINE_FUNCTION void tally(EV_FLOAT &ev, int i, int j, double epair,
                                    const double vt[6]) const;

  // the coefficients of a type pair on the device
  struct ParamKK {
    double k, L, gamma, Lsq, kt, gamma_t, mu_s, mu_d;
  };

 protected:
  // the kernels compute in double: the /kk form needs LAMMPS's default KOKKOS precision
  static_assert(std::is_same<KK_FLOAT, double>::value && std::is_same<KK_ACC_FLOAT, double>::value,
                "pair_style bumper/kk needs KOKKOS in double precision (KOKKOS_PREC=double)");

  void allocate() override;

  typename AT::t_kkfloat_1d_3_lr_randomread x;
  typename AT::t_kkfloat_1d_3_randomread v;
  typename AT::t_kkacc_1d_3 f;
  typename AT::t_int_1d_randomread type;
  typename AT::t_tagint_1d tag;

  DAT::ttransform_kkacc_1d k_eatom;
  DAT::ttransform_kkacc_1d_6 k_vatom;
  typename AT::t_kkacc_1d d_eatom;
  typename AT::t_kkacc_1d_6 d_vatom;

  typedef typename KKDevice<DeviceType>::value KKDeviceType;
  template <typename DataType, typename Layout>
  using DupScatterView = KKScatterView<DataType, Layout, KKDeviceType, KKScatterSum, KKScatterDuplicated>;
  template <typename DataType, typename Layout>
  using NonDupScatterView =
      KKScatterView<DataType, Layout, KKDeviceType, KKScatterSum, KKScatterNonDuplicated>;
  int need_dup;
  DupScatterView<KK_ACC_FLOAT *[3], typename DAT::t_kkacc_1d_3::array_layout> dup_f;
  DupScatterView<KK_ACC_FLOAT *, typename DAT::t_kkacc_1d::array_layout> dup_eatom;
  DupScatterView<KK_ACC_FLOAT *[6], typename DAT::t_kkacc_1d_6::array_layout> dup_vatom;
  NonDupScatterView<KK_ACC_FLOAT *[3], typename DAT::t_kkacc_1d_3::array_layout> ndup_f;
  NonDupScatterView<KK_ACC_FLOAT *, typename DAT::t_kkacc_1d::array_layout> ndup_eatom;
  NonDupScatterView<KK_ACC_FLOAT *[6], typename DAT::t_kkacc_1d_6::array_layout> ndup_vatom;

  typename AT::t_neighbors_2d d_neighbors;
  typename AT::t_int_1d_randomread d_ilist;
  typename AT::t_int_1d_randomread d_numneigh;

  Kokkos::DualView<ParamKK **, Kokkos::LayoutRight, DeviceType> k_param;
  typename Kokkos::DualView<ParamKK **, Kokkos::LayoutRight, DeviceType>::t_dev_const_um d_param;

  // the friction history (FixNeighHistoryKokkos): touching flags and values per listed pair
  class FixNeighHistoryKokkos<DeviceType> *fix_historyKK;
  typename AT::t_int_2d d_firsttouch;
  typename AT::t_kkfloat_2d d_firsthist;
  int dynamics, advance;    // a step of the dynamics; one that advances the histories
  double dt_kk;

  double special_lj[4];
  int neighflag, nlocal;

  template <int NEIGHFLAG, int NEWTON_PAIR> LoopSums launch(int inum);
  template <int NEIGHFLAG, int NEWTON_PAIR, int EVFLAG, int DAMPING, int FRICTION>
  LoopSums launch_one(int inum);
  // one listed pair of a type pair with friction (PairBumper::contact_with_friction())
  template <int NEIGHFLAG, int NEWTON_PAIR, int EVFLAG>
  KOKKOS_INLINE_FUNCTION void contact_with_friction(int i, int j, int jj, const ParamKK &c,
                                                    double delx, double dely, double delz,
                                                    double rsq, double fi[3],
                                                    EvBumper &ev) const;

  KOKKOS_INLINE_FUNCTION int sbmask(const int &j) const { return j >> SBBITS & 3; }

  friend void pair_virial_fdotr_compute<PairBumperKokkos>(PairBumperKokkos *);
};

}    // namespace LAMMPS_NS

#endif
#endif

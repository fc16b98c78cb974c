/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#ifdef BOND_CLASS
// clang-format off
BondStyle(cement/kk,BondCementKokkos<LMPDeviceType>);
BondStyle(cement/kk/device,BondCementKokkos<LMPDeviceType>);
BondStyle(cement/kk/host,BondCementKokkos<LMPHostType>);
// clang-format on
#else

#ifndef LMP_BOND_CEMENT_KOKKOS_H
#define LMP_BOND_CEMENT_KOKKOS_H

#include "bond_cement.h"
#include "bond_tally_kokkos.h"
#include "kokkos_type.h"

#include <type_traits>

namespace LAMMPS_NS {

// bond_style cement on a Kokkos device. The force loop and the laws' decisions run there, one
// bond per work item (BondCementKokkosLoop): the per-bond state (zone) and the fast-path entries
// (with each bond's rest length) are device views, and each bond's change that must outlive the
// loop (a first evaluation, a stored change of state, a break) is written at its own index in a
// device view, then gathered on the device in bond-list order (a scan). Only those changes go
// to the host, where BondCement::apply() makes them in list order, as the plain style does: the
// history's per-atom arrays (fix CEMENT_HISTORY), the topology (atom->bond_type), the special
// lists (BPM's fix update/special/bonds), the set report and the break records are LAMMPS host
// structures, which have no KOKKOS form.
template <class DeviceType> class BondCementKokkos : public BondCement {
 public:
  typedef DeviceType device_type;
  typedef ArrayTypes<DeviceType> AT;

  BondCementKokkos(class LAMMPS *);
  ~BondCementKokkos() override;
  void compute(int, int) override;
  void init_style() override;

  // the kernels compute in double: the /kk form needs LAMMPS's default KOKKOS precision
  static_assert(std::is_same<KK_FLOAT, double>::value && std::is_same<KK_ACC_FLOAT, double>::value,
                "bond_style cement/kk needs KOKKOS in double precision (KOKKOS_PREC=double)");

  // on a device that shares the host's memory (OpenMP, Serial) the device views alias the host's
  // arrays; on another (a GPU) they are copies, made before the loop and read back after it
  static constexpr bool HOST_ACCESSIBLE =
      Kokkos::SpaceAccessibility<typename DeviceType::memory_space, Kokkos::HostSpace>::accessible;

  template <class T>
  using DeviceView = Kokkos::View<T, Kokkos::LayoutRight, typename KKDevice<DeviceType>::value>;
  template <class T>
  using HostView = Kokkos::View<T, Kokkos::LayoutRight, Kokkos::HostSpace,
                                Kokkos::MemoryTraits<Kokkos::Unmanaged>>;

  using Change = BondCement::Change;        // (for the loop's functors)
  using FastBond = BondCement::FastBond;

  // a change the loop found, at its bond's index (BondCement::Change without the index)
  struct DeviceChange {
    unsigned char previous, state;
    double r0, r;
  };

  // what the loop reads and writes (the functor, copied to the device)
  struct Views {
    typename AT::t_kkfloat_1d_3_lr_randomread x;
    typename AT::t_kkfloat_1d_3_randomread v;
    // the forces, through a scatter view as LAMMPS's KOKKOS pair styles add them: one copy per
    // thread on the OpenMP back-end with several threads (dup_f, summed after the loop), atomic
    // additions on a GPU and plain ones on one thread (ndup_f)
    typename AT::t_kkacc_1d_3 f;
    KKScatterView<KK_ACC_FLOAT *[3], typename DAT::t_kkacc_1d_3::array_layout,
                  typename KKDevice<DeviceType>::value, KKScatterSum, KKScatterDuplicated>
        dup_f;
    KKScatterView<KK_ACC_FLOAT *[3], typename DAT::t_kkacc_1d_3::array_layout,
                  typename KKDevice<DeviceType>::value, KKScatterSum, KKScatterNonDuplicated>
        ndup_f;
    typename AT::t_int_2d_lr bondlist;
    DeviceView<unsigned char *> state;
    DeviceView<FastBond *> fast;
    DeviceView<DeviceChange *> change;
    DeviceView<unsigned char *> flag;    // 1 where change() holds this step's change
    DeviceView<int> nfound;              // how many
    DeviceView<const CementLaw *> law;
    DeviceView<const int *> fast_form, nodes_kend;
    DeviceView<const double *> nodes_dfast, gamma;
    typename BondAtomTallyKokkos<DeviceType>::EAtom eatom;
    typename BondAtomTallyKokkos<DeviceType>::VAtom vatom;
    int nlocal, stateless;
    BondTallyFlags tally;
  };

 protected:
  class NeighborKokkos *neighborKK;
  Views views;

  BondAtomTallyKokkos<DeviceType> atom_tally;

  // the device copies (HOST_ACCESSIBLE false) of the per-bond and per-type arrays
  DeviceView<unsigned char *> d_state;
  DeviceView<FastBond *> d_fast;
  DeviceView<DeviceChange *> d_change;
  DeviceView<unsigned char *> d_flag;    // all 0 between steps
  DeviceView<int> d_nfound;
  DeviceView<Change *> d_found;    // the changes gathered in list order
  DeviceView<CementLaw *> d_law;
  DeviceView<int *> d_fast_form, d_nodes_kend;
  DeviceView<double *> d_nodes_dfast, d_gamma;

  // neighbor->bondlist: the host's row pointers into neighborKK->k_bondlist, which LAMMPS's
  // KOKKOS topology build can leave unset; this style's host part reads them
  void host_bondlist();
  void order_sublist();
  static void host_bondlist_of(void *style) { static_cast<BondCementKokkos *>(style)->host_bondlist(); }
  void views_to_device(int nbondlist);
  void views_to_host(int nbondlist);
  int gather_changes(int nbondlist);
  template <int NEIGHFLAG, int NEWTON_BOND, int EVFLAG, int DAMPED> double launch(int nbondlist);
  template <int NEIGHFLAG> double launch_newton(int nbondlist);
};

}    // namespace LAMMPS_NS

#endif
#endif

/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(ground/kk,FixGroundKokkos<LMPDeviceType>);
FixStyle(ground/kk/device,FixGroundKokkos<LMPDeviceType>);
FixStyle(ground/kk/host,FixGroundKokkos<LMPHostType>);
// clang-format on
#else

#ifndef LMP_FIX_GROUND_KOKKOS_H
#define LMP_FIX_GROUND_KOKKOS_H

#include "fix_ground.h"
#include "kokkos_few.h"
#include "kokkos_type.h"

#include <type_traits>

namespace LAMMPS_NS {

struct TagFixGroundKokkos {};

// fix ground on a Kokkos device, as LAMMPS's KOKKOS fixes with per-atom arrays (fix
// spring/self/kk): one atom per work item, its contact and foundation force and history written
// by that item alone, the step's sums and the ledgers reduced. The laws are the plain fix's
// (kernels/ground_contact.h, kernels/cement_law.h, kernels/contact_ledger.h), so that an atom
// gets the same force bit for bit. The per-atom history's index and rows are DualViews whose
// host sides are the plain fix's `row` and `pool`: the plain fix's exchange, sort (copy_arrays),
// restart, foundation checks and assign_rows() read and move them on the host, each marked as a
// change there (on a GPU the rows would then be copied at each step: the back-ends this is
// tested on, OpenMP and Serial, share the host's memory).
template <class DeviceType> class FixGroundKokkos : public FixGround {
 public:
  typedef DeviceType device_type;
  typedef ArrayTypes<DeviceType> AT;

  // what the loop adds up (FixGround::RangeSums, kernels/ground_step.h)
  typedef RangeSums value_type;

  FixGroundKokkos(class LAMMPS *, int, char **);
  ~FixGroundKokkos() override;
  void init() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  void grow_pool(int) override;

  KOKKOS_INLINE_FUNCTION void operator()(TagFixGroundKokkos, const int &, RangeSums &) const;

 protected:
  // the kernels compute in double: the /kk form needs LAMMPS's default KOKKOS precision
  static_assert(std::is_same<KK_FLOAT, double>::value && std::is_same<KK_ACC_FLOAT, double>::value,
                "fix ground/kk needs KOKKOS in double precision (KOKKOS_PREC=double)");

  void ground_forces(bool setup) override;

  typename AT::t_kkfloat_1d_3_lr_randomread x;
  typename AT::t_kkfloat_1d_3_randomread v;
  typename AT::t_kkacc_1d_3 f;
  typename AT::t_int_1d_randomread mask;
  typename AT::t_imageint_1d image;
  Few<double, 3> prd;      // the box, to unmap a foundation's atom (Domain::unmap())
  Few<double, 6> box_h;
  int triclinic;
  CementKernel::CementZonesPrepared found_law;    // the foundations' cement law
  DAT::tdual_int_1d k_row;
  typename AT::t_int_1d d_row;
  DAT::tdual_kkfloat_2d_lr k_pool;
  typename AT::t_kkfloat_2d_lr d_pool;
  void sync_host()
  {
    k_row.sync_host();
    k_pool.sync_host();
  }
  void modify_host()
  {
    k_row.modify_host();
    k_pool.modify_host();
  }
  int setup_kk;    // the set-up of a run or a minimization: the history is not advanced
};

}    // namespace LAMMPS_NS

#endif
#endif

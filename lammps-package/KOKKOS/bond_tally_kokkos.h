/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   What the /kk bond styles (cement/kk, viscoelastic/kk) share: a bond's
   forces added to both atoms, Bond::ev_tally()'s sharing of the energy and
   virial between the two atoms on a device, and the per-atom energy and
   virial arrays around the loop.
------------------------------------------------------------------------- */

#ifndef LMP_CEMENT_BOND_TALLY_KOKKOS_H
#define LMP_CEMENT_BOND_TALLY_KOKKOS_H

#include "kokkos_type.h"
#include "memory_kokkos.h"

namespace LAMMPS_NS {

// the force fi on atom i1 of a bond, -fi on i2, each where this processor owns it (newton_bond
// off) or on both (on); a_f is the force array's scatter access
template <int NEWTON_BOND, class Access>
KOKKOS_INLINE_FUNCTION void bond_add_forces_kokkos(const Access &a_f, int nlocal, int i1, int i2,
                                                   double fx, double fy, double fz)
{
  if (NEWTON_BOND || i1 < nlocal) {
    a_f(i1, 0) += fx;
    a_f(i1, 1) += fy;
    a_f(i1, 2) += fz;
  }
  if (NEWTON_BOND || i2 < nlocal) {
    a_f(i2, 0) -= fx;
    a_f(i2, 1) -= fy;
    a_f(i2, 2) -= fz;
  }
}

// which tallies a step wants (Bond::ev_init()'s flags)
struct BondTallyFlags {
  int eflag_either, eflag_global, eflag_atom, vflag_either, vflag_global, vflag_atom;
};

// Bond::ev_tally() term for term: the energy ebond and the virial terms vt of bond (i, j), half
// to each atom this processor owns (newton_bond off) or the whole (on)
template <int NEWTON_BOND, class EAtom, class VAtom>
KOKKOS_INLINE_FUNCTION void bond_ev_tally_kokkos(EV_FLOAT &ev, const BondTallyFlags &t, int nlocal,
                                                 int i, int j, double ebond, const double vt[6],
                                                 const EAtom &eatom, const VAtom &vatom)
{
  if (t.eflag_either) {
    if (t.eflag_global) {
      if (NEWTON_BOND) ev.evdwl += ebond;
      else {
        if (i < nlocal) ev.evdwl += 0.5 * ebond;
        if (j < nlocal) ev.evdwl += 0.5 * ebond;
      }
    }
    if (t.eflag_atom) {
      if (NEWTON_BOND || i < nlocal) eatom(i) += 0.5 * ebond;
      if (NEWTON_BOND || j < nlocal) eatom(j) += 0.5 * ebond;
    }
  }
  if (t.vflag_either) {
    if (t.vflag_global) {
      if (NEWTON_BOND) {
        for (int k = 0; k < 6; k++) ev.v[k] += vt[k];
      } else {
        if (i < nlocal)
          for (int k = 0; k < 6; k++) ev.v[k] += 0.5 * vt[k];
        if (j < nlocal)
          for (int k = 0; k < 6; k++) ev.v[k] += 0.5 * vt[k];
      }
    }
    if (t.vflag_atom) {
      if (NEWTON_BOND || i < nlocal)
        for (int k = 0; k < 6; k++) vatom(i, k) += 0.5 * vt[k];
      if (NEWTON_BOND || j < nlocal)
        for (int k = 0; k < 6; k++) vatom(j, k) += 0.5 * vt[k];
    }
  }
}

// The per-atom energy and virial of a bond style on a device: grown with the host's arrays
// (Bond::ev_setup() sizes maxeatom, maxvatom) or zeroed before the loop, on the host after it
template <class DeviceType> struct BondAtomTallyKokkos {
  typedef typename KKDevice<DeviceType>::value KKDeviceType;
  TransformView<KK_ACC_FLOAT *, double *, Kokkos::LayoutRight, KKDeviceType> k_eatom;
  TransformView<KK_ACC_FLOAT *[6], double *[6], LMPDeviceLayout, KKDeviceType> k_vatom;
  typedef Kokkos::View<KK_ACC_FLOAT *, Kokkos::LayoutRight, KKDeviceType,
                       Kokkos::MemoryTraits<Kokkos::Atomic>>
      EAtom;
  typedef Kokkos::View<KK_ACC_FLOAT *[6], LMPDeviceLayout, KKDeviceType,
                       Kokkos::MemoryTraits<Kokkos::Atomic>>
      VAtom;

  // before the loop (eatom, vatom: the bond style's host arrays, which this makes or points to)
  void prepare(MemoryKokkos *memoryKK, int eflag_atom, int vflag_atom, int maxeatom, int maxvatom,
               double *&eatom, double **&vatom, EAtom &d_eatom, VAtom &d_vatom)
  {
    if (eflag_atom) {
      grow_or_zero(memoryKK, k_eatom, eatom, maxeatom, "bond:eatom");
      d_eatom = k_eatom.template view<DeviceType>();
    }
    if (vflag_atom) {
      grow_or_zero(memoryKK, k_vatom, vatom, maxvatom, "bond:vatom");
      d_vatom = k_vatom.template view<DeviceType>();
    }
  }

  // a per-atom array with room for n atoms, zero
  template <class TView, class HostArray>
  static void grow_or_zero(MemoryKokkos *memoryKK, TView &k, HostArray &host, int n,
                           const char *name)
  {
    if ((int) k.extent(0) < n) {
      memoryKK->destroy_kokkos(k, host);
      memoryKK->create_kokkos(k, host, n, name);
    } else
      Kokkos::deep_copy(k.template view<DeviceType>(), 0.0);
  }

  // after the loop
  void to_host(int eflag_atom, int vflag_atom)
  {
    if (eflag_atom) {
      k_eatom.template modify<DeviceType>();
      k_eatom.sync_host();
    }
    if (vflag_atom) {
      k_vatom.template modify<DeviceType>();
      k_vatom.sync_host();
    }
  }

  // in the style's destructor
  void destroy(MemoryKokkos *memoryKK, double *&eatom, double **&vatom)
  {
    memoryKK->destroy_kokkos(k_eatom, eatom);
    memoryKK->destroy_kokkos(k_vatom, vatom);
  }
};

}    // namespace LAMMPS_NS

#endif

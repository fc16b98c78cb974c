/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   fix ground/kk: fix ground on a Kokkos device.
   See doc/fix_ground.rst and doc/accelerated.md.
------------------------------------------------------------------------- */

#include "fix_ground_kokkos.h"

#include "ground_step.h"

#include "atom_kokkos.h"
#include "atom_masks.h"
#include "domain.h"
#include "domain_kokkos.h"
#include "memory_kokkos.h"

using namespace LAMMPS_NS;
using namespace CementKernel;

/* ---------------------------------------------------------------------- */

template <class DeviceType>
FixGroundKokkos<DeviceType>::FixGroundKokkos(LAMMPS *lmp, int narg, char **arg) :
    FixGround(lmp, narg, arg), setup_kk(0)
{
  kokkosable = 1;
  atomKK = (AtomKokkos *) atom;
  execution_space = ExecutionSpaceFromDevice<DeviceType>::space;
  datamask_read = X_MASK | V_MASK | F_MASK | MASK_MASK | IMAGE_MASK;
  datamask_modify = F_MASK;

  // the plain constructor's history (the foundations' rows) into the DualViews
  int *plain_row = row;
  double **plain_pool = pool;
  const int plain_nmax = nmax_row, plain_rows = maxrows;
  row = nullptr;
  pool = nullptr;
  nmax_row = 0;
  grow_arrays(plain_nmax);
  grow_pool(plain_rows);
  for (int i = 0; i < plain_nmax; ++i) row[i] = plain_row[i];
  for (int r = 0; r < plain_rows; ++r)
    for (int k = 0; k < NHIST; ++k) pool[r][k] = plain_pool[r][k];
  modify_host();
  memory->destroy(plain_row);
  memory->destroy(plain_pool);
}

/* ---------------------------------------------------------------------- */

template <class DeviceType> FixGroundKokkos<DeviceType>::~FixGroundKokkos()
{
  if (copymode) return;
  memoryKK->destroy_kokkos(k_row, row);
  memoryKK->destroy_kokkos(k_pool, pool);
  row = nullptr;
  pool = nullptr;
}

/* ----------------------------------------------------------------------
   the plain fix's checks read the history on the host
------------------------------------------------------------------------- */

template <class DeviceType> void FixGroundKokkos<DeviceType>::init()
{
  sync_host();
  FixGround::init();
}

/* ----------------------------------------------------------------------
   the contact, friction and foundation forces of a step (or a set-up), on
   the device
------------------------------------------------------------------------- */

template <class DeviceType> void FixGroundKokkos<DeviceType>::ground_forces(bool setup)
{
  // the rows on the host (FixGround::assign_rows()), then the pass on the device
  atomKK->sync(Host, X_MASK | MASK_MASK);
  sync_host();
  assign_rows();
  modify_host();
  atomKK->sync(execution_space, datamask_read);
  k_row.template sync<DeviceType>();
  k_pool.template sync<DeviceType>();
  x = atomKK->k_x.template view<DeviceType>();
  v = atomKK->k_v.template view<DeviceType>();
  f = atomKK->k_f.template view<DeviceType>();
  mask = atomKK->k_mask.template view<DeviceType>();
  image = atomKK->k_image.template view<DeviceType>();
  prd = Few<double, 3>(domain->prd);
  box_h = Few<double, 6>(domain->h);
  triclinic = domain->triclinic;
  found_law = cement_prepare(cement);
  d_row = k_row.template view<DeviceType>();
  d_pool = k_pool.template view<DeviceType>();
  setup_kk = setup ? 1 : 0;

  RangeSums sums;
  copymode = 1;
  Kokkos::parallel_reduce(Kokkos::RangePolicy<DeviceType, TagFixGroundKokkos>(0, atom->nlocal),
                          *this, sums);
  copymode = 0;
  atomKK->modified(execution_space, datamask_modify);
  k_pool.template modify<DeviceType>();

  book(sums);
}

/* ----------------------------------------------------------------------
   one atom: FixGround::ground_range() term for term
------------------------------------------------------------------------- */

template <class DeviceType>
KOKKOS_INLINE_FUNCTION void FixGroundKokkos<DeviceType>::operator()(TagFixGroundKokkos,
                                                                    const int &i,
                                                                    RangeSums &s) const
{
  const int r = d_row(i);
  if (!(mask[i] & groupbit) || r < 0) return;
  double *h = &d_pool(r, 0);
  const double xi[3] = {x(i, 0), x(i, 1), x(i, 2)};
  // the plain fix's skips: on a plane, the stored state, contact force and energy all +0.0 and
  // the mass above the ground; anywhere, above the ground now and at the last step
  const bool holding = h[FOUND] == FOUND_HOLD;
  if (geometry == PLANE && !holding) {
    bool zero = true;
    for (int k = STATE; k <= EPREV; ++k) zero = zero && h[k] == 0.0 && !Kokkos::signbit(h[k]);
    if (zero) {
      const double d = side_lo ? coord - xi[dim] : xi[dim] - coord;
      if (!(d > 0.0)) return;
    }
  }
  double n[3];
  const double delta = (geometry == PLANE) ? ground_plane(xi, dim, coord, side_lo, n)
                                           : ground_sphere(xi, center, radius, n);
  if (!(delta > 0.0) && h[STATE] == GROUND_FREE && !holding && h[EPREV] == 0.0 && h[FC0] == 0.0 &&
      h[FC1] == 0.0 && h[FC2] == 0.0)
    return;

  const double vi[3] = {v(i, 0), v(i, 1), v(i, 2)};
  double xu[3], fc[3];
  if (holding) {
    const Few<double, 3> u =
        DomainKokkos::unmap(prd, box_h, triclinic, Few<double, 3>(xi), image(i));
    for (int d = 0; d < 3; ++d) xu[d] = u[d];
  }
  ground_mass_step(law, found_law, delta, n, vi, holding ? xu : nullptr, dt_ground, setup_kk, h, fc,
                   s);
  for (int d = 0; d < 3; ++d) f(i, d) += fc[d];
}

/* ----------------------------------------------------------------------
   the per-atom history: DualViews whose host sides are `row` and `pool`;
   the plain fix's code reads and writes them on the host
------------------------------------------------------------------------- */

template <class DeviceType> void FixGroundKokkos<DeviceType>::grow_arrays(int nmax)
{
  k_row.sync_host();
  memoryKK->grow_kokkos(k_row, row, nmax, "fix_ground:row");
  for (int i = nmax_row; i < nmax; ++i) row[i] = -1;
  nmax_row = nmax;
  d_row = k_row.template view<DeviceType>();
  k_row.modify_host();
}

template <class DeviceType> void FixGroundKokkos<DeviceType>::grow_pool(int n)
{
  k_pool.sync_host();
  memoryKK->grow_kokkos(k_pool, pool, n, NHIST, "fix_ground:pool");
  d_pool = k_pool.template view<DeviceType>();
  k_pool.modify_host();
}

template <class DeviceType> void FixGroundKokkos<DeviceType>::copy_arrays(int i, int j, int delflag)
{
  k_row.sync_host();
  FixGround::copy_arrays(i, j, delflag);
  k_row.modify_host();
}

template <class DeviceType> void FixGroundKokkos<DeviceType>::set_arrays(int i)
{
  k_row.sync_host();
  FixGround::set_arrays(i);
  k_row.modify_host();
}

template <class DeviceType> int FixGroundKokkos<DeviceType>::pack_exchange(int i, double *buf)
{
  sync_host();
  const int m = FixGround::pack_exchange(i, buf);
  k_row.modify_host();
  return m;
}

template <class DeviceType> int FixGroundKokkos<DeviceType>::unpack_exchange(int nlocal, double *buf)
{
  sync_host();
  const int m = FixGround::unpack_exchange(nlocal, buf);
  modify_host();
  return m;
}

template <class DeviceType> int FixGroundKokkos<DeviceType>::pack_restart(int i, double *buf)
{
  sync_host();
  return FixGround::pack_restart(i, buf);
}

template <class DeviceType> void FixGroundKokkos<DeviceType>::unpack_restart(int nlocal, int nth)
{
  sync_host();
  FixGround::unpack_restart(nlocal, nth);
  modify_host();
}

/* ---------------------------------------------------------------------- */

namespace LAMMPS_NS {
template class FixGroundKokkos<LMPDeviceType>;
#ifdef LMP_KOKKOS_GPU
template class FixGroundKokkos<LMPHostType>;
#endif
}    // namespace LAMMPS_NS

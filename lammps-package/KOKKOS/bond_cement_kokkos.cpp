/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   bond_style cement/kk: bond_style cement on a Kokkos device, the loop of
   bond_cement_impl.h one bond per work item. See doc/bond_cement.rst and
   doc/accelerated.md.
------------------------------------------------------------------------- */

#include "bond_cement_kokkos.h"

#include "cement_law.h"
#include "cement_state.h"

#include "atom_kokkos.h"
#include "atom_masks.h"
#include "error.h"
#include "force.h"
#include "kokkos.h"
#include "memory_kokkos.h"
#include "neighbor_kokkos.h"
#include "suffix.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace CementKernel;

namespace {

/* ----------------------------------------------------------------------
   the loop body, BondCement::eval(), off_fast_path() and law_general() term
   for term (the same kernels, in the same order: the same forces and
   decisions bit for bit); the power of the dashpots is reduced in ecoul,
   which a bond never tallies
------------------------------------------------------------------------- */

template <class DeviceType, int NEIGHFLAG, int NEWTON_BOND, int EVFLAG, int DAMPED>
struct BondCementKokkosLoop {
  typedef DeviceType device_type;
  typedef EV_FLOAT value_type;
  typedef BondCementKokkos<DeviceType> Style;
  typename Style::Views w;

  KOKKOS_INLINE_FUNCTION void operator()(const int n) const
  {
    EV_FLOAT ev;
    (*this)(n, ev);
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int n, EV_FLOAT &ev) const
  {
    const int i1 = w.fast(n).i1;
    const int i2 = w.fast(n).i2;
    const double delx = w.x(i1, 0) - w.x(i2, 0);
    const double dely = w.x(i1, 1) - w.x(i2, 1);
    const double delz = w.x(i1, 2) - w.x(i2, 2);
    const double rsq = delx * delx + dely * dely + delz * delz;
    const double r = sqrt(rsq);

    const double r0 = w.fast(n).r0;
    const double z2 = w.fast(n).w[0];
    if (!(r < r0 + z2)) {
      off_fast_path(n, delx, dely, delz, rsq, r, ev);
      return;
    }
    int zone;
    double ebond = 0.0;
    double force_r;
    if (EVFLAG)
      force_r = cement_force<EVFLAG>(cement_law_zones(w.law(w.bondlist(n, 2)), r0), r, ebond, zone);
    else
      force_r = cement_force_near_rest(r0, w.fast(n).w, r, zone);
    w.state(n) = static_cast<unsigned char>(zone);

    double fbond = (r > 0.0) ? force_r / r : 0.0;
    if (DAMPED) ev.ecoul += dashpot(w.gamma(w.bondlist(n, 2)), i1, i2, delx, dely, delz, rsq, r, fbond);
    add_forces(i1, i2, delx, dely, delz, fbond, ebond, ev);
  }

  KOKKOS_INLINE_FUNCTION void off_fast_path(int n, double delx, double dely, double delz,
                                            double rsq, double r, EV_FLOAT &ev) const
  {
    const int type = w.bondlist(n, 2);
    if (type <= 0) return;    // broken
    const int i1 = w.bondlist(n, 0);
    const int i2 = w.bondlist(n, 1);
    const CementLaw &p = w.law(type);
    double ebond = 0.0;
    double force_r;
    bool damped = true;
    const double d = r - p.r0;
    if (d < w.nodes_dfast(type)) {
      int segment;
      force_r = cement_nodes_force<EVFLAG>(p.nodes, d, ebond, segment, w.nodes_kend(type));
      if (static_cast<unsigned>(w.state(n) - 1) <= 1u)
        w.state(n) = (d < 0.0) ? ZONE_STOP : ZONE_COHESION;
    } else {
      int zone;
      force_r = law_general(n, type, r, ebond, zone);
      if (zone < 0) return;    // broken now
      damped = (zone != ZONE_FREE);
    }
    double fbond = (r > 0.0) ? force_r / r : 0.0;
    if (DAMPED && damped) ev.ecoul += dashpot(w.gamma(type), i1, i2, delx, dely, delz, rsq, r, fbond);
    add_forces(i1, i2, delx, dely, delz, fbond, ebond, ev);
  }

  KOKKOS_INLINE_FUNCTION double law_general(int n, int type, double r, double &energy, int &zone) const
  {
    const CementLaw &p = w.law(type);
    const int previous = w.state(n);
    const double r0 = cement_rest_length(p, previous != 0, w.fast(n).r0, r);
    const double force_r = cement_law_force<EVFLAG>(p, r0, r, energy, zone);
    const int state = cement_next_state(previous, zone, w.stateless);
    w.state(n) = static_cast<unsigned char>(state);
    fast_bond_entry(n, type, r0, state);
    const bool stored = cement_state_stored(previous, state);
    if (!previous || stored) {
      w.change(n) = {static_cast<unsigned char>(previous), static_cast<unsigned char>(state), r0, r};
      w.flag(n) = 1;
      Kokkos::atomic_inc(&w.nfound());
    }
    if (stored && cement_state_breaks(state, w.stateless)) {
      zone = -1;
      return 0.0;
    }
    return force_r;
  }

  // BondCement::fast_bond_entry()
  KOKKOS_INLINE_FUNCTION void fast_bond_entry(int n, int type, double r0, int state) const
  {
    const CementLaw &p = w.law(type);
    const bool zones = w.fast_form(type) == 1 && static_cast<unsigned>(state - 1) <= 1u;
    if (!p.set) r0 = p.r0;
    w.fast(n).r0 = r0;
    w.fast(n).w[0] = zones ? cement_law_zones(p, r0).z2 : -HUGE_VAL;
    w.fast(n).w[ZONE_STOP] = zones ? -p.zones.k1 : 0.0;
    w.fast(n).w[ZONE_COHESION] = zones ? -p.zones.k2 : 0.0;
  }

  // BondCement::dashpot()
  KOKKOS_INLINE_FUNCTION double dashpot(double gamma, int i1, int i2, double delx, double dely,
                                        double delz, double rsq, double r, double &fbond) const
  {
    if (!(gamma > 0.0 && r > 0.0)) return 0.0;
    const double dot = delx * (w.v(i1, 0) - w.v(i2, 0)) + dely * (w.v(i1, 1) - w.v(i2, 1)) +
        delz * (w.v(i1, 2) - w.v(i2, 2));
    fbond -= gamma * dot / rsq;
    const double pdamp = gamma * dot * dot / rsq;
    return (NEWTON_BOND || (i1 < w.nlocal && i2 < w.nlocal)) ? pdamp : 0.5 * pdamp;
  }

  // the forces on both atoms, and Bond::ev_tally()
  KOKKOS_INLINE_FUNCTION void add_forces(int i1, int i2, double delx, double dely, double delz,
                                         double fbond, double ebond, EV_FLOAT &ev) const
  {
    auto v_f = ScatterViewHelper<NeedDup_v<NEIGHFLAG, DeviceType>, decltype(w.dup_f),
                                 decltype(w.ndup_f)>::get(w.dup_f, w.ndup_f);
    auto a_f = v_f.template access<AtomicDup_v<NEIGHFLAG, DeviceType>>();
    bond_add_forces_kokkos<NEWTON_BOND>(a_f, w.nlocal, i1, i2, delx * fbond, dely * fbond,
                                        delz * fbond);
    if (!EVFLAG) return;
    const double vt[6] = {delx * delx * fbond, dely * dely * fbond, delz * delz * fbond,
                          delx * dely * fbond, delx * delz * fbond, dely * delz * fbond};
    bond_ev_tally_kokkos<NEWTON_BOND>(ev, w.tally, w.nlocal, i1, i2, ebond, vt, w.eatom, w.vatom);
  }
};

/* ----------------------------------------------------------------------
   the changes found, gathered in bond-list order: an exclusive scan of the
   flags gives each its place (and clears the flags for the next step)
------------------------------------------------------------------------- */

template <class DeviceType> struct BondCementKokkosGather {
  typedef DeviceType device_type;
  typedef int value_type;
  typedef BondCementKokkos<DeviceType> Style;
  typename Style::template DeviceView<typename Style::DeviceChange *> change;
  typename Style::template DeviceView<unsigned char *> flag;
  typename Style::template DeviceView<typename Style::Change *> found;

  KOKKOS_INLINE_FUNCTION void operator()(const int n, int &offset, const bool final) const
  {
    if (!flag(n)) return;
    if (final) {
      const auto &c = change(n);
      found(offset) = {n, c.previous, c.state, c.r0, c.r};
      flag(n) = 0;
    }
    offset += 1;
  }
};

}    // namespace

/* ---------------------------------------------------------------------- */

template <class DeviceType>
BondCementKokkos<DeviceType>::BondCementKokkos(LAMMPS *lmp) : BondCement(lmp)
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

template <class DeviceType> BondCementKokkos<DeviceType>::~BondCementKokkos()
{
  if (fix_bond_history && !history_deleted) fix_bond_history->prepare_bondlist = nullptr;
  atom_tally.destroy(memoryKK, eatom, vatom);
}

/* ----------------------------------------------------------------------
   a sub-style of bond_style hybrid/kk only (whose sub-lists are Kokkos
   views: compute() puts this style's in order), not of the host's hybrid
------------------------------------------------------------------------- */

template <class DeviceType> void BondCementKokkos<DeviceType>::init_style()
{
  if (force->bond != this && !utils::strmatch(force->bond_style, "^hybrid/kk"))
    error->all(FLERR, "Bond cement: cement/kk cannot be a sub-style of bond_style {}: use "
               "bond_style hybrid/kk (or -sf kk), or the plain or /omp forms under hybrid",
               force->bond_style);
  BondCement::init_style();
  if (fix_bond_history) {
    fix_bond_history->prepare_bondlist = &host_bondlist_of;
    fix_bond_history->prepare_bondlist_arg = this;
  }
}

/* ----------------------------------------------------------------------
   this style's bonds of the whole list (its host rows, set for the
   history's post_neighbor(): neighbor->bondlist), in its order, into the
   sub-list hybrid/kk gave this style (neighborKK->k_bondlist): the same
   bonds, gathered from it by type
------------------------------------------------------------------------- */

template <class DeviceType> void BondCementKokkos<DeviceType>::order_sublist()
{
  auto &k_sub = neighborKK->k_bondlist;
  k_sub.sync_host();
  auto h_sub = k_sub.view_host();
  int **whole = neighbor->bondlist;
  const int nwhole = fix_bond_history ? fix_bond_history->whole_list_size() : 0;
  int n = 0;
  for (int i = 0; i < nwhole && n < neighbor->nbondlist; i++) {
    const int type = whole[i][2];
    if (type <= 0 || type > atom->nbondtypes || !setflag[type]) continue;
    for (int k = 0; k < 3; k++) h_sub(n, k) = whole[i][k];
    ++n;
  }
  if (n != neighbor->nbondlist)
    error->one(FLERR, "Bond cement/kk: {} of its bonds in the whole bond list, {} in the list "
               "bond_style hybrid/kk gave it", n, neighbor->nbondlist);
  k_sub.modify_host();
}

/* ---------------------------------------------------------------------- */

template <class DeviceType> void BondCementKokkos<DeviceType>::host_bondlist()
{
  auto &k_bondlist = neighborKK->k_bondlist;
  k_bondlist.sync_host();
  auto h_bondlist = k_bondlist.view_host();
  const int n = h_bondlist.extent(0);
  if (n == 0) return;
  if (neighbor->bondlist && neighbor->bondlist[0] == &h_bondlist(0, 0) &&
      (n == 1 || neighbor->bondlist[n - 1] == &h_bondlist(n - 1, 0)))
    return;
  // (LAMMPS memory, as memoryKK->create_kokkos() makes it: the topology build may grow it)
  neighbor->bondlist = (int **) memory->srealloc(neighbor->bondlist, sizeof(int *) * n, "neigh:bondlist");
  for (int i = 0; i < n; i++) neighbor->bondlist[i] = &h_bondlist(i, 0);
}

/* ---------------------------------------------------------------------- */

template <class DeviceType> void BondCementKokkos<DeviceType>::compute(int eflag_in, int vflag_in)
{
  ev_init(eflag_in, vflag_in, 0);

  atom_tally.prepare(memoryKK, eflag_atom, vflag_atom, maxeatom, maxvatom, eatom, vatom,
                     views.eatom, views.vatom);

  // under bond_style hybrid/kk: its list of this style's bonds, made anew with each new bond list
  // and gathered in no fixed order, put in the order of the whole list, as bond_style hybrid's
  // (the forces are summed in the plain style's order)
  if (force->bond != this && neighbor->ago == 0) order_sublist();
  // the history, the state cache and the fast paths' entries, on the host (the cache is rebuilt
  // from the history only after a new bond list)
  host_bondlist();
  if (!begin_compute()) return;

  const int nbondlist = neighbor->nbondlist;
  views_to_device(nbondlist);
  views.x = atomKK->k_x.template view<DeviceType>();
  views.v = atomKK->k_v.template view<DeviceType>();
  views.f = atomKK->k_f.template view<DeviceType>();
  neighborKK->k_bondlist.template sync<DeviceType>();
  views.bondlist = neighborKK->k_bondlist.template view<DeviceType>();
  views.nlocal = atom->nlocal;
  views.stateless = stateless;
  views.tally = {eflag_either, eflag_global, eflag_atom, vflag_either, vflag_global, vflag_atom};

  // a bond list is not a neighbour list, but its forces need the same care: HALF (one thread)
  // adds them directly, HALFTHREAD into a copy per thread (OpenMP) or atomically (a GPU)
  const int neighflag = (lmp->kokkos->neighflag == HALF) ? HALF : HALFTHREAD;
  const bool need_dup = (neighflag == HALFTHREAD) &&
      std::is_same_v<NeedDup_v<HALFTHREAD, DeviceType>, KKScatterDuplicated>;
  if (need_dup)
    views.dup_f = Kokkos::Experimental::create_scatter_view<KKScatterSum, KKScatterDuplicated>(views.f);
  else
    views.ndup_f =
        Kokkos::Experimental::create_scatter_view<KKScatterSum, KKScatterNonDuplicated>(views.f);
  const double power = (neighflag == HALF) ? launch_newton<HALF>(nbondlist)
                                           : launch_newton<HALFTHREAD>(nbondlist);
  if (need_dup) {
    Kokkos::Experimental::contribute(views.f, views.dup_f);
    views.dup_f = {};
  }

  atom_tally.to_host(eflag_atom, vflag_atom);

  // the changes to the host, in list order, and made there as the plain style makes them (the
  // first evaluation of an instant-set bond checks its rest length first, as law_general() does)
  const int nfound = gather_changes(nbondlist);
  views_to_host(nbondlist);
  bool any_break = false;
  if (nfound > 0 || !watched.empty()) {
    atomKK->sync(Host, X_MASK | TAG_MASK | BOND_MASK | SPECIAL_MASK);
    for (const Change &c : changes) {
      const int *bond = neighbor->bondlist[c.n];
      if (!c.previous && law[bond[2]].set) check_set_rest_length(bond[0], bond[1], bond[2], c.r0);
      any_break = any_break ||
          (cement_state_stored(c.previous, c.state) && cement_state_breaks(c.state, stateless));
    }
  }
  after_passes(power);
  // a break set the bond's type to 0 in the bond list and in atom->bond_type, on the host (a
  // watched node-law bond breaks in after_passes() too)
  if (any_break || !watched.empty()) {
    neighborKK->k_bondlist.modify_host();
    atomKK->modified(Host, BOND_MASK);
  }
}

/* ---------------------------------------------------------------------- */

template <class DeviceType>
template <int NEIGHFLAG>
double BondCementKokkos<DeviceType>::launch_newton(int nbondlist)
{
  if (evflag) {
    if (force->newton_bond)
      return any_damped ? launch<NEIGHFLAG, 1, 1, 1>(nbondlist) : launch<NEIGHFLAG, 1, 1, 0>(nbondlist);
    return any_damped ? launch<NEIGHFLAG, 0, 1, 1>(nbondlist) : launch<NEIGHFLAG, 0, 1, 0>(nbondlist);
  }
  if (force->newton_bond)
    return any_damped ? launch<NEIGHFLAG, 1, 0, 1>(nbondlist) : launch<NEIGHFLAG, 1, 0, 0>(nbondlist);
  return any_damped ? launch<NEIGHFLAG, 0, 0, 1>(nbondlist) : launch<NEIGHFLAG, 0, 0, 0>(nbondlist);
}

template <class DeviceType>
template <int NEIGHFLAG, int NEWTON_BOND, int EVFLAG, int DAMPED>
double BondCementKokkos<DeviceType>::launch(int nbondlist)
{
  BondCementKokkosLoop<DeviceType, NEIGHFLAG, NEWTON_BOND, EVFLAG, DAMPED> loop{views};
  typedef Kokkos::RangePolicy<DeviceType> Policy;
  if (!EVFLAG && !DAMPED) {
    Kokkos::parallel_for(Policy(0, nbondlist), loop);
    return 0.0;
  }
  EV_FLOAT ev;
  Kokkos::parallel_reduce(Policy(0, nbondlist), loop, ev);
  if (EVFLAG) {
    if (eflag_global) energy += static_cast<double>(ev.evdwl);
    if (vflag_global)
      for (int k = 0; k < 6; k++) virial[k] += static_cast<double>(ev.v[k]);
  }
  return static_cast<double>(ev.ecoul);
}

/* ----------------------------------------------------------------------
   the per-type laws and the per-bond arrays where the loop finds them
------------------------------------------------------------------------- */

namespace {
// an unmanaged device view of a host array (the memory is the host's), or a device copy of it
template <bool ALIAS, class DeviceArray, class CopyArray, class T>
void to_device(DeviceArray &device, CopyArray &copy, T *host, int n, const char *name)
{
  typedef typename CopyArray::non_const_value_type Value;
  typedef Kokkos::View<Value *, Kokkos::LayoutRight, Kokkos::HostSpace,
                       Kokkos::MemoryTraits<Kokkos::Unmanaged>>
      Host;
  if constexpr (ALIAS) {
    device = DeviceArray(host, n);
  } else {
    if ((int) copy.extent(0) < n) copy = CopyArray(name, n + n / 4 + 1);
    if (n > 0) Kokkos::deep_copy(Kokkos::subview(copy, std::make_pair(0, n)), Host(host, n));
    device = copy;
  }
}
}    // namespace

template <class DeviceType> void BondCementKokkos<DeviceType>::views_to_device(int nbondlist)
{
  const int ntypes = atom->nbondtypes + 1;
  if constexpr (HOST_ACCESSIBLE) {
    views.law = DeviceView<const CementLaw *>(law.data(), ntypes);
    views.fast_form = DeviceView<const int *>(fast_form.data(), ntypes);
    views.nodes_kend = DeviceView<const int *>(nodes_kend.data(), ntypes);
    views.nodes_dfast = DeviceView<const double *>(nodes_dfast.data(), ntypes);
    views.gamma = DeviceView<const double *>(gamma_of.data(), ntypes);
    views.state = DeviceView<unsigned char *>(bond_state, nbondlist);
    views.fast = DeviceView<FastBond *>(fast_bond, nbondlist);
  } else {
    to_device<false>(views.law, d_law, law.data(), ntypes, "bond:law");
    to_device<false>(views.fast_form, d_fast_form, fast_form.data(), ntypes, "bond:fast_form");
    to_device<false>(views.nodes_kend, d_nodes_kend, nodes_kend.data(), ntypes, "bond:nodes_kend");
    to_device<false>(views.nodes_dfast, d_nodes_dfast, nodes_dfast.data(), ntypes, "bond:nodes_dfast");
    to_device<false>(views.gamma, d_gamma, gamma_of.data(), ntypes, "bond:gamma");
    to_device<false>(views.state, d_state, bond_state, nbondlist, "bond:state");
    to_device<false>(views.fast, d_fast, fast_bond, nbondlist, "bond:fast_bond");
  }
  if ((int) d_change.extent(0) < nbondlist) {
    d_change = DeviceView<DeviceChange *>("bond:change", nbondlist + nbondlist / 4 + 1);
    d_flag = DeviceView<unsigned char *>("bond:change_flag", nbondlist + nbondlist / 4 + 1);
  }
  if (!d_nfound.data()) d_nfound = DeviceView<int>("bond:nfound");
  views.change = d_change;
  views.flag = d_flag;
  views.nfound = d_nfound;
}

/* ----------------------------------------------------------------------
   what the loop changed in the per-bond arrays, back to the host's (a copy
   only where the device has memory of its own)
------------------------------------------------------------------------- */

template <class DeviceType> void BondCementKokkos<DeviceType>::views_to_host(int nbondlist)
{
  if constexpr (!HOST_ACCESSIBLE) {
    if (nbondlist == 0) return;
    Kokkos::deep_copy(HostView<unsigned char *>(bond_state, nbondlist),
                      Kokkos::subview(d_state, std::make_pair(0, nbondlist)));
    Kokkos::deep_copy(HostView<FastBond *>(fast_bond, nbondlist),
                      Kokkos::subview(d_fast, std::make_pair(0, nbondlist)));
  } else {
    (void) nbondlist;
    Kokkos::fence();
  }
}

/* ----------------------------------------------------------------------
   the changes the loop found, gathered on the device in list order, then
   copied into `changes` (BondCement::after_passes() makes them); returns
   their number
------------------------------------------------------------------------- */

template <class DeviceType> int BondCementKokkos<DeviceType>::gather_changes(int nbondlist)
{
  if (nbondlist == 0) return 0;
  // (most steps change nothing: then no pass over the flags)
  int nfound = 0;
  Kokkos::deep_copy(nfound, d_nfound);
  if (nfound == 0) return 0;
  Kokkos::deep_copy(d_nfound, 0);
  if ((int) d_found.extent(0) < nfound) d_found = DeviceView<Change *>("bond:found", nfound + nfound / 4 + 1);
  BondCementKokkosGather<DeviceType> gather{d_change, d_flag, d_found};
  int gathered = 0;
  Kokkos::parallel_scan(Kokkos::RangePolicy<DeviceType>(0, nbondlist), gather, gathered);
  if (gathered != nfound)
    error->one(FLERR, "Bond cement: cement/kk gathered {} changes of the {} its loop counted", gathered, nfound);
  const size_t before = changes.size();
  changes.resize(before + nfound);
  Kokkos::deep_copy(HostView<Change *>(changes.data() + before, nfound),
                    Kokkos::subview(d_found, std::make_pair(0, nfound)));
  return nfound;
}

/* ---------------------------------------------------------------------- */

namespace LAMMPS_NS {
template class BondCementKokkos<LMPDeviceType>;
#ifdef LMP_KOKKOS_GPU
template class BondCementKokkos<LMPHostType>;
#endif
}    // namespace LAMMPS_NS

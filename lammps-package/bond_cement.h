/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#ifdef BOND_CLASS
// clang-format off
BondStyle(cement,BondCement);
// clang-format on
#else

#ifndef LMP_BOND_CEMENT_H
#define LMP_BOND_CEMENT_H

#include "bond.h"

#include "cement_breaks.h"
#include "cement_coeffs.h"
#include "cement_law.h"
#include "cement_set_check.h"
#include "dissipation_ledger.h"
#include "fix_cement_history.h"

#include <cmath>
#include <vector>

namespace LAMMPS_NS {

// The breakable, instant-set cement of Luciani & Godard (1997), section 5 and Figure 10
// (SPEC 1.2). The laws themselves are CementKernel::cement_force() and cement_nodes_force()
// in kernels/cement_law.h, the state machine of a bond kernels/cement_state.h; this class is
// the force loop with its fast paths and the per-bond state cache. Around it, one way:
//   cement_coeffs       the laws: bond_coeff, cement files, the one check (restarts too);
//   cement_breaks       what a break does: topology, special lists, counts, records;
//   cement_data_section the "Cement Bonds" data-file sections read back into the history;
//   fix_cement_history  the per-bond rest length and state (LAMMPS's FixBondHistory, extended
//                       to minimization, data files and restart counts).
class BondCement : public Bond {
 public:
  BondCement(class LAMMPS *);
  ~BondCement() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double equilibrium_distance(int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void write_data(FILE *) override;
  double single(int, double, int, int, double &) override;
  void *extract(const char *, int &) override;
  double memory_usage() override;

  // the breaks' counts on this processor (CementBreaks::count, [1..6]), for compute cement/breaks
  const double *break_counts() const { return breaks.count; }

  // force (positive = repulsive), energy and zone of law `type` at distance r, rest length r0
  double law_force(int type, double r0, double r, double &energy, int &zone) const;
  double break_distance(int type, double r0) const;
  const CementLaw &law_of(int type) const { return law[type]; }
  CementSetCheck set_check;    // P1: the force the set adds (reported by fix CEMENT_HISTORY)

  // the energy the damping (gamma) took out on this processor since the style was made
  CementKernel::DissipationLedger ledger;
  double dt_level;    // the ledger's timestep over update->dt (1, or the bonds' rRESPA level's)

 protected:
  template <int EVFLAG, int NEWTON_BOND, int DAMPED> void eval();
  template <bool ENERGY> double law_eval(int type, double r0, double r, double &energy, int &zone) const;
  CementLaw *law;
  int stateless;
  double *r0_max_set;    // per type: largest rest length of a set bond at the last init

  // The inner loop's view of the laws, worked out at init. A 4-zone law (fixed rest length or
  // instant set) and a node law in absolute widths have a fast path where the bond is in zone 1
  // or 2 and its force depends on r alone: r < r0 + z2 for the 4-zone law (per bond: FastBond,
  // with its slopes), r - r0 < d_fast (the node law's bonded extension) for a node
  // law. For any other law nodes_dfast[type] is -inf and its bonds' z2 -inf, so that no bond of
  // that type takes either fast path.
  enum { FAST_NONE = 0, FAST_ZONES = 1, FAST_NODES = 2 };
  int *fast_form;
  double *nodes_dfast;
  int *nodes_kend;        // per fixed node law: the first node at or beyond its d_fast
  int *set_zones_type;    // per type: a 4-zone law with instant set (fast path with its own r0)
  double *gamma_of;       // per type: law[type].gamma
  int any_damped;         // some type has gamma > 0
  bool in_fast_path(int type, double r) const    // the node law's, as eval() decides it
  {
    return r - law[type].r0 < nodes_dfast[type];
  }

  // the 4-zone law `p` at rest length r0 (relative widths scaled), prepared for the inner loop
  static CementKernel::CementZonesPrepared zones_at(const CementLaw &p, double r0)
  {
    CementKernel::CementZones z = p.zones;
    z.r0 = r0;
    if (p.relative) {
      z.z2 *= r0;
      z.z3 *= r0;
    }
    return CementKernel::cement_prepare(z);
  }


  // The state of each bond of the current bond list (kernels/cement_state.h): its zone at the
  // last evaluation (0 if never computed), + SEPARATED in stateless mode. A cache of
  // bondstore[n][1], rebuilt from it whenever the bond list is rebuilt; every change that must
  // outlive the list goes to the history as well (store_state()), but 1 <-> 2, which fix
  // CEMENT_HISTORY copies from this cache before atoms migrate or files are written.
  //   The fast paths (zone 1 or 2) compute no state change: there the force depends on r alone.
  // They keep 1 <-> 2 up to date in the cache (so that a break is counted under the zone the
  // bond was in the step before), and only for a bond whose state is 1 or 2. A 4-zone bond
  // whose state is not 1 or 2 takes no fast path (FastBond). So that no other change of state
  // is missed on the node law's fast path, every fixed node-law bond whose state is not 1 or 2
  // (never computed, in zone 3, separated) is on the `watched` list and looked at again after
  // the loop (check_watched()).
  unsigned char *bond_state;
  int maxbond_state;
  bigint state_ncalls;    // neighbor->ncalls when bond_state was built
  int state_nbondlist;

  // The 4-zone laws' fast path (fixed or instant-set rest length, zone 1 or 2 at the last look and
  // now): the loop reads the bond's rest length, the width of its cohesion zone (relative
  // widths scaled by r0, as zones_at() makes them: the same bits) and the slopes of zones 1-2
  // from one per-bond array in bond-list order (40 contiguous bytes), and no bond store row,
  // state byte, type or per-type array (the slopes per type cost a load of the type, its scaling
  // and one more base pointer, which the compiler kept on the stack: 7 instructions per bond of
  // 82; session 8 measured a 16-byte entry {r0, z2} with the slopes per type again: 70 instead of
  // 65 instructions, and no clear gain in time). The slopes are stored negated, after z2, so that
  // cement_force_near_rest() loads the zone's own by the zone's index: one setae makes both the
  // zone and the index (72 -> 65 instructions per bond with newton_bond on; harmonic 65.3).
  // The bond's two atoms are copied here as well (40 bytes in all): the loop then follows no
  // pointer to a bondlist row (65 -> 63 instructions, 77.5 -> 74.1 with newton_bond off; in
  // time 1.15x -> 1.08x harmonic). They are those of the list when the entry was made, which is
  // whenever the list is rebuilt, by the state cache's own rule (refresh_bond_state(): a new
  // neighbor->ncalls or list length; bond_style hybrid rebuilds its sub-lists at the same steps).
  // z2 is -inf for a bond that must go through law_general() (not a 4-zone law, never
  // computed, not in zone 1 or 2 at its last look), so that r < r0 + z2 never holds: such a bond
  // goes through law_general(), which records what changes and puts it back on the fast path.
  // Built with the state cache (refresh_fast_bonds(), also after a change of coefficients: fix
  // adapt), kept up to date by law_general(); there for every bond of the list.
  struct FastBond {
    double r0;
    double w[3];    // z2, -k1, -k2: cement_force_near_rest()'s
    int i1, i2;     // bondlist[n][0], [1]: the loop reads no bondlist row on its fast path
  };
  FastBond *fast_bond;
  int maxfast_bond;
  int fast_bonds_stale;    // the coefficients changed since fast_bond was built
  void refresh_fast_bonds();
  void fast_bond_entry(int n, int type, double r0, int state)
  {
    if (!fast_bond) return;
    const bool zones = set_zones_type[type] || fast_form[type] == FAST_ZONES;
    const bool fast = zones && static_cast<unsigned>(state - 1) <= 1u;
    if (fast && !set_zones_type[type]) r0 = law[type].r0;    // fixed: the law's, as fix adapt left it
    fast_bond[n].r0 = fast ? r0 : 0.0;
    fast_bond[n].w[0] = fast ? zones_at(law[type], r0).z2 : -HUGE_VAL;
    fast_bond[n].w[CementKernel::ZONE_STOP] = fast ? -law[type].zones.k1 : 0.0;
    fast_bond[n].w[CementKernel::ZONE_COHESION] = fast ? -law[type].zones.k2 : 0.0;
  }

  std::vector<int> watched;
  void check_watched();
  void refresh_bond_state();
  void prepare_fast_paths();

  CementStateCache state_cache;    // what fix CEMENT_HISTORY sees of bond_state

  char *id_fix_dummy_history, *id_fix_bond_history;
  FixCementHistory *fix_bond_history;
  int history_deleted;    // raised by fix CEMENT_HISTORY's destructor (a user's unfix)
  CementBreaks breaks;

  void allocate();
  void check_history();
  void check_set_rest_length(int i1, int i2, int type, double r0);
  void store_state(int n, int i1, int i2, int type, double r0, int state);
  int change_state(int n, int i1, int i2, int type, double r0, int previous, int state);
  template <bool ENERGY>
  double law_general(int n, int i1, int i2, int type, double r, double &energy, int &zone);
  template <int EVFLAG, int NEWTON_BOND, int DAMPED>
  double off_fast_path(int n, double delx, double dely, double delz, double rsq, double r);
  // the dashpot (gamma > 0) along bond i1-i2: its force over r added to fbond; returns its power,
  // the part of this processor's copy
  template <int NEWTON_BOND>
  static double dashpot(double gamma, double **v, int i1, int i2, int nlocal, double delx,
                        double dely, double delz, double rsq, double r, double &fbond)
  {
    if (!(gamma > 0.0 && r > 0.0)) return 0.0;
    const double dot = delx * (v[i1][0] - v[i2][0]) + dely * (v[i1][1] - v[i2][1]) +
        delz * (v[i1][2] - v[i2][2]);
    fbond -= gamma * dot / rsq;
    // power of the dashpot, counted once over all processors as the energy is
    const double pdamp = gamma * dot * dot / rsq;
    return (NEWTON_BOND || (i1 < nlocal && i2 < nlocal)) ? pdamp : 0.5 * pdamp;
  }
  enum { NOT_A_BOND = 0, BONDED = 1, BROKEN = 2 };
  int rest_length_of(int i, int j, int type, double &r0);
  double ghost_cutoff();
};

}    // namespace LAMMPS_NS

#endif
#endif

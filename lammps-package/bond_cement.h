/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
------------------------------------------------------------------------- */

#ifdef BOND_CLASS
// clang-format off
BondStyle(cement,BondCement);
// clang-format on
#else

#ifndef LMP_BOND_CEMENT_H
#define LMP_BOND_CEMENT_H

#include "bond.h"

#include "cement_law.h"
#include "dissipation_ledger.h"

#include <vector>

namespace LAMMPS_NS {

// The breakable, instant-set cement of Luciani & Godard (1997), section 5 and Figure 10
// (SPEC 1.2). The laws themselves are CementKernel::cement_force() and cement_nodes_force()
// in kernels/cement_law.h; this class adds the per-bond rest length (instant set, kept by
// LAMMPS's FixBondHistory, extended to data files and break counts by FixCementHistory),
// irreversible breaking (bond type 0) and the break records.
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

  enum { ZONES = 0, NODES = 1 };

  // one cement law per bond type
  struct Law {
    int kind;                           // ZONES or NODES
    int relative;                       // widths (and node extensions) are fractions of r0
    int set;                            // instant set: each bond takes r0 from its own length
    double r0;                          // rest length when not set
    double gamma;                       // damping along the bond while bonded
    CementKernel::CementZones zones;    // k1 k2 k3 z2 z3 (zones.r0 unused)
    CementKernel::CementNodes nodes;
  };

  // counted on this processor: [1..4] breaks by the zone the bond came from (irreversible);
  // [5] separations (a bond reached zone 4) and [6] re-assemblies (a separated bond back in
  // zone 2 or 1: the zone-3 barrier failed), both in stateless mode
  enum { NSEPARATIONS = 5, NREASSEMBLIES = 6 };
  double nbreaks_local[7];

  // force (positive = repulsive), energy and zone of law `type` at distance r, rest length r0
  double law_force(int type, double r0, double r, double &energy, int &zone) const;
  double break_distance(int type, double r0) const;

  // the energy the damping (gamma) took out on this processor since the style was made
  CementKernel::DissipationLedger ledger;
  double dt_level;    // the ledger's timestep over update->dt (1, or the bonds' rRESPA level's)

 protected:
  template <int EVFLAG, int NEWTON_BOND, int DAMPED> void eval();
  template <bool ENERGY> double law_eval(int type, double r0, double r, double &energy, int &zone) const;
  Law *law;
  int stateless;
  double *r0_max_set;    // per type: largest rest length of a set bond at the last init

  // The inner loop's view of the laws, worked out at init. A law with a fixed rest length, 4-zone
  // or nodes in absolute widths, has a fast path where the bond is in zone 1 or 2 and its force
  // depends on r alone: r < r1 for the 4-zone law (`prepared` holds it whole), r - r0 < d_fast
  // (the node law's bonded extension) for a node law. For any other law prepared[type].r1 is -1
  // and nodes_dfast[type] -inf, so that no bond of that type takes either fast path.
  enum { FAST_NONE = 0, FAST_ZONES = 1, FAST_NODES = 2 };
  int *fast_form;
  CementKernel::CementZonesPrepared *prepared;
  double *nodes_dfast;
  int *nodes_kend;        // per fixed node law: the first node at or beyond its d_fast
  int *set_zones_type;    // per type: a 4-zone law with instant set (fast path with its own r0)
  double *gamma_of;       // per type: law[type].gamma
  int any_damped;         // some type has gamma > 0
  bool in_fast_path(int type, double r) const    // as eval() decides it, to the bit
  {
    if (r < prepared[type].r1) return true;
    return r - law[type].r0 < nodes_dfast[type];
  }

  // the 4-zone law `p` at rest length r0 (relative widths scaled), prepared for the inner loop
  static CementKernel::CementZonesPrepared zones_at(const Law &p, double r0)
  {
    CementKernel::CementZones z = p.zones;
    z.r0 = r0;
    if (p.relative) {
      z.z2 *= r0;
      z.z3 *= r0;
    }
    return CementKernel::cement_prepare(z);
  }


  // The state of each bond of the current bond list: its zone at the last evaluation that went
  // through law_general() (0 if never computed), + SEPARATED in stateless mode. A cache of
  // bondstore[n][1], rebuilt from it whenever the bond list is rebuilt; every change that must
  // outlive the list goes to the history as well (store_state()).
  //   The fast paths (a fixed-r0 law in zone 1 or 2) read no state at all: in it the force
  // depends on r alone and nothing is recorded. So that no change of state is missed, every
  // fast-law bond whose state is not 1 or 2 (never computed, in zone 3, separated) is on the
  // `watched` list and looked at again after the loop (check_watched()).
  unsigned char *bond_state;
  int maxbond_state;
  bigint state_ncalls;    // neighbor->ncalls when bond_state was built
  int state_nbondlist;
  std::vector<int> watched;
  void check_watched();
  void refresh_bond_state();
  void prepare_fast_paths();

  char *id_fix_dummy_history, *id_fix_bond_history;
  int special_update;                          // 1: a break also removes the pair from the special lists
  char *id_fix_dummy_special;
  class FixUpdateSpecialBonds *fix_update_special;
  class FixCementHistory *fix_bond_history;
  char *id_fix_store_local;
  int store_local_freq;
  class FixStoreLocal *fix_store_local;

  void allocate();
  void read_file_entry(Law &, const char *file, const char *entry);
  int parse_keywords(Law &, int narg, char **arg, int iarg, bool allow_r0, bool allow_widths);
  void check_law(const Law &, const char *type);
  void store_state(int n, int i1, int i2, int type, double r0, int state);
  int change_state(int n, int i1, int i2, int type, double r0, int previous, int state);
  template <bool ENERGY>
  double law_general(int n, int i1, int i2, int type, double r, double &energy, int &zone);
  int rest_length_of(int i, int j, int type, double &r0);
  void break_bond(int i1, int i2, int type, int from_zone);
  void add_store_local_fix();
  void init_special_update();
  double ghost_cutoff();
  void import_data_section();
  static void import_callback(int, char *, void *);
};

}    // namespace LAMMPS_NS

#endif
#endif

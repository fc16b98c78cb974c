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
#include "cement_law.h"
#include "cement_set_report.h"
#include "dissipation_ledger.h"
#include "fix_cement_history.h"

#include <cmath>
#include <string>
#include <vector>

namespace LAMMPS_NS {

using CementKernel::CementLaw;    // one bond type's law (kernels/cement_law.h)

// The breakable, instant-set cement of Luciani & Godard (1997), section 5 and Figure 10: the
// laws (kernels/cement_law.h) read and checked, the force loop with its fast paths and the
// per-bond state cache (kernels/cement_state.h). It uses, one way: cement_breaks (what a break
// does), cement_set_report (property P1 at the set) and fix CEMENT_HISTORY (the per-bond rest
// length and state, the data file sections).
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

  // for compute cement/breaks: this processor's counts (CementBreaks::count, [1..6])
  const double *break_counts() const { return breaks.count; }
  // for compute cement/selfweight: the largest pull of a bond of this type and rest length r0
  double cohesive_strength(int type, double r0) const
  {
    double reach, strength;
    CementKernel::cement_law_reach(law[type], r0, reach, strength);
    return strength;
  }

 protected:
  std::vector<CementLaw> law;    // per bond type
  int stateless;
  CementKernel::DissipationLedger ledger;    // what the damping took out on this processor
  double dt_level;    // the ledger's timestep over update->dt (1, or the bonds' rRESPA level's)

  // The inner loop's view of each type's law, worked out at init (prepare_fast_paths()). A
  // 4-zone law and a fixed node law in absolute widths have a fast path where the bond is in
  // zone 1 or 2 and its force depends on r alone: r < r0 + z2 for the 4-zone law (per bond:
  // FastBond), r - r0 < nodes_dfast (-inf for every other law) for the node law.
  enum { FAST_NONE = 0, FAST_ZONES = 1, FAST_NODES = 2 };
  std::vector<int> fast_form;
  std::vector<double> nodes_dfast;
  std::vector<int> nodes_kend;    // FAST_NODES: the first node at or beyond nodes_dfast
  std::vector<double> r0_max;     // a set law: its bonds' largest rest length at the last init
  std::vector<double> gamma_of;    // per type: law[type].gamma, 0 where unset (extract "gamma")
  int any_damped;

  // Per bond of the current bond list, rebuilt with it (refresh_bond_state(): a new build
  // counted by fix CEMENT_HISTORY; doc/CONTRIBUTING.md, "Surprises", on the fast path):
  //  - bond_state: the zone at the last evaluation (0: never), + SEPARATED in stateless mode
  //    (kernels/cement_state.h): a cache of the history's state. Every change but 1 <-> 2 goes
  //    to the history too (apply()); fix CEMENT_HISTORY copies 1 <-> 2 before atoms migrate.
  //  - bond_stored: the state the per-atom history holds, read from it at each new list (the
  //    history keeps no per-bond copy of its own).
  //  - fast_bond: all the 4-zone fast path reads: the rest length (of every bond: the history's
  //    for a set law, read at each new list, else the law's), the cohesion width (relative
  //    widths scaled as cement_law_zones() does: the same bits), the slopes of zones 1-2 negated
  //    (indexed by the zone) and the atoms. z2 = -inf sends a bond through law_general() (no
  //    4-zone law, never computed, not in zone 1 or 2), which keeps the entry up to date.
  //  - watched: fixed node-law bonds not in zone 1 or 2, looked at again after the loop
  //    (check_watched()): the node law's fast path records no change of state.
  //  - changes: what must outlive the loop (a first evaluation, a stored change of state, a
  //    break), applied after it in list order (per thread in the OPENMP form).
  using FastBond = CementKernel::CementFastBond;
  struct Change {
    int n;    // in the bond list, whose entry gives the atoms and the type
    unsigned char previous, state;
    double r0, r;
  };
  unsigned char *bond_state, *bond_stored;
  FastBond *fast_bond;
  int maxbond_state;
  int fast_bonds_stale;    // the coefficients changed since fast_bond was built
  std::vector<int> watched;
  std::vector<Change> changes;
  // emptied after use; a batch as large as the set's (every bond's first evaluation) gives its
  // memory back rather than keep it for steps that change a few bonds
  static void release_changes(std::vector<Change> &v)
  {
    if (v.capacity() > 4096) std::vector<Change>().swap(v);
    else v.clear();
  }
  CementStateCache state_cache;    // bond_state and the list it was built for

  void refresh_bond_state();
  void refresh_fast_bonds();
  void fast_bond_entry(int n, int type, double r0, int state)
  {
    const bool zones = fast_form[type] == FAST_ZONES && static_cast<unsigned>(state - 1) <= 1u;
    if (!law[type].set) r0 = law[type].r0;    // as fix adapt left it
    fast_bond[n].r0 = r0;
    fast_bond[n].w[0] = zones ? CementKernel::cement_law_zones(law[type], r0).z2 : -HUGE_VAL;
    fast_bond[n].w[CementKernel::ZONE_STOP] = zones ? -law[type].zones.k1 : 0.0;
    fast_bond[n].w[CementKernel::ZONE_COHESION] = zones ? -law[type].zones.k2 : 0.0;
  }

  // Where a pass of the loop over a range of the bond list puts the forces, the changes (in list
  // order), the dashpots' power and its tallies (Bond::ev_tally(), or a thread's in OPENMP)
  struct PassOut {
    double **f;
    std::vector<Change> *changes;
    double power;
  };
  struct PlainPass : PassOut {
    BondCement *bond;
    void tally(int i1, int i2, int nlocal, int newton, double ebond, double fbond, double dx,
               double dy, double dz)
    {
      bond->ev_tally(i1, i2, nlocal, newton, ebond, fbond, dx, dy, dz);
    }
  };
  // compute(): begin_compute(), run_pass() over (parts of) the list (bond_cement_impl.h),
  // after_passes() (the ledger, the changes in list order, the watched bonds)
  template <class Pass> void run_pass(int nfrom, int nto, Pass &pass);
  void after_passes(double power);
  bool begin_compute();
  template <int EVFLAG, int NEWTON_BOND, int DAMPED, class Pass>
  void eval(int nfrom, int nto, Pass &pass);
  template <int EVFLAG, int NEWTON_BOND, int DAMPED, class Pass>
  double off_fast_path(int n, double delx, double dely, double delz, double rsq, double r,
                       Pass &pass);
  template <int EVFLAG, int NEWTON_BOND, int DAMPED, class Pass>
  double force_tail(Pass &pass, double **f, double **v, int nlocal, int i1, int i2, double gamma,
                    double force_r, double ebond, double delx, double dely, double delz,
                    double rsq, double r);
  template <bool ENERGY>
  double law_general(int n, int i1, int i2, int type, double r, double &energy, int &zone,
                     std::vector<Change> &found);
  void apply(const Change &);
  void check_watched();
  void store_state(int n, int lo, int hi, int type, double r0, int state);

  // the dashpot along bond i1-i2: its force over r added to fbond; returns its power, counted
  // once over all processors as the energy is
  template <int NEWTON_BOND>
  static double dashpot(double gamma, double **v, int i1, int i2, int nlocal, double delx,
                        double dely, double delz, double rsq, double r, double &fbond)
  {
    if (!(gamma > 0.0 && r > 0.0)) return 0.0;
    const double dot = delx * (v[i1][0] - v[i2][0]) + dely * (v[i1][1] - v[i2][1]) +
        delz * (v[i1][2] - v[i2][2]);
    fbond -= gamma * dot / rsq;
    const double pdamp = gamma * dot * dot / rsq;
    return (NEWTON_BOND || (i1 < nlocal && i2 < nlocal)) ? pdamp : 0.5 * pdamp;
  }

  char *id_fix_dummy_history, *id_fix_bond_history;
  FixCementHistory *fix_bond_history;
  int history_deleted;    // raised by fix CEMENT_HISTORY's destructor (a user's unfix)
  CementBreaks breaks;
  CementSetReport set_report;

  void allocate();
  void init_history();
  void check_history();
  void check_break_distances();
  void prepare_fast_paths();
  void check_set_rest_length(int i1, int i2, int type, double r0);
  double rest_length(int a, int m, int type, double r);
  enum { NOT_A_BOND = 0, BONDED = 1, BROKEN = 2 };
  int rest_length_of(int i, int j, int type, double &r0);
  double ghost_cutoff();
  void measure_bonds(double *longest);
  void check_hybrid_partners(class BondHybrid *hybrid, int narg, char **arg);

  // the laws, read from bond_coeff lines (zones, nodes or a named entry of a cement file) and
  // restart files, checked by check_law() however they came: `who` begins its messages
  CementLaw parse_law(int narg, char **arg);
  void parse_rest_length(CementLaw &, const std::string &who, const char *value);
  void parse_law_keywords(CementLaw &, int narg, char **arg, int iarg, const std::string &who,
                          bool allow_r0, bool allow_widths);
  void read_file_entry(CementLaw &, const char *file, const char *entry);
  CementLaw check_law(CementLaw, const std::string &who);    // node laws finalized
  static std::string data_line(int type, const CementLaw &);    // its bond_coeff arguments
  // a restart file holds a law as values (never struct bytes; doc/bond_cement.rst, "Restart,
  // data file info"), written by write_restart()
  CementLaw read_law(FILE *, int type);
};

}    // namespace LAMMPS_NS

#endif
#endif

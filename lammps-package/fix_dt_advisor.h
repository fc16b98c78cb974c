/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(dt/advisor,FixDtAdvisor);
// clang-format on
#else

#ifndef LMP_FIX_DT_ADVISOR_H
#define LMP_FIX_DT_ADVISOR_H

#include "fix.h"

#include <vector>

namespace LAMMPS_NS {

// The largest stable timestep of a scene from its stiffnesses, dampings and masses (bonds, pairs,
// and fixes that expose a per-atom stiffness "kn" and damping "gamma_n"/"gamma_t"), a warning when the run's timestep is above it,
// and a guard that stops a run with a clear error naming the atom when a position, velocity or
// force stops being finite. See doc/fix_dt_advisor.rst and kernels/stability.h.
class FixDtAdvisor : public Fix {
 public:
  FixDtAdvisor(class LAMMPS *, int, char **);
  ~FixDtAdvisor() override;
  int setmask() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void setup(int) override;
  void end_of_step() override;
  double compute_scalar() override;
  double compute_vector(int) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

 private:
  double warn_fraction;        // warn when dt > warn_fraction * limit
  int check_every;             // guard against non-finite values every this many steps (0: never)
  int nfixes;
  char **fix_ids;              // fixes asked for a per-atom stiffness "kn"
  class NeighList *list;
  int nmax;
  double *diag, *off;          // Gershgorin rows of the stiffness (per atom, local + ghost)
  double *cdiag, *coff;        // and of the damping
  double **zvec, **yvec;       // the power iteration's vector (scaled by m^-1/2) and product
  int comm_mode;               // what the reverse communication carries: 0 the rows, 1 yvec
  double dt_limit;             // last evaluation
  double omega_max, c_max;     // the largest omega (Gershgorin) and the largest damping rate
  double zeta;                 // c_max / (2 omega_max)
  double c_gersh;              // the damping rate's Gershgorin bound (the largest c_i)
  int c_iterations;            // power iterations the damping rate took
  tagint limiting_tag;
  bigint last_eval;
  int warned_nothing;          // the warning that nothing puts a stiffness on the group was given
  bool above_limit;            // this run's timestep is above warn x the limit (guarded every step)

  // the first stiffness or frequency found not finite on this processor (reported by evaluate())
  struct NonFinite {
    int kind = 0;             // 0 none, 1 bond, 2 pair, 3 fix, 4 the sum at an atom,
                              // 5 the damping sum at an atom
    double tag1 = 0.0, tag2 = 0.0;    // atom IDs
    double type1 = 0.0, type2 = 0.0;  // bond type, pair types, or the fix's index in fix_ids
    double value = 0.0;
    double mass = 0.0;
  } nonfinite;
  void record_nonfinite(int kind, tagint a, tagint b, int t1, int t2, double value,
                        double mass = 0.0);
  void report_nonfinite();

  void evaluate();
  // one pair's dashpot of the damping matrix C: between local atom i and atom j (local or
  // ghost), on i's side only (the full list), along the line x_i - x_j (read from atom->x at each
  // product: the atoms do not move during an evaluation); the bonds' are read from the bond list
  struct DampingTerm {
    int i, j;
    double gamma;
  };
  std::vector<DampingTerm> terms;
  void damping_terms();
  void release_work();
  void add_bonds();
  void add_pairs();
  void add_fixes();
  double mass_of(int) const;
  // dashpot coefficient per bond type (index 0 unused) and per type pair ((ntypes+1)^2, times
  // 1 for the special factor), from the styles whose damping is counted; 0 elsewhere
  std::vector<double> bond_gamma, pair_gamma;
  std::vector<int> bond_isotropic;    // per bond type: a zero-length viscoelastic link (its dashpot
                                      // acts on the whole relative velocity, not along the line)
  void collect_damping();
  double damping_rate();       // largest eigenvalue of M^-1/2 C M^-1/2 (power iteration)
  void damping_product();      // yvec = C zvec (zvec on local and ghost atoms)
  void guard();
};

}    // namespace LAMMPS_NS

#endif
#endif

/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(bumper,PairBumper);
// clang-format on
#else

#ifndef LMP_PAIR_BUMPER_H
#define LMP_PAIR_BUMPER_H

#include "pair.h"
#include "bumper.h"
#include "dissipation_ledger.h"

#include <array>
#include <string>

namespace LAMMPS_NS {

// The visco-elastic bumpers between masses (paper 5.2, SPEC 1.3).
// The law itself is CementKernel::bumper_compute() in kernels/bumper.h.
class PairBumper : public Pair {
 public:
  PairBumper(class LAMMPS *);
  ~PairBumper() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  double single(int, int, int, int, double, double, double, double &) override;
  void born_matrix(int, int, int, int, double, double, double, double &, double &) override;
  void *extract(const char *, int &) override;
  void transfer_history(double *, double *, int, int) override;

  // the per-pair history of a contact with friction (fix NEIGH_HISTORY, seen from atom i of
  // the pair: CementKernel::BumperHistory, kernels/bumper.h)
  enum {
    H_XI = CementKernel::BUMPER_H_XI,
    H_STATE = CementKernel::BUMPER_H_STATE,
    H_FT = CementKernel::BUMPER_H_FT,
    H_EPREV = CementKernel::BUMPER_H_EPREV,
    NHISTORY = CementKernel::BUMPER_NHISTORY
  };
  // the fix that keeps the friction history: one frictional bumper style per run (its ID must be
  // the same in the run that reads a restart file as in the one that wrote it)
  static constexpr const char *HISTORY_ID = "NEIGH_HISTORY_BUMPER";
  // the write_restart() of the history fix (the plain one, FixBumperHistory in pair_bumper.cpp,
  // and the KOKKOS one, KOKKOS/pair_bumper_history_kokkos.h)
  void write_history_restart(class FixNeighHistory *fix, FILE *fp);
  // the extra values of single() (compute pair/local p1 ... p6): the overlap L - r, the normal
  // speed, the tangential force on i, the friction state (CementKernel::GroundState)
  enum { S_OVERLAP = 0, S_VN = 1, S_FT = 2, S_STATE = 5, NSINGLE = 6 };

 protected:
  // the coefficients of a type pair in contact, side by side (set by init_one())
  struct Param {
    double k, L, gamma;
  };
  // what a pass of the loop took out: the dashpots' power (pairs without friction) and what the
  // frictional pairs dissipated over the step, its slip part (this processor's share)
  struct LoopSums {
    double power = 0.0, contact = 0.0, slipped = 0.0;
  };
  // the plain style's tallies (the OPENMP form has one thread's)
  struct PlainTally {
    PairBumper *pair;
    void central(int i, int j, int nlocal, int newton, double e, double fpair, double dx,
                 double dy, double dz)
    {
      pair->ev_tally(i, j, nlocal, newton, e, 0.0, fpair, dx, dy, dz);
    }
    void xyz(int i, int j, int nlocal, int newton, double e, const double *fi, double dx,
             double dy, double dz)
    {
      pair->ev_tally_xyz(i, j, nlocal, newton, e, 0.0, fi[0], fi[1], fi[2], dx, dy, dz);
    }
  };
  // the loop over atoms iifrom..iito-1 of the neighbour list, compiled per case
  // (pair_bumper_impl.h); its forces in f
  template <class Tally>
  void loop(int iifrom, int iito, double **f, Tally &tally, LoopSums &sums);
  template <int MASKED, int DAMPING, int FRICTION, class Tally>
  void loop_newton(int iifrom, int iito, double **f, Tally &tally, LoopSums &sums);
  template <int EVFLAG, int NEWTON_PAIR, int MASKED, int DAMPING, int FRICTION, class Tally>
  void eval(int iifrom, int iito, double **f, Tally &tally, LoopSums &sums);
  // the ledger of a step (compute()): what the loop's passes took out
  void book(const LoopSums &sums);
  // one pair i-j in contact (rsq < L^2) of a type pair without friction (c: its parameters):
  // its force added to fi (i's sums) and to j (when this processor holds j's part), its energy
  // tallied, its dashpot's power, counted once over all processors, added to power
  template <int EVFLAG, int NEWTON_PAIR, int DAMPING, class Tally>
  inline void bump(int i, int j, const Param &c, double factor_lj, double delx, double dely,
                   double delz, double rsq, double **v, double **f, int nlocal, double fi[3],
                   double &power, Tally &tally);
  // one listed pair i-j of a type pair with friction, in contact or not
  template <int EVFLAG, int NEWTON_PAIR, class Tally>
  inline void contact_with_friction(int i, int j, int itype, int jtype, const Param &c,
                                    double Lsq_ij, double delx, double dely, double delz, double rsq,
                                    double *h, int &touch, bool dynamics, bool advance, double dt,
                                    double **v, double **f, int nlocal, double fi[3],
                                    double &contact, double &slipped, Tally &tally);
  double cut_global;
  double **k, **L, **gamma, **cut;
  double **kt, **gamma_t, **mu_s, **mu_d;    // friction; mu_s = 0: none
  int friction;    // some type pair has mu_s > 0: history requested, friction in the loop
  int damping;     // some type pair has had gamma > 0 in this run: the damped law in the loop
  class FixNeighHistory *fix_history;
  double dissip_fric;    // this processor's friction ledger (part of ledger.total), >= 0
  double **Lsq;     // L^2, the contact test of the inner loop (set by init_one())
  Param **param;    // per type pair, for the inner loop
  CementKernel::DissipationLedger ledger;    // what the dashpots took out on this processor
  double dt_level;      // the ledger's timestep over update->dt (1, or this rRESPA level's)

  // the history of a touching pair (fix NEIGH_HISTORY), from either atom's list
  const double *contact_history(int i, int j, double &sign) const;

  virtual void allocate();
  // The one check of a type pair's coefficients, wherever they come from: pair_coeff,
  // read_restart, and init_one() (fix adapt changes them and calls it through reinit()). `who`
  // names the pair and the source; `text` are the arguments as typed (k, L, gamma, cutoff), or
  // nullptr to print the values.
  void validate(const std::string &who, double k, double L, double gamma, double cut,
                char **text = nullptr);
  // both checks on the coefficients of type pair (i, j) as they stand
  void validate_pair(const std::string &who, int i, int j);
  int any_friction() const;
  // the per-pair coefficients in the order of the restart file: the bumper's (k, L, gamma,
  // cutoff), then the friction's (kt, gamma_t, mu_s, mu_d)
  enum { NBUMPER = 4, NCOEFF = 8 };
  std::array<double **, NCOEFF> coefficients() const
  {
    return {k, L, gamma, cut, kt, gamma_t, mu_s, mu_d};
  }
  // the same for the global cutoff (pair_style and read_restart)
  void validate_cutoff(const std::string &who, double rc, const char *text = nullptr);
};

}    // namespace LAMMPS_NS

#endif
#endif

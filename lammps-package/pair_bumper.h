/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(bumper,PairBumper);
// clang-format on
#else

#ifndef LMP_PAIR_BUMPER_H
#define LMP_PAIR_BUMPER_H

#include "pair.h"
#include "dissipation_ledger.h"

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

 protected:
  template <int EVFLAG, int NEWTON_PAIR> void eval();
  double cut_global;
  double **k, **L, **gamma, **cut;
  double **Lsq;    // L^2, the contact test of the inner loop (set by init_one)
  CementKernel::DissipationLedger ledger;    // what the dashpots took out on this processor
  double dt_level;      // the ledger's timestep over update->dt (1, or this rRESPA level's)

  virtual void allocate();
  // The one check of a type pair's coefficients, wherever they come from: pair_coeff,
  // read_restart, and init_one() (fix adapt changes them and calls it through reinit()). `who`
  // names the pair and the source; `text` are the arguments as typed (k, L, gamma, cutoff), or
  // nullptr to print the values.
  void validate(const std::string &who, double k, double L, double gamma, double cut,
                char **text = nullptr);
  // the same for the global cutoff (pair_style and read_restart)
  void validate_cutoff(const std::string &who, double rc, const char *text = nullptr);
};

}    // namespace LAMMPS_NS

#endif
#endif

/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#ifdef BOND_CLASS
// clang-format off
BondStyle(viscoelastic,BondViscoelastic);
// clang-format on
#else

#ifndef LMP_BOND_VISCOELASTIC_H
#define LMP_BOND_VISCOELASTIC_H

#include "bond.h"
#include "dissipation_ledger.h"
#include "viscoelastic_link.h"

#include <string>

// a function that must be inlined into a hot loop
#if defined(__GNUC__)
#define CEMENT_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define CEMENT_ALWAYS_INLINE inline
#endif

namespace LAMMPS_NS {

// The unbreakable visco-elastic links inside an atom (paper section 4, SPEC 1.1).
// The law itself is CementKernel::link_compute() in kernels/viscoelastic_link.h.
class BondViscoelastic : public Bond {
 public:
  BondViscoelastic(class LAMMPS *);
  ~BondViscoelastic() override;
  void compute(int, int) override;
  void coeff(int, char **) override;
  void init_style() override;
  double equilibrium_distance(int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_data(FILE *) override;
  double single(int, double, int, int, double &) override;
  void born_matrix(int, double, int, int, double &, double &) override;
  void *extract(const char *, int &) override;

 protected:
  double *k, *r0, *gamma;
  CementKernel::DissipationLedger ledger;    // what the dashpots took out on this processor
  double dt_level;      // the ledger's timestep over update->dt (1, or this rRESPA level's)

  void allocate();
  // the bond loop, one instantiation per flag combination; returns the dashpots' power
  template <int EVFLAG, int EFLAG, int NEWTON_BOND, int DAMPED> double eval();
  // one link of the bond list (its row: atoms and type), the loop's body, shared with the
  // OPENMP form: its force on the first atom (fi, added to f with its opposite on the second),
  // the atoms' separation (dx), its energy (if EFLAG) and the power of its dashpot (counted
  // once over the processors)
  // (always inlined: as a call it costs the damped loop 40 % more instructions)
  template <int EFLAG, int NEWTON_BOND, int DAMPED>
  CEMENT_ALWAYS_INLINE double link(const int *bond, const double *const *x, const double *const *v, double *const *f,
              int nlocal, double fi[3], double dx[3], double &ebond) const;
  // The one check of a bond type's coefficients, wherever they come from: bond_coeff,
  // read_restart, and init_style() (fix adapt changes them and calls it through reinit()).
  // `who` names the type and the source; `text` are the arguments as typed (k, r0, gamma), or
  // nullptr to print the values.
  void validate(const std::string &who, double k, double r0, double gamma, char **text = nullptr);
};

/* ---------------------------------------------------------------------- */

template <int EFLAG, int NEWTON_BOND, int DAMPED>
CEMENT_ALWAYS_INLINE double BondViscoelastic::link(const int *bond, const double *const *x, const double *const *v,
                              double *const *f, int nlocal, double fi[3], double dx[3],
                              double &ebond) const
{
  const int i1 = bond[0], i2 = bond[1], type = bond[2];
  const CementKernel::ViscoelasticLink law{k[type], r0[type], gamma[type]};
  for (int d = 0; d < 3; d++) dx[d] = x[i1][d] - x[i2][d];
  double power = 0.0;
  ebond = 0.0;
  if (DAMPED && law.gamma != 0.0) {
    double dv[3];
    for (int d = 0; d < 3; d++) dv[d] = v[i1][d] - v[i2][d];
    double pdamp;
    ebond = CementKernel::link_compute(law, dx, dv, fi, &pdamp);
    // counted once over all processors, as ev_tally() counts the energy
    if (NEWTON_BOND) power = pdamp;
    else power = 0.5 * pdamp * ((i1 < nlocal) + (i2 < nlocal));
  } else {
    CementKernel::link_spring(law, dx, fi, EFLAG ? &ebond : nullptr);
  }
  if (NEWTON_BOND || i1 < nlocal) {
    f[i1][0] += fi[0];
    f[i1][1] += fi[1];
    f[i1][2] += fi[2];
  }
  if (NEWTON_BOND || i2 < nlocal) {
    f[i2][0] -= fi[0];
    f[i2][1] -= fi[1];
    f[i2][2] -= fi[2];
  }
  return power;
}

}    // namespace LAMMPS_NS

#endif
#endif

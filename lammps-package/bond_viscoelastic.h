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

#include <string>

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
  // The one check of a bond type's coefficients, wherever they come from: bond_coeff,
  // read_restart, and init_style() (fix adapt changes them and calls it through reinit()).
  // `who` names the type and the source; `text` are the arguments as typed (k, r0, gamma), or
  // nullptr to print the values.
  void validate(const std::string &who, double k, double r0, double gamma, char **text = nullptr);
};

}    // namespace LAMMPS_NS

#endif
#endif

/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   compute cement/dissipated: the energy the damping and the friction of a
   scene have taken out, so that E_kin + E_pot + dissipated = const.
   See doc/compute_cement_dissipated.rst.
------------------------------------------------------------------------- */

#include "compute_cement_dissipated.h"

#include "hybrid_substyles.h"

#include "bond.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "modify.h"
#include "pair.h"
#include "update.h"

using namespace LAMMPS_NS;

namespace {

// this processor's ledger of a style, 0 for a style that keeps none
template <class Style> double ledger_of(Style *style, const char *name = "dissipated")
{
  if (!style) return 0.0;
  int dim = -1;
  auto *ptr = static_cast<double *>(style->extract(name, dim));
  return (ptr && dim == 0) ? *ptr : 0.0;
}

}    // namespace

/* ---------------------------------------------------------------------- */

ComputeCementDissipated::ComputeCementDissipated(LAMMPS *_lmp, int narg, char **arg) :
    Compute(_lmp, narg, arg)
{
  if (narg > 3)
    error->all(FLERR,
               "Compute cement/dissipated: unknown keyword '{}' (the command takes none: "
               "'compute ID all cement/dissipated')", arg[3]);
  // the ledgers are kept per processor, not per atom: a group would be meaningless
  if (igroup != 0)
    error->all(FLERR,
               "Compute cement/dissipated: group '{}' is not allowed, the ledger is of the whole "
               "system (use group all)", arg[1]);
  scalar_flag = vector_flag = 1;
  size_vector = 6;
  extscalar = extvector = 1;
  vector = new double[size_vector];
}

/* ---------------------------------------------------------------------- */

ComputeCementDissipated::~ComputeCementDissipated()
{
  delete[] vector;
}

/* ----------------------------------------------------------------------
   nothing to find once: the styles are looked up at each evaluation, so a
   new bond_style, pair_style or fix ground between runs is picked up
------------------------------------------------------------------------- */

void ComputeCementDissipated::init() {}

/* ----------------------------------------------------------------------
   all[0] total, all[1] bond styles, all[2] pair styles, all[3] fix ground;
   the friction's parts: all[4] of the pair styles (in all[2]), all[5] of
   fix ground (in all[3])
------------------------------------------------------------------------- */

void ComputeCementDissipated::sum(double *all)
{
  // hybrid/scaled: its scale factors are not applied to the sub-styles' ledgers
  double local[3] = {0.0, 0.0, 0.0};
  for (auto *bond : CementHybrid::bond_styles(force->bond)) local[0] += ledger_of(bond);
  for (auto *pair : CementHybrid::pair_styles(force->pair)) {
    local[1] += ledger_of(pair);
    local[2] += ledger_of(pair, "dissipated_friction");
  }

  double styles[3];
  MPI_Allreduce(local, styles, 3, MPI_DOUBLE, MPI_SUM, world);

  // fix ground keeps its own ledger, already summed over processors: friction + dashpots
  // (its output vector [5] and [6]); compute_vector() is collective, as is this compute
  double ground = 0.0, ground_friction = 0.0;
  // (fix ground and its accelerated forms: ground/omp)
  for (auto *fix : modify->get_fix_by_style("^ground"))
    if (fix->vector_flag && fix->size_vector >= 6) {
      const double fric = fix->compute_vector(4);
      ground += fric + fix->compute_vector(5);
      ground_friction += fric;
    }

  all[1] = styles[0];
  all[2] = styles[1];
  all[3] = ground;
  all[4] = styles[2];
  all[5] = ground_friction;
  all[0] = all[1] + all[2] + all[3];
}

/* ---------------------------------------------------------------------- */

double ComputeCementDissipated::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  double all[6];
  sum(all);
  scalar = all[0];
  return scalar;
}

/* ---------------------------------------------------------------------- */

void ComputeCementDissipated::compute_vector()
{
  invoked_vector = update->ntimestep;
  sum(vector);
}

/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   compute cement/breaks: how many cement bonds bond_style cement broke,
   for thermo_style and variables. See doc/compute_cement_breaks.rst.
------------------------------------------------------------------------- */

#include "compute_cement_breaks.h"

#include "bond_cement.h"
#include "hybrid_substyles.h"

#include "error.h"
#include "force.h"
#include "update.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

ComputeCementBreaks::ComputeCementBreaks(LAMMPS *_lmp, int narg, char **arg) :
    Compute(_lmp, narg, arg), bond(nullptr)
{
  if (narg != 3)
    error->all(FLERR,
               "Illegal compute cement/breaks command: expected 'compute ID group "
               "cement/breaks', got {} args",
               narg);
  scalar_flag = vector_flag = 1;
  size_vector = 6;
  extscalar = extvector = 1;
  vector = new double[size_vector];
}

/* ---------------------------------------------------------------------- */

ComputeCementBreaks::~ComputeCementBreaks()
{
  delete[] vector;
}

/* ---------------------------------------------------------------------- */

void ComputeCementBreaks::init()
{
  // bond_style cement or its accelerated forms, alone or a sub-style of bond_style hybrid
  bond = nullptr;
  for (Bond *b : CementHybrid::bond_styles(force->bond))
    if (!bond) bond = dynamic_cast<BondCement *>(b);
  if (!bond) error->all(FLERR, "Compute cement/breaks needs bond_style cement");
}

/* ---------------------------------------------------------------------- */

void ComputeCementBreaks::sum(double *all)
{
  if (!bond) init();
  MPI_Allreduce(&bond->break_counts()[1], all, 6, MPI_DOUBLE, MPI_SUM, world);
}

/* ---------------------------------------------------------------------- */

double ComputeCementBreaks::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  double all[6];
  sum(all);
  scalar = all[0] + all[1] + all[2] + all[3];
  return scalar;
}

/* ---------------------------------------------------------------------- */

void ComputeCementBreaks::compute_vector()
{
  invoked_vector = update->ntimestep;
  sum(vector);
}

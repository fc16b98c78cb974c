/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   bond_style viscoelastic: F = -k (r - r0) - gamma (v_ij . u_ij) along the
   bond, E = k (r - r0)^2 / 2; r0 = 0 is the isotropic zero-length spring
   F_i = -k (x_i - x_j) - gamma (v_i - v_j). See doc/bond_viscoelastic.rst.
------------------------------------------------------------------------- */

#include "bond_viscoelastic.h"

#include "range_checks.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neighbor.h"
#include "respa.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using CementKernel::ViscoelasticLink;

/* ---------------------------------------------------------------------- */

BondViscoelastic::BondViscoelastic(LAMMPS *_lmp) :
    Bond(_lmp), k(nullptr), r0(nullptr), gamma(nullptr),
    dt_level(1.0)
{
  born_matrix_enable = 1;
  writedata = 1;
  // as bond_style cement (its neighbor under bond_style hybrid), whose broken bonds stay in the
  // topology as type 0: LAMMPS mixes only styles with the same partial_flag
  partial_flag = 1;
}

/* ---------------------------------------------------------------------- */

BondViscoelastic::~BondViscoelastic()
{
  if (allocated && !copymode) {
    memory->destroy(setflag);
    memory->destroy(k);
    memory->destroy(r0);
    memory->destroy(gamma);
  }
}

/* ---------------------------------------------------------------------- */

void BondViscoelastic::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  // undamped links read no velocity (link_spring); looked at every call: fix adapt may change
  // gamma at any step, and the loop over the bond types is nothing beside the bonds'
  bool damped = false;
  // (only the types set here: under bond_style hybrid the others are another style's)
  for (int t = 1; t <= atom->nbondtypes; ++t) damped = damped || (setflag[t] && gamma[t] != 0.0);

  // the loop specialised as LAMMPS's OPT styles do (bond_harmonic_omp): one instantiation per
  // (tallies, energy, newton_bond, any damped type), so the per-bond work has no flag tests
  double power;    // of the dashpots, this processor's part
  const int nb = force->newton_bond;
  if (evflag) {
    if (eflag) {
      if (nb) power = damped ? eval<1, 1, 1, 1>() : eval<1, 1, 1, 0>();
      else power = damped ? eval<1, 1, 0, 1>() : eval<1, 1, 0, 0>();
    } else {
      if (nb) power = damped ? eval<1, 0, 1, 1>() : eval<1, 0, 1, 0>();
      else power = damped ? eval<1, 0, 0, 1>() : eval<1, 0, 0, 0>();
    }
  } else {
    if (nb) power = damped ? eval<0, 0, 1, 1>() : eval<0, 0, 1, 0>();
    else power = damped ? eval<0, 0, 0, 1>() : eval<0, 0, 0, 0>();
  }

  // the dissipation ledger, once per step of the dynamics (not in a minimization)
  if (update->whichflag == 1) ledger.add(power, update->setupflag ? 0.0 : update->dt * dt_level);
}

/* ----------------------------------------------------------------------
   the bonds of this processor; returns the power of their dashpots
------------------------------------------------------------------------- */

template <int EVFLAG, int EFLAG, int NEWTON_BOND, int DAMPED>
double BondViscoelastic::eval()
{
  const double *const *const x = atom->x;
  const double *const *const v = atom->v;
  double *const *const f = atom->f;
  const int *const *const bondlist = neighbor->bondlist;
  const int nbondlist = neighbor->nbondlist;
  const int nlocal = atom->nlocal;

  double dx[3], fi[3], ebond;
  double power = 0.0;
  for (int n = 0; n < nbondlist; n++) {
    power += link<EFLAG, NEWTON_BOND, DAMPED>(bondlist[n], x, v, f, nlocal, fi, dx, ebond);
    // the isotropic damping of a zero-length link is not central: tally the force vector
    if (EVFLAG)
      ev_tally_xyz(bondlist[n][0], bondlist[n][1], nlocal, NEWTON_BOND, EFLAG ? ebond : 0.0,
                   fi[0], fi[1], fi[2], dx[0], dx[1], dx[2]);
  }
  return power;
}

/* ---------------------------------------------------------------------- */

void BondViscoelastic::allocate()
{
  allocated = 1;
  const int np1 = atom->nbondtypes + 1;

  memory->create(k, np1, "bond:k");
  memory->create(r0, np1, "bond:r0");
  memory->create(gamma, np1, "bond:gamma");
  memory->create(setflag, np1, "bond:setflag");
  for (int i = 1; i < np1; i++) {
    setflag[i] = 0;
    k[i] = r0[i] = gamma[i] = 0.0;
  }
}

/* ----------------------------------------------------------------------
   bond_coeff T k r0 [gamma]
------------------------------------------------------------------------- */

void BondViscoelastic::coeff(int narg, char **arg)
{
  if (narg < 3 || narg > 4)
    error->all(FLERR, "Incorrect number of args for bond_coeff viscoelastic: expected "
               "'bond_coeff T k r0 [gamma]', got {} args", narg);
  if (!allocated) allocate();

  int ilo, ihi;
  utils::bounds(FLERR, arg[0], 1, atom->nbondtypes, ilo, ihi, error);

  const double k_one = utils::numeric(FLERR, arg[1], false, lmp);
  const double r0_one = utils::numeric(FLERR, arg[2], false, lmp);
  const double gamma_one = (narg == 4) ? utils::numeric(FLERR, arg[3], false, lmp) : 0.0;

  char *text[3] = {arg[1], arg[2], (narg == 4) ? arg[3] : (char *) "0"};
  validate(fmt::format("Bond_coeff viscoelastic {}", arg[0]), k_one, r0_one, gamma_one, text);

  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    k[i] = k_one;
    r0[i] = r0_one;
    gamma[i] = gamma_one;
    setflag[i] = 1;
    count++;
  }
  if (count == 0) error->all(FLERR, "Incorrect args for bond_coeff viscoelastic: no bond types in {}", arg[0]);
}

/* ----------------------------------------------------------------------
   the checks of bond_coeff, also for the values read from a restart file and
   those fix adapt sets: every bad value is named with its allowed range
------------------------------------------------------------------------- */

void BondViscoelastic::validate(const std::string &who, double k_one, double r0_one,
                                double gamma_one, char **text)
{
  auto shown = [&](int m, double value) {
    return text ? std::string(text[m]) : fmt::format("{}", value);
  };
  RangeCheck::finite_nonnegative(error, FLERR, who, "k", k_one, shown(0, k_one));
  RangeCheck::finite_nonnegative(error, FLERR, who, "r0", r0_one, shown(1, r0_one));
  RangeCheck::finite_nonnegative(error, FLERR, who, "gamma", gamma_one, shown(2, gamma_one));
}

/* ----------------------------------------------------------------------
   the coefficients again (fix adapt changes them and calls this through
   reinit()); damping needs the velocities of ghost atoms
------------------------------------------------------------------------- */

void BondViscoelastic::init_style()
{
  for (int i = 1; i <= atom->nbondtypes; i++)
    if (setflag[i])
      validate(fmt::format("Bond viscoelastic type {} (as changed since bond_coeff, e.g. by fix "
                           "adapt)", i),
               k[i], r0[i], gamma[i]);
  for (int i = 1; i <= atom->nbondtypes; i++)
    if (setflag[i] && gamma[i] > 0.0 && !comm->ghost_velocity)
      error->all(FLERR,
                 "Bond style viscoelastic with gamma = {} > 0 (bond type {}) needs the velocities "
                 "of ghost atoms: use 'comm_modify vel yes'", gamma[i], i);

  // with rRESPA the bonds act, and dissipate, at their own level's timestep
  dt_level = 1.0;
  if (update->whichflag == 1 && utils::strmatch(update->integrate_style, "^respa")) {
    auto *respa = dynamic_cast<Respa *>(update->integrate);
    if (respa) dt_level = respa->step[respa->level_bond] / respa->step[respa->nlevels - 1];
  }
}

/* ---------------------------------------------------------------------- */

double BondViscoelastic::equilibrium_distance(int i)
{
  return r0[i];
}

/* ---------------------------------------------------------------------- */

void BondViscoelastic::write_restart(FILE *fp)
{
  fwrite(&k[1], sizeof(double), atom->nbondtypes, fp);
  fwrite(&r0[1], sizeof(double), atom->nbondtypes, fp);
  fwrite(&gamma[1], sizeof(double), atom->nbondtypes, fp);
}

/* ---------------------------------------------------------------------- */

void BondViscoelastic::read_restart(FILE *fp)
{
  allocate();

  if (comm->me == 0) {
    utils::sfread(FLERR, &k[1], sizeof(double), atom->nbondtypes, fp, nullptr, error);
    utils::sfread(FLERR, &r0[1], sizeof(double), atom->nbondtypes, fp, nullptr, error);
    utils::sfread(FLERR, &gamma[1], sizeof(double), atom->nbondtypes, fp, nullptr, error);
  }
  MPI_Bcast(&k[1], atom->nbondtypes, MPI_DOUBLE, 0, world);
  MPI_Bcast(&r0[1], atom->nbondtypes, MPI_DOUBLE, 0, world);
  MPI_Bcast(&gamma[1], atom->nbondtypes, MPI_DOUBLE, 0, world);

  // as at bond_coeff: a damaged file must not run
  for (int i = 1; i <= atom->nbondtypes; i++) {
    validate(fmt::format("Bond viscoelastic type {} in the restart file", i), k[i], r0[i],
             gamma[i]);
    setflag[i] = 1;
  }
}

/* ----------------------------------------------------------------------
   full precision, so that a data-file round trip gives the same forces
------------------------------------------------------------------------- */

void BondViscoelastic::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->nbondtypes; i++)
    fprintf(fp, "%d %.17g %.17g %.17g\n", i, k[i], r0[i], gamma[i]);
}

/* ----------------------------------------------------------------------
   fforce is the central part of the force (F_i = fforce * dx); for a
   zero-length link with damping this is the projection of the isotropic
   damping onto the bond
------------------------------------------------------------------------- */

double BondViscoelastic::single(int type, double rsq, int i, int j, double &fforce)
{
  const ViscoelasticLink law{k[type], r0[type], gamma[type]};
  const double r = sqrt(rsq);
  fforce = 0.0;
  if (r > 0.0) {
    double vr = 0.0;
    if (law.gamma != 0.0) {
      double **x = atom->x;
      double **v = atom->v;
      double dot = 0.0;
      for (int d = 0; d < 3; d++) dot += (x[i][d] - x[j][d]) * (v[i][d] - v[j][d]);
      vr = dot / r;
    }
    fforce = CementKernel::link_force(law, r, vr) / r;
  } else if (law.r0 == 0.0) {
    fforce = -law.k;
  }
  return CementKernel::link_energy(law, r);
}

/* ---------------------------------------------------------------------- */

void BondViscoelastic::born_matrix(int type, double rsq, int, int, double &du, double &du2)
{
  du = k[type] * (sqrt(rsq) - r0[type]);
  du2 = k[type];
}

/* ---------------------------------------------------------------------- */

void *BondViscoelastic::extract(const char *str, int &dim)
{
  // this processor's part of the dissipation ledger (compute cement/dissipated sums them)
  if (strcmp(str, "dissipated") == 0) {
    dim = 0;
    return (void *) &ledger.total;
  }
  dim = 1;
  if (strcmp(str, "k") == 0) return (void *) k;
  if (strcmp(str, "r0") == 0) return (void *) r0;
  if (strcmp(str, "gamma") == 0) return (void *) gamma;
  return nullptr;
}

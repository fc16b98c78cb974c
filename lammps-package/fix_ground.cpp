/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)

   fix ground: the ground of Luciani & Godard (1997) for point masses. A
   plane (the limit of the paper's huge sphere) or the paper's hollow sphere;
   visco-elastic normal contact that never pulls; dry friction with static
   and dynamic coefficients and true sticking (a tangential spring anchored
   where contact began, per-atom history); breakable foundations (the cement
   law to an anchor in the ground). See doc/fix_ground.rst.
------------------------------------------------------------------------- */

#include "fix_ground.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "memory.h"
#include "respa.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace CementKernel;

static constexpr int NOUT = 6;    // per-step sums in step_local
static constexpr double BIG = 1.0e300;

/* ---------------------------------------------------------------------- */

FixGround::FixGround(LAMMPS *_lmp, int narg, char **arg) :
    Fix(_lmp, narg, arg), geometry(PLANE), dim(2), side_lo(1), coord(0.0), center{0.0, 0.0, 0.0},
    radius(0.0), foundation_flag(0), foundation_groupbit(0), hist(nullptr), started(0),
    dissip_fric_local(0.0), dissip_damp_local(0.0),
    nbroken_local(0.0), step_local{}, step_all{}, dissip_all{}, nbroken_all(0.0), reduced(0),
    ilevel_respa(0), dt_ground(0.0)
{
  const std::string usage =
      "fix ID group ground plane dim coord [side lo|hi] | sphere cx cy cz R  kn KN "
      "[gamma_n G] [kt KT] [gamma_t G] [mu_s MU] [mu_d MU] [foundation group k2 k3 z2 z3]";
  if (narg < 4) utils::missing_cmd_args(FLERR, "fix ground", error);

  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 8;
  global_freq = 1;
  extscalar = 1;
  extvector = 1;
  energy_global_flag = 1;
  restart_global = 1;
  restart_peratom = 1;

  // positive number (strict = require > 0) read from arg[iarg], named for the error message
  auto number = [&](int iarg, const char *name, bool strict) {
    if (iarg >= narg)
      error->all(FLERR, "Fix ground: missing value for {}; expected: {}", name, usage);
    const double value = utils::numeric(FLERR, arg[iarg], false, lmp);
    if (!std::isfinite(value) || (strict ? value <= 0.0 : value < 0.0))
      error->all(FLERR, "Fix ground: {} = {} is out of range (must be {} 0)", name, arg[iarg],
                 strict ? ">" : ">=");
    return value;
  };

  int iarg = 3;
  if (strcmp(arg[iarg], "plane") == 0) {
    geometry = PLANE;
    if (iarg + 2 >= narg) utils::missing_cmd_args(FLERR, "fix ground plane", error);
    if (strcmp(arg[iarg + 1], "x") == 0)
      dim = 0;
    else if (strcmp(arg[iarg + 1], "y") == 0)
      dim = 1;
    else if (strcmp(arg[iarg + 1], "z") == 0)
      dim = 2;
    else
      error->all(FLERR, "Fix ground: plane dimension {} must be x, y or z", arg[iarg + 1]);
    if (dim == 2 && domain->dimension == 2)
      error->all(FLERR, "Fix ground: plane z in a 2d simulation");
    coord = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
    iarg += 3;
    if (iarg < narg && strcmp(arg[iarg], "side") == 0) {
      if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "fix ground side", error);
      if (strcmp(arg[iarg + 1], "lo") == 0)
        side_lo = 1;
      else if (strcmp(arg[iarg + 1], "hi") == 0)
        side_lo = 0;
      else
        error->all(FLERR, "Fix ground: side {} must be lo or hi", arg[iarg + 1]);
      iarg += 2;
    }
  } else if (strcmp(arg[iarg], "sphere") == 0) {
    geometry = SPHERE;
    if (iarg + 4 >= narg) utils::missing_cmd_args(FLERR, "fix ground sphere", error);
    for (int d = 0; d < 3; ++d) center[d] = utils::numeric(FLERR, arg[iarg + 1 + d], false, lmp);
    radius = number(iarg + 4, "R", true);
    iarg += 5;
  } else {
    error->all(FLERR, "Fix ground: unknown geometry {}: must be plane or sphere; expected: {}",
               arg[iarg], usage);
  }

  bool have_kn = false, have_mud = false;
  while (iarg < narg) {
    const char *key = arg[iarg];
    if (strcmp(key, "kn") == 0) {
      law.kn = number(iarg + 1, "kn", true);
      have_kn = true;
      iarg += 2;
    } else if (strcmp(key, "gamma_n") == 0) {
      law.gamma_n = number(iarg + 1, "gamma_n", false);
      iarg += 2;
    } else if (strcmp(key, "kt") == 0) {
      law.kt = number(iarg + 1, "kt", false);
      iarg += 2;
    } else if (strcmp(key, "gamma_t") == 0) {
      law.gamma_t = number(iarg + 1, "gamma_t", false);
      iarg += 2;
    } else if (strcmp(key, "mu_s") == 0) {
      law.mu_s = number(iarg + 1, "mu_s", false);
      iarg += 2;
    } else if (strcmp(key, "mu_d") == 0) {
      law.mu_d = number(iarg + 1, "mu_d", false);
      have_mud = true;
      iarg += 2;
    } else if (strcmp(key, "foundation") == 0) {
      if (iarg + 5 >= narg) utils::missing_cmd_args(FLERR, "fix ground foundation", error);
      const int igroup_found = group->find(arg[iarg + 1]);
      if (igroup_found < 0)
        error->all(FLERR, "Fix ground: foundation group {} does not exist", arg[iarg + 1]);
      foundation_flag = 1;
      foundation_groupbit = group->bitmask[igroup_found];
      cement.r0 = 0.0;
      cement.k1 = 0.0;
      cement.k2 = number(iarg + 2, "foundation k2", false);
      cement.k3 = number(iarg + 3, "foundation k3", false);
      cement.z2 = number(iarg + 4, "foundation z2", true);
      cement.z3 = number(iarg + 5, "foundation z3", false);
      iarg += 6;
    } else {
      error->all(FLERR, "Fix ground: unknown keyword {}; expected: {}", key, usage);
    }
  }
  if (!have_kn) error->all(FLERR, "Fix ground: the keyword kn is required; expected: {}", usage);
  if (!have_mud) law.mu_d = law.mu_s;
  if (law.mu_d > law.mu_s)
    error->all(FLERR,
               "Fix ground: mu_d = {} exceeds mu_s = {}: dynamic friction must not exceed static",
               law.mu_d, law.mu_s);
  if (law.mu_s > 0.0 && law.kt == 0.0)
    error->all(FLERR, "Fix ground: mu_s = {} > 0 needs kt > 0 (the sticking spring)", law.mu_s);
  if (geometry == PLANE && domain->periodicity[dim])
    error->all(FLERR,
               "Fix ground: plane {} lies across a periodic dimension; "
               "use a non-periodic boundary (f, s or m) along {}",
               arg[4], arg[4]);

  // per-atom history; foundations anchor where their atom is now
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; ++i) {
    set_arrays(i);
    if (foundation_flag && (atom->mask[i] & groupbit) && (atom->mask[i] & foundation_groupbit)) {
      domain->unmap(atom->x[i], atom->image[i], &hist[i][AN0]);
      hist[i][FOUND] = FOUND_HOLD;
    }
  }
}

/* ---------------------------------------------------------------------- */

FixGround::~FixGround()
{
  if (copymode) return;
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(hist);
}

/* ---------------------------------------------------------------------- */

int FixGround::setmask()
{
  int mask = 0;
  mask |= POST_FORCE;
  mask |= POST_FORCE_RESPA;
  mask |= MIN_POST_FORCE;
  return mask;
}

/* ---------------------------------------------------------------------- */

void FixGround::init()
{
  if (geometry == PLANE && domain->periodicity[dim])
    error->all(FLERR,
               "Fix ground: plane lies across a periodic dimension ({}); use a non-periodic "
               "boundary along it",
               "xyz"[dim]);
  // with r-RESPA the ground, a stiff contact, acts at the innermost level with its timestep:
  // its dashpots then see the same half-step velocity as with velocity-Verlet
  ilevel_respa = 0;
  dt_ground = update->dt;
  if (utils::strmatch(update->integrate_style, "^respa"))
    dt_ground = (dynamic_cast<Respa *>(update->integrate))->step[ilevel_respa];

  // the stiffest spring on the lightest mass of the group: velocity-Verlet needs dt < 2/omega
  double mlocal = BIG, mmin;
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->mask[i] & groupbit)
      mlocal = std::min(mlocal, atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]]);
  MPI_Allreduce(&mlocal, &mmin, 1, MPI_DOUBLE, MPI_MIN, world);
  const double kmax = std::max(std::max(law.kn, law.kt), foundation_flag ? cement.k2 : 0.0);
  if (mmin < BIG && mmin > 0.0 && comm->me == 0) {
    const double limit = ground_dt_limit(kmax, mmin);
    if (dt_ground > limit)
      error->warning(FLERR,
                     "Fix ground: timestep {:.6g} exceeds the stability limit 2/sqrt(k/m) = {:.6g} "
                     "of a ground spring k = {:.6g} on the lightest mass m = {:.6g}",
                     dt_ground, limit, kmax, mmin);
  }
}

/* ---------------------------------------------------------------------- */

void FixGround::setup(int vflag)
{
  if (!started) warn_inside();
  if (utils::strmatch(update->integrate_style, "^verlet")) {
    post_force(vflag);
  } else {
    auto *respa = dynamic_cast<Respa *>(update->integrate);
    respa->copy_flevel_f(ilevel_respa);
    post_force_respa(vflag, ilevel_respa, 0);
    respa->copy_f_flevel(ilevel_respa);
  }
  started = 1;
}

/* ---------------------------------------------------------------------- */

void FixGround::min_setup(int /*vflag*/)
{
  if (!started) warn_inside();
  ground_forces(true);
  started = 1;
}

/* ---------------------------------------------------------------------- */

void FixGround::post_force(int /*vflag*/)
{
  ground_forces(update->setupflag != 0);
}

/* ---------------------------------------------------------------------- */

void FixGround::post_force_respa(int vflag, int ilevel, int /*iloop*/)
{
  if (ilevel == ilevel_respa) post_force(vflag);
}

/* ---------------------------------------------------------------------- */

void FixGround::min_post_force(int /*vflag*/)
{
  // velocities mean nothing to a minimizer: the friction history is frozen, the ledger idle
  ground_forces(true);
}

/* ----------------------------------------------------------------------
   contact, friction and foundation forces. At the set-up of a run the force
   comes from the stored history, which is not advanced (as fix wall/gran).
   The ledger: the work of the force applied, by the trapezoidal rule over the
   step (what velocity-Verlet conserves: x moves by v dt with v the half-step
   velocity seen here), minus the change of the elastic energy, is what the
   contacts dissipated; the dashpots' part is integrated from their power.
------------------------------------------------------------------------- */

void FixGround::ground_forces(bool setup)
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  int *mask = atom->mask;
  imageint *image = atom->image;
  const int nlocal = atom->nlocal;
  const double dt = dt_ground;

  for (double &s : step_local) s = 0.0;
  reduced = 0;

  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    double *h = hist[i];

    double n[3];
    const double delta = (geometry == PLANE) ? ground_plane(x[i], dim, coord, side_lo, n)
                                             : ground_sphere(x[i], center, radius, n);
    int state = static_cast<int>(h[STATE]);
    GroundForce gf;
    ground_contact(law, delta, n, v[i], dt, !setup, &h[XI0], state, gf);
    if (!setup) h[STATE] = state;

    double fc[3] = {gf.f[0], gf.f[1], gf.f[2]};
    double energy = gf.energy;
    if (gf.state != GROUND_FREE) {
      step_local[0] += 1.0;
      if (gf.state == GROUND_STICK) step_local[1] += 1.0;
      step_local[2] += gf.fn;
      step_local[3] += gf.ft;
    }

    if (h[FOUND] == FOUND_HOLD) {
      double xu[3];
      domain->unmap(x[i], image[i], xu);
      const double dx[3] = {xu[0] - h[AN0], xu[1] - h[AN1], xu[2] - h[AN2]};
      const double r = std::sqrt(dot3(dx, dx));
      double ecem;
      int zone;
      const double fr = cement_force(cement, r, ecem, zone);
      if (zone == ZONE_FREE) {
        h[FOUND] = FOUND_BROKEN;    // for ever
        nbroken_local += 1.0;
      } else {
        if (r > 0.0)
          for (int d = 0; d < 3; ++d) fc[d] += fr * dx[d] / r;
        energy += ecem;
        step_local[5] += 1.0;
      }
    }

    for (int d = 0; d < 3; ++d) f[i][d] += fc[d];
    step_local[4] += energy;

    if (!setup) {
      const double work = 0.5 * dt *
          ((h[FC0] + fc[0]) * v[i][0] + (h[FC1] + fc[1]) * v[i][1] + (h[FC2] + fc[2]) * v[i][2]);
      const double dtotal = -work - (energy - h[EPREV]);
      const double ddamp = gf.pdamp * dt;
      dissip_damp_local += ddamp;
      dissip_fric_local += dtotal - ddamp;
    }
    h[FC0] = fc[0];
    h[FC1] = fc[1];
    h[FC2] = fc[2];
    h[EPREV] = energy;
  }
}

/* ----------------------------------------------------------------------
   atoms of the group inside the ground when the fix starts
------------------------------------------------------------------------- */

void FixGround::warn_inside()
{
  double **x = atom->x;
  int *mask = atom->mask;
  double inside = 0.0, deepest = 0.0;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    double n[3];
    const double delta = (geometry == PLANE) ? ground_plane(x[i], dim, coord, side_lo, n)
                                             : ground_sphere(x[i], center, radius, n);
    if (delta > 0.0) {
      inside += 1.0;
      deepest = std::max(deepest, delta);
    }
  }
  double all[2], local[2] = {inside, -deepest};
  MPI_Allreduce(&local[0], &all[0], 1, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&local[1], &all[1], 1, MPI_DOUBLE, MPI_MIN, world);
  if (all[0] > 0.0 && comm->me == 0)
    error->warning(FLERR,
                   "Fix ground: {} atoms of group {} start inside the ground (deepest by {:.6g}, "
                   "normal force up to {:.6g}): they will be pushed out",
                   static_cast<bigint>(all[0]), group->names[igroup], -all[1], -all[1] * law.kn);
}

/* ---------------------------------------------------------------------- */

void FixGround::reduce_output()
{
  if (reduced) return;
  MPI_Allreduce(step_local, step_all, NOUT, MPI_DOUBLE, MPI_SUM, world);
  const double local[3] = {dissip_fric_local, dissip_damp_local, nbroken_local};
  double all[3];
  MPI_Allreduce(local, all, 3, MPI_DOUBLE, MPI_SUM, world);
  dissip_all[0] = all[0];
  dissip_all[1] = all[1];
  nbroken_all = all[2];
  reduced = 1;
}

/* ----------------------------------------------------------------------
   elastic energy of the contacts and foundations
------------------------------------------------------------------------- */

double FixGround::compute_scalar()
{
  reduce_output();
  return step_all[4];
}

/* ---------------------------------------------------------------------- */

double FixGround::compute_vector(int n)
{
  reduce_output();
  switch (n) {
    case 0:
      return step_all[0];    // atoms in contact
    case 1:
      return step_all[1];    // sticking
    case 2:
      return step_all[2];    // sum Fn
    case 3:
      return step_all[3];    // sum |Ft|
    case 4:
      return dissip_all[0];    // dissipated by friction
    case 5:
      return dissip_all[1];    // dissipated by the dashpots
    case 6:
      return nbroken_all;    // foundations broken
    case 7:
      return step_all[5];    // foundations holding
    default:
      return 0.0;
  }
}

/* ----------------------------------------------------------------------
   global state: started flag, ledgers, broken count
------------------------------------------------------------------------- */

void FixGround::write_restart(FILE *fp)
{
  reduced = 0;
  reduce_output();
  double list[4] = {static_cast<double>(started), dissip_all[0], dissip_all[1], nbroken_all};
  if (comm->me == 0) {
    int size = 4 * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 4, fp);
  }
}

/* ---------------------------------------------------------------------- */

void FixGround::restart(char *buf)
{
  auto *list = reinterpret_cast<double *>(buf);
  started = static_cast<int>(list[0]);
  // the totals live on rank 0; the others start from 0
  dissip_fric_local = (comm->me == 0) ? list[1] : 0.0;
  dissip_damp_local = (comm->me == 0) ? list[2] : 0.0;
  nbroken_local = (comm->me == 0) ? list[3] : 0.0;
  reduced = 0;
}

/* ---------------------------------------------------------------------- */

double FixGround::memory_usage()
{
  return static_cast<double>(atom->nmax) * NHIST * sizeof(double);
}

/* ---------------------------------------------------------------------- */

void FixGround::grow_arrays(int nmax)
{
  memory->grow(hist, nmax, NHIST, "fix_ground:hist");
}

/* ---------------------------------------------------------------------- */

void FixGround::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int k = 0; k < NHIST; ++k) hist[j][k] = hist[i][k];
}

/* ----------------------------------------------------------------------
   a new atom (create_atoms, fix deposit, ...): no contact, no foundation
------------------------------------------------------------------------- */

void FixGround::set_arrays(int i)
{
  for (int k = 0; k < NHIST; ++k) hist[i][k] = 0.0;
}

/* ---------------------------------------------------------------------- */

int FixGround::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < NHIST; ++k) buf[k] = hist[i][k];
  return NHIST;
}

/* ---------------------------------------------------------------------- */

int FixGround::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < NHIST; ++k) hist[nlocal][k] = buf[k];
  return NHIST;
}

/* ---------------------------------------------------------------------- */

int FixGround::pack_restart(int i, double *buf)
{
  // buf[0] is the count, as the other fixes expect
  buf[0] = NHIST + 1;
  for (int k = 0; k < NHIST; ++k) buf[k + 1] = hist[i][k];
  return NHIST + 1;
}

/* ---------------------------------------------------------------------- */

void FixGround::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; ++i) m += static_cast<int>(extra[nlocal][m]);
  m++;
  for (int k = 0; k < NHIST; ++k) hist[nlocal][k] = extra[nlocal][m++];
}

/* ---------------------------------------------------------------------- */

int FixGround::size_restart(int /*nlocal*/)
{
  return NHIST + 1;
}

/* ---------------------------------------------------------------------- */

int FixGround::maxsize_restart()
{
  return NHIST + 1;
}

/* ----------------------------------------------------------------------
   the contact coefficients, e.g. for fix dt/advisor ("kn", "kt") and fix adapt
------------------------------------------------------------------------- */

void *FixGround::extract(const char *str, int &dim)
{
  dim = 0;
  if (strcmp(str, "kn") == 0) return (void *) &law.kn;
  if (strcmp(str, "kt") == 0) return (void *) &law.kt;
  if (strcmp(str, "gamma_n") == 0) return (void *) &law.gamma_n;
  if (strcmp(str, "gamma_t") == 0) return (void *) &law.gamma_t;
  return nullptr;
}

/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   fix ground: the ground of Luciani & Godard (1997) for point masses. A
   plane (the limit of the paper's huge sphere) or the paper's hollow sphere;
   visco-elastic normal contact that never pulls; dry friction with static
   and dynamic coefficients and true sticking (a tangential spring anchored
   where contact began, per-atom history); breakable foundations (the cement
   law to an anchor in the ground). See doc/fix_ground.rst.
------------------------------------------------------------------------- */

#include "fix_ground.h"

#include "range_checks.h"
#include "contact_friction.h"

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

// the global restart record: a tag that the record of the first version of the fix (4 values:
// started, the two ledgers, the broken count) cannot begin with, a version, then the values below
static constexpr double RESTART_TAG = -46368.0;
static constexpr double RESTART_VERSION = 2.0;
enum {
  R_TAG, R_VERSION, R_STARTED, R_FRIC, R_DAMP, R_BROKEN, R_GEOMETRY, R_DIM, R_SIDE, R_COORD,
  R_CX, R_CY, R_CZ, R_RADIUS, R_FOUNDATION, R_FGROUP, R_HOLDING, R_SIZE
};

static bool is_count(double x)
{
  return std::isfinite(x) && x >= 0.0 && x == std::floor(x);
}

/* ---------------------------------------------------------------------- */

FixGround::FixGround(LAMMPS *_lmp, int narg, char **arg) :
    Fix(_lmp, narg, arg), geometry(PLANE), dim(2), side_lo(1), coord(0.0), center{0.0, 0.0, 0.0},
    radius(0.0), foundation_flag(0), foundation_groupbit(0), foundation_igroup(-1),
    foundation_check_pending(0), anchor_after_restart(0), restart_nhist(NHIST),
    restart_bad_local(0.0), restart_bad_tag(0), restart_lost_local(0.0), row(nullptr),
    pool(nullptr), maxrows(0), nmax_row(0),
    started(0),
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
  // atoms made after the fix (create_atoms, read_data add) start with an empty history: without
  // it their rows are whatever memory->grow left there, and a restart file carries that
  create_attribute = 1;
  maxexchange = NHIST + 1;    // pack_exchange(): a count, then the history if the atom has one

  // positive number (strict = require > 0) read from arg[iarg], named for the error message
  auto number = [&](int iarg, const char *name, bool strict) {
    if (iarg >= narg)
      error->all(FLERR, "Fix ground: keyword '{}' needs a value; expected: {}", name, usage);
    const double value = utils::numeric(FLERR, arg[iarg], false, lmp);
    check_range(name, value, arg[iarg], strict);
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

  bool have_kn = false;
  CementContact::FrictionArgs friction;    // the keywords of pair_coeff bumper's friction
  while (iarg < narg) {
    const char *key = arg[iarg];
    if (strcmp(key, "kn") == 0) {
      law.kn = number(iarg + 1, "kn", true);
      have_kn = true;
      iarg += 2;
    } else if (strcmp(key, "gamma_n") == 0) {
      law.gamma_n = number(iarg + 1, "gamma_n", false);
      iarg += 2;
    } else if (CementContact::friction_keyword(key) >= 0) {
      iarg = CementContact::read_friction_keyword(lmp, "Fix ground", narg, arg, iarg, friction);
    } else if (strcmp(key, "foundation") == 0) {
      if (iarg + 5 >= narg) utils::missing_cmd_args(FLERR, "fix ground foundation", error);
      const int igroup_found = group->find(arg[iarg + 1]);
      if (igroup_found < 0)
        error->all(FLERR, "Fix ground: foundation group {} does not exist", arg[iarg + 1]);
      foundation_flag = 1;
      foundation_igroup = igroup_found;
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
  CementContact::finish_friction(error, "Fix ground", friction);
  law.kt = friction.value[CementContact::KT];
  law.gamma_t = friction.value[CementContact::GAMMA_T];
  law.mu_s = friction.value[CementContact::MU_S];
  law.mu_d = friction.value[CementContact::MU_D];
  check_foundation_law();
  if (geometry == PLANE && domain->periodicity[dim])
    error->all(FLERR,
               "Fix ground: plane {} lies across a periodic dimension; "
               "use a non-periodic boundary (f, s or m) along {}",
               arg[4], arg[4]);

  // a foundation acts on the atoms of the fix group only: a foundation group that reaches
  // beyond it, or has none of its atoms, is a mistake
  if (foundation_flag) {
    bigint outside_local = 0, inside_local = 0, outside = 0, inside = 0;
    for (int i = 0; i < atom->nlocal; ++i)
      if (atom->mask[i] & foundation_groupbit) {
        if (atom->mask[i] & groupbit) ++inside_local;
        else ++outside_local;
      }
    MPI_Allreduce(&outside_local, &outside, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    MPI_Allreduce(&inside_local, &inside, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    if (outside > 0)
      error->all(FLERR,
                 "Fix ground: {} atoms of the foundation group {} are not in the fix group {}: a "
                 "foundation binds atoms of the fix group only (use a foundation group inside {})",
                 outside, group->names[foundation_igroup], group->names[igroup],
                 group->names[igroup]);
    if (inside == 0)
      error->all(FLERR, "Fix ground: the foundation group {} has no atoms: nothing to bind",
                 group->names[foundation_igroup]);
    foundation_check_pending = 1;
  }

  // per-atom history; foundations anchor where their atom is now (a restart file's history,
  // read after this, replaces it)
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; ++i) {
    set_arrays(i);
    if (foundation_flag && (atom->mask[i] & groupbit) && (atom->mask[i] & foundation_groupbit)) {
      double *h = take_row(i);
      domain->unmap(atom->x[i], atom->image[i], &h[AN0]);
      h[FOUND] = FOUND_HOLD;
    }
  }
}

/* ----------------------------------------------------------------------
   the one range check of a number, with the package's message (range_checks.h):
   finite and > 0 (strict) or >= 0; where = nullptr for the command, else the
   source of the value
------------------------------------------------------------------------- */

void FixGround::check_range(const char *name, double value, const char *text, bool strict,
                            const char *where)
{
  const std::string who =
      where ? fmt::format("Fix ground {} ({})", id, where) : std::string("Fix ground");
  const std::string shown = text ? std::string(text) : fmt::format("{}", value);
  if (strict) RangeCheck::finite_positive(error, FLERR, who, name, value, shown);
  else RangeCheck::finite_nonnegative(error, FLERR, who, name, value, shown);
}

/* ----------------------------------------------------------------------
   the foundations' law as a whole: the derived quantities that must stay
   finite (the friction is checked where it is read: contact_friction.h)
------------------------------------------------------------------------- */

void FixGround::check_foundation_law()
{
  if (foundation_flag) {
    // the strength k2 z2 / 2, the energies k2 z2^2 / 4 and k3 z3^2 / 4, the reach z2 + z3
    const double strength = 0.5 * cement.k2 * cement.z2;
    const double e2 = 0.25 * cement.k2 * cement.z2 * cement.z2;
    const double e3 = 0.25 * cement.k3 * cement.z3 * cement.z3;
    const double reach = cement.z2 + cement.z3;
    if (!std::isfinite(strength) || !std::isfinite(e2) || !std::isfinite(e3) ||
        !std::isfinite(reach))
      error->all(FLERR,
                 "Fix ground: foundation k2 = {:g}, k3 = {:g}, z2 = {:g}, z3 = {:g} overflow: the "
                 "strength k2 z2 / 2 = {:g}, the energies k2 z2^2 / 4 = {:g}, k3 z3^2 / 4 = {:g} "
                 "and the reach z2 + z3 = {:g} must be finite numbers",
                 cement.k2, cement.k3, cement.z2, cement.z3, strength, e2, e3, reach);
  }
}

/* ----------------------------------------------------------------------
   the ground as the command gives it, for messages
------------------------------------------------------------------------- */

void FixGround::describe_geometry(std::string &out) const
{
  if (geometry == PLANE)
    out = fmt::format("plane {} {} side {}", "xyz"[dim], coord, side_lo ? "lo" : "hi");
  else
    out = fmt::format("sphere {} {} {} {}", center[0], center[1], center[2], radius);
}

/* ---------------------------------------------------------------------- */

FixGround::~FixGround()
{
  if (copymode) return;
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(row);
  memory->destroy(pool);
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
  collect_rows();

  // what the restart file gave each atom (read one atom at a time, reported together here)
  double bad = 0.0;
  MPI_Allreduce(&restart_bad_local, &bad, 1, MPI_DOUBLE, MPI_SUM, world);
  if (bad > 0.0) {
    tagint mine = (restart_bad_local > 0.0) ? restart_bad_tag : MAXTAGINT, first = 0;
    MPI_Allreduce(&mine, &first, 1, MPI_LMP_TAGINT, MPI_MIN, world);
    error->all(FLERR,
               "Fix ground {}: the restart file holds a corrupt ground history for {} atoms "
               "(first: atom {}): a non-finite value, a contact state not 0, 1 or 2, or a "
               "foundation state not 0, 1 or 2; the file is damaged", id,
               static_cast<bigint>(bad), first);
  }
  double lost = 0.0;
  MPI_Allreduce(&restart_lost_local, &lost, 1, MPI_DOUBLE, MPI_SUM, world);
  if (lost > 0.0)
    error->all(FLERR,
               "Fix ground {}: the restart file holds {} holding foundations, this command has no "
               "'foundation' keyword: they would be lost (add the foundation keyword with the "
               "group of the restart file to keep them)", id, static_cast<bigint>(lost));
  if (foundation_check_pending) {
    check_foundations();
    foundation_check_pending = 0;
  }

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
  if (mmin < BIG && mmin > 0.0 && !(std::isfinite(kmax / mmin) && kmax / mmin > 0.0))
    error->all(FLERR,
               "Fix ground: the stiffest ground spring k = {} on the lightest mass m = {} gives "
               "k/m = {}, not a finite positive number: no timestep can integrate it (use a "
               "smaller stiffness or larger masses)", kmax, mmin, kmax / mmin);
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
   comes from the stored history and state, which are not advanced (as fix
   wall/gran). The ledger (kernels/contact_ledger.h, as pair_style bumper's
   with friction): the work of the force applied, by the trapezoidal rule over
   the step, minus the change of the elastic energy (contact and foundation),
   is what the contacts dissipated; the sliders' part (the kernel's slip work,
   >= 0) is the friction, the rest the dashpots'.
------------------------------------------------------------------------- */

void FixGround::ground_forces(bool setup)
{
  assign_rows();
  RangeSums sums;
  ground_range(setup, 0, atom->nlocal, sums);
  book(sums);
}

/* ---------------------------------------------------------------------- */

void FixGround::book(const RangeSums &sums)
{
  for (int m = 0; m < NOUT; ++m) step_local[m] = sums.step[m];
  reduced = 0;
  dissip_fric_local += sums.fric;
  dissip_damp_local += sums.damp;
  nbroken_local += sums.nbroken;
}

/* ---------------------------------------------------------------------- */

void FixGround::ground_range(bool setup, int ifrom, int ito, RangeSums &sums)
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  int *mask = atom->mask;
  imageint *image = atom->image;
  const double dt = dt_ground;
  const CementZonesPrepared found_law = cement_prepare(cement);

  for (int i = ifrom; i < ito; ++i) {
    if (!(mask[i] & groupbit) || row[i] < 0) continue;
    double *h = pool[row[i]];
    // the same skip as below, tested first and cheaply on a plane: the stored state, contact
    // force and energy (adjacent columns) all zero bits, no foundation, the penetration without
    // its normal (a stored -0.0 goes through the kernel, which gives the same zeros, and is +0.0
    // after it)
    if (geometry == PLANE && h[FOUND] != FOUND_HOLD && zero_bits(&h[STATE])) {
      const double d = side_lo ? coord - x[i][dim] : x[i][dim] - coord;    // ground_plane()'s
      if (!(d > 0.0)) continue;
    }

    double n[3];
    const double delta = (geometry == PLANE) ? ground_plane(x[i], dim, coord, side_lo, n)
                                             : ground_sphere(x[i], center, radius, n);
    // a mass above the ground that was above it at the last step too, with no foundation: no
    // force, no energy, no work, nothing to store (the kernel would return GROUND_FREE and zeros
    // with xi already zero, the ledger would add 0): skipped. Most masses of a scene are there at
    // most steps
    if (!(delta > 0.0) && h[STATE] == GROUND_FREE && h[FOUND] != FOUND_HOLD && h[EPREV] == 0.0 &&
        h[FC0] == 0.0 && h[FC1] == 0.0 && h[FC2] == 0.0)
      continue;
    double xu[3], fc[3];
    const bool holding = (h[FOUND] == FOUND_HOLD);
    if (holding) domain->unmap(x[i], image[i], xu);
    ground_mass_step(law, found_law, delta, n, v[i], holding ? xu : nullptr, dt, setup, h, fc,
                     sums);
    for (int d = 0; d < 3; ++d) f[i][d] += fc[d];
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
  if (all[0] > 0.0 && !std::isfinite(-all[1] * law.kn))
    error->all(FLERR,
               "Fix ground: {} atoms of group {} start inside the ground, the deepest by {:.6g}: "
               "its normal force kn delta = {:.6g} is not a finite number (is the ground where "
               "it should be?)", static_cast<bigint>(all[0]), group->names[igroup], -all[1],
               -all[1] * law.kn);
  if (all[0] > 0.0 && comm->me == 0)
    error->warning(FLERR,
                   "Fix ground: {} atoms of group {} start inside the ground (deepest by {:.6g}, "
                   "normal force up to {:.6g}): they will be pushed out",
                   static_cast<bigint>(all[0]), group->names[igroup], -all[1], -all[1] * law.kn);
}

/* ----------------------------------------------------------------------
   foundations anchored away from the ground: a foundation is cement to the
   ground, an anchor farther than the cohesion width z2 from it binds its atom
   to a point in the air. None touching is an error, some a warning.
------------------------------------------------------------------------- */

void FixGround::check_foundations()
{
  double count_local[2] = {0.0, 0.0}, count[2];    // anchored, of which away from the ground
  double far_local[2] = {0.0, BIG}, far[2];        // farthest away, nearest (as -nearest)
  for (int i = 0; i < atom->nlocal; ++i) {
    const double *h = history(i);
    if (!(atom->mask[i] & groupbit) || h[FOUND] != FOUND_HOLD) continue;
    double a[3] = {h[AN0], h[AN1], h[AN2]}, n[3];
    domain->remap(a);
    const double delta = (geometry == PLANE) ? ground_plane(a, dim, coord, side_lo, n)
                                             : ground_sphere(a, center, radius, n);
    const double away = -delta;    // distance from the ground, > 0 outside it
    count_local[0] += 1.0;
    if (away > cement.z2) {
      count_local[1] += 1.0;
      far_local[0] = std::max(far_local[0], away);
    }
    far_local[1] = std::min(far_local[1], away);
  }
  MPI_Allreduce(count_local, count, 2, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&far_local[0], &far[0], 1, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(&far_local[1], &far[1], 1, MPI_DOUBLE, MPI_MIN, world);
  if (count[1] == 0.0) return;
  const std::string fgroup = group->names[foundation_igroup];
  if (count[1] == count[0])
    error->all(FLERR,
               "Fix ground: none of the {} anchored atoms of the foundation group {} touches the "
               "ground: the nearest is {:.6g} from it, farther than the cohesion width z2 = {:.6g} "
               "(a foundation binds an atom within z2 of the ground; place the atoms on the "
               "ground first)", static_cast<bigint>(count[0]), fgroup, far[1], cement.z2);
  if (comm->me == 0)
    error->warning(FLERR,
                   "Fix ground: {} of the {} atoms of the foundation group {} do not touch the "
                   "ground (up to {:.6g} from it, farther than the cohesion width z2 = {:.6g}): "
                   "their foundations bind them to where they are, not to the ground",
                   static_cast<bigint>(count[1]), static_cast<bigint>(count[0]), fgroup, far[0],
                   cement.z2);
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
   global state: started flag, ledgers, broken count, and the ground and
   foundations the history belongs to (checked against the command that
   reads it back)
------------------------------------------------------------------------- */

void FixGround::write_restart(FILE *fp)
{
  reduced = 0;
  reduce_output();
  double holding_local = 0.0, holding = 0.0;
  for (int i = 0; i < atom->nlocal; ++i)
    if ((atom->mask[i] & groupbit) && history(i)[FOUND] == FOUND_HOLD) holding_local += 1.0;
  MPI_Allreduce(&holding_local, &holding, 1, MPI_DOUBLE, MPI_SUM, world);

  double list[R_SIZE];
  list[R_TAG] = RESTART_TAG;
  list[R_VERSION] = RESTART_VERSION;
  list[R_STARTED] = started;
  list[R_FRIC] = dissip_all[0];
  list[R_DAMP] = dissip_all[1];
  list[R_BROKEN] = nbroken_all;
  list[R_GEOMETRY] = geometry;
  list[R_DIM] = dim;
  list[R_SIDE] = side_lo;
  list[R_COORD] = coord;
  list[R_CX] = center[0];
  list[R_CY] = center[1];
  list[R_CZ] = center[2];
  list[R_RADIUS] = radius;
  list[R_FOUNDATION] = foundation_flag;
  list[R_FGROUP] = foundation_igroup;
  list[R_HOLDING] = holding;
  if (comm->me == 0) {
    int size = R_SIZE * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), R_SIZE, fp);
  }
}

/* ----------------------------------------------------------------------
   the values are checked as the command's are; the ground must be the one
   the history was made on, and foundations in the file must be asked for
------------------------------------------------------------------------- */

void FixGround::restart(char *buf)
{
  auto *list = reinterpret_cast<double *>(buf);
  const char *where = "read from the restart file";
  auto corrupt = [&](const char *what, double value) {
    error->all(FLERR,
               "Fix ground {} ({}): corrupt {} = {}: the file is damaged or was not written by "
               "fix ground", id, where, what, value);
  };

  double started_in, fric, damp, broken;
  if (list[R_TAG] != RESTART_TAG) {
    // the record of the first version (started, the two ledgers, the broken count): no ground
    // to check
    started_in = list[0];
    fric = list[1];
    damp = list[2];
    broken = list[3];
    restart_nhist = NHIST_V1;
    // foundations asked for: atoms of the group that the file has not anchored are anchored now
    anchor_after_restart = foundation_flag ? 1 : 0;
    if (comm->me == 0)
      error->warning(FLERR,
                     "Fix ground {}: the restart file was written by an earlier fix ground that "
                     "did not save its ground and foundations: they cannot be checked against "
                     "this command", id);
  } else {
    if (list[R_VERSION] != RESTART_VERSION) corrupt("version", list[R_VERSION]);
    started_in = list[R_STARTED];
    fric = list[R_FRIC];
    damp = list[R_DAMP];
    broken = list[R_BROKEN];
    restart_nhist = NHIST;

    // the ground: checked as the command checks it, then against this command's
    const double geom = list[R_GEOMETRY], dim_in = list[R_DIM], side_in = list[R_SIDE];
    if (geom != PLANE && geom != SPHERE) corrupt("geometry", geom);
    if (dim_in != 0.0 && dim_in != 1.0 && dim_in != 2.0) corrupt("plane dimension", dim_in);
    if (side_in != 0.0 && side_in != 1.0) corrupt("side", side_in);
    for (int m : {R_COORD, R_CX, R_CY, R_CZ})
      if (!std::isfinite(list[m])) corrupt("coordinate", list[m]);
    if (geom == SPHERE) check_range("R", list[R_RADIUS], nullptr, true, where);
    const bool same = (geom == geometry) &&
        ((geometry == PLANE)
             ? (dim_in == dim && side_in == side_lo && list[R_COORD] == coord)
             : (list[R_CX] == center[0] && list[R_CY] == center[1] && list[R_CZ] == center[2] &&
                list[R_RADIUS] == radius));
    if (!same) {
      std::string mine, theirs;
      describe_geometry(mine);
      if (geom == PLANE)
        theirs = fmt::format("plane {} {} side {}", "xyz"[static_cast<int>(dim_in)],
                             list[R_COORD], side_in != 0.0 ? "lo" : "hi");
      else
        theirs = fmt::format("sphere {} {} {} {}", list[R_CX], list[R_CY], list[R_CZ],
                             list[R_RADIUS]);
      error->all(FLERR,
                 "Fix ground {}: the restart file holds the contacts of the ground '{}', this "
                 "command defines '{}': the stored contacts and anchors would be applied to "
                 "another ground (define the fix with the ground of the restart file, or unfix "
                 "it and define a new fix ID to start afresh)", id, theirs, mine);
    }

    // the foundations
    const double found_in = list[R_FOUNDATION], holding = list[R_HOLDING];
    if (found_in != 0.0 && found_in != 1.0) corrupt("foundation flag", found_in);
    if (!is_count(holding)) corrupt("count of holding foundations", holding);
    if (found_in == 1.0 && !foundation_flag)
      error->all(FLERR,
                 "Fix ground {}: the restart file holds foundations ({} holding, {} broken), this "
                 "command has no 'foundation' keyword: they would be lost (add the foundation "
                 "keyword with the group of the restart file to keep them, or unfix the ground "
                 "and define it with a new fix ID to drop them)", id,
                 static_cast<bigint>(holding), static_cast<bigint>(broken));
    if (found_in == 1.0 && list[R_FGROUP] != foundation_igroup) {
      const int g = static_cast<int>(list[R_FGROUP]);
      const char *theirs = (list[R_FGROUP] == g && g >= 0 && g < group->ngroup && group->names[g])
          ? group->names[g] : "(unknown)";
      error->all(FLERR,
                 "Fix ground {}: the restart file holds the foundations of group {}, this command "
                 "names group {}: the anchors of the file would be kept for the wrong atoms (use "
                 "foundation {} ...)", id, theirs, group->names[foundation_igroup], theirs);
    }
    // asked for now, none in the file: anchor them where the file puts the atoms
    anchor_after_restart = (found_in == 0.0 && foundation_flag) ? 1 : 0;
  }

  if (started_in != 0.0 && started_in != 1.0) corrupt("started flag", started_in);
  if (!std::isfinite(fric) || fric < 0.0)
    check_range("friction ledger f_ID[5]", fric, nullptr, false, where);
  if (!std::isfinite(damp)) corrupt("dashpot ledger f_ID[6]", damp);
  if (!is_count(broken)) corrupt("count of broken foundations f_ID[7]", broken);

  started = static_cast<int>(started_in);
  // the totals live on rank 0; the others start from 0
  dissip_fric_local = (comm->me == 0) ? fric : 0.0;
  dissip_damp_local = (comm->me == 0) ? damp : 0.0;
  nbroken_local = (comm->me == 0) ? broken : 0.0;
  reduced = 0;
}

/* ---------------------------------------------------------------------- */

double FixGround::memory_usage()
{
  return static_cast<double>(nmax_row) * sizeof(int) +
      static_cast<double>(maxrows) * NHIST * sizeof(double);
}

const double FixGround::empty_history[NHIST] = {0.0};

/* ----------------------------------------------------------------------
   the rows of the history (see the header)
------------------------------------------------------------------------- */

void FixGround::grow_pool(int n)
{
  memory->grow(pool, n, NHIST, "fix_ground:pool");
}

double *FixGround::take_row(int i)
{
  if (free_rows.empty()) {
    const int n = maxrows + std::max(1024, maxrows / 2);
    grow_pool(n);
    for (int r = n - 1; r >= maxrows; --r) free_rows.push_back(r);
    maxrows = n;
  }
  row[i] = free_rows.back();
  free_rows.pop_back();
  double *h = pool[row[i]];
  for (int k = 0; k < NHIST; ++k) h[k] = 0.0;
  return h;
}

void FixGround::release_row(int i)
{
  if (row[i] < 0) return;
  free_rows.push_back(row[i]);
  row[i] = -1;
}

void FixGround::store_history(int i, const double *h)
{
  if (zero_bits(h, NHIST)) {
    release_row(i);
    return;
  }
  double *mine = (row[i] >= 0) ? pool[row[i]] : take_row(i);
  for (int k = 0; k < NHIST; ++k) mine[k] = h[k];
}

bool FixGround::touches(int i) const
{
  double n[3];
  const double *x = atom->x[i];
  const double delta = (geometry == PLANE) ? ground_plane(x, dim, coord, side_lo, n)
                                           : ground_sphere(x, center, radius, n);
  return delta > 0.0;
}

// before each force pass: a row for each mass of the group that touches the ground; the row
// of one that does not, whose history is all +0.0, back to the free list (the pass skips such
// a mass, with or without a row: the forces, the histories and the sums are the same bits)
void FixGround::assign_rows()
{
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    if (row[i] < 0) {
      if (touches(i)) take_row(i);
    } else if (zero_bits(pool[row[i]], NHIST) && !touches(i)) {
      release_row(i);
    }
  }
}

// the rows of atoms deleted without their rows given back (delete_atoms of the last atom, lost
// atoms): every row that no local atom holds goes back to the free list
void FixGround::collect_rows()
{
  std::vector<char> held(maxrows, 0);
  for (int i = 0; i < atom->nlocal; ++i)
    if (row[i] >= 0) held[row[i]] = 1;
  free_rows.clear();
  for (int r = maxrows - 1; r >= 0; --r)
    if (!held[r]) free_rows.push_back(r);
}

/* ----------------------------------------------------------------------
   the per-atom part: an index, the rows travel with it. A slot left by an
   atom that moved (copy_arrays) or left (pack_exchange) may still name a row
   another atom holds: a new atom there is given no row (set_arrays,
   unpack_exchange, unpack_restart), never the old one's
------------------------------------------------------------------------- */

void FixGround::grow_arrays(int nmax)
{
  memory->grow(row, nmax, "fix_ground:row");
  for (int i = nmax_row; i < nmax; ++i) row[i] = -1;
  nmax_row = nmax;
}

/* ---------------------------------------------------------------------- */

void FixGround::copy_arrays(int i, int j, int delflag)
{
  // j's atom is deleted (its row, unless packed for another processor already, is freed)
  if (delflag && i != j) release_row(j);
  row[j] = row[i];
}

/* ----------------------------------------------------------------------
   a new atom (create_atoms, fix deposit, ...): no contact, no foundation
------------------------------------------------------------------------- */

void FixGround::set_arrays(int i)
{
  row[i] = -1;
}

/* ---------------------------------------------------------------------- */

int FixGround::pack_exchange(int i, double *buf)
{
  // the atom leaves this processor: its row is given back here
  if (row[i] < 0) {
    buf[0] = 0.0;
    return 1;
  }
  buf[0] = NHIST;
  const double *h = pool[row[i]];
  for (int k = 0; k < NHIST; ++k) buf[k + 1] = h[k];
  release_row(i);
  return NHIST + 1;
}

/* ---------------------------------------------------------------------- */

int FixGround::unpack_exchange(int nlocal, double *buf)
{
  row[nlocal] = -1;
  if (buf[0] == 0.0) return 1;
  double *h = take_row(nlocal);
  for (int k = 0; k < NHIST; ++k) h[k] = buf[k + 1];
  return NHIST + 1;
}

/* ---------------------------------------------------------------------- */

int FixGround::pack_restart(int i, double *buf)
{
  // buf[0] is the count, as the other fixes expect; an atom without a row writes zeros
  buf[0] = NHIST + 1;
  const double *h = history(i);
  for (int k = 0; k < NHIST; ++k) buf[k + 1] = h[k];
  return NHIST + 1;
}

/* ---------------------------------------------------------------------- */

void FixGround::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; ++i) m += static_cast<int>(extra[nlocal][m]);
  const double count = extra[nlocal][m++];
  double h[NHIST] = {0.0};
  // the values are checked here and reported together by init(): this runs on one rank
  bool bad = (count != restart_nhist + 1);
  if (!bad) {
    for (int k = 0; k < restart_nhist; ++k) {
      h[k] = extra[nlocal][m++];
      if (!std::isfinite(h[k])) bad = true;
    }
    const double st = h[STATE], fo = h[FOUND];
    if ((st != GROUND_FREE && st != GROUND_STICK && st != GROUND_SLIDE) ||
        (fo != FOUND_NONE && fo != FOUND_HOLD && fo != FOUND_BROKEN))
      bad = true;
  }
  if (bad) {
    release_row(nlocal);
    if (restart_bad_local == 0.0 || atom->tag[nlocal] < restart_bad_tag)
      restart_bad_tag = atom->tag[nlocal];
    restart_bad_local += 1.0;
    return;
  }
  // a holding foundation that this command does not ask for (a file of the first version, which
  // does not say whether it has foundations): it would break at once, silently
  if (!foundation_flag && h[FOUND] == FOUND_HOLD) restart_lost_local += 1.0;
  // foundations asked for by this command, none in the file: anchored where the atom is now
  if (anchor_after_restart && h[FOUND] == FOUND_NONE && (atom->mask[nlocal] & groupbit) &&
      (atom->mask[nlocal] & foundation_groupbit)) {
    domain->unmap(atom->x[nlocal], atom->image[nlocal], &h[AN0]);
    h[FOUND] = FOUND_HOLD;
  }
  store_history(nlocal, h);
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
  // the plane (compute cement/selfweight): its normal axis, coordinate and side; nullptr for
  // the sphere
  if (geometry == PLANE && strcmp(str, "plane_dim") == 0) return (void *) &this->dim;
  if (geometry == PLANE && strcmp(str, "plane_coord") == 0) return (void *) &coord;
  if (geometry == PLANE && strcmp(str, "plane_side_lo") == 0) return (void *) &side_lo;
  return nullptr;
}

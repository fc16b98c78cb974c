/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)

   fix dt/advisor: largest stable velocity-Verlet timestep from the scene's
   stiffnesses and masses (block-Gershgorin bound, kernels/stability.h),
   warning above it, and a guard against non-finite values.
------------------------------------------------------------------------- */

#include "fix_dt_advisor.h"

#include "stability.h"

#include "atom.h"
#include "bond.h"
#include "bond_hybrid.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;
using namespace FixConst;

static constexpr double RELSTEP = 1.0e-5;    // finite-difference step, relative to the distance

/* ---------------------------------------------------------------------- */

FixDtAdvisor::FixDtAdvisor(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), nfixes(0), fix_ids(nullptr), list(nullptr), nmax(0), diag(nullptr),
    off(nullptr), dt_limit(std::numeric_limits<double>::infinity()), omega_max(0.0),
    limiting_tag(0), last_eval(-1), warned_nothing(0)
{
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 4;
  global_freq = 1;
  extscalar = 0;
  extvector = 0;
  comm_reverse = 2;

  warn_fraction = 1.0;
  check_every = 1000;

  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "warn") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix dt/advisor warn", error);
      warn_fraction = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(warn_fraction > 0.0) || !std::isfinite(warn_fraction))
        error->all(FLERR, "Fix dt/advisor warn = {} is out of range (must be > 0)", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "check") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix dt/advisor check", error);
      check_every = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (check_every < 0)
        error->all(FLERR, "Fix dt/advisor check = {} is out of range (must be >= 0)", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "fix") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix dt/advisor fix", error);
      fix_ids = (char **) memory->srealloc(fix_ids, (nfixes + 1) * sizeof(char *), "dt/advisor:ids");
      fix_ids[nfixes++] = utils::strdup(arg[iarg + 1]);
      iarg += 2;
    } else
      error->all(FLERR, "Unknown fix dt/advisor keyword: {} (allowed: warn, check, fix)", arg[iarg]);
  }
  nevery = (check_every > 0) ? check_every : 1;
}

/* ---------------------------------------------------------------------- */

FixDtAdvisor::~FixDtAdvisor()
{
  for (int i = 0; i < nfixes; i++) delete[] fix_ids[i];
  memory->sfree(fix_ids);
  memory->destroy(diag);
  memory->destroy(off);
}

/* ---------------------------------------------------------------------- */

int FixDtAdvisor::setmask()
{
  return END_OF_STEP;
}

/* ---------------------------------------------------------------------- */

void FixDtAdvisor::init()
{
  for (int i = 0; i < nfixes; i++) {
    auto *ifix = modify->get_fix_by_id(fix_ids[i]);
    if (!ifix) error->all(FLERR, "Fix dt/advisor: fix ID {} does not exist", fix_ids[i]);
    int dim = -1;
    if (!ifix->extract("kn", dim) || dim != 0)
      error->all(FLERR, "Fix dt/advisor: fix {} (style {}) does not expose a stiffness 'kn'",
                 fix_ids[i], ifix->style);
  }
  if (force->pair) {
    if (!force->pair->single_enable && !force->pair->born_matrix_enable)
      error->warning(FLERR, "Fix dt/advisor: pair style {} has neither single() nor born_matrix(); "
                     "its stiffness is left out", force->pair_style);
    else
      neighbor->add_request(this, NeighConst::REQ_FULL | NeighConst::REQ_OCCASIONAL);
  }
}

void FixDtAdvisor::init_list(int, NeighList *ptr)
{
  list = ptr;
}

/* ---------------------------------------------------------------------- */

void FixDtAdvisor::setup(int)
{
  evaluate();
  // nothing to advise on: say so once (a scene in free flight may meet its stiffness later)
  if (!(omega_max > 0.0) && !warned_nothing) {
    warned_nothing = 1;
    const bigint natoms = group->count(igroup);
    if (comm->me == 0) {
      if (natoms == 0)
        error->warning(FLERR,
                       "Fix dt/advisor {}: nothing to advise on: group {} has no atoms (the "
                       "stable limit f_{} is reported as inf)", id, group->names[igroup], id);
      else
        error->warning(FLERR,
                       "Fix dt/advisor {}: nothing to advise on: no bond, no pair within its "
                       "cutoff and no fix named with the 'fix' keyword puts a stiffness on the {} "
                       "atoms of group {}, so the stable timestep is unbounded (f_{} is reported "
                       "as inf) until one does; if a fix holds them (e.g. fix ground), name it "
                       "with the keyword 'fix'", id, natoms, group->names[igroup], id);
    }
  }
  if (comm->me == 0 && update->dt > warn_fraction * dt_limit)
    error->warning(FLERR,
                   "Timestep {:.6g} is above the stable limit {:.6g} of this scene (stiffest at atom "
                   "{}, omega {:.6g}): velocity-Verlet will blow up; use timestep <= {:.6g}",
                   update->dt, dt_limit, limiting_tag, omega_max, 0.5 * dt_limit);
  if (check_every) guard();
}

void FixDtAdvisor::end_of_step()
{
  if (check_every) guard();
}

/* ---------------------------------------------------------------------- */

double FixDtAdvisor::mass_of(int i) const
{
  return atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
}

void FixDtAdvisor::evaluate()
{
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(diag);
    memory->destroy(off);
    memory->create(diag, nmax, "dt/advisor:diag");
    memory->create(off, nmax, "dt/advisor:off");
  }
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; i++) diag[i] = off[i] = 0.0;

  nonfinite = NonFinite();
  add_bonds();
  if (force->newton_bond) comm->reverse_comm(this);
  add_pairs();    // full list: each local atom sees all its neighbours, no reverse comm
  add_fixes();

  struct {
    double value;
    int rank;
  } mine{0.0, comm->me}, best{0.0, 0};
  tagint tag_mine = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double w2 = CementKernel::stability_omega2(diag[i], off[i]);
    if (!std::isfinite(w2)) record_nonfinite(4, atom->tag[i], 0, 0, 0, w2, mass_of(i));
    if (w2 > mine.value) {
      mine.value = w2;
      tag_mine = atom->tag[i];
    }
  }
  report_nonfinite();
  MPI_Allreduce(&mine, &best, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  limiting_tag = tag_mine;
  MPI_Bcast(&limiting_tag, 1, MPI_LMP_TAGINT, best.rank, world);
  omega_max = std::sqrt(best.value);
  dt_limit = CementKernel::verlet_dt_limit(best.value);
  last_eval = update->ntimestep;
}

/* ----------------------------------------------------------------------
   bonds: stiffness from born_matrix() or from single() by finite differences
------------------------------------------------------------------------- */

void FixDtAdvisor::add_bonds()
{
  Bond *bond = force->bond;
  if (!bond || !atom->molecular) return;
  double **x = atom->x;
  int **bondlist = neighbor->bondlist;
  const int nbondlist = neighbor->nbondlist;
  const int nlocal = atom->nlocal;
  const int newton_bond = force->newton_bond;

  // under bond_style hybrid, ask the sub-style of each type directly: LAMMPS 4Feb2025's
  // BondHybrid::single() crashes when a sub-style has extra single() values (copy_svector()
  // loops without bound); the sub-style of a type is the one whose setflag holds it
  auto *hybrid = dynamic_cast<BondHybrid *>(bond);
  auto style_of = [&](int type) -> Bond * {
    if (!hybrid) return bond;
    for (int m = 0; m < hybrid->nstyles; m++)
      if (hybrid->styles[m] && hybrid->styles[m]->setflag && hybrid->styles[m]->setflag[type])
        return hybrid->styles[m];
    return nullptr;    // bond_style none for this type
  };

  for (int n = 0; n < nbondlist; n++) {
    const int i1 = bondlist[n][0], i2 = bondlist[n][1], type = bondlist[n][2];
    if (type <= 0) continue;
    Bond *style = style_of(type);
    if (!style) continue;
    const double dx = x[i1][0] - x[i2][0], dy = x[i1][1] - x[i2][1], dz = x[i1][2] - x[i2][2];
    const double r = sqrt(dx * dx + dy * dy + dz * dz);
    double k;
    if (style->born_matrix_enable) {
      double du, du2;
      style->born_matrix(type, r * r, i1, i2, du, du2);
      k = fabs(du2);
    } else {
      const double h = RELSTEP * (r > 0.0 ? r : 1.0);
      const double r0 = (r > h) ? r - h : r;
      double ff, f[3];
      for (int s = 0; s < 3; s++) {
        const double rs = r0 + s * h;
        style->single(type, rs * rs, i1, i2, ff);
        f[s] = ff * rs;
      }
      k = CementKernel::slope_from_samples(f[0], f[1], f[2], h);
    }
    if (!std::isfinite(k)) record_nonfinite(1, atom->tag[i1], atom->tag[i2], type, 0, k);
    if (!(k > 0.0)) continue;
    const double m1 = mass_of(i1), m2 = mass_of(i2);
    if (newton_bond || i1 < nlocal) CementKernel::stability_add(diag[i1], off[i1], k, m1, m2);
    if (newton_bond || i2 < nlocal) CementKernel::stability_add(diag[i2], off[i2], k, m2, m1);
  }
}

/* ----------------------------------------------------------------------
   pairs within the cutoff count as springs that may be in contact: the
   stiffness is the largest slope at the current distance and at 0.5, 0.75
   and 0.95 of the cutoff, so a bumper not yet touching counts too
------------------------------------------------------------------------- */

void FixDtAdvisor::add_pairs()
{
  Pair *pair = force->pair;
  if (!pair || !list) return;
  neighbor->build_one(list);
  double **x = atom->x;
  int *type = atom->type;
  double *special_lj = force->special_lj, *special_coul = force->special_coul;
  double **cutsq = pair->cutsq;

  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      int j = jlist[jj];
      const int sb = (j >> SBBITS) & 3;
      const double factor_lj = special_lj[sb], factor_coul = special_coul[sb];
      j &= NEIGHMASK;
      if (factor_lj == 0.0 && factor_coul == 0.0) continue;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      const int itype = type[i], jtype = type[j];
      if (rsq >= cutsq[itype][jtype]) continue;
      const double rc = sqrt(cutsq[itype][jtype]);
      const double probes[4] = {sqrt(rsq), 0.5 * rc, 0.75 * rc, 0.95 * rc};
      double k = 0.0;
      for (double r : probes) {
        if (!(r > 0.0)) continue;
        if (pair->born_matrix_enable) {
          double du, du2;
          pair->born_matrix(i, j, itype, jtype, r * r, factor_coul, factor_lj, du, du2);
          k = std::max(k, fabs(du2));
        } else {
          const double h = RELSTEP * r;
          double ff, f[3];
          for (int s = -1; s <= 1; s++) {
            const double rs = r + s * h;
            pair->single(i, j, itype, jtype, rs * rs, factor_coul, factor_lj, ff);
            f[s + 1] = ff * rs;
          }
          k = std::max(k, CementKernel::slope_from_samples(f[0], f[1], f[2], h));
        }
      }
      if (!std::isfinite(k)) record_nonfinite(2, atom->tag[i], atom->tag[j], itype, jtype, k);
      if (k > 0.0) CementKernel::stability_add(diag[i], off[i], k, mass_of(i), mass_of(j));
    }
  }
}

/* ----------------------------------------------------------------------
   fixes that tie atoms to a fixed body (a ground) expose their stiffness "kn"
------------------------------------------------------------------------- */

void FixDtAdvisor::add_fixes()
{
  for (int f = 0; f < nfixes; f++) {
    auto *ifix = modify->get_fix_by_id(fix_ids[f]);
    int dim;
    double k = *static_cast<double *>(ifix->extract("kn", dim));
    // a tangential spring to the same anchor acts in the other directions
    const auto *kt = static_cast<double *>(ifix->extract("kt", dim));
    if (kt && dim == 0) k = std::max(k, *kt);
    if (!std::isfinite(k) && atom->nlocal > 0) record_nonfinite(3, 0, 0, f, 0, k);
    for (int i = 0; i < atom->nlocal; i++)
      if (atom->mask[i] & ifix->groupbit) CementKernel::stability_add_anchor(diag[i], k, mass_of(i));
  }
}

/* ----------------------------------------------------------------------
   a stiffness (or the sum of k/m at an atom) that is not a finite number:
   the limit would be 0 or NaN. The first found on the lowest rank is named.
------------------------------------------------------------------------- */

void FixDtAdvisor::record_nonfinite(int kind, tagint a, tagint b, int t1, int t2, double value,
                                    double mass)
{
  if (nonfinite.kind) return;
  nonfinite.kind = kind;
  nonfinite.tag1 = static_cast<double>(a);
  nonfinite.tag2 = static_cast<double>(b);
  nonfinite.type1 = t1;
  nonfinite.type2 = t2;
  nonfinite.value = value;
  nonfinite.mass = mass;
}

void FixDtAdvisor::report_nonfinite()
{
  int mine = nonfinite.kind ? comm->me : comm->nprocs, first = 0;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, world);
  if (first == comm->nprocs) return;
  double buf[7] = {static_cast<double>(nonfinite.kind), nonfinite.tag1, nonfinite.tag2,
                   nonfinite.type1, nonfinite.type2, nonfinite.value, nonfinite.mass};
  MPI_Bcast(buf, 7, MPI_DOUBLE, first, world);
  const auto a = static_cast<tagint>(buf[1]), b = static_cast<tagint>(buf[2]);
  const int t1 = static_cast<int>(buf[3]), t2 = static_cast<int>(buf[4]);
  switch (static_cast<int>(buf[0])) {
    case 1:
      error->all(FLERR,
                 "Fix dt/advisor {}: the stiffness of bond type {} (bond style {}) between atoms "
                 "{} and {} is {}, not a finite number: its coefficients overflow (use smaller "
                 "ones)", id, t1, force->bond_style, a, b, buf[5]);
    case 2:
      error->all(FLERR,
                 "Fix dt/advisor {}: the stiffness of pair style {} between atom types {} {} "
                 "(atoms {} and {}) is {}, not a finite number: its coefficients overflow (use "
                 "smaller ones)", id, force->pair_style, t1, t2, a, b, buf[5]);
    case 3:
      error->all(FLERR,
                 "Fix dt/advisor {}: the stiffness kn/kt of fix {} is {}, not a finite number",
                 id, fix_ids[t1], buf[5]);
    default:
      error->all(FLERR,
                 "Fix dt/advisor {}: at atom {} the sum of stiffness over mass (omega^2) is {}, "
                 "not a finite number: the stiffnesses on it are too large for its mass {} (use "
                 "smaller stiffnesses or larger masses)", id, a, buf[5], buf[6]);
  }
}

/* ----------------------------------------------------------------------
   stop with a clear error, naming the atom, when the run has become non-finite
------------------------------------------------------------------------- */

void FixDtAdvisor::guard()
{
  // an atom that goes further than the ghost cutoff in one step will be lost by the next
  // communication ("Bond atoms missing", "Lost atoms"): stop first, saying why
  const double reach = comm->get_comm_cutoff();
  const double dt = update->dt;
  double **x = atom->x, **v = atom->v, **f = atom->f;
  tagint bad = 0;
  int what = 0;
  for (int i = 0; i < atom->nlocal && !bad; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    for (int d = 0; d < 3 && !what; d++) {
      if (!std::isfinite(x[i][d])) what = 1;
      else if (!std::isfinite(v[i][d])) what = 2;
      else if (!std::isfinite(f[i][d])) what = 3;
    }
    if (!what && reach > 0.0) {
      const double step = dt * sqrt(v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
      if (step > reach) what = 4;
    }
    if (what) bad = atom->tag[i];
  }
  // the smallest bad atom ID, so that every rank reports the same one
  tagint candidate = bad ? bad : MAXTAGINT, first = 0;
  MPI_Allreduce(&candidate, &first, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  if (first == MAXTAGINT) return;
  int what_all = 0, mine = (bad == first) ? what : 0;
  MPI_Allreduce(&mine, &what_all, 1, MPI_INT, MPI_MAX, world);
  const char *cause[5] = {"", "a non-finite position", "a non-finite velocity", "a non-finite force",
                          "a speed that carries it further than the ghost cutoff in one step"};
  error->all(FLERR,
             "Atom {} has {} at step {}: the run cannot go on (timestep {:.6g}, stable limit {:.6g} "
             "when last evaluated at step {})",
             first, cause[what_all], update->ntimestep, dt, dt_limit, last_eval);
}

/* ---------------------------------------------------------------------- */

double FixDtAdvisor::compute_scalar()
{
  if (last_eval != update->ntimestep) evaluate();
  return dt_limit;
}

double FixDtAdvisor::compute_vector(int n)
{
  if (last_eval != update->ntimestep) evaluate();
  switch (n) {
    case 0:
      return dt_limit;
    case 1:
      return omega_max;
    case 2:
      return static_cast<double>(limiting_tag);
    default:
      return update->dt / dt_limit;
  }
}

/* ---------------------------------------------------------------------- */

int FixDtAdvisor::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    buf[m++] = diag[i];
    buf[m++] = off[i];
  }
  return m;
}

void FixDtAdvisor::unpack_reverse_comm(int n, int *list_, double *buf)
{
  int m = 0;
  for (int i = 0; i < n; i++) {
    diag[list_[i]] += buf[m++];
    off[list_[i]] += buf[m++];
  }
}

double FixDtAdvisor::memory_usage()
{
  return 2.0 * nmax * sizeof(double);
}

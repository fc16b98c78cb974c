/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   fix dt/advisor: largest stable velocity-Verlet timestep from the scene's
   stiffnesses, dampings and masses (block-Gershgorin bounds on both, the
   damped limit of kernels/stability.h), warning above it, and a guard
   against non-finite values.
------------------------------------------------------------------------- */

#include "fix_dt_advisor.h"

#include "bond_cement.h"
#include "bond_viscoelastic.h"
#include "hybrid_substyles.h"
#include "pair_bumper.h"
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
    off(nullptr), cdiag(nullptr), coff(nullptr), zvec(nullptr), yvec(nullptr), comm_mode(0),
    dt_limit(std::numeric_limits<double>::infinity()), omega_max(0.0), c_max(0.0), zeta(0.0),
    c_gersh(0.0), c_iterations(0), limiting_tag(0), last_eval(-1), warned_nothing(0),
    above_limit(false)
{
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 6;
  global_freq = 1;
  extscalar = 0;
  extvector = 0;
  comm_reverse = 4;
  comm_forward = 3;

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
  // end_of_step() at every step: the guard runs every check_every steps, and at every step of a
  // run whose timestep is above warn x the stable limit (such a run blows up within a few steps)
  nevery = 1;
}

/* ---------------------------------------------------------------------- */

FixDtAdvisor::~FixDtAdvisor()
{
  for (int i = 0; i < nfixes; i++) delete[] fix_ids[i];
  memory->sfree(fix_ids);
  release_work();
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
  if (!std::isfinite(dt_limit) && !warned_nothing) {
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
                       "cutoff and no fix named with the 'fix' keyword puts a stiffness or a "
                       "damping on the {} "
                       "atoms of group {}, so the stable timestep is unbounded (f_{} is reported "
                       "as inf) until one does; if a fix holds them (e.g. fix ground), name it "
                       "with the keyword 'fix'", id, natoms, group->names[igroup], id);
    }
  }
  above_limit = update->dt > warn_fraction * dt_limit;
  if (comm->me == 0 && above_limit)
    error->warning(FLERR,
                   "Timestep {:.6g} is above the stable limit {:.6g} of this scene (stiffest at atom "
                   "{}, omega {:.6g}; damping rate {:.6g} 1/s, damping ratio {:.3g}): "
                   "velocity-Verlet will blow up; use timestep <= {:.6g}",
                   update->dt, dt_limit, limiting_tag, omega_max, c_max, zeta, 0.5 * dt_limit);
  if (check_every) guard();
}

void FixDtAdvisor::end_of_step()
{
  if (check_every && (above_limit || update->ntimestep % check_every == 0)) guard();
}

/* ---------------------------------------------------------------------- */

double FixDtAdvisor::mass_of(int i) const
{
  return atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
}

void FixDtAdvisor::evaluate()
{
  if (atom->nmax > nmax) {
    release_work();
    nmax = atom->nmax;
    memory->create(zvec, nmax, 3, "dt/advisor:zvec");
    memory->create(yvec, nmax, 3, "dt/advisor:yvec");
    memory->create(diag, nmax, "dt/advisor:diag");
    memory->create(off, nmax, "dt/advisor:off");
    memory->create(cdiag, nmax, "dt/advisor:cdiag");
    memory->create(coff, nmax, "dt/advisor:coff");
  }
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; i++) diag[i] = off[i] = cdiag[i] = coff[i] = 0.0;

  nonfinite = NonFinite();
  collect_damping();
  add_bonds();
  comm_mode = 0;
  if (force->newton_bond) comm->reverse_comm(this);
  add_pairs();    // full list: each local atom sees all its neighbours, no reverse comm
  add_fixes();

  // the stiffest atom (the block-Gershgorin bound on omega^2, as without damping) and the
  // largest damping rate: the Gershgorin bound of each row shows whether there is any damping
  // (and is the cap), the power iteration gives the rate itself (the bound is ~4 x too large in
  // a lattice of links in many directions: a timestep the scene runs at would be warned)
  struct {
    double value;
    int rank;
  } mine{0.0, comm->me}, best{0.0, 0};
  tagint tag_mine = 0;
  double cg_mine = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double w2 = CementKernel::stability_omega2(diag[i], off[i]);
    const double c = CementKernel::stability_omega2(cdiag[i], coff[i]);
    if (!std::isfinite(w2)) record_nonfinite(4, atom->tag[i], 0, 0, 0, w2, mass_of(i));
    else if (!std::isfinite(c)) record_nonfinite(5, atom->tag[i], 0, 0, 0, c, mass_of(i));
    if (w2 > mine.value) {
      mine.value = w2;
      tag_mine = atom->tag[i];
    }
    cg_mine = std::max(cg_mine, c);
  }
  report_nonfinite();
  MPI_Allreduce(&mine, &best, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  limiting_tag = tag_mine;
  MPI_Bcast(&limiting_tag, 1, MPI_LMP_TAGINT, best.rank, world);
  MPI_Allreduce(&cg_mine, &c_gersh, 1, MPI_DOUBLE, MPI_MAX, world);
  omega_max = std::sqrt(best.value);
  c_max = 0.0;
  c_iterations = 0;
  if (c_gersh > 0.0) c_max = std::min(c_gersh, damping_rate());
  zeta = CementKernel::damping_ratio(best.value, c_max);
  dt_limit = CementKernel::damped_verlet_dt_limit(best.value, c_max);
  last_eval = update->ntimestep;
  release_work();
}

/* ----------------------------------------------------------------------
   the per-atom sums and the dashpots live only while an evaluation runs: it
   happens at each run's set-up or when f_ID is read, and kept between them
   they weigh on a large wall's memory (doc/benchmarks.md, "Large walls:
   where the memory goes")
------------------------------------------------------------------------- */

void FixDtAdvisor::release_work()
{
  nmax = 0;
  memory->destroy(diag);
  memory->destroy(off);
  memory->destroy(cdiag);
  memory->destroy(coff);
  memory->destroy(zvec);
  memory->destroy(yvec);
  std::vector<DampingTerm>().swap(terms);
}

/* ----------------------------------------------------------------------
   the dashpots counted (doc/fix_dt_advisor.rst): the gamma of bond_style
   viscoelastic and of bond_style cement per bond type (on their own or under
   bond_style hybrid), and the normal gamma of pair_style bumper per type pair
   (the larger of gamma and the friction's gamma_t where the pair has
   friction; on its own or as the sub-style pair_coeff assigned to that type
   pair under a pair_style hybrid). Other styles' "gamma" (DPD's, ...) mean
   other things and are not read. Read at every evaluation: fix adapt may
   change them.
------------------------------------------------------------------------- */

void FixDtAdvisor::collect_damping()
{
  bond_gamma.assign(atom->nbondtypes + 1, 0.0);
  bond_isotropic.assign(atom->nbondtypes + 1, 0);
  if (force->bond && atom->molecular) {
    for (Bond *style : CementHybrid::bond_styles(force->bond)) {
      if (!style || !style->setflag) continue;
      if (!dynamic_cast<BondViscoelastic *>(style) && !dynamic_cast<BondCement *>(style)) continue;
      int dim = -1;
      const auto *g = static_cast<double *>(style->extract("gamma", dim));
      if (!g || dim != 1) continue;
      const double *r0 = nullptr;
      if (dynamic_cast<BondViscoelastic *>(style)) r0 = static_cast<double *>(style->extract("r0", dim));
      for (int t = 1; t <= atom->nbondtypes; t++)
        if (style->setflag[t]) {
          bond_gamma[t] = std::max(bond_gamma[t], g[t]);
          if (r0 && r0[t] == 0.0) bond_isotropic[t] = 1;
        }
    }
  }
  const int ntypes = atom->ntypes, np1 = ntypes + 1;
  pair_gamma.assign(static_cast<size_t>(np1) * np1, 0.0);
  if (!force->pair) return;
  for (int it = 1; it <= ntypes; it++)
    for (int jt = 1; jt <= ntypes; jt++)
      for (Pair *style : CementHybrid::pair_styles_of_types(force->pair, it, jt)) {
        if (!dynamic_cast<PairBumper *>(style)) continue;
        int dim = -1;
        auto **g = static_cast<double **>(style->extract("gamma", dim));
        if (!g || dim != 2) continue;
        double gij = g[it][jt];
        auto **mu_s = static_cast<double **>(style->extract("mu_s", dim));
        auto **g_t = static_cast<double **>(style->extract("gamma_t", dim));
        if (mu_s && g_t && mu_s[it][jt] > 0.0) gij = std::max(gij, g_t[it][jt]);
        double &slot = pair_gamma[static_cast<size_t>(it) * np1 + jt];
        slot = std::max(slot, gij);
      }
}

/* ----------------------------------------------------------------------
   the largest damping rate: the largest eigenvalue of M^-1/2 C M^-1/2 over
   the group's atoms (C: the dashpots counted, each gamma u u^T along its
   line, the ground's max(gamma_n, gamma_t) on its atoms), by power iteration
   (C is positive semi-definite: the iteration goes to the largest). The
   Rayleigh quotient comes from below; the result is raised by 2 % for
   what the iteration may miss, and never exceeds the Gershgorin bound.
------------------------------------------------------------------------- */

static constexpr int POWER_MAXITER = 300;
static constexpr double POWER_TOL = 1.0e-7;
static constexpr double POWER_MARGIN = 1.02;

double FixDtAdvisor::damping_rate()
{
  const int nlocal = atom->nlocal;
  double *rm = new double[nlocal > 0 ? nlocal : 1];    // m^-1/2 of the group's atoms, 0 elsewhere
  // start: a vector every rank makes the same from the atom IDs (the same on any number of ranks)
  double local = 0.0, norm2 = 0.0;
  for (int i = 0; i < nlocal; i++) {
    rm[i] = (atom->mask[i] & groupbit) ? 1.0 / std::sqrt(mass_of(i)) : 0.0;
    const double t = static_cast<double>(atom->tag[i]);
    for (int d = 0; d < 3; d++) {
      const double xd = (rm[i] > 0.0) ? 1.0 + 0.5 * std::sin(1.7 * t + 2.3 * d + 0.1 * t * t) : 0.0;
      yvec[i][d] = xd;    // (the current vector x, kept in yvec between products)
      local += xd * xd;
    }
  }
  MPI_Allreduce(&local, &norm2, 1, MPI_DOUBLE, MPI_SUM, world);
  if (!(norm2 > 0.0)) {
    delete[] rm;
    return 0.0;
  }
  double scale = 1.0 / std::sqrt(norm2), theta = 0.0, previous = -1.0;
  int it = 0;
  damping_terms();
  for (it = 1; it <= POWER_MAXITER; it++) {
    // z = M^-1/2 x on the local atoms, then on the ghosts; y = C z; (M^-1/2 y) . x
    for (int i = 0; i < nlocal; i++)
      for (int d = 0; d < 3; d++) zvec[i][d] = rm[i] * scale * yvec[i][d];
    comm->forward_comm(this);
    damping_product();
    double sums[2] = {0.0, 0.0}, all[2] = {0.0, 0.0};
    for (int i = 0; i < nlocal; i++)
      for (int d = 0; d < 3; d++) {
        const double y = rm[i] * yvec[i][d];
        sums[0] += y * zvec[i][d] / (rm[i] > 0.0 ? rm[i] : 1.0);    // y . x
        sums[1] += y * y;
        yvec[i][d] = y;
      }
    MPI_Allreduce(sums, all, 2, MPI_DOUBLE, MPI_SUM, world);
    theta = all[0];
    if (!(all[1] > 0.0)) break;    // no damping on the group's atoms
    scale = 1.0 / std::sqrt(all[1]);
    if (it >= 10 && std::fabs(theta - previous) <= POWER_TOL * theta) break;
    previous = theta;
  }
  c_iterations = std::min(it, POWER_MAXITER);
  delete[] rm;
  return (theta > 0.0) ? POWER_MARGIN * theta : 0.0;
}

/* ----------------------------------------------------------------------
   the pairs' dashpots of C, collected once per evaluation for the power
   iteration's products (reading the pair list again at each of up to 300
   products, with its special bits and cutoffs, costs more than the product
   itself): the pairs of the full list, each local atom its own side. The
   bonds' dashpots are read from the bond list at each product: a list of
   them would hold 24 bytes a bond at the peak of a large wall's memory
   (doc/benchmarks.md, "Large walls: where the memory goes").
------------------------------------------------------------------------- */

void FixDtAdvisor::damping_terms()
{
  terms.clear();
  if (!force->pair || !list) return;
  double **x = atom->x;
  // room for every pair of the list, in one allocation (a growing vector holds its old and new
  // copies at once)
  size_t most = 0;
  for (int ii = 0; ii < list->inum; ii++) most += list->numneigh[list->ilist[ii]];
  terms.reserve(most);
  const int np1 = atom->ntypes + 1;
  int *type = atom->type;
  double *special_lj = force->special_lj;
  double **cutsq = force->pair->cutsq;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      int j = jlist[jj];
      const double factor_lj = special_lj[(j >> SBBITS) & 3];
      j &= NEIGHMASK;
      const int itype = type[i], jtype = type[j];
      const double gamma = factor_lj * pair_gamma[static_cast<size_t>(itype) * np1 + jtype];
      if (!(gamma > 0.0)) continue;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      if (rsq >= cutsq[itype][jtype] || !(rsq > 0.0)) continue;    // (no line: no force)
      terms.push_back({i, j, gamma});
    }
  }
}

void FixDtAdvisor::damping_product()
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  double **x = atom->x;
  for (int i = 0; i < nall; i++) yvec[i][0] = yvec[i][1] = yvec[i][2] = 0.0;
  // one dashpot: isotropic, or along the line x_i - x_j (none where the atoms coincide)
  auto apply = [&](int i, int j, double gamma, bool isotropic, bool to_i, bool to_j) {
    if (isotropic) {
      for (int d = 0; d < 3; d++) {
        const double s = gamma * (zvec[i][d] - zvec[j][d]);
        if (to_i) yvec[i][d] += s;
        if (to_j) yvec[j][d] -= s;
      }
      return;
    }
    const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
    const double rsq = dx * dx + dy * dy + dz * dz;
    if (!(rsq > 0.0)) return;
    const double dot = dx * (zvec[i][0] - zvec[j][0]) + dy * (zvec[i][1] - zvec[j][1]) +
        dz * (zvec[i][2] - zvec[j][2]);
    const double s = gamma * dot / rsq;
    if (to_i) {
      yvec[i][0] += s * dx;
      yvec[i][1] += s * dy;
      yvec[i][2] += s * dz;
    }
    if (to_j) {
      yvec[j][0] -= s * dx;
      yvec[j][1] -= s * dy;
      yvec[j][2] -= s * dz;
    }
  };
  // the bonds once each (newton_bond: on either side, then summed to the owners), then the pairs
  if (force->bond && atom->molecular) {
    int **bondlist = neighbor->bondlist;
    const int newton_bond = force->newton_bond;
    for (int n = 0; n < neighbor->nbondlist; n++) {
      const int i1 = bondlist[n][0], i2 = bondlist[n][1], type = bondlist[n][2];
      if (type <= 0 || !(bond_gamma[type] > 0.0)) continue;
      apply(i1, i2, bond_gamma[type], bond_isotropic[type] != 0, newton_bond || i1 < nlocal,
            newton_bond || i2 < nlocal);
    }
    comm_mode = 1;
    if (newton_bond) comm->reverse_comm(this);
  }
  for (const DampingTerm &t : terms) apply(t.i, t.j, t.gamma, false, true, false);
  // the grounds: their larger dashpot on each of their atoms, in every direction
  for (int f = 0; f < nfixes; f++) {
    auto *ifix = modify->get_fix_by_id(fix_ids[f]);
    int dim;
    double gamma = 0.0;
    const auto *gn = static_cast<double *>(ifix->extract("gamma_n", dim));
    if (gn && dim == 0) gamma = *gn;
    const auto *gt = static_cast<double *>(ifix->extract("gamma_t", dim));
    if (gt && dim == 0) gamma = std::max(gamma, *gt);
    if (!(gamma > 0.0)) continue;
    for (int i = 0; i < nlocal; i++)
      if (atom->mask[i] & ifix->groupbit)
        for (int d = 0; d < 3; d++) yvec[i][d] += gamma * zvec[i][d];
  }
}

/* ----------------------------------------------------------------------
   bonds: stiffness from born_matrix() or from single() by finite differences;
   damping from the bond type's dashpot (collect_damping())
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
    const double gamma = bond_gamma[type];
    if (!(k > 0.0) && !(gamma > 0.0)) continue;
    const double m1 = mass_of(i1), m2 = mass_of(i2);
    if (k > 0.0) {
      if (newton_bond || i1 < nlocal) CementKernel::stability_add(diag[i1], off[i1], k, m1, m2);
      if (newton_bond || i2 < nlocal) CementKernel::stability_add(diag[i2], off[i2], k, m2, m1);
    }
    if (gamma > 0.0) {
      if (newton_bond || i1 < nlocal) CementKernel::stability_add(cdiag[i1], coff[i1], gamma, m1, m2);
      if (newton_bond || i2 < nlocal) CementKernel::stability_add(cdiag[i2], coff[i2], gamma, m2, m1);
    }
  }
}

/* ----------------------------------------------------------------------
   pairs within the cutoff count as springs that may be in contact: the
   stiffness is the largest slope at the current distance and at 0.5, 0.75
   and 0.95 of the cutoff, so a bumper not yet touching counts too; its
   dashpot (collect_damping()) counts the same way, times the special factor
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
  const int np1 = atom->ntypes + 1;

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
      const double gamma = factor_lj * pair_gamma[static_cast<size_t>(itype) * np1 + jtype];
      if (gamma > 0.0)
        CementKernel::stability_add(cdiag[i], coff[i], gamma, mass_of(i), mass_of(j));
    }
  }
}

/* ----------------------------------------------------------------------
   fixes that tie atoms to a fixed body (a ground) expose their stiffness "kn"
   (and "kt"), and may expose their damping "gamma_n" (and "gamma_t")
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
    // the dashpots to the same anchor: the normal one, the tangential one in the other directions
    double gamma = 0.0;
    const auto *gn = static_cast<double *>(ifix->extract("gamma_n", dim));
    if (gn && dim == 0) gamma = *gn;
    const auto *gt = static_cast<double *>(ifix->extract("gamma_t", dim));
    if (gt && dim == 0) gamma = std::max(gamma, *gt);
    for (int i = 0; i < atom->nlocal; i++)
      if (atom->mask[i] & ifix->groupbit) {
        CementKernel::stability_add_anchor(diag[i], k, mass_of(i));
        if (gamma > 0.0) CementKernel::stability_add_anchor(cdiag[i], gamma, mass_of(i));
      }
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
    case 5:
      error->all(FLERR,
                 "Fix dt/advisor {}: at atom {} the sum of damping over mass (the damping rate c) "
                 "is {}, not a finite number: the dampings (gamma) on it are too large for its "
                 "mass {} (use smaller dampings or larger masses)", id, a, buf[5], buf[6]);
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
  // a mass whose nine values sum to a finite number and whose dt^2 v^2 is clearly below reach^2
  // passes without the tests one by one (the guard took 70 instructions a mass);
  // the others are tested one by one as before (a finite sum of finite values, or an overflow)
  const double clear2 = 0.81 * reach * reach;
  for (int i = 0; i < atom->nlocal && !bad; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double v2 = v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2];
    const double sum = x[i][0] + x[i][1] + x[i][2] + v2 + f[i][0] + f[i][1] + f[i][2];
    if (std::isfinite(sum) && (reach <= 0.0 || dt * dt * v2 < clear2)) continue;
    for (int d = 0; d < 3 && !what; d++) {
      if (!std::isfinite(x[i][d])) what = 1;
      else if (!std::isfinite(v[i][d])) what = 2;
      else if (!std::isfinite(f[i][d])) what = 3;
    }
    if (!what && reach > 0.0) {
      const double step = dt * sqrt(v2);
      // the next step's move, x += dt (v + dt f / 2m): a force that throws the atom beyond the
      // ghost cutoff would be seen only after the atoms have been lost
      const double h = 0.5 * dt / mass_of(i);
      const double vx = v[i][0] + h * f[i][0], vy = v[i][1] + h * f[i][1], vz = v[i][2] + h * f[i][2];
      if (step > reach) what = 4;
      else if (dt * sqrt(vx * vx + vy * vy + vz * vz) > reach) what = 5;
    }
    if (what) bad = atom->tag[i];
  }
  // the smallest bad atom ID, so that every rank reports the same one
  tagint candidate = bad ? bad : MAXTAGINT, first = 0;
  MPI_Allreduce(&candidate, &first, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  if (first == MAXTAGINT) return;
  int what_all = 0, mine = (bad == first) ? what : 0;
  MPI_Allreduce(&mine, &what_all, 1, MPI_INT, MPI_MAX, world);
  const char *cause[6] = {"", "a non-finite position", "a non-finite velocity", "a non-finite force",
                          "a speed that carries it further than the ghost cutoff in one step",
                          "a force that throws it further than the ghost cutoff in the next step"};
  // above the limit the cause is known: say it, with the timestep to use
  if (above_limit)
    error->all(FLERR,
               "Atom {} has {} at step {}: the run cannot go on: it blew up, the timestep {:.6g} "
               "is above the stable limit {:.6g} of this scene (stiffest at atom {}); use timestep "
               "<= {:.6g}", first, cause[what_all], update->ntimestep, dt, dt_limit, limiting_tag,
               0.5 * dt_limit);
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
    case 3:
      return update->dt / dt_limit;
    case 4:
      return zeta;
    default:
      return c_max;
  }
}

/* ---------------------------------------------------------------------- */

int FixDtAdvisor::pack_forward_comm(int n, int *list_, double *buf, int, int *)
{
  int m = 0;
  for (int i = 0; i < n; i++) {
    const int j = list_[i];
    buf[m++] = zvec[j][0];
    buf[m++] = zvec[j][1];
    buf[m++] = zvec[j][2];
  }
  return m;
}

void FixDtAdvisor::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    zvec[i][0] = buf[m++];
    zvec[i][1] = buf[m++];
    zvec[i][2] = buf[m++];
  }
}

int FixDtAdvisor::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  if (comm_mode == 1) {
    for (int i = first; i < first + n; i++) {
      buf[m++] = yvec[i][0];
      buf[m++] = yvec[i][1];
      buf[m++] = yvec[i][2];
    }
    return m;
  }
  for (int i = first; i < first + n; i++) {
    buf[m++] = diag[i];
    buf[m++] = off[i];
    buf[m++] = cdiag[i];
    buf[m++] = coff[i];
  }
  return m;
}

void FixDtAdvisor::unpack_reverse_comm(int n, int *list_, double *buf)
{
  int m = 0;
  if (comm_mode == 1) {
    for (int i = 0; i < n; i++) {
      yvec[list_[i]][0] += buf[m++];
      yvec[list_[i]][1] += buf[m++];
      yvec[list_[i]][2] += buf[m++];
    }
    return;
  }
  for (int i = 0; i < n; i++) {
    diag[list_[i]] += buf[m++];
    off[list_[i]] += buf[m++];
    cdiag[list_[i]] += buf[m++];
    coff[list_[i]] += buf[m++];
  }
}

double FixDtAdvisor::memory_usage()
{
  return (bond_gamma.size() + pair_gamma.size()) * sizeof(double);    // (the rest: release_work())
}

/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   compute cement/selfweight: can the cemented structure carry the forces
   on its atoms now (its own weight after the set)? The static displacement
   u of the linearised bond network on the ground, K u = f, and each cement
   bond's force there against its cohesive strength.
   See doc/compute_cement_selfweight.rst.
------------------------------------------------------------------------- */

#include "compute_cement_selfweight.h"

#include "bond_cement.h"
#include "fix_ground.h"
#include "hybrid_substyles.h"
#include "range_checks.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

static const char *const WHO = "Compute cement/selfweight";

/* ---------------------------------------------------------------------- */

ComputeCementSelfweight::ComputeCementSelfweight(LAMMPS *_lmp, int narg, char **arg) :
    Compute(_lmp, narg, arg), ground_id(nullptr), ground(nullptr), support(-1.0), tol(1e-8),
    maxiter(20000), dynamic_factor(2.0), report(1), cement(nullptr),
    ground_n{0.0, 0.0, 0.0}, ground_kn(0.0), ground_kt(0.0), comm_buf(nullptr), vec{},
    evaluated_step(-1)
{
  const std::string usage = "expected 'compute ID group cement/selfweight ground FIX-ID support "
                            "DIST [tol T] [maxiter N] [dynamic F] [report yes|no]'";
  int iarg = 3;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 1 >= narg)
      error->all(FLERR, "{}: keyword '{}' needs a value; {}", WHO, key, usage);
    const char *value = arg[iarg + 1];
    if (key == "ground") {
      delete[] ground_id;
      ground_id = utils::strdup(value);
    } else if (key == "support") {
      support = utils::numeric(FLERR, value, false, lmp);
      RangeCheck::finite_nonnegative(error, FLERR, WHO, "support", support, value);
    } else if (key == "tol") {
      tol = utils::numeric(FLERR, value, false, lmp);
      if (!std::isfinite(tol) || tol <= 0.0 || tol >= 1.0)
        error->all(FLERR, "{}: tol = {} is out of range (must be > 0 and < 1)", WHO, value);
    } else if (key == "maxiter") {
      maxiter = utils::inumeric(FLERR, value, false, lmp);
      if (maxiter < 1) error->all(FLERR, "{}: maxiter = {} is out of range (must be >= 1)", WHO, value);
    } else if (key == "dynamic") {
      dynamic_factor = utils::numeric(FLERR, value, false, lmp);
      if (!std::isfinite(dynamic_factor) || dynamic_factor < 1.0 || dynamic_factor > 2.0)
        error->all(FLERR, "{}: dynamic = {} is out of range (must be >= 1 and <= 2)", WHO, value);
    } else if (key == "report") {
      report = utils::logical(FLERR, value, false, lmp);
    } else {
      error->all(FLERR, "{}: unknown keyword '{}'; {}", WHO, key, usage);
    }
    iarg += 2;
  }
  if (!ground_id) error->all(FLERR, "{}: the keyword ground is required; {}", WHO, usage);
  if (support < 0.0) error->all(FLERR, "{}: the keyword support is required; {}", WHO, usage);
  if (!atom->molecular) error->all(FLERR, "{} needs an atom style with bonds", WHO);

  scalar_flag = vector_flag = 1;
  size_vector = 8;
  extscalar = 1;
  // the counts (1, 2, 4, 8) are sums over the processors, the rest intensive
  extvector = -1;
  extlist = new int[size_vector]{1, 1, 0, 1, 0, 0, 0, 1};
  vector = vec;
  comm_forward = 3;
  comm_reverse = 3;
}

/* ---------------------------------------------------------------------- */

ComputeCementSelfweight::~ComputeCementSelfweight()
{
  delete[] ground_id;
  delete[] extlist;
}

/* ---------------------------------------------------------------------- */

void ComputeCementSelfweight::init()
{
  cement = nullptr;
  for (Bond *b : CementHybrid::bond_styles(force->bond))
    if (!cement) cement = dynamic_cast<BondCement *>(b);
  if (!cement) error->all(FLERR, "{} needs bond_style cement (alone or in bond_style hybrid)", WHO);

  Fix *fix = modify->get_fix_by_id(ground_id);
  if (!fix) error->all(FLERR, "{}: no fix with ID '{}' (the keyword ground)", WHO, ground_id);
  ground = dynamic_cast<FixGround *>(fix);
  if (!ground)
    error->all(FLERR, "{}: fix '{}' is a fix {}, not a fix ground (the keyword ground)", WHO,
               ground_id, fix->style);
  int dim = 0;
  const int *plane_dim = (const int *) ground->extract("plane_dim", dim);
  if (!plane_dim)
    error->all(FLERR, "{}: fix ground '{}' is a sphere; the check supports a plane ground only",
               WHO, ground_id);
}

/* ---------------------------------------------------------------------- */

double ComputeCementSelfweight::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  if (evaluated_step != update->ntimestep) evaluate();
  scalar = vec[0];
  return scalar;
}

/* ---------------------------------------------------------------------- */

void ComputeCementSelfweight::compute_vector()
{
  invoked_vector = update->ntimestep;
  if (evaluated_step != update->ntimestep) evaluate();
}

/* ----------------------------------------------------------------------
   every bond of the bond list, linearised about the positions now: its force
   and the slopes of its force on each side of its length (one-sided
   differences of the bond style's single(), so that a cement bond at its
   rest length has its stop's slope k1 under compression and its cohesion's
   k2 under tension, and any bond style of a hybrid is taken as it is)
------------------------------------------------------------------------- */

void ComputeCementSelfweight::linearise()
{
  double **x = atom->x;
  const int nlocal = atom->nlocal;
  const tagint *tag = atom->tag;
  const int nbond = neighbor->nbondlist;
  int **bondlist = neighbor->bondlist;
  links.clear();
  links.reserve(nbond);
  for (int n = 0; n < nbond; n++) {
    const int type = bondlist[n][2];
    if (type <= 0) continue;
    Link l;
    l.i1 = bondlist[n][0];
    l.i2 = bondlist[n][1];
    double del[3];
    for (int d = 0; d < 3; d++) del[d] = x[l.i1][d] - x[l.i2][d];
    const double rsq = del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
    l.r = sqrt(rsq);
    if (l.r <= 0.0) continue;
    for (int d = 0; d < 3; d++) l.e[d] = del[d] / l.r;
    double fforce = 0.0;
    const double h = 1e-7 * l.r;
    force->bond->single(type, rsq, l.i1, l.i2, fforce);
    l.force = fforce * l.r;
    force->bond->single(type, (l.r + h) * (l.r + h), l.i1, l.i2, fforce);
    l.k_stretch = -(fforce * (l.r + h) - l.force) / h;
    force->bond->single(type, (l.r - h) * (l.r - h), l.i1, l.i2, fforce);
    l.k_squeeze = -(l.force - fforce * (l.r - h)) / h;
    l.strength = -1.0;
    if (type <= atom->nbondtypes && cement->setflag[type]) {
      // once per bond over the processors (newton_bond off lists a bond with a ghost twice)
      const bool counted = force->newton_bond || l.i2 < nlocal || tag[l.i1] < tag[l.i2];
      if (counted) {
        cement->single(type, rsq, l.i1, l.i2, fforce);
        const double r0 = cement->svector[0];
        const int zone = static_cast<int>(cement->svector[1]);
        // a bond already beyond its cohesion zone holds nothing
        l.strength = (zone <= CementKernel::ZONE_COHESION) ? cement->cohesive_strength(type, r0) : 0.0;
      }
    }
    l.stretched = -1;
    links.push_back(l);
  }
}

/* ----------------------------------------------------------------------
   q = K p for the local atoms: each bond's tangent stiffness along it
   (k ee^T) and its force's across it (-F/r (I - ee^T): a compressed strut
   softens sideways, a stretched link stiffens), and the ground's kn along
   its normal and kt across it at the masses that rest on it. p and q hold
   3 values per local and ghost atom; p's ghosts are filled here.
------------------------------------------------------------------------- */

void ComputeCementSelfweight::multiply(std::vector<double> &p, std::vector<double> &q)
{
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int newton_bond = force->newton_bond;
  comm_buf = p.data();
  comm->forward_comm(this);
  std::fill(q.begin(), q.begin() + 3 * nall, 0.0);
  for (const Link &l : links) {
    const double k = (l.stretched < 0) ? 0.5 * (l.k_stretch + l.k_squeeze)
                                       : (l.stretched ? l.k_stretch : l.k_squeeze);
    const double g = -l.force / l.r;
    const double *p1 = &p[3 * l.i1];
    const double *p2 = &p[3 * l.i2];
    const double dp[3] = {p1[0] - p2[0], p1[1] - p2[1], p1[2] - p2[2]};
    const double along = l.e[0] * dp[0] + l.e[1] * dp[1] + l.e[2] * dp[2];
    double fq[3];
    for (int d = 0; d < 3; d++) fq[d] = k * along * l.e[d] + g * (dp[d] - along * l.e[d]);
    if (newton_bond || l.i1 < nlocal)
      for (int d = 0; d < 3; d++) q[3 * l.i1 + d] += fq[d];
    if (newton_bond || l.i2 < nlocal)
      for (int d = 0; d < 3; d++) q[3 * l.i2 + d] -= fq[d];
  }
  if (newton_bond) {
    comm_buf = q.data();
    comm->reverse_comm(this);
  }
  const int *mask = atom->mask;
  for (int i = 0; i < nlocal; i++) {
    double *qi = &q[3 * i];
    if (!(mask[i] & groupbit)) {
      qi[0] = qi[1] = qi[2] = 0.0;
      continue;
    }
    if (!supported[i]) continue;
    const double *pi = &p[3 * i];
    const double pn = pi[0] * ground_n[0] + pi[1] * ground_n[1] + pi[2] * ground_n[2];
    for (int d = 0; d < 3; d++)
      qi[d] += ground_kn * pn * ground_n[d] + ground_kt * (pi[d] - pn * ground_n[d]);
  }
}

/* ---------------------------------------------------------------------- */

double ComputeCementSelfweight::dot_local(const std::vector<double> &a, const std::vector<double> &b)
{
  const int n3 = 3 * atom->nlocal;
  double local = 0.0, all = 0.0;
  for (int m = 0; m < n3; m++) local += a[m] * b[m];
  MPI_Allreduce(&local, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

/* ----------------------------------------------------------------------
   K u = b by conjugate gradients preconditioned with K's diagonal, from
   the u given; returns the iterations (negative: K not positive definite
   along a search direction, the structure has a mechanism or buckles)
------------------------------------------------------------------------- */

int ComputeCementSelfweight::solve(const std::vector<double> &b, std::vector<double> &u,
                                   double &residual)
{
  const int n3 = 3 * atom->nlocal;
  const size_t nall3 = 3 * (size_t) (atom->nlocal + atom->nghost);
  std::vector<double> r(nall3, 0.0), z(nall3, 0.0), p(nall3, 0.0), q(nall3, 0.0);
  multiply(u, q);
  for (int m = 0; m < n3; m++) r[m] = b[m] - q[m];
  const double bnorm = sqrt(dot_local(b, b));
  residual = 0.0;
  if (bnorm == 0.0) {
    std::fill(u.begin(), u.end(), 0.0);
    return 0;
  }
  for (int m = 0; m < n3; m++) z[m] = r[m] / diag[m];
  for (int m = 0; m < n3; m++) p[m] = z[m];
  double rz = dot_local(r, z);
  residual = sqrt(dot_local(r, r)) / bnorm;
  int iter = 0;
  while (residual > tol && iter < maxiter) {
    multiply(p, q);
    const double pq = dot_local(p, q);
    if (!(pq > 0.0)) return -(iter + 1);
    const double alpha = rz / pq;
    for (int m = 0; m < n3; m++) {
      u[m] += alpha * p[m];
      r[m] -= alpha * q[m];
      z[m] = r[m] / diag[m];
    }
    const double rz_new = dot_local(r, z);
    const double beta = rz_new / rz;
    rz = rz_new;
    for (int m = 0; m < n3; m++) p[m] = z[m] + beta * p[m];
    residual = sqrt(dot_local(r, r)) / bnorm;
    ++iter;
  }
  return iter;
}

/* ---------------------------------------------------------------------- */

void ComputeCementSelfweight::evaluate()
{
  evaluated_step = update->ntimestep;
  if (!cement || !ground) init();
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const size_t nall3 = 3 * (size_t) nall;
  const int *mask = atom->mask;
  double **x = atom->x;
  double **f = atom->f;

  // the ground: the masses of its group within `support` of the plane rest on it
  int dim = 0;
  const int plane_dim = *(const int *) ground->extract("plane_dim", dim);
  const double plane_coord = *(const double *) ground->extract("plane_coord", dim);
  const int side_lo = *(const int *) ground->extract("plane_side_lo", dim);
  ground_kn = *(const double *) ground->extract("kn", dim);
  ground_kt = *(const double *) ground->extract("kt", dim);
  ground_n[0] = ground_n[1] = ground_n[2] = 0.0;
  ground_n[plane_dim] = side_lo ? 1.0 : -1.0;
  supported.assign(nlocal, 0);
  double nsupported_local = 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit) || !(mask[i] & ground->groupbit)) continue;
    const double height = side_lo ? x[i][plane_dim] - plane_coord : plane_coord - x[i][plane_dim];
    if (height <= support) {
      supported[i] = 1;
      nsupported_local += 1.0;
    }
  }

  linearise();

  // the preconditioner: K's diagonal (ghost parts summed onto their owners)
  diag.assign(nall3, 0.0);
  for (const Link &l : links) {
    const double k = std::fabs(0.5 * (l.k_stretch + l.k_squeeze));
    const double g = std::fabs(l.force / l.r);
    for (int d = 0; d < 3; d++) {
      const double kd = k * l.e[d] * l.e[d] + g * (1.0 - l.e[d] * l.e[d]);
      if (force->newton_bond || l.i1 < nlocal) diag[3 * l.i1 + d] += kd;
      if (force->newton_bond || l.i2 < nlocal) diag[3 * l.i2 + d] += kd;
    }
  }
  if (force->newton_bond) {
    comm_buf = diag.data();
    comm->reverse_comm(this);
  }
  for (int i = 0; i < nlocal; i++)
    for (int d = 0; d < 3; d++) {
      if (supported[i])
        diag[3 * i + d] += ground_kn * ground_n[d] * ground_n[d] +
            ground_kt * (1.0 - ground_n[d] * ground_n[d]);
      if (!(diag[3 * i + d] > 0.0)) diag[3 * i + d] = 1.0;
    }

  // the load: the force on each atom of the group now (gravity, contacts, bonds out of balance)
  std::vector<double> b(nall3, 0.0), u(nall3, 0.0);
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit)
      for (int d = 0; d < 3; d++) b[3 * i + d] = f[i][d];

  // a cement bond's slope differs in tension and compression: solve again with each bond's
  // slope on the side its extension came out, until no bond changes side (a few passes)
  int iterations = 0, failed = 0;
  double residual = 0.0;
  for (int pass = 0; pass < 6; pass++) {
    const int it = solve(b, u, residual);
    if (it < 0) {
      failed = 1;
      iterations += -it;
      break;
    }
    iterations += it;
    comm_buf = u.data();
    comm->forward_comm(this);
    int changed_local = 0, changed = 0;
    for (Link &l : links) {
      if (l.k_stretch == l.k_squeeze) continue;
      double ext = 0.0;
      for (int d = 0; d < 3; d++) ext += l.e[d] * (u[3 * l.i1 + d] - u[3 * l.i2 + d]);
      const int side = (ext >= 0.0) ? 1 : 0;
      if (side != l.stretched) ++changed_local;
      l.stretched = side;
    }
    MPI_Allreduce(&changed_local, &changed, 1, MPI_INT, MPI_SUM, world);
    if (changed == 0) break;
  }

  // each cement bond at the static displacement, and with the change of its force multiplied by
  // the dynamic factor (a load that comes on at once overshoots its static response: twice it for
  // an undamped linear structure)
  comm_buf = u.data();
  comm->forward_comm(this);
  double counts_local[3] = {0.0, 0.0, 0.0};    // will not hold, more at risk, checked
  double worst_local[3] = {-1.0, 0.0, 0.0};    // ratio, tension, strength
  tagint worst_tags[2] = {0, 0};
  double umax_local = 0.0;
  for (int i = 0; i < nlocal; i++) {
    const double *ui = &u[3 * i];
    umax_local = std::max(umax_local, sqrt(ui[0] * ui[0] + ui[1] * ui[1] + ui[2] * ui[2]));
  }
  for (const Link &l : links) {
    if (l.strength < 0.0) continue;
    double ext = 0.0;
    for (int d = 0; d < 3; d++) ext += l.e[d] * (u[3 * l.i1 + d] - u[3 * l.i2 + d]);
    const double k = (l.stretched < 0) ? 0.5 * (l.k_stretch + l.k_squeeze)
                                       : (l.stretched ? l.k_stretch : l.k_squeeze);
    const double tension_static = -(l.force - k * ext);
    const double tension_sudden = -(l.force - dynamic_factor * k * ext);
    counts_local[2] += 1.0;
    if (tension_static > l.strength)
      counts_local[0] += 1.0;
    else if (tension_sudden > l.strength)
      counts_local[1] += 1.0;
    const double ratio = (l.strength > 0.0) ? tension_static / l.strength : HUGE_VAL;
    if (ratio > worst_local[0]) {
      worst_local[0] = ratio;
      worst_local[1] = tension_static;
      worst_local[2] = l.strength;
      worst_tags[0] = atom->tag[l.i1];
      worst_tags[1] = atom->tag[l.i2];
    }
  }
  double counts[3], nsupported = 0.0, umax = 0.0;
  MPI_Allreduce(counts_local, counts, 3, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&nsupported_local, &nsupported, 1, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&umax_local, &umax, 1, MPI_DOUBLE, MPI_MAX, world);
  // the most loaded bond: its ratio with the rank that holds it
  struct {
    double value;
    int rank;
  } mine{worst_local[0], comm->me}, best{0.0, 0};
  MPI_Allreduce(&mine, &best, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  double worst[3] = {worst_local[0], worst_local[1], worst_local[2]};
  MPI_Bcast(worst, 3, MPI_DOUBLE, best.rank, world);
  MPI_Bcast(worst_tags, 2, MPI_LMP_TAGINT, best.rank, world);

  // nothing is kept between evaluations (a large wall's bonds would hold 80 bytes each)
  std::vector<Link>().swap(links);
  std::vector<double>().swap(diag);
  std::vector<int>().swap(supported);

  vec[0] = counts[0];
  vec[1] = counts[1];
  vec[2] = (counts[2] > 0.0) ? worst[0] : 0.0;
  vec[3] = counts[2];
  vec[4] = iterations;
  vec[5] = residual;
  vec[6] = umax;
  vec[7] = nsupported;

  if (report && comm->me == 0)
    utils::logmesg(lmp,
                   "Compute cement/selfweight: {} cement bonds, {} masses on the ground: {} will not "
                   "hold the static load, {} more not if it comes on at once (x{}); most loaded "
                   "{}-{} at {:.4g} of its strength {:.4g} (static solve: {} iterations, residual "
                   "{:.2g}, largest displacement {:.4g})\n",
                   counts[2], nsupported, counts[0], counts[1], dynamic_factor, worst_tags[0],
                   worst_tags[1], vec[2], worst[2], iterations, residual, umax);
  if (comm->me == 0) {
    if (failed)
      error->warning(FLERR,
                     "{}: the static solve met a direction of no stiffness after {} iterations: "
                     "the structure has a mechanism or buckles under this load", WHO, iterations);
    else if (residual > tol)
      error->warning(FLERR, "{}: the static solve stopped at residual {:.3g} after {} iterations "
                     "(tol {}): raise maxiter", WHO, residual, iterations, tol);
    if (counts[0] > 0.0)
      error->warning(FLERR,
                     "{}: {} of {} cement bonds will not hold the static load ({} more not if it "
                     "comes on at once): the structure cannot carry its own weight", WHO,
                     counts[0], counts[2], counts[1]);
    else if (counts[1] > 0.0)
      error->warning(FLERR,
                     "{}: {} of {} cement bonds will not hold the load if it comes on at once "
                     "(x{}): the structure carries its own weight only if it is applied slowly",
                     WHO, counts[1], counts[2], dynamic_factor);
  }
}

/* ---------------------------------------------------------------------- */

int ComputeCementSelfweight::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/,
                                               int * /*pbc*/)
{
  int m = 0;
  for (int k = 0; k < n; k++) {
    const double *v = &comm_buf[3 * list[k]];
    buf[m++] = v[0];
    buf[m++] = v[1];
    buf[m++] = v[2];
  }
  return m;
}

/* ---------------------------------------------------------------------- */

void ComputeCementSelfweight::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    double *v = &comm_buf[3 * i];
    v[0] = buf[m++];
    v[1] = buf[m++];
    v[2] = buf[m++];
  }
}

/* ---------------------------------------------------------------------- */

int ComputeCementSelfweight::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    const double *v = &comm_buf[3 * i];
    buf[m++] = v[0];
    buf[m++] = v[1];
    buf[m++] = v[2];
  }
  return m;
}

/* ---------------------------------------------------------------------- */

void ComputeCementSelfweight::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; k++) {
    double *v = &comm_buf[3 * list[k]];
    v[0] += buf[m++];
    v[1] += buf[m++];
    v[2] += buf[m++];
  }
}

/* ---------------------------------------------------------------------- */

double ComputeCementSelfweight::memory_usage()
{
  return (double) links.capacity() * sizeof(Link) + (double) diag.capacity() * sizeof(double) +
      (double) supported.capacity() * sizeof(int);
}

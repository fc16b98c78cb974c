/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)

   pair_style bumper: the visco-elastic bumpers between masses (paper 5.2,
   SPEC 1.3). For r < L: F = max(0, k (L - r) - gamma v_n) along the line of
   centres, E = k (L - r)^2 / 2; nothing beyond L. See doc/pair_bumper.rst.
------------------------------------------------------------------------- */

#include "pair_bumper.h"

#include "bumper.h"
#include "cement_compat.h"
#include "hybrid_substyles.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "respa.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using CementKernel::Bumper;

/* ---------------------------------------------------------------------- */

PairBumper::PairBumper(LAMMPS *_lmp) :
    Pair(_lmp), cut_global(0.0), k(nullptr), L(nullptr), gamma(nullptr), cut(nullptr),
    Lsq(nullptr), dt_level(1.0)
{
  born_matrix_enable = 1;
  writedata = 1;
  // compute pair/local: p1 = overlap L - r (0 if none), p2 = normal speed v_n; but none inside
  // a plain pair_style hybrid on a LAMMPS whose PairHybrid::copy_svector() would crash on them
  // (cement_compat.h)
  const bool plain_hybrid = force->pair && utils::strmatch(force->pair_style, "^hybrid$");
  single_extra = CementCompat::pair_single_extra_for(plain_hybrid, 2);
  svector = new double[2];
}

/* ---------------------------------------------------------------------- */

PairBumper::~PairBumper()
{
  if (copymode) return;
  delete[] svector;
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(k);
    memory->destroy(L);
    memory->destroy(gamma);
    memory->destroy(cut);
    memory->destroy(Lsq);
  }
}

/* ---------------------------------------------------------------------- */

void PairBumper::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  // as LAMMPS's OPT styles: the energy and the tallies are compiled out when not asked for
  if (evflag) {
    if (force->newton_pair) eval<1, 1>();
    else eval<1, 0>();
  } else {
    if (force->newton_pair) eval<0, 1>();
    else eval<0, 0>();
  }

  if (vflag_fdotr) virial_fdotr_compute();
}

/* ---------------------------------------------------------------------- */

template <int EVFLAG, int NEWTON_PAIR> void PairBumper::eval()
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const double *special_lj = force->special_lj;

  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  double power = 0.0;    // of the dashpots, this processor's part

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    const double *Lsqi = Lsq[itype];
    const double *ki = k[itype], *Li = L[itype], *gammai = gamma[itype];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2];
    double fxtmp = 0.0, fytmp = 0.0, fztmp = 0.0;

    for (int jj = 0; jj < jnum; jj++) {
      int j = jlist[jj];
      const double factor_lj = special_lj[sbmask(j)];
      j &= NEIGHMASK;

      // the contact test first: most neighbours are not touching
      const double delx = xi - x[j][0];
      const double dely = yi - x[j][1];
      const double delz = zi - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const int jtype = type[j];
      if (rsq >= Lsqi[jtype] || factor_lj == 0.0) continue;

      double fpair, ebump;
      if (gammai[jtype] != 0.0) {
        const Bumper law{ki[jtype], Li[jtype], gammai[jtype]};
        const double dxdv =
            delx * (v[i][0] - v[j][0]) + dely * (v[i][1] - v[j][1]) + delz * (v[i][2] - v[j][2]);
        double pdamp;
        ebump = factor_lj * CementKernel::bumper_pair(law, rsq, dxdv, fpair, &pdamp);
        // counted once over all processors, as ev_tally() counts the energy
        power += (NEWTON_PAIR || j < nlocal) ? factor_lj * pdamp : 0.5 * factor_lj * pdamp;
      } else {
        ebump = factor_lj * CementKernel::bumper_pair_elastic(ki[jtype], Li[jtype], rsq, fpair);
      }
      fpair *= factor_lj;

      fxtmp += delx * fpair;
      fytmp += dely * fpair;
      fztmp += delz * fpair;
      if (NEWTON_PAIR || j < nlocal) {
        f[j][0] -= delx * fpair;
        f[j][1] -= dely * fpair;
        f[j][2] -= delz * fpair;
      }

      if (EVFLAG) ev_tally(i, j, nlocal, NEWTON_PAIR, ebump, 0.0, fpair, delx, dely, delz);
    }
    f[i][0] += fxtmp;
    f[i][1] += fytmp;
    f[i][2] += fztmp;
  }

  // the dissipation ledger, once per step of the dynamics (not in a minimization)
  if (update->whichflag == 1) ledger.add(power, update->setupflag ? 0.0 : update->dt * dt_level);
}

/* ---------------------------------------------------------------------- */

void PairBumper::allocate()
{
  allocated = 1;
  const int np1 = atom->ntypes + 1;

  memory->create(setflag, np1, np1, "pair:setflag");
  for (int i = 1; i < np1; i++)
    for (int j = i; j < np1; j++) setflag[i][j] = 0;

  memory->create(cutsq, np1, np1, "pair:cutsq");
  memory->create(k, np1, np1, "pair:k");
  memory->create(L, np1, np1, "pair:L");
  memory->create(gamma, np1, np1, "pair:gamma");
  memory->create(cut, np1, np1, "pair:cut");
  memory->create(Lsq, np1, np1, "pair:Lsq");
}

/* ----------------------------------------------------------------------
   pair_style bumper Rc
------------------------------------------------------------------------- */

void PairBumper::settings(int narg, char **arg)
{
  if (narg != 1)
    error->all(FLERR, "Illegal pair_style bumper command: expected 'pair_style bumper Rc', got {} "
               "args", narg);

  const double cut_one = utils::numeric(FLERR, arg[0], false, lmp);
  validate_cutoff("Pair_style bumper", cut_one, arg[0]);
  cut_global = cut_one;

  // a new global cutoff applies to the pairs already set, as pair_style lj/cut does;
  // a pair whose threshold no longer fits is reported by init_one()
  if (allocated)
    for (int i = 1; i <= atom->ntypes; i++)
      for (int j = i; j <= atom->ntypes; j++)
        if (setflag[i][j]) cut[i][j] = cut_global;
}

/* ----------------------------------------------------------------------
   pair_coeff I J k L [gamma [cutoff]]
------------------------------------------------------------------------- */

void PairBumper::coeff(int narg, char **arg)
{
  if (narg < 4 || narg > 6)
    error->all(FLERR, "Incorrect number of args for pair_coeff bumper: expected "
               "'pair_coeff I J k L [gamma [cutoff]]', got {} args", narg);
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  const double k_one = utils::numeric(FLERR, arg[2], false, lmp);
  const double L_one = utils::numeric(FLERR, arg[3], false, lmp);
  const double gamma_one = (narg > 4) ? utils::numeric(FLERR, arg[4], false, lmp) : 0.0;
  const double cut_one = (narg > 5) ? utils::numeric(FLERR, arg[5], false, lmp) : cut_global;

  // as typed, for the messages; the cutoff's default is the global one
  const std::string cut_text = (narg > 5) ? std::string(arg[5]) : fmt::format("{}", cut_global);
  char *text[4] = {arg[2], arg[3], (narg > 4) ? arg[4] : (char *) "0",
                   const_cast<char *>(cut_text.c_str())};
  validate(fmt::format("Pair_coeff bumper {} {}", arg[0], arg[1]), k_one, L_one, gamma_one,
           cut_one, text);

  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      k[i][j] = k_one;
      L[i][j] = L_one;
      gamma[i][j] = gamma_one;
      cut[i][j] = cut_one;
      setflag[i][j] = 1;
      count++;
    }
  }
  if (count == 0)
    error->all(FLERR, "Incorrect args for pair_coeff bumper: no type pairs in {} {}", arg[0],
               arg[1]);
}

/* ----------------------------------------------------------------------
   damping needs the velocities of ghost atoms
------------------------------------------------------------------------- */

void PairBumper::init_style()
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (setflag[i][j] && gamma[i][j] > 0.0 && !comm->ghost_velocity)
        error->all(FLERR,
                   "Pair style bumper with gamma > 0 (types {} {}) needs the velocities of ghost "
                   "atoms: use 'comm_modify vel yes'", i, j);
  neighbor->add_request(this);

  // with rRESPA the bumpers act, and dissipate, at their level's timestep: that of the pair
  // style, or the one run_style respa's 'hybrid' keyword gives this sub-style
  dt_level = 1.0;
  if (update->whichflag == 1 && utils::strmatch(update->integrate_style, "^respa")) {
    auto *respa = dynamic_cast<Respa *>(update->integrate);
    if (respa) {
      int level = respa->level_pair;
      if (respa->nhybrid_styles > 0) {
        const auto styles = CementHybrid::pair_styles(force->pair);
        for (int m = 0; m < (int) styles.size() && m < respa->nhybrid_styles; m++)
          if (styles[m] == this) level = respa->hybrid_level[m];
      }
      if (level >= 0) dt_level = respa->step[level] / respa->step[respa->nlevels - 1];
    }
  }
}

/* ----------------------------------------------------------------------
   the checks of pair_coeff, also for the values read from a restart file and
   those fix adapt sets: every bad value is named with its allowed range
------------------------------------------------------------------------- */

// largest length whose square is a finite double (sqrt(DBL_MAX) = 1.34e154, rounded down)
static constexpr double LENGTH_MAX = 1.0e154;

void PairBumper::validate(const std::string &who, double k_one, double L_one, double gamma_one,
                          double cut_one, char **text)
{
  auto shown = [&](int m, double value) {
    return text ? std::string(text[m]) : fmt::format("{}", value);
  };
  if (!std::isfinite(k_one) || k_one < 0.0)
    error->all(FLERR, "{}: k = {} is out of range (must be finite and >= 0)", who, shown(0, k_one));
  if (!std::isfinite(L_one) || L_one <= 0.0)
    error->all(FLERR, "{}: L = {} is out of range (must be finite and > 0)", who, shown(1, L_one));
  if (!std::isfinite(gamma_one) || gamma_one < 0.0)
    error->all(FLERR, "{}: gamma = {} is out of range (must be finite and >= 0)", who,
               shown(2, gamma_one));
  if (!std::isfinite(cut_one) || cut_one <= 0.0)
    error->all(FLERR, "{}: cutoff = {} is out of range (must be finite and > 0)", who,
               shown(3, cut_one));
  if (cut_one < L_one)
    error->all(FLERR,
               "{}: the cutoff {} is smaller than the threshold L = {}: the bumper would be cut "
               "off (use a cutoff >= L)", who, shown(3, cut_one), shown(1, L_one));
  // derived quantities: the squares the inner loop and the neighbour lists use, the force and
  // the energy of a full overlap (r = 0)
  if (cut_one > LENGTH_MAX)
    error->all(FLERR, "{}: cutoff = {} is out of range (must be <= {:g}: its square overflows)",
               who, shown(3, cut_one), LENGTH_MAX);
  const double fmax = k_one * L_one, emax = 0.5 * fmax * L_one;
  if (!std::isfinite(fmax) || !std::isfinite(emax))
    error->all(FLERR,
               "{}: k = {} with L = {} overflows: the force k L = {} or the energy k L^2 / 2 = {} "
               "of a full overlap is not a finite number (use a smaller k or L)",
               who, shown(0, k_one), shown(1, L_one), fmax, emax);
}

void PairBumper::validate_cutoff(const std::string &who, double rc, const char *text)
{
  const std::string shown = text ? std::string(text) : fmt::format("{}", rc);
  if (!std::isfinite(rc) || rc <= 0.0)
    error->all(FLERR, "{}: cutoff Rc = {} is out of range (must be finite and > 0)", who, shown);
  if (rc > LENGTH_MAX)
    error->all(FLERR, "{}: cutoff Rc = {} is out of range (must be <= {:g}: its square overflows)",
               who, shown, LENGTH_MAX);
}

/* ----------------------------------------------------------------------
   unlike types: series springs and dashpots, mean threshold (kernels/bumper.h);
   pair_modify mix does not apply. The mean of the cutoffs is never smaller
   than the mean of the thresholds.
------------------------------------------------------------------------- */

double PairBumper::init_one(int i, int j)
{
  // the coefficients are checked again here as at pair_coeff: fix adapt changes them (and
  // calls this through reinit()), a later pair_style may change the global cutoff
  if (setflag[i][j] == 0) {
    k[i][j] = CementKernel::bumper_mix_series(k[i][i], k[j][j]);
    gamma[i][j] = CementKernel::bumper_mix_series(gamma[i][i], gamma[j][j]);
    L[i][j] = CementKernel::bumper_mix_threshold(L[i][i], L[j][j]);
    cut[i][j] = 0.5 * cut[i][i] + 0.5 * cut[j][j];
    validate(fmt::format("Pair bumper types {} {} (mixed from types {} {} and {} {})", i, j, i, i,
                         j, j),
             k[i][j], L[i][j], gamma[i][j], cut[i][j]);
  } else {
    validate(fmt::format("Pair bumper types {} {} (as changed since pair_coeff: by fix adapt or "
                         "a new global cutoff)", i, j),
             k[i][j], L[i][j], gamma[i][j], cut[i][j]);
  }
  // fix adapt may switch the damping on during a run
  if (gamma[i][j] > 0.0 && !comm->ghost_velocity)
    error->all(FLERR,
               "Pair style bumper with gamma = {} > 0 (types {} {}) needs the velocities of ghost "
               "atoms: use 'comm_modify vel yes'", gamma[i][j], i, j);

  k[j][i] = k[i][j];
  L[j][i] = L[i][j];
  gamma[j][i] = gamma[i][j];
  cut[j][i] = cut[i][j];
  Lsq[i][j] = Lsq[j][i] = L[i][j] * L[i][j];
  return cut[i][j];
}

/* ---------------------------------------------------------------------- */

void PairBumper::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) {
        fwrite(&k[i][j], sizeof(double), 1, fp);
        fwrite(&L[i][j], sizeof(double), 1, fp);
        fwrite(&gamma[i][j], sizeof(double), 1, fp);
        fwrite(&cut[i][j], sizeof(double), 1, fp);
      }
    }
}

/* ---------------------------------------------------------------------- */

void PairBumper::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();

  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (setflag[i][j] == 1) {
        if (me == 0) {
          utils::sfread(FLERR, &k[i][j], sizeof(double), 1, fp, nullptr, error);
          utils::sfread(FLERR, &L[i][j], sizeof(double), 1, fp, nullptr, error);
          utils::sfread(FLERR, &gamma[i][j], sizeof(double), 1, fp, nullptr, error);
          utils::sfread(FLERR, &cut[i][j], sizeof(double), 1, fp, nullptr, error);
        }
        MPI_Bcast(&k[i][j], 1, MPI_DOUBLE, 0, world);
        MPI_Bcast(&L[i][j], 1, MPI_DOUBLE, 0, world);
        MPI_Bcast(&gamma[i][j], 1, MPI_DOUBLE, 0, world);
        MPI_Bcast(&cut[i][j], 1, MPI_DOUBLE, 0, world);
        // as at pair_coeff: a damaged file must not run
        validate(fmt::format("Pair bumper types {} {} in the restart file", i, j), k[i][j],
                 L[i][j], gamma[i][j], cut[i][j]);
      } else if (setflag[i][j] != 0) {
        error->all(FLERR,
                   "Pair bumper types {} {} in the restart file: corrupt entry (set flag {}, "
                   "must be 0 or 1): the file is damaged or was not written by pair_style bumper",
                   i, j, setflag[i][j]);
      }
    }
}

/* ---------------------------------------------------------------------- */

void PairBumper::write_restart_settings(FILE *fp)
{
  fwrite(&cut_global, sizeof(double), 1, fp);
  fwrite(&offset_flag, sizeof(int), 1, fp);
  fwrite(&mix_flag, sizeof(int), 1, fp);
}

/* ---------------------------------------------------------------------- */

void PairBumper::read_restart_settings(FILE *fp)
{
  if (comm->me == 0) {
    utils::sfread(FLERR, &cut_global, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &offset_flag, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &mix_flag, sizeof(int), 1, fp, nullptr, error);
  }
  MPI_Bcast(&cut_global, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&offset_flag, 1, MPI_INT, 0, world);
  MPI_Bcast(&mix_flag, 1, MPI_INT, 0, world);
  validate_cutoff("Pair_style bumper in the restart file", cut_global);
  if ((offset_flag != 0 && offset_flag != 1) || mix_flag < 0 || mix_flag > 2)
    error->all(FLERR,
               "Pair_style bumper in the restart file: corrupt settings (offset flag {}, mix flag "
               "{}): the file is damaged or was not written by pair_style bumper",
               offset_flag, mix_flag);
}

/* ----------------------------------------------------------------------
   full precision, so that a data-file round trip gives the same forces
------------------------------------------------------------------------- */

void PairBumper::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    fprintf(fp, "%d %.17g %.17g %.17g %.17g\n", i, k[i][i], L[i][i], gamma[i][i], cut[i][i]);
}

/* ---------------------------------------------------------------------- */

void PairBumper::write_data_all(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      fprintf(fp, "%d %d %.17g %.17g %.17g %.17g\n", i, j, k[i][j], L[i][j], gamma[i][j],
              cut[i][j]);
}

/* ----------------------------------------------------------------------
   fforce: F_i = fforce * (x_i - x_j); the damping uses the atoms' velocities
------------------------------------------------------------------------- */

double PairBumper::single(int i, int j, int itype, int jtype, double rsq, double /*factor_coul*/,
                          double factor_lj, double &fforce)
{
  const Bumper law{k[itype][jtype], L[itype][jtype], gamma[itype][jtype]};
  fforce = 0.0;
  svector[0] = svector[1] = 0.0;
  if (rsq >= law.L * law.L) return 0.0;

  double dx[3], dv[3] = {0.0, 0.0, 0.0}, fi[3], fpair;
  double **x = atom->x;
  for (int d = 0; d < 3; d++) dx[d] = x[i][d] - x[j][d];
  if (law.gamma != 0.0) {
    double **v = atom->v;
    for (int d = 0; d < 3; d++) dv[d] = v[i][d] - v[j][d];
  }
  // the caller's rsq decides, as in compute(); the direction comes from the positions
  const double r = sqrt(rsq);
  const double ebump = CementKernel::bumper_energy(law, r);
  CementKernel::bumper_compute(law, dx, dv, fi, &fpair);
  fforce = factor_lj * fpair;
  svector[0] = law.L - r;
  svector[1] = (r > 0.0) ? (dx[0] * dv[0] + dx[1] * dv[1] + dx[2] * dv[2]) / r : 0.0;
  return factor_lj * ebump;
}

/* ---------------------------------------------------------------------- */

void PairBumper::born_matrix(int /*i*/, int /*j*/, int itype, int jtype, double rsq,
                             double /*factor_coul*/, double factor_lj, double &dupair,
                             double &du2pair)
{
  dupair = du2pair = 0.0;
  const double r = sqrt(rsq);
  if (r >= L[itype][jtype]) return;
  dupair = -factor_lj * k[itype][jtype] * (L[itype][jtype] - r);
  du2pair = factor_lj * k[itype][jtype];
}

/* ----------------------------------------------------------------------
   fix adapt: k, L, gamma (per type pair); L may not grow beyond the cutoff
------------------------------------------------------------------------- */

void *PairBumper::extract(const char *str, int &dim)
{
  // this processor's part of the dissipation ledger (compute cement/dissipated sums them)
  if (strcmp(str, "dissipated") == 0) {
    dim = 0;
    return (void *) &ledger.total;
  }
  dim = 2;
  if (strcmp(str, "k") == 0) return (void *) k;
  if (strcmp(str, "L") == 0) return (void *) L;
  if (strcmp(str, "gamma") == 0) return (void *) gamma;
  return nullptr;
}

/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   pair_style bumper: the visco-elastic bumpers between masses (paper 5.2,
   SPEC 1.3). For r < L: F = max(0, k (L - r) - gamma v_n) along the line of
   centres, E = k (L - r)^2 / 2; nothing beyond L. See doc/pair_bumper.rst.
------------------------------------------------------------------------- */

#include "pair_bumper.h"
#include "pair_bumper_impl.h"

#include "bumper.h"
#include "contact_ledger.h"
#include "range_checks.h"
#include "cement_compat.h"
#include "contact_friction.h"
#include "hybrid_substyles.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "respa.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using CementKernel::Bumper;
using CementKernel::GroundContact;
using CementKernel::GroundForce;

namespace {
// The friction history: LAMMPS's fix NEIGH_HISTORY (its data, its restart format and its style
// name, so that restart files are read by either), but for its write_restart()
// (PairBumper::write_history_restart() says why).
class FixBumperHistory : public FixNeighHistory {
 public:
  FixBumperHistory(LAMMPS *lmp, int narg, char **arg) : FixNeighHistory(lmp, narg, arg)
  {
    delete[] style;
    style = utils::strdup("NEIGH_HISTORY");
  }
  static Fix *creator(LAMMPS *lmp, int narg, char **arg)
  {
    return new FixBumperHistory(lmp, narg, arg);
  }
  void write_restart(FILE *fp) override
  {
    static_cast<PairBumper *>(pair)->write_history_restart(this, fp);
  }
};
}    // namespace

/* ----------------------------------------------------------------------
   the history fix's write_restart(): LAMMPS's (FixNeighHistory) moves the
   pairs' values from the neighbour list to the atoms again (pre_exchange()),
   which inside a run (restart every N) is needed; between runs the end of
   the run has done it (post_run()), and the write_restart command has just
   remapped the atoms into the box and rebuilt the ghosts, so that the old
   list's ghost indices name other atoms: the histories of the pairs across a
   periodic boundary or between processors were written under wrong partners
   and lost (LAMMPS 4 Jul 2026 and 4 Feb 2025; the granular pair styles keep
   theirs in the same fix). Between runs the values are written as they are.
------------------------------------------------------------------------- */

void PairBumper::write_history_restart(FixNeighHistory *fix, FILE *fp)
{
  if (update->whichflag != 0) {
    fix->FixNeighHistory::write_restart(fp);
    return;
  }
  if (comm->me == 0) {
    int size = 0;
    fwrite(&size, sizeof(int), 1, fp);
  }
}

/* ---------------------------------------------------------------------- */

PairBumper::PairBumper(LAMMPS *_lmp) :
    Pair(_lmp), cut_global(0.0), k(nullptr), L(nullptr), gamma(nullptr), cut(nullptr),
    kt(nullptr), gamma_t(nullptr), mu_s(nullptr), mu_d(nullptr), friction(0), damping(0),
    fix_history(nullptr), dissip_fric(0.0), Lsq(nullptr), param(nullptr), dt_level(1.0)
{
  born_matrix_enable = 1;
  writedata = 1;
  // compute pair/local: p1 = overlap L - r (0 if none), p2 = normal speed v_n, p3-p5 the
  // tangential force on i and p6 the state of a contact with friction (single()); but none inside
  // a plain pair_style hybrid on a LAMMPS whose PairHybrid::copy_svector() would crash on them
  // (cement_compat.h)
  const bool plain_hybrid = force->pair && utils::strmatch(force->pair_style, "^hybrid$");
  single_extra = CementCompat::pair_single_extra_for(plain_hybrid, NSINGLE);
  svector = new double[NSINGLE];
  // the friction history (fix NEIGH_HISTORY) is kept for every pair of the neighbour list, not
  // only those closer than a sum of radii (there are none): the style resets what it leaves
  nondefault_history_transfer = 1;
  beyond_contact = 1;
}

/* ---------------------------------------------------------------------- */

PairBumper::~PairBumper()
{
  if (copymode) return;
  delete[] svector;
  if (fix_history && modify->get_fix_by_id(HISTORY_ID)) modify->delete_fix(HISTORY_ID);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(k);
    memory->destroy(L);
    memory->destroy(gamma);
    memory->destroy(cut);
    memory->destroy(Lsq);
    memory->destroy(param);
    memory->destroy(kt);
    memory->destroy(gamma_t);
    memory->destroy(mu_s);
    memory->destroy(mu_d);
  }
}

/* ---------------------------------------------------------------------- */

void PairBumper::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  LoopSums sums;
  PlainTally tally{this};
  loop(0, list->inum, atom->f, tally, sums);
  book(sums);
  if (vflag_fdotr) virial_fdotr_compute();
}

/* ----------------------------------------------------------------------
   the dissipation ledger, once per step of the dynamics (not in a
   minimization, where velocities mean nothing): the dashpots' power
   (DissipationLedger) and, with friction, the contacts' own ledger
------------------------------------------------------------------------- */

void PairBumper::book(const LoopSums &sums)
{
  if (update->whichflag != 1) return;
  ledger.add(sums.power, update->setupflag ? 0.0 : update->dt * dt_level);
  if (friction) {
    ledger.total += sums.contact;
    dissip_fric += sums.slipped;
  }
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
  memory->create(param, np1, np1, "pair:param");
  memory->create(kt, np1, np1, "pair:kt");
  memory->create(gamma_t, np1, np1, "pair:gamma_t");
  memory->create(mu_s, np1, np1, "pair:mu_s");
  memory->create(mu_d, np1, np1, "pair:mu_d");
  for (int i = 0; i < np1; i++)
    for (int j = 0; j < np1; j++) kt[i][j] = gamma_t[i][j] = mu_s[i][j] = mu_d[i][j] = 0.0;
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
   pair_coeff I J k L [gamma [cutoff]] [kt V] [gamma_t V] [mu_s V] [mu_d V]
------------------------------------------------------------------------- */

void PairBumper::coeff(int narg, char **arg)
{
  const char *usage = "'pair_coeff I J k L [gamma [cutoff]] [kt V] [gamma_t V] [mu_s V] [mu_d V]'";
  // the positional values end at the first keyword
  int npos = 0;
  while (npos < narg && CementContact::friction_keyword(arg[npos]) < 0) npos++;
  if (npos < 4 || npos > 6)
    error->all(FLERR, "Incorrect number of args for pair_coeff bumper: expected 'pair_coeff I J k "
               "L [gamma [cutoff]]', got {} args (then optionally the friction keywords kt, "
               "gamma_t, mu_s, mu_d, each with a value)", npos);
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  const double k_one = utils::numeric(FLERR, arg[2], false, lmp);
  const double L_one = utils::numeric(FLERR, arg[3], false, lmp);
  const double gamma_one = (npos > 4) ? utils::numeric(FLERR, arg[4], false, lmp) : 0.0;
  const double cut_one = (npos > 5) ? utils::numeric(FLERR, arg[5], false, lmp) : cut_global;

  // the friction keywords, those of fix ground (contact_friction.h)
  const std::string who = fmt::format("Pair_coeff bumper {} {}", arg[0], arg[1]);
  CementContact::FrictionArgs fric;
  for (int iarg = npos; iarg < narg;) {
    if (CementContact::friction_keyword(arg[iarg]) < 0)
      error->all(FLERR, "{}: unknown keyword '{}' (expected kt, gamma_t, mu_s or mu_d): {}", who,
                 arg[iarg], usage);
    iarg = CementContact::read_friction_keyword(lmp, who, narg, arg, iarg, fric);
  }

  // as typed, for the messages; the cutoff's default is the global one
  const std::string cut_text = (npos > 5) ? std::string(arg[5]) : fmt::format("{}", cut_global);
  char *text[4] = {arg[2], arg[3], (npos > 4) ? arg[4] : (char *) "0",
                   const_cast<char *>(cut_text.c_str())};
  validate(who, k_one, L_one, gamma_one, cut_one, text);
  CementContact::finish_friction(error, who, fric);

  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      k[i][j] = k_one;
      L[i][j] = L_one;
      gamma[i][j] = gamma_one;
      cut[i][j] = cut_one;
      kt[i][j] = fric.value[CementContact::KT];
      gamma_t[i][j] = fric.value[CementContact::GAMMA_T];
      mu_s[i][j] = fric.value[CementContact::MU_S];
      mu_d[i][j] = fric.value[CementContact::MU_D];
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

  // friction is decided per run: without it the style requests no history and keeps its loop
  // (the unlike pairs are mixed only later, in init_one(): a pair with friction has like pairs
  // with friction, mu_ij being a geometric mean)
  friction = any_friction();
  damping = 0;    // raised by init_one() (after this), and by fix adapt through it
  if (friction) {
    if (!comm->ghost_velocity)
      error->all(FLERR, "Pair style bumper with friction (mu_s > 0) needs the velocities of "
                 "ghost atoms: use 'comm_modify vel yes'");
    for (int m = 1; m < 4; m++)
      if (force->special_lj[m] != 0.0 && force->special_lj[m] != 1.0)
        error->all(FLERR,
                   "Pair style bumper with friction: special_bonds lj weight {} = {} is not "
                   "supported (a contact with friction is either there or not: use 0 or 1)", m,
                   force->special_lj[m]);
    neighbor->add_request(this, NeighConst::REQ_HISTORY);
    // the history fix, made once (read_restart gives it back its per-pair values when it is
    // made with the same ID at the first run, before the restart data are dropped)
    if (!fix_history) {
      if (modify->get_fix_by_id(HISTORY_ID))
        error->all(FLERR, "Pair style bumper with friction: fix {} exists already; only one "
                   "pair_style bumper with friction per run (one sub-style of a hybrid)",
                   HISTORY_ID);
      // (the plain fix even under `suffix omp`: LAMMPS's FixNeighHistoryOMP, in its newton on
      // pass, gives the ghost atoms' partners memory in the master thread's share only, and
      // crashes with more than one thread (LAMMPS 4 Jul 2026, granular pair styles too); the plain
      // fix's serial pass runs at neighbour builds only)
      (*modify->fix_map)["BUMPER_HISTORY"] = &FixBumperHistory::creator;
      fix_history = dynamic_cast<FixNeighHistory *>(
          modify->add_fix(fmt::format("{} all BUMPER_HISTORY {}", HISTORY_ID, (int) NHISTORY), 0));
      fix_history->pair = this;
    }
  } else {
    neighbor->add_request(this);
  }
  // a frictionless run after one with friction: the history fix stays, unused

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
  RangeCheck::finite_nonnegative(error, FLERR, who, "k", k_one, shown(0, k_one));
  RangeCheck::finite_positive(error, FLERR, who, "L", L_one, shown(1, L_one));
  RangeCheck::finite_nonnegative(error, FLERR, who, "gamma", gamma_one, shown(2, gamma_one));
  RangeCheck::finite_positive(error, FLERR, who, "cutoff", cut_one, shown(3, cut_one));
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
  RangeCheck::finite_positive(error, FLERR, who, "cutoff Rc", rc, shown);
  if (rc > LENGTH_MAX)
    error->all(FLERR, "{}: cutoff Rc = {} is out of range (must be <= {:g}: its square overflows)",
               who, shown, LENGTH_MAX);
}

void PairBumper::validate_pair(const std::string &who, int i, int j)
{
  validate(who, k[i][j], L[i][j], gamma[i][j], cut[i][j]);
  CementContact::check_friction(error, who, kt[i][j], gamma_t[i][j], mu_s[i][j], mu_d[i][j]);
}

int PairBumper::any_friction() const
{
  if (!allocated) return 0;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (setflag[i][j] && mu_s[i][j] > 0.0) return 1;
  return 0;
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
    kt[i][j] = CementKernel::bumper_mix_series(kt[i][i], kt[j][j]);
    gamma_t[i][j] = CementKernel::bumper_mix_series(gamma_t[i][i], gamma_t[j][j]);
    mu_s[i][j] = CementKernel::bumper_mix_friction(mu_s[i][i], mu_s[j][j]);
    mu_d[i][j] = CementKernel::bumper_mix_friction(mu_d[i][i], mu_d[j][j]);
    validate_pair(fmt::format("Pair bumper types {} {} (mixed from types {} {} and {} {})", i, j,
                              i, i, j, j), i, j);
  } else {
    validate_pair(fmt::format("Pair bumper types {} {} (as changed since pair_coeff: by fix "
                              "adapt or a new global cutoff)", i, j), i, j);
  }
  // fix adapt may switch friction on for a run that began without (no history kept)
  if (mu_s[i][j] > 0.0 && !friction && update->whichflag != 0 && !fix_history)
    error->all(FLERR, "Pair bumper types {} {}: mu_s = {} > 0 but the run began without "
               "friction (no history): give mu_s > 0 in pair_coeff before the run", i, j,
               mu_s[i][j]);
  // fix adapt may switch the damping on during a run
  if (gamma[i][j] > 0.0 && !comm->ghost_velocity)
    error->all(FLERR,
               "Pair style bumper with gamma = {} > 0 (types {} {}) needs the velocities of ghost "
               "atoms: use 'comm_modify vel yes'", gamma[i][j], i, j);

  for (double **c : coefficients()) c[j][i] = c[i][j];
  Lsq[i][j] = Lsq[j][i] = L[i][j] * L[i][j];
  param[i][j] = param[j][i] = Param{k[i][j], L[i][j], gamma[i][j]};
  if (gamma[i][j] > 0.0) damping = 1;
  return cut[i][j];
}

/* ---------------------------------------------------------------------- */

void PairBumper::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  // per set pair: a code (0 = not set, 1 = set, 2 = set with friction), k, L, gamma, cutoff,
  // and for code 2 kt, gamma_t, mu_s, mu_d: a file without friction has the layout of the files
  // written before friction existed, and those read as before
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      const int code = setflag[i][j] ? (mu_s[i][j] > 0.0 ? 2 : 1) : 0;
      fwrite(&code, sizeof(int), 1, fp);
      const int n = (code == 2) ? NCOEFF : (code == 1) ? NBUMPER : 0;
      const auto c = coefficients();
      for (int m = 0; m < n; m++) fwrite(&c[m][i][j], sizeof(double), 1, fp);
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
      int code = 0;
      if (me == 0) utils::sfread(FLERR, &code, sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&code, 1, MPI_INT, 0, world);
      if (code != 0 && code != 1 && code != 2)
        error->all(FLERR,
                   "Pair bumper types {} {} in the restart file: corrupt entry (set flag {}, "
                   "must be 0 or 1, or 2 with friction): the file is damaged or was not written "
                   "by pair_style bumper", i, j, code);
      setflag[i][j] = (code != 0) ? 1 : 0;
      // the values of write_restart(); a pair without friction has none of its own
      double q[NCOEFF] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
      const int n = (code == 2) ? NCOEFF : (code == 1) ? NBUMPER : 0;
      if (n) {
        if (me == 0) utils::sfread(FLERR, q, sizeof(double), n, fp, nullptr, error);
        MPI_Bcast(q, n, MPI_DOUBLE, 0, world);
        // as at pair_coeff: a damaged file must not run
        const std::string who = fmt::format("Pair bumper types {} {} in the restart file", i, j);
        validate(who, q[0], q[1], q[2], q[3]);
        if (code == 2) {
          CementContact::check_friction(error, who, q[4], q[5], q[6], q[7]);
          if (!(q[6] > 0.0))
            error->all(FLERR, "{}: corrupt entry (a pair with friction but mu_s = {})", who,
                       q[6]);
        }
      }
      const auto c = coefficients();
      for (int m = 0; m < NCOEFF; m++) c[m][i][j] = q[m];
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

// the friction keywords of a type pair, written only for one with friction
static std::string friction_text(double kt, double gamma_t, double mu_s, double mu_d)
{
  if (mu_s == 0.0) return "";
  char buf[160];
  snprintf(buf, sizeof(buf), " kt %.17g gamma_t %.17g mu_s %.17g mu_d %.17g", kt, gamma_t, mu_s,
           mu_d);
  return buf;
}

// data files hold coefficients only: say so when there is a friction history to lose
static void warn_history_not_in_data(Error *error, int friction)
{
  if (friction)
    error->warning(FLERR, "Pair bumper: the friction history of the contacts (the sticking "
                   "springs) is not written to data files; read_data starts every contact afresh "
                   "(use write_restart to keep it)");
}

void PairBumper::write_data(FILE *fp)
{
  warn_history_not_in_data(error, fix_history != nullptr);
  for (int i = 1; i <= atom->ntypes; i++)
    fprintf(fp, "%d %.17g %.17g %.17g %.17g%s\n", i, k[i][i], L[i][i], gamma[i][i], cut[i][i],
            friction_text(kt[i][i], gamma_t[i][i], mu_s[i][i], mu_d[i][i]).c_str());
}

/* ---------------------------------------------------------------------- */

void PairBumper::write_data_all(FILE *fp)
{
  warn_history_not_in_data(error, fix_history != nullptr);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      fprintf(fp, "%d %d %.17g %.17g %.17g %.17g%s\n", i, j, k[i][j], L[i][j], gamma[i][j],
              cut[i][j], friction_text(kt[i][j], gamma_t[i][j], mu_s[i][j], mu_d[i][j]).c_str());
}

/* ----------------------------------------------------------------------
   the central force fforce (F_i = fforce (x_i - x_j)), damping and clamp
   included, as compute() makes it at distance sqrt(rsq), the direction and
   the velocities from the atoms; svector: the overlap L - r, the normal
   speed v_n and, with friction, the tangential force on i (3) and the
   contact's state (doc/pair_bumper.rst). As pair granular, the tangential
   force goes into the extras, and it comes from the pair's history: the
   force the pair's last evaluation in a run applied, nothing advanced.
------------------------------------------------------------------------- */

double PairBumper::single(int i, int j, int itype, int jtype, double rsq, double /*factor_coul*/,
                          double factor_lj, double &fforce)
{
  const Bumper law{k[itype][jtype], L[itype][jtype], gamma[itype][jtype]};
  fforce = 0.0;
  for (int m = 0; m < NSINGLE; m++) svector[m] = 0.0;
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
  double energy = CementKernel::bumper_energy(law, r);
  CementKernel::bumper_compute(law, dx, dv, fi, &fpair);
  fforce = factor_lj * fpair;
  svector[S_OVERLAP] = law.L - r;
  svector[S_VN] = (r > 0.0) ? (dx[0] * dv[0] + dx[1] * dv[1] + dx[2] * dv[2]) / r : 0.0;

  // with friction: the tangential force and the state stored by the last force evaluation, and
  // the energy of the tangential spring, from the pair's history (kept by either atom)
  if (friction && fix_history && mu_s[itype][jtype] > 0.0 && list) {
    double sign = 1.0;
    const double *h = contact_history(i, j, sign);
    if (h && h[H_STATE] != CementKernel::GROUND_FREE) {
      for (int d = 0; d < 3; d++) svector[S_FT + d] = sign * factor_lj * h[H_FT + d];
      svector[S_STATE] = h[H_STATE];
      energy += 0.5 * kt[itype][jtype] * CementKernel::dot3(&h[H_XI], &h[H_XI]);
    }
  }
  return factor_lj * energy;
}

/* ----------------------------------------------------------------------
   the history of the touching pair i-j: kept in the neighbour list of
   whichever of the two is local and lists the other, seen from that atom
   (sign = -1 if it is j: the vectors change sign); nullptr if none
------------------------------------------------------------------------- */

const double *PairBumper::contact_history(int i, int j, double &sign) const
{
  const int nlocal = atom->nlocal;
  const int owner[2] = {i, j}, other[2] = {j, i};
  for (int m = 0; m < 2; m++) {
    if (owner[m] >= nlocal) continue;
    const int *jlist = list->firstneigh[owner[m]];
    const int jnum = list->numneigh[owner[m]];
    for (int jj = 0; jj < jnum; jj++)
      if ((jlist[jj] & NEIGHMASK) == other[m]) {
        if (!fix_history->firstflag[owner[m]][jj]) return nullptr;
        sign = (m == 0) ? 1.0 : -1.0;
        return &fix_history->firstvalue[owner[m]][NHISTORY * jj];
      }
  }
  return nullptr;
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
  // the friction's part of it (sliding contacts), >= 0 and never decreasing
  if (strcmp(str, "dissipated_friction") == 0) {
    dim = 0;
    return (void *) &dissip_fric;
  }
  dim = 2;
  if (strcmp(str, "k") == 0) return (void *) k;
  if (strcmp(str, "L") == 0) return (void *) L;
  if (strcmp(str, "gamma") == 0) return (void *) gamma;
  if (strcmp(str, "kt") == 0) return (void *) kt;
  if (strcmp(str, "gamma_t") == 0) return (void *) gamma_t;
  if (strcmp(str, "mu_s") == 0) return (void *) mu_s;
  if (strcmp(str, "mu_d") == 0) return (void *) mu_d;
  return nullptr;
}

/* ----------------------------------------------------------------------
   the history of pair (j, i) from that of (i, j): the vectors change sign
   (dx, dv and the forces do), the state and the energy do not
------------------------------------------------------------------------- */

void PairBumper::transfer_history(double *source, double *target, int /*itype*/, int /*jtype*/)
{
  for (int m = 0; m < NHISTORY; m++) target[m] = -source[m];
  target[H_STATE] = source[H_STATE];
  target[H_EPREV] = source[H_EPREV];
}

/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)

   bond_style cement: the breakable, instant-set cement of Luciani & Godard
   (AFIG 1997, section 5, Figure 10). A 4-zone piecewise-linear law (stop,
   cohesion, anti-reassembly, free) or a general node law, force along the
   bond, exact energy E(r) = integral_r^r2 F. Irreversible breaking sets the
   bond type to 0 (as bond_style quartic does); a stateless mode keeps the
   law a pure function of distance. With r0 = set, each bond takes its rest
   length from its own length when first computed, kept per bond by LAMMPS's
   FixBondHistory (as the BPM bond styles do), extended by fix CEMENT_HISTORY
   to restart and data files. See doc/bond_cement.rst.
------------------------------------------------------------------------- */

#include "bond_cement.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_cement_history.h"
#include "fix_update_special_bonds.h"
#include "fix_store_local.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "pair.h"
#include "potential_file_reader.h"
#include "respa.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;
using namespace CementKernel;

static constexpr int NRECORD = 8;       // step time id1 id2 x y z zone
static constexpr int SEPARATED = 10;    // added to the zone of a separated bond (stateless)

namespace {
// Calls fn(a, m, k) for the copy of bond i1-i2 (of this type) held in the bond list of each of
// its two atoms that this processor owns: a the local index, m the slot in a's bond list, k = 0
// for i1 and 1 for i2.
template <class F> void for_each_owned_copy(Atom *atom, int i1, int i2, int type, F &&fn)
{
  const tagint t[2] = {atom->tag[i1], atom->tag[i2]};
  for (int k = 0; k < 2; k++) {
    const int a = atom->map(t[k]);
    if (a < 0 || a >= atom->nlocal) continue;
    for (int m = 0; m < atom->num_bond[a]; m++)
      if (atom->bond_atom[a][m] == t[1 - k] && atom->bond_type[a][m] == type) {
        fn(a, m, k);
        break;
      }
  }
}
}    // namespace

/* ---------------------------------------------------------------------- */

BondCement::BondCement(LAMMPS *_lmp) :
    Bond(_lmp), dt_level(1.0), law(nullptr), stateless(0), r0_max_set(nullptr),
    fast_form(nullptr), prepared(nullptr), nodes_dfast(nullptr), nodes_kend(nullptr),
    set_zones_type(nullptr),
    gamma_of(nullptr), any_damped(0), bond_state(nullptr), maxbond_state(0),
    state_ncalls(-1), state_nbondlist(-1), id_fix_dummy_history(nullptr),
    id_fix_bond_history(nullptr), special_update(0), id_fix_dummy_special(nullptr),
    fix_update_special(nullptr), fix_bond_history(nullptr), id_fix_store_local(nullptr),
    store_local_freq(0), fix_store_local(nullptr)
{
  writedata = 1;
  // partial_flag stays 0 (as bond_style quartic): with 1, bond_style hybrid refuses to mix the
  // cement with the atoms' links; broken bonds (type 0) are skipped wherever they appear
  single_extra = 4;
  svector = new double[single_extra];
  for (double &c : nbreaks_local) c = 0.0;

  // the per-bond rest length and zone live in a FixBondHistory. It can only be made once
  // the bonds exist, so a placeholder keeps its place in the fix list (as BondBPM does);
  // its ID is fixed so that a restart file finds its per-atom data again
  id_fix_bond_history = utils::strdup("BOND_CEMENT_HISTORY");
  id_fix_dummy_history = utils::strdup(fmt::format("BOND_CEMENT_DUMMY_{}", instance_total));
  modify->add_fix(fmt::format("{} all DUMMY ", id_fix_dummy_history));
}

/* ---------------------------------------------------------------------- */

BondCement::~BondCement()
{
  delete[] svector;
  if (modify->nfix) {
    if (id_fix_dummy_history) modify->delete_fix(id_fix_dummy_history);
    if (id_fix_dummy_special) modify->delete_fix(id_fix_dummy_special);
    if (fix_bond_history) modify->delete_fix(id_fix_bond_history);
  }
  delete[] id_fix_dummy_history;
  delete[] id_fix_dummy_special;
  delete[] id_fix_bond_history;
  delete[] id_fix_store_local;
  memory->destroy(bond_state);
  if (allocated && !copymode) {
    memory->destroy(setflag);
    memory->destroy(r0_max_set);
    memory->destroy(fast_form);
    memory->destroy(nodes_dfast);
    memory->destroy(nodes_kend);
    memory->destroy(set_zones_type);
    memory->destroy(gamma_of);
    delete[] law;
    delete[] prepared;
  }
}

/* ---------------------------------------------------------------------- */

double BondCement::law_force(int type, double r0, double r, double &energy, int &zone) const
{
  return law_eval<true>(type, r0, r, energy, zone);
}

/* ---------------------------------------------------------------------- */

template <bool ENERGY>
double BondCement::law_eval(int type, double r0, double r, double &energy, int &zone) const
{
  const Law &p = law[type];
  if (p.kind == ZONES) return cement_force<ENERGY>(zones_at(p, r0), r, energy, zone);
  // node law; relative: d and F/(force per length) in units of r0, so the slopes are kept
  const double scale = p.relative ? r0 : 1.0;
  if (scale <= 0.0) {
    zone = ZONE_FREE;
    energy = 0.0;
    return 0.0;
  }
  int segment;
  const double d = (r - r0) / scale;
  const double f = cement_nodes_force(p.nodes, d, energy, segment);
  zone = cement_nodes_zone(d, f, p.nodes);
  energy *= scale * scale;
  return f * scale;
}

/* ---------------------------------------------------------------------- */

double BondCement::break_distance(int type, double r0) const
{
  const Law &p = law[type];
  const double scale = p.relative ? r0 : 1.0;
  if (p.kind == ZONES) return r0 + scale * (p.zones.z2 + p.zones.z3);
  return r0 + scale * cement_nodes_break_extension(p.nodes);
}

/* ---------------------------------------------------------------------- */

void BondCement::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (!fix_bond_history) return;    // no bonds can exist

  int hybrid = 0;
  for (int i = 1; i <= atom->nbondtypes; i++)
    if (!setflag[i]) hybrid = 1;
  if (hybrid) fix_bond_history->compress_history();
  refresh_bond_state();

  // as LAMMPS's OPT styles: the energy and the tallies are compiled out when not asked for,
  // and so is the damping when no type has any (any_damped, worked out at init)
  const int damped = any_damped;
  if (evflag) {
    if (force->newton_bond) damped ? eval<1, 1, 1>() : eval<1, 1, 0>();
    else damped ? eval<1, 0, 1>() : eval<1, 0, 0>();
  } else {
    if (force->newton_bond) damped ? eval<0, 1, 1>() : eval<0, 1, 0>();
    else damped ? eval<0, 0, 1>() : eval<0, 0, 0>();
  }

  if (hybrid) fix_bond_history->uncompress_history();
}

/* ----------------------------------------------------------------------
   rebuild the per-bond state cache from the history after the bond list
   has been rebuilt (FixBondHistory::post_neighbor() has then refreshed
   bondstore from the per-atom arrays)
------------------------------------------------------------------------- */

void BondCement::refresh_bond_state()
{
  const int nbondlist = neighbor->nbondlist;
  if (neighbor->ncalls == state_ncalls && nbondlist == state_nbondlist) return;
  if (nbondlist > maxbond_state) {
    maxbond_state = nbondlist + nbondlist / 4 + 1;
    memory->destroy(bond_state);
    memory->create(bond_state, maxbond_state, "bond:bond_state");
  }
  int **bondlist = neighbor->bondlist;
  double **bondstore = fix_bond_history->bondstore;
  watched.clear();
  for (int n = 0; n < nbondlist; n++) {
    const int state = static_cast<int>(bondstore[n][1]);
    bond_state[n] = static_cast<unsigned char>(state);
    const int type = bondlist[n][2];
    if (type > 0 && fast_form[type] && state != ZONE_STOP && state != ZONE_COHESION)
      watched.push_back(n);
  }
  state_ncalls = neighbor->ncalls;
  state_nbondlist = nbondlist;
}

/* ---------------------------------------------------------------------- */

template <int EVFLAG, int NEWTON_BOND, int DAMPED> void BondCement::eval()
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  int **bondlist = neighbor->bondlist;
  const int nbondlist = neighbor->nbondlist;
  const int nlocal = atom->nlocal;
  const CementZonesPrepared *prep = prepared;
  const double *node_limit = nodes_dfast;
  const int *node_kend = nodes_kend;
  const int *set_zones = set_zones_type;
  const Law *laws = law;
  unsigned char *state_of = bond_state;
  // the rows of FixBondHistory's bondstore are contiguous (memory->create): r0 of bond n is
  // store[ndata n], without loading the row pointer
  double **bondstore = fix_bond_history->bondstore;
  const double *store = bondstore ? bondstore[0] : nullptr;
  const int ndata = fix_bond_history->get_ndata();
  CementZonesPrepared q_set;
  const double *gamma_type = gamma_of;
  double power = 0.0;    // of the dashpots, this processor's part

  for (int n = 0; n < nbondlist; n++) {
    const int type = bondlist[n][2];
    if (type <= 0) continue;    // broken
    const int i1 = bondlist[n][0];
    const int i2 = bondlist[n][1];

    // (x1 - x2)^2 and (x2 - x1)^2 are the same to the bit, so two processors holding a copy of
    // this bond (newton_bond off) compute the same r and decide a break identically, whichever
    // way round their bond lists have it; the pair is ordered by atom ID only where it matters
    // (records, per-atom history), in change_state()
    const double delx = x[i1][0] - x[i2][0];
    const double dely = x[i1][1] - x[i2][1];
    const double delz = x[i1][2] - x[i2][2];
    const double rsq = delx * delx + dely * dely + delz * delz;
    const double r = sqrt(rsq);

    // the common case, kept to the cost of a harmonic bond: a law with a fixed rest length
    // (4-zone, or nodes in absolute widths), in zone 1 or 2: the force depends on r alone, no
    // state is read or written here (see `watched`). Everything else in law_general().
    double ebond = 0.0;
    double force_r;
    bool damped = true;    // zones 1 to 3 (stateless: 4 is not broken, but free)
    if (r < prep[type].r1) {
      int zone;
      force_r = cement_force<EVFLAG>(prep[type], r, ebond, zone);
    } else if (r - laws[type].r0 < node_limit[type]) {
      int segment;
      force_r = cement_nodes_force<EVFLAG>(laws[type].nodes, r - laws[type].r0, ebond, segment,
                                           node_kend[type]);
    } else if (set_zones[type] && (static_cast<unsigned>(state_of[n] - 1) <= 1u) &&
               (r < (q_set = zones_at(laws[type], store[ndata * n])).r1)) {
      // instant set, rest length captured, zone 1 or 2 at the last look and now: as above with
      // the bond's own rest length; zones 1 <-> 2 need no record (see `watched`)
      int zone;
      force_r = cement_force<EVFLAG>(q_set, r, ebond, zone);
    } else {
      int zone;
      double e_general = 0.0;    // its own variable: only this rare branch takes an address
      force_r = law_general<EVFLAG>(n, i1, i2, type, r, e_general, zone);
      if (zone < 0) continue;    // broken now
      damped = (zone != ZONE_FREE);
      ebond = e_general;
    }

    double fbond = (r > 0.0) ? force_r / r : 0.0;
    const double gamma = DAMPED ? gamma_type[type] : 0.0;
    if (DAMPED && gamma > 0.0 && damped && r > 0.0) {
      const double dot = delx * (v[i1][0] - v[i2][0]) + dely * (v[i1][1] - v[i2][1]) +
          delz * (v[i1][2] - v[i2][2]);
      fbond -= gamma * dot / rsq;
      // power of the dashpot, counted once over all processors as the energy is
      const double pdamp = gamma * dot * dot / rsq;
      power += (NEWTON_BOND || (i1 < nlocal && i2 < nlocal)) ? pdamp : 0.5 * pdamp;
    }

    if (NEWTON_BOND || i1 < nlocal) {
      f[i1][0] += delx * fbond;
      f[i1][1] += dely * fbond;
      f[i1][2] += delz * fbond;
    }
    if (NEWTON_BOND || i2 < nlocal) {
      f[i2][0] -= delx * fbond;
      f[i2][1] -= dely * fbond;
      f[i2][2] -= delz * fbond;
    }

    if (EVFLAG) ev_tally(i1, i2, nlocal, NEWTON_BOND, ebond, fbond, delx, dely, delz);
  }
  // the dissipation ledger, once per step of the dynamics (not in a minimization)
  if (DAMPED && update->whichflag == 1)
    ledger.add(power, update->setupflag ? 0.0 : update->dt * dt_level);
  if (!watched.empty()) check_watched();
}

/* ----------------------------------------------------------------------
   bond n of the list (atoms i1 i2, distance r) outside the fast path: its
   rest length, force and energy, its new state (to the list, and to the
   history when it must outlive the list), and the break.
   zone = -1: broken now, no force.
------------------------------------------------------------------------- */

template <bool ENERGY>
double BondCement::law_general(int n, int i1, int i2, int type, double r, double &energy,
                               int &zone)
{
  const Law &p = law[type];
  const int previous = bond_state[n];
  double r0 = p.r0;
  if (p.set) r0 = previous ? fix_bond_history->bondstore[n][0] : r;    // set: at rest
  const double force_r = law_eval<ENERGY>(type, r0, r, energy, zone);

  // the state: the zone, + SEPARATED in stateless mode once the bond has reached zone 4, until
  // it is back in zone 2 or 1
  int state = zone;
  if (stateless && (zone == ZONE_FREE || (zone == ZONE_ANTIREASSEMBLY && previous >= SEPARATED)))
    state += SEPARATED;
  bond_state[n] = static_cast<unsigned char>(state);
  // zones 1 <-> 2 are kept in the list only; a fast-law bond leaving them is watched
  const bool near_rest = (state == ZONE_STOP || state == ZONE_COHESION);
  const bool was_near_rest = (previous == ZONE_STOP || previous == ZONE_COHESION);
  if (state == previous || (near_rest && was_near_rest)) return force_r;
  if (change_state(n, i1, i2, type, r0, previous, state)) {
    zone = -1;
    return 0.0;
  }
  if (fast_form[type] && was_near_rest && !near_rest) watched.push_back(n);
  return force_r;
}

/* ----------------------------------------------------------------------
   the watched bonds (fast-law bonds whose state is not 1 or 2) that the
   loop took through the fast path, i.e. that are back in zone 1 or 2 (a
   first evaluation, the end of a visit to zone 3, a re-assembly in
   stateless mode): their change of state, as law_general() would have made
   it. The positions are those of the loop, so r is the same to the bit.
------------------------------------------------------------------------- */

void BondCement::check_watched()
{
  double **x = atom->x;
  int **bondlist = neighbor->bondlist;
  std::size_t kept = 0;
  for (const int n : watched) {
    const int type = bondlist[n][2];
    if (type <= 0) continue;    // broken: no longer watched
    const int i1 = bondlist[n][0];
    const int i2 = bondlist[n][1];
    const double delx = x[i1][0] - x[i2][0];
    const double dely = x[i1][1] - x[i2][1];
    const double delz = x[i1][2] - x[i2][2];
    const double r = sqrt(delx * delx + dely * dely + delz * delz);
    const int previous = bond_state[n];
    if (!in_fast_path(type, r)) {    // through law_general(): already up to date
      if (previous != ZONE_STOP && previous != ZONE_COHESION) watched[kept++] = n;
      continue;
    }
    const double r0 = law[type].r0;
    const int state = (r - r0 < 0.0) ? ZONE_STOP : ZONE_COHESION;
    bond_state[n] = static_cast<unsigned char>(state);
    change_state(n, i1, i2, type, r0, previous, state);
  }
  watched.resize(kept);
}

/* ----------------------------------------------------------------------
   a change of state that must outlive the bond list: to the history; the
   break itself when irreversible. Returns 1 if the bond broke.
------------------------------------------------------------------------- */

int BondCement::change_state(int n, int i1, int i2, int type, double r0, int previous, int state)
{
  tagint *tag = atom->tag;
  const bool lower_first = tag[i1] < tag[i2];
  const int lo = lower_first ? i1 : i2, hi = lower_first ? i2 : i1;
  store_state(n, lo, hi, type, r0, state);
  if (state != ZONE_FREE || stateless) return 0;
  neighbor->bondlist[n][2] = 0;
  break_bond(lo, hi, type, previous ? previous : ZONE_FREE);
  return 1;
}

/* ----------------------------------------------------------------------
   remember rest length and zone of bond n, in the list and in the per-atom
   arrays of the owned copies of both atoms (so they travel with the atoms);
   called only when they change, which is rare
------------------------------------------------------------------------- */

void BondCement::store_state(int n, int i1, int i2, int type, double r0, int state)
{
  double **bondstore = fix_bond_history->bondstore;
  bondstore[n][0] = r0;
  bondstore[n][1] = state;

  // stateless: separations and re-assemblies are counted once over all processors, where the
  // stored state changes at the copy of the lower-ID atom (newton_bond off) or the only copy
  for_each_owned_copy(atom, i1, i2, type, [&](int a, int m, int k) {
    if (stateless && (force->newton_bond || k == 0)) {
      const double old = fix_bond_history->get_atom_value(a, m, 1);
      if (old < SEPARATED && state >= SEPARATED) nbreaks_local[NSEPARATIONS] += 1.0;
      if (old >= SEPARATED && state < SEPARATED) nbreaks_local[NREASSEMBLIES] += 1.0;
    }
    fix_bond_history->update_atom_value(a, m, 0, r0);
    fix_bond_history->update_atom_value(a, m, 1, state);
  });
}

/* ----------------------------------------------------------------------
   break the bond i1-i2 (tag[i1] < tag[i2]) for ever: type 0 in the owned
   copies on this processor; counted and recorded once over all processors:
   at the copy of the atom with the lower ID (newton_bond off: both atoms
   hold the bond) or at the only copy (newton_bond on)
------------------------------------------------------------------------- */

void BondCement::break_bond(int i1, int i2, int type, int from_zone)
{
  // the pair leaves the special lists, so that bumpers act between the two masses again; a
  // processor holding two copies of the bond (periodic, one processor thick) reports it once
  if (fix_update_special && !(i1 >= atom->nlocal && atom->map(atom->tag[i1]) < atom->nlocal))
    fix_update_special->add_broken_bond(i1, i2);

  int counted = 0;
  for_each_owned_copy(atom, i1, i2, type, [&](int a, int m, int k) {
    atom->bond_type[a][m] = 0;
    if (force->newton_bond || k == 0) counted = 1;
  });
  if (!counted) return;

  nbreaks_local[from_zone] += 1.0;
  if (fix_store_local) {
    double **x = atom->x;
    double data[NRECORD];
    data[0] = update->ntimestep;
    data[1] = update->atime + (update->ntimestep - update->atimestep) * update->dt;
    data[2] = atom->tag[i1];
    data[3] = atom->tag[i2];
    for (int d = 0; d < 3; d++) data[4 + d] = 0.5 * (x[i1][d] + x[i2][d]);
    data[7] = from_zone;
    fix_store_local->add_data(data, i1, i2);
  }
}

/* ---------------------------------------------------------------------- */

void BondCement::allocate()
{
  allocated = 1;
  const int np1 = atom->nbondtypes + 1;
  law = new Law[np1];
  prepared = new CementZonesPrepared[np1];
  memory->create(fast_form, np1, "bond:fast_form");
  memory->create(nodes_dfast, np1, "bond:nodes_dfast");
  memory->create(nodes_kend, np1, "bond:nodes_kend");
  memory->create(set_zones_type, np1, "bond:set_zones_type");
  memory->create(gamma_of, np1, "bond:gamma_of");
  for (int i = 0; i < np1; i++) fast_form[i] = FAST_NONE;
  for (int i = 0; i < np1; i++) nodes_dfast[i] = -HUGE_VAL;
  for (int i = 0; i < np1; i++) nodes_kend[i] = CEMENT_MAX_NODES;
  for (int i = 0; i < np1; i++) set_zones_type[i] = 0;
  for (int i = 0; i < np1; i++) gamma_of[i] = 0.0;
  memory->create(setflag, np1, "bond:setflag");
  memory->create(r0_max_set, np1, "bond:r0_max_set");
  for (int i = 0; i < np1; i++) setflag[i] = 0;
  for (int i = 0; i < np1; i++) r0_max_set[i] = 0.0;
}

/* ----------------------------------------------------------------------
   bond_style cement [mode irreversible|stateless] [store/local fix-ID N]
------------------------------------------------------------------------- */

void BondCement::settings(int narg, char **arg)
{
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "mode") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "bond_style cement mode", error);
      if (strcmp(arg[iarg + 1], "irreversible") == 0)
        stateless = 0;
      else if (strcmp(arg[iarg + 1], "stateless") == 0)
        stateless = 1;
      else
        error->all(FLERR,
                   "Bond_style cement mode {} is unknown (must be irreversible or stateless)",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "store/local") == 0) {
      if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "bond_style cement store/local", error);
      delete[] id_fix_store_local;
      id_fix_store_local = utils::strdup(arg[iarg + 1]);
      store_local_freq = utils::inumeric(FLERR, arg[iarg + 2], false, lmp);
      if (store_local_freq <= 0)
        error->all(FLERR, "Bond_style cement store/local N = {} is out of range (must be > 0)",
                   arg[iarg + 2]);
      iarg += 3;
    } else if (strcmp(arg[iarg], "special/update") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "bond_style cement special/update", error);
      special_update = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      // placeholder, replaced by fix UPDATE_SPECIAL_BONDS at init (keeps the order of the fixes)
      if (special_update && !id_fix_dummy_special && !fix_update_special) {
        id_fix_dummy_special = utils::strdup(std::string(id_fix_bond_history) + "_SPECIAL_DUMMY");
        modify->add_fix(fmt::format("{} all DUMMY ", id_fix_dummy_special));
      }
      iarg += 2;
    } else {
      error->all(FLERR,
                 "Bond_style cement keyword {} is unknown (expected mode irreversible|stateless, "
                 "store/local fix-ID N or special/update yes|no)",
                 arg[iarg]);
    }
  }
  if (id_fix_store_local && domain->box_exist) add_store_local_fix();
}

/* ---------------------------------------------------------------------- */

void BondCement::add_store_local_fix()
{
  auto *ifix = modify->get_fix_by_id(id_fix_store_local);
  if (!ifix)
    ifix = modify->add_fix(
        fmt::format("{} all STORE/LOCAL {} {}", id_fix_store_local, store_local_freq, NRECORD));
  if (strcmp(ifix->style, "STORE/LOCAL") != 0)
    error->all(FLERR, "Bond_style cement store/local: fix {} exists and is not a fix STORE/LOCAL",
               id_fix_store_local);
  fix_store_local = dynamic_cast<FixStoreLocal *>(ifix);
  fix_store_local->nvalues = NRECORD;
}

/* ----------------------------------------------------------------------
   keywords after the law: r0 VALUE|set, widths absolute|relative, gamma G
------------------------------------------------------------------------- */

int BondCement::parse_keywords(Law &p, int narg, char **arg, int iarg, bool allow_r0,
                               bool allow_widths)
{
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg)
      error->all(FLERR, "Bond_coeff cement {}: keyword {} needs a value", arg[0], key);
    const char *val = arg[iarg + 1];
    if (key == "r0" && allow_r0) {
      if (strcmp(val, "set") == 0) {
        p.set = 1;
        p.r0 = 0.0;
      } else {
        p.set = 0;
        p.r0 = utils::numeric(FLERR, val, false, lmp);
        if (!std::isfinite(p.r0) || p.r0 < 0.0)
          error->all(FLERR, "Bond_coeff cement {}: r0 = {} is out of range (must be >= 0 or 'set')",
                     arg[0], val);
      }
    } else if (key == "widths" && allow_widths) {
      if (strcmp(val, "absolute") == 0)
        p.relative = 0;
      else if (strcmp(val, "relative") == 0)
        p.relative = 1;
      else
        error->all(FLERR,
                   "Bond_coeff cement {}: widths {} is unknown (must be absolute or relative)",
                   arg[0], val);
    } else if (key == "gamma") {
      p.gamma = utils::numeric(FLERR, val, false, lmp);
      if (!std::isfinite(p.gamma) || p.gamma < 0.0)
        error->all(FLERR,
                   "Bond_coeff cement {}: gamma = {} is out of range (must be finite and >= 0)",
                   arg[0], val);
    } else {
      error->all(FLERR,
                 "Bond_coeff cement {}: keyword {} is unknown or not allowed here (allowed: {}{}"
                 "gamma)",
                 arg[0], key, allow_r0 ? "r0, " : "", allow_widths ? "widths, " : "");
    }
    iarg += 2;
  }
  return iarg;
}

/* ---------------------------------------------------------------------- */

void BondCement::check_law(const Law &p, const char *type)
{
  if (p.kind == ZONES) {
    const CementZones &z = p.zones;
    if (!std::isfinite(z.k1) || z.k1 < 0.0)
      error->all(FLERR, "Bond_coeff cement {}: k1 = {} is out of range (must be finite and >= 0)",
                 type, z.k1);
    if (!std::isfinite(z.k2) || z.k2 < 0.0)
      error->all(FLERR, "Bond_coeff cement {}: k2 = {} is out of range (must be finite and >= 0)",
                 type, z.k2);
    if (!std::isfinite(z.k3) || z.k3 < 0.0)
      error->all(FLERR, "Bond_coeff cement {}: k3 = {} is out of range (must be finite and >= 0)",
                 type, z.k3);
    if (!std::isfinite(z.z2) || z.z2 <= 0.0)
      error->all(FLERR, "Bond_coeff cement {}: z2 = {} is out of range (must be finite and > 0)",
                 type, z.z2);
    if (!std::isfinite(z.z3) || z.z3 < 0.0)
      error->all(FLERR, "Bond_coeff cement {}: z3 = {} is out of range (must be finite and >= 0)",
                 type, z.z3);
  } else {
    CementNodes q = p.nodes;
    const char *msg = cement_nodes_finalize(q);
    if (msg) error->all(FLERR, "Bond_coeff cement {}: bad node law: {}", type, msg);
    if (q.d[q.n - 1] <= 0.0)
      error->all(FLERR,
                 "Bond_coeff cement {}: the last node d = {} must lie beyond the rest length "
                 "(d > 0), else the bond is born broken",
                 type, q.d[q.n - 1]);
  }
}

/* ----------------------------------------------------------------------
   bond_coeff T zones k1 k2 k3 r0|set z2 z3 [widths absolute|relative] [gamma G]
   bond_coeff T nodes N d1 F1 ... dN FN [r0 VALUE|set] [widths ...] [gamma G]
   bond_coeff T file FILE ENTRY [r0 VALUE|set] [gamma G]
------------------------------------------------------------------------- */

void BondCement::coeff(int narg, char **arg)
{
  if (narg < 2)
    error->all(FLERR,
               "Incorrect number of args for bond_coeff cement: expected 'bond_coeff T "
               "zones k1 k2 k3 r0 z2 z3 ...', 'bond_coeff T nodes N d1 F1 ...' or 'bond_coeff T "
               "file FILE ENTRY ...'");
  if (!allocated) allocate();

  int ilo, ihi;
  utils::bounds(FLERR, arg[0], 1, atom->nbondtypes, ilo, ihi, error);

  Law p;
  p.relative = 0;
  p.set = 0;
  p.r0 = 0.0;
  p.gamma = 0.0;
  const std::string kind = arg[1];
  if (kind == "zones") {
    if (narg < 8)
      error->all(FLERR,
                 "Incorrect number of args for bond_coeff cement {} zones: expected "
                 "'bond_coeff T zones k1 k2 k3 r0 z2 z3 [widths absolute|relative] [gamma G]', "
                 "got {} args",
                 arg[0], narg);
    p.kind = ZONES;
    p.zones.k1 = utils::numeric(FLERR, arg[2], false, lmp);
    p.zones.k2 = utils::numeric(FLERR, arg[3], false, lmp);
    p.zones.k3 = utils::numeric(FLERR, arg[4], false, lmp);
    if (strcmp(arg[5], "set") == 0) {
      p.set = 1;
    } else {
      p.r0 = utils::numeric(FLERR, arg[5], false, lmp);
      if (!std::isfinite(p.r0) || p.r0 < 0.0)
        error->all(FLERR, "Bond_coeff cement {}: r0 = {} is out of range (must be >= 0 or 'set')",
                   arg[0], arg[5]);
    }
    p.zones.z2 = utils::numeric(FLERR, arg[6], false, lmp);
    p.zones.z3 = utils::numeric(FLERR, arg[7], false, lmp);
    parse_keywords(p, narg, arg, 8, false, true);
  } else if (kind == "nodes") {
    if (narg < 3)
      error->all(FLERR,
                 "Incorrect number of args for bond_coeff cement {} nodes: expected "
                 "'bond_coeff T nodes N d1 F1 ... dN FN [r0 VALUE|set] [widths ...] [gamma G]'",
                 arg[0]);
    const int nnodes = utils::inumeric(FLERR, arg[2], false, lmp);
    if (nnodes < 2 || nnodes > CEMENT_MAX_NODES)
      error->all(FLERR, "Bond_coeff cement {}: N = {} nodes is out of range (must be 2 to {})",
                 arg[0], arg[2], CEMENT_MAX_NODES);
    if (narg < 3 + 2 * nnodes)
      error->all(FLERR,
                 "Incorrect number of args for bond_coeff cement {} nodes: {} nodes need "
                 "{} values, got {}",
                 arg[0], nnodes, 2 * nnodes, narg - 3);
    p.kind = NODES;
    p.set = 1;    // default: instant set
    p.nodes.n = nnodes;
    for (int i = 0; i < nnodes; i++) {
      p.nodes.d[i] = utils::numeric(FLERR, arg[3 + 2 * i], false, lmp);
      p.nodes.f[i] = utils::numeric(FLERR, arg[4 + 2 * i], false, lmp);
    }
    parse_keywords(p, narg, arg, 3 + 2 * nnodes, true, true);
  } else if (kind == "file") {
    if (narg < 4)
      error->all(FLERR,
                 "Incorrect number of args for bond_coeff cement {} file: expected "
                 "'bond_coeff T file FILE ENTRY [r0 VALUE|set] [gamma G]'",
                 arg[0]);
    read_file_entry(p, arg[2], arg[3]);
    p.set = 1;    // default: instant set
    parse_keywords(p, narg, arg, 4, true, false);
  } else {
    error->all(FLERR, "Bond_coeff cement {}: law {} is unknown (must be zones, nodes or file)",
               arg[0], kind);
  }

  check_law(p, arg[0]);
  if (p.kind == NODES) cement_nodes_finalize(p.nodes);

  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    law[i] = p;
    setflag[i] = 1;
    count++;
  }
  if (count == 0)
    error->all(FLERR, "Incorrect args for bond_coeff cement: no bond types in {}", arg[0]);
}

/* ----------------------------------------------------------------------
   one named entry of a cement parameter file, read on proc 0 with LAMMPS's
   PotentialFileReader (UNITS: tag, comments, LAMMPS_POTENTIALS), then sent
     NAME zones k1 k2 k3 z2 z3 relative|absolute
     NAME nodes N relative|absolute   + N lines "d F"
------------------------------------------------------------------------- */

void BondCement::read_file_entry(Law &p, const char *file, const char *entry)
{
  std::string problem;
  if (comm->me == 0) {
    PotentialFileReader reader(lmp, file, "cement");
    bool found = false;
    try {
      char *line;
      while ((line = reader.next_line())) {
        ValueTokenizer values(line);
        const std::string name = values.next_string();
        if (!values.has_next()) throw TokenizerException("entry without a law", name);
        const std::string kind = values.next_string();
        if (kind == "zones") {
          if (values.count() != 8)
            throw TokenizerException("a zones entry needs 'NAME zones k1 k2 k3 z2 z3 "
                                     "relative|absolute'",
                                     name);
          CementZones z;
          z.k1 = values.next_double();
          z.k2 = values.next_double();
          z.k3 = values.next_double();
          z.z2 = values.next_double();
          z.z3 = values.next_double();
          const std::string widths = values.next_string();
          if (widths != "relative" && widths != "absolute")
            throw TokenizerException("widths must be relative or absolute", widths);
          if (name == entry) {
            p.kind = ZONES;
            p.zones = z;
            p.relative = (widths == "relative");
            found = true;
            break;
          }
        } else if (kind == "nodes") {
          if (values.count() != 4)
            throw TokenizerException("a nodes entry needs 'NAME nodes N relative|absolute'", name);
          const int n = values.next_int();
          const std::string widths = values.next_string();
          if (widths != "relative" && widths != "absolute")
            throw TokenizerException("widths must be relative or absolute", widths);
          if (n < 2 || n > CEMENT_MAX_NODES)
            throw TokenizerException("the number of nodes must be 2 to 32", std::to_string(n));
          CementNodes q;
          q.n = n;
          for (int i = 0; i < n; i++) {
            ValueTokenizer node = reader.next_values(2);
            if (node.count() != 2) throw TokenizerException("a node line needs 'd F'", name);
            q.d[i] = node.next_double();
            q.f[i] = node.next_double();
          }
          if (name == entry) {
            p.kind = NODES;
            p.nodes = q;
            p.relative = (widths == "relative");
            found = true;
            break;
          }
        } else {
          throw TokenizerException("the law of an entry must be zones or nodes", kind);
        }
      }
    } catch (std::exception &e) {
      problem = fmt::format("Bond_coeff cement: error reading cement file {}: {}", file, e.what());
    }
    if (problem.empty() && !found)
      problem = fmt::format("Bond_coeff cement: entry {} not found in cement file {}", entry, file);
  }

  int len = problem.size();
  MPI_Bcast(&len, 1, MPI_INT, 0, world);
  if (len > 0) {
    problem.resize(len);
    MPI_Bcast(&problem[0], len, MPI_CHAR, 0, world);
    error->all(FLERR, problem);
  }
  MPI_Bcast(&p, sizeof(Law), MPI_BYTE, 0, world);
}

/* ---------------------------------------------------------------------- */

void BondCement::init_style()
{
  // with rRESPA the bonds act, and dissipate, at their own level's timestep
  dt_level = 1.0;
  if (update->whichflag == 1 && utils::strmatch(update->integrate_style, "^respa")) {
    auto *respa = dynamic_cast<Respa *>(update->integrate);
    if (respa) dt_level = respa->step[respa->level_bond] / respa->step[respa->nlevels - 1];
  }

  for (int i = 1; i <= atom->nbondtypes; i++)
    if (setflag[i] && law[i].gamma > 0.0 && !comm->ghost_velocity)
      error->all(FLERR,
                 "Bond style cement with gamma > 0 (bond type {}) needs the velocities of ghost "
                 "atoms: use 'comm_modify vel yes'",
                 i);

  if (id_fix_store_local) add_store_local_fix();
  if (special_update) init_special_update();

  if (!fix_bond_history && atom->bond_per_atom > 0) {
    auto *newfix = modify->replace_fix(
        id_fix_dummy_history, fmt::format("{} all CEMENT_HISTORY 0 2", id_fix_bond_history), 1);
    fix_bond_history = dynamic_cast<FixCementHistory *>(newfix);
    delete[] id_fix_dummy_history;
    id_fix_dummy_history = nullptr;
  }

  int anyset = 0;
  for (int i = 1; i <= atom->nbondtypes; i++)
    if (setflag[i] && law[i].set) anyset = 1;

  if (fix_bond_history) {
    fix_bond_history->setflag = setflag;
    fix_bond_history->bond = this;
    // after read_restart: the break counts go on from the file's (held on proc 0, summed by
    // compute cement/breaks over all processors like the counts made here)
    if (fix_bond_history->counts_restored) {
      for (int k = 1; k <= NREASSEMBLIES; k++)
        nbreaks_local[k] = (comm->me == 0) ? fix_bond_history->restart_counts[k - 1] : 0.0;
      fix_bond_history->counts_restored = 0;
    }
    import_data_section();
    fix_bond_history->data_relevant = anyset || stateless;
    fix_bond_history->update_wd_section();
  }

  prepare_fast_paths();

  // the largest rest length of the set bonds: captured, or their length now
  const int ntypes = atom->nbondtypes;
  for (int i = 0; i <= ntypes; i++) r0_max_set[i] = 0.0;
  if (anyset && fix_bond_history) {
    double **x = atom->x;
    for (int i = 0; i < atom->nlocal; i++)
      for (int m = 0; m < atom->num_bond[i]; m++) {
        const int type = atom->bond_type[i][m];
        if (type <= 0 || !setflag[type] || !law[type].set) continue;
        double r0;
        if (fix_bond_history->get_atom_value(i, m, 1) != 0.0) {
          r0 = fix_bond_history->get_atom_value(i, m, 0);
        } else {
          const int j = atom->map(atom->bond_atom[i][m]);
          if (j < 0) continue;
          double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
          domain->minimum_image(del);
          r0 = sqrt(del[0] * del[0] + del[1] * del[1] + del[2] * del[2]);
        }
        r0_max_set[type] = MAX(r0_max_set[type], r0);
      }
    std::vector<double> all(ntypes + 1);
    MPI_Allreduce(r0_max_set, all.data(), ntypes + 1, MPI_DOUBLE, MPI_MAX, world);
    for (int i = 0; i <= ntypes; i++) r0_max_set[i] = all[i];
  }

  // a bond must not go missing before it breaks: its partner must stay within the ghost cutoff
  if (comm->nprocs > 1 || domain->xperiodic || domain->yperiodic || domain->zperiodic) {
    double r2max = 0.0;
    int tmax = 0;
    for (int i = 1; i <= atom->nbondtypes; i++) {
      if (!setflag[i]) continue;
      const double r2 = break_distance(i, law[i].set ? r0_max_set[i] : law[i].r0);
      if (r2 > r2max) {
        r2max = r2;
        tmax = i;
      }
    }
    const double cut = ghost_cutoff();
    if (r2max > cut)
      error->all(FLERR,
                 "Bond style cement: bond type {} breaks at r2 = {:.8g}, beyond the ghost atom "
                 "cutoff {:.8g}: bonds would go missing before they break; use "
                 "'comm_modify cutoff {:.8g}' (or larger)",
                 tmax, r2max, cut, r2max + neighbor->skin);
  }
}

/* ----------------------------------------------------------------------
   the rest lengths and states of a data file's "Cement Bonds" section, read
   by read_data into the per-atom array d2_cement_bonds of a user's fix
   property/atom (doc/bond_cement.rst), go into the bond history. A row
   names its bonds by the two atom IDs, not by slot: slots are not kept by a
   data file, and with newton_bond off only one copy of a bond was written.
   So every processor passes its rows around the ring (Comm::ring, as
   Special does) and each sets the copies of the bonds it owns. The array is
   then cleared, so that a later init imports nothing
------------------------------------------------------------------------- */

namespace {
struct ImportedBond {
  tagint id[2];    // the atom of the row, the partner
  double r0, state;
  int found;       // some processor holds a cement bond id[0]-id[1]
};

// a collective error with the message of the lowest processor that has one
void error_all_from_any(LAMMPS_NS::LAMMPS *lmp, const std::string &mine)
{
  int me = lmp->comm->me, from, any = mine.empty() ? lmp->comm->nprocs : me;
  MPI_Allreduce(&any, &from, 1, MPI_INT, MPI_MIN, lmp->world);
  if (from == lmp->comm->nprocs) return;
  std::string msg = mine;
  int len = msg.size();
  MPI_Bcast(&len, 1, MPI_INT, from, lmp->world);
  msg.resize(len);
  MPI_Bcast(&msg[0], len, MPI_CHAR, from, lmp->world);
  lmp->error->all(FLERR, msg);
}
}    // namespace

void BondCement::import_data_section()
{
  int flag, cols;
  const int index = atom->find_custom("cement_bonds", flag, cols);
  if (index < 0) return;
  if (flag != 1 || cols == 0 || cols % 3 != 0)
    error->all(FLERR,
               "Bond style cement: the per-atom property cement_bonds must be an array of 3 "
               "floating-point values per bond (partner-ID r0 state), defined before read_data "
               "by 'fix ID all property/atom d2_cement_bonds N writedata no' with N as written "
               "by write_data; found {}",
               cols == 0   ? std::string("a vector")
                   : flag != 1 ? std::string("an integer array i2_cement_bonds")
                               : fmt::format("d2_cement_bonds with {} values", cols));

  double **data = atom->darray[index];
  std::vector<ImportedBond> rows;
  std::string problem;
  for (int i = 0; i < atom->nlocal; i++)
    for (int c = 0; c < cols; c += 3) {
      const double partner = data[i][c], r0 = data[i][c + 1], state = data[i][c + 2];
      if (partner == 0.0) continue;    // padding
      const int s = static_cast<int>(state);
      const bool state_ok = (state == s) &&
          ((s >= ZONE_STOP && s <= ZONE_FREE) || (s > SEPARATED && s <= SEPARATED + ZONE_FREE));
      if (partner < 1.0 || partner > atom->map_tag_max || partner != std::floor(partner) ||
          !std::isfinite(r0) || r0 < 0.0 || !state_ok) {
        if (problem.empty())
          problem = fmt::format(
              "Bond style cement: bad entry in d2_cement_bonds (section Cement Bonds) of atom {}: "
              "partner {} r0 {} state {} (expected an atom ID, r0 >= 0, state 1 to 4 or 11 to "
              "14); was the section written by write_data with bond_style cement?",
              atom->tag[i], partner, r0, state);
        continue;
      }
      rows.push_back({{atom->tag[i], static_cast<tagint>(partner)}, r0, state, 0});
    }
  error_all_from_any(lmp, problem);

  comm->ring(rows.size(), sizeof(ImportedBond), rows.data(), 0, import_callback, rows.data(),
             (void *) this);

  bigint nmine = rows.size(), nimported;
  for (const auto &row : rows)
    if (!row.found && problem.empty())
      problem = fmt::format("Bond style cement: section Cement Bonds (d2_cement_bonds) names the "
                            "bond {}-{}, which is not a cement bond here: the section must come "
                            "from the same data file as the bonds",
                            row.id[0], row.id[1]);
  error_all_from_any(lmp, problem);
  MPI_Allreduce(&nmine, &nimported, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (comm->me == 0 && nimported > 0)
    utils::logmesg(lmp, "Bond style cement: took the rest lengths and states of {} bonds from "
                        "d2_cement_bonds\n",
                   nimported);

  for (int i = 0; i < atom->nlocal; i++)
    for (int c = 0; c < cols; c++) data[i][c] = 0.0;
}

/* ----------------------------------------------------------------------
   Comm::ring callback: set the owned copies of each bond of the rows
------------------------------------------------------------------------- */

void BondCement::import_callback(int n, char *cbuf, void *ptr)
{
  auto *bond = (BondCement *) ptr;
  Atom *atom = bond->atom;
  auto *rows = (ImportedBond *) cbuf;
  for (int e = 0; e < n; e++)
    for (int k = 0; k < 2; k++) {
      const int a = atom->map(rows[e].id[k]);
      if (a < 0 || a >= atom->nlocal) continue;
      for (int m = 0; m < atom->num_bond[a]; m++) {
        const int type = atom->bond_type[a][m];
        if (atom->bond_atom[a][m] != rows[e].id[1 - k] || type <= 0 || !bond->setflag[type])
          continue;
        bond->fix_bond_history->update_atom_value(a, m, 0, rows[e].r0);
        bond->fix_bond_history->update_atom_value(a, m, 1, rows[e].state);
        rows[e].found = 1;
        break;
      }
    }
}

/* ----------------------------------------------------------------------
   the inner loop's form of each law (see fast_form in the header)
------------------------------------------------------------------------- */

void BondCement::prepare_fast_paths()
{
  any_damped = 0;
  for (int i = 1; i <= atom->nbondtypes; i++) {
    const Law &p = law[i];
    gamma_of[i] = setflag[i] ? p.gamma : 0.0;
    if (gamma_of[i] > 0.0) any_damped = 1;
    fast_form[i] = FAST_NONE;
    prepared[i] = CementZonesPrepared();
    prepared[i].r1 = -1.0;    // r < r1 never holds: no fast path
    nodes_dfast[i] = -HUGE_VAL;    // r - r0 < -inf never holds: no fast path
    set_zones_type[i] = setflag[i] && p.set && p.kind == ZONES;
    if (!setflag[i] || p.set) continue;
    if (p.kind == NODES) {
      if (p.relative) continue;
      fast_form[i] = FAST_NODES;
      // tested on d = r - r0 itself (not r against r0 + d_fast, which rounds): d < d_fast, so
      // the nodes from the first at or beyond d_fast on lie beyond d and need no counting
      nodes_dfast[i] = cement_nodes_bonded_extension(p.nodes);
      nodes_kend[i] = cement_nodes_first_at_or_beyond(p.nodes, nodes_dfast[i]);
      continue;
    }
    fast_form[i] = FAST_ZONES;
    prepared[i] = zones_at(p, p.r0);    // as law_eval() makes it: the same bits
  }
}

/* ----------------------------------------------------------------------
   the ghost cutoff Comm will use (Comm::get_comm_cutoff(), with the neighbor
   cutoff taken from the pair style since Neighbor is not yet initialised)
------------------------------------------------------------------------- */

double BondCement::ghost_cutoff()
{
  double cutneigh = 0.0;
  if (force->pair && force->pair->cutforce > 0.0) cutneigh = force->pair->cutforce + neighbor->skin;
  double cut = MAX(comm->cutghostuser, cutneigh);
  if (!force->pair && comm->cutghostuser == 0.0) {
    double maxbond = 0.0;
    for (int i = 1; i <= atom->nbondtypes; i++)
      maxbond = MAX(maxbond, force->bond->equilibrium_distance(i));
    double factor = 1.5;
    if (force->dihedral || force->improper)
      factor = force->newton_bond ? 2.25 : 3.125;
    else if (force->angle && !force->newton_bond)
      factor = 2.25;
    cut = MAX(cut, maxbond * factor + neighbor->skin);
  }
  return cut;
}

/* ----------------------------------------------------------------------
   LAMMPS sizes the ghost cutoff from 1.5 x this when no pair style is
   defined: return at least r2/1.5 so that bonds cannot go missing before
   they break
------------------------------------------------------------------------- */

double BondCement::equilibrium_distance(int i)
{
  if (!setflag || !setflag[i]) return 0.0;
  const double r0 = law[i].set ? r0_max_set[i] : law[i].r0;
  return MAX(r0, break_distance(i, r0) / 1.5);
}

/* ---------------------------------------------------------------------- */

void BondCement::write_restart_settings(FILE *fp)
{
  fwrite(&stateless, sizeof(int), 1, fp);
}

/* ---------------------------------------------------------------------- */

void BondCement::read_restart_settings(FILE *fp)
{
  if (comm->me == 0) utils::sfread(FLERR, &stateless, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&stateless, 1, MPI_INT, 0, world);
}

/* ---------------------------------------------------------------------- */

void BondCement::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  fwrite(&law[1], sizeof(Law), atom->nbondtypes, fp);
}

/* ---------------------------------------------------------------------- */

void BondCement::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  if (comm->me == 0)
    utils::sfread(FLERR, &law[1], sizeof(Law), atom->nbondtypes, fp, nullptr, error);
  MPI_Bcast(&law[1], sizeof(Law) * atom->nbondtypes, MPI_BYTE, 0, world);
  for (int i = 1; i <= atom->nbondtypes; i++) setflag[i] = 1;
}

/* ----------------------------------------------------------------------
   full precision; a file law is written as the zones or nodes it holds. The
   captured rest lengths and states go to the "Cement Bonds" section, written
   by fix CEMENT_HISTORY
------------------------------------------------------------------------- */

void BondCement::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->nbondtypes; i++) {
    const Law &p = law[i];
    const std::string r0 = p.set ? std::string("set") : fmt::format("{:.17g}", p.r0);
    const char *widths = p.relative ? "relative" : "absolute";
    if (p.kind == ZONES) {
      utils::print(
          fp, "{} zones {:.17g} {:.17g} {:.17g} {} {:.17g} {:.17g} widths {} gamma {:.17g}\n", i,
          p.zones.k1, p.zones.k2, p.zones.k3, r0, p.zones.z2, p.zones.z3, widths, p.gamma);
    } else {
      std::string line = fmt::format("{} nodes {}", i, p.nodes.n);
      for (int k = 0; k < p.nodes.n; k++)
        line += fmt::format(" {:.17g} {:.17g}", p.nodes.d[k], p.nodes.f[k]);
      line += fmt::format(" r0 {} widths {} gamma {:.17g}\n", r0, widths, p.gamma);
      fputs(line.c_str(), fp);
    }
  }
}

/* ----------------------------------------------------------------------
   the bond i-j of this type as stored on an owned copy of i or j: returns
   0 if broken (type 0 there), else 1 and its rest length: the captured one,
   the coefficient, or (set, not yet computed) the length it has now
------------------------------------------------------------------------- */

int BondCement::rest_length_of(int i, int j, int type, double &r0)
{
  const Law &p = law[type];
  double **x = atom->x;
  double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
  r0 = p.set ? sqrt(del[0] * del[0] + del[1] * del[1] + del[2] * del[2]) : p.r0;

  tagint *tag = atom->tag;
  const tagint t[2] = {tag[i], tag[j]};
  for (int k = 0; k < 2; k++) {
    const int a = atom->map(t[k]);
    if (a < 0 || a >= atom->nlocal) continue;
    for (int m = 0; m < atom->num_bond[a]; m++) {
      if (atom->bond_atom[a][m] != t[1 - k]) continue;
      const int btype = atom->bond_type[a][m];
      if (btype != type && btype != 0) continue;
      if (fix_bond_history && fix_bond_history->get_atom_value(a, m, 1) != 0.0 && p.set)
        r0 = fix_bond_history->get_atom_value(a, m, 0);
      return btype == 0 ? 0 : 1;
    }
  }
  return 1;
}

/* ----------------------------------------------------------------------
   svector: r0, zone, extension r - r0, strain (r - r0)/r0
------------------------------------------------------------------------- */

double BondCement::single(int type, double rsq, int i, int j, double &fforce)
{
  const Law &p = law[type];
  const double r = sqrt(rsq);
  double r0;
  const int bonded = rest_length_of(i, j, type, r0);
  double energy = 0.0;
  int zone = ZONE_FREE;
  const double force_r = bonded ? law_force(type, r0, r, energy, zone) : 0.0;
  fforce = 0.0;
  if (r > 0.0 && (zone != ZONE_FREE || stateless)) {
    fforce = force_r / r;
    if (p.gamma > 0.0 && zone != ZONE_FREE) {
      double **x = atom->x;
      double **v = atom->v;
      double dot = 0.0;
      for (int d = 0; d < 3; d++) dot += (x[i][d] - x[j][d]) * (v[i][d] - v[j][d]);
      fforce -= p.gamma * dot / rsq;
    }
  }
  svector[0] = r0;
  svector[1] = zone;
  svector[2] = r - r0;
  svector[3] = (r0 > 0.0) ? (r - r0) / r0 : 0.0;
  return energy;
}

/* ---------------------------------------------------------------------- */

void *BondCement::extract(const char *str, int &dim)
{
  dim = 0;
  if (strcmp(str, "stateless") == 0) return (void *) &stateless;
  if (strcmp(str, "dissipated") == 0) return (void *) &ledger.total;
  return nullptr;
}

/* ---------------------------------------------------------------------- */

double BondCement::memory_usage()
{
  return (double) (atom->nbondtypes + 1) * (sizeof(Law) + sizeof(int));
}

/* ----------------------------------------------------------------------
   special/update yes: breaks update the special lists through LAMMPS's own
   fix update/special/bonds (as BPM does), which needs newton_bond off and
   special weights lj 0 1 1, coul 1 1 1
------------------------------------------------------------------------- */

void BondCement::init_special_update()
{
  if (force->newton_bond)
    error->all(FLERR, "Bond_style cement special/update yes needs newton_bond off: use 'newton on off'");
  if (force->special_lj[1] != 0.0 || force->special_lj[2] != 1.0 || force->special_lj[3] != 1.0 ||
      force->special_coul[1] != 1.0 || force->special_coul[2] != 1.0 ||
      force->special_coul[3] != 1.0)
    error->all(FLERR, "Bond_style cement special/update yes needs 'special_bonds lj 0 1 1 coul 1 1 1' "
               "(bonded pairs excluded from the pair style until their bond breaks)");
  if (fix_update_special) return;
  auto fixes = modify->get_fix_by_style("UPDATE_SPECIAL_BONDS");
  if (!fixes.empty()) {
    fix_update_special = dynamic_cast<FixUpdateSpecialBonds *>(fixes[0]);
  } else {
    auto *newfix = modify->replace_fix(
        id_fix_dummy_special, fmt::format("{}_SPECIAL all UPDATE_SPECIAL_BONDS", id_fix_bond_history), 1);
    fix_update_special = dynamic_cast<FixUpdateSpecialBonds *>(newfix);
  }
  if (id_fix_dummy_special && modify->get_fix_by_id(id_fix_dummy_special))
    modify->delete_fix(id_fix_dummy_special);
  delete[] id_fix_dummy_special;
  id_fix_dummy_special = nullptr;
}

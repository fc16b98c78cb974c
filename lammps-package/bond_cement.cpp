/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   bond_style cement: the breakable, instant-set cement of Luciani & Godard
   (AFIG 1997, section 5, Figure 10). See doc/bond_cement.rst.
------------------------------------------------------------------------- */

#include "bond_cement.h"
#include "bond_cement_impl.h"

#include "cement_compat.h"
#include "cement_state.h"
#include "range_checks.h"

#include "atom.h"
#include "citeme.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "pair.h"
#include "potential_file_reader.h"
#include "respa.h"
#include "tokenizer.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <set>
#include <stdexcept>

using namespace LAMMPS_NS;
using namespace CementKernel;

static const char cite_cement[] =
    "CEMENT package, bond style cement: https://hal.science/hal-00491654\n\n"
    "@InProceedings{LucianiGodard1997,\n"
    " author =    {Luciani, Annie and Godard, Arnaud},\n"
    " title =     {Construction d'objets physiques obtenus par assemblage physique:\n"
    "              mod\\`eles et animation},\n"
    " booktitle = {AFIG 97, 5e Journ\\'ees de l'Association Fran\\c{c}aise\n"
    "              d'Informatique Graphique},\n"
    " address =   {Rennes, France},\n"
    " year =      {1997},\n"
    " note =      {HAL Id: hal-00491654}\n"
    "}\n\n";

namespace {
// a cement bond (slot m of owned atom i) whose partner this processor does not own: measured,
// around the ring, by the processor that owns the partner (r stays 0 where none does)
struct FarBond {
  int i, m;
  tagint partner;
  double x[3], r;
};

void measure_far_bonds(int n, char *cbuf, void *ptr)
{
  auto *lmp = static_cast<LAMMPS *>(ptr);
  auto *bonds = reinterpret_cast<FarBond *>(cbuf);
  double **x = lmp->atom->x;
  for (int e = 0; e < n; e++) {
    const int j = lmp->atom->map(bonds[e].partner);
    if (j < 0 || j >= lmp->atom->nlocal) continue;
    double del[3] = {bonds[e].x[0] - x[j][0], bonds[e].x[1] - x[j][1], bonds[e].x[2] - x[j][2]};
    CementCompat::minimum_image(lmp->domain, del);
    bonds[e].r = sqrt(del[0] * del[0] + del[1] * del[1] + del[2] * del[2]);
  }
}

// a law as values: NINTS ints, then NDOUBLES doubles, whatever its kind (a corrupt node count in
// a restart file then shifts nothing that follows), as restart files and broadcasts carry it
constexpr int NINTS = 4;     // kind, relative, set, N
constexpr int NFIXED = 7;    // r0, gamma, k1, k2, k3, z2, z3; then d_i, F_i of every node slot
constexpr int NDOUBLES = NFIXED + 2 * CEMENT_MAX_NODES;

struct LawValues {
  int ints[NINTS] = {0};
  double values[NDOUBLES] = {0.0};    // node slots beyond N: 0

  LawValues() = default;
  explicit LawValues(const CementLaw &p)
  {
    const int n = (p.kind == CementLaw::NODES) ? p.nodes.n : 0;
    const int head[NINTS] = {p.kind, p.relative, p.set, n};
    const double fixed[NFIXED] = {p.r0, p.gamma, p.zones.k1, p.zones.k2, p.zones.k3, p.zones.z2,
                                  p.zones.z3};
    std::copy(head, head + NINTS, ints);
    std::copy(fixed, fixed + NFIXED, values);
    for (int i = 0; i < n; i++) {
      values[NFIXED + 2 * i] = p.nodes.d[i];
      values[NFIXED + 2 * i + 1] = p.nodes.f[i];
    }
  }
  CementLaw law() const    // N must be in range
  {
    CementLaw p;
    p.kind = ints[0];
    p.relative = ints[1];
    p.set = ints[2];
    p.nodes.n = ints[3];
    p.r0 = values[0];
    p.gamma = values[1];
    p.zones = {0.0, values[5], values[6], values[2], values[3], values[4]};
    for (int i = 0; i < p.nodes.n; i++) {
      p.nodes.d[i] = values[NFIXED + 2 * i];
      p.nodes.f[i] = values[NFIXED + 2 * i + 1];
    }
    return p;
  }
  void broadcast(MPI_Comm world)    // from processor 0
  {
    MPI_Bcast(ints, NINTS, MPI_INT, 0, world);
    MPI_Bcast(values, NDOUBLES, MPI_DOUBLE, 0, world);
  }
};

// the first quantity derived from law p at rest length r0 (1 when set: the relative widths'
// scale is checked again where the rest lengths are known) that is not finite, or nullptr
const char *overflow_of(const CementLaw &p, double r0)
{
  const double scale = p.relative ? r0 : 1.0;
  if (p.kind == CementLaw::ZONES) {
    const CementZones &z = p.zones;
    const double z2 = z.z2 * scale, z3 = z.z3 * scale, r = (r0 > 0.0) ? r0 : 1.0;
    if (!std::isfinite(r0 + z2 + z3)) return "the break distance r0 + z2 + z3";
    if (!std::isfinite(z.k2 * z2)) return "the cohesive strength k2 z2";
    if (!std::isfinite(z.k3 * z3)) return "the anti-reassembly barrier k3 z3";
    if (!std::isfinite(z.k2 * z2 * z2 + z.k3 * z3 * z3)) return "the energy to break k2 z2^2/4";
    if (!std::isfinite(z.k1 * r * r)) return "the stop zone's force k1 r0";
    return nullptr;
  }
  CementNodes q = p.nodes;
  if (cement_nodes_finalize(q)) return "the node law";
  for (int i = 0; i < q.n; i++) {
    if (!std::isfinite(q.e[i] * scale * scale)) return "the node law's energy";
    if (!std::isfinite(q.slope[i])) return "the node law's slope";
    if (i + 1 < q.n && !std::isfinite(q.d[i + 1] - q.d[i])) return "a node law's segment width";
  }
  return nullptr;
}
}    // namespace

/* ---------------------------------------------------------------------- */

BondCement::BondCement(LAMMPS *_lmp) :
    Bond(_lmp), stateless(0), dt_level(1.0), any_damped(0), bond_state(nullptr),
    bond_stored(nullptr), fast_bond(nullptr), maxbond_state(0),
    fast_bonds_stale(1), id_fix_dummy_history(nullptr), id_fix_bond_history(nullptr),
    fix_bond_history(nullptr), history_deleted(0), breaks(_lmp, "BOND_CEMENT_HISTORY"),
    set_report(_lmp)
{
  if (lmp->citeme) lmp->citeme->add(cite_cement);
  writedata = 1;
  // a broken bond stays in the topology as type 0 (as bond_style quartic): partial_flag makes
  // LAMMPS's neighbor lists skip type-0 bonds before they look for the partner atom, so that
  // broken bonds never count as lost when fragments part. bond_style hybrid then only mixes
  // the cement with styles that do the same (viscoelastic, quartic, bpm/*)
  partial_flag = 1;
  // b1-b4 of compute bond/local (single()), but none inside bond_style hybrid on a LAMMPS that
  // would crash on them or pass wrong ones (cement_compat.h)
  single_extra = CementCompat::bond_single_extra_for(dynamic_cast<BondHybrid *>(force->bond), 4);
  svector = new double[4];

  // the per-bond rest length and state live in fix CEMENT_HISTORY's per-atom rows. It can only
  // be made once the bonds exist, so a placeholder keeps its place in the fix list (as BondBPM
  // does); its ID is fixed so that a restart file finds its per-atom data again
  id_fix_bond_history = utils::strdup("BOND_CEMENT_HISTORY");
  id_fix_dummy_history = utils::strdup(fmt::format("BOND_CEMENT_DUMMY_{}", instance_total));
  modify->add_fix(fmt::format("{} all DUMMY ", id_fix_dummy_history));
}

/* ---------------------------------------------------------------------- */

BondCement::~BondCement()
{
  delete[] svector;
  // by ID, and only if they are there: an error while a fix was being made (a corrupt restart
  // record, say) may have left the placeholder deleted or the history unassigned
  if (modify->nfix) {
    if (id_fix_dummy_history && modify->get_fix_by_id(id_fix_dummy_history))
      modify->delete_fix(id_fix_dummy_history);
    auto *history = history_deleted
        ? nullptr
        : dynamic_cast<FixCementHistory *>(modify->get_fix_by_id(id_fix_bond_history));
    if (history) {
      history->deleted_flag = nullptr;
      modify->delete_fix(id_fix_bond_history);
    }
  }
  delete[] id_fix_dummy_history;
  delete[] id_fix_bond_history;
  memory->destroy(bond_state);
  memory->destroy(bond_stored);
  memory->sfree(fast_bond);
  if (allocated && !copymode) memory->destroy(setflag);
}

/* ---------------------------------------------------------------------- */

void BondCement::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (!begin_compute()) return;
  PlainPass pass{{atom->f, &changes, 0.0}, this};
  run_pass(0, neighbor->nbondlist, pass);
  after_passes(pass.power);
}

/* ----------------------------------------------------------------------
   what every step does before the loop: the state cache and the fast
   paths' entries; false when no bonds can exist
------------------------------------------------------------------------- */

bool BondCement::begin_compute()
{
  if (history_deleted) check_history();
  if (!fix_bond_history) return false;
  refresh_bond_state();
  if (fast_bonds_stale) refresh_fast_bonds();
  return true;
}

/* ----------------------------------------------------------------------
   after the loop: the dissipation ledger, once per step of the dynamics
   (not in a minimization); what the loop found that outlives it, in list
   order; then the watched bonds
------------------------------------------------------------------------- */

void BondCement::after_passes(double power)
{
  if (any_damped && update->whichflag == 1)
    ledger.add(power, update->setupflag ? 0.0 : update->dt * dt_level);
  for (const Change &c : changes) apply(c);
  release_changes(changes);
  if (!watched.empty()) check_watched();
}

/* ----------------------------------------------------------------------
   after the bond list has been rebuilt: each bond's rest length and state
   from the per-atom history (at the owned copies: with newton_bond off
   both hold the same values), the state cache, the fast paths' entries
------------------------------------------------------------------------- */

void BondCement::refresh_bond_state()
{
  const int nbondlist = neighbor->nbondlist;
  const bigint built = fix_bond_history->list_builds();
  if (built == state_cache.built && nbondlist == state_cache.nbondlist) return;
  fix_bond_history->tidy_at_new_list();
  if (nbondlist > maxbond_state || !fast_bond) {
    maxbond_state = nbondlist + nbondlist / 4 + 1;
    memory->destroy(bond_state);
    memory->create(bond_state, maxbond_state, "bond:bond_state");
    memory->destroy(bond_stored);
    memory->create(bond_stored, maxbond_state, "bond:bond_stored");
    memory->sfree(fast_bond);
    fast_bond = static_cast<FastBond *>(
        memory->smalloc(sizeof(FastBond) * maxbond_state, "bond:fast_bond"));
  }
  int **bondlist = neighbor->bondlist;
  watched.clear();
  size_t fresh = 0;    // never evaluated: each a change at its first evaluation
  const auto read = [&](int a, int m, double &r0, int &stored) {
    fix_bond_history->history(a, m, r0, stored);
  };
  for (int n = 0; n < nbondlist; n++) {
    const int type = bondlist[n][2];
    double r0 = 0.0;
    int state = 0;
    // LAMMPS lists a bond at the owned atom that holds it, first: read there, in list order
    // (no map lookup); else at the owned copies
    const int i1 = bondlist[n][0];
    const auto of_type = [type](int t) { return t == type; };
    const int m = (type > 0 && i1 < atom->nlocal)
        ? bond_slot_if(atom, i1, atom->tag[bondlist[n][1]], of_type)
        : -1;
    if (m >= 0)
      read(i1, m, r0, state);
    else if (type > 0)
      for_each_owned_copy_if(atom, i1, bondlist[n][1], of_type,
                             [&](int a, int k, int) { read(a, k, r0, state); });
    fast_bond[n].r0 = r0;
    bond_state[n] = bond_stored[n] = static_cast<unsigned char>(state);
    if (type > 0 && !state) fresh++;
    if (type > 0 && fast_form[type] == FAST_NODES && !cement_state_near_rest(state))
      watched.push_back(n);
  }
  // (one allocation for the set's changes: a growing vector holds two copies at once; and the
  // history's rows for the atoms that will hold their first state, all at once)
  if (fresh > 4096) changes.reserve(changes.size() + fresh);
  if (fresh > 0) {
    std::vector<char> counted(atom->nlocal, 0);
    int need = 0, most = 0;
    for (int n = 0; n < nbondlist; n++) {
      if (bondlist[n][2] <= 0 || bond_state[n] != 0) continue;
      // the atom that holds the bond (first in LAMMPS's list), and with newton_bond off the other
      for (int k = 0; k < (force->newton_bond ? 1 : 2); k++) {
        const int a = bondlist[n][k];
        if (a >= atom->nlocal || counted[a]) continue;
        counted[a] = 1;
        if (!fix_bond_history->has_row(a)) need++;
        int held = 0;
        for (int m = 0; m < atom->num_bond[a]; m++) {
          const int t = atom->bond_type[a][m];
          held += t > 0 && setflag[t];
        }
        most = MAX(most, held);
      }
    }
    fix_bond_history->reserve(need, most);
  }
  state_cache.state = bond_state;
  state_cache.stored = bond_stored;
  state_cache.fast = fast_bond;
  state_cache.built = built;
  state_cache.nlocal = atom->nlocal;
  state_cache.nghost = atom->nghost;
  state_cache.nbondlist = nbondlist;
  refresh_fast_bonds();
}

/* ----------------------------------------------------------------------
   every bond's fast path entry (see FastBond), from the state cache and the
   rest lengths
------------------------------------------------------------------------- */

void BondCement::refresh_fast_bonds()
{
  fast_bonds_stale = 0;
  int **bondlist = neighbor->bondlist;
  for (int n = 0; n < neighbor->nbondlist; n++) {
    const int type = bondlist[n][2];
    if (type > 0) fast_bond_entry(n, type, fast_bond[n].r0, bond_state[n]);
    else fast_bond_entry(n, 0, 0.0, 0);
    fast_bond[n].i1 = bondlist[n][0];
    fast_bond[n].i2 = bondlist[n][1];
  }
}

/* ----------------------------------------------------------------------
   a change found by the loop: the set report of a first evaluation; a
   change of state that must outlive the bond list to the history, and the
   break itself when irreversible; a fixed node-law bond leaving zones 1-2
   is watched
------------------------------------------------------------------------- */

void BondCement::apply(const Change &c)
{
  const int *bond = neighbor->bondlist[c.n];
  const int i1 = bond[0], i2 = bond[1], type = bond[2];
  if (!c.previous) set_report.first_evaluation(i1, i2, type, law[type], c.r0, c.r);
  if (!cement_state_stored(c.previous, c.state)) return;
  const bool lower_first = atom->tag[i1] < atom->tag[i2];
  const int lo = lower_first ? i1 : i2, hi = lower_first ? i2 : i1;
  store_state(c.n, lo, hi, type, c.r0, c.state);
  if (cement_state_breaks(c.state, stateless)) {
    neighbor->bondlist[c.n][2] = 0;
    breaks.break_bond(lo, hi, type, cement_break_zone(c.previous));
  } else if (fast_form[type] == FAST_NODES && cement_state_near_rest(c.previous) &&
             !cement_state_near_rest(c.state)) {
    watched.push_back(c.n);
  }
}

/* ----------------------------------------------------------------------
   the watched bonds that the loop took through the node law's fast path,
   i.e. that are back in zone 1 or 2 (a first evaluation, the end of a visit
   to zone 3, a re-assembly in stateless mode): their change of state, as
   law_general() would have made it. The positions are those of the loop,
   so r is the same to the bit.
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
    const double r0 = law[type].r0;
    if (!(r - r0 < nodes_dfast[type])) {    // through law_general(): already up to date
      if (!cement_state_near_rest(previous)) watched[kept++] = n;
      continue;
    }
    const int state = (r - r0 < 0.0) ? ZONE_STOP : ZONE_COHESION;
    bond_state[n] = static_cast<unsigned char>(state);
    apply({n, static_cast<unsigned char>(previous), static_cast<unsigned char>(state), r0, r});
  }
  watched.resize(kept);
}

/* ----------------------------------------------------------------------
   remember rest length and zone of bond n (atoms lo, hi: tag[lo] < tag[hi])
   in the list and in the per-atom arrays of the owned copies of both atoms
   (so they travel with the atoms); called only when they change, which is
   rare
------------------------------------------------------------------------- */

void BondCement::store_state(int n, int lo, int hi, int type, double r0, int state)
{
  bond_stored[n] = static_cast<unsigned char>(state);

  // stateless: separations and re-assemblies are counted once over all processors, where the
  // stored state changes at the copy of the lower-ID atom (newton_bond off) or the only copy
  for_each_owned_copy(atom, lo, hi, type, [&](int a, int m, int k) {
    if (stateless && (force->newton_bond || k == 0)) {
      const int old = fix_bond_history->state(a, m);
      breaks.count[CementBreaks::NSEPARATIONS] += cement_state_separates(old, state);
      breaks.count[CementBreaks::NREASSEMBLIES] += cement_state_reassembles(old, state);
    }
    if (cement_state_breaks(state, stateless)) fix_bond_history->forget(a, m);
    else fix_bond_history->store(a, m, r0, state);
  });
}

/* ----------------------------------------------------------------------
   a rest length captured now (instant set) must be usable: finite, and not
   0 with widths relative to it (coincident masses: the bond would be born
   broken, with zones of width 0)
------------------------------------------------------------------------- */

void BondCement::check_set_rest_length(int i1, int i2, int type, double r0)
{
  if (!std::isfinite(r0))
    error->one(FLERR, "Bond cement: bond {}-{} (type {}) has a non-finite length {} when its rest "
               "length is set", atom->tag[i1], atom->tag[i2], type, r0);
  if (r0 == 0.0 && law[type].relative)
    error->one(FLERR, "Bond cement: bond {}-{} (type {}) sets its rest length to 0 (the two masses "
               "coincide) with widths relative to it: zones of width 0; use absolute widths",
               atom->tag[i1], atom->tag[i2], type);
}

/* ---------------------------------------------------------------------- */

void BondCement::allocate()
{
  allocated = 1;
  const int np1 = atom->nbondtypes + 1;
  law.assign(np1, CementLaw());
  fast_form.assign(np1, FAST_NONE);
  nodes_dfast.assign(np1, -HUGE_VAL);
  nodes_kend.assign(np1, CEMENT_MAX_NODES);
  r0_max.assign(np1, 0.0);
  gamma_of.assign(np1, 0.0);
  memory->create(setflag, np1, "bond:setflag");
  for (int i = 0; i < np1; i++) setflag[i] = 0;
}

/* ----------------------------------------------------------------------
   fix CEMENT_HISTORY holds every captured rest length and state: a user's
   unfix of it must not leave the style working on freed memory
------------------------------------------------------------------------- */

void BondCement::check_history()
{
  if (!history_deleted) return;
  fix_bond_history = nullptr;
  error->all(FLERR, "Bond cement: its fix {} was deleted (unfix): the rest lengths and states of "
             "the cement bonds are lost; define bond_style cement again", id_fix_bond_history);
}

/* ----------------------------------------------------------------------
   bond_style cement [mode irreversible|stateless] [store/local fix-ID N]
   [special/update yes|no]
------------------------------------------------------------------------- */

void BondCement::settings(int narg, char **arg)
{
  if (auto *hybrid = dynamic_cast<BondHybrid *>(force->bond)) check_hybrid_partners(hybrid, narg, arg);
  for (int iarg = 0; iarg < narg;) {
    const std::string key = arg[iarg];
    if (key != "mode" && key != "store/local" && key != "special/update")
      error->all(FLERR, "Bond cement: keyword {} is unknown (expected mode irreversible|stateless, "
                 "store/local fix-ID N or special/update yes|no)", key);
    const int nvalues = (key == "store/local") ? 2 : 1;
    if (iarg + 1 + nvalues > narg)
      utils::missing_cmd_args(FLERR, "bond_style cement " + key, error);
    const char *value = arg[iarg + 1];
    if (key == "mode") {
      if (strcmp(value, "irreversible") != 0 && strcmp(value, "stateless") != 0)
        error->all(FLERR, "Bond cement: mode {} is unknown (must be irreversible or stateless)",
                   value);
      stateless = (strcmp(value, "stateless") == 0);
    } else if (key == "store/local") {
      if (!utils::is_id(value))
        error->all(FLERR, "Bond cement: store/local fix-ID {} is not a valid ID (letters, digits "
                   "and underscores)", value);
      const int every = utils::inumeric(FLERR, arg[iarg + 2], false, lmp);
      if (every <= 0)
        error->all(FLERR, "Bond cement: store/local N = {} is out of range (must be > 0)",
                   arg[iarg + 2]);
      breaks.set_store_local(value, every);
    } else {
      breaks.set_special_update(utils::logical(FLERR, value, false, lmp));
    }
    iarg += 1 + nvalues;
  }
  if (domain->box_exist) breaks.add_record_fix();
}

/* ----------------------------------------------------------------------
   under bond_style hybrid every sub-style must keep broken bonds as type 0
   (partial_flag), else BondHybrid::flags() stops with "Cannot hybridize
   bond styles with different topology settings" at the end of its
   settings(), before any init: the cement's own settings() is the last hook
   before it. The sub-styles before the cement exist; those after it are
   made for a moment from the rest of the command line (BondHybrid passes
   each sub-style a pointer into that line)
------------------------------------------------------------------------- */

void BondCement::check_hybrid_partners(BondHybrid *hybrid, int narg, char **arg)
{
  std::string lacking;
  for (int m = 0; m < hybrid->nstyles && lacking.empty(); m++)
    if (!hybrid->styles[m]->partial_flag) lacking = hybrid->keywords[m];
  const Input *in = lmp->input;
  if (in->arg && arg >= in->arg && arg + narg <= in->arg + in->narg)
    for (char **a = arg + narg; a < in->arg + in->narg && lacking.empty(); a++) {
      if (!force->bond_map->count(*a) || utils::strmatch(*a, "^cement")) continue;
      int sflag;
      const std::unique_ptr<Bond> other(force->new_bond(*a, 1, sflag));
      if (other && !other->partial_flag) lacking = *a;
    }
  if (!lacking.empty())
    error->all(FLERR, "Bond cement: bond_style hybrid cannot mix the cement with {}, which does not "
               "keep broken bonds as type 0 (partial_flag): for springs use bond_style viscoelastic "
               "with gamma 0 (its k is twice harmonic's K)", lacking);
}

/* ---------------------------------------------------------------------- */

void BondCement::coeff(int narg, char **arg)
{
  if (narg < 1) error->all(FLERR, "Bond cement: bond_coeff needs a bond type");
  if (!allocated) allocate();

  int ilo, ihi;
  utils::bounds(FLERR, arg[0], 1, atom->nbondtypes, ilo, ihi, error);
  const CementLaw p = parse_law(narg, arg);
  for (int i = ilo; i <= ihi; i++) {    // utils::bounds() refuses an empty range
    law[i] = p;
    setflag[i] = 1;
  }
}

/* ----------------------------------------------------------------------
   bond_coeff T zones k1 k2 k3 r0|set z2 z3 [widths absolute|relative] [gamma G]
   bond_coeff T nodes N d1 F1 ... dN FN [r0 VALUE|set] [widths ...] [gamma G]
   bond_coeff T file FILE ENTRY [r0 VALUE|set] [gamma G]
------------------------------------------------------------------------- */

CementLaw BondCement::parse_law(int narg, char **arg)
{
  const std::string who = fmt::format("Bond cement: bond_coeff {}", arg[0]);
  if (narg < 2)
    error->all(FLERR, "{}: expected 'bond_coeff T zones k1 k2 k3 r0 z2 z3 ...', 'bond_coeff T "
               "nodes N d1 F1 ...' or 'bond_coeff T file FILE ENTRY ...'", who);
  CementLaw p;
  p.set = 1;    // the default of node and file laws
  const std::string kind = arg[1];
  if (kind == "zones") {
    if (narg < 8)
      error->all(FLERR, "{} zones: expected 'bond_coeff T zones k1 k2 k3 r0 z2 z3 [widths "
                 "absolute|relative] [gamma G]', got {} args", who, narg);
    p.zones.k1 = utils::numeric(FLERR, arg[2], false, lmp);
    p.zones.k2 = utils::numeric(FLERR, arg[3], false, lmp);
    p.zones.k3 = utils::numeric(FLERR, arg[4], false, lmp);
    parse_rest_length(p, who, arg[5]);
    p.zones.z2 = utils::numeric(FLERR, arg[6], false, lmp);
    p.zones.z3 = utils::numeric(FLERR, arg[7], false, lmp);
    parse_law_keywords(p, narg, arg, 8, who, false, true);
  } else if (kind == "nodes") {
    if (narg < 3)
      error->all(FLERR, "{} nodes: expected 'bond_coeff T nodes N d1 F1 ... dN FN [r0 VALUE|set] "
                 "[widths ...] [gamma G]'", who);
    const int n = utils::inumeric(FLERR, arg[2], false, lmp);
    if (n < 2 || n > CEMENT_MAX_NODES)
      error->all(FLERR, "{}: N = {} nodes is out of range (must be 2 to {})", who, arg[2],
                 CEMENT_MAX_NODES);
    if (narg < 3 + 2 * n)
      error->all(FLERR, "{} nodes: {} nodes need {} values, got {}", who, n, 2 * n, narg - 3);
    p.kind = CementLaw::NODES;
    p.nodes.n = n;
    for (int i = 0; i < n; i++) {
      p.nodes.d[i] = utils::numeric(FLERR, arg[3 + 2 * i], false, lmp);
      p.nodes.f[i] = utils::numeric(FLERR, arg[4 + 2 * i], false, lmp);
    }
    parse_law_keywords(p, narg, arg, 3 + 2 * n, who, true, true);
  } else if (kind == "file") {
    if (narg < 4)
      error->all(FLERR, "{} file: expected 'bond_coeff T file FILE ENTRY [r0 VALUE|set] "
                 "[gamma G]'", who);
    read_file_entry(p, arg[2], arg[3]);
    parse_law_keywords(p, narg, arg, 4, who, true, false);
  } else {
    error->all(FLERR, "{}: law {} is unknown (must be zones, nodes or file)", who, kind);
  }

  return check_law(p, who);
}

/* ----------------------------------------------------------------------
   r0 VALUE or set
------------------------------------------------------------------------- */

void BondCement::parse_rest_length(CementLaw &p, const std::string &who, const char *value)
{
  p.set = (strcmp(value, "set") == 0);
  p.r0 = p.set ? 0.0 : utils::numeric(FLERR, value, false, lmp);
  if (!std::isfinite(p.r0) || p.r0 < 0.0)
    error->all(FLERR, "{}: r0 = {} is out of range (must be >= 0 or 'set')", who, value);
}

/* ----------------------------------------------------------------------
   keywords after the law: r0 VALUE|set, widths absolute|relative, gamma G
------------------------------------------------------------------------- */

void BondCement::parse_law_keywords(CementLaw &p, int narg, char **arg, int iarg,
                                    const std::string &who, bool allow_r0, bool allow_widths)
{
  for (; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg) error->all(FLERR, "{}: keyword {} needs a value", who, key);
    const char *val = arg[iarg + 1];
    if (key == "r0" && allow_r0) {
      parse_rest_length(p, who, val);
    } else if (key == "widths" && allow_widths) {
      if (strcmp(val, "absolute") != 0 && strcmp(val, "relative") != 0)
        error->all(FLERR, "{}: widths {} is unknown (must be absolute or relative)", who, val);
      p.relative = (strcmp(val, "relative") == 0);
    } else if (key == "gamma") {
      p.gamma = utils::numeric(FLERR, val, false, lmp);
      RangeCheck::finite_nonnegative(error, FLERR, who, "gamma", p.gamma, val);
    } else {
      error->all(FLERR, "{}: keyword {} is unknown or not allowed here (allowed: {}{}gamma)", who,
                 key, allow_r0 ? "r0, " : "", allow_widths ? "widths, " : "");
    }
  }
}

/* ----------------------------------------------------------------------
   law p checked, its node law (if any) finalized
------------------------------------------------------------------------- */

CementLaw BondCement::check_law(CementLaw p, const std::string &who)
{
  const auto shown = [](double value) { return fmt::format("{}", value); };
  if (p.kind == CementLaw::ZONES) {
    const CementZones &z = p.zones;
    RangeCheck::finite_nonnegative(error, FLERR, who, "k1", z.k1, shown(z.k1));
    RangeCheck::finite_nonnegative(error, FLERR, who, "k2", z.k2, shown(z.k2));
    RangeCheck::finite_nonnegative(error, FLERR, who, "k3", z.k3, shown(z.k3));
    RangeCheck::finite_positive(error, FLERR, who, "z2", z.z2, shown(z.z2));
    RangeCheck::finite_nonnegative(error, FLERR, who, "z3", z.z3, shown(z.z3));
  } else if (p.kind == CementLaw::NODES) {
    if (p.nodes.n < 2 || p.nodes.n > CEMENT_MAX_NODES)
      error->all(FLERR, "{}: N = {} nodes is out of range (must be 2 to {})", who, p.nodes.n,
                 CEMENT_MAX_NODES);
    const char *msg = cement_nodes_finalize(p.nodes);
    if (msg) error->all(FLERR, "{}: bad node law: {}", who, msg);
    if (p.nodes.d[p.nodes.n - 1] <= 0.0)
      error->all(FLERR, "{}: the last node d = {} must lie beyond the rest length (d > 0), else "
                 "the bond is born broken", who, p.nodes.d[p.nodes.n - 1]);
  } else {
    error->all(FLERR, "{}: law kind {} is unknown (must be zones or nodes)", who, p.kind);
  }
  if (p.relative != 0 && p.relative != 1)
    error->all(FLERR, "{}: widths flag {} is out of range (must be 0 absolute or 1 relative)",
               who, p.relative);
  if (p.set != 0 && p.set != 1)
    error->all(FLERR, "{}: set flag {} is out of range (must be 0 or 1)", who, p.set);
  if (!std::isfinite(p.r0) || p.r0 < 0.0)
    error->all(FLERR, "{}: r0 = {} is out of range (must be >= 0 or 'set')", who, p.r0);
  RangeCheck::finite_nonnegative(error, FLERR, who, "gamma", p.gamma, shown(p.gamma));
  if (!p.set && p.relative && p.r0 == 0.0)
    error->all(FLERR, "{}: r0 = 0 with relative widths gives zones of width 0 (the bond is born "
               "broken): give r0 > 0, r0 set, or absolute widths", who);
  const char *overflow = overflow_of(p, p.set ? 1.0 : p.r0);
  if (overflow)
    error->all(FLERR, "{}: {} overflows (is not finite): the law's values are too large", who,
               overflow);
  return p;
}

/* ----------------------------------------------------------------------
   one named entry of a cement parameter file, read on proc 0 with LAMMPS's
   PotentialFileReader (UNITS: tag, comments, LAMMPS_POTENTIALS), then sent
     NAME zones k1 k2 k3 z2 z3 relative|absolute
     NAME nodes N relative|absolute   + N lines "d F"
   The whole file is read, so that a name defined twice is an error; an
   entry's shape is always checked (a nodes entry's count says how many
   lines follow), its values only when it is the one asked for.
------------------------------------------------------------------------- */

void BondCement::read_file_entry(CementLaw &p, const char *file, const char *entry)
{
  std::string problem;
  if (comm->me == 0) {
    PotentialFileReader reader(lmp, file, "cement");
    bool found = false;
    try {
      std::set<std::string> names;
      while (char *line = reader.next_line()) {
        ValueTokenizer values(line);
        const std::string name = values.next_string();
        if (!values.has_next()) throw TokenizerException("entry without a law", name);
        const std::string kind = values.next_string();
        if (!names.insert(name).second)
          throw TokenizerException("entry defined twice (names must be unique)", name);
        CementLaw q;
        try {
          if (kind == "zones") {
            if (values.count() != 8)
              throw std::runtime_error(fmt::format(
                  "a zones entry needs 'NAME zones k1 k2 k3 z2 z3 relative|absolute': '{}'", name));
            for (double *v : {&q.zones.k1, &q.zones.k2, &q.zones.k3, &q.zones.z2, &q.zones.z3})
              *v = values.next_double();
          } else if (kind == "nodes") {
            if (values.count() != 4)
              throw std::runtime_error(
                  fmt::format("a nodes entry needs 'NAME nodes N relative|absolute': '{}'", name));
            const std::string count = values.next_string();
            if (!utils::is_integer(count) || std::stol(count) < 2 ||
                std::stol(count) > CEMENT_MAX_NODES)
              throw std::runtime_error(fmt::format("entry {}: the number of nodes must be an "
                                                   "integer from 2 to {}, got '{}'",
                                                   name, CEMENT_MAX_NODES, count));
            q.kind = CementLaw::NODES;
            q.nodes.n = std::stoi(count);
            std::string bad_node;
            for (int i = 0; i < q.nodes.n; i++) {
              char *node_line = reader.next_line();
              if (!node_line)
                throw std::runtime_error(fmt::format(
                    "entry {}: the file ends before its {} node lines", name, q.nodes.n));
              try {
                ValueTokenizer node(node_line);
                if (node.count() != 2) throw TokenizerException("a node line needs 'd F'", name);
                q.nodes.d[i] = node.next_double();
                q.nodes.f[i] = node.next_double();
              } catch (TokenizerException &e) {
                if (bad_node.empty()) bad_node = e.what();
              }
            }
            if (!bad_node.empty()) throw TokenizerException(bad_node, name);
          } else {
            throw std::runtime_error(fmt::format(
                "the law of an entry must be zones or nodes: '{}' (entry {})", kind, name));
          }
          const std::string widths = values.next_string();
          if (widths != "relative" && widths != "absolute")
            throw TokenizerException("widths must be relative or absolute", widths);
          q.relative = (widths == "relative");
          if (name == entry) {
            q.set = 1;
            p = q;
            found = true;
          }
        } catch (TokenizerException &e) {
          if (name == entry) throw;
        }
      }
    } catch (std::exception &e) {
      problem = fmt::format("Bond cement: error reading cement file {}: {}", file, e.what());
    }
    if (problem.empty() && !found)
      problem = fmt::format("Bond cement: entry {} not found in cement file {}", entry, file);
  }

  RangeCheck::error_all_from_any(lmp, FLERR, problem);
  LawValues v(p);
  v.broadcast(world);
  p = v.law();
}

/* ----------------------------------------------------------------------
   full precision; a file law is written as the zones or nodes it holds
------------------------------------------------------------------------- */

std::string BondCement::data_line(int i, const CementLaw &p)
{
  const std::string r0 = p.set ? std::string("set") : fmt::format("{:.17g}", p.r0);
  const char *widths = p.relative ? "relative" : "absolute";
  if (p.kind == CementLaw::ZONES)
    return fmt::format(
        "{} zones {:.17g} {:.17g} {:.17g} {} {:.17g} {:.17g} widths {} gamma {:.17g}\n", i,
        p.zones.k1, p.zones.k2, p.zones.k3, r0, p.zones.z2, p.zones.z3, widths, p.gamma);
  std::string line = fmt::format("{} nodes {}", i, p.nodes.n);
  for (int k = 0; k < p.nodes.n; k++)
    line += fmt::format(" {:.17g} {:.17g}", p.nodes.d[k], p.nodes.f[k]);
  return line + fmt::format(" r0 {} widths {} gamma {:.17g}\n", r0, widths, p.gamma);
}

/* ---------------------------------------------------------------------- */

CementLaw BondCement::read_law(FILE *fp, int type)
{
  LawValues v;
  if (comm->me == 0) {
    utils::sfread(FLERR, v.ints, sizeof(int), NINTS, fp, nullptr, error);
    utils::sfread(FLERR, v.values, sizeof(double), NDOUBLES, fp, nullptr, error);
  }
  v.broadcast(world);
  const std::string who = fmt::format("Bond cement: read_restart type {}", type);
  const int n = v.ints[3];
  if (v.ints[0] == CementLaw::ZONES && n != 0)
    error->all(FLERR, "{}: N = {} nodes is out of range (must be 0 for a zones law)", who, n);
  if (n < 0 || n > CEMENT_MAX_NODES)
    error->all(FLERR, "{}: N = {} nodes is out of range (must be 2 to {})", who, n,
               CEMENT_MAX_NODES);
  return check_law(v.law(), who);
}

/* ---------------------------------------------------------------------- */

void BondCement::init_style()
{
  // under KOKKOS the host's bond list (neighbor->bondlist), which the history reads, is left unset
  if (lmp->kokkos && !kokkosable)
    error->all(FLERR, "Bond cement: {} cannot run with KOKKOS on (-k on): use bond_style cement/kk "
               "(-sf kk)", force->bond_style);
  // with rRESPA the bonds act, and dissipate, at their own level's timestep
  dt_level = 1.0;
  if (update->whichflag == 1 && utils::strmatch(update->integrate_style, "^respa")) {
    auto *respa = dynamic_cast<Respa *>(update->integrate);
    if (respa) dt_level = respa->step[respa->level_bond] / respa->step[respa->nlevels - 1];
  }

  for (int i = 1; i <= atom->nbondtypes; i++)
    if (setflag[i] && law[i].gamma > 0.0 && !comm->ghost_velocity)
      error->all(FLERR, "Bond cement: gamma > 0 (bond type {}) needs the velocities of ghost "
                 "atoms: use 'comm_modify vel yes'", i);

  // a broken bond leaves the topology, and would leave behind angles, dihedrals and impropers
  // that name it (bond_style quartic refuses them for the same reason)
  if (atom->nangles || atom->ndihedrals || atom->nimpropers)
    error->all(FLERR, "Bond cement: cannot be used with angles, dihedrals or impropers ({} {} {} "
               "defined): they would act across a broken bond", atom->nangles, atom->ndihedrals,
               atom->nimpropers);

  breaks.init();
  if (single_extra == 0 && comm->me == 0)
    error->warning(FLERR, "Bond cement: inside bond_style hybrid on this LAMMPS, no extra values "
                   "(b1-b4 of compute bond/local): see tools/lammps-patches/");

  init_history();
  prepare_fast_paths();
  check_break_distances();
  if (update->whichflag == 2) breaks.start_minimize();
}

/* ----------------------------------------------------------------------
   fix CEMENT_HISTORY: made in place of its placeholder once the bonds exist,
   told what it needs, given back what a restart file or a data file holds
------------------------------------------------------------------------- */

void BondCement::init_history()
{
  check_history();
  if (!fix_bond_history && atom->bond_per_atom > 0) {
    auto *newfix = modify->replace_fix(
        id_fix_dummy_history, fmt::format("{} all CEMENT_HISTORY 0 1", id_fix_bond_history), 1);
    fix_bond_history = dynamic_cast<FixCementHistory *>(newfix);
    delete[] id_fix_dummy_history;
    id_fix_dummy_history = nullptr;
  }
  if (!fix_bond_history) return;

  fix_bond_history->setflag = setflag;
  fix_bond_history->breaks = &breaks;
  fix_bond_history->set_report = &set_report;
  fix_bond_history->state_cache = &state_cache;
  fix_bond_history->deleted_flag = &history_deleted;
  fix_bond_history->topology_fixes = !modify->get_fix_by_style("^bond/").empty();
  if (fix_bond_history->restored) {    // after read_restart: the breaks go on from the file's
    breaks.restore(fix_bond_history->saved);
    fix_bond_history->restored = false;
  }
  fix_bond_history->import_data_sections();
  fix_bond_history->check_states(stateless);

  int anyset = 0;
  for (int i = 1; i <= atom->nbondtypes; i++)
    if (setflag[i] && law[i].set) anyset = 1;
  fix_bond_history->data_relevant = anyset || stateless;
  fix_bond_history->update_wd_section();
}

/* ----------------------------------------------------------------------
   the inner loop's form of each law (see fast_form in the header)
------------------------------------------------------------------------- */

void BondCement::prepare_fast_paths()
{
  fast_bonds_stale = 1;    // their widths, from the laws (fix adapt may have changed them)
  any_damped = 0;
  for (int i = 1; i <= atom->nbondtypes; i++) {
    const CementLaw &p = law[i];
    gamma_of[i] = setflag[i] ? p.gamma : 0.0;
    if (gamma_of[i] > 0.0) any_damped = 1;
    fast_form[i] = FAST_NONE;
    nodes_dfast[i] = -HUGE_VAL;    // r - r0 < -inf never holds: no fast path
    if (!setflag[i]) continue;
    if (p.kind == CementLaw::ZONES) {
      fast_form[i] = FAST_ZONES;
    } else if (!p.set && !p.relative) {
      fast_form[i] = FAST_NODES;
      // tested on d = r - r0 itself (not r against r0 + d_fast, which rounds): d < d_fast, so
      // the nodes from the first at or beyond d_fast on lie beyond d and need no counting
      nodes_dfast[i] = cement_nodes_bonded_extension(p.nodes);
      nodes_kend[i] = cement_nodes_first_at_or_beyond(p.nodes, nodes_dfast[i]);
    }
  }
}

/* ----------------------------------------------------------------------
   every intact cement bond's length now (a partner owned by another
   processor is measured there): the largest rest length of each set law's
   bonds (captured, or their length now) into r0_max, the longest bond
   {length, ID, ID, type} into longest; this processor's
------------------------------------------------------------------------- */

void BondCement::measure_bonds(double *longest)
{
  for (double &r0 : r0_max) r0 = 0.0;
  const auto take = [&](int i, int m, double r) {
    const int type = atom->bond_type[i][m];
    if (law[type].set) r0_max[type] = MAX(r0_max[type], rest_length(i, m, type, r));
    if (r <= longest[0]) return;
    longest[0] = r;
    longest[1] = static_cast<double>(MIN(atom->tag[i], atom->bond_atom[i][m]));
    longest[2] = static_cast<double>(MAX(atom->tag[i], atom->bond_atom[i][m]));
    longest[3] = type;
  };
  double **x = atom->x;
  std::vector<FarBond> far;
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < atom->num_bond[i]; m++) {
      const int type = atom->bond_type[i][m];
      if (type <= 0 || !setflag[type]) continue;
      const int j = atom->map(atom->bond_atom[i][m]);
      if (j < 0 || j >= atom->nlocal) {
        far.push_back({i, m, atom->bond_atom[i][m], {x[i][0], x[i][1], x[i][2]}, 0.0});
        continue;
      }
      double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
      CementCompat::minimum_image(domain, del);
      take(i, m, sqrt(del[0] * del[0] + del[1] * del[1] + del[2] * del[2]));
    }
  comm->ring(far.size(), sizeof(FarBond), far.data(), 0, measure_far_bonds, far.data(),
             (void *) lmp);
  for (const FarBond &b : far) take(b.i, b.m, b.r);
}

/* ----------------------------------------------------------------------
   every law's break distance r2: not absurd, and within the ghost cutoff, so
   that no bond goes missing before it breaks; then every bond's length
------------------------------------------------------------------------- */

void BondCement::check_break_distances()
{
  const int ntypes = atom->nbondtypes;
  double longest[4] = {0.0, 0.0, 0.0, 0.0};
  measure_bonds(longest);
  MPI_Allreduce(MPI_IN_PLACE, r0_max.data(), ntypes + 1, MPI_DOUBLE, MPI_MAX, world);

  // a break distance a thousand times the box is a mistake of units or of a value, and LAMMPS,
  // which sizes its ghost cutoff from it when there is no pair style, would crash on it
  const double extent = MAX(domain->xprd, MAX(domain->yprd, domain->zprd));
  double r2max = 0.0;
  int tmax = 0;
  for (int i = 1; i <= ntypes; i++) {
    if (!setflag[i]) continue;
    const double r2 = cement_law_break_distance(law[i], law[i].set ? r0_max[i] : law[i].r0);
    if (!std::isfinite(r2) || r2 > 1e3 * extent)
      error->all(FLERR, "Bond cement: bond type {} breaks at r2 = {:.8g}, more than 1000 times the "
                 "box ({:.8g}): check the law's widths, rest length and units", i, r2, extent);
    if (r2 > r2max) {
      r2max = r2;
      tmax = i;
    }
  }

  // a bond must not go missing before it breaks: its partner must stay within the ghost cutoff.
  // Beyond it, the partner is missing on the other processor (LAMMPS's "Bond atom missing in
  // image check"), or on one processor in a periodic box the bond finds a wrong image of it
  if (comm->nprocs == 1 && !domain->xperiodic && !domain->yperiodic && !domain->zperiodic) return;
  const double cut = ghost_cutoff();
  if (r2max > cut)
    error->all(FLERR, "Bond cement: bond type {} breaks at r2 = {:.8g}, beyond the ghost atom "
               "cutoff {:.8g}: use 'comm_modify cutoff {:.8g}' (or larger)", tmax, r2max, cut,
               r2max + neighbor->skin);
  if (update->whichflag == 0) return;    // the lengths at a run's set-up, not at write_data
  double rmax = 0.0;
  MPI_Allreduce(&longest[0], &rmax, 1, MPI_DOUBLE, MPI_MAX, world);
  if (rmax <= cut) return;
  const std::string mine = (longest[0] < rmax) ? std::string() :
      fmt::format("Bond cement: bond {:.0f}-{:.0f} (type {:.0f}) is {:.8g} long at the set-up, "
                  "beyond the ghost atom cutoff {:.8g} (its atoms would miss each other): use "
                  "'comm_modify cutoff {:.8g}' (or larger)", longest[1], longest[2], longest[3],
                  rmax, cut, rmax + neighbor->skin);
  RangeCheck::error_all_from_any(lmp, FLERR, mine);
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
  const double r0 = law[i].set ? r0_max[i] : law[i].r0;
  return MAX(r0, cement_law_break_distance(law[i], r0) / 1.5);
}

/* ---------------------------------------------------------------------- */

// the first int of the style's restart record; -2 (laws as struct bytes) and 0 or 1 (the mode
// first) are earlier formats, refused
static constexpr int RESTART_FORMAT = -4;

void BondCement::write_restart_settings(FILE *fp)
{
  fwrite(&RESTART_FORMAT, sizeof(int), 1, fp);
  fwrite(&stateless, sizeof(int), 1, fp);
  breaks.write_restart_settings(fp);
}

/* ---------------------------------------------------------------------- */

void BondCement::read_restart_settings(FILE *fp)
{
  int format = 0;
  if (comm->me == 0) utils::sfread(FLERR, &format, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&format, 1, MPI_INT, 0, world);
  if (format == -2 || format == 0 || format == 1)
    error->all(FLERR, "Bond cement: read_restart: restart file of an earlier version (format {}): "
               "carry it over as a data file written by that version", format);
  if (format != RESTART_FORMAT)
    error->all(FLERR, "Bond cement: read_restart: mode {} is corrupt (must be 0 irreversible or 1 "
               "stateless)", format);
  if (comm->me == 0) utils::sfread(FLERR, &stateless, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&stateless, 1, MPI_INT, 0, world);
  if (stateless != 0 && stateless != 1)
    error->all(FLERR, "Bond cement: read_restart: mode {} is corrupt (must be 0 irreversible or 1 "
               "stateless)", stateless);
  breaks.read_restart_settings(fp);
}

/* ---------------------------------------------------------------------- */

void BondCement::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->nbondtypes; i++) {
    const LawValues v(law[i]);
    fwrite(v.ints, sizeof(int), NINTS, fp);
    fwrite(v.values, sizeof(double), NDOUBLES, fp);
  }
}

/* ----------------------------------------------------------------------
   what a restart file holds is checked as bond_coeff checks it: a corrupt
   file is an error
------------------------------------------------------------------------- */

void BondCement::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  if (domain->box_exist) breaks.add_record_fix();    // for the dumps a script defines next
  allocate();
  for (int i = 1; i <= atom->nbondtypes; i++) {
    law[i] = read_law(fp, i);
    setflag[i] = 1;
  }
}

/* ----------------------------------------------------------------------
   the laws as bond_coeff lines; the captured rest lengths and states go to
   the "Cement Bonds" sections, written by fix CEMENT_HISTORY
------------------------------------------------------------------------- */

void BondCement::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->nbondtypes; i++) fputs(data_line(i, law[i]).c_str(), fp);
}

/* ----------------------------------------------------------------------
   the rest length of bond slot m of owned atom a, of this type, whose
   length is r now
------------------------------------------------------------------------- */

double BondCement::rest_length(int a, int m, int type, double r)
{
  double r0 = 0.0;
  int state = 0;
  if (fix_bond_history) fix_bond_history->history(a, m, r0, state);
  return cement_rest_length(law[type], state != 0, r0, r);
}

/* ----------------------------------------------------------------------
   the bond i-j of this type as stored on an owned copy of i or j: BROKEN
   (type 0), BONDED with its rest length, or NOT_A_BOND: i and j are not two
   atoms holding such a bond (bond_write passes atom types as i and j)
------------------------------------------------------------------------- */

int BondCement::rest_length_of(int i, int j, int type, double &r0)
{
  r0 = law[type].r0;
  const int nall = atom->nlocal + atom->nghost;
  if (i < 0 || j < 0 || i >= nall || j >= nall || i == j) return NOT_A_BOND;
  int found = NOT_A_BOND;
  for_each_owned_copy(atom, i, j, type, [&](int a, int m, int) {
    double **x = atom->x;
    const double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
    if (!found) r0 = rest_length(a, m, type, sqrt(del[0] * del[0] + del[1] * del[1] + del[2] * del[2]));
    found = BONDED;
  });
  if (!found) for_each_owned_copy(atom, i, j, 0, [&](int, int, int) { found = BROKEN; });
  return found;
}

/* ----------------------------------------------------------------------
   svector: r0, zone, extension r - r0, strain (r - r0)/r0. Without a bond
   (bond_write) the law itself at its fixed rest length, without damping;
   a law that sets its rest length per bond has no curve of its own
------------------------------------------------------------------------- */

double BondCement::single(int type, double rsq, int i, int j, double &fforce)
{
  if (history_deleted) check_history();
  const CementLaw &p = law[type];
  const double r = sqrt(rsq);
  double r0;
  const int found = rest_length_of(i, j, type, r0);
  if (found == NOT_A_BOND && p.set)
    error->one(FLERR, "Bond cement: bond type {} sets its rest length per bond (r0 set): it has no "
               "curve of its own (bond_write); give it 'r0 VALUE' to tabulate it", type);
  double energy = 0.0;
  int zone = ZONE_FREE;
  const double force_r = (found != BROKEN) ? cement_law_force(p, r0, r, energy, zone) : 0.0;
  fforce = 0.0;
  if (r > 0.0 && (zone != ZONE_FREE || stateless)) {
    fforce = force_r / r;
    double **x = atom->x;
    if (zone != ZONE_FREE && found == BONDED)
      dashpot<1>(p.gamma, atom->v, i, j, atom->nlocal, x[i][0] - x[j][0], x[i][1] - x[j][1],
                 x[i][2] - x[j][2], rsq, r, fforce);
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
  dim = 1;
  // per bond type: the damping along the bond while bonded (for fix dt/advisor)
  if (strcmp(str, "gamma") == 0) return (void *) gamma_of.data();
  // the last set report's figures (CementSetReport::last, cement_set_report.h)
  if (strcmp(str, "set_check") == 0) return (void *) set_report.last;
  return nullptr;
}

/* ---------------------------------------------------------------------- */

double BondCement::memory_usage()
{
  const double per_type = sizeof(CementLaw) + 2 * sizeof(int) + 3 * sizeof(double);
  return (double) (atom->nbondtypes + 1) * per_type +
      (double) maxbond_state * (2 * sizeof(unsigned char) + sizeof(FastBond));
}

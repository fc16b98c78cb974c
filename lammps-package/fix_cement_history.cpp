/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#include "fix_cement_history.h"

#include "cement_state.h"
#include "range_checks.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

using namespace LAMMPS_NS;
using namespace CementKernel;

/* ---------------------------------------------------------------------- */

FixCementHistory::FixCementHistory(LAMMPS *_lmp, int narg, char **arg) :
    FixBondHistory(_lmp, narg, arg), breaks(nullptr), set_report(nullptr), state_cache(nullptr),
    data_relevant(0), deleted_flag(nullptr), restored(false)
{
  setflag = nullptr;    // set by the bond style (FixBondHistory leaves it unset)
  wd_section = 0;    // until some cement bond has a state worth writing
  restart_peratom = 1;
  maxexchange = 1;    // a count, then 3 values per entry (grows with the rows' width)
  maxexchange_dynamic = 1;
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
}

FixCementHistory::~FixCementHistory()
{
  if (deleted_flag) *deleted_flag = 1;
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(row);
  memory->sfree(partner_pool);
  memory->sfree(state_pool);
  memory->sfree(rest_pool);
}

double FixCementHistory::memory_usage()
{
  return static_cast<double>(nmax_row) * sizeof(int) +
      static_cast<double>(maxrows) * width *
      (sizeof(tagint) + sizeof(unsigned char) + sizeof(double)) +
      static_cast<double>(free_rows.capacity()) * sizeof(int);
}

/* ----------------------------------------------------------------------
   the rows (see the header)
------------------------------------------------------------------------- */

void FixCementHistory::resize_pool(int rows, int entries)
{
  const auto bytes = [](int n, int w, std::size_t size) {
    return static_cast<bigint>(n) * w * static_cast<bigint>(size);
  };
  if (entries != width) {    // a new stride: the rows handed out are copied entry by entry
    auto *p = static_cast<tagint *>(memory->smalloc(bytes(rows, entries, sizeof(tagint)),
                                                    "cement/history:partner"));
    auto *s = static_cast<unsigned char *>(memory->smalloc(bytes(rows, entries, 1),
                                                           "cement/history:state"));
    auto *r = static_cast<double *>(memory->smalloc(bytes(rows, entries, sizeof(double)),
                                                    "cement/history:rest"));
    for (int k = 0; k < rows; k++)
      for (int c = 0; c < entries; c++) {
        const bool old = k < nused && c < width;
        const bigint from = static_cast<bigint>(k) * width + c;
        const bigint to = static_cast<bigint>(k) * entries + c;
        p[to] = old ? partner_pool[from] : 0;
        s[to] = old ? state_pool[from] : 0;
        r[to] = old ? rest_pool[from] : 0.0;
      }
    memory->sfree(partner_pool);
    memory->sfree(state_pool);
    memory->sfree(rest_pool);
    partner_pool = p;
    state_pool = s;
    rest_pool = r;
    width = entries;
  } else {
    partner_pool = static_cast<tagint *>(memory->srealloc(
        partner_pool, bytes(rows, width, sizeof(tagint)), "cement/history:partner"));
    state_pool = static_cast<unsigned char *>(
        memory->srealloc(state_pool, bytes(rows, width, 1), "cement/history:state"));
    rest_pool = static_cast<double *>(
        memory->srealloc(rest_pool, bytes(rows, width, sizeof(double)), "cement/history:rest"));
  }
  maxrows = rows;
  maxexchange = 1 + 3 * width;
}

void FixCementHistory::reserve(int rows, int entries)
{
  const int need = std::max(maxrows, nused + rows - static_cast<int>(free_rows.size()));
  if (need > maxrows || entries > width) resize_pool(need, std::max({width, entries, 1}));
}

int FixCementHistory::take_row(int i)
{
  if (free_rows.empty() && nused == maxrows)
    resize_pool(maxrows + std::max(1024, maxrows / 2), std::max(width, 1));
  int r;
  if (!free_rows.empty()) {
    r = free_rows.back();
    free_rows.pop_back();
  } else {
    r = nused++;
  }
  row[i] = r;
  for (int c = 0; c < width; c++) clear_entry(r * width + c);
  return r;
}

void FixCementHistory::release_row(int i)
{
  if (row[i] < 0) return;
  free_rows.push_back(row[i]);
  row[i] = -1;
}

int FixCementHistory::entries_of(int i) const
{
  if (row[i] < 0) return 0;
  int n = 0;
  for (int c = 0; c < width; c++) n += partner_pool[row[i] * width + c] != 0;
  return n;
}

// an entry whose partner no longer shares a cement bond with i (removed by delete_bonds, or
// the partner deleted): free. A bond turned off (negative type) keeps its history for undo
void FixCementHistory::tidy(int i)
{
  if (row[i] < 0 || !setflag) return;
  const int first = row[i] * width;
  for (int e = first; e < first + width; e++) {
    if (partner_pool[e] == 0) continue;
    const int m = bond_slot_if(atom, i, partner_pool[e], [&](int type) {
      const int t = std::abs(type);
      return t > 0 && setflag[t];
    });
    if (m < 0) clear_entry(e);
  }
  if (entries_of(i) == 0) release_row(i);
}

void FixCementHistory::tidy_all()
{
  for (int i = 0; i < atom->nlocal; i++) tidy(i);
  nbonds_tidied = atom->nbonds;
}

int FixCementHistory::new_entry(int i, tagint partner)
{
  if (row[i] < 0) take_row(i);
  for (int pass = 0; pass < 2; pass++) {
    const int first = row[i] * width;
    for (int e = first; e < first + width; e++)
      if (partner_pool[e] == 0) {
        partner_pool[e] = partner;
        return e;
      }
    if (pass == 0) {
      tidy(i);
      if (row[i] < 0) take_row(i);
    }
  }
  // every entry in use: one more for every row
  resize_pool(maxrows, width + 1);
  const int e = row[i] * width + width - 1;
  partner_pool[e] = partner;
  return e;
}

void FixCementHistory::store(int i, int m, double r0, int value)
{
  const tagint partner = atom->bond_atom[i][m];
  int e = entry(i, partner);
  if (e < 0) e = new_entry(i, partner);
  state_pool[e] = static_cast<unsigned char>(value);
  rest_pool[e] = r0;
}

void FixCementHistory::store_state(int i, int m, int value, double r0)
{
  const int e = entry(i, atom->bond_atom[i][m]);
  if (e < 0) store(i, m, r0, value);
  else state_pool[e] = static_cast<unsigned char>(value);
}

void FixCementHistory::forget(int i, int m)
{
  const int e = entry(i, atom->bond_atom[i][m]);
  if (e < 0) return;
  clear_entry(e);
  if (entries_of(i) == 0) release_row(i);
}

/* ----------------------------------------------------------------------
   the per-atom part: an index, the rows travel with it. A slot left by an
   atom that moved (copy_arrays) or left (pack_exchange) may still name a row
   another atom holds: a new atom there is given no row (set_arrays,
   unpack_exchange, unpack_restart), never the old one's
------------------------------------------------------------------------- */

void FixCementHistory::grow_arrays(int nmax)
{
  memory->grow(row, nmax, "cement/history:row");
  for (int i = nmax_row; i < nmax; i++) row[i] = -1;
  nmax_row = nmax;
}

void FixCementHistory::copy_arrays(int i, int j, int delflag)
{
  if (delflag && i != j) release_row(j);
  row[j] = row[i];
}

void FixCementHistory::set_arrays(int i)
{
  row[i] = -1;
}

// atom i's entries, 3 values each (partner, state, rest length), from buf[0]: how many values
int FixCementHistory::pack_entries(int i, double *buf) const
{
  int n = 0;
  if (row[i] < 0) return n;
  const int first = row[i] * width;
  for (int e = first; e < first + width; e++) {
    if (partner_pool[e] == 0) continue;
    buf[n++] = ubuf(partner_pool[e]).d;
    buf[n++] = state_pool[e];
    buf[n++] = rest_pool[e];
  }
  return n;
}

// the atom leaves this processor: a count of entries, the entries; its row is given back here
int FixCementHistory::pack_exchange(int i, double *buf)
{
  const int n = pack_entries(i, buf + 1);
  release_row(i);
  buf[0] = n / 3;
  return 1 + n;
}

int FixCementHistory::unpack_exchange(int nlocal, double *buf)
{
  row[nlocal] = -1;
  const int n = static_cast<int>(buf[0]);
  if (n == 0) return 1;
  if (n > width) resize_pool(maxrows, n);
  const int first = take_row(nlocal) * width;
  for (int c = 0; c < n; c++) {
    partner_pool[first + c] = static_cast<tagint>(ubuf(buf[1 + 3 * c]).i);
    state_pool[first + c] = static_cast<unsigned char>(buf[2 + 3 * c]);
    rest_pool[first + c] = buf[3 + 3 * c];
  }
  return 1 + 3 * n;
}

// buf[0] is the count of values, as the other fixes expect, then 3 values per entry
int FixCementHistory::pack_restart(int i, double *buf)
{
  const int n = 1 + pack_entries(i, buf + 1);
  buf[0] = n;
  return n;
}

// checked here, one atom at a time, and reported together by check_states()
void FixCementHistory::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  const double count = extra[nlocal][m++];
  row[nlocal] = -1;
  const int nvalues = static_cast<int>(count) - 1;
  const auto bad = [&](const std::string &what) {
    if (restart_problem.empty())
      restart_problem = fmt::format("Bond cement: corrupt restart file? The history of atom {} "
                                    "holds {}", atom->tag[nlocal], what);
    restart_bad++;
    release_row(nlocal);
  };
  if (count != std::floor(count) || nvalues < 0 || nvalues % 3 != 0 ||
      nvalues / 3 > atom->bond_per_atom)
    return bad(fmt::format("{} values (expected 3 per bond, at most {} bonds)", count - 1,
                           atom->bond_per_atom));
  if (nvalues / 3 > width) resize_pool(std::max(maxrows, 1), nvalues / 3);
  for (int c = 0; c < nvalues / 3; c++) {
    const tagint partner = static_cast<tagint>(ubuf(extra[nlocal][m + 3 * c]).i);
    const double state = extra[nlocal][m + 3 * c + 1], r0 = extra[nlocal][m + 3 * c + 2];
    if (partner < 1 || partner > atom->map_tag_max || !cement_state_valid(state) ||
        !std::isfinite(r0) || r0 < 0.0)
      return bad(fmt::format("partner {} state {} rest length {} (expected an atom ID, state 0 "
                             "to 4 or 11 to 14, r0 finite and >= 0)", partner, state, r0));
    int e = entry(nlocal, partner);
    if (e >= 0)
      return bad(fmt::format("two entries for partner {}", partner));
    e = new_entry(nlocal, partner);
    state_pool[e] = static_cast<unsigned char>(state);
    rest_pool[e] = r0;
  }
}

int FixCementHistory::size_restart(int i)
{
  return 1 + 3 * entries_of(i);
}

int FixCementHistory::maxsize_restart()
{
  return 1 + 3 * width;
}

/* ----------------------------------------------------------------------
   after each build of the bond list: counted, so that the bond style knows
   its per-bond arrays are stale (neighbor->ncalls is reset at each run's
   set-up, and a list of the same length may hold the bonds in another
   order: the atoms are sorted at the set-up). FixBondHistory's copy of the
   per-atom values into one per bond of the list is not made: the bond
   style reads them itself
------------------------------------------------------------------------- */

void FixCementHistory::post_neighbor()
{
  if (prepare_bondlist) prepare_bondlist(prepare_bondlist_arg);
  nwhole = neighbor->nbondlist;
  nbuilds++;
}

/* ----------------------------------------------------------------------
   the zones 1 <-> 2 of the bond style's state cache into the per-atom
   arrays of the owned copies, before atoms migrate and the bond list is
   rebuilt: every other change of state was stored when it happened. This
   history is made with update_flag 0 (the style writes the per-atom arrays
   itself), so FixBondHistory's own pre_exchange() copies nothing
------------------------------------------------------------------------- */

void FixCementHistory::pre_exchange()
{
  const CementStateCache *c = state_cache;
  if (!c || !c->state || c->built != nbuilds || c->nlocal != atom->nlocal ||
      c->nghost != atom->nghost)
    return;
  for (int n = 0; n < c->nbondlist; n++) {
    const int now = c->state[n], was = c->stored[n];
    if (!(cement_state_near_rest(now) && cement_state_near_rest(was) && was != now)) continue;
    c->stored[n] = now;
    for_each_owned_copy_if(
        atom, c->fast[n].i1, c->fast[n].i2, [&](int type) { return type > 0 && setflag[type]; },
        [&](int a, int m, int) { store_state(a, m, now, c->fast[n].r0); });
  }
}

/* ----------------------------------------------------------------------
   the zones 1 <-> 2 into the per-atom arrays while the atoms are those of
   the run (a command after it may add or delete atoms), then what a file
   written after the run needs
------------------------------------------------------------------------- */

void FixCementHistory::post_run()
{
  pre_exchange();
  update_wd_section();
  if (set_report) set_report->report("run");
  if (breaks && update->whichflag == 2) breaks->end_minimize();
}

/* ----------------------------------------------------------------------
   the layout of the per-atom arrays, FixBondHistory's stored_flag, then the
   breaks' restart values (summed and gathered over all processors:
   Modify::write_restart() calls this on every processor,
   Bond::write_restart() runs on processor 0 only). Earlier layouts kept the
   history per bond slot, in a fix property/atom: files written before the
   layout was recorded begin with the flag (0 or 1), then came -2 (states
   packed). They are refused: their values are not where this layout reads
------------------------------------------------------------------------- */

static constexpr double PARTNER_ROWS = -3.0;

void FixCementHistory::write_restart(FILE *fp)
{
  pre_exchange();    // as FixBondHistory::write_restart()
  std::vector<double> list = {PARTNER_ROWS, (double) stored_flag};
  if (breaks) {
    const std::vector<double> values = breaks->restart_values();
    list.insert(list.end(), values.begin(), values.end());
  } else {    // a user's own fix: no breaks (the counts-only format)
    list.resize(2 + CementBreaks::NCOUNTS, 0.0);
    list[1] = CementBreaks::NCOUNTS;
  }
  if (comm->me != 0) return;
  int size = static_cast<int>(list.size() * sizeof(double));
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list.data(), sizeof(double), list.size(), fp);
}

/* ---------------------------------------------------------------------- */

void FixCementHistory::restart(char *buf)
{
  auto *list = (double *) buf;
  if (list[0] == 0.0 || list[0] == 1.0 || list[0] == -2.0)
    error->all(FLERR, "Bond cement: the restart file keeps the bond history in the layout of an "
               "earlier version; read it there and write_data (doc: Restart, data file info)");
  if (list[0] != PARTNER_ROWS || (list[1] != 0.0 && list[1] != 1.0))
    error->all(FLERR, "Bond cement: corrupt restart file (history layout {}, flag {})", list[0],
               list[1]);
  stored_flag = static_cast<int>(list[1]);
  CementBreaks::unpack(list + 2, saved, error);
  restored = true;
}

/* ----------------------------------------------------------------------
   the Cement Bonds sections (see the header)
------------------------------------------------------------------------- */

std::string FixCementHistory::section_name(int m)
{
  return m == 0 ? std::string("Cement Bonds") : fmt::format("Cement Bonds {}", m + 1);
}

std::string FixCementHistory::array_name(int m)
{
  return m == 0 ? std::string("cement_bonds") : fmt::format("cement_bonds_{}", m + 1);
}

namespace {
struct ImportedBond {
  tagint id[2];    // the atom of the row, the partner
  double r0, state;
  int section;     // the section (0-based) the row came from
  int found;       // some processor holds a cement bond id[0]-id[1]
  int twice;       // ... and was given it already by another row
};
}    // namespace

/* ----------------------------------------------------------------------
   Comm::ring callback of import_data_sections(): set the owned copies of
   each bond of the rows; `given` marks the slots set by some row
------------------------------------------------------------------------- */

void FixCementHistory::import_rows(int n, char *cbuf, void *ptr)
{
  auto *fix = static_cast<FixCementHistory *>(ptr);
  Atom *atom = fix->atom;
  auto *rows = (ImportedBond *) cbuf;
  for (int e = 0; e < n; e++)
    for (int k = 0; k < 2; k++) {
      const int a = atom->map(rows[e].id[k]);
      if (a < 0 || a >= atom->nlocal) continue;
      const int m = bond_slot_if(atom, a, rows[e].id[1 - k],
                                 [&](int type) { return type > 0 && fix->setflag[type]; });
      if (m < 0) continue;
      char &given = fix->given[a][m];
      if (given) rows[e].twice = 1;
      given = 1;
      fix->store(a, m, rows[e].r0, static_cast<int>(rows[e].state));
      rows[e].found = 1;
    }
}

/* ----------------------------------------------------------------------
   A row names its bonds by the two atom IDs, not by slot: slots are not
   kept by a data file, and with newton_bond off only one copy of a bond was
   written. So every processor passes its rows around the ring (Comm::ring,
   as Special does) and each sets the copies of the bonds it owns. A bond
   named twice (two rows, or both atoms' rows) is an error. The arrays are
   then cleared, so that a later init imports nothing
------------------------------------------------------------------------- */

void FixCementHistory::import_data_sections()
{
  std::vector<ImportedBond> rows;
  std::vector<std::pair<double **, int>> arrays;
  std::string problem;

  // every section's array that was defined (a recipe that skipped one still imports the others;
  // the bonds of a missing section keep no rest length, which the log line's count shows)
  for (int m = 0; m < MAX_SECTIONS; m++) {
    int flag, cols;
    const int index = atom->find_custom(array_name(m).c_str(), flag, cols);
    if (index < 0) continue;
    if (flag != 1 || cols == 0 || cols % 3 != 0)
      error->all(FLERR, "Bond cement: the per-atom property {} (section {}) must be an array of 3 "
                 "floating-point values per bond (doc: Restart, data file info); found {}",
                 array_name(m), section_name(m),
                 cols == 0 ? std::string("a vector") : flag != 1 ? std::string("an integer array")
                                                     : fmt::format("an array of {} values", cols));
    double **data = atom->darray[index];
    arrays.emplace_back(data, cols);
    for (int i = 0; i < atom->nlocal; i++)
      for (int c = 0; c < cols; c += 3) {
        const double partner = data[i][c], r0 = data[i][c + 1], state = data[i][c + 2];
        if (partner == 0.0 && r0 == 0.0 && state == 0.0) continue;    // padding
        if (partner >= 1.0 && partner <= atom->map_tag_max && partner == std::floor(partner) &&
            std::isfinite(r0) && r0 >= 0.0 && state != 0.0 && cement_state_valid(state)) {
          rows.push_back({{atom->tag[i], static_cast<tagint>(partner)}, r0, state, m, 0, 0});
        } else if (problem.empty()) {
          problem = fmt::format("Bond cement: bad entry in section {} ({}) of atom {}: partner {} "
                                "r0 {} state {} (expected an atom ID, r0 finite and >= 0, state 1 "
                                "to 4 or 11 to 14)", section_name(m), array_name(m),
                                atom->tag[i], partner, r0, state);
        }
      }
  }
  if (arrays.empty()) return;
  RangeCheck::error_all_from_any(lmp, FLERR, problem);

  given.assign(atom->nlocal, {});
  for (int i = 0; i < atom->nlocal; i++) given[i].assign(atom->num_bond[i], 0);
  comm->ring(rows.size(), sizeof(ImportedBond), rows.data(), 0, import_rows, rows.data(),
             (void *) this);
  std::vector<std::vector<char>>().swap(given);

  // a bond that is not a cement bond here, then (seen by the processor owning it as the second
  // row went by, brought back by the ring) a bond named twice
  for (const bool twice : {false, true}) {
    for (const auto &row : rows)
      if (problem.empty() && (twice ? row.twice : !row.found))
        problem = fmt::format("Bond cement: section {} names the bond {}-{}{}",
                              section_name(row.section), row.id[0], row.id[1],
                              twice ? " twice (each bond once: one row, at one of its atoms)"
                                    : ", which is not a cement bond here (the section must come "
                                      "from the data file of the bonds)");
    RangeCheck::error_all_from_any(lmp, FLERR, problem);
  }

  bigint nmine = rows.size(), nimported;
  MPI_Allreduce(&nmine, &nimported, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (comm->me == 0 && nimported > 0)
    utils::logmesg(lmp, "Bond cement: took the rest lengths and states of {} bonds from {} "
                   "section(s) Cement Bonds\n", nimported, arrays.size());
  for (auto &a : arrays)
    for (int i = 0; i < atom->nlocal; i++)
      for (int c = 0; c < a.second; c++) a.first[i][c] = 0.0;
}

/* ---------------------------------------------------------------------- */

void FixCementHistory::check_states(int stateless)
{
  std::string problem = restart_problem;
  restart_problem.clear();
  bigint nbad = 0;
  MPI_Allreduce(&restart_bad, &nbad, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  restart_bad = 0;
  if (nbad > 0)
    RangeCheck::error_all_from_any(
        lmp, FLERR,
        problem.empty() || nbad == 1 ? problem
                                     : fmt::format("{}; and {} more atoms", problem, nbad - 1));

  // the entries of bonds gone since (delete_bonds remove, delete_atoms bond yes), then one
  // history per pair of atoms: two cement bonds between the same two atoms would share it
  tidy_all();
  for (int i = 0; i < atom->nlocal && problem.empty(); i++)
    for (int m = 0; m < atom->num_bond[i] && problem.empty(); m++) {
      const int type = std::abs(atom->bond_type[i][m]);
      if (type == 0 || !setflag[type]) continue;
      for (int k = m + 1; k < atom->num_bond[i]; k++) {
        const int other = std::abs(atom->bond_type[i][k]);
        if (other != 0 && setflag[other] && atom->bond_atom[i][k] == atom->bond_atom[i][m]) {
          problem = fmt::format("Bond cement: atoms {} and {} are joined by two cement bonds "
                                "(types {} and {}): at most one cement bond per pair of atoms",
                                atom->tag[i], atom->bond_atom[i][m], type, other);
          break;
        }
      }
    }
  RangeCheck::error_all_from_any(lmp, FLERR, problem);

  bigint nseparated = 0;
  for (int i = 0; i < atom->nlocal && problem.empty(); i++)
    for (int m = 0; m < atom->num_bond[i] && problem.empty(); m++) {
      const int type = atom->bond_type[i][m];
      if (type <= 0 || !setflag[type]) continue;
      double r0;
      int state;
      history(i, m, r0, state);
      if (!stateless && state > CEMENT_SEPARATED &&
          (force->newton_bond || atom->tag[i] < atom->bond_atom[i][m]))
        nseparated++;
      if (!std::isfinite(r0) || r0 < 0.0 || !cement_state_valid(state))
        problem = fmt::format("Bond cement: the bond {}-{} (type {}) has rest length {} and state "
                              "{} in its history (expected r0 >= 0, state 0 to 4 or 11 to 14): "
                              "corrupt restart file?", atom->tag[i], atom->bond_atom[i][m], type,
                              r0, state);
    }
  RangeCheck::error_all_from_any(lmp, FLERR, problem);

  // a separated state comes from mode stateless (a data file's Cement Bonds sections): in mode
  // irreversible such a bond breaks at its next evaluation if beyond r2, else it holds again
  bigint nall = 0;
  MPI_Allreduce(&nseparated, &nall, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (nall && comm->me == 0)
    error->warning(FLERR, "Bond cement: {} bonds hold a separated state of mode stateless, read "
                   "into mode irreversible: each breaks if beyond r2, else holds again; keep "
                   "'mode stateless' to keep them separated", nall);
}

/* ----------------------------------------------------------------------
   bond i's slot m goes to the sections: a cement bond (type > 0; broken
   bonds are not written to data files) that has been computed (state != 0),
   once per bond: at its only copy (newton_bond on) or the lower-ID atom's
------------------------------------------------------------------------- */

bool FixCementHistory::written_here(int i, int m)
{
  const int type = atom->bond_type[i][m];
  if (type <= 0 || !setflag || !setflag[type]) return false;
  if (!force->newton_bond && atom->bond_atom[i][m] < atom->tag[i]) return false;
  return state(i, m) != 0;
}

/* ----------------------------------------------------------------------
   called at every init (the bond style's) and after every run (for
   write_data noinit)
------------------------------------------------------------------------- */

void FixCementHistory::update_wd_section()
{
  int nmax = 0;
  bigint n = 0;
  if (data_relevant)
    for (int i = 0; i < atom->nlocal; i++) {
      int count = 0;
      for (int m = 0; m < atom->num_bond[i]; m++) count += written_here(i, m);
      nmax = MAX(nmax, count);
      n += count;
    }
  MPI_Allreduce(&nmax, &max_bonds, 1, MPI_INT, MPI_MAX, world);
  MPI_Allreduce(&n, &nwritten, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  wd_section = (max_bonds + BONDS_PER_SECTION - 1) / BONDS_PER_SECTION;
}

/* ----------------------------------------------------------------------
   section mth: one row per owned atom, ID then 3 values per bond (partner
   ID, rest length, state) for the atom's bonds mth*B to mth*B + B - 1
   (B = BONDS_PER_SECTION) of those written, padded with zeros (partner 0:
   none). Collective
------------------------------------------------------------------------- */

void FixCementHistory::write_data_section_size(int mth, int &nx, int &ny)
{
  if (mth == 0) pre_exchange();    // the zones 1 <-> 2 of the bond style's cache into the history
  if (mth == 0 && wd_section > MAX_SECTIONS)
    error->all(FLERR, "Bond cement: an atom has {} cement bonds with a captured state, more than "
               "the {} the Cement Bonds sections can hold: use write_restart", max_bonds,
               MAX_SECTIONS * BONDS_PER_SECTION);
  ncol = 3 * bonds_in_section(mth);
  nx = atom->nlocal;
  ny = 1 + ncol;
}

/* ---------------------------------------------------------------------- */

void FixCementHistory::write_data_section_pack(int mth, double **buf)
{
  const int first = mth * BONDS_PER_SECTION;
  const int last = first + bonds_in_section(mth);
  for (int i = 0; i < atom->nlocal; i++) {
    buf[i][0] = ubuf(atom->tag[i]).d;
    int col = 1, k = 0;
    for (int m = 0; m < atom->num_bond[i]; m++) {
      if (!written_here(i, m)) continue;
      if (k >= first && k < last) {
        double r0;
        int state;
        history(i, m, r0, state);
        buf[i][col++] = ubuf(atom->bond_atom[i][m]).d;
        buf[i][col++] = r0;
        buf[i][col++] = state;
      }
      k++;
    }
    for (; col <= ncol; col++) buf[i][col] = (col % 3 == 1) ? ubuf((tagint) 0).d : 0.0;
  }
}

/* ----------------------------------------------------------------------
   only called by proc 0; the recipe goes into the log (with the first
   section) and, as each section's comment (which read_data ignores), into
   the file itself
------------------------------------------------------------------------- */

void FixCementHistory::write_data_section_keyword(int mth, FILE *fp)
{
  utils::print(fp, "\n{} # ID then partner-ID r0 state per bond; read with fix ID all "
                   "property/atom d2_{} {} writedata no\n\n",
               section_name(mth), array_name(mth), ncol);
  if (mth != 0) return;
  std::string fixes, keywords;
  for (int m = 0; m < wd_section; m++) {
    fixes += fmt::format("  fix {} all property/atom d2_{} {} writedata no\n", array_name(m),
                         array_name(m), 3 * bonds_in_section(m));
    keywords += fmt::format(" fix {} NULL \"{}\"", array_name(m), section_name(m));
  }
  utils::logmesg(lmp, "Bond cement: wrote the rest lengths and states of {} cement bonds to {} "
                 "section(s) 'Cement Bonds'. To read them back, before read_data:\n{}  read_data "
                 "FILE{}\n", nwritten, wd_section, fixes, keywords);
}

/* ----------------------------------------------------------------------
   full precision ({} is the shortest exact form); only called by proc 0
------------------------------------------------------------------------- */

void FixCementHistory::write_data_section(int, FILE *fp, int n, double **buf, int)
{
  for (int i = 0; i < n; i++) {
    std::string line = fmt::format("{}", (tagint) ubuf(buf[i][0]).i);
    for (int col = 1; col <= ncol; col += 3)
      line += fmt::format(" {} {} {}", (tagint) ubuf(buf[i][col]).i, buf[i][col + 1],
                          static_cast<int>(buf[i][col + 2]));
    utils::print(fp, line + "\n");
  }
}

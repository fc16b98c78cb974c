/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#include "cement_data_section.h"

#include "cement_state.h"
#include "range_checks.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_bond_history.h"
#include "force.h"

#include <cmath>
#include <vector>

using namespace LAMMPS_NS;
using namespace CementKernel;

namespace {
struct ImportedBond {
  tagint id[2];    // the atom of the row, the partner
  double r0, state;
  int section;     // the section (0-based) the row came from
  int found;       // some processor holds a cement bond id[0]-id[1]
  int twice;       // ... and was given it already by another row
};

// the ring's callback needs these
struct ImportContext {
  Atom *atom;
  FixBondHistory *history;
  std::vector<std::vector<char>> *given;    // per owned atom and slot: set by some row
};

// Comm::ring callback: set the owned copies of each bond of the rows
void import_callback(int n, char *cbuf, void *ptr)
{
  auto *ctx = (ImportContext *) ptr;
  Atom *atom = ctx->atom;
  auto *rows = (ImportedBond *) cbuf;
  for (int e = 0; e < n; e++)
    for (int k = 0; k < 2; k++) {
      const int a = atom->map(rows[e].id[k]);
      if (a < 0 || a >= atom->nlocal) continue;
      for (int m = 0; m < atom->num_bond[a]; m++) {
        const int type = atom->bond_type[a][m];
        if (atom->bond_atom[a][m] != rows[e].id[1 - k] || type <= 0 || !ctx->history->setflag[type])
          continue;
        char &given = (*ctx->given)[a][m];
        if (given) rows[e].twice = 1;
        given = 1;
        ctx->history->update_atom_value(a, m, 0, rows[e].r0);
        ctx->history->update_atom_value(a, m, 1, rows[e].state);
        rows[e].found = 1;
        break;
      }
    }
}
}    // namespace

/* ---------------------------------------------------------------------- */

CementDataSection::CementDataSection(LAMMPS *_lmp, FixBondHistory *_history) :
    Pointers(_lmp), history(_history)
{
}

/* ---------------------------------------------------------------------- */

std::string CementDataSection::section_name(int m)
{
  return m == 0 ? std::string("Cement Bonds") : fmt::format("Cement Bonds {}", m + 1);
}

std::string CementDataSection::array_name(int m)
{
  return m == 0 ? std::string("cement_bonds") : fmt::format("cement_bonds_{}", m + 1);
}

/* ----------------------------------------------------------------------
   A row names its bonds by the two atom IDs, not by slot: slots are not
   kept by a data file, and with newton_bond off only one copy of a bond was
   written. So every processor passes its rows around the ring (Comm::ring,
   as Special does) and each sets the copies of the bonds it owns. A bond
   named twice (two rows, or both atoms' rows) is an error. The arrays are
   then cleared, so that a later init imports nothing
------------------------------------------------------------------------- */

void CementDataSection::import()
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

  std::vector<std::vector<char>> given(atom->nlocal);
  for (int i = 0; i < atom->nlocal; i++) given[i].assign(atom->num_bond[i], 0);
  ImportContext ctx{atom, history, &given};
  comm->ring(rows.size(), sizeof(ImportedBond), rows.data(), 0, import_callback, rows.data(),
             (void *) &ctx);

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

void CementDataSection::check_history(int stateless)
{
  std::string problem;
  bigint nseparated = 0;
  for (int i = 0; i < atom->nlocal && problem.empty(); i++)
    for (int m = 0; m < atom->num_bond[i] && problem.empty(); m++) {
      const int type = atom->bond_type[i][m];
      if (type <= 0 || !history->setflag[type]) continue;
      const double r0 = history->get_atom_value(i, m, 0);
      const double state = history->get_atom_value(i, m, 1);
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

bool CementDataSection::written_here(int i, int m)
{
  const int type = atom->bond_type[i][m];
  if (type <= 0 || !history->setflag || !history->setflag[type]) return false;
  if (!force->newton_bond && atom->bond_atom[i][m] < atom->tag[i]) return false;
  return history->get_atom_value(i, m, 1) != 0.0;
}

/* ----------------------------------------------------------------------
   called at every init (the bond style's) and after every run (for
   write_data noinit)
------------------------------------------------------------------------- */

int CementDataSection::count_sections(bool relevant)
{
  int nmax = 0;
  bigint n = 0;
  if (relevant)
    for (int i = 0; i < atom->nlocal; i++) {
      int count = 0;
      for (int m = 0; m < atom->num_bond[i]; m++) count += written_here(i, m);
      nmax = MAX(nmax, count);
      n += count;
    }
  MPI_Allreduce(&nmax, &max_bonds, 1, MPI_INT, MPI_MAX, world);
  MPI_Allreduce(&n, &nwritten, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  nsections = (max_bonds + BONDS_PER_SECTION - 1) / BONDS_PER_SECTION;
  return nsections;
}

/* ---------------------------------------------------------------------- */

int CementDataSection::bonds_in_section(int mth) const
{
  // property/atom needs a column at least
  return MAX(1, MIN(BONDS_PER_SECTION, max_bonds - mth * BONDS_PER_SECTION));
}

/* ----------------------------------------------------------------------
   section mth: one row per owned atom, ID then 3 values per bond (partner
   ID, rest length, state) for the atom's bonds mth*B to mth*B + B - 1
   (B = BONDS_PER_SECTION) of those written, padded with zeros (partner 0:
   none). Collective
------------------------------------------------------------------------- */

void CementDataSection::size(int mth, int &nx, int &ny)
{
  if (mth == 0 && nsections > MAX_SECTIONS)
    error->all(FLERR, "Bond cement: an atom has {} cement bonds with a captured state, more than "
               "the {} the Cement Bonds sections can hold: use write_restart", max_bonds,
               MAX_SECTIONS * BONDS_PER_SECTION);
  ncol = 3 * bonds_in_section(mth);
  nx = atom->nlocal;
  ny = 1 + ncol;
}

/* ---------------------------------------------------------------------- */

void CementDataSection::pack(int mth, double **buf)
{
  const int first = mth * BONDS_PER_SECTION;
  const int last = first + bonds_in_section(mth);
  for (int i = 0; i < atom->nlocal; i++) {
    buf[i][0] = ubuf(atom->tag[i]).d;
    int col = 1, k = 0;
    for (int m = 0; m < atom->num_bond[i]; m++) {
      if (!written_here(i, m)) continue;
      if (k >= first && k < last) {
        buf[i][col++] = ubuf(atom->bond_atom[i][m]).d;
        buf[i][col++] = history->get_atom_value(i, m, 0);
        buf[i][col++] = history->get_atom_value(i, m, 1);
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

void CementDataSection::keyword(int mth, FILE *fp)
{
  utils::print(fp, "\n{} # ID then partner-ID r0 state per bond; read with fix ID all "
                   "property/atom d2_{} {} writedata no\n\n",
               section_name(mth), array_name(mth), ncol);
  if (mth != 0) return;
  std::string fixes, keywords;
  for (int m = 0; m < nsections; m++) {
    fixes += fmt::format("  fix {} all property/atom d2_{} {} writedata no\n", array_name(m),
                         array_name(m), 3 * bonds_in_section(m));
    keywords += fmt::format(" fix {} NULL \"{}\"", array_name(m), section_name(m));
  }
  utils::logmesg(lmp, "Bond cement: wrote the rest lengths and states of {} cement bonds to {} "
                 "section(s) 'Cement Bonds'. To read them back, before read_data:\n{}  read_data "
                 "FILE{}\n", nwritten, nsections, fixes, keywords);
}

/* ----------------------------------------------------------------------
   full precision ({} is the shortest exact form); only called by proc 0
------------------------------------------------------------------------- */

void CementDataSection::write(FILE *fp, int n, double **buf)
{
  for (int i = 0; i < n; i++) {
    std::string line = fmt::format("{}", (tagint) ubuf(buf[i][0]).i);
    for (int col = 1; col <= ncol; col += 3)
      line += fmt::format(" {} {} {}", (tagint) ubuf(buf[i][col]).i, buf[i][col + 1],
                          static_cast<int>(buf[i][col + 2]));
    utils::print(fp, line + "\n");
  }
}

/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   The "Cement Bonds" data-file sections read back into the bond history of
   bond_style cement. See cement_data_section.h and doc/bond_cement.rst.
------------------------------------------------------------------------- */

#include "cement_data_section.h"

#include "cement_state.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_bond_history.h"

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
  LAMMPS *lmp;
  FixBondHistory *history;
  const int *setflag;
  std::vector<std::vector<char>> *given;    // per owned atom and slot: set by some row
};

// a collective error with the message of the lowest processor that has one
void error_all_from_any(LAMMPS *lmp, const std::string &mine)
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

// Comm::ring callback: set the owned copies of each bond of the rows
void import_callback(int n, char *cbuf, void *ptr)
{
  auto *ctx = (ImportContext *) ptr;
  Atom *atom = ctx->lmp->atom;
  auto *rows = (ImportedBond *) cbuf;
  for (int e = 0; e < n; e++)
    for (int k = 0; k < 2; k++) {
      const int a = atom->map(rows[e].id[k]);
      if (a < 0 || a >= atom->nlocal) continue;
      for (int m = 0; m < atom->num_bond[a]; m++) {
        const int type = atom->bond_type[a][m];
        if (atom->bond_atom[a][m] != rows[e].id[1 - k] || type <= 0 || !ctx->setflag[type])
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

void CementDataSection::import(LAMMPS *lmp, FixBondHistory *history, const int *setflag)
{
  Atom *atom = lmp->atom;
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
      lmp->error->all(
          FLERR,
          "Bond style cement: the per-atom property {} (section {}) must be an array of 3 "
          "floating-point values per bond (partner-ID r0 state), defined before read_data by "
          "'fix ID all property/atom d2_{} N writedata no' with N as written by write_data; "
          "found {}",
          array_name(m), section_name(m), array_name(m),
          cols == 0   ? std::string("a vector")
              : flag != 1 ? std::string("an integer array")
                          : fmt::format("an array of {} values", cols));
    double **data = atom->darray[index];
    arrays.emplace_back(data, cols);
    for (int i = 0; i < atom->nlocal; i++)
      for (int c = 0; c < cols; c += 3) {
        const double partner = data[i][c], r0 = data[i][c + 1], state = data[i][c + 2];
        if (partner == 0.0 && r0 == 0.0 && state == 0.0) continue;    // padding
        if (partner < 1.0 || partner > atom->map_tag_max || partner != std::floor(partner) ||
            !std::isfinite(r0) || r0 < 0.0 || state == 0.0 || !cement_state_valid(state)) {
          if (problem.empty())
            problem = fmt::format(
                "Bond style cement: bad entry in section {} ({}) of atom {}: partner {} r0 {} "
                "state {} (expected an atom ID, r0 finite and >= 0, state 1 to 4 or 11 to 14); "
                "was the section written by write_data with bond_style cement?",
                section_name(m), array_name(m), atom->tag[i], partner, r0, state);
          continue;
        }
        rows.push_back({{atom->tag[i], static_cast<tagint>(partner)}, r0, state, m, 0, 0});
      }
  }
  if (arrays.empty()) return;
  error_all_from_any(lmp, problem);

  std::vector<std::vector<char>> given(atom->nlocal);
  for (int i = 0; i < atom->nlocal; i++) given[i].assign(atom->num_bond[i], 0);
  ImportContext ctx{lmp, history, setflag, &given};
  lmp->comm->ring(rows.size(), sizeof(ImportedBond), rows.data(), 0, import_callback, rows.data(),
                  (void *) &ctx);

  for (const auto &row : rows) {
    if (!problem.empty()) break;
    if (!row.found)
      problem = fmt::format("Bond style cement: section {} names the bond {}-{}, which is not a "
                            "cement bond here: the section must come from the same data file as "
                            "the bonds",
                            section_name(row.section), row.id[0], row.id[1]);
  }
  error_all_from_any(lmp, problem);
  // a bond named twice is seen by the processor owning it as the second row goes by; the ring
  // brings the flag back to the row's processor
  int twice = 0, any_twice;
  tagint pair[2] = {0, 0};
  int twice_section = 0;
  for (const auto &row : rows)
    if (row.twice && !twice) {
      twice = 1;
      pair[0] = row.id[0];
      pair[1] = row.id[1];
      twice_section = row.section;
    }
  MPI_Allreduce(&twice, &any_twice, 1, MPI_INT, MPI_MAX, lmp->world);
  if (any_twice)
    error_all_from_any(
        lmp, twice ? fmt::format("Bond style cement: section {} names the bond {}-{} twice (each "
                                 "bond once: one row, at one of its atoms)",
                                 section_name(twice_section), pair[0], pair[1])
                   : std::string());

  bigint nmine = rows.size(), nimported;
  MPI_Allreduce(&nmine, &nimported, 1, MPI_LMP_BIGINT, MPI_SUM, lmp->world);
  if (lmp->comm->me == 0 && nimported > 0)
    utils::logmesg(lmp,
                   "Bond style cement: took the rest lengths and states of {} bonds from {} "
                   "section(s) Cement Bonds\n",
                   nimported, arrays.size());

  for (auto &a : arrays)
    for (int i = 0; i < atom->nlocal; i++)
      for (int c = 0; c < a.second; c++) a.first[i][c] = 0.0;
}

/* ---------------------------------------------------------------------- */

void CementDataSection::check_history(LAMMPS *lmp, FixBondHistory *history, const int *setflag)
{
  Atom *atom = lmp->atom;
  std::string problem;
  for (int i = 0; i < atom->nlocal && problem.empty(); i++)
    for (int m = 0; m < atom->num_bond[i]; m++) {
      const int type = atom->bond_type[i][m];
      if (type <= 0 || !setflag[type]) continue;
      const double r0 = history->get_atom_value(i, m, 0);
      const double state = history->get_atom_value(i, m, 1);
      if (std::isfinite(r0) && r0 >= 0.0 && cement_state_valid(state)) continue;
      problem = fmt::format("Bond style cement: the bond {}-{} (type {}) has rest length {} and "
                            "state {} in its history (expected r0 finite and >= 0, state 0 to 4 "
                            "or 11 to 14): corrupt restart file?",
                            atom->tag[i], atom->bond_atom[i][m], type, r0, state);
      break;
    }
  error_all_from_any(lmp, problem);
}

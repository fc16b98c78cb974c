/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#include "cement_set_report.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "neighbor.h"
#include "pair.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace CementKernel;

namespace {
// LAMMPS's own pair exclusions (neigh_modify exclude type/group/molecule), as NPair::exclusion()
bool excluded(const Neighbor *neighbor, const Atom *atom, int i, int j)
{
  if (!neighbor->exclude) return false;
  const int itype = atom->type[i], jtype = atom->type[j];
  const int *mask = atom->mask;
  if (neighbor->nex_type && neighbor->ex_type[itype][jtype]) return true;
  for (int m = 0; m < neighbor->nex_group; m++) {
    if ((mask[i] & neighbor->ex1_bit[m]) && (mask[j] & neighbor->ex2_bit[m])) return true;
    if ((mask[i] & neighbor->ex2_bit[m]) && (mask[j] & neighbor->ex1_bit[m])) return true;
  }
  const tagint *molecule = atom->molecule;
  for (int m = 0; m < neighbor->nex_mol && molecule; m++) {
    if (!(mask[i] & neighbor->ex_mol_bit[m]) || !(mask[j] & neighbor->ex_mol_bit[m])) continue;
    if (neighbor->ex_mol_intra[m] ? molecule[i] == molecule[j] : molecule[i] != molecule[j])
      return true;
  }
  return false;
}
}    // namespace

/* ----------------------------------------------------------------------
   the pair style's force across i1-i2 at distance r (positive = repulsive)
   as the pair sees a bonded 1-2 pair (special_bonds lj weight), 0 if the
   pair style has no single() or excludes the pair; threshold: the pair's
   reach for these types (pair_style bumper's L, else its cutoff)
------------------------------------------------------------------------- */

double CementSetReport::pair_force(int i1, int i2, double r, double &threshold) const
{
  threshold = 0.0;
  Pair *pair = force->pair;
  if (!pair || !pair->single_enable || !pair->cutsq) return 0.0;
  const int itype = atom->type[i1], jtype = atom->type[i2];
  const double rsq = r * r;
  if (rsq >= pair->cutsq[itype][jtype]) return 0.0;
  const double factor_lj = force->special_lj[1];
  if (factor_lj == 0.0 || excluded(neighbor, atom, i1, i2)) return 0.0;
  int dim = -1;
  auto **threshold_of = static_cast<double **>(pair->extract("L", dim));
  threshold = (threshold_of && dim == 2) ? threshold_of[itype][jtype]
                                         : std::sqrt(pair->cutsq[itype][jtype]);
  double fforce = 0.0;
  pair->single(i1, i2, itype, jtype, rsq, force->special_coul[1], factor_lj, fforce);
  return fforce * r;
}

/* ----------------------------------------------------------------------
   the pair's force across i1-i2 if they were at distance r: pair_style
   bumper's elastic law k (L - r) (its extract("k"), extract("L")); for
   another pair style, its force now (single() takes the distance from the
   positions), `fnow`
------------------------------------------------------------------------- */

double CementSetReport::pair_force_at(int i1, int i2, double r, double fnow) const
{
  Pair *pair = force->pair;
  int dimk = -1, diml = -1;
  auto **k = static_cast<double **>(pair->extract("k", dimk));
  auto **L = static_cast<double **>(pair->extract("L", diml));
  if (!k || !L || dimk != 2 || diml != 2) return fnow;
  const int itype = atom->type[i1], jtype = atom->type[i2];
  return force->special_lj[1] * k[itype][jtype] * std::max(0.0, L[itype][jtype] - r);
}

/* ---------------------------------------------------------------------- */

void CementSetReport::first_evaluation(int i1, int i2, int type, const CementLaw &law,
                                       double r0, double r)
{
  // with newton_bond off a bond between two processors is on both lists: counted where the atom
  // of the lower ID is owned (as the break records)
  const tagint *tag = atom->tag;
  const int lo = (tag[i1] < tag[i2]) ? i1 : i2;
  const bool counted = force->newton_bond || lo < atom->nlocal;
  double energy;
  int zone;
  const double fcement = cement_law_force(law, r0, r, energy, zone);
  if (counted) nset += 1.0;
  fcement_max = std::max(fcement_max, std::fabs(fcement));

  double threshold;
  const double fpair = pair_force(i1, i2, r, threshold);
  if (fpair == 0.0) return;
  if (counted) npushed += 1.0;

  // will the set hold? The pair, released at rest at the set, carries the two masses beyond the
  // cement's reach (the end of its cohesion zone, where the cement stops pulling) if the work of
  // the pair's push minus the cement's pull stays positive all the way from r0 to the reach
  // (other forces and the masses' inertia aside): it will not hold. In an object the waves of
  // the set gather the energy of several pairs: a pair whose push does more than half that work
  // is at risk (doc/bond_cement.rst, The set check). Sampled on 64 intervals: exact for the
  // bumper's and the 4-zone law's straight pieces up to the sampling of their kinks.
  double reach, strength;
  cement_law_reach(law, r0, reach, strength);
  const double fmid = pair_force_at(i1, i2, 0.5 * (r0 + reach), fpair);
  int status = HOLDS;
  if (fpair > 0.0 && reach > r0) {
    constexpr int NSAMPLE = 64;
    const double dr = (reach - r0) / NSAMPLE;
    double push = 0.0, pull = 0.0, push_prev = fpair, pull_prev = 0.0;
    bool always_ahead = true;    // the push's work ahead of the pull's all the way
    for (int k = 1; k <= NSAMPLE; k++) {
      const double rk = r0 + dr * k;
      const double pk = pair_force_at(i1, i2, rk, fpair);
      const double ck = -cement_law_force(law, r0, rk, energy, zone);
      push += 0.5 * (push_prev + pk) * dr;
      pull += 0.5 * (pull_prev + ck) * dr;
      push_prev = pk;
      pull_prev = ck;
      if (push <= pull) always_ahead = false;
    }
    if (always_ahead) status = FAILS_TWO_BODY;
    else if (push > 0.5 * pull) status = AT_RISK;
  }
  if (status == FAILS_TWO_BODY && counted) nfailing += 1.0;
  if (status == AT_RISK && counted) natrisk += 1.0;
  // the pair named in the warning: the hardest pushed of the worst status
  const bool worse = status > worst[FAILS] ||
      (status == worst[FAILS] && std::fabs(fpair) > std::fabs(worst[FPAIR]));
  if (!worse) return;
  const double named[NWORST] = {fpair, static_cast<double>(std::min(tag[i1], tag[i2])),
                                static_cast<double>(std::max(tag[i1], tag[i2])),
                                static_cast<double>(type), r, r0, reach, strength, threshold,
                                fmid, static_cast<double>(status)};
  std::copy(named, named + NWORST, worst);
}

/* ---------------------------------------------------------------------- */

void CementSetReport::report(const char *when)
{
  double mine[4] = {nset, npushed, nfailing, natrisk}, all[4];
  MPI_Allreduce(mine, all, 4, MPI_DOUBLE, MPI_SUM, world);
  double fmax = 0.0;
  MPI_Allreduce(&fcement_max, &fmax, 1, MPI_DOUBLE, MPI_MAX, world);
  // the pair to name: the worst failing one over all processors, else the hardest pushed
  struct {
    double key;
    int rank;
  } in{2.0 * worst[FAILS] + std::fabs(worst[FPAIR]) / (1.0 + std::fabs(worst[FPAIR])), comm->me},
      out{0.0, 0};    // (by status, then by the force, in [0, 1))
  MPI_Allreduce(&in, &out, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  double w[NWORST];
  std::copy(worst, worst + NWORST, w);
  MPI_Bcast(w, NWORST, MPI_DOUBLE, out.rank, world);

  nset = npushed = nfailing = natrisk = fcement_max = 0.0;
  std::fill(worst, worst + NWORST, 0.0);
  if (all[0] == 0.0) return;    // nothing set since the last report: keep the last figures
  const double figures[6] = {all[0], fmax, all[1], w[FPAIR], all[2], all[3]};
  std::copy(figures, figures + 6, last);

  if (comm->me != 0) return;
  utils::logmesg(lmp, "Bond cement: set {:.0f} bonds at the {}; largest cement force at the set "
                 "{:.6g} (force units); {:.0f} cement pairs inside the pair style's reach (largest "
                 "pair force {:.6g}), {:.0f} of them will not hold, {:.0f} more at risk\n",
                 all[0], when, fmax, all[1], w[FPAIR], all[2], all[3]);
  // at risk only: no warning (a settled pair carrying the weight above it is pushed as hard,
  // and the set adds nothing to that)
  if (all[2] == 0.0) return;
  error->warning(FLERR, "Bond cement: {:.0f} cement pairs set inside the pair style's reach will "
                 "not hold: from rest, the pair pushes them beyond the cement's cohesion zone. "
                 "E.g. bond {:.0f}-{:.0f} (type {:.0f}) set at r = {:.6g}: pair force {:.6g} there "
                 "and {:.6g} in the middle of the cohesion zone, pair threshold {:.6g}, against "
                 "the cement's strength {:.6g} and reach r1 = {:.6g} (doc: The set check)",
                 all[2], w[TAG1], w[TAG2], w[TYPE], w[R], w[FPAIR], w[FMID], w[THRESHOLD],
                 w[STRENGTH], w[REACH]);
}

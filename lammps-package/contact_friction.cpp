/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   The friction keywords of pair_coeff bumper and fix ground: see
   contact_friction.h.
------------------------------------------------------------------------- */

#include "contact_friction.h"

#include "range_checks.h"
#include "error.h"
#include "lammps.h"
#include "utils.h"

#include <cstring>

using namespace LAMMPS_NS;

static const char *const KEYWORDS[CementContact::NFRICTION] = {"kt", "gamma_t", "mu_s", "mu_d"};

int CementContact::friction_keyword(const char *word)
{
  for (int m = 0; m < NFRICTION; m++)
    if (strcmp(word, KEYWORDS[m]) == 0) return m;
  return -1;
}

int CementContact::read_friction_keyword(LAMMPS *lmp, const std::string &who, int narg,
                                         char **arg, int iarg, FrictionArgs &args)
{
  const int m = friction_keyword(arg[iarg]);
  if (iarg + 1 >= narg)
    lmp->error->all(FLERR, "{}: keyword '{}' needs a value", who, arg[iarg]);
  args.value[m] = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
  args.text[m] = arg[iarg + 1];
  args.given[m] = true;
  return iarg + 2;
}

void CementContact::finish_friction(Error *error, const std::string &who, FrictionArgs &args)
{
  if (!args.given[MU_D]) {
    args.value[MU_D] = args.value[MU_S];
    args.text[MU_D] = args.text[MU_S];
  }
  check_friction(error, who, args.value[KT], args.value[GAMMA_T], args.value[MU_S],
                 args.value[MU_D], args.text);
}

void CementContact::check_friction(Error *error, const std::string &who, double kt,
                                   double gamma_t, double mu_s, double mu_d,
                                   const std::string *text)
{
  const double value[NFRICTION] = {kt, gamma_t, mu_s, mu_d};
  auto shown = [&](int m) { return text ? text[m] : fmt::format("{}", value[m]); };
  for (int m = 0; m < NFRICTION; m++)
    RangeCheck::finite_nonnegative(error, FLERR, who, KEYWORDS[m], value[m], shown(m));
  if (mu_d > mu_s)
    error->all(FLERR, "{}: mu_d = {} exceeds mu_s = {}: dynamic friction must not exceed static",
               who, shown(MU_D), shown(MU_S));
  if (mu_s > 0.0 && !(kt > 0.0))
    error->all(FLERR, "{}: mu_s = {} > 0 needs kt > 0 (the sticking spring; kt = {})", who,
               shown(MU_S), shown(KT));
}

/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   The dry friction of the ground's contact law (kernels/ground_contact.h) as
   pair_coeff bumper and fix ground give it: the keywords kt, gamma_t, mu_s,
   mu_d, read and checked in one place for both, with one set of messages.
   Not a style.
------------------------------------------------------------------------- */

#ifndef LMP_CONTACT_FRICTION_H
#define LMP_CONTACT_FRICTION_H

#include <string>

namespace LAMMPS_NS {
class Error;
class LAMMPS;

namespace CementContact {

  // the friction keywords, in this order
  enum { KT, GAMMA_T, MU_S, MU_D, NFRICTION };

  // the friction of one contact law as read: the values and, for the messages, the arguments as
  // typed; none given: no friction
  struct FrictionArgs {
    double value[NFRICTION] = {0.0, 0.0, 0.0, 0.0};
    std::string text[NFRICTION] = {"0", "0", "0", "0"};
    bool given[NFRICTION] = {false, false, false, false};
  };

  // the index of the friction keyword `word`, or -1
  int friction_keyword(const char *word);

  // arg[iarg] is a friction keyword: its value, arg[iarg + 1], read into args; returns the index
  // of the argument after it. `who` starts the error of a missing value.
  int read_friction_keyword(LAMMPS *lmp, const std::string &who, int narg, char **arg, int iarg,
                            FrictionArgs &args);

  // after the keywords: mu_d defaults to mu_s, then the law is checked (check_friction())
  void finish_friction(Error *error, const std::string &who, FrictionArgs &args);

  // The one check of a friction law wherever it comes from (a command, a restart file, fix
  // adapt, mixing): kt, gamma_t, mu_s, mu_d finite and >= 0, mu_d <= mu_s, kt > 0 when
  // mu_s > 0. text: the values as typed, in keyword order, or nullptr to print the values.
  void check_friction(Error *error, const std::string &who, double kt, double gamma_t,
                      double mu_s, double mu_d, const std::string *text = nullptr);

}    // namespace CementContact
}    // namespace LAMMPS_NS

#endif

/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(ground,FixGround);
// clang-format on
#else

#ifndef LMP_FIX_GROUND_H
#define LMP_FIX_GROUND_H

#include "fix.h"

#include <cstdint>
#include <cstring>
#include <vector>

#include "cement_law.h"
#include "ground_contact.h"
#include "ground_step.h"

namespace LAMMPS_NS {

// The ground of the paper (SPEC 1.4): visco-elastic contact with stick/slip dry friction on a
// plane or the hollow sphere, breakable foundations. The laws are in kernels/ground_contact.h
// and kernels/cement_law.h; see doc/fix_ground.rst.
class FixGround : public Fix {
 public:
  FixGround(class LAMMPS *, int, char **);
  ~FixGround() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void min_setup(int) override;
  void post_force(int) override;
  void post_force_respa(int, int, int) override;
  void min_post_force(int) override;
  double compute_scalar() override;
  double compute_vector(int) override;

  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;
  void *extract(const char *, int &) override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

 protected:
  enum { PLANE, SPHERE };
  // per-atom history columns (restart files written before FT0-FT2 existed hold the first
  // NHIST_V1)
  enum { XI0, XI1, XI2, STATE, FC0, FC1, FC2, EPREV, AN0, AN1, AN2, FOUND, FT0, FT1, FT2, NHIST };
  static_assert((int) XI0 == CementKernel::GH_XI0 && (int) STATE == CementKernel::GH_STATE &&
                    (int) FC0 == CementKernel::GH_FC0 && (int) EPREV == CementKernel::GH_EPREV &&
                    (int) AN0 == CementKernel::GH_AN0 && (int) FOUND == CementKernel::GH_FOUND &&
                    (int) FT0 == CementKernel::GH_FT0 && (int) NHIST == CementKernel::GH_NHIST,
                "the columns of kernels/ground_step.h (ground_mass_step())");
  static constexpr int NHIST_V1 = 12;
  static_assert(FC0 == STATE + 1 && FC1 == STATE + 2 && FC2 == STATE + 3 && EPREV == STATE + 4,
                "zero_bits() reads STATE..EPREV as one run of columns");
  // the n columns from h all +0.0 (zero bit patterns): by default the five STATE, FC0, FC1,
  // FC2, EPREV
  static bool zero_bits(const double *h, int n = 5)
  {
    uint64_t acc = 0;
    for (int k = 0; k < n; ++k) {
      uint64_t b;
      std::memcpy(&b, &h[k], sizeof(b));
      acc |= b;
    }
    return acc == 0;
  }
  enum {
    FOUND_NONE = CementKernel::GROUND_FOUND_NONE,
    FOUND_HOLD = CementKernel::GROUND_FOUND_HOLD,
    FOUND_BROKEN = CementKernel::GROUND_FOUND_BROKEN
  };

  int geometry;
  int dim, side_lo;
  double coord, center[3], radius;
  CementKernel::GroundContact law;
  int foundation_flag, foundation_groupbit, foundation_igroup;
  CementKernel::CementZones cement;
  int foundation_check_pending;    // the anchors are checked against the ground at the next init
  int anchor_after_restart;        // the restart file had no foundations: anchor them as read
  int restart_nhist;               // history columns per atom in the restart file being read
  double restart_bad_local;        // atoms whose history in the restart file is corrupt
  tagint restart_bad_tag;          // the first of them
  double restart_lost_local;       // holding foundations in the file that this fix does not have

  // The per-atom history, NHIST values a mass, kept for the masses that touch the ground, or
  // did at the last step, or hold a foundation: row[i] (-1: none, a history of +0.0 bits) into
  // the rows of pool. assign_rows() gives a row to each mass that touches the ground before
  // each force pass, and takes it back from a mass that does not touch it and whose history is
  // all +0.0 again (the pass would skip it): the passes only read and write rows, so that the
  // OPENMP and KOKKOS forms share the pass out. Most masses of a wall never touch the ground.
  int *row;
  double **pool;
  int maxrows, nmax_row;
  std::vector<int> free_rows;
  static const double empty_history[NHIST];
  const double *history(int i) const { return row[i] >= 0 ? pool[row[i]] : empty_history; }
  double *take_row(int i);    // a row of zeros for atom i (which has none)
  void release_row(int i);
  void store_history(int i, const double *h);    // h into atom i's history (a row if not zero)
  bool touches(int i) const;                      // the penetration > 0, as the pass finds it
  void assign_rows();
  void collect_rows();    // rows no local atom holds (deleted atoms) back to the free list
  virtual void grow_pool(int n);
  int started;      // 1 once a first set-up has been done (saved in restarts)

  // ledgers: local parts since the fix was defined (summed over ranks on output)
  double dissip_fric_local, dissip_damp_local;
  double nbroken_local;
  // this step's local sums: contact, stick, sum Fn, sum |Ft|, energy, foundations holding
  double step_local[6];
  double step_all[6], dissip_all[2], nbroken_all;
  int reduced;
  int ilevel_respa;
  double dt_ground;    // timestep of the level the ground acts on

  // what a pass over some of the fix's atoms adds up: this step's sums (as step_local), what
  // the contacts dissipated (friction, dashpots) and the foundations that broke
  typedef CementKernel::GroundStepSums RangeSums;
  // the contact, friction and foundation forces of a step (or a set-up), over all local atoms
  virtual void ground_forces(bool setup);
  // the forces on local atoms ifrom..ito-1 (each written by this pass alone: shared out among
  // threads by the OPENMP form), their histories, their sums
  void ground_range(bool setup, int ifrom, int ito, RangeSums &sums);
  // this step's sums into the fix's
  void book(const RangeSums &sums);
  void reduce_output();
  void warn_inside();
  void check_foundations();
  // the one range check of a number, for the command's arguments (text = as typed) and the
  // values read back from a restart file (text = nullptr: the value is printed)
  void check_range(const char *name, double value, const char *text, bool strict,
                   const char *where = nullptr);
  void check_foundation_law();
  void describe_geometry(std::string &) const;
};

}    // namespace LAMMPS_NS

#endif
#endif

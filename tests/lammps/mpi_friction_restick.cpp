/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

// Stick-slip with re-sticking on 1 and 2 MPI ranks: six masses dragged through soft springs at
// different speeds on fix ground, and six on plate masses through pair_style bumper friction,
// slip and stick again at different steps while they cross the processors' border (the box is
// cut at x = 0). Run as `mpirun -np 2`: rank 0 alone first, then both ranks.
#include "cement_test.h"

#include <cmath>
#include <string>

using namespace CementTest;

namespace {

std::string draggers(bool bumper)
{
  const double k = 1e6, gamma = 2000.0, L = 1000.0, delta = 9.81 / k;
  std::string s = "units si\natom_style atomic\natom_modify map array\nboundary f f f\n"
                  "processors * 1 1\ncomm_modify vel yes\n"
                  "region box block -1500 1500 -1500 1500 -1500 1500\ncreate_box 2 box\n"
                  "mass * 1.0\n";
  for (int i = 0; i < 6; ++i) {
    const std::string x = num(-0.2 + 0.07 * i);
    if (bumper) s += "create_atoms 1 single " + x + " 0 0 units box\n";
    s += "create_atoms 2 single " + x + " 0 " + num(bumper ? L - delta : -delta) + " units box\n";
  }
  const std::string law = "kt 1e6 gamma_t 2000 mu_s 0.6 mu_d 0.4";
  s += "group mover type 2\n";
  s += bumper ? "pair_style bumper " + num(L + 0.5) + "\npair_coeff * * " + num(k) + " " + num(L) +
                    " " + num(gamma) + " " + law + "\nneigh_modify exclude type 1 1\n"
                    "neigh_modify exclude type 2 2\ncompute d all cement/dissipated\n"
                    "variable fric equal c_d[5]\n"
              : "fix floor all ground plane z 0 kn 1e6 gamma_n 2000 " + law +
                    "\nvariable fric equal f_floor[5]\n";
  // each mass on its own spring (100 N/m), its end moving at 5 to 7.5 cm/s
  return s + "fix g mover gravity 9.81 vector 0 0 -1\nfix 1 mover nve\ntimestep 1e-4\nthermo 0\n"
             "run 2000 post no\ncompute dsp mover displace/atom\n"
             "variable t0 equal $(time:%.17g)\n"
             "variable fx atom 100*((0.05+0.005*(id%7))*(time-v_t0)-c_dsp[1])\n"
             "fix pull mover addforce v_fx 0 0\nrun 25000 post no\n";
}

}    // namespace

TEST(FrictionRestickMPI, SameStickSlipOnOneAndTwoRanks)
{
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  for (const bool bumper : {false, true}) {
    SceneResult serial, parallel;
    run_serial_then_parallel(draggers(bumper), {"v_fric"}, serial, parallel);
    if (me != 0) continue;
    EXPECT_EQ(parallel.nprocs, 2);
    ASSERT_EQ(serial.x.size(), parallel.x.size());
    EXPECT_LT(max_abs_diff(serial.x, parallel.x), 1e-9) << (bumper ? "bumper" : "ground");
    EXPECT_NEAR(parallel.values[0], serial.values[0], 1e-9 * serial.values[0]);
    // every mass slipped and stuck again twice or more: 6 x 2 x mu_d N x 5.8 cm at least
    EXPECT_GT(serial.values[0], 6 * 2 * 0.4 * 9.81 * 0.05) << (bumper ? "bumper" : "ground");
    // and some crossed the border at x = 0 (they start from -0.2 to 0.15 and move 13 to 19 cm)
    int crossed = 0;
    for (int i = 0; i < 6; ++i) {
      const double x0 = -0.2 + 0.07 * i, x1 = serial.x[3 * (bumper ? 2 * i + 1 : i)];
      if (x0 < 0.0 && x1 > 0.0) ++crossed;
    }
    EXPECT_GT(crossed, 0);
  }
}

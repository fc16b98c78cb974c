/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(cement/selfweight,ComputeCementSelfweight);
// clang-format on
#else

#ifndef LMP_COMPUTE_CEMENT_SELFWEIGHT_H
#define LMP_COMPUTE_CEMENT_SELFWEIGHT_H

#include "compute.h"

#include <vector>

namespace LAMMPS_NS {

// Whether a cemented structure can carry the loads acting on it now (its own weight, after the
// set): the linear static response of the bond network on the ground to the forces on the
// atoms, solved by preconditioned conjugate gradients, and each cement bond's load there
// against its cohesive strength. scalar = bonds that will not hold the static load; vector:
// see doc/compute_cement_selfweight.rst.
class ComputeCementSelfweight : public Compute {
 public:
  ComputeCementSelfweight(class LAMMPS *, int, char **);
  ~ComputeCementSelfweight() override;
  void init() override;
  double compute_scalar() override;
  void compute_vector() override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

 private:
  // one bond of the neighbour list's bond list, linearised about the positions now
  struct Link {
    int i1, i2;
    double e[3];            // unit vector from i2 to i1
    double r;               // length now
    double force;           // force along the bond now (positive = repulsive)
    double k_stretch;       // -dF/dr for an extension (one-sided difference)
    double k_squeeze;       // -dF/dr for a shortening
    double strength;        // cement: cohesive strength (largest pull); -1: not cement
    int stretched;          // which slope the solve uses: 1 k_stretch, 0 k_squeeze, -1 their mean
  };

  char *ground_id;
  class FixGround *ground;
  double support;           // masses within this distance of the plane rest on it
  double tol;               // relative residual of the solve
  int maxiter;              // iterations of one solve
  double dynamic_factor;    // the peak over the static load of a load applied suddenly
  int report;               // print the line (and the WARNING) at each evaluation
  class BondCement *cement;

  std::vector<Link> links;
  std::vector<double> diag;    // per local atom: the preconditioner (3 per atom)
  std::vector<int> supported;  // per local atom: rests on the ground
  double ground_n[3], ground_kn, ground_kt;
  double *comm_buf;            // the per-atom 3-vector being communicated
  double vec[8];
  bigint evaluated_step;

  void evaluate();
  void linearise();
  void multiply(std::vector<double> &p, std::vector<double> &q);
  int solve(const std::vector<double> &b, std::vector<double> &u, double &residual);
  double dot_local(const std::vector<double> &a, const std::vector<double> &b);
};

}    // namespace LAMMPS_NS

#endif
#endif

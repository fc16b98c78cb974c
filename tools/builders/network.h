/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement builders, stage 3 (check): the atom as a spring network.
   Forces and energy come from CementKernel::link_compute (the same law as
   bond_style viscoelastic); the tangent stiffness, its zero modes and the
   timestep bounds use Eigen.
------------------------------------------------------------------------- */

#ifndef CEMENT_BUILD_NETWORK_H
#define CEMENT_BUILD_NETWORK_H

#include "build_types.h"

namespace CementBuild {

// Elastic energy of the links at positions x (3N vector), and the force on every mass.
double network_energy(const Atom &a, const Eigen::VectorXd &x, Eigen::VectorXd *force = nullptr);

// Tangent stiffness (3N x 3N) at positions x: per link k u u^T + (T / r)(I - u u^T), T the
// link's tension k (r - r0). The second (geometric) term is what makes a prestressed atom rigid.
Eigen::MatrixXd stiffness_matrix(const Atom &a, const Eigen::VectorXd &x);

Eigen::VectorXd positions(const Atom &a);
void set_positions(Atom &a, const Eigen::VectorXd &x);

struct ModeReport {
  int zero = 0;          // eigenvalues with |lambda| <= tol * lambda_max
  int negative = 0;      // eigenvalues below -tol * lambda_max (unstable)
  double lambda_min_nonzero = 0.0;    // smallest eigenvalue above the zero band
  double lambda_max = 0.0;
};
ModeReport stiffness_modes(const Eigen::MatrixXd &K, double rel_tol = 1e-8);

// Atoms of more masses than this are relaxed and checked with sparse matrices (sparse.h): the
// dense 3N x 3N ones take (3N)^2 x 8 bytes each and O(N^3) time (a 30 x 30 x 30 parallelepiped
// would need 64 GB per matrix).
constexpr int kDenseMaxMasses = 300;

// Move the masses to the equilibrium of their links (Newton on the energy, rigid modes held):
// the prestressed atom's one regular shape. Returns the largest remaining force. Above
// kDenseMaxMasses this is relax_sparse() (sparse.h).
double relax(Atom &a, int max_iter = 200);

struct Timestep {
  double link_limit = 0.0;       // CementKernel::link_dt_limit of the stiffest link
  double network_limit = 0.0;    // 2 / omega_max of the whole atom
  double suggested = 0.0;        // network_limit / 10
};
Timestep timestep_bounds(const Atom &a, const Eigen::MatrixXd &K);
// the same from the largest eigenvalue of the stiffness matrix
Timestep timestep_bounds(const Atom &a, double lambda_max);

// one backtracking step of the relaxation on the energy along `step` (dense and sparse): x, f
// (forces) and the returned energy are those of the accepted point
double backtrack(const Atom &a, const Eigen::VectorXd &step, Eigen::VectorXd &x, Eigen::VectorXd &f,
                 double e);

// the 6 rigid-body modes of an atom at positions x (3 per mass): orthonormal columns spanning the
// translations and the infinitesimal rotations about the centroid (dense and sparse checks)
Eigen::MatrixXd rigid_modes(const Eigen::VectorXd &x);

}    // namespace CementBuild

#endif

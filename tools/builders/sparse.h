/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement builders, stages relax + check for large atoms: the tangent
   stiffness as a sparse matrix. Memory and time grow with the number of
   links, not with its square (a 30 x 30 x 30 parallelepiped: 29,791 masses,
   89,373 degrees of freedom, whose dense stiffness would take 64 GB).

   What the check must decide, and why it is done this way:
   * rigidity here is prestress stability: without prestress a cube (16 links
     for 18 internal degrees of freedom) and every parallelepiped have 3
     mechanisms; the prestress (the geometric term (T/r)(I - u u^T) of the
     tangent stiffness K) is what removes them. So no combinatorial count
     (Maxwell / Laman style: a bar count says nothing about prestress, and
     Laman's theorem has no 3-D form), nor the rank of the first-order rigidity
     matrix, can decide it. Nor can "rigid cells sharing faces": a cell of a
     block, with its share of the shared edges, is not self-stressed (its
     virial is not zero), so its part of K is not positive on its own
     rotations; the parts do not add up to a proof. It has to be K itself.
   * At the relaxed (self-stressed, force-free) shape the 6 rigid motions R are
     exact zero modes of K, so "exactly 6 zero modes and none negative" is
     "the smallest eigenvalue of K on the complement of R (K's 7th) is above
     the zero band" (1e-8 of the largest, the dense check's band).
   * That eigenvalue could be certified by the inertia of an exact sparse
     LDL^T (Sylvester), but Eigen's simplicial factorisation of a 3-D block
     fills in: 395 s and 1.4 GB for 30^3 (measured). It is found instead by
     block LOBPCG, every vector kept orthogonal to R, preconditioned by an
     incomplete Cholesky factor plus a coarse correction (the rigid motions
     of boxes of ~200 masses): 30-50 iterations on 30^3. Its Rayleigh
     quotients are upper bounds, so a value inside the band proves a
     mechanism (--prestress 0 is found); a value above it is an iterative
     estimate (it agrees with the dense eigenvalue to 1e-4 where both can be
     computed, tests/tools/test_builders.cpp), not a certificate.
   * The relaxation (Newton on the link energy) solves its steps by
     preconditioned conjugate gradients on K with 6 coordinates held (a
     gauge: "3-2-1", all of one mass, 2 of a second, 1 of a third), from the
     best uniform scaling of the built shape.
------------------------------------------------------------------------- */

#ifndef CEMENT_BUILD_SPARSE_H
#define CEMENT_BUILD_SPARSE_H

#include "build_types.h"

#include <Eigen/Sparse>

#include <vector>

namespace CementBuild {

using SparseMatrix = Eigen::SparseMatrix<double>;

// The same blocks as stiffness_matrix(), in a sparse matrix (both triangles stored).
SparseMatrix sparse_stiffness(const Atom &a, const Eigen::VectorXd &x);

// The 6 coordinates that hold the rigid motions (for the relaxation and the preconditioner): all 3
// of mass A (the farthest from the centroid), the 2 of mass B (the farthest from A) other than the
// largest component of B - A, and 1 of mass C (the farthest from the line AB), the largest
// component of the normal of the plane ABC. Ties go to the lowest index.
struct Pinning {
  std::vector<int> held;       // 6 full indices (3 * mass + coordinate), sorted
  std::vector<int> reduced;    // per full index: its index in the reduced system, or -1 if held
  int size = 0;                // 3N - 6
};
Pinning pin_rigid_motions(const Atom &a, const Eigen::VectorXd &x);
SparseMatrix reduce(const SparseMatrix &K, const Pinning &p);

// Newton on the link energy with the steps from preconditioned conjugate gradients (rigid motions held):
// the prestressed equilibrium of a large atom. Returns the largest remaining force.
double relax_sparse(Atom &a, int max_iter = 50);

struct SparseModeReport {
  double lambda_max = 0.0;           // largest eigenvalue of K (Lanczos)
  double lambda_min_nonrigid = 0.0;  // smallest eigenvalue of K orthogonal to the rigid motions
                                     // (LOBPCG): at equilibrium, K's 7th
  bool converged = false;            // LOBPCG reached its tolerance
  int iterations = 0;
};
SparseModeReport sparse_modes(const Atom &a, const Eigen::VectorXd &x, double rel_tol = 1e-8);

}    // namespace CementBuild

#endif

/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement builders: the sparse tangent stiffness of a large atom,
   its relaxation (Newton, preconditioned conjugate gradients) and its
   rigidity (LOBPCG on the stiffness with the rigid motions held).
   Why this and not something else: sparse.h.
------------------------------------------------------------------------- */

#include "sparse.h"

#include "network.h"

#include <Eigen/IterativeLinearSolvers>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace CementBuild {

namespace {

double largest_k(const Atom &a)
{
  double kmax = 0.0;
  for (const LinkType &t : a.types) kmax = std::max(kmax, t.k);
  return kmax;
}

Eigen::Matrix3d link_block(const LinkType &t, const Vec3 &d)
{
  const double r = d.norm();
  if (t.r0 == 0.0 || r == 0.0) return t.k * Eigen::Matrix3d::Identity();
  const Vec3 u = d / r;
  const Eigen::Matrix3d uu = u * u.transpose();
  return t.k * uu + (t.k * (r - t.r0) / r) * (Eigen::Matrix3d::Identity() - uu);
}

Eigen::VectorXd random_vector(int n, unsigned seed)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = u(gen);
  return v;
}

// Two-level preconditioner of the held stiffness A: an incomplete Cholesky factor (or A's diagonal
// if that breaks down) for the short waves, plus a coarse correction for the long ones, which the
// incomplete factor hardly touches (they are what made conjugate gradients and LOBPCG stall: 500
// to 2000 iterations on a 30^3 block): the masses are cut into boxes, the 6 rigid motions of each
// box span a coarse space Z, and M^-1 r = IC^-1 r + Z (Z^T A Z)^-1 Z^T r (the usual coarse space of
// domain decomposition for elasticity). Symmetric positive definite whatever A is.
class Preconditioner {
 public:
  void compute(const SparseMatrix &A, const Eigen::VectorXd &x, const Pinning &pin)
  {
    ic_.compute(A);
    use_ic_ = ic_.info() == Eigen::Success;
    if (!use_ic_) {
      inv_diag_ = A.diagonal();
      for (int i = 0; i < inv_diag_.size(); ++i)
        inv_diag_[i] = std::abs(inv_diag_[i]) > 0.0 ? 1.0 / std::abs(inv_diag_[i]) : 1.0;
    }
    build_coarse(A, x, pin);
  }
  Eigen::VectorXd apply(const Eigen::VectorXd &r) const
  {
    Eigen::VectorXd z = use_ic_ ? Eigen::VectorXd(ic_.solve(r)) : Eigen::VectorXd(inv_diag_.cwiseProduct(r));
    if (use_coarse_) z += Z_ * coarse_.solve(Eigen::VectorXd(Z_.transpose() * r));
    return z;
  }

 private:
  void build_coarse(const SparseMatrix &A, const Eigen::VectorXd &x, const Pinning &pin)
  {
    use_coarse_ = false;
    const int n = static_cast<int>(x.size()) / 3;
    if (n < 2 * kMassesPerBox) return;
    Vec3 lo = x.segment<3>(0), hi = lo;
    for (int i = 0; i < n; ++i) {
      lo = lo.cwiseMin(Vec3(x.segment<3>(3 * i)));
      hi = hi.cwiseMax(Vec3(x.segment<3>(3 * i)));
    }
    // boxes of about kMassesPerBox masses (at most kMaxBoxes), as cubic as the atom allows
    const Vec3 ext = (hi - lo).cwiseMax(1e-12 * (hi - lo).maxCoeff());
    const double boxes = std::min<double>(kMaxBoxes, static_cast<double>(n) / kMassesPerBox);
    const double side = std::cbrt(ext.prod() / boxes);
    int nb[3];
    for (int d = 0; d < 3; ++d) nb[d] = std::max(1, static_cast<int>(std::lround(ext[d] / side)));
    std::vector<int> box(n);
    std::vector<Vec3> centre(nb[0] * nb[1] * nb[2], Vec3::Zero());
    std::vector<int> count(centre.size(), 0);
    for (int i = 0; i < n; ++i) {
      int c[3];
      for (int d = 0; d < 3; ++d)
        c[d] = std::min(nb[d] - 1, static_cast<int>((x[3 * i + d] - lo[d]) / ext[d] * nb[d]));
      box[i] = (c[2] * nb[1] + c[1]) * nb[0] + c[0];
      centre[box[i]] += x.segment<3>(3 * i);
      ++count[box[i]];
    }
    std::vector<int> column(centre.size(), -1);
    int ncols = 0;
    for (size_t b = 0; b < centre.size(); ++b)
      if (count[b] >= 3) {
        centre[b] /= count[b];
        column[b] = ncols;
        ncols += 6;
      }
    if (ncols < 12) return;
    const double scale = 1.0 / side;    // rotations in the units of the translations
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(6 * 3 * static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
      const int c0 = column[box[i]];
      if (c0 < 0) continue;
      const Vec3 r = (Vec3(x.segment<3>(3 * i)) - centre[box[i]]) * scale;
      for (int d = 0; d < 3; ++d) {
        const int row = pin.reduced[3 * i + d];
        if (row < 0) continue;
        t.emplace_back(row, c0 + d, 1.0);
        Vec3 axis = Vec3::Zero();
        for (int k = 0; k < 3; ++k) {
          axis.setZero();
          axis[k] = 1.0;
          const double v = axis.cross(r)[d];
          if (v != 0.0) t.emplace_back(row, c0 + 3 + k, v);
        }
      }
    }
    Z_.resize(A.rows(), ncols);
    Z_.setFromTriplets(t.begin(), t.end());
    const SparseMatrix AZ = A * Z_;
    Eigen::MatrixXd E = Eigen::MatrixXd(SparseMatrix(Z_.transpose() * AZ));
    E = 0.5 * (E + E.transpose());
    // A may be indefinite (a relaxation's first steps): make the coarse matrix positive definite
    const double emax = E.diagonal().cwiseAbs().maxCoeff();
    for (double shift = 0.0; shift < emax; shift = shift == 0.0 ? 1e-10 * emax : 10.0 * shift) {
      Eigen::MatrixXd Es = E;
      Es.diagonal().array() += shift;
      coarse_.compute(Es);
      if (coarse_.info() == Eigen::Success) {
        use_coarse_ = true;
        return;
      }
    }
  }

  static constexpr int kMassesPerBox = 200, kMaxBoxes = 500;
  Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::AMDOrdering<int>> ic_;
  Eigen::VectorXd inv_diag_;
  bool use_ic_ = false;
  SparseMatrix Z_;
  Eigen::LLT<Eigen::MatrixXd> coarse_;
  bool use_coarse_ = false;
};

enum class CgStatus { converged, max_iterations, negative_curvature };

// preconditioned conjugate gradients on (A + shift I) x = b from x = 0, to |r| <= tol |b|; stops
// at the first direction of non-positive curvature (A + shift I is not positive definite)
CgStatus pcg(const SparseMatrix &A, double shift, const Preconditioner &M, const Eigen::VectorXd &b,
             double tol, int max_iter, Eigen::VectorXd &x)
{
  x = Eigen::VectorXd::Zero(b.size());
  Eigen::VectorXd r = b, z = M.apply(r), p = z, Ap;
  double rz = r.dot(z);
  const double bnorm = b.norm();
  if (bnorm == 0.0) return CgStatus::converged;
  for (int k = 0; k < max_iter; ++k) {
    Ap = A * p;
    if (shift != 0.0) Ap += shift * p;
    const double pAp = p.dot(Ap);
    if (!(pAp > 0.0)) return CgStatus::negative_curvature;
    const double alpha = rz / pAp;
    x += alpha * p;
    r -= alpha * Ap;
    if (r.norm() <= tol * bnorm) return CgStatus::converged;
    z = M.apply(r);
    const double rz_new = r.dot(z);
    p = z + (rz_new / rz) * p;
    rz = rz_new;
  }
  return CgStatus::max_iterations;
}

Eigen::VectorXd gather(const Eigen::VectorXd &full, const Pinning &p)
{
  Eigen::VectorXd v(p.size);
  for (int i = 0; i < full.size(); ++i)
    if (p.reduced[i] >= 0) v[p.reduced[i]] = full[i];
  return v;
}

Eigen::VectorXd scatter(const Eigen::VectorXd &red, const Pinning &p)
{
  Eigen::VectorXd v = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(p.reduced.size()));
  for (size_t i = 0; i < p.reduced.size(); ++i)
    if (p.reduced[i] >= 0) v[i] = red[p.reduced[i]];
  return v;
}

// largest eigenvalue of a symmetric matrix: Lanczos without reorthogonalisation (enough for the
// extreme Ritz value; lost orthogonality only repeats converged values)
double lanczos_max(const SparseMatrix &K, int steps)
{
  const int n = static_cast<int>(K.rows());
  steps = std::min(steps, n);
  Eigen::VectorXd v = random_vector(n, 7u);
  v.normalize();
  Eigen::VectorXd v_prev = Eigen::VectorXd::Zero(n), w;
  std::vector<double> alpha, beta;
  double b = 0.0;
  for (int j = 0; j < steps; ++j) {
    w = K * v - b * v_prev;
    const double al = w.dot(v);
    w -= al * v;
    alpha.push_back(al);
    b = w.norm();
    if (j + 1 == steps || b <= 1e-14 * std::abs(al)) break;
    beta.push_back(b);
    v_prev = v;
    v = w / b;
  }
  const int m = static_cast<int>(alpha.size());
  Eigen::VectorXd d = Eigen::Map<Eigen::VectorXd>(alpha.data(), m);
  Eigen::VectorXd e = Eigen::VectorXd::Zero(std::max(m - 1, 0));
  for (int i = 0; i + 1 < m; ++i) e[i] = beta[i];
  if (m == 1) return d[0];
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es;
  es.computeFromTridiagonal(d, e, Eigen::EigenvaluesOnly);
  return es.eigenvalues().cwiseAbs().maxCoeff();
}


}    // namespace

SparseMatrix sparse_stiffness(const Atom &a, const Eigen::VectorXd &x)
{
  // pattern first (each mass's neighbours and itself, sorted), then the blocks in place: no
  // triplet list (36 entries per link) is ever held
  const int n = a.nmasses();
  std::vector<std::vector<int>> nb(n);
  for (int i = 0; i < n; ++i) nb[i].push_back(i);
  for (const Link &l : a.links) {
    nb[l.i].push_back(l.j);
    nb[l.j].push_back(l.i);
  }
  for (auto &v : nb) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }
  // compressed column storage written directly: column 3j+d holds rows 3i..3i+2 of every i in nb[j]
  std::vector<int> outer(3 * n + 1, 0), inner;
  for (int j = 0; j < n; ++j)
    for (int d = 0; d < 3; ++d) outer[3 * j + d + 1] = outer[3 * j + d] + 3 * static_cast<int>(nb[j].size());
  inner.reserve(outer.back());
  for (int j = 0; j < n; ++j)
    for (int d = 0; d < 3; ++d)
      for (int i : nb[j])
        for (int e = 0; e < 3; ++e) inner.push_back(3 * i + e);
  std::vector<double> values(inner.size(), 0.0);
  Eigen::Map<SparseMatrix> map(3 * n, 3 * n, static_cast<Eigen::Index>(inner.size()), outer.data(),
                               inner.data(), values.data());
  SparseMatrix K = map;
  auto add = [&](int bi, int bj, const Eigen::Matrix3d &B, double sign) {
    for (int d = 0; d < 3; ++d) {
      const int col = 3 * bj + d;
      double *val = K.valuePtr() + K.outerIndexPtr()[col];
      const auto &list = nb[bj];
      const int pos = static_cast<int>(std::lower_bound(list.begin(), list.end(), bi) - list.begin());
      for (int e = 0; e < 3; ++e) val[3 * pos + e] += sign * B(e, d);
    }
  };
  for (const Link &l : a.links) {
    const Eigen::Matrix3d B = link_block(a.types[l.type], x.segment<3>(3 * l.i) - x.segment<3>(3 * l.j));
    add(l.i, l.i, B, 1.0);
    add(l.j, l.j, B, 1.0);
    add(l.i, l.j, B, -1.0);
    add(l.j, l.i, B, -1.0);
  }
  return K;
}

Pinning pin_rigid_motions(const Atom &a, const Eigen::VectorXd &x)
{
  const int n = a.nmasses();
  if (n < 3) throw BuildError("internal: an atom of fewer than 3 masses has no rigid motions to hold");
  auto pos = [&](int i) -> Vec3 { return x.segment<3>(3 * i); };
  Vec3 com = Vec3::Zero();
  for (int i = 0; i < n; ++i) com += pos(i);
  com /= n;
  // the first of the masses that tie (a symmetric block has 8 equally far corners): a choice that
  // rounding at 1e-15 does not change, so that the same atom is always held the same way
  auto farthest = [&](auto &&dist) {
    int best = 0;
    for (int i = 1; i < n; ++i)
      if (dist(i) > dist(best) + 1e-9 * a.spacing) best = i;
    return best;
  };
  const int A = farthest([&](int i) { return (pos(i) - com).norm(); });
  const int B = farthest([&](int i) { return (pos(i) - pos(A)).norm(); });
  const Vec3 ab = (pos(B) - pos(A)).normalized();
  auto off_line = [&](int i) { return (pos(i) - pos(A)).cross(ab).norm(); };
  const int C = farthest(off_line);
  if (!(off_line(C) > 1e-3 * a.spacing))
    throw BuildError("internal: the masses of '" + a.kind + "' are all on one line");
  Pinning p;
  for (int d = 0; d < 3; ++d) p.held.push_back(3 * A + d);
  // the largest component, again the first of those that tie
  auto largest = [](const Vec3 &v) {
    const Vec3 w = v.cwiseAbs();
    int best = 0;
    for (int d = 1; d < 3; ++d)
      if (w[d] > w[best] * (1.0 + 1e-9)) best = d;
    return best;
  };
  const int m = largest(ab);
  for (int d = 0; d < 3; ++d)
    if (d != m) p.held.push_back(3 * B + d);
  const int c = largest(ab.cross(pos(C) - pos(A)));
  p.held.push_back(3 * C + c);
  std::sort(p.held.begin(), p.held.end());
  p.reduced.assign(3 * n, 0);
  for (int h : p.held) p.reduced[h] = -1;
  for (int i = 0; i < 3 * n; ++i)
    if (p.reduced[i] == 0) p.reduced[i] = p.size++;
  return p;
}

SparseMatrix reduce(const SparseMatrix &K, const Pinning &p)
{
  SparseMatrix R(p.size, p.size);
  R.reserve(K.nonZeros());
  for (int col = 0; col < K.outerSize(); ++col) {
    if (p.reduced[col] < 0) continue;
    R.startVec(p.reduced[col]);
    for (SparseMatrix::InnerIterator it(K, col); it; ++it)
      if (p.reduced[it.row()] >= 0) R.insertBack(p.reduced[it.row()], p.reduced[col]) = it.value();
  }
  R.finalize();
  return R;
}

double relax_sparse(Atom &a, int max_iter)
{
  Eigen::VectorXd x = positions(a);
  const double kmax = largest_k(a);
  const double fscale = kmax * a.spacing;
  const double ftol = 1e-12 * fscale;
  const int n = a.nmasses();
  // start from the best uniform scaling of the built shape (exact for a lone cube, and the bulk
  // of any block): E(s) = sum k (s L - r0)^2 / 2 is least at s = sum k L r0 / sum k L^2
  {
    double num = 0.0, den = 0.0;
    for (const Link &l : a.links) {
      const LinkType &t = a.types[l.type];
      const double L = (x.segment<3>(3 * l.i) - x.segment<3>(3 * l.j)).norm();
      num += t.k * L * t.r0;
      den += t.k * L * L;
    }
    const double s = den > 0.0 ? num / den : 1.0;
    if (std::isfinite(s) && s > 0.0) {
      Vec3 com = Vec3::Zero();
      for (int i = 0; i < n; ++i) com += x.segment<3>(3 * i);
      com /= n;
      Eigen::VectorXd xs = x;
      for (int i = 0; i < n; ++i) xs.segment<3>(3 * i) = com + s * (x.segment<3>(3 * i) - com);
      if (network_energy(a, xs) < network_energy(a, x)) x = xs;
    }
  }
  Eigen::VectorXd f;
  double e = network_energy(a, x, &f);
  const Pinning pin = pin_rigid_motions(a, x);
  Preconditioner M;
  bool have_m = false;
  const int cg_max = 20000;
  for (int it = 0; it < max_iter; ++it) {
    const double fmax = f.cwiseAbs().maxCoeff();
    if (fmax <= ftol) break;
    const SparseMatrix Kr = reduce(sparse_stiffness(a, x), pin);
    if (!have_m) {
      M.compute(Kr, x, pin);
    // kept for every step: the stiffness changes little
      have_m = true;
    }
    const Eigen::VectorXd fr = gather(f, pin);
    // inexact Newton: the linear solve only as accurate as the next step needs
    const double tol = std::min(1e-2, std::max(1e-12, fmax / fscale));
    const double scale = Kr.diagonal().cwiseAbs().maxCoeff();
    double shift = 0.0;
    Eigen::VectorXd dr;
    bool ok = false;
    for (int tries = 0; tries < 30; ++tries) {
      if (pcg(Kr, shift, M, fr, tol, cg_max, dr) != CgStatus::negative_curvature) {
        ok = true;
        break;
      }
      // not positive definite here: a Levenberg shift until it is, as the dense relaxation
      shift = shift == 0.0 ? 1e-8 * scale : 10.0 * shift;
    }
    if (!ok) break;
    e = backtrack(a, scatter(dr, pin), x, f, e);
  }
  set_positions(a, x);
  return f.size() ? f.cwiseAbs().maxCoeff() : 0.0;
}

SparseModeReport sparse_modes(const Atom &a, const Eigen::VectorXd &x, double rel_tol)
{
  SparseModeReport rep;
  const SparseMatrix K = sparse_stiffness(a, x);
  rep.lambda_max = lanczos_max(K, 100);
  const double zero_band = rel_tol * rep.lambda_max;
  // The smallest eigenvalue of K on the complement of the rigid motions R: at equilibrium they
  // are K's 6 exact zero modes, so this is its 7th eigenvalue, the one the dense check places
  // against the zero band. Every vector is kept orthogonal to R; the preconditioner is the one
  // of the held stiffness (sparse.h), between two projections: positive definite on that
  // complement, since no vector orthogonal to R vanishes on every coordinate that is not held.
  const Eigen::MatrixXd R = rigid_modes(x);
  auto project = [&](Eigen::MatrixXd &V) { V -= R * (R.transpose() * V); };
  const Pinning pin = pin_rigid_motions(a, x);
  Preconditioner M;
  M.compute(reduce(K, pin), x, pin);
  const int n = static_cast<int>(K.rows());
  auto precondition = [&](const Eigen::VectorXd &r) {
    Eigen::MatrixXd v = r;
    project(v);
    v = scatter(M.apply(gather(v.col(0), pin)), pin);
    project(v);
    return Eigen::VectorXd(v.col(0));
  };
  // Block LOBPCG (kBlock vectors X, their preconditioned residuals W and previous directions P).
  // A block, not one vector: the lowest modes of a block come in clusters (on 30^3, a dozen
  // between 0.005 and 0.07, then none up to 4.2), and one vector can settle on any of them.
  // The lowest Ritz value never increases and is never below the smallest eigenvalue: once it is
  // inside the zero band that eigenvalue is too, and the answer (not rigid) is certain.
  const int kBlock = std::min(6, (n - 6) / 3);
  Eigen::MatrixXd X(n, kBlock), AX, P, AP;
  for (int b = 0; b < kBlock; ++b) X.col(b) = random_vector(n, 11u + b);
  project(X);
  AX = K * X;
  double rho = std::numeric_limits<double>::infinity();
  const int max_iter = 500;
  for (rep.iterations = 1; rep.iterations <= max_iter; ++rep.iterations) {
    // the search space S = [X W P] and its product with K (W's computed, X's and P's carried)
    const int np = static_cast<int>(P.cols());
    Eigen::MatrixXd S(n, 2 * kBlock + np), AS(n, 2 * kBlock + np);
    S.leftCols(kBlock) = X;
    AS.leftCols(kBlock) = AX;
    for (int b = 0; b < kBlock; ++b) {
      const Eigen::VectorXd r = AX.col(b) - (X.col(b).dot(AX.col(b)) / X.col(b).squaredNorm()) * X.col(b);
      S.col(kBlock + b) = precondition(r).normalized();
    }
    AS.middleCols(kBlock, kBlock) = K * S.middleCols(kBlock, kBlock);
    if (np) {
      S.rightCols(np) = P;
      AS.rightCols(np) = AP;
    }
    // Rayleigh-Ritz on S, made orthonormal through the eigenvectors of its Gram matrix (directions
    // of S that are almost dependent are dropped: they would only carry rounding)
    const Eigen::MatrixXd B = S.transpose() * S;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eb(0.5 * (B + B.transpose()));
    const double bmax = eb.eigenvalues().maxCoeff();
    int keep = 0;
    for (int i = 0; i < eb.eigenvalues().size(); ++i)
      if (eb.eigenvalues()[i] > 1e-12 * bmax) ++keep;
    const Eigen::MatrixXd T = eb.eigenvectors().rightCols(keep) *
        eb.eigenvalues().tail(keep).cwiseSqrt().cwiseInverse().asDiagonal();
    const Eigen::MatrixXd G = T.transpose() * (S.transpose() * AS) * T;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (G + G.transpose()));
    const int nx = std::min(kBlock, keep);
    const Eigen::MatrixXd Y = T * es.eigenvectors().leftCols(nx);    // coefficients on S
    // the new block: the lowest Ritz vectors; P: their part outside the old block
    const int rest = static_cast<int>(S.cols()) - kBlock;
    P = S.rightCols(rest) * Y.bottomRows(rest);
    AP = AS.rightCols(rest) * Y.bottomRows(rest);
    X = S.leftCols(kBlock) * Y.topRows(kBlock) + P;
    AX = AS.leftCols(kBlock) * Y.topRows(kBlock) + AP;
    if (nx < kBlock) break;    // the space collapsed: nothing more to find
    if (rep.iterations % 10 == 0) {    // no drift of the carried products, nor out of R's complement
      project(X);
      AX = K * X;
    }
    rho = es.eigenvalues()[0];
    if (rho <= zero_band) break;
    // accurate enough to place the eigenvalue against the zero band, which is far below
    if ((AX.col(0) - rho * X.col(0)).norm() <= 1e-1 * std::abs(rho) * X.col(0).norm()) {
      rep.converged = true;
      break;
    }
  }
  // the answer from explicit products (a Rayleigh quotient is an upper bound of the eigenvalue)
  project(X);
  const Eigen::MatrixXd AXe = K * X;
  for (int b = 0; b < X.cols(); ++b)
    rho = std::min(rho, X.col(b).dot(AXe.col(b)) / X.col(b).squaredNorm());
  rep.lambda_min_nonrigid = rho;
  return rep;
}

}    // namespace CementBuild

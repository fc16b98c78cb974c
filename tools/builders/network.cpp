/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement builders: the spring network of one atom (Eigen).
------------------------------------------------------------------------- */

#include "network.h"

#include "sparse.h"
#include "viscoelastic_link.h"

#include <algorithm>
#include <cmath>

namespace CementBuild {

Eigen::VectorXd positions(const Atom &a)
{
  Eigen::VectorXd x(3 * a.nmasses());
  for (int i = 0; i < a.nmasses(); ++i) x.segment<3>(3 * i) = a.x[i];
  return x;
}

void set_positions(Atom &a, const Eigen::VectorXd &x)
{
  for (int i = 0; i < a.nmasses(); ++i) a.x[i] = x.segment<3>(3 * i);
}

double network_energy(const Atom &a, const Eigen::VectorXd &x, Eigen::VectorXd *force)
{
  if (force) force->setZero(x.size());
  double e = 0.0;
  const double dv[3] = {0.0, 0.0, 0.0};
  for (const Link &l : a.links) {
    const LinkType &t = a.types[l.type];
    CementKernel::ViscoelasticLink law{t.k, t.r0, t.gamma};
    const Vec3 d = x.segment<3>(3 * l.i) - x.segment<3>(3 * l.j);
    const double dx[3] = {d[0], d[1], d[2]};
    double fi[3];
    e += CementKernel::link_compute(law, dx, dv, fi);
    if (force)
      for (int k = 0; k < 3; ++k) {
        (*force)[3 * l.i + k] += fi[k];
        (*force)[3 * l.j + k] -= fi[k];
      }
  }
  return e;
}

Eigen::MatrixXd stiffness_matrix(const Atom &a, const Eigen::VectorXd &x)
{
  const int n = 3 * a.nmasses();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n);
  for (const Link &l : a.links) {
    const LinkType &t = a.types[l.type];
    const Vec3 d = x.segment<3>(3 * l.i) - x.segment<3>(3 * l.j);
    const double r = d.norm();
    Eigen::Matrix3d block;
    if (t.r0 == 0.0 || r == 0.0) {
      block = t.k * Eigen::Matrix3d::Identity();    // isotropic zero-length spring
    } else {
      const Vec3 u = d / r;
      const double tension = t.k * (r - t.r0);
      const Eigen::Matrix3d uu = u * u.transpose();
      block = t.k * uu + (tension / r) * (Eigen::Matrix3d::Identity() - uu);
    }
    K.block<3, 3>(3 * l.i, 3 * l.i) += block;
    K.block<3, 3>(3 * l.j, 3 * l.j) += block;
    K.block<3, 3>(3 * l.i, 3 * l.j) -= block;
    K.block<3, 3>(3 * l.j, 3 * l.i) -= block;
  }
  return K;
}

ModeReport stiffness_modes(const Eigen::MatrixXd &K, double rel_tol)
{
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(K, Eigen::EigenvaluesOnly);
  const Eigen::VectorXd &ev = es.eigenvalues();
  ModeReport m;
  m.lambda_max = ev.cwiseAbs().maxCoeff();
  const double tol = rel_tol * m.lambda_max;
  m.lambda_min_nonzero = m.lambda_max;
  for (int i = 0; i < ev.size(); ++i) {
    if (std::abs(ev[i]) <= tol) ++m.zero;
    else if (ev[i] < 0.0) ++m.negative;
    else m.lambda_min_nonzero = std::min(m.lambda_min_nonzero, ev[i]);
  }
  return m;
}

// one backtracking step on the energy: x + alpha step with alpha halved (at most 40 times)
// until the energy does not rise; x, f (forces) and the returned energy are the new ones
double backtrack(const Atom &a, const Eigen::VectorXd &step, Eigen::VectorXd &x, Eigen::VectorXd &f,
                 double e)
{
  double alpha = 1.0, en = 0.0;
  Eigen::VectorXd xn, fn;
  for (int ls = 0; ls < 40; ++ls) {
    xn = x + alpha * step;
    en = network_energy(a, xn, &fn);
    if (en <= e + 1e-14 * std::abs(e) + 1e-300) break;
    alpha *= 0.5;
  }
  x = xn;
  f = fn;
  return en;
}

// the 6 rigid-body modes at x (orthonormal columns): translations and infinitesimal rotations
Eigen::MatrixXd rigid_modes(const Eigen::VectorXd &x)
{
  const int n = static_cast<int>(x.size()) / 3;
  Vec3 com = Vec3::Zero();
  for (int i = 0; i < n; ++i) com += x.segment<3>(3 * i);
  com /= n;
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(3 * n, 6);
  for (int i = 0; i < n; ++i) {
    const Vec3 r = x.segment<3>(3 * i) - com;
    for (int d = 0; d < 3; ++d) {
      R(3 * i + d, d) = 1.0;
      Vec3 axis = Vec3::Zero();
      axis[d] = 1.0;
      R.block<3, 1>(3 * i, 3 + d) = axis.cross(r);
    }
  }
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(R);
  return qr.householderQ() * Eigen::MatrixXd::Identity(3 * n, 6);
}

namespace {


}    // namespace

double relax(Atom &a, int max_iter)
{
  if (a.nmasses() > kDenseMaxMasses) return relax_sparse(a, max_iter);
  Eigen::VectorXd x = positions(a);
  Eigen::VectorXd f;
  double kmax = 0.0;
  for (const LinkType &t : a.types) kmax = std::max(kmax, t.k);
  const double ftol = 1e-12 * kmax * a.spacing;
  double e = network_energy(a, x, &f);
  for (int it = 0; it < max_iter && f.cwiseAbs().maxCoeff() > ftol; ++it) {
    // Newton step with the rigid modes penalised (they carry no force) and, if the tangent
    // stiffness is not positive there, a Levenberg shift until it is
    const Eigen::MatrixXd Q = rigid_modes(x);
    const Eigen::MatrixXd K = stiffness_matrix(a, x);
    const double scale = K.diagonal().cwiseAbs().maxCoeff();
    double shift = 0.0;
    Eigen::VectorXd step;
    for (int tries = 0; tries < 30; ++tries) {
      Eigen::MatrixXd A = K + scale * Q * Q.transpose();
      A.diagonal().array() += shift;
      Eigen::LLT<Eigen::MatrixXd> llt(A);
      if (llt.info() == Eigen::Success) {
        step = llt.solve(f);
        break;
      }
      shift = shift == 0.0 ? 1e-8 * scale : 10.0 * shift;
    }
    if (step.size() == 0) break;
    e = backtrack(a, step, x, f, e);
  }
  set_positions(a, x);
  return f.size() ? f.cwiseAbs().maxCoeff() : 0.0;
}

Timestep timestep_bounds(const Atom &a, const Eigen::MatrixXd &K)
{
  return timestep_bounds(a, stiffness_modes(K).lambda_max);
}

Timestep timestep_bounds(const Atom &a, double lambda_max)
{
  Timestep t;
  double kmax = 0.0;
  for (const LinkType &lt : a.types) kmax = std::max(kmax, lt.k);
  t.link_limit = CementKernel::link_dt_limit(kmax, a.mass, a.mass);
  const double omega_max = std::sqrt(lambda_max / a.mass);    // equal masses: M = m I
  t.network_limit = 2.0 / omega_max;
  t.suggested = 0.1 * t.network_limit;
  return t;
}

}    // namespace CementBuild

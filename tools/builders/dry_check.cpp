/* ----------------------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   lammps-cement builders: the standing of a dry structure (see dry_check.h).
------------------------------------------------------------------------- */

#include "dry_check.h"

#include "close_pairs.h"

#include "options.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <ostream>

namespace CementBuild {

namespace {

constexpr double DEG = 3.14159265358979323846 / 180.0;

// one atom as a rigid body
struct Body {
  double mass = 0.0;
  Vec3 centre = Vec3::Zero();
  Eigen::Matrix3d inertia_inv = Eigen::Matrix3d::Zero();
  Vec3 v = Vec3::Zero(), w = Vec3::Zero();
};

// a contact: body b receives +impulse, body a (-1: the ground) -impulse, normal n from a to b
struct Contact {
  int a, b;
  Vec3 n, ra, rb;                            // normal; each body's mass of the pair from its centre
  Eigen::Matrix3d w_inv;                     // inverse of the contact's compliance
  Vec3 impulse = Vec3::Zero();
};

Eigen::Matrix3d cross_matrix(const Vec3 &r)
{
  Eigen::Matrix3d m;
  m << 0, -r[2], r[1], r[2], 0, -r[0], -r[1], r[0], 0;
  return m;
}

// velocity change at a point r from a body's centre per unit impulse there
Eigen::Matrix3d compliance(const Body &b, const Vec3 &r)
{
  const Eigen::Matrix3d rx = cross_matrix(r);
  return Eigen::Matrix3d::Identity() / b.mass - rx * b.inertia_inv * rx;
}

Vec3 point_velocity(const Body &b, const Vec3 &r) { return b.v + b.w.cross(r); }

void apply(Body &b, const Vec3 &r, const Vec3 &p)
{
  b.v += p / b.mass;
  b.w += b.inertia_inv * r.cross(p);
}

}    // namespace

DryReport dry_standing(const DryStructure &s)
{
  DryReport r;
  const int n = static_cast<int>(s.x.size());
  const double a = s.spacing, L = s.threshold;
  // a contact: a pair within the threshold, with a twentieth of a link length for the faces of
  // relaxed atoms, which are not flat (the prestress bows them by ~1 % of a link length)
  const double reach = L + 0.05 * a;

  // the atoms as rigid bodies
  std::map<int, int> body_of;
  for (int i = 0; i < n; ++i) body_of.emplace(s.mol[i], static_cast<int>(body_of.size()));
  std::vector<Body> bodies(body_of.size());
  std::vector<int> bi(n);
  for (int i = 0; i < n; ++i) {
    bi[i] = body_of[s.mol[i]];
    bodies[bi[i]].mass += s.m[i];
    bodies[bi[i]].centre += s.m[i] * s.x[i];
  }
  std::vector<Eigen::Matrix3d> inertia(bodies.size(), Eigen::Matrix3d::Zero());
  for (Body &b : bodies) b.centre /= b.mass;
  for (int i = 0; i < n; ++i) {
    const Vec3 d = s.x[i] - bodies[bi[i]].centre;
    inertia[bi[i]] += s.m[i] * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  r.lightest_weight = 1e300;
  double size = 0.0;
  for (size_t k = 0; k < bodies.size(); ++k) {
    // pseudo-inverse: an atom whose masses are on one line does not turn about that line
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia[k]);
    const Eigen::Vector3d ev = eig.eigenvalues();
    Eigen::Vector3d inv = Eigen::Vector3d::Zero();
    for (int q = 0; q < 3; ++q)
      if (ev[q] > 1e-12 * ev.maxCoeff()) inv[q] = 1.0 / ev[q];
    bodies[k].inertia_inv = eig.eigenvectors() * inv.asDiagonal() * eig.eigenvectors().transpose();
    r.lightest_weight = std::min(r.lightest_weight, bodies[k].mass * s.gravity);
  }
  for (int i = 0; i < n; ++i) size = std::max(size, (s.x[i] - bodies[bi[i]].centre).norm());

  // the contacts: pairs of masses of different atoms closer than L + a/20 (cells of that size),
  // and the masses within a/20 of the lowest on the ground. A bumper's force, friction included,
  // acts on each mass of its pair (equal and opposite, not central when it has friction): each
  // body's lever arm is its own mass's, and the friction makes a couple (the pair's length times
  // its force); at_middle, both bodies take it at the pair's middle, as rigid blocks in contact
  std::vector<Contact> c;
  auto add_contact = [&](int ba, int bb, const Vec3 &nrm, const Vec3 &pa, const Vec3 &pb) {
    Contact k{ba, bb, nrm, Vec3::Zero(), pb - bodies[bb].centre, Eigen::Matrix3d::Zero()};
    Eigen::Matrix3d w = compliance(bodies[bb], k.rb);
    if (ba >= 0) k.ra = pa - bodies[ba].centre, w += compliance(bodies[ba], k.ra);
    k.w_inv = w.inverse();
    c.push_back(k);
  };
  r.gap_min = 1e300;
  for_each_close_pair(s.x, reach, [&](int i, int j, double dist) {
    if (s.mol[i] == s.mol[j]) return;
    const Vec3 d = s.x[j] - s.x[i];
    const Vec3 middle = 0.5 * (s.x[i] + s.x[j]);
    if (s.at_middle) add_contact(bi[i], bi[j], d / dist, middle, middle);
    else add_contact(bi[i], bi[j], d / dist, s.x[i], s.x[j]);
    r.gap_min = std::min(r.gap_min, dist);
    r.gap_max = std::max(r.gap_max, dist);
    if (dist < L * (1.0 - 1e-9)) {
      ++r.precompressed;
      r.precompression_force = std::max(r.precompression_force, s.k_contact * (L - dist));
    }
  });
  r.contacts = static_cast<int>(c.size());
  if (c.empty()) r.gap_min = 0.0;
  double zmin = 1e300;
  for (const Vec3 &p : s.x) zmin = std::min(zmin, p[2]);
  for (int i = 0; i < n; ++i)
    if (s.x[i][2] < zmin + 0.05 * a) add_contact(-1, bi[i], Vec3(0, 0, 1), s.x[i], s.x[i]), ++r.ground_contacts;

  // one step of unit length from rest under gravity (tilted), the contact impulses found
  // by projected Gauss-Seidel (each contact's impulse within its friction cone and pushing only,
  // aiming at no relative velocity): the impulses are then forces, and what is left of the
  // velocities is the mechanism's
  const double lean = std::sin(s.tilt * DEG);
  const Vec3 gdir(s.towards_y ? 0.0 : lean, s.towards_y ? lean : 0.0, -std::cos(s.tilt * DEG));
  const double v0 = s.gravity;    // the velocity after the step without contacts
  for (Body &b : bodies) b.v = s.gravity * gdir;
  double weight = 0.0;
  for (const Body &b : bodies) weight += b.mass * s.gravity;
  const int max_sweeps = 20000;
  for (r.sweeps = 1; r.sweeps <= max_sweeps; ++r.sweeps) {
    double change = 0.0;
    for (Contact &k : c) {
      Body &bb = bodies[k.b];
      Vec3 vrel = point_velocity(bb, k.rb);
      if (k.a >= 0) vrel -= point_velocity(bodies[k.a], k.ra);
      Vec3 p = k.impulse - k.w_inv * vrel;
      const double pn = std::max(0.0, p.dot(k.n));
      Vec3 pt = p - p.dot(k.n) * k.n;
      if (pt.norm() > s.mu_s * pn) pt *= s.mu_s * pn / pt.norm();
      p = pn * k.n + pt;
      const Vec3 dp = p - k.impulse;
      k.impulse = p;
      apply(bb, k.rb, dp);
      if (k.a >= 0) apply(bodies[k.a], k.ra, -dp);
      change = std::max(change, dp.norm());
    }
    if (change < 1e-12 * weight) break;
  }
  // what moves: the fastest point of an atom (its centre's speed and its spin times its size)
  std::vector<double> speed(bodies.size());
  for (size_t k = 0; k < bodies.size(); ++k) {
    speed[k] = (bodies[k].v.norm() + bodies[k].w.norm() * size) / v0;
    r.residual = std::max(r.residual, speed[k]);
  }
  r.held = r.residual < 1e-6;
  // the atoms of the mechanism: those moving at a tenth of the fastest or more
  if (!r.held)
    for (const auto &bm : body_of)
      if (speed[bm.second] >= 0.1 * r.residual) r.moving.push_back(bm.first);
  if (!r.held) {
    r.not_held = "no set of contact forces within the friction cones holds every atom: an atom tips, slides "
                 "or falls (the fastest point of an atom keeps " + number_text(r.residual) +
                 " of the speed it would take falling freely)";
  }
  // the forces: per contact, and per joint (all the contacts between two atoms, or an atom and the
  // ground, as one): its resultant against the resultant of its normals (its tangential part is
  // what friction carries, as at the one contact of a rigid block)
  struct Joint {
    Vec3 force = Vec3::Zero(), normal = Vec3::Zero();
  };
  std::map<std::pair<int, int>, Joint> joints;
  for (const Contact &k : c) {
    const double pn = k.impulse.dot(k.n);
    if (pn <= 1e-12 * weight) continue;
    ++(k.a >= 0 ? r.active : r.active_ground);
    r.max_normal = std::max(r.max_normal, pn);
    const double pt = (k.impulse - pn * k.n).norm();
    if (pt > (1.0 - 1e-6) * s.mu_s * pn) ++r.at_friction_limit;
    Joint &jt = joints[{k.a, k.b}];
    jt.force += k.impulse;
    jt.normal += pn * k.n;
  }
  for (const auto &jt : joints) {
    const double nn = jt.second.normal.norm();
    if (nn <= 0.0) continue;
    const Vec3 e = jt.second.normal / nn;
    const double fn = jt.second.force.dot(e);
    if (fn > 0.0) r.max_friction = std::max(r.max_friction, (jt.second.force - fn * e).norm() / fn);
  }
  return r;
}

int print_dry_report(const DryStructure &s, const DryReport &r, std::ostream &out)
{
  const double a = s.spacing, L = s.threshold;
  int failed = 0;
  out << "standing, dry (no cement: held by contact and friction) under " << s.gravity << " m/s^2";
  if (s.tilt != 0.0) out << " tilted " << s.tilt << " degrees towards " << (s.towards_y ? "+y" : "+x");
  out << ":\n  " << r.contacts << " contacts between atoms (pairs of masses closer than the threshold " << L
      << " m + a/20), " << r.ground_contacts << " masses on the ground (within a/20 = " << 0.05 * a
      << " m of the lowest); the atoms rigid, each contact pushing only, within mu_s " << s.mu_s
      << (s.at_middle ? ", at the middle of its pair" : ", on each atom at its own mass") << "\n";
  if (!r.held) {
    out << "  NOT HELD: " << r.not_held << "\n  the atoms that move (molecule IDs):";
    for (int m : r.moving) out << " " << m;
    out << "\n"
        << "VERDICT standing NOT SOUND: it falls under this load\n";
    ++failed;
  } else {
    const double approach = r.max_normal / s.k_contact;
    out << "  held (" << r.sweeps << " sweeps over the contacts): " << r.active << " contacts between atoms and "
        << r.active_ground << " on the ground push, " << r.at_friction_limit << " of them at the friction limit\n"
        << "  friction carried: largest tangential / normal force of a joint " << r.max_friction << " (mu_s "
        << s.mu_s << ")\n"
        << "  largest contact force " << r.max_normal << " N: a bumper of " << s.k_contact << " N/m closes by "
        << approach << " m under it, " << approach / L << " of the threshold\n";
    const bool okc = approach < 0.5 * L;
    failed += !okc;
    out << "VERDICT standing sound\nVERDICT contacts " << (okc ? "sound" : "NOT SOUND")
        << (okc ? "" : ": the weight closes the contacts by more than half the threshold (stiffer bumpers or lighter "
                       "masses)")
        << "\n";
  }
  // the threshold against the gaps: bumpers closer than L push from the first step
  out << "bumpers: threshold " << L << " m against the gaps across the joints, " << r.gap_min << " to " << r.gap_max
      << " m (" << r.gap_min / a << " to " << r.gap_max / a << " link lengths; below " << 0.5 * a
      << " m, half the spacing, a shifted mass passes between those of the next face): " << r.precompressed
      << " pairs closer than it";
  if (r.precompressed > 0)
    out << ", pushed by up to " << r.precompression_force << " N each (the lightest atom weighs " << r.lightest_weight
        << " N)";
  out << "\n";
  if (r.precompressed > 0) {
    out << "WARNING: the bumper threshold " << L << " m "
        << (L > r.gap_max ? "is above every gap" : "falls inside the range of the gaps") << " (" << r.gap_min << " to "
        << r.gap_max << " m): the scene starts pre-compressed and its atoms are pushed apart at the first step\n";
    ++failed;
  }
  out << "VERDICT bumpers " << (r.precompressed == 0 ? "sound" : "NOT SOUND")
      << (r.precompressed == 0 ? "" : ": take the threshold at or below the smallest gap, " + number_text(r.gap_min) + " m")
      << "\n";
  return failed;
}

}    // namespace CementBuild

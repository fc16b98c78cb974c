/* -*- c++ -*- ----------------------------------------------------------
   CEMENT package for LAMMPS (lammps-cement)
   Copyright (C) 2026 The lammps-cement developers

   This software is distributed under the GNU General Public License,
   version 2, as LAMMPS is: see the LICENSE file in the top-level folder.
   It comes WITHOUT ANY WARRANTY; see that licence for details.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   CEMENT package: the immaterial cement of Luciani & Godard (1997), Fig. 10.
   Header-only, no LAMMPS: used by bond_style cement, by the foundations of
   fix ground, by the builders and by the kernel tests.

   Force along the bond, positive = repulsive, as a function of the distance r.
   With r1 = r0 + z2 and r2 = r1 + z3:

     zone 1  r <  r0        F = k1 (r0 - r)                       stop: repels
     zone 2  r0 <= r < r1   tent, F = -k2 (r - r0) down to
                            -k2 z2/2 at the middle, back to 0     cohesion: attracts
     zone 3  r1 <= r < r2   tent, F = +k3 (r - r1) up to
                            +k3 z3/2 at the middle, back to 0     anti-reassembly
     zone 4  r >= r2        F = 0                                 free: broken

   The force is continuous, so the energy E(r) = integral_r^r2 F(s) ds is exact
   and E(r2) = 0: breaking at r2 takes no energy out of the system.
     cohesive strength     k2 z2 / 2
     energy to break       k2 z2^2 / 4 - k3 z3^2 / 4   (from rest, r = r0)

   CementNodes is the general piecewise-linear law of nodes (d_i, F_i), with
   d = r - r0 the extension from the rest length, for other readings of
   Figure 10 (a ramp with a jump, ...). Two nodes at the same d make a jump.
   Below the first node the first segment is extended; at and beyond the last
   node the force is 0 (the bond is broken there).
------------------------------------------------------------------------- */

#ifndef CEMENT_KERNEL_CEMENT_LAW_H
#define CEMENT_KERNEL_CEMENT_LAW_H

#include "kernel_function.h"

#include <cmath>

namespace CementKernel {

enum CementZone { ZONE_STOP = 1, ZONE_COHESION = 2, ZONE_ANTIREASSEMBLY = 3, ZONE_FREE = 4 };

/* ---------------------------------------------------------------------- */
// The 4-zone law. Widths are absolute lengths here; relative widths (fractions of r0,
// as the paper gives them) are converted by the caller with cement_zones_relative().

struct CementZones {
  double r0 = 0.0;    // rest length: end of the stop zone (length)
  double z2 = 0.0;    // width of the cohesion zone (length)
  double z3 = 0.0;    // width of the anti-reassembly zone (length)
  double k1 = 0.0;    // slope of the stop zone (force/length)
  double k2 = 0.0;    // slope of the cohesion tent (force/length)
  double k3 = 0.0;    // slope of the anti-reassembly tent (force/length)
};

inline CementZones cement_zones_relative(double r0, double z2_frac, double z3_frac, double k1,
                                         double k2, double k3)
{
  return CementZones{r0, z2_frac * r0, z3_frac * r0, k1, k2, k3};
}

inline double cement_break_distance(const CementZones &p)
{
  return p.r0 + p.z2 + p.z3;
}

inline double cement_strength(const CementZones &p)
{
  return 0.5 * p.k2 * p.z2;
}

inline double cement_break_energy(const CementZones &p)
{
  return 0.25 * (p.k2 * p.z2 * p.z2 - p.k3 * p.z3 * p.z3);
}

inline int cement_zone(const CementZones &p, double r)
{
  if (r < p.r0) return ZONE_STOP;
  if (r < p.r0 + p.z2) return ZONE_COHESION;
  if (r < p.r0 + p.z2 + p.z3) return ZONE_ANTIREASSEMBLY;
  return ZONE_FREE;
}

// area under a symmetric tent of width w and slope k, from its start to s (0 <= s <= w)
CEMENT_KERNEL_FUNCTION double tent_area(double k, double w, double s)
{
  const double h = 0.5 * w;
  if (s <= h) return 0.5 * k * s * s;
  const double t = w - s;
  return 0.25 * k * w * w - 0.5 * k * t * t;
}

// The 4-zone law with its derived lengths and energies worked out once: per bond type when the
// rest length is a coefficient, per bond when it is set. The inner loop of bond_style cement
// evaluates this form, so that a bond costs about what a harmonic bond costs.
struct CementZonesPrepared {
  double r0 = 0.0, r1 = 0.0, r2 = 0.0;    // zone borders: r0, r0 + z2, r0 + z2 + z3 (length)
  double z2 = 0.0, z3 = 0.0;              // zone widths (length)
  double k1 = 0.0, k2 = 0.0, k3 = 0.0;    // slopes (force/length)
  double e2 = 0.0, e3 = 0.0;              // energies of the whole cohesion / anti-reassembly tents
};

// (r2 as cement_break_distance(): the same rounding)
CEMENT_KERNEL_FUNCTION CementZonesPrepared cement_prepare(const CementZones &p)
{
  return {p.r0, p.r0 + p.z2, p.r0 + p.z2 + p.z3, p.z2, p.z3, p.k1, p.k2, p.k3,
          -0.25 * p.k2 * p.z2 * p.z2, 0.25 * p.k3 * p.z3 * p.z3};
}

// Zones 1 and 2 (a cemented bond vibrating about its rest length, the common case), from the
// bond's rest length r0 and w = {z2, -k1, -k2}: its cohesion width and its two slopes negated,
// indexed by the zone (ZONE_STOP = 1, ZONE_COHESION = 2); zone receives the zone of r. Valid for
// r < r0 + z2 (the prepared r1).
// Without a branch: a bond at rest crosses r0 twice per vibration, so a branch on the sign of
// s = r - r0 would be mispredicted about every other bond. With t = z2 - s (> 0 here),
// F = -k min(s, t), k = k1 for s < 0 (there min(s, t) = s) and k2 for s >= 0: the slope is a
// load indexed by the zone. F is -k1 s, -k2 s or -k2 t, exactly as the two-branch form (but for
// the sign of a zero force).
CEMENT_KERNEL_FUNCTION double cement_force_near_rest(double r0, const double w[3], double r, int &zone)
{
  const double s = r - r0;
  const double t = w[0] - s;
  const unsigned cohesion = (s >= 0.0);    // the zone and the slope's index from one compare
  zone = static_cast<int>(ZONE_STOP + cohesion);
  return w[ZONE_STOP + cohesion] * ((t < s) ? t : s);
}

// Force (positive = repulsive) and, if ENERGY, energy at distance r; zone receives the zone of r.
// Zones 1 and 2 as cement_force_near_rest() (the inner loop of bond_style cement calls it with
// the bond's own copy of r0, z2 and the slopes: the same bits).
template <bool ENERGY>
CEMENT_KERNEL_FUNCTION double cement_force(const CementZonesPrepared &q, double r, double &energy, int &zone)
{
  if (r < q.r1) {
    const double w[3] = {q.z2, -q.k1, -q.k2};
    const double force = cement_force_near_rest(q.r0, w, r, zone);
    if (ENERGY) {
      const double s = r - q.r0;
      const double t = q.z2 - s;
      const double e_coh = (s <= t) ? 0.5 * q.k2 * s * s : -q.e2 - 0.5 * q.k2 * t * t;
      energy = q.e3 + q.e2 + ((s < 0.0) ? 0.5 * q.k1 * s * s : e_coh);
    }
    return force;
  }
  if (r < q.r2) {
    const double s3 = r - q.r1;
    zone = ZONE_ANTIREASSEMBLY;
    if (ENERGY) energy = q.e3 - tent_area(q.k3, q.z3, s3);
    return (s3 <= 0.5 * q.z3) ? q.k3 * s3 : q.k3 * (q.z3 - s3);
  }
  zone = ZONE_FREE;
  if (ENERGY) energy = 0.0;
  return 0.0;
}

// The same, from the coefficients (the reference form, used by the tests and the builders).
inline double cement_force(const CementZones &p, double r, double &energy, int &zone)
{
  return cement_force<true>(cement_prepare(p), r, energy, zone);
}

// A foundation of fix ground: the cement between a mass and its anchor, rest length 0, dx the
// mass's unwrapped position minus the anchor. Adds the force to f (none at r = 0: no direction)
// and returns the zone (ZONE_FREE: broken, no force); energy receives the cement's energy.
CEMENT_KERNEL_FUNCTION int cement_anchor(const CementZonesPrepared &q, const double dx[3],
                                         double f[3], double &energy)
{
  const double r = std::sqrt(dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2]);
  int zone;
  const double fr = cement_force<true>(q, r, energy, zone);
  if (zone != ZONE_FREE && r > 0.0)
    for (int d = 0; d < 3; ++d) f[d] += fr * dx[d] / r;
  return zone;
}

/* ---------------------------------------------------------------------- */
// The general node law.

constexpr int CEMENT_MAX_NODES = 32;

struct CementNodes {
  int n = 0;                          // number of nodes (>= 2)
  double d[CEMENT_MAX_NODES] = {};    // extension r - r0 of each node, non-decreasing (length)
  double f[CEMENT_MAX_NODES] = {};    // force at each node, positive = repulsive (force)
  double e[CEMENT_MAX_NODES] = {};    // energy at each node, e[n-1] = 0 (filled by finalize)
  double slope[CEMENT_MAX_NODES] = {};    // of segment [d_i, d_i+1], 0 at a jump (by finalize)
};

// Checks the nodes and fills the energies. Returns nullptr when the law is usable,
// else a message saying what is wrong.
inline const char *cement_nodes_finalize(CementNodes &p)
{
  if (p.n < 2) return "a node law needs at least 2 nodes";
  if (p.n > CEMENT_MAX_NODES) return "too many nodes (at most 32)";
  for (int i = 0; i < p.n; ++i)
    if (!std::isfinite(p.d[i]) || !std::isfinite(p.f[i])) return "node values must be finite";
  for (int i = 1; i < p.n; ++i)
    if (p.d[i] < p.d[i - 1]) return "node distances must not decrease";
  if (p.d[p.n - 1] <= p.d[0]) return "the last node must lie beyond the first";
  p.e[p.n - 1] = 0.0;
  for (int i = p.n - 2; i >= 0; --i)
    p.e[i] = p.e[i + 1] + 0.5 * (p.f[i] + p.f[i + 1]) * (p.d[i + 1] - p.d[i]);
  for (int i = 0; i < p.n - 1; ++i) {
    const double w = p.d[i + 1] - p.d[i];
    p.slope[i] = (w > 0.0) ? (p.f[i + 1] - p.f[i]) / w : 0.0;
  }
  p.slope[p.n - 1] = 0.0;
  return nullptr;
}

// Force and, if ENERGY, energy at extension d = r - r0; segment receives the index i of the
// segment [d_i, d_i+1] (-1 below the first node, n-1 when broken). Needs a finalized law.
// kend (optional): a node index with d < d_kend known to the caller, so that only the inner
// nodes before it need counting (bond_style cement's fast path: d below the bonded extension).
template <bool ENERGY = true>
CEMENT_KERNEL_FUNCTION double cement_nodes_force(const CementNodes &p, double d, double &energy, int &segment,
                                 int kend = CEMENT_MAX_NODES)
{
  const int last = p.n - 1;
  if (d >= p.d[last]) {
    segment = last;
    if (ENERGY) energy = 0.0;
    return 0.0;
  }
  // the first segment whose right end lies beyond d (jumps: right-continuous), found by counting
  // the inner nodes at or below d rather than by a search that stops: near the rest length the
  // search would stop after 0 or 1 steps at random, a mispredicted branch at every other bond
  int i = 0;
  const int kmax = (kend < last) ? kend : last;
  for (int k = 1; k < kmax; ++k) i += (d >= p.d[k]);
  segment = (d < p.d[0]) ? -1 : i;
  const double s = d - p.d[i];
  const double force = p.f[i] + p.slope[i] * s;
  // E(d) = E(d_i) - integral_{d_i}^{d} F
  if (ENERGY) energy = p.e[i] - (p.f[i] * s + 0.5 * p.slope[i] * s * s);
  return force;
}

// The first node at or beyond extension x (n if none): below x, the nodes from it on need no
// counting in cement_nodes_force().
inline int cement_nodes_first_at_or_beyond(const CementNodes &p, double x)
{
  int k = 0;
  while (k < p.n && p.d[k] < x) ++k;
  return k;
}

// The largest extension below which a node law is sure to be in zone 1 or 2 (see
// cement_nodes_zone()): the start (at d >= 0) of the first segment reaching beyond the rest
// length on which the force rises above 0, else the last node. bond_style cement evaluates bonds
// below it without looking at their state.
inline double cement_nodes_bonded_extension(const CementNodes &p)
{
  const int last = p.n - 1;
  if (p.d[0] > 0.0) return 0.0;    // the first segment, extended, may repel beyond r0
  for (int i = 0; i < last; ++i) {
    if (p.d[i + 1] <= 0.0) continue;
    if (p.f[i] > 0.0 || p.f[i + 1] > 0.0) return (p.d[i] > 0.0) ? p.d[i] : 0.0;
  }
  return p.d[last];
}

// The zone (1..4) of an extension for a node law: 1 below the rest length, 4 at or beyond the
// last node, 3 where the force repels beyond the rest length, 2 elsewhere.
CEMENT_KERNEL_FUNCTION int cement_nodes_zone(double d, double force, const CementNodes &p)
{
  if (d >= p.d[p.n - 1]) return ZONE_FREE;
  if (d < 0.0) return ZONE_STOP;
  return (force > 0.0) ? ZONE_ANTIREASSEMBLY : ZONE_COHESION;
}

// The 4-zone law as nodes (for comparisons and tables): zone 1 is the segment from d = -r0
// (r = 0) to d = 0.
inline CementNodes cement_zones_as_nodes(const CementZones &p)
{
  CementNodes q;
  const double dd[6] = {-p.r0, 0.0, 0.5 * p.z2, p.z2, p.z2 + 0.5 * p.z3, p.z2 + p.z3};
  const double ff[6] = {p.k1 * p.r0, 0.0, -0.5 * p.k2 * p.z2, 0.0, 0.5 * p.k3 * p.z3, 0.0};
  q.n = 6;
  for (int i = 0; i < 6; ++i) {
    q.d[i] = dd[i];
    q.f[i] = ff[i];
  }
  cement_nodes_finalize(q);
  return q;
}

/* ---------------------------------------------------------------------- */
// A bond type's law as bond_style cement holds it: the 4-zone law or a node law, its rest
// length (a value, or set per bond: taken from the bond's length at its first evaluation) and
// its damping. With relative widths the zone widths and node extensions are fractions of r0,
// and a node law's forces are forces per unit of r0 (its slopes do not change with r0).

struct CementLaw {
  enum { ZONES = 0, NODES = 1 };
  int kind = ZONES;
  int relative = 0;                 // widths (and node extensions) are fractions of r0
  int set = 0;                      // instant set: each bond takes r0 from its own length
  double r0 = 0.0;                  // rest length when not set (length)
  double gamma = 0.0;               // damping along the bond while bonded (force/velocity)
  CementZones zones;                // k1 k2 k3 z2 z3 (zones.r0 unused)
  CementNodes nodes;                // d_i, F_i
};

// The rest length of a bond of law p whose length is r now: the law's, or for an instant-set
// law the one captured at its first evaluation (if it has been evaluated), else r.
CEMENT_KERNEL_FUNCTION double cement_rest_length(const CementLaw &p, bool captured, double r0_captured, double r)
{
  if (!p.set) return p.r0;
  return captured ? r0_captured : r;
}

// the 4-zone law of p at rest length r0 (relative widths scaled), prepared
CEMENT_KERNEL_FUNCTION CementZonesPrepared cement_law_zones(const CementLaw &p, double r0)
{
  CementZones z = p.zones;
  z.r0 = r0;
  if (p.relative) {
    z.z2 *= r0;
    z.z3 *= r0;
  }
  return cement_prepare(z);
}

// Force (positive = repulsive) and, if ENERGY, energy of law p at distance r and rest length
// r0; zone receives the zone of r. Node laws need cement_nodes_finalize() first.
template <bool ENERGY = true>
CEMENT_KERNEL_FUNCTION double cement_law_force(const CementLaw &p, double r0, double r, double &energy, int &zone)
{
  if (p.kind == CementLaw::ZONES)
    return cement_force<ENERGY>(cement_law_zones(p, r0), r, energy, zone);
  const double scale = p.relative ? r0 : 1.0;
  if (scale <= 0.0) {
    zone = ZONE_FREE;
    energy = 0.0;
    return 0.0;
  }
  int segment;
  const double d = (r - r0) / scale;
  const double f = cement_nodes_force<ENERGY>(p.nodes, d, energy, segment);
  zone = cement_nodes_zone(d, f, p.nodes);
  if (ENERGY) energy *= scale * scale;
  return f * scale;
}

// the distance r2 at which a bond of law p and rest length r0 breaks
inline double cement_law_break_distance(const CementLaw &p, double r0)
{
  const double scale = p.relative ? r0 : 1.0;
  if (p.kind == CementLaw::ZONES) return r0 + scale * (p.zones.z2 + p.zones.z3);
  return r0 + scale * p.nodes.d[p.nodes.n - 1];    // the last node
}

// where a bond of law p and rest length r0 stops holding (the end of its cohesion zone) and its
// largest pull there (the cohesive strength, >= 0)
inline void cement_law_reach(const CementLaw &p, double r0, double &reach, double &strength)
{
  const double scale = p.relative ? r0 : 1.0;
  if (p.kind == CementLaw::ZONES) {
    reach = r0 + scale * p.zones.z2;
    strength = 0.5 * p.zones.k2 * scale * p.zones.z2;
    return;
  }
  reach = r0 + scale * cement_nodes_bonded_extension(p.nodes);
  double fmin = 0.0;
  for (int k = 0; k < p.nodes.n; k++)
    if (p.nodes.d[k] >= 0.0 && p.nodes.f[k] < fmin) fmin = p.nodes.f[k];
  strength = -fmin * scale;
}

}    // namespace CementKernel

#endif

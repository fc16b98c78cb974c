#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
"""The thinnest semicircular arch of n voussoirs that can stand: limit analysis by the thrust line.

A masonry arch (no tensile strength, no sliding) stands if a line of thrust in equilibrium with
its weight passes through every joint within the joint (Heyman, "The stone skeleton", 1995;
Ochsendorf 2002). For a symmetric arch, the thrust line of one half is fixed by the horizontal
thrust H at the crown and the height y0 of its line of action; at a joint, the point where it
crosses is linear in y0 for a given H, so for each H the heights allowed by every joint form an
interval. The arch can stand if some H leaves a non-empty interval. The minimum t/R is found by
bisection on that test; at the minimum the joints where the line touches the intrados or the
extrados are the hinges of the collapse mechanism (five, counting both halves and the crown).

Only the joints are checked (a finite number of voussoirs): with n voussoirs the limit lies
below the continuous arch's t/R = 0.1075 (Milankovitch 1907; Heyman's approximate 0.106).

  tools/arch_limit.py [--n 11,21,41,2001] [--model sector|nodes] [--cells NX NZ]
      --model sector: each voussoir the annular sector of the arch (exact weight and centroid);
      --model nodes: each voussoir the point masses of cement-build's wedge (NX+1 equal masses
        per layer, evenly spread in angle, NZ+1 layers evenly spread through the thickness),
        the geometry the scenes build (rigid voussoirs; the clearance and the prestress left out).
  Prints one line per n: "LIMIT n 11 model sector t_over_R 0.10xx hinges ...", the hinge angles
  in degrees from the crown, and whether each is at the intrados or the extrados.

Pure Python (no numpy).
"""
import argparse
import math


def sector_pieces(phi0, phi1, ri, ro):
    """Weight (per unit density and depth) and centroid (x, y) of the annular sector between the
    angles phi0 < phi1 measured from the crown (+y), x = r sin(phi), y = r cos(phi)."""
    dphi = phi1 - phi0
    area = 0.5 * (ro * ro - ri * ri) * dphi
    rc = (2.0 / 3.0) * (ro ** 3 - ri ** 3) / (ro * ro - ri * ri)
    rc *= math.sin(0.5 * dphi) / (0.5 * dphi) if dphi > 0 else 1.0
    mid = 0.5 * (phi0 + phi1)
    return [(area, rc * math.sin(mid), rc * math.cos(mid))]


def node_pieces(phi0, phi1, ri, ro, nx, nz):
    """The voussoir as cement-build's wedge: (nx+1) x (nz+1) equal point masses."""
    out = []
    w = 1.0 / ((nx + 1) * (nz + 1))
    for k in range(nz + 1):
        r = ri + (ro - ri) * k / nz
        for i in range(nx + 1):
            phi = phi0 + (phi1 - phi0) * i / nx
            out.append((w, r * math.sin(phi), r * math.cos(phi)))
    return out


def half_arch(n, t_over_r, model, nx, nz):
    """The right half of the arch: list of joints (angle, weight between crown and joint, its
    moment sum(w x)) from the crown to the springing, R = 1."""
    ri, ro = 1.0 - 0.5 * t_over_r, 1.0 + 0.5 * t_over_r
    theta = math.pi / n
    joints = []
    W = M = 0.0
    # the voussoirs from the crown: with n odd the keystone straddles it (its right half counts)
    first = 0.5 * theta if n % 2 else 0.0
    bounds = [0.0] + [first + j * theta for j in range((n + 1) // 2 if n % 2 else n // 2 + 1)]
    bounds = sorted(set(b for b in bounds if b <= 0.5 * math.pi + 1e-12))
    if n % 2 == 0:
        joints.append((0.0, 0.0, 0.0))    # a joint at the crown
    for a, b in zip(bounds[:-1], bounds[1:]):
        if model == "sector":
            pieces = sector_pieces(a, b, ri, ro)
        else:
            # the keystone's half: the whole keystone's masses with x >= 0 (x = 0 counts half)
            if n % 2 and a == 0.0:
                pieces = [(w * (0.5 if abs(x) < 1e-12 else 1.0), x, y)
                          for (w, x, y) in node_pieces(-b, b, ri, ro, nx, nz) if x > -1e-12]
            else:
                pieces = node_pieces(a, b, ri, ro, nx, nz)
            scale = (ro * ro - ri * ri) * 0.5 * theta    # a voussoir weighs as its sector
            pieces = [(w * scale, x, y) for (w, x, y) in pieces]
        for w, x, _ in pieces:
            W += w
            M += w * x
        joints.append((b, W, M))
    return joints, ri, ro


def y0_interval(joints, ri, ro, h):
    """Heights y0 of the crown thrust h allowed by every joint (an empty interval: lo > hi), and
    for each joint the coefficients of s(y0) = (y0 h + M) / (W sin phi + h cos phi)."""
    lo, hi = -1e300, 1e300
    for phi, W, M in joints:
        den = W * math.sin(phi) + h * math.cos(phi)
        # ri <= (y0 h + M) / den <= ro  (den > 0 for h > 0, phi <= 90 degrees)
        lo = max(lo, (ri * den - M) / h)
        hi = min(hi, (ro * den - M) / h)
    return lo, hi


def best_margin(joints, ri, ro):
    """The largest width of the allowed y0 interval over the thrust h (log scan, then refined):
    > 0 stands, < 0 cannot; with the h and y0 at that best."""
    best = (-1e300, None, None)
    hs = [10 ** (-4 + 6 * i / 600) for i in range(601)]
    for h in hs:
        lo, hi = y0_interval(joints, ri, ro, h)
        if hi - lo > best[0]:
            best = (hi - lo, h, 0.5 * (lo + hi))
    # golden-section refinement around the best h
    a, b = best[1] / 1.03, best[1] * 1.03
    f = lambda h: -(lambda lh: lh[1] - lh[0])(y0_interval(joints, ri, ro, h))
    g = (math.sqrt(5) - 1) / 2
    c, d = b - g * (b - a), a + g * (b - a)
    for _ in range(80):
        if f(c) < f(d):
            b = d
        else:
            a = c
        c, d = b - g * (b - a), a + g * (b - a)
    h = 0.5 * (a + b)
    lo, hi = y0_interval(joints, ri, ro, h)
    return hi - lo, h, 0.5 * (lo + hi)


def minimum_thickness(n, model, nx, nz):
    lo, hi = 0.01, 0.3
    for _ in range(36):    # 0.29 / 2^36: below 1e-11
        mid = 0.5 * (lo + hi)
        joints, ri, ro = half_arch(n, mid, model, nx, nz)
        if best_margin(joints, ri, ro)[0] >= 0.0:
            hi = mid
        else:
            lo = mid
    t = hi
    joints, ri, ro = half_arch(n, t, model, nx, nz)
    _, h, y0 = best_margin(joints, ri, ro)
    hinges = []
    tol = 1e-4 * t
    if abs(y0 - ro) < tol:
        hinges.append((0.0, "extrados"))
    if abs(y0 - ri) < tol:
        hinges.append((0.0, "intrados"))
    for phi, W, M in joints:
        s = (y0 * h + M) / (W * math.sin(phi) + h * math.cos(phi))
        if abs(s - ro) < tol and phi > 0:
            hinges.append((math.degrees(phi), "extrados"))
        elif abs(s - ri) < tol and phi > 0:
            hinges.append((math.degrees(phi), "intrados"))
    # neighbouring joints that touch the same face at the limit (many voussoirs: the line grazes
    # it over a few joints) are one hinge, at their mean angle
    merged = []
    for ang, side in hinges:
        if merged and merged[-1][1] == side and ang - merged[-1][2] <= 2.5 * math.degrees(math.pi / n):
            m = merged[-1]
            merged[-1] = [m[0] + ang, side, ang, m[3] + 1]
        else:
            merged.append([ang, side, ang, 1])
    return t, h, [(m[0] / m[3], m[1]) for m in merged]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--n", default="11,21,41,2001", help="numbers of voussoirs, comma-separated")
    ap.add_argument("--model", choices=["sector", "nodes"], default="sector")
    ap.add_argument("--cells", nargs=2, type=int, default=[4, 2], metavar=("NX", "NZ"),
                    help="the wedge's cells along the arch and through the thickness (--model nodes)")
    a = ap.parse_args()
    for n in [int(v) for v in a.n.split(",")]:
        if n < 3:
            raise SystemExit("arch_limit.py: --n %d: an arch needs at least 3 voussoirs" % n)
        t, h, hinges = minimum_thickness(n, a.model, a.cells[0], a.cells[1])
        hs = " ".join("%.2f:%s" % hz for hz in hinges)
        print("LIMIT n %d model %s t_over_R %.5f thrust_over_weight %.4f hinges %s"
              % (n, a.model + ("" if a.model == "sector" else " %dx%d" % tuple(a.cells)), t,
                 h / (0.5 * math.pi * t), hs))


if __name__ == "__main__":
    main()

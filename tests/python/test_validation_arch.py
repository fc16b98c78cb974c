#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
"""The masonry validation of doc/validation_arch.md, small and fast (one case per ctest):

  test_validation_arch.py limit   tools/arch_limit.py against the classical semicircular arch
                                  (t/R = 0.1075, rupture joint at 54.5 degrees from the crown)
  test_validation_arch.py arch    inputs/validation_arch.in, 11 voussoirs: t/R 0.13 stands,
                                  0.09 falls, with its hinges within a joint of the thrust line's
  test_validation_arch.py beam    inputs/validation_beam.in: the first cement bond to break is
                                  at mid-span on the tension face, at beam theory's load, the
                                  same on 2 MPI ranks

Needs $LMP (build/lammps.env) for arch and beam. Exit 0 = pass.
"""
import os
import shutil
import sys

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(REPO, "tools"))
import arch_limit  # noqa: E402
import arch_validation  # noqa: E402

failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        failures.append(what)


def case_limit():
    # the continuous arch (many voussoirs): Milankovitch's 0.1075, rupture joint at 54.5 degrees
    t, _, hinges = arch_limit.minimum_thickness(1001, "sector", 0, 0)
    check(abs(t - 0.1075) < 5e-4, "continuous arch: t/R %.5f, classical 0.1075" % t)
    haunch = [a for a, side in hinges if side == "intrados"]
    mid = sum(haunch) / len(haunch) if haunch else -1
    check(abs(mid - 54.5) < 0.5, "continuous arch: intrados hinge at %.2f degrees, classical 54.5" % mid)
    # fewer voussoirs, fewer joints to check: a thinner limit, below the continuous one
    prev = 0.0
    for n in (11, 21, 41):
        tn, _, hn = arch_limit.minimum_thickness(n, "nodes", 4, 2)
        check(prev < tn < t, "n %d: t/R %.5f between %.5f and the continuous %.5f" % (n, tn, prev, t))
        prev = tn
        sides = sorted(side for _, side in hn)
        check(sides == ["extrados", "extrados", "intrados"],
              "n %d: three hinges on a half arch, two at the extrados (%s)" % (n, hn))


def case_arch():
    n = 11
    t_pred, _, predicted = arch_limit.minimum_thickness(n, "nodes", 4, 2)
    res, out = arch_validation.run(n, 0.13, ["-var", "frames", "0"])
    shutil.rmtree(out, ignore_errors=True)
    check(res["outcome"] == "stands", "t/R 0.13 (limit %.4f) stands: crown drop %s t"
          % (t_pred, res["crown_drop_over_t"]))
    res, out = arch_validation.run(n, 0.09, [])
    check(res["outcome"] == "falls", "t/R 0.09 falls: crown drop %s t" % res["crown_drop_over_t"])
    found, at, _ = arch_validation.hinges(out, n)
    shutil.rmtree(out, ignore_errors=True)
    print("measured hinges (degrees from the crown, side): %s" % [(round(f[0], 2), f[1]) for f in found])
    joint = 180.0 / n
    # every predicted hinge, on both halves, has a measured one of the same side within a joint;
    # every measured one is within a joint of a predicted one
    want = [(s * a, side) for a, side in predicted for s in ((1, -1) if a > 0 else (1,))]
    for a, side in want:
        near = [f for f in found if f[1] == side and abs(f[0] - a) <= joint + 1e-6]
        check(bool(near), "predicted hinge %.2f %s found" % (a, side))
    for f in found:
        near = [w for w in want if w[1] == f[1] and abs(w[0] - f[0]) <= joint + 1e-6]
        check(bool(near), "measured hinge %.2f %s is a predicted one" % (f[0], f[1]))


def case_beam():
    res, first, th = arch_validation.beam([], 1.0)
    check(first is not None, "the beam breaks")
    if first is None:
        return
    check(abs(first["x"] - res["mid_x_m"]) < 0.5 * th["spacing"],
          "first break at mid-span: %.5f m from it" % (first["x"] - res["mid_x_m"]))
    check(th["layer"] == [0, 0], "first break in the bottom (tension) layer: layers %s" % th["layer"])
    ratio = th["p_first"] / th["p_pred"]
    # beam theory's load is that at which the bottom layer reaches its peak pull; the bond breaks
    # a little later, once softened to zero (measured 1.019)
    check(0.97 < ratio < 1.10, "first break at %.4f N, beam theory %.4f N (ratio %.4f)"
          % (th["p_first"], th["p_pred"], ratio))
    # on 2 MPI ranks: the same first break (bond, step)
    _, first2, th2 = arch_validation.beam([], 1.0, nprocs=2)
    same = first2 is not None and all(first2[k] == first[k] for k in ("step", "id1", "id2"))
    check(same, "2 ranks: the same first break (%s, on 1 rank %s)" % (first2, first))


if __name__ == "__main__":
    cases = {"limit": case_limit, "arch": case_arch, "beam": case_beam}
    if len(sys.argv) != 2 or sys.argv[1] not in cases:
        sys.exit("usage: test_validation_arch.py limit|arch|beam")
    cases[sys.argv[1]]()
    sys.exit(1 if failures else 0)

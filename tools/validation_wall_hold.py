#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
"""The angle at which the dry-stone wall stops standing on a tilted table (doc/validation.md, 3).

  tools/validation_wall_hold.py [--lo 10.8] [--hi 12.4] [--tol 0.05] [--t-hold 2] [-- -var ...]
      bisects the held angle of inputs/validation_wall_tilt.in (-var theta_hold): the tilt stops
      at that angle and is kept for t_hold seconds; the wall stands there if no block's centre of
      mass has moved `moved` (3 cm). lo must stand and hi must not (both are run first). Prints
      each WALLHOLD line, then LIMIT: the middle of the last bracket and half its width.
  (after: source build/lammps.env; from any folder: the runs go to a temporary folder)

Pure Python, no numpy.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from validation_blocks import run_scene, split_scene_args    # noqa: E402


def stands(angle, opts, extra):
    line, v = run_scene("inputs/validation_wall_tilt.in",
                        ["-var", "theta_hold", "%.4f" % angle, "-var", "t_hold", str(opts.t_hold)] + extra,
                        "WALLHOLD")
    print(line, flush=True)
    return v["stands"] == "1"


def main():
    argv, extra = split_scene_args(sys.argv[1:])
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--lo", type=float, default=10.8)
    ap.add_argument("--hi", type=float, default=12.4)
    ap.add_argument("--tol", type=float, default=0.05)
    ap.add_argument("--t-hold", type=float, default=2.0)
    opts = ap.parse_args(argv)
    lo, hi = opts.lo, opts.hi
    if not stands(lo, opts, extra):
        sys.exit("validation_wall_hold.py: the wall does not stand at --lo %g degrees: lower it" % lo)
    if stands(hi, opts, extra):
        sys.exit("validation_wall_hold.py: the wall stands at --hi %g degrees: raise it" % hi)
    while hi - lo > opts.tol:
        mid = 0.5 * (lo + hi)
        if stands(mid, opts, extra):
            lo = mid
        else:
            hi = mid
    print("LIMIT theta_deg %.3f half_bracket_deg %.3f stands_deg %.3f falls_deg %.3f" %
          (0.5 * (lo + hi), 0.5 * (hi - lo), lo, hi))


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
"""The masonry validation's many runs (doc/validation.md): blocks on a tilting table, overhangs.

  tools/validation_blocks.py tilt [--rates 5,2.5] [-- -var name value ...]
      runs inputs/validation_block_tilt.in at each tilt rate (degrees per second) and prints its
      TILT line each, then RATE: how far the angle moved when the rate changed.
  tools/validation_blocks.py overhang [--lo 0.3] [--hi 0.7] [--tol 0.02] [-- -var ...]
      bisects the shift (fraction of the block's width b) of one block on another between a
      shift that stands (lo) and one that falls (hi), until they are closer than tol; prints
      each OVERHANG line, then THRESHOLD: the middle of the last bracket, as the shift asked
      (of the built width) and as the centre of the top block beyond the base's centre (of the
      relaxed width b: top_shift_b), with half the bracket.
  (after: source build/lammps.env; from any folder: the runs go to a temporary folder)

Pure Python, no numpy.
"""
import argparse
import os
import shlex
import subprocess
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run_scene(script, args, tag):
    """Runs $LMP on one scene with the given -var arguments; returns its `tag` line as a dict."""
    lmp = os.environ.get("LMP")
    if not lmp:
        sys.exit("validation_blocks.py: LMP is not set: source build/lammps.env first")
    with tempfile.TemporaryDirectory(prefix="cement_validation_") as work:
        cmd = shlex.split(lmp) + ["-in", os.path.join(REPO, script), "-log", "none"] + args
        r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=work)
        for line in r.stdout.splitlines():
            if line.startswith(tag + " "):
                words = line.split()[1:]
                return line, dict(zip(words[0::2], words[1::2]))
        sys.exit("validation_blocks.py: no %s line from %s (exit %d):\n%s" %
                 (tag, " ".join(cmd), r.returncode, (r.stdout + r.stderr)[-3000:]))


def tilt(opts, extra):
    angles = []
    for rate in opts.rates.split(","):
        line, v = run_scene("inputs/validation_block_tilt.in", ["-var", "rate", rate] + extra, "TILT")
        print(line, flush=True)
        angles.append(float(v["angle_deg"]))
    if len(angles) > 1:
        print("RATE angles_deg %s spread_deg %.3f" % (" ".join("%.3f" % a for a in angles),
                                                        max(angles) - min(angles)))


def overhang(opts, extra):
    lo, hi = opts.lo, opts.hi
    measured = {}
    for shift, want in ((lo, "yes"), (hi, "no")):
        line, v = run_scene("inputs/validation_overhang.in", ["-var", "shift", "%.6f" % shift] + extra,
                            "OVERHANG")
        print(line, flush=True)
        measured[shift] = float(v["top_shift_b"])
        if v["stands"] != want:
            sys.exit("validation_blocks.py: shift %g: stands %s, not %s: widen --lo/--hi" %
                     (shift, v["stands"], want))
    while hi - lo > opts.tol:
        mid = 0.5 * (lo + hi)
        line, v = run_scene("inputs/validation_overhang.in", ["-var", "shift", "%.6f" % mid] + extra,
                            "OVERHANG")
        print(line, flush=True)
        measured[mid] = float(v["top_shift_b"])
        if v["stands"] == "yes":
            lo = mid
        else:
            hi = mid
    print("THRESHOLD shift %.4f top_shift_b %.4f half_bracket_b %.4f" %
          (0.5 * (lo + hi), 0.5 * (measured[lo] + measured[hi]), 0.5 * (measured[hi] - measured[lo])))


def main():
    argv = sys.argv[1:]
    extra = []
    if "--" in argv:
        k = argv.index("--")
        argv, extra = argv[:k], argv[k + 1:]
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="what", required=True)
    t = sub.add_parser("tilt")
    t.add_argument("--rates", default="5,2.5")
    o = sub.add_parser("overhang")
    o.add_argument("--lo", type=float, default=0.3)
    o.add_argument("--hi", type=float, default=0.7)
    o.add_argument("--tol", type=float, default=0.02)
    opts = ap.parse_args(argv)
    {"tilt": tilt, "overhang": overhang}[opts.what](opts, extra)


if __name__ == "__main__":
    main()

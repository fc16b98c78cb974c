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
      relaxed width b: top_shift_b), with half the bracket; then where the top block of the
      last bracket's standing run came to rest (settled_b: it slides into the hollows of the
      face below as it settles) and how far it turned (tilt_deg).
  tools/validation_blocks.py overhang-dry [--lo 0.3] [--hi 0.7] [--step 0.005] [--reach 0.01]
                                          [-- -var ...]
      the rigid-block prediction for the same built blocks: the scene's two blocks as built
      (relaxed, not run), the top one placed at each shift (its centre beyond the base's, of
      the relaxed width b) and lowered until its nearest pair of masses is at the bumper
      threshold L, then `cement-build check --dry` (rigid atoms, pairs within L + reach link
      lengths pushing only, within the friction cone mu_s); prints DRY shift held per shift,
      then DRY_THRESHOLD: the largest shift held, and how many shifts below it were not held
      (a rigid block whose weight's line passes through its outermost contact is held or not by
      rounding: a marginal equilibrium).
  (after: source build/lammps.env; from any folder: the runs go to a temporary folder)

Pure Python, no numpy.
"""
import argparse
import math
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
    measured, rest = {}, {}
    for shift, want in ((lo, "yes"), (hi, "no")):
        line, v = run_scene("inputs/validation_overhang.in", ["-var", "shift", "%.6f" % shift] + extra,
                            "OVERHANG")
        print(line, flush=True)
        measured[shift] = float(v["top_shift_b"])
        rest[shift] = v
        if v["stands"] != want:
            sys.exit("validation_blocks.py: shift %g: stands %s, not %s: widen --lo/--hi" %
                     (shift, v["stands"], want))
    while hi - lo > opts.tol:
        mid = 0.5 * (lo + hi)
        line, v = run_scene("inputs/validation_overhang.in", ["-var", "shift", "%.6f" % mid] + extra,
                            "OVERHANG")
        print(line, flush=True)
        measured[mid] = float(v["top_shift_b"])
        rest[mid] = v
        if v["stands"] == "yes":
            lo = mid
        else:
            hi = mid
    print("THRESHOLD shift %.4f top_shift_b %.4f half_bracket_b %.4f settled_b %s tilt_deg %s" %
          (0.5 * (lo + hi), 0.5 * (measured[lo] + measured[hi]), 0.5 * (measured[hi] - measured[lo]),
           rest[lo]["settled_b"], rest[lo]["tilt_deg"]))


def read_atoms(path):
    """The data file's lines and, per line index of its Atoms section, [id, mol, x, y, z]."""
    lines = open(path).read().split("\n")
    start = next(k for k, l in enumerate(lines) if l.startswith("Atoms")) + 2
    atoms = {}
    for k in range(start, len(lines)):
        w = lines[k].split()
        if not w:
            break
        atoms[k] = [int(w[0]), int(w[1]), float(w[3]), float(w[4]), float(w[5])]
    return lines, atoms


def scene_value(words, name, default):
    """A -var NAME VALUE of the extra arguments, or the scene's default."""
    for k in range(len(words) - 2):
        if words[k] == "-var" and words[k + 1] == name:
            return float(words[k + 2])
    return default


def overhang_dry(opts, extra):
    if not (opts.step > 0 and opts.hi > opts.lo and opts.reach >= 0):
        sys.exit("validation_blocks.py: overhang-dry needs --step > 0, --hi > --lo and --reach >= 0 "
                 "(got %g, %g, %g, %g)" % (opts.step, opts.lo, opts.hi, opts.reach))
    lmp = os.environ.get("LMP")
    if not lmp:
        sys.exit("validation_blocks.py: LMP is not set: source build/lammps.env first")
    spacing = scene_value(extra, "spacing", 0.02)
    L = scene_value(extra, "contact", 0.75 * spacing)
    bumper_k = scene_value(extra, "bumper_k", 5000.0)
    mu_s = scene_value(extra, "mu_s", 0.8)
    with tempfile.TemporaryDirectory(prefix="cement_validation_") as work:
        # the blocks as built and placed, one step (no settling): out/stacked.data
        cmd = shlex.split(lmp) + ["-in", os.path.join(REPO, "inputs/validation_overhang.in"), "-log", "none",
                                  "-var", "shift", "0", "-var", "t_ramp", "1e-9", "-var", "t_run", "0",
                                  "-var", "out", "out"] + extra
        r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=work)
        built = os.path.join(work, "out", "stacked.data")
        if r.returncode != 0 or not os.path.exists(built):
            sys.exit("validation_blocks.py: %s failed:\n%s" % (" ".join(cmd), (r.stdout + r.stderr)[-3000:]))
        lines, atoms = read_atoms(built)
        base = [a for a in atoms.values() if a[1] == 1]
        top = [k for k, a in atoms.items() if a[1] == 2]
        if len(top) + len(base) != len(atoms):
            sys.exit("validation_blocks.py: overhang-dry is for one block on the base (blocks 1)")
        b = max(a[2] for a in base) - min(a[2] for a in base)
        xb = sum(a[2] for a in base) / len(base)
        xt = sum(atoms[k][2] for k in top) / len(top)
        data = os.path.join(work, "placed.data")
        verdicts = []
        n = int(round((opts.hi - opts.lo) / opts.step))
        for q in range(n + 1):
            shift = opts.lo + q * opts.step
            dx = xb + shift * b - xt
            # lowered rigidly until the nearest pair is at L: the least drop of any pair closer
            # than L across
            drop = None
            for k in top:
                x, y, z = atoms[k][2] + dx, atoms[k][3], atoms[k][4]
                for a in base:
                    h2 = (x - a[2]) ** 2 + (y - a[3]) ** 2
                    if h2 < L * L:
                        d = (z - a[4]) - math.sqrt(L * L - h2)
                        drop = d if drop is None else min(drop, d)
            if drop is None:
                sys.exit("validation_blocks.py: shift %g: no mass of the top block above one of the base" % shift)
            out = list(lines)
            for k in top:
                w = out[k].split()
                w[3] = repr(atoms[k][2] + dx)
                w[5] = repr(atoms[k][4] - drop)
                out[k] = " ".join(w)
            with open(data, "w") as f:
                f.write("\n".join(out))
            check = ["cement-build", "check", data, "--coeffs", os.path.join(work, "out", "stack.data.coeffs"),
                     "--dry", "--bumper", repr(L - (0.05 - opts.reach) * spacing), "--bumper-k", repr(bumper_k),
                     "--mu-s", repr(mu_s)]
            c = subprocess.run(check, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            if "VERDICT standing" not in c.stdout:
                sys.exit("validation_blocks.py: %s failed:\n%s" % (" ".join(check), (c.stdout + c.stderr)[-3000:]))
            held = "VERDICT standing sound" in c.stdout
            print("DRY shift %.4f held %s" % (shift, "yes" if held else "no"), flush=True)
            verdicts.append((shift, held))
        held_at = [q for q, h in enumerate(verdicts) if h[1]]
        if not held_at:
            print("DRY_THRESHOLD shift_b none (not held from --lo on)")
            return
        top = held_at[-1]
        print("DRY_THRESHOLD shift_b %.4f not_held_below %d reach_a %g" %
              (verdicts[top][0], sum(1 for q in range(top) if not verdicts[q][1]), opts.reach))


def split_scene_args(argv):
    """The script's own options, and what follows '--' (passed on to LAMMPS)."""
    if "--" in argv:
        k = argv.index("--")
        return argv[:k], argv[k + 1:]
    return argv, []


def main():
    argv, extra = split_scene_args(sys.argv[1:])
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="what", required=True)
    t = sub.add_parser("tilt")
    t.add_argument("--rates", default="5,2.5")
    o = sub.add_parser("overhang")
    o.add_argument("--lo", type=float, default=0.3)
    o.add_argument("--hi", type=float, default=0.7)
    o.add_argument("--tol", type=float, default=0.02)
    d = sub.add_parser("overhang-dry")
    d.add_argument("--lo", type=float, default=0.3)
    d.add_argument("--hi", type=float, default=0.7)
    d.add_argument("--step", type=float, default=0.005)
    d.add_argument("--reach", type=float, default=0.01)
    opts = ap.parse_args(argv)
    {"tilt": tilt, "overhang": overhang, "overhang-dry": overhang_dry}[opts.what](opts, extra)


if __name__ == "__main__":
    main()

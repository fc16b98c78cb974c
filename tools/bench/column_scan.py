#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
"""Scan of the column scenes' knobs: for each setting (a list of -var name value),
runs tools/scene_outcome.py ensemble for Figure 12 and 13 and the same ensemble with cement fig11
(Figure 11: must stay 1 piece, < 5 % broken), one LAMMPS process at a time, and prints one line:

  SCAN fig11 K11/N fig12 K12/N fig13 K13/N | VARS | per member: pieces after impact/end

  tools/bench/column_scan.py [--members 3] [--np 2] [--dt-factor 0.5] "angle 60 hit 0.5" ...
(after: source build/lammps.env; from the repository root). Scan log: column_outcome_scan.md.
"""
import argparse
import re
import subprocess
import sys


def ensemble(fig, members, vars_, np_, dtf, cement=None, track=None):
    cmd = [sys.executable, "tools/scene_outcome.py", "ensemble", str(fig), "--members", members]
    if track:
        cmd += ["--track", str(track)]
    if np_ > 1:
        cmd += ["--np", str(np_)]
    if dtf != 1.0:
        cmd += ["--dt-factor", str(dtf)]
    extra = []
    if cement:
        extra += ["-var", "cement", cement]
    w = vars_.split()
    for k in range(0, len(w), 2):
        extra += ["-var", w[k], w[k + 1]]
    if extra:
        cmd += ["--"] + extra
    r = subprocess.run(cmd, capture_output=True, text=True)
    return r.stdout.splitlines()


def field(line, key):
    m = re.search(r"\b" + key + r" (\S+)", line)
    return m.group(1) if m else "-"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--members", default="1,2,3,4,5")
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--dt-factor", type=float, default=1.0)
    ap.add_argument("--verbose", action="store_true")
    ap.add_argument("--figs", default="11,12,13")
    ap.add_argument("--track", type=float, help="time between snapshots (s), default the tool's")
    ap.add_argument("settings", nargs="+")
    a = ap.parse_args()
    figs = [int(f) for f in a.figs.split(",")]
    for s in a.settings:
        res = {}
        detail = []
        for fig in figs:
            if fig == 11:
                lines = ensemble(12, a.members, s, a.np, a.dt_factor, cement="fig11", track=a.track)
                out = [l for l in lines if l.startswith("OUTCOME")]
                ok = 0
                for l in out:
                    pe, br = field(l, "pieces_end"), field(l, "broken")
                    try:
                        nb, nt = int(br.split("_of_")[0]), int(br.split("_of_")[1])
                        good = pe.startswith("1:") and nb < 0.05 * nt
                    except ValueError:
                        good = False
                    ok += good
                    detail.append(f"11:{pe}/{br.split('_of_')[0]}")
            else:
                lines = ensemble(fig, a.members, s, a.np, a.dt_factor, track=a.track)
                out = [l for l in lines if l.startswith("OUTCOME")]
                ok = sum(1 for l in out if " class paper " in l)
                for l in out:
                    detail.append(f"{fig}:{field(l, 'pieces_after_impact')}>{field(l, 'pieces_before_landing')}>{field(l, 'pieces_end')}/{field(l, 'broken').split('_of_')[0]}"
                                  + ("" if " class paper " in l else "x"))
            if a.verbose:
                print("\n".join(lines), flush=True)
            res[fig] = f"{ok}/{len(out)}"
        print("SCAN " + " ".join(f"fig{f} {res[f]}" for f in figs) + f" | {s} | " + " ".join(detail),
              flush=True)


if __name__ == "__main__":
    main()

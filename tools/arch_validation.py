#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
"""The dry arch of inputs/validation_arch.in: one run, its hinges, and the bisection for the
thinnest arch that stands (doc/validation_arch.md).

  tools/arch_validation.py run --n 11 --t 0.12 [--keep DIR] [--picture PNG] [-- -var name value ...]
      one run: its ARCH line, then the hinges (HINGE lines) found in its record; --picture: the
      arch as built and at the hinges' frame, the hinges marked (matplotlib)
  tools/arch_validation.py bisect --n 11 [--lo 0.08 --hi 0.14 --tol 0.001] [-- -var ...]
      the thinnest t/R that stands, by bisection: one BISECT line per run, then
      THRESHOLD n N stands T falls T'
  tools/arch_validation.py beam [--peak 1.0] [--np 2] [--picture PNG] [-- -var ...]
      the cemented beam of inputs/validation_beam.in in three-point bending: where its first
      cement bond broke and at what load, against beam theory (BEAMCHECK line)
(after: source build/lammps.env; from the repository root or anywhere: the scene is found
next to this script.)

The hinges: from the record (arch.dump), the first frame at which the keystone has sunk by
--at (0.2) of the thickness, or the last; at each joint, how far its intrados and its extrados
masses have moved apart since the start. A joint that opened by at least a quarter of the widest
opening is a hinge, on the side that stayed closed: a joint open at its intrados turns about its
extrados. The springings are the voussoirs' contact with the ground: a foot whose intrados rose
turns about its extrados.

Pure Python (no numpy).
"""
import argparse
import math
import os
import shutil
import subprocess
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENE = os.path.join(REPO, "inputs", "validation_arch.in")
BEAM = os.path.join(REPO, "inputs", "validation_beam.in")


def run(n, t, extra, keep=None):
    """Runs the scene; returns (its ARCH line as a dict, its out folder)."""
    lmp = os.environ.get("LMP")
    if not lmp:
        raise SystemExit("arch_validation.py: $LMP is not set (source build/lammps.env first)")
    out = os.path.abspath(keep) if keep else tempfile.mkdtemp(prefix="arch_")
    os.makedirs(out, exist_ok=True)
    cmd = [lmp, "-in", SCENE, "-screen", "none", "-var", "n", str(n), "-var", "t_over_R", "%.6f" % t,
           "-var", "out", out] + extra
    p = subprocess.run(cmd, cwd=out, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    log = os.path.join(out, "log.lammps")
    text = open(log).read() if os.path.exists(log) else p.stdout
    for line in text.splitlines():
        if line.startswith("ARCH "):
            w = line.split()
            return dict(zip(w[1::2], w[2::2])), out
    raise SystemExit("arch_validation.py: no ARCH line from %s:\n%s" % (" ".join(cmd), text[-3000:]))


def beam_picture(out, lines, k, first, res, png, scale=10.0):
    """The beam as built (grey) and at its first break (blue, displacements times scale), the
    first broken bond's middle in red, the supports and the load."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    x0 = {}
    for line in lines[k + 2:]:
        w = line.split("#")[0].split()
        if not w:
            break
        x0[int(w[0])] = (float(w[3]), float(w[5]))
    end = {}
    with open(os.path.join(out, "end.dump")) as f:
        rows = f.read().split("\n")
    for line in rows[9:]:
        w = line.split()
        if len(w) == 3:
            end[int(w[0])] = (float(w[1]), float(w[2]))
    fig, ax = plt.subplots(figsize=(8, 2.8))
    ax.plot([p[0] for p in x0.values()], [p[1] for p in x0.values()], ".", color="0.75", ms=4)
    shown = [(x0[i][0] + scale * (end[i][0] - x0[i][0]), x0[i][1] + scale * (end[i][1] - x0[i][1]))
             for i in end if i in x0]
    ax.plot([p[0] for p in shown], [p[1] for p in shown], ".", color="tab:blue", ms=4)
    i, j = int(first["id1"]), int(first["id2"])
    bx = 0.5 * (x0[i][0] + x0[j][0]) + scale * (0.5 * (end[i][0] + end[j][0]) - 0.5 * (x0[i][0] + x0[j][0]))
    bz = 0.5 * (x0[i][1] + x0[j][1]) + scale * (0.5 * (end[i][1] + end[j][1]) - 0.5 * (x0[i][1] + x0[j][1]))
    ax.plot(bx, bz, "o", mfc="none", mec="tab:red", ms=12, mew=2)
    xs = [p[0] for p in x0.values()]
    ax.plot([min(xs), max(xs)], [res["bottom_z_m"] - 0.004] * 2, "^", color="k", ms=9)
    ax.annotate("", xy=(res["mid_x_m"], res["top_z_m"] + 0.002), xytext=(res["mid_x_m"], res["top_z_m"] + 0.03),
                arrowprops=dict(arrowstyle="->", lw=2))
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("z (m)")
    ax.set_title("first break at %.3f N: built (grey), at the break (blue, displacements x %g), the bond (red)"
                 % (res["load_N"], scale), fontsize=9)
    fig.tight_layout()
    fig.savefig(png, dpi=110)


def beam(extra, peak, keep=None, nprocs=1, picture=None):
    """Runs the beam; returns its BEAM line (dict), its first break (dict) and beam theory's
    load at which the extreme layer of the mid-span joint reaches the cement's peak pull."""
    lmp = os.environ.get("LMP")
    if not lmp:
        raise SystemExit("arch_validation.py: $LMP is not set (source build/lammps.env first)")
    out = os.path.abspath(keep) if keep else tempfile.mkdtemp(prefix="beam_")
    os.makedirs(out, exist_ok=True)
    cmd = ([] if nprocs == 1 else ["mpirun", "-np", str(nprocs)]) + [lmp, "-in", BEAM, "-screen", "none",
                                                                       "-var", "out", out] + extra
    subprocess.run(cmd, cwd=out, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    text = open(os.path.join(out, "log.lammps")).read()
    res = None
    for line in text.splitlines():
        if line.startswith("BEAM "):
            w = line.split()
            res = {k: float(v) for k, v in zip(w[1::2], w[2::2])}
    if res is None:
        raise SystemExit("arch_validation.py: no BEAM line from %s:\n%s" % (" ".join(cmd), text[-3000:]))
    first = None
    with open(os.path.join(out, "breaks.dump")) as f:
        for line in f:
            w = line.split()
            if len(w) == 8 and not line.startswith("ITEM"):
                row = dict(zip(("step", "time", "id1", "id2", "x", "y", "z", "zone"), map(float, w)))
                # the earliest; of those at the same step, the lowest atom ID (rank-independent)
                if first is None or (row["time"], row["id1"]) < (first["time"], first["id1"]):
                    first = row
    # the section of the mid-span joint: cz + 1 layers of cy + 1 facing bonds each, a' apart; in
    # its elastic state (stop and cohesion slopes equal, plane sections) a layer at d from the
    # middle pulls F d / d_max, so M = (cy + 1) F sum(d^2) / d_max: the lever arm sum(d^2) / d_max
    get = lambda name, default: next((float(extra[i + 2]) for i in range(len(extra) - 2)
                                      if extra[i] == "-var" and extra[i + 1] == name), default)
    cy, cz = int(get("cy", 1)), int(get("cz", 3))
    a = (res["top_z_m"] - res["bottom_z_m"]) / cz
    d = [(k - 0.5 * cz) * a for k in range(cz + 1)]
    lever = sum(v * v for v in d) / max(d)
    m_peak = (cy + 1) * peak * lever
    p_pred = 4.0 * m_peak / res["span_m"]
    rate = get("rate", 2.0)
    # the layer of the first broken bond's masses, from their built heights (data file)
    layer = None
    if first:
        z = {}
        with open(os.path.join(out, "beam.data")) as f:
            lines = f.read().split("\n")
        k = next(i for i, line in enumerate(lines) if line.startswith("Atoms"))
        for line in lines[k + 2:]:
            w = line.split("#")[0].split()
            if not w:
                break
            z[int(w[0])] = float(w[5])
        layer = [round((z[int(first[i])] - res["bottom_z_m"]) / a) for i in ("id1", "id2")]
        if picture:
            beam_picture(out, lines, k, first, res, picture)
    if not keep:
        shutil.rmtree(out, ignore_errors=True)
    return res, first, {"layer": layer, "layers": cz + 1, "spacing": a, "lever": lever, "m_peak": m_peak, "p_pred": p_pred,
                        "p_first": rate * first["time"] if first else float("nan")}


def read_dump(path):
    """Frames of arch.dump: list of (step, {id: (mol, x, z)})."""
    frames = []
    with open(path) as f:
        lines = f.read().split("\n")
    k = 0
    while k < len(lines):
        if lines[k].startswith("ITEM: TIMESTEP"):
            step = int(lines[k + 1])
            natoms = int(lines[k + 3])
            rows = {}
            for line in lines[k + 9:k + 9 + natoms]:
                i, mol, x, z = line.split()
                rows[int(i)] = (int(mol), float(x), float(z))
            frames.append((step, rows))
            k += 9 + natoms
        else:
            k += 1
    return frames


def hinges(out, n, at=0.2):
    """The hinges of the run in out: list of (angle from the crown in degrees, negative on the
    left, 'intrados' or 'extrados'), and the frame's keystone drop over the thickness."""
    frames = read_dump(os.path.join(out, "arch.dump"))
    first = frames[0][1]
    radius = {i: math.hypot(x, z) for i, (m, x, z) in first.items()}
    ri, ro = min(radius.values()), max(radius.values())
    t = ro - ri
    key = (n + 1) // 2
    kz0 = sum(z for m, x, z in first.values() if m == key)
    nk = sum(1 for m, x, z in first.values() if m == key)
    frame = frames[-1][1]
    drop = 0.0
    for _, rows in frames:
        drop = (kz0 - sum(z for m, x, z in rows.values() if m == key)) / nk
        frame = rows
        if drop >= at * t:
            break
    deg = 180.0 / n
    # the facing masses of each joint at the intrados and at the extrados (the same radius on
    # both sides of the joint)
    by_mol = {}
    for i, (m, x, z) in first.items():
        by_mol.setdefault(m, []).append(i)
    tol = 1e-3 * t
    openings = []
    for j in range(1, n):
        pairs = {"intrados": [], "extrados": []}
        for a in by_mol[j]:
            for b in by_mol[j + 1]:
                d = math.hypot(first[a][1] - first[b][1], first[a][2] - first[b][2])
                if d < 0.25 * t:
                    side = "intrados" if radius[a] < ri + tol else ("extrados" if radius[a] > ro - tol else None)
                    if side:
                        pairs[side].append((a, b, d))
        op = {}
        for side, ps in pairs.items():
            moved = [math.hypot(frame[a][1] - frame[b][1], frame[a][2] - frame[b][2]) - d for a, b, d in ps]
            op[side] = sum(moved) / len(moved) if moved else 0.0
        openings.append((-90.0 + j * deg, op))
    # the springings: the rise of each foot's intrados and extrados masses off the ground
    z0 = min(z for m, x, z in first.values())
    for m, sign in ((1, -1), (n, 1)):
        low = [i for i in by_mol[m] if first[i][2] < z0 + tol]
        inner = [i for i in low if radius[i] < ri + tol]
        outer = [i for i in low if radius[i] > ro - tol]
        rise = lambda ids: sum(frame[i][2] - first[i][2] for i in ids) / max(1, len(ids))
        openings.append((sign * 90.0, {"intrados": rise(inner), "extrados": rise(outer)}))
    widest = max(max(op.values()) for _, op in openings)
    found = []
    for ang, op in sorted(openings):
        side_open = max(op, key=op.get)
        if op[side_open] >= 0.25 * widest and widest > 0:
            found.append((ang, "extrados" if side_open == "intrados" else "intrados", op[side_open]))
    return found, drop / t, frame


def picture(out, n, found, frame, png):
    """The arch as built (grey) and at the frame of the hinges (blue), the hinges in red."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    first = read_dump(os.path.join(out, "arch.dump"))[0][1]
    radius = {i: math.hypot(x, z) for i, (m, x, z) in first.items()}
    ri, ro = min(radius.values()), max(radius.values())
    fig, ax = plt.subplots(figsize=(7, 4))
    for rows, colour in ((first, "0.75"), (frame, "tab:blue")):
        for m in range(1, n + 1):
            pts = [(x, z) for i, (mm, x, z) in rows.items() if mm == m]
            ax.plot([p[0] for p in pts], [p[1] for p in pts], ".", color=colour, ms=3)
    for ang, side, _ in found:
        r = ri if side == "intrados" else ro
        a = math.radians(ang)
        ax.plot(r * math.sin(a), r * math.cos(a), "o", mfc="none", mec="tab:red", ms=12, mew=2)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("z (m)")
    ax.set_title("%d voussoirs: built (grey), collapsing (blue), hinges (red)" % n)
    fig.tight_layout()
    fig.savefig(png, dpi=110)


def main():
    argv = sys.argv[1:]
    extra = []
    if "--" in argv:
        extra = argv[argv.index("--") + 1:]
        argv = argv[:argv.index("--")]
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("what", choices=["run", "bisect", "beam"])
    ap.add_argument("--peak", type=float, default=1.0, help="beam: the cement's peak pull per bond (N)")
    ap.add_argument("--np", type=int, default=1, help="beam: MPI ranks (mpirun -np)")
    ap.add_argument("--n", type=int, default=11)
    ap.add_argument("--t", type=float, default=0.12, help="t/R of the run")
    ap.add_argument("--lo", type=float, default=0.08, help="bisection: a t/R that falls")
    ap.add_argument("--hi", type=float, default=0.14, help="bisection: a t/R that stands")
    ap.add_argument("--tol", type=float, default=0.001, help="bisection: width of the final bracket")
    ap.add_argument("--at", type=float, default=0.2, help="hinges: keystone drop / t of the frame")
    ap.add_argument("--keep", help="run: the out folder (kept)")
    ap.add_argument("--picture", help="run: write the collapse and its hinges to this PNG; beam: the beam "
                                      "at its first break")
    a = ap.parse_args(argv)
    if a.what == "run":
        res, out = run(a.n, a.t, extra, a.keep)
        print("ARCH " + " ".join("%s %s" % kv for kv in res.items()))
        if res["outcome"] != "stands" and os.path.exists(os.path.join(out, "arch.dump")):
            found, f, frame = hinges(out, a.n, a.at)
            if a.picture:
                picture(out, a.n, found, frame, a.picture)
            for ang, side, op in found:
                print("HINGE angle_deg %.2f side %s opening_m %.3e at_drop_over_t %.3f" % (ang, side, op, f))
        if not a.keep:
            shutil.rmtree(out, ignore_errors=True)
        return
    if a.what == "beam":
        res, first, th = beam(extra, a.peak, a.keep, a.np, a.picture)
        if first is None:
            raise SystemExit("arch_validation.py: the beam did not break (raise -var t_max)")
        print("BEAMCHECK span_m %.5f layers %d spacing_m %.5f lever_arm_m %.5f predicted_load_N %.4f "
              "first_break_load_N %.4f ratio %.4f break_x_from_mid_m %.5f break_layers %d %d zone %d"
              % (res["span_m"], th["layers"], th["spacing"], th["lever"], th["p_pred"], th["p_first"],
                 th["p_first"] / th["p_pred"], first["x"] - res["mid_x_m"], th["layer"][0], th["layer"][1],
                 first["zone"]))
        return
    lo, hi = a.lo, a.hi
    for t, want in ((lo, False), (hi, True)):
        res, out = run(a.n, t, extra)
        shutil.rmtree(out, ignore_errors=True)
        print("BISECT n %d t_over_R %s outcome %s crown_drop_over_t %s" % (a.n, res["t_over_R"], res["outcome"],
                                                                         res["crown_drop_over_t"]), flush=True)
        if (res["outcome"] == "stands") != want:
            raise SystemExit("arch_validation.py: t/R %g does not %s: widen --lo/--hi" % (t, "stand" if want else "fall"))
    while hi - lo > a.tol:
        mid = 0.5 * (lo + hi)
        res, out = run(a.n, mid, extra)
        shutil.rmtree(out, ignore_errors=True)
        print("BISECT n %d t_over_R %s outcome %s crown_drop_over_t %s" % (a.n, res["t_over_R"], res["outcome"],
                                                                         res["crown_drop_over_t"]), flush=True)
        if res["outcome"] == "stands":
            hi = mid
        else:
            lo = mid
    print("THRESHOLD n %d stands %.4f falls %.4f" % (a.n, hi, lo))


if __name__ == "__main__":
    main()

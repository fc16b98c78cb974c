#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
"""The outcome of a paper scene, as the paper tells it (Luciani & Godard 1997, section 6).

Classifies one run of a column (Figures 12, 13) or a wall (Figures 14, 15) from the record the
scene scripts write with ``-var track SECONDS`` (``track.dump``: every mass's atom and fragment
every SECONDS; the ``TRACK`` line of ``log.lammps``: the ground, the start of the strike, the
impactor's reach), and runs an ensemble of perturbed strikes (``-var member 1..5``) to give the
fraction of it that shows the paper's outcome. The classes and their thresholds are explained in
doc/scenes.md, "The figures' outcomes"; here they are the functions ``classify_*``.

  tools/scene_outcome.py classify DIR --figure 12        one run's outcome (DIR: the scene's out)
  tools/scene_outcome.py ensemble 12 [--np 2] [--dt-factor 0.5] [--members 1,2,3,4,5]
                         [--keep DIR] [-- -var name value ...]
      runs $LMP -in inputs/fig12.in (fig14_hexa_wall.in, fig15_lego_wall.in) once per member
      and prints one OUTCOME line each, then ENSEMBLE figure 12 paper K of N.
  (after: source build/lammps.env; from the repository root)

Pure Python (no numpy): the scene's whole record is a few MB.
"""
import argparse
import math
import os
import shlex
import subprocess
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCRIPTS = {12: "inputs/fig12.in", 13: "inputs/fig13.in", 14: "inputs/fig14_hexa_wall.in",
           15: "inputs/fig15_lego_wall.in"}
# thresholds of the classes (doc/scenes.md, "The figures' outcomes")
AFTER_IMPACT_S = 0.1      # Figures 12, 13: the parts "at the impact" = 0.1 s after the contact
TOUCH_M = 0.002           # a mass touches the ground closer than this above the plane
STOP_M_S = 0.05           # an atom has stopped below this centre-of-mass speed
SHORT_STOP_S = 0.5        # Figure 15: "stop quickly": within this time of touching the ground
HOLD_S = 0.05             # Figure 15: and stay stopped this long at least before the record ends
TURN_DEG = 10.0           # Figure 15: an atom "turns" by more than this between touch and stop
SLIDE_M = 0.05            # Figure 14: the wall slides (centre of mass, along the flight)
YAW_DEG = 10.0            # Figure 14: and turns about the vertical
STANDING = 0.8            # Figure 14: its top row ends at least this fraction of its height up
SEPARATE = 2.0 / 3.0      # Figure 15: this fraction of the upper atoms ends in separate blocks
SMALL_PIECE = 2           # Figure 15: a separate block: a piece of at most this many atoms


class Snapshot:
    """One dump snapshot: time, per atom (molecule) its masses' positions and its fragment."""

    def __init__(self, time, rows):
        self.time = time
        self.mol_pos = {}      # molecule ID -> list of (id, x, y, z) sorted by id
        self.mol_frag = {}     # molecule ID -> fragment ID (c_agg)
        self.impactor = []     # positions of the type-2 atom(s): the bob or the projectile
        for aid, mol, typ, x, y, z, agg in rows:
            if typ == 2:
                self.impactor.append((x, y, z))
                continue
            self.mol_pos.setdefault(mol, []).append((aid, x, y, z))
            self.mol_frag.setdefault(mol, agg)
        for v in self.mol_pos.values():
            v.sort()

    def pieces(self):
        """The fragments as sets of molecule IDs."""
        by = {}
        for mol, frag in self.mol_frag.items():
            by.setdefault(frag, set()).add(mol)
        return list(by.values())

    def com(self, mols):
        pts = [p for m in mols for p in self.mol_pos[m]]
        n = len(pts)
        return tuple(sum(p[k] for p in pts) / n for k in (1, 2, 3))

    def zmin(self, mols=None):
        mols = self.mol_pos.keys() if mols is None else mols
        return min(p[3] for m in mols for p in self.mol_pos[m])


def read_track(path):
    if not os.path.exists(path):
        raise SystemExit(f"scene_outcome: {path} not found (run the scene with -var track 0.01)")
    snaps = []
    with open(path) as f:
        lines = f.read().split("\n")
    i, n = 0, len(lines)
    time = None
    while i < n:
        line = lines[i]
        if line.strip() == "ITEM: TIME":
            time = float(lines[i + 1]); i += 2
        elif line.startswith("ITEM: NUMBER OF ATOMS"):
            natoms = int(lines[i + 1]); i += 2
        elif line.startswith("ITEM: ATOMS"):
            cols = line.split()[2:]
            want = [cols.index(c) for c in ("id", "mol", "type", "x", "y", "z", "c_agg")]
            rows = []
            for row in lines[i + 1:i + 1 + natoms]:
                w = row.split()
                v = [w[k] for k in want]
                rows.append((int(v[0]), int(v[1]), int(v[2]), float(v[3]), float(v[4]),
                             float(v[5]), int(float(v[6]))))
            snaps.append(Snapshot(time, rows))
            i += 1 + natoms
        else:
            i += 1
    if not snaps:
        raise SystemExit(f"scene_outcome: no snapshot in {path} (run the scene with -var track 0.01)")
    return snaps


def read_meta(logpath):
    if not os.path.exists(logpath):
        raise SystemExit(f"scene_outcome: {logpath} not found (the scene's out folder, run with -var track 0.01)")
    meta = None
    with open(logpath) as f:
        for line in f:
            if line.startswith("TRACK "):
                w = line.split()
                meta = dict(zip(w[1::2], w[2::2]))
            if line.startswith("SUMMARY "):
                w = line.split()
                meta["summary"] = line.strip()
                if "broken_bonds" in w:
                    k = w.index("broken_bonds")
                    meta["broken"], meta["bonds"] = int(w[k + 1]), int(w[k + 3])
    if meta is None:
        raise SystemExit(f"scene_outcome: no TRACK line in {logpath} (run the scene with -var track 0.01)")
    for key in ("ground_z", "t0_s", "reach_m"):
        meta[key] = float(meta[key])
    for key in ("atoms", "bottom_atoms", "columns"):
        meta[key] = int(meta[key])
    return meta


def impact_time(snaps, reach):
    """The first snapshot time at which the impactor is within its bumper's reach of a mass."""
    for s in snaps:
        for (bx, by, bz) in s.impactor:
            for pts in s.mol_pos.values():
                for (_, x, y, z) in pts:
                    if (x - bx) ** 2 + (y - by) ** 2 + (z - bz) ** 2 < reach * reach:
                        return s.time
    return None


def at(snaps, t):
    """The first snapshot at or after time t (the last one if none)."""
    for s in snaps:
        if s.time >= t - 1e-9:
            return s
    return snaps[-1]


def frame(pts):
    """An orthonormal frame carried by an atom's masses: its first, middle and last mass."""
    a, b, c = pts[0][1:], pts[len(pts) // 2][1:], pts[-1][1:]
    u = [c[k] - a[k] for k in range(3)]
    v = [b[k] - a[k] for k in range(3)]
    nu = math.sqrt(sum(x * x for x in u))
    u = [x / nu for x in u]
    d = sum(u[k] * v[k] for k in range(3))
    v = [v[k] - d * u[k] for k in range(3)]
    nv = math.sqrt(sum(x * x for x in v))
    v = [x / nv for x in v]
    w = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    return (u, v, w)


def turn_deg(pts0, pts1):
    """The angle of the rotation that takes an atom's frame at one time to another (degrees)."""
    f0, f1 = frame(pts0), frame(pts1)
    # R = F1 F0^T: trace = sum_k f1[k] . f0[k]
    tr = sum(sum(f1[k][i] * f0[k][i] for i in range(3)) for k in range(3))
    return math.degrees(math.acos(max(-1.0, min(1.0, 0.5 * (tr - 1.0)))))


def sizes(pieces):
    return sorted((len(p) for p in pieces), reverse=True)


def classify_column(fig, snaps, meta):
    t0 = meta["t0_s"]
    timp = impact_time(snaps, meta["reach_m"])
    out = {"t_impact_s": None if timp is None else round(timp - t0, 4)}
    if timp is None:
        return False, out, "the bob never reached the column"
    tland = None
    for s in snaps:
        if s.time > timp and s.zmin() < meta["ground_z"] + TOUCH_M:
            tland = s.time
            break
    before = [s for s in snaps if tland is None or s.time < tland][-1]
    # the parts the impact made: AFTER_IMPACT_S after it, or just before the landing if the
    # column lands sooner (a landing's splits are not the impact's)
    s_imp = at(snaps, timp + AFTER_IMPACT_S)
    if tland is not None and s_imp.time >= tland:
        s_imp = before
    end = snaps[-1]
    out["t_landing_s"] = None if tland is None else round(tland - t0, 4)
    out["pieces_after_impact"] = sizes(s_imp.pieces())
    out["pieces_before_landing"] = sizes(before.pieces())
    out["pieces_end"] = sizes(end.pieces())
    n_imp, n_bef, n_end = len(s_imp.pieces()), len(before.pieces()), len(end.pieces())
    if fig == 12:
        # "breaks into 3 parts from the impact, and each part stays whole on contact with the ground"
        if n_imp != 3:
            return False, out, f"{n_imp} parts {AFTER_IMPACT_S} s after the impact, not 3"
        if n_end != n_imp:
            return False, out, f"the parts split later ({n_imp} -> {n_end})"
        return True, out, "3 parts at the impact, each whole after the landing"
    # Figure 13: "the initial shock detaches one of the elements of the column, which breaks into
    # 3 parts; on contact with the ground some parts separate into smaller elements while others
    # stay whole"
    single_imp = sizes(s_imp.pieces())[-1] == 1
    if not (2 <= n_imp <= 4 and single_imp):
        return False, out, f"after the impact {sizes(s_imp.pieces())}: not 2-4 parts with one single atom"
    if tland is None:
        return False, out, "never landed"
    if n_end <= n_bef:
        return False, out, f"no part separated at the landing ({n_bef} -> {n_end})"
    e = sizes(end.pieces())
    if not (e[0] >= 2 and e[-1] == 1):
        return False, out, f"after the landing {e}: not a mix of whole parts and single atoms"
    return True, out, "one atom detached, 3 parts; at the landing some split, some stay whole"


def classify_wall(fig, snaps, meta):
    t0, gz = meta["t0_s"], meta["ground_z"]
    cols, natoms, nbound = meta["columns"], meta["atoms"], meta["bottom_atoms"]
    first, end = snaps[0], snaps[-1]
    mols = sorted(first.mol_pos)
    out = {}
    if fig == 14:
        c0, c1 = first.com(mols), end.com(mols)
        left = [m for m in mols if (m - 1) % cols == 0]
        right = [m for m in mols if (m - 1) % cols == cols - 1]
        top = [m for m in mols if (m - 1) // cols == (natoms - 1) // cols]

        def yaw(s):
            a, b = s.com(left), s.com(right)
            return math.atan2(b[1] - a[1], b[0] - a[0])
        slide = c1[1] - c0[1]
        dyaw = math.degrees(yaw(end) - yaw(first))
        h0, h1 = first.com(top)[2] - gz, end.com(top)[2] - gz
        out.update(slide_m=round(slide, 4), yaw_deg=round(dyaw, 2), top_height=round(h1 / h0, 3),
                   pieces_end=sizes(end.pieces()))
        if slide < SLIDE_M:
            return False, out, f"slid {slide:.3f} m < {SLIDE_M}"
        if abs(dyaw) < YAW_DEG:
            return False, out, f"turned {dyaw:.1f} deg < {YAW_DEG}"
        if h1 < STANDING * h0:
            return False, out, f"fell: its top row at {h1 / h0:.2f} of its height"
        return True, out, "slides and turns, and stands"
    # Figure 15: the upper rows come apart into separate blocks that stop soon after touching the
    # ground and turn as they touch it
    upper = [m for m in mols if m > nbound]
    bound = set(m for m in mols if m <= nbound)
    sep = []
    for p in end.pieces():
        if not (p & bound) and len(p) <= SMALL_PIECE:
            sep += [m for m in p if m > nbound]
    frac = len(sep) / max(1, len(upper))
    stops, turns, late, unjudged = [], [], 0, 0
    for m in sorted(sep):
        tt = None
        for s in snaps:
            if s.time > snaps[0].time and s.zmin([m]) < gz + TOUCH_M:
                tt = s
                break
        if tt is None:
            continue
        # a block that touched the ground less than SHORT_STOP_S + HOLD_S before the record ends
        # cannot be seen to stop within SHORT_STOP_S and stay stopped: not judged (its class would
        # hang on its speed at the last snapshot or two)
        if tt.time > end.time - (SHORT_STOP_S + HOLD_S) + 1e-9:
            unjudged += 1
            continue
        # the centre-of-mass speed of the atom from snapshot to snapshot (speed[j]: from j-1 to
        # j); it has stopped at the snapshot after its last speed >= STOP_M_S (from its touch on)
        idx = snaps.index(tt)
        coms = [s.com([m]) for s in snaps]
        speed = [0.0] + [math.dist(coms[j - 1], coms[j]) / (snaps[j].time - snaps[j - 1].time)
                         for j in range(1, len(snaps))]
        k0 = max(1, idx)
        fast = [j for j in range(k0, len(snaps)) if speed[j] >= STOP_M_S]
        k = fast[-1] + 1 if fast else k0
        tstop = snaps[k] if k < len(snaps) else None
        if tstop is None:
            late += 1
            continue
        stops.append(tstop.time - tt.time)
        turns.append(turn_deg(snaps[max(0, idx - 1)].mol_pos[m], tstop.mol_pos[m]))
    med = lambda v: sorted(v)[len(v) // 2] if v else None
    out.update(separate=f"{len(sep)} of {len(upper)}", touched=len(stops) + late,
               stop_s_median=None if not stops else round(med(stops), 3),
               stopped_within=f"{sum(1 for x in stops if x <= SHORT_STOP_S)} of {len(stops) + late}",
               turn_deg_median=None if not turns else round(med(turns), 1),
               touched_late=unjudged, pieces_end=sizes(end.pieces()))
    if frac < SEPARATE:
        return False, out, f"{len(sep)} of {len(upper)} upper atoms in separate blocks, < {SEPARATE:.2f}"
    if not stops or sum(1 for x in stops if x <= SHORT_STOP_S) < 0.8 * (len(stops) + late):
        return False, out, f"fewer than 80 % of the blocks that touched the ground stopped within {SHORT_STOP_S} s"
    if med(turns) < TURN_DEG:
        return False, out, f"the blocks turned {med(turns):.1f} deg (median) < {TURN_DEG}"
    return True, out, "separate blocks that stop soon after touching the ground and turn"


def classify(outdir, fig):
    meta = read_meta(os.path.join(outdir, "log.lammps"))
    snaps = read_track(os.path.join(outdir, "track.dump"))
    if fig in (12, 13):
        ok, feats, why = classify_column(fig, snaps, meta)
    elif fig in (14, 15):
        ok, feats, why = classify_wall(fig, snaps, meta)
    else:
        raise SystemExit(f"scene_outcome: figure must be 12, 13, 14 or 15, not {fig}")
    if "broken" in meta:
        feats["broken"] = f"{meta['broken']} of {meta['bonds']}"
    return ok, feats, why, meta


def fmt(v):
    if isinstance(v, list):     # piece sizes in atoms: "3:2+2+1" = 3 pieces of 2, 2 and 1 atoms
        return f"{len(v)}:" + "+".join(str(x) for x in v)
    return str(v).replace(" ", "_")


def outcome_line(fig, member, ok, feats, why):
    f = " ".join(f"{k} {fmt(v)}" for k, v in feats.items())
    return f"OUTCOME figure {fig} member {member} class {'paper' if ok else 'other'} {f} why {why.replace(' ', '_')}"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    c = sub.add_parser("classify", help="one run's outcome")
    c.add_argument("dir")
    c.add_argument("--figure", type=int, required=True)
    e = sub.add_parser("ensemble", help="run and classify an ensemble of perturbed strikes")
    e.add_argument("figure", type=int)
    e.add_argument("--np", type=int, default=1, help="MPI ranks (mpirun -np)")
    e.add_argument("--dt-factor", type=float, default=1.0, help="the scene's timestep times this")
    e.add_argument("--members", default="1,2,3,4,5")
    e.add_argument("--track", type=float, default=0.01, help="time between snapshots (s)")
    e.add_argument("--keep", help="write the runs here (default: a temporary folder, removed)")
    e.add_argument("--need", type=int, default=0, help="exit 1 unless at least this many show the paper's outcome")
    argv = sys.argv[1:]
    extra = argv[argv.index("--") + 1:] if "--" in argv else []
    argv = argv[:argv.index("--")] if "--" in argv else argv
    a = ap.parse_args(argv)
    if a.cmd == "classify":
        ok, feats, why, meta = classify(a.dir, a.figure)
        print(outcome_line(a.figure, meta.get("member", 0), ok, feats, why))
        return 0
    if a.figure not in SCRIPTS:
        ap.error(f"figure must be one of {sorted(SCRIPTS)}, not {a.figure}")
    lmp = os.environ.get("LMP")
    if not lmp:
        ap.error("LMP is not set: source build/lammps.env first")
    try:
        members = [int(m) for m in a.members.split(",")]
    except ValueError:
        ap.error(f"--members must be integers >= 0 separated by commas, not {a.members!r}")
    if min(members) < 0 or a.np < 1 or not a.dt_factor > 0 or not a.track > 0:
        ap.error("--members must be >= 0, --np >= 1, --dt-factor > 0 and --track > 0")
    base = a.keep or tempfile.mkdtemp(prefix=f"fig{a.figure}_ensemble_")
    npaper = 0
    for m in members:
        out = os.path.join(base, f"member{m}")
        cmd = [lmp, "-in", os.path.join(REPO, SCRIPTS[a.figure]), "-var", "inputs",
               os.path.join(REPO, "inputs"), "-var", "frames", "0", "-var", "track", str(a.track),
               "-var", "member", str(m), "-var", "out", out, "-screen", "none", "-log", "none"]
        if a.dt_factor != 1.0:
            cmd += ["-var", "dt_factor", str(a.dt_factor)]
        cmd += extra
        if a.np > 1:
            cmd = ["mpirun", "-np", str(a.np)] + (["--oversubscribe"] if a.np > 2 else []) + cmd
        # from the repository root (the scripts find their includes, builder and plotter
        # from any folder: inputs/scene_paths.in)
        r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, cwd=REPO)
        if r.returncode != 0:
            err = [l for l in open(os.path.join(out, "log.lammps")).read().splitlines()
                   if l.startswith("ERROR")] if os.path.exists(os.path.join(out, "log.lammps")) else []
            err = err[:1] or r.stderr.strip().splitlines()[-1:] or ["(no message)"]
            print(f"OUTCOME figure {a.figure} member {m} class stopped why {err[0]}")
            print("  command:", " ".join(shlex.quote(x) for x in cmd), file=sys.stderr)
            continue
        ok, feats, why, meta = classify(out, a.figure)
        npaper += ok
        print(outcome_line(a.figure, m, ok, feats, why), flush=True)
    print(f"ENSEMBLE figure {a.figure} paper {npaper} of {len(members)} np {a.np} dt_factor {a.dt_factor}"
          f" {' '.join(extra)}".rstrip())
    if not a.keep:
        subprocess.run(["rm", "-rf", base])
    return 1 if npaper < a.need else 0


if __name__ == "__main__":
    sys.exit(main())

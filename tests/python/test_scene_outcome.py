#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
"""tools/scene_outcome.py on made-up records whose outcome is known by construction.

Each case writes a track.dump and a log.lammps with a TRACK line as the scene scripts do: atoms of
4 masses (a tetrahedron, so that an atom's frame and its turn are defined), an impactor that
reaches them at a known time, fragments that split at known times, and checks the class and the
reason the classifier gives. Run: python3 tests/python/test_scene_outcome.py (exit 0 = pass).
"""
import math
import os
import subprocess
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TOOL = os.path.join(REPO, "tools", "scene_outcome.py")
TETRA = [(0.0, 0.0, 0.0), (0.02, 0.0, 0.0), (0.0, 0.02, 0.0), (0.0, 0.0, 0.02)]


def rot_z(p, deg):
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    return (c * p[0] - s * p[1], s * p[0] + c * p[1], p[2])


def write_case(d, kind, snaps, ground_z=0.0, atoms=5, bound=0, columns=1, reach=0.03):
    """snaps: list of (time, [(mol, centre, yaw_deg, fragment)], impactor position)."""
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "log.lammps"), "w") as f:
        f.write(f"TRACK scene test kind {kind} ground_z {ground_z} t0_s 1.0 reach_m {reach} atoms {atoms}"
                f" bottom_atoms {bound} columns {columns} dt_s 1e-4 member 0\n")
        f.write("SUMMARY scene test broken_bonds 7 of 10 fragments 3\n")
    with open(os.path.join(d, "track.dump"), "w") as f:
        for step, (t, mols, imp) in enumerate(snaps):
            rows = []
            aid = 1
            for mol, c, yaw, frag in mols:
                for p in TETRA:
                    q = rot_z(p, yaw)
                    rows.append(f"{aid} {mol} 1 {c[0] + q[0]:.7g} {c[1] + q[1]:.7g} {c[2] + q[2]:.7g} {frag}")
                    aid += 1
            rows.append(f"{aid} 0 2 {imp[0]:.7g} {imp[1]:.7g} {imp[2]:.7g} 0")
            f.write(f"ITEM: TIME\n{t}\nITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n{len(rows)}\n")
            f.write("ITEM: BOX BOUNDS mm mm mm\n-1 1\n-1 1\n-1 1\nITEM: ATOMS id mol type x y z c_agg\n")
            f.write("\n".join(rows) + "\n")


def classify(d, fig):
    r = subprocess.run([sys.executable, TOOL, "classify", d, "--figure", str(fig)],
                       capture_output=True, text=True)
    if r.returncode != 0:
        raise AssertionError(f"classify failed: {r.stderr}")
    return r.stdout.strip()


def column_case(d, frags_of_time, land_t=1.5):
    """A column of 5 atoms stacked at x = 0, z = 0.1 + 0.03 k; the bob reaches it at t = 1.3 (0.3 s
    after the start); the column falls to the ground (z = 0) at land_t."""
    snaps = []
    for k in range(0, 81):
        t = 1.0 + 0.01 * k
        drop = 0.0 if t < 1.3 else min(0.1, 0.1 * (t - 1.3) / (land_t - 1.3))
        frags = frags_of_time(t)
        mols = [(m, (0.0, 0.0, 0.1 - drop + 0.03 * (m - 1)), 0.0, frags[m - 1]) for m in range(1, 6)]
        imp = (-0.5 + 0.5 * min(1.0, (t - 1.0) / 0.3) - 0.02, 0.0, 0.2)
        snaps.append((t, mols, imp))
    write_case(d, "column", snaps)


def main():
    fails = []

    def check(name, got, want_class, want_text):
        ok = f"class {want_class}" in got and want_text in got
        print(("ok   " if ok else "FAIL ") + name + ": " + got)
        if not ok:
            fails.append(name)

    base = tempfile.mkdtemp(prefix="scene_outcome_test_")
    # Figure 12: 3 parts 0.05 s after the impact, unchanged after the landing -> paper
    column_case(f"{base}/c12a", lambda t: [1, 1, 3, 3, 5] if t >= 1.35 else [1] * 5)
    check("fig12 three parts at the impact", classify(f"{base}/c12a", 12), "paper",
          "pieces_after_impact 3:2+2+1")
    # Figure 12: one piece until the landing, then 3 -> other (the split is not the impact's)
    column_case(f"{base}/c12b", lambda t: [1, 1, 3, 3, 5] if t >= 1.5 else [1] * 5)
    check("fig12 split at the landing", classify(f"{base}/c12b", 12), "other", "1_parts_0.1_s_after")
    # Figure 12: 3 parts at the impact, one of them splits at the landing -> other
    column_case(f"{base}/c12c", lambda t: ([1, 2, 3, 3, 5] if t >= 1.5 else [1, 1, 3, 3, 5]) if t >= 1.35
                else [1] * 5)
    check("fig12 a part splits later", classify(f"{base}/c12c", 12), "other", "split_later")
    # Figure 12: the column lands 0.05 s after the impact, sooner than the 0.1 s: the parts of the
    # impact are those just before the landing (3), and the landing's split is a later split
    column_case(f"{base}/c12d", lambda t: ([1, 2, 3, 3, 5] if t >= 1.35 else [1, 1, 3, 3, 5]) if t >= 1.32
                else [1] * 5, land_t=1.35)
    check("fig12 early landing splits a part", classify(f"{base}/c12d", 12), "other",
          "pieces_after_impact 3:2+2+1")
    # Figure 13: one atom detached, 3 parts; at the landing a part splits, others stay -> paper
    column_case(f"{base}/c13a", lambda t: ([1, 1, 3, 4, 5] if t >= 1.5 else [1, 1, 3, 3, 5]) if t >= 1.35
                else [1] * 5)
    check("fig13 detached then a mix", classify(f"{base}/c13a", 13), "paper", "pieces_end 4:2+1+1+1")
    # Figure 13: every atom single at the end -> other (no whole part left)
    column_case(f"{base}/c13b", lambda t: ([1, 2, 3, 4, 5] if t >= 1.5 else [1, 1, 3, 3, 5]) if t >= 1.35
                else [1] * 5)
    check("fig13 single atoms only", classify(f"{base}/c13b", 13), "other", "not_a_mix")

    # Figure 14: a wall of 2 rows x 3 atoms; slides 0.1 m along y and turns 20 deg about z
    def wall14(d, topple):
        snaps = []
        for k in range(0, 61):
            t = 1.0 + 0.01 * k
            f = min(1.0, k / 40.0)
            mols = []
            for m in range(1, 7):
                col, row = (m - 1) % 3, (m - 1) // 3
                c = rot_z((0.05 * col - 0.05, 0.0, 0.0), 20.0 * f)
                z = 0.01 + 0.05 * row * (1.0 - (0.9 * f if topple else 0.0))
                mols.append((m, (c[0], c[1] + 0.1 * f, z), 20.0 * f, 1))
            snaps.append((t, mols, (0.0, -0.5, 0.05)))
        write_case(d, "wall", snaps, atoms=6, columns=3)
    wall14(f"{base}/w14a", False)
    check("fig14 slides, turns, stands", classify(f"{base}/w14a", 14), "paper", "slide_m 0.1")
    wall14(f"{base}/w14b", True)
    check("fig14 topples", classify(f"{base}/w14b", 14), "other", "fell")

    # Figure 15: bottom row of 3 bound atoms, 3 upper atoms that fall to the ground as single
    # blocks, turn 30 deg while they slide and stop 0.2 s after touching it (or never stop)
    # (late: the last of them touches at 1.6 instead, 0.4 s before the record ends, and is still
    # sliding at the end: it cannot be judged and does not count)
    def wall15(d, stop, late=False):
        snaps = []
        for k in range(0, 101):
            t = 1.0 + 0.01 * k
            mols = [(m, (0.05 * (m - 1), 0.0, 0.001), 0.0, 1) for m in range(1, 4)]
            for m in range(4, 7):
                t_touch = 1.6 if (late and m == 6) else 1.2
                if t < t_touch:
                    c, yaw = (0.05 * (m - 4), 0.0, 0.05), 0.0
                else:                                   # touches, slides 0.2 s (or on and on)
                    slides_on = not stop or (late and m == 6)
                    s = t - t_touch if slides_on else min(t, t_touch + 0.2) - t_touch
                    c, yaw = (0.05 * (m - 4), 0.3 + 0.5 * s, 0.001), 150.0 * s
                mols.append((m, c, yaw, m if t >= 1.1 else 1))
            snaps.append((t, mols, (0.0, -0.5, 0.05)))
        write_case(d, "wall", snaps, atoms=6, bound=3, columns=3)
    wall15(f"{base}/w15a", True)
    check("fig15 blocks stop and turn", classify(f"{base}/w15a", 15), "paper", "separate 3_of_3")
    wall15(f"{base}/w15b", False)
    check("fig15 blocks keep sliding", classify(f"{base}/w15b", 15), "other", "stopped_within 0_of_3")
    wall15(f"{base}/w15c", True, late=True)
    check("fig15 a block that lands at the end is not judged", classify(f"{base}/w15c", 15), "paper",
          "stopped_within 2_of_2 turn_deg_median 30.0 touched_late 1")
    subprocess.run(["rm", "-rf", base])
    if fails:
        print(f"{len(fails)} case(s) failed: {', '.join(fails)}")
        return 1
    print("all cases passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())

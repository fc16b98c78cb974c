#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
"""A cement scene driven from Python (README.md, "Python"): LAMMPS's own Python module with the
CEMENT plugin loaded from LAMMPS_PLUGIN_PATH, the break counts, the per-atom damage and the
fragments read back as numpy arrays over time, and a plot of them written to a file.

Run by ctest (python.test_python_scene) with the environment of build/lammps.env:
PYTHONPATH=<LAMMPS source>/python, LD_LIBRARY_PATH=<LAMMPS build> (liblammps.so),
LAMMPS_PLUGIN_PATH=<this build>. Usage: test_python_scene.py [OUTPUT_PNG]
"""
import os
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")    # no display
import matplotlib.pyplot as plt
from lammps import lammps, LMP_STYLE_GLOBAL, LMP_STYLE_ATOM, LMP_STYLE_LOCAL, \
    LMP_TYPE_SCALAR, LMP_TYPE_VECTOR, LMP_TYPE_ARRAY

# a 6 x 3 x 3 block of 1 kg masses 1 m apart, nearest neighbours cemented (instant set); its
# right half (x > 2.5 m) thrown to the right at 5 m/s: the 9 bonds across x = 2.5 m break, the
# block parts into two fragments of 27 kg
SCENE = """
units           si
atom_style      bond
atom_modify     map array
boundary        m m m
lattice         sc 1.0
region          box block -0.5 5.5 -0.5 2.5 -0.5 2.5
create_box      1 box bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 12
create_atoms    1 box
mass            1 1.0
special_bonds   lj 0 1 1
pair_style      zero 1.5
pair_coeff      * *
comm_modify     cutoff 2.5
bond_style      cement
bond_coeff      1 zones 500 500 500 set 0.1 0.02 widths relative
create_bonds    many all all 1 0.99 1.01
compute         nb all cement/breaks
compute         dmg all cement/damage/atom
compute         agg all aggregate/atom 1e-6
compute         frag all cement/fragments c_agg largest 4
thermo_style    custom step time c_nb c_frag
region          right block 2.6 INF INF INF INF INF
group           right region right
velocity        right set 5 0 0
fix             1 all nve
timestep        1e-3
"""


def main():
    png = sys.argv[1] if len(sys.argv) > 1 else "python_scene.png"
    lmp = lammps(cmdargs=["-nocite", "-log", "none", "-screen", "none"])
    try:
        # the plugin is there (LAMMPS_PLUGIN_PATH), its styles usable
        assert lmp.has_style("bond", "cement"), "bond_style cement missing: is LAMMPS_PLUGIN_PATH set?"
        lmp.commands_string(SCENE)

        times, breaks, fragments, largest = [], [], [], []
        for _ in range(20):
            lmp.command("run 10 post no")
            times.append(lmp.get_thermo("time"))
            breaks.append(lmp.numpy.extract_compute("nb", LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR))
            fragments.append(lmp.numpy.extract_compute("frag", LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR))
            largest.append(np.array(lmp.numpy.extract_compute("frag", LMP_STYLE_GLOBAL,
                                                              LMP_TYPE_VECTOR)))
        times, breaks, fragments = np.array(times), np.array(breaks), np.array(fragments)

        # the counts over time, as numpy arrays
        assert breaks[-1] == 9, breaks
        assert np.all(np.diff(breaks) >= 0), breaks
        assert fragments[0] >= 1 and fragments[-1] == 2, fragments
        np.testing.assert_array_equal(largest[-1], [27.0, 27.0, 0.0, 0.0])

        # per atom: the damage (broken bonds) of the atoms owned here, twice the breaks in all
        damage = lmp.numpy.extract_compute("dmg", LMP_STYLE_ATOM, LMP_TYPE_VECTOR)
        assert damage.shape == (lmp.extract_global("nlocal"),), damage.shape
        assert damage.sum() == 2 * breaks[-1], damage.sum()
        x = lmp.numpy.extract_atom("x")
        across = (x[:, 0] > 1.5) & (x[:, 0] < 2.5) | (x[:, 0] > 3.0) & (x[:, 0] < 4.0)
        assert np.all(damage[across] == 1) and np.all(damage[~across] == 0)

        # the fragments as a local array: ID, atoms, mass, one row per fragment
        rows = lmp.numpy.extract_compute("frag", LMP_STYLE_LOCAL, LMP_TYPE_ARRAY)
        assert rows.shape == (2, 3), rows.shape
        np.testing.assert_array_equal(rows[:, 1:], [[27, 27], [27, 27]])

        fig, ax = plt.subplots(figsize=(6, 3.5))
        ax.step(times, breaks, where="post", label="broken cement bonds")
        ax.step(times, fragments, where="post", label="fragments")
        ax.set_xlabel("time (s)")
        ax.set_ylabel("count")
        ax.legend()
        fig.tight_layout()
        fig.savefig(png, dpi=80)
        assert os.path.getsize(png) > 1000, png
        print(f"python scene: {int(breaks[-1])} breaks, {int(fragments[-1])} fragments of "
              f"{largest[-1][:2]} kg; plot {png}")
    finally:
        lmp.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())

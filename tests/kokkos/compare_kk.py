#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
"""The /kk styles against the plain ones, with the LAMMPS of tools/setup.sh --kokkos.

Usage: compare_kk.py BUILD STYLE [--threads 1,2] [--steps N] [--ranks 2] [--keep]

BUILD is the plugin's build folder, where build/lammps-intree-kokkos.env (LMP_KOKKOS) is written
by `tools/setup.sh --kokkos`; without it the test reports itself skipped (exit 77). STYLE is
`viscoelastic`, `cement`, `bumper` or `ground`. One scene per style: for the bonds a 10 x 2 x 2
bar of unit masses pulled apart at its ends, for the bumpers a periodic 6 x 6 x 6 block of unit
masses pressed together (each mass within the threshold of its six neighbours, two types, damped
and undamped type pairs, a bonded corner whose pairs special_bonds masks), for the ground point
masses dropped and launched on a tilted plane. Each runs in the same LAMMPS with the plain style
and with `-k on t N -sf kk`, newton (bond or pair) on and off, N threads of the KOKKOS back-end
(OpenMP; Debian's Kokkos has no Serial back-end, so "Serial" is OpenMP with 1 thread). Each run
dumps every atom's force and the energy, pressure and dissipation ledger (compute
cement/dissipated, the pair styles' part too) at every step, the bonds and the bumpers also each
atom's share of their energy and virial (compute pe/atom, stress/atom) every 10 steps; over the
first 1000 steps they must agree to 1e-12 of the step's largest force (thermo and per-atom
columns: of the column's largest value over the run, the pressure passing through 0). The runs
are free: with 2 threads the forces are summed in another order and the trajectories drift apart
by rounding, which the breaks amplify (after step 1000 the largest difference is printed, not
checked; on 2 threads the per-atom columns are printed only).
For cement, the bar's middle breaks: the break records (step, atoms, zone) must be the same, row
for row (those of one step in the order of their atoms), over the whole pull, and the positions
of the breaks agree to 1e-9; also with the bar's halves bound by viscoelastic links under
bond_style hybrid (hybrid/kk with cement/kk and viscoelastic/kk); and with the broken middle
bonds removed (delete_bonds ... remove) at step 1250, which moves other bonds into their slots,
compared over the whole run on 1 thread. The bumper also with friction
(newton off), the ground also with foundations; the bonds and the bumper with fix adapt on their
coefficients (1 thread). Each style's last scene runs again on --ranks MPI ranks (default 2,
1 thread each) against the plain style on the same ranks, and from a restart file written
halfway against the plain style from its own (newton off), whose write_data file at that step
must be the plain style's text. The bonds' single() (compute bond/local every 100 steps) is
compared too. The refusals of the /kk styles (bumper/kk with friction and newton on, its single()
with friction, a full neighbour list; cement/kk under the host's hybrid; plain cement with KOKKOS
on) are checked as well.
"""
import argparse
import os
import shlex
import shutil
import subprocess
import sys
import tempfile

SKIP = 77
TOL = 1e-12
CHECKED_STEPS = 1000

VISCOELASTIC = """bond_style viscoelastic
bond_coeff 1 500 1.0 0.5
bond_coeff 2 200 0.0 0.2"""
CEMENT = """bond_style cement store/local brk 1
bond_coeff 1 zones 500 500 500 set 0.2 0.02 widths relative gamma 0.5
bond_coeff 2 zones 500 500 500 set 0.05 0.01 widths relative gamma 0.5"""
BUMPER = """pair_style bumper 1.2
pair_coeff 1 1 500 1.05 0.5
pair_coeff 2 2 300 1.1 0.0
pair_coeff 1 2 400 1.08 0.2"""
GROUND = ("fix floor all ground plane z 0 kn 1e5 gamma_n 632.45553203367592 kt 1e5 "
          "gamma_t 632.45553203367592 mu_s 0.6 mu_d 0.5")
# the masses of group a cemented to the ground where they start (breaking as they slide away)
GROUND_FOUNDATION = GROUND + " foundation a 1e5 1e5 0.001 0.002"
# fix adapt stiffening the type 1 bumpers and softening the mixed ones over the run
BUMPER_ADAPT = BUMPER + """
variable k11 equal 500+0.2*step
variable k12 equal 400-0.1*step
fix ad all adapt 1 pair bumper k 1 1 v_k11 pair bumper k 1 2 v_k12"""
# friction on the like pairs of type 1 and the mixed ones; refused by bumper/kk with newton_pair
# on (PairBumperKokkos::init_style(): LAMMPS's fix neigh/history/kk needs it off)
BUMPER_FRICTION = BUMPER.replace("pair_coeff 1 1 500 1.05 0.5",
                                 "pair_coeff 1 1 500 1.05 0.5 kt 300 gamma_t 0.3 mu_s 0.5 mu_d 0.4")
# fix adapt on the links: stiffer and less damped within the halves over the pull
VISCOELASTIC_ADAPT = VISCOELASTIC + """
variable k1 equal 500+1.0*step
variable g1 equal 0.5-0.001*step
fix ad all adapt 1 bond viscoelastic k 1 v_k1 bond viscoelastic gamma 1 v_g1"""
# fix adapt on the cement's dashpots
CEMENT_ADAPT = CEMENT + """
variable g2 equal 0.5+0.002*step
fix ad all adapt 1 bond cement gamma 2 v_g2"""
# the bar's halves bound by viscoelastic links, its middle by cement: hybrid/kk with -sf kk
CEMENT_HYBRID = """bond_style hybrid cement store/local brk 1 viscoelastic
bond_coeff 1 viscoelastic 500 1.0 0.5
bond_coeff 2 cement zones 500 500 500 set 0.05 0.01 widths relative gamma 0.5"""


def bar(newton, style, steps, out):
    """The scene of tests/lammps/test_omp_styles.cpp's bar(): type 1 inside each half, type 2
    across the middle, the ends pulled at 0.1 m/s, the inner masses displaced at random."""
    s = [f"newton on {newton}", "units si", "atom_style bond", "atom_modify map array",
         "boundary f f f", "comm_modify vel yes cutoff 2.0", "lattice sc 1.0",
         "region box block -2 18 -2 4 -2 4",
         "create_box 1 box bond/types 2 extra/bond/per/atom 6 extra/special/per/atom 12",
         "mass 1 1.0", "pair_style zero 1.1", "pair_coeff * *", style,
         "special_bonds lj/coul 0 1 1"]
    for iz in range(2):
        for iy in range(2):
            for ix in range(10):
                s.append(f"create_atoms 1 single {ix} {iy} {iz} units box")
    s += ["region left block -0.1 4.5 -0.1 1.1 -0.1 1.1 units box",
          "region right block 4.5 9.1 -0.1 1.1 -0.1 1.1 units box",
          "group left region left", "group right region right",
          "create_bonds many left left 1 0.99 1.01", "create_bonds many right right 1 0.99 1.01",
          "create_bonds many left right 2 0.99 1.01",
          "region e0 block -0.1 0.1 -0.1 1.1 -0.1 1.1 units box",
          "region e1 block 8.9 9.1 -0.1 1.1 -0.1 1.1 units box",
          "group e0 region e0", "group e1 region e1", "group inner subtract all e0 e1",
          "displace_atoms inner random 0.01 0.01 0.01 1234 units box",
          "fix m0 e0 move linear -0.1 0 0", "fix m1 e1 move linear 0.1 0 0",
          "fix 1 inner nve", "timestep 1e-3",
          "compute d all cement/dissipated",
          "compute nb all cement/breaks" if "cement" in style else "variable nb equal 0",
          "thermo_style custom step ebond press c_d " + ("c_nb" if "cement" in style else "v_nb"),
          "thermo_modify format float %.17g", "thermo 1",
          f"dump f all custom 1 {out}/forces.dump id fx fy fz",
          "dump_modify f sort id format float %.17g"]
    if "cement" in style:
        s += [f"dump rec all local 1 {out}/breaks.dump f_brk[*]",
              "dump_modify rec format float %.17g"]
    # each atom's share of the bonds' energy and virial (eflag_atom, vflag_atom), every 10 steps
    s += ["compute pea all pe/atom bond", "compute sa all stress/atom NULL bond",
          f"dump pa all custom 10 {out}/peratom.dump id c_pea c_sa[*]",
          "dump_modify pa sort id format float %.17g"]
    # each bond's energy, force and length through the style's single()
    s += ["compute bl all bond/local engpot force dist",
          f"dump bl all local 100 {out}/single.dump c_bl[*]", "dump_modify bl format float %.17g"]
    s.append(f"run {steps} post no")
    return "\n".join(s) + "\n"


def block(newton, style, steps, out):
    """Masses on a unit cubic lattice in a periodic box, bumpers of threshold 1.05-1.1: each
    pushes its six neighbours; type 2 in one half, a bonded corner of type 1 (its bonded pairs'
    bumpers masked by special_bonds), displaced and moving at random (loop geom: the same
    velocities whatever the order of the atoms)."""
    s = [f"newton {newton}", "units si", "atom_style bond", "atom_modify map array",
         "boundary p p p", "comm_modify vel yes", "lattice sc 1.0",
         "region box block 0 6 0 6 0 6",
         "create_box 2 box bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 12",
         "create_atoms 1 box", "region half block 3 6 INF INF INF INF",
         "set region half type 2", "mass * 1.0", style,
         "bond_style viscoelastic", "bond_coeff 1 500 1.0 0.5",
         "special_bonds lj/coul 0 1 1",
         "region corner block -0.1 2.1 -0.1 2.1 -0.1 2.1 units box", "group corner region corner",
         "create_bonds many corner corner 1 0.99 1.01",
         "displace_atoms all random 0.02 0.02 0.02 1234 units box",
         "velocity all create 1e20 4928 loop geom",
         "fix 1 all nve", "timestep 1e-3", "neighbor 0.3 bin",
         "compute d all cement/dissipated",
         "thermo_style custom step epair ebond press c_d c_d[3] c_d[5]",
         "thermo_modify format float %.17g", "thermo 1",
         f"dump f all custom 1 {out}/forces.dump id fx fy fz",
         "dump_modify f sort id format float %.17g",
         # each atom's share of the bumpers' energy and virial (eflag_atom, vflag_atom)
         "compute pea all pe/atom pair", "compute sa all stress/atom NULL pair",
         f"dump pa all custom 10 {out}/peratom.dump id c_pea c_sa[*]",
         "dump_modify pa sort id format float %.17g", f"run {steps} post no"]
    return "\n".join(s) + "\n"


def slope(newton, style, steps, out):
    """Point masses on a plane ground under a gravity tilted across x, the three groups of
    inputs/ground_slope_stick_slip.in (slopes below, near and beyond the static friction angle),
    dropped from heights up to 2 mm or pressed 0.1 mm into the ground, launched at random in x
    and y: they touch down, bounce, stick, slide and stop. The box is periodic in x and y, the
    atoms are sorted every 50 steps (the history moves with them: copy_arrays)."""
    s = [f"newton {newton}", "units si", "atom_style atomic", "atom_modify map array sort 50 0.5",
         "boundary p p f", "region box block 0 6 0 6 -0.5 1", "create_box 3 box", "mass * 1.0",
         "pair_style zero 0.5", "pair_coeff * *", "lattice sc 1.0",
         "region grid block 0 6 0 6 0 0.5 units box", "create_atoms 1 region grid",
         "set type 1 type/fraction 2 0.4 111", "set type 1 type/fraction 3 0.5 222",
         "variable dz atom 0.001*(id%3)-0.0001*(id%2)", "set group all z v_dz",
         "velocity all create 1e22 4928 loop geom", "velocity all set NULL NULL 0.0",
         "group a type 1", "group b type 2", "group c type 3",
         "variable t1 equal atan(0.5*0.6)", "variable t2 equal atan(0.95*0.6)",
         "variable t3 equal atan(1.3*0.6)",
         "fix ga a gravity 9.81 vector $(sin(v_t1)) 0 $(-cos(v_t1))",
         "fix gb b gravity 9.81 vector $(sin(v_t2)) 0 $(-cos(v_t2))",
         "fix gc c gravity 9.81 vector $(sin(v_t3)) 0 $(-cos(v_t3))",
         style, "fix 1 all nve", "timestep 1e-4",
         "compute d all cement/dissipated",
         "thermo_style custom step f_floor[1] f_floor[2] f_floor[3] f_floor[4] f_floor[5] "
         "f_floor[6] f_floor[7] f_floor[8] f_floor c_d c_d[4]",
         "thermo_modify format float %.17g", "thermo 1",
         f"dump f all custom 1 {out}/forces.dump id fx fy fz",
         "dump_modify f sort id format float %.17g", f"run {steps} post no"]
    return "\n".join(s) + "\n"


def restarted(text, steps):
    """the scene as two runs: `steps` steps and a restart file, then, from it, the rest (its
    settings given again, the force dump to forces.dump, the thermo to log.lammps)"""
    head, _, run_line = text.rstrip("\n").rpartition("\n")
    total = int(run_line.split()[1])
    first = head + f"\nrun {steps} post no\nwrite_restart half.rst\nwrite_data half.data\n"
    # (the groups are in the restart file)
    again = ("pair_style", "pair_coeff", "bond_style", "bond_coeff", "special_bonds",
             "variable", "fix", "timestep", "neighbor", "compute", "thermo", "dump")
    lines = head.split("\n")
    second = [l for l in lines if l.startswith(("newton", "units", "atom_style", "atom_modify",
                                                 "comm_modify"))]
    second += ["read_restart half.rst"] + [l for l in lines if l.startswith(again)]
    second.append(f"run {total - steps} post no")
    return first, "\n".join(second) + "\n"


def removed_middle(text, at):
    """the bar with its middle bonds made first, and at step `at` (after they broke) the broken
    bonds between the middle atoms removed: delete_bonds removes the bonds of type <= 0 between
    atoms of its group (the type 2 bonds it turns off first are broken already)"""
    later = "create_bonds many left left 1 0.99 1.01\ncreate_bonds many right right 1 0.99 1.01\n"
    middle = "create_bonds many left right 2 0.99 1.01\n"
    assert later + middle in text
    text = text.replace(later + middle, middle + later)
    head, _, run_line = text.rstrip("\n").rpartition("\n")
    total = int(run_line.split()[1])
    return (head + f"\nrun {at} post no\ngroup mid id 5 6 15 16 25 26 35 36\n"
            f"delete_bonds mid bond 2 remove\nrun {total - at} post no\n")


def read_forces(path):
    """{step: {id: (the dump's columns after id)}}: (fx, fy, fz) of forces.dump"""
    steps, step, lines = {}, None, open(path).read().split("\n")
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1])
            steps[step] = {}
            i += 2
        elif lines[i].startswith("ITEM: ATOMS"):
            i += 1
            while i < len(lines) and lines[i] and not lines[i].startswith("ITEM:"):
                w = lines[i].split()
                steps[step][int(w[0])] = tuple(float(x) for x in w[1:])
                i += 1
        else:
            i += 1
    return steps


def read_thermo(path):
    """the rows of the run's thermo block: step ebond press c_d nb (bonds), step epair ebond
    press c_d c_d[3] (bumpers)"""
    rows, on = [], False
    for line in open(path):
        w = line.split()
        if w[:1] == ["Step"]:
            on = True
            continue
        if on:
            try:
                rows.append([float(x) for x in w])
            except ValueError:
                on = False
    return rows


def read_local(path):
    """the rows of a dump local file"""
    rows, lines = [], open(path).read().split("\n")
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: ENTRIES"):
            i += 1
            while i < len(lines) and lines[i] and not lines[i].startswith("ITEM:"):
                rows.append([float(x) for x in lines[i].split()])
                i += 1
        else:
            i += 1
    return rows


def read_local_steps(path):
    """the rows of a dump local file as (step, row)"""
    rows, lines, step = [], open(path).read().split("\n"), 0
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1])
            i += 2
        elif lines[i].startswith("ITEM: ENTRIES"):
            i += 1
            while i < len(lines) and lines[i] and not lines[i].startswith("ITEM:"):
                rows.append((step, [float(x) for x in lines[i].split()]))
                i += 1
        else:
            i += 1
    return rows


def run(lmp, args, work, text, env, refused=None):
    """runs LAMMPS on `text` in `work`; with `refused`, it must stop with that message"""
    os.makedirs(work, exist_ok=True)
    with open(os.path.join(work, "in.bar"), "w") as f:
        f.write(text)
    cmd = [*(lmp if isinstance(lmp, list) else [lmp]), "-nocite", "-log", "log.lammps", "-screen",
           "none", *args, "-in", "in.bar"]
    r = subprocess.run(cmd, cwd=work, env=env, capture_output=True, text=True)
    if refused is not None:
        log = open(os.path.join(work, "log.lammps")).read()
        if r.returncode == 0 or refused not in log:
            return [f"{' '.join(cmd)} in {work}: exit {r.returncode}, no '{refused}' in its log"]
        return []
    if r.returncode != 0:
        log = open(os.path.join(work, "log.lammps")).read() if os.path.exists(
            os.path.join(work, "log.lammps")) else ""
        sys.exit(f"FAIL: {' '.join(cmd)} in {work}: exit {r.returncode}\n{r.stdout}{r.stderr}"
                 f"{log[-2000:]}")


def on_ranks(lmp, n):
    """the command that runs LMP_KOKKOS on n MPI ranks: its mpirun, inside the sid chroot where
    LMP_KOKKOS is tools/setup.sh's wrapper into it (its last line: exec bash .../sid-chroot.sh
    ROOT LMP "$@")"""
    mpi = ["env", "OMPI_ALLOW_RUN_AS_ROOT=1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1",
           "OMPI_MCA_pml=ob1", "OMPI_MCA_btl=self,vader,tcp", "mpirun", "-np", str(n),
           "--oversubscribe"]
    with open(lmp, "rb") as f:
        head = f.read(4096)
    if not head.startswith(b"#!"):
        return mpi + [lmp]
    words = shlex.split(head.decode().strip().splitlines()[-1])
    if words[:2] != ["exec", "bash"] or not words[2].endswith("sid-chroot.sh"):
        sys.exit(f"FAIL: {lmp}: not a wrapper of tools/setup.sh ({words[:3]})")
    return ["bash", words[2], words[3]] + mpi + [words[4]]


def compare_peratom(a, b, what, checked):
    """the per-atom energy and virial (peratom.dump, where the scene writes one): each
    column within 1e-12 of its largest value over the checked steps (as the thermo columns),
    where `checked`; else printed only (on 2 threads the free runs drift apart by rounding, and
    a mass's share of the energy, a difference of nearly equal terms, drifts past 1e-12 before
    step 1000: 1.5e-12 with newton_bond off)"""
    pa, pb = os.path.join(a, "peratom.dump"), os.path.join(b, "peratom.dump")
    if not os.path.exists(pa) and not os.path.exists(pb):
        return []
    da, db = read_forces(pa), read_forces(pb)
    if sorted(da) != sorted(db) or not da:
        return [f"{what}: per-atom energy and virial: dumped steps differ"]
    steps = [s for s in sorted(da) if s <= CHECKED_STEPS]
    ncol = len(next(iter(da[steps[0]].values())))
    worst = 0.0
    for col in range(ncol):
        scale = max(abs(v[col]) for s in steps for v in da[s].values()) or 1.0
        for step in steps:
            diff = max(abs(da[step][i][col] - db[step][i][col]) for i in da[step])
            worst = max(worst, diff / scale)
    if checked and worst > TOL:
        return [f"{what}: per-atom energy and virial differ by {worst:.3g} of their largest"]
    print(f"  {what}: per-atom energy and virial within {worst:.3g} of their largest"
          f"{'' if checked else ' (not checked)'}")
    return []


def compare(a, b, style, what, exact=True, upto=CHECKED_STEPS):
    """the largest relative differences of forces and thermo up to step `upto`; failures as
    messages (the per-atom tallies only where the runs are exact: not exact on several
    threads)"""
    fails = []
    fa, fb = read_forces(os.path.join(a, "forces.dump")), read_forces(os.path.join(b, "forces.dump"))
    if sorted(fa) != sorted(fb):
        return [f"{what}: dumped steps differ"], 0.0, 0.0
    worst_f, late_f = 0.0, 0.0
    for step in sorted(fa):
        scale = max(max(abs(c) for c in f) for f in fa[step].values())
        diff = max(max(abs(x - y) for x, y in zip(fa[step][i], fb[step][i])) for i in fa[step])
        rel = diff / scale if scale > 0 else diff
        if step > upto:
            late_f = max(late_f, rel)
            continue
        worst_f = max(worst_f, rel)
        if rel > TOL and len(fails) < 3:
            fails.append(f"{what}: step {step}: forces differ by {rel:.3g} of the largest")
    if late_f > 0.0:
        print(f"  {what}: after step {upto}: forces differ by up to {late_f:.3g} of the "
              "step's largest (not checked)")
    fails += compare_peratom(a, b, what, exact)
    ta, tb = read_thermo(os.path.join(a, "log.lammps")), read_thermo(os.path.join(b, "log.lammps"))
    if len(ta) != len(tb) or not ta:
        return fails + [f"{what}: thermo rows {len(ta)} and {len(tb)}"], worst_f, 0.0
    worst_e = 0.0
    scales = [max(abs(r[c]) for r in ta) or 1.0 for c in range(len(ta[0]))]
    for ra, rb in zip(ta, tb):
        if ra[0] > upto:
            continue
        for col, (x, y) in enumerate(zip(ra[1:], rb[1:]), start=1):
            rel = abs(x - y) / scales[col]
            worst_e = max(worst_e, rel)
            if rel > TOL and len(fails) < 6:
                fails.append(f"{what}: step {ra[0]:.0f}: thermo column {col} {x!r} against {y!r}")
    sa, sb = os.path.join(a, "single.dump"), os.path.join(b, "single.dump")
    if os.path.exists(sa):
        # single() (compute bond/local) every 100 steps, the checked ones only
        ra = [r for r in read_local_steps(sa) if r[0] <= upto]
        rb = [r for r in read_local_steps(sb) if r[0] <= upto]
        scale = max((abs(v) for r in ra for v in r[1]), default=1.0) or 1.0
        worst = max((abs(x - y) for r, q in zip(ra, rb) for x, y in zip(r[1], q[1])), default=0.0)
        if len(ra) != len(rb) or worst > TOL * scale:
            fails.append(f"{what}: single() (compute bond/local) differs: {len(ra)} and {len(rb)} "
                         f"values, by up to {worst:.3g} of {scale:.3g}")
        else:
            print(f"  {what}: single() the same to {worst / scale:.3g} ({len(ra)} bond values)")
    if style == "cement":
        ba, bb = read_local(os.path.join(a, "breaks.dump")), read_local(os.path.join(b, "breaks.dump"))
        # within one step the records come in bond-list order, and KOKKOS's topology build, which
        # gathers the bonds with atomic counters, lists them in another order on several threads:
        # the records of a step compared in the order of (step, atoms)
        ba, bb = sorted(ba, key=lambda r: r[:4]), sorted(bb, key=lambda r: r[:4])
        if len(ba) < 4:
            fails.append(f"{what}: only {len(ba)} breaks in the plain run (the middle must break)")
        if len(ba) != len(bb):
            fails.append(f"{what}: {len(ba)} breaks plain, {len(bb)} with /kk")
        for k, (x, y) in enumerate(zip(ba, bb)):
            for c in range(len(x)):
                same = abs(x[c] - y[c]) <= 1e-9 if 4 <= c <= 6 else x[c] == y[c]
                if not same:
                    fails.append(f"{what}: break {k}, column {c}: {x[c]!r} against {y[c]!r}")
        print(f"  {what}: {len(ba)} breaks, the same (steps {int(ba[0][0]) if ba else 0}"
              f"..{int(ba[-1][0]) if ba else 0})")
    return fails, worst_f, worst_e


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("style", choices=["viscoelastic", "cement", "bumper", "ground"])
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--steps", type=int, default=0,
                    help="default: 300 (viscoelastic), 1500 (cement), 1000 (bumper, ground)")
    ap.add_argument("--keep", action="store_true", help="keep the runs' folders")
    ap.add_argument("--ranks", type=int, default=2,
                    help="MPI ranks of the bumper and ground runs on several ranks (1: none)")
    o = ap.parse_args()
    envfile = os.path.join(o.build, "lammps-intree-kokkos.env")
    if not os.path.exists(envfile):
        print(f"skipped: no {envfile} (made by tools/setup.sh --kokkos)")
        return SKIP
    lmp = None
    for line in open(envfile):
        if line.startswith("export LMP_KOKKOS="):
            lmp = line.split("=", 1)[1].strip().strip('"')
    if not lmp or not os.access(lmp, os.X_OK):
        sys.exit(f"FAIL: {envfile} names no runnable LMP_KOKKOS")
    steps = o.steps or {"viscoelastic": 300, "cement": 1500, "bumper": 1000, "ground": 1000}[o.style]
    styles = {"viscoelastic": [("", VISCOELASTIC), (" (fix adapt)", VISCOELASTIC_ADAPT)],
              "cement": [("", CEMENT), (" (fix adapt)", CEMENT_ADAPT),
                         (" (hybrid)", CEMENT_HYBRID)],
              "bumper": [("", BUMPER), (" (fix adapt)", BUMPER_ADAPT),
                         (" (friction)", BUMPER_FRICTION)],
              "ground": [("", GROUND), (" (foundations)", GROUND_FOUNDATION)]}[o.style]
    scene = {"bumper": block, "ground": slope}.get(o.style, bar)
    env = dict(os.environ, OMP_PROC_BIND="false")
    env.pop("LAMMPS_PLUGIN_PATH", None)
    # inside the build folder: the chroot of the KOKKOS build sees it at the same path
    top = tempfile.mkdtemp(prefix="kk_compare_", dir=o.build)
    fails = []
    try:
        for label, style in styles:
            for newton in ("on", "off"):
                if label == " (friction)" and newton == "on":
                    continue    # refused (below)
                tag = f"{newton}{label.strip(' ()')}"
                plain = os.path.join(top, f"plain_{tag}")
                text = scene(newton, style, steps, ".")
                run(lmp, [], plain, text, env)
                if label == " (friction)":
                    # the path must be taken: the friction dissipates
                    rows = read_thermo(os.path.join(plain, "log.lammps"))
                    print(f"  plain bumper{label}, newton {newton}: friction dissipated "
                          f"{rows[-1][6]:.6g} by step {rows[-1][0]:.0f}")
                    if not rows[-1][6] > 0.0:
                        fails.append(f"bumper{label}: no friction dissipated")
                if label == " (foundations)":
                    # the path must be taken: foundations holding at the start, some breaking
                    rows = read_thermo(os.path.join(plain, "log.lammps"))
                    held, broken = rows[0][8], rows[-1][7]
                    print(f"  plain ground{label}, newton {newton}: {held:.0f} foundations holding "
                          f"at step {rows[0][0]:.0f}, {broken:.0f} broken by step {rows[-1][0]:.0f}")
                    if not (held > 0 and 0 < broken):
                        fails.append(f"ground{label}: {held} holding, {broken} broken: the scene "
                                     "does not exercise the foundations")
                for n in (int(t) for t in o.threads.split(",")):
                    if label == " (fix adapt)" and n > 1:
                        # (1 thread, to the bit: on 2 the stiffening block's free runs drift past
                        # 1e-12 by rounding before step 1000)
                        continue
                    kk = os.path.join(top, f"kk_{tag}_{n}")
                    env["OMP_NUM_THREADS"] = str(n)
                    # (bumper/kk needs a half list: the default on a CPU, not on a GPU)
                    half = ["-pk", "kokkos", "neigh", "half"] if o.style == "bumper" else []
                    run(lmp, ["-k", "on", "t", str(n), "-sf", "kk", *half], kk, text, env)
                    what = (f"{o.style}/kk{label}, newton{'_bond' if scene is bar else ''} "
                            f"{newton}, {n} thread"
                            f"{'s' if n > 1 else ''}")
                    f, wf, we = compare(plain, kk, o.style, what, exact=(n == 1))
                    print(f"  {what}: steps 0-{min(steps, CHECKED_STEPS)}: largest force difference "
                          f"{wf:.3g} of the step's largest force, thermo {we:.3g} of the column's "
                          "largest")
                    fails += f
        # on 2 MPI ranks, 1 thread each (the /kk forms' exchange of their histories with the
        # atoms: the bonds' FixBondHistory, ground/kk's per-atom DualView, the bumper's per-pair
        # FixNeighHistoryKokkos), the plain and the /kk style on the same decomposition, newton
        # off (the bumper's friction)
        if o.ranks > 1:
            env["OMP_NUM_THREADS"] = "1"
            label, style = styles[-1]
            text = scene("off", style, steps, ".")
            mpi = on_ranks(lmp, o.ranks)
            plain = os.path.join(top, "plain_ranks")
            kk = os.path.join(top, "kk_ranks")
            run(mpi, [], plain, text, env)
            half = ["-pk", "kokkos", "neigh", "half"] if o.style == "bumper" else []
            run(mpi, ["-k", "on", "t", "1", "-sf", "kk", *half], kk, text, env)
            what = f"{o.style}/kk{label}, newton off, {o.ranks} MPI ranks"
            f, wf, we = compare(plain, kk, o.style, what)
            print(f"  {what}: steps 0-{min(steps, CHECKED_STEPS)}: largest force difference "
                  f"{wf:.3g} of the step's largest force, thermo {we:.3g} of the column's largest")
            fails += f
        # a restart file written halfway and read by the same form: the /kk run from it the same
        # as the plain one from its own (the bonds' history, ground/kk's per-atom one, the
        # bumper's per-pair one through the package's FixBumperHistoryKokkos), 1 thread, newton off
        if True:
            env["OMP_NUM_THREADS"] = "1"
            label, style = styles[-1]
            first, second = restarted(scene("off", style, steps, "."), steps // 2)
            half = ["-pk", "kokkos", "neigh", "half"] if o.style == "bumper" else []
            out = {}
            for form, args in (("plain", []), ("kk", ["-k", "on", "t", "1", "-sf", "kk", *half])):
                out[form] = os.path.join(top, f"{form}_restart")
                run(lmp, args, out[form], first, env)
                os.replace(os.path.join(out[form], "log.lammps"),
                           os.path.join(out[form], "first.log"))
                run(lmp, args, out[form], second, env)
            # the data files written at the same step: the same text but for LAMMPS's header and
            # the atom style's suffix ("Atoms # bond/kk")
            data = [open(os.path.join(out[form], "half.data")).read().replace("/kk\n", "\n")
                    .split("\n")[1:] for form in ("plain", "kk")]
            if data[0] != data[1]:
                diff = next(k for k, (x, y) in enumerate(zip(*data)) if x != y) \
                    if len(data[0]) == len(data[1]) else "(lengths)"
                fails.append(f"{o.style}/kk{label}: write_data at step {steps // 2}: the data "
                             f"file differs from the plain style's (line {diff})")
            else:
                print(f"  {o.style}/kk{label}: write_data at step {steps // 2}: the same data "
                      f"file as the plain style's ({len(data[0])} lines)")
            log = open(os.path.join(out["kk"], "log.lammps")).read()
            if "Resetting peratom fix info from restart file" not in log:
                fails.append(f"{o.style}/kk{label}: the restart file gave no per-atom fix data")
            what = f"{o.style}/kk{label}, newton off, from a restart file of step {steps // 2}"
            f, wf, we = compare(out["plain"], out["kk"], o.style, what)
            print(f"  {what}: steps {steps // 2}-{steps}: largest force difference {wf:.3g} of the "
                  f"step's largest force, thermo {we:.3g} of the column's largest")
            fails += f
        # the cement's history after `delete_bonds ... remove`: the middle bonds made first (so
        # the first of their atoms' bonds), broken by step 1250, removed (the atoms' other bonds
        # move into their slots), then the pull goes on: cement/kk as the plain style, 1 thread
        if o.style == "cement":
            env["OMP_NUM_THREADS"] = "1"
            for newton in ("on", "off"):
                text = removed_middle(bar(newton, CEMENT, steps, "."), 1250)
                out = {}
                for form, args in (("plain", []), ("kk", ["-k", "on", "t", "1", "-sf", "kk"])):
                    out[form] = os.path.join(top, f"{form}_removal_{newton}")
                    run(lmp, args, out[form], text, env)
                rows = read_thermo(os.path.join(out["plain"], "log.lammps"))
                if "  72 total bonds, 72 turned on" not in open(os.path.join(out["plain"],
                                                                      "log.lammps")).read():
                    fails.append(f"cement (removal), newton_bond {newton}: the 4 broken middle "
                                 "bonds were not removed")
                what = f"cement/kk (removal), newton_bond {newton}, 1 thread"
                f, wf, we = compare(out["plain"], out["kk"], o.style, what, upto=steps)
                print(f"  {what}: steps 0-{steps}: largest force difference "
                      f"{wf:.3g} of the step's largest force, thermo {we:.3g} of the column's "
                      f"largest; {rows[-1][4]:.0f} breaks")
                fails += f
        # what each /kk style must refuse, on one thread: (case, LAMMPS's arguments, the input,
        # the message that must stop it)
        kk1 = ["-k", "on", "t", "1", "-sf", "kk"]
        refusals = {
            "cement": [
                # (the host's hybrid: its sub-lists are not the views cement/kk puts in order)
                ("cement/kk under the host's bond_style hybrid", ["-k", "on", "t", "1"],
                 bar("on", CEMENT_HYBRID.replace("hybrid cement", "hybrid cement/kk")
                     .replace(" viscoelastic\n", " viscoelastic/kk\n")
                     .replace("1 viscoelastic ", "1 viscoelastic/kk ")
                     .replace("2 cement ", "2 cement/kk "), 10, ".")
                 .replace("atom_style bond", "atom_style bond/kk"),
                 "cement/kk cannot be a sub-style of bond_style hybrid"),
                # the plain style with KOKKOS on (its history would read an unset host bond list)
                ("bond_style cement with KOKKOS on", ["-k", "on", "t", "1"],
                 bar("on", CEMENT, 10, ".").replace("atom_style bond", "atom_style bond/kk"),
                 "cannot run with KOKKOS on (-k on): use bond_style cement/kk")],
            "bumper": [
                ("bumper/kk with friction and newton_pair on", kk1,
                 block("on", BUMPER_FRICTION, 10, "."),
                 "Pair style bumper/kk with friction (mu_s > 0) needs newton_pair off"),
                ("single() of bumper/kk with friction (compute pair/local)",
                 kk1 + ["-pk", "kokkos", "neigh", "half"],
                 block("off", BUMPER_FRICTION, 10, ".").replace(
                     "run 10 post no", "compute pl all pair/local eng\n"
                     "dump pl all local 1 pl.dump c_pl\nrun 10 post no"),
                 "Pair style bumper/kk: single() (compute pair/local, ...) of a type pair with friction"),
                ("bumper/kk with a full neighbour list",
                 kk1 + ["-pk", "kokkos", "neigh", "full", "newton", "off"],
                 block("off", BUMPER, 10, "."), "Pair style bumper/kk needs a half neighbour list")],
        }.get(o.style, [])
        env["OMP_NUM_THREADS"] = "1"
        for k, (case, args, text, message) in enumerate(refusals):
            f = run(lmp, args, os.path.join(top, f"refused_{k}"), text, env, refused=message)
            if not f:
                print(f"  {case}: refused with its message")
            fails += f
    finally:
        if not o.keep:
            shutil.rmtree(top, ignore_errors=True)
        else:
            print(f"  runs kept in {top}")
    for f in fails:
        print("FAIL: " + f)
    if not fails:
        print(f"{o.style}/kk: the same as {o.style} (forces to {TOL}, thermo, breaks)")
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())

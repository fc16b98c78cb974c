#!/bin/bash
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
# Reruns the benchmarks of lammps-cement and regenerates doc/benchmarks.md (tables, plot, machine).
#
#   tools/run-benchmarks.sh                  # full: >= 300k bonds, 5 repetitions; writes doc/
#   tools/run-benchmarks.sh --quick [DIR]    # smoke test (CI): tiny sizes, 1 repetition, writes
#                                            # DIR/benchmarks.md (default build/bench-quick)
# Options: --build DIR (plugin folder, default build), --reps N, --steps N,
#   --only SECTIONS   rerun only these (comma-separated: costs, friction, bpm, versions, callgrind, wall,
#                     scenes, realtime,
#                     accuracy12, accuracy15) and keep the others' last results, which every run stores in
#                     OUT/bench-data/ (one file per table, plus the date and commit of its section);
#                     --only none rewrites the page from the stored results (e.g. after editing
#                     tools/bench/notes.md).
# The costs are RATIOS measured in the same run (styles round-robin), medians and spreads over the
# repetitions. Nothing here ever fails on a timing: only a LAMMPS error or an unreadable log fails.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$ROOT/build
QUICK=0
OUT=
REPS=5
STEPS=100
ONLY=
while [ $# -gt 0 ]; do
  case $1 in
    --quick) QUICK=1; REPS=1; STEPS=20
             if [ $# -gt 1 ] && [ "${2#--}" = "$2" ]; then OUT=$2; shift; fi ;;
    --build) BUILD=$2; shift ;;
    --reps) REPS=$2; shift ;;
    --steps) STEPS=$2; shift ;;
    --only) ONLY=,$2,; shift ;;
    *) echo "usage: $0 [--quick [DIR]] [--build DIR] [--reps N] [--steps N] [--only SECTIONS]" >&2; exit 2 ;;
  esac
  shift
done
[ -n "$OUT" ] || { [ $QUICK = 1 ] && OUT=$ROOT/build/bench-quick || OUT=$ROOT/doc; }
BUILD=$(cd "$BUILD" && pwd)
QUICK_ARG=()    # the scripts' own quick switch
[ "$QUICK" = 1 ] && QUICK_ARG=(quick)
mkdir -p "$OUT" "$OUT/img"
OUT=$(cd "$OUT" && pwd)
# shellcheck disable=SC1091
[ -n "${LMP:-}" ] || source "$BUILD/lammps.env"
export LAMMPS_PLUGIN_PATH=$BUILD LAMMPS_POTENTIALS=$ROOT/potentials OMP_NUM_THREADS=1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
[ -f "$BUILD/cementplugin.so" ] || { echo "no $BUILD/cementplugin.so: build first" >&2; exit 1; }
lammps_version() { "$1" -h | sed -n 's/^Large-scale Atomic.*- \(.*\)$/\1/p;2p' | sed -n 1p; }
LV=$(lammps_version "$LMP")
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
B=$ROOT/tools/bench
SECTIONS="costs friction bpm versions callgrind wall scenes realtime accuracy12 accuracy15"
DATA=$OUT/bench-data
mkdir -p "$DATA"
if [ -n "$ONLY" ]; then
  for sec in ${ONLY//,/ }; do
    case " $SECTIONS none " in *" $sec "*) ;; *) echo "--only: unknown section $sec (sections: $SECTIONS, or none)" >&2; exit 2 ;; esac
  done
fi
want() { [ -z "$ONLY" ] || [[ $ONLY == *",$1,"* ]]; }
# save SECTION VAR...: the tables of a section that ran, with its date, commit and load
save() {
  local sec=$1; shift
  for v in "$@"; do printf '%s\n' "${!v}" > "$DATA/$v.md"; done
  # the CPUs the run was allowed (`taskset -c N tools/run-benchmarks.sh ...`): on a shared host one
  # of them can run 30 % slower than the other for a while (doc/benchmarks.md, 22 Dec 2026)
  local cpus
  cpus=$(taskset -pc $$ 2> /dev/null | sed 's/.*: //') || cpus=unknown
  echo "$sec: $(date -u '+%F %H:%M UTC'), commit $(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo unknown), LAMMPS $LV, load $(cut -d' ' -f1-3 /proc/loadavg), CPUs ${cpus:-unknown}, $REPS repetition(s) of $STEPS steps" > "$DATA/$sec.stamp"
}
# load SECTION VAR...: the stored tables of a section that did not run this time
load() {
  local sec=$1; shift
  if [ ! -f "$DATA/$sec.stamp" ]; then
    echo "no stored results for section $sec in $DATA: its tables say so" >&2
    for v in "$@"; do printf -v "$v" '%s' "(section $sec not run yet: \`tools/run-benchmarks.sh --only $sec\`)"; done
    return
  fi
  for v in "$@"; do printf -v "$v" '%s' "$(cat "$DATA/$v.md")"; done
}
if [ $QUICK = 1 ]; then NB=12; NP=10; NG=40; else NB=48; NP=40; NG=316; fi
NBONDS=$((3 * NB * NB * NB)); NPAIRS=$((3 * NP * NP * NP)); NGROUND=$((NG * NG))

CMD_B="\$LMP -in tools/bench/bonds.in -var n $NB -var steps $STEPS -var reps $REPS"
run() {    # run NAME INPUT ARGS...: one LAMMPS run, its log kept in $WORK/NAME.log
  local name=$1 input=$2; shift 2
  echo "== $name: $LMP -in tools/bench/$input $*" >&2
  (cd "$WORK" && "$LMP" -in "$B/$input" -log "$name.log" -screen none "$@") ||
    { echo "LAMMPS failed in $name; see below" >&2; tail -20 "$WORK/$name.log" >&2; exit 1; }
  grep -q '^Loop time' "$WORK/$name.log" || { echo "no timing in $name" >&2; exit 1; }
}
if want costs; then
  run bonds bonds.in -var n "$NB" -var steps "$STEPS" -var reps "$REPS"
  run bonds_bpm bonds.in -var n "$NB" -var steps "$STEPS" -var reps "$REPS" -var newton_bond off \
      -var styles "harmonic cement_zones bpm_spring"
  run pairs pairs.in -var n "$NP" -var steps "$STEPS" -var reps "$REPS"
  run ground ground.in -var n "$NG" -var steps "$STEPS" -var reps "$REPS"

  T_BONDS=$(python3 "$B/bench.py" "$WORK/bonds.log" Bond harmonic $NBONDS - \
            harmonic cement_zones cement_nodes cement_stateless cement_set viscoelastic viscoelastic_damped table quartic)
  T_BPM=$(python3 "$B/bench.py" "$WORK/bonds_bpm.log" Bond harmonic $NBONDS - \
          harmonic cement_zones bpm_spring)
  T_PAIRS=$(python3 "$B/bench.py" "$WORK/pairs.log" Pair harmonic_cut $NPAIRS - \
            harmonic_cut bumper gran_hooke)
  T_GROUND=$(python3 "$B/bench.py" "$WORK/ground.log" Modify wall_gran $NGROUND nve_only \
             wall_gran ground)

  save costs T_BONDS T_BPM T_PAIRS T_GROUND
else
  load costs T_BONDS T_BPM T_PAIRS T_GROUND
fi

# ---- friction between masses: pair_style bumper with friction against pair_style granular --------
# the same packing as pairs.in, jiggled; one run, styles round-robin: the frictionless bumper
# against harmonic/cut, the bumper with friction against granular hooke + mindlin (and
# linear_history, the tangential model closest to the bumper's)
if want friction; then
  run friction friction.in -var n "$NP" -var steps "$STEPS" -var reps "$REPS"
  T_FRIC_BASE=$(python3 "$B/bench.py" "$WORK/friction.log" Pair harmonic_cut $NPAIRS - \
                harmonic_cut bumper)
  T_FRIC=$(python3 "$B/bench.py" "$WORK/friction.log" Pair granular_mindlin $NPAIRS - \
           granular_mindlin bumper_friction granular_linear_history)
  save friction T_FRIC_BASE T_FRIC
else
  load friction T_FRIC_BASE T_FRIC
fi

# ---- the same bond costs on each LAMMPS the project supports ---------------------------------------
# VERSION_BUILDS: the plugin build folders to compare (default: build/ and build-20250204/, as
# tools/setup.sh makes them for LAMMPS 4Jul2026 and 4Feb2025); each brings its own lmp.
if want versions; then
  T_VERSIONS=""
  for vb in ${VERSION_BUILDS:-$ROOT/build $ROOT/build-20250204}; do
    [ -f "$vb/lammps.env" ] || { echo "== versions: no $vb/lammps.env, skipped" >&2; continue; }
    vlmp=$(sed -n 's/^export LMP="\(.*\)"$/\1/p' "$vb/lammps.env")
    # its own liblammps.so.0: the lammps.env sourced above put the default build's first on
    # LD_LIBRARY_PATH, and the other version's lmp then loaded it (and none of its plugin's styles)
    vlib=$(sed -n 's/^export LAMMPS_BUILD_DIR="\(.*\)"$/\1/p' "$vb/lammps.env")
    vname="bonds_$(basename "$vb")"
    echo "== $vname: $vlmp -in tools/bench/bonds.in" >&2
    vld="$vlib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
    (cd "$WORK" && LD_LIBRARY_PATH="$vld" LAMMPS_PLUGIN_PATH=$vb \
       "$vlmp" -in "$B/bonds.in" -log "$vname.log" -screen none \
       -var n "$NB" -var steps "$STEPS" -var reps "$REPS") ||
      { echo "LAMMPS failed in $vname" >&2; tail -20 "$WORK/$vname.log" >&2; exit 1; }
    T_VERSIONS+="**LAMMPS $(LD_LIBRARY_PATH="$vld" lammps_version "$vlmp")** (plugin build \`$(basename "$vb")\`):

$(python3 "$B/bench.py" "$WORK/$vname.log" Bond harmonic $NBONDS - \
  harmonic cement_zones cement_nodes cement_stateless cement_set table quartic)

"
  done
  [ -n "$T_VERSIONS" ] || T_VERSIONS="(no build folder of a second LAMMPS: run tools/setup.sh with LAMMPS_CEMENT_LAMMPS=20250204 CEMENT_BUILD_DIR=build-20250204 first)"
  save versions T_VERSIONS
else
  load versions T_VERSIONS
fi

# ---- instruction counts (callgrind: immune to the machine's load) -----------------------------
# inclusive instructions of each style's compute function, per evaluation (steps + 1 set-up call)
# 100 steps, so that the first evaluation (which records every bond's state once) weighs 1%
# cg NAME INPUT ARGS...: $LMP -in tools/bench/INPUT ARGS under callgrind, annotated (inclusive)
cg() {
  local name=$1 input=$2; shift 2
  echo "== callgrind $name" >&2
  (cd "$WORK" && valgrind --tool=callgrind --callgrind-out-file="cg.$name" \
      "$LMP" -in "$B/$input" -log "cg_$name.log" -screen none "$@" > /dev/null 2>&1) ||
    { echo "callgrind run $name failed" >&2; exit 1; }
  callgrind_annotate --inclusive=yes --threshold=100 "$WORK/cg.$name" 2> /dev/null > "$WORK/cg.$name.txt"
}
# ir NAME FUNCTION-REGEX: inclusive Ir of the first matching function of cg NAME
ir() {
  { grep -E "$2" "$WORK/cg.$1.txt" || echo 0; } | sed -n 1p | awk '{ gsub(",", "", $1); print $1 }'
}
CGN=12; CGS=100; CGNB=$((3 * CGN * CGN * CGN)); CGNG=$((40 * 40))
if ! want callgrind; then
  load callgrind T_CG
elif ! command -v valgrind > /dev/null || ! command -v callgrind_annotate > /dev/null; then
  T_CG="valgrind not found: no instruction counts"
else
  cg bonds_a bonds.in -var n $CGN -var steps $CGS -var reps 1 -var styles "harmonic cement_zones table quartic"
  cg bonds_b bonds.in -var n $CGN -var steps $CGS -var reps 1 -var styles "cement_nodes"
  cg bonds_c bonds.in -var n $CGN -var steps $CGS -var reps 1 -var styles "cement_stateless"
  cg bonds_d bonds.in -var n $CGN -var steps $CGS -var reps 1 -var styles "cement_set"
  cg bonds_e bonds.in -var n $CGN -var steps $CGS -var reps 1 -var styles "viscoelastic"
  cg bonds_f bonds.in -var n $CGN -var steps $CGS -var reps 1 -var styles "viscoelastic_damped"
  cg pairs pairs.in -var n 10 -var steps $CGS -var reps 1
  cg ground ground.in -var n 40 -var steps $CGS -var reps 1
  per() { awk -v a="$1" -v n="$2" -v s=$((CGS + 1)) 'BEGIN { printf "%.1f", a / n / s }'; }
  rat() { awk -v a="$1" -v b="$2" 'BEGIN { if (b > 0) printf "%.2f", a / b; else print "n/a" }'; }
  H=$(ir bonds_a 'BondHarmonic::compute\(int, int\)')
  CZ=$(ir bonds_a 'BondCement::compute\(int, int\)')
  CN=$(ir bonds_b 'BondCement::compute\(int, int\)')
  CS=$(ir bonds_c 'BondCement::compute\(int, int\)')
  CT=$(ir bonds_d 'BondCement::compute\(int, int\)')
  TB=$(ir bonds_a 'BondTable::compute\(int, int\)')
  QU=$(ir bonds_a 'BondQuartic::compute\(int, int\)')
  VE=$(ir bonds_e 'BondViscoelastic::compute\(int, int\)')
  VD=$(ir bonds_f 'BondViscoelastic::compute\(int, int\)')
  ST=$(ir bonds_a 'BondCement::store_state')
  LF=$(ir bonds_a 'BondCement::law_general')
  PH=$(ir pairs 'PairHarmonicCut::compute\(int, int\)')
  PB=$(ir pairs 'PairBumper::compute\(int, int\)')
  PG=$(ir pairs 'PairGranHookeHistory::compute\(int, int\)|PairGranHooke::compute\(int, int\)')
  GW=$(ir ground 'FixWallGran::post_force\(int\)')
  GG=$(ir ground 'FixGround::post_force\(int\)')
  T_CG="| compute function | instructions per evaluation | ratio to the built-in reference |
|---|---|---|
| BondHarmonic::compute | $(per "$H" "$CGNB") | 1 |
| BondCement::compute, zones (irreversible) | $(per "$CZ" "$CGNB") | $(rat "$CZ" "$H") |
| BondCement::compute, nodes (irreversible) | $(per "$CN" "$CGNB") | $(rat "$CN" "$H") |
| BondCement::compute, zones (stateless) | $(per "$CS" "$CGNB") | $(rat "$CS" "$H") |
| BondCement::compute, zones (instant set) | $(per "$CT" "$CGNB") | $(rat "$CT" "$H") |
| of which BondCement::law_general (zones: zone 3 and beyond) | $(per "$LF" "$CGNB") | $(rat "$LF" "$H") |
| of which BondCement::store_state (zones: the first evaluation of each bond) | $(per "$ST" "$CGNB") | $(rat "$ST" "$H") |
| BondViscoelastic::compute, undamped (the atoms' links; the column) | $(per "$VE" "$CGNB") | $(rat "$VE" "$H") |
| BondViscoelastic::compute, damped (the walls' links) | $(per "$VD" "$CGNB") | $(rat "$VD" "$H") |
| BondTable::compute | $(per "$TB" "$CGNB") | $(rat "$TB" "$H") |
| BondQuartic::compute | $(per "$QU" "$CGNB") | $(rat "$QU" "$H") |
| PairHarmonicCut::compute | $(per "$PH" "3000") | 1 |
| PairBumper::compute | $(per "$PB" "3000") | $(rat "$PB" "$PH") |
| PairGranHooke::compute | $(per "$PG" "3000") | $(rat "$PG" "$PH") |
| FixWallGran::post_force | $(per "$GW" "$CGNG") | 1 |
| FixGround::post_force | $(per "$GG" "$CGNG") | $(rat "$GG" "$GW") |

    valgrind --tool=callgrind \$LMP -in tools/bench/bonds.in -var n $CGN -var steps $CGS -var reps 1 -var styles \"harmonic cement_zones table quartic\"
    callgrind_annotate --inclusive=yes callgrind.out.*    # (likewise pairs.in -var n 10, ground.in -var n 40)

$CGNB bonds / 3000 contacts / 1600 masses, $CGS steps (+1 set-up evaluation); the bond laws
in the small-extension zones as above."
  save callgrind T_CG
fi

# ---- a bonded-particle solid: cement + bumper against LAMMPS's BPM styles ---------------------------
# LAMMPS's examples/bpm/impact scene (tools/bench/bpm_plate.in): bpm/spring's bond and pair styles,
# then cement + bumper with the same laws, from the same start, round-robin; the sections of the
# loop as ratios cement/bpm, and the instructions of the two pair styles (callgrind, 600 steps)
if [ $QUICK = 1 ]; then BPM_SIZE=(-var radius 6); BPM_STEPS=200; BPM_CG=50
else BPM_SIZE=(); BPM_STEPS=7500; BPM_CG=600; fi
if want bpm; then
  run bpm bpm_plate.in "${BPM_SIZE[@]}" -var steps $BPM_STEPS -var reps "$REPS"
  T_BPM_PLATE=$(python3 - "$WORK/bpm.log" "$B" <<'PY'
import statistics, sys
sys.path.insert(0, sys.argv[2])
import bench
import re
reps = [r for r in bench.by_rep(bench.sections(sys.argv[1])) if 'bpm' in r and 'cement' in r]
# the masses made for the first run (disk and ball), before any leave the box
made = [int(n) for n in re.findall(r'^Created (\d+) atoms', open(sys.argv[1]).read(), re.M)[:2]]
print(f'| part of the loop | cement + bumper / bpm/spring (median) | spread (min .. max) | repetitions | bpm/spring s | cement + bumper s |')
print('|---|---|---|---|---|---|')
for sec in ('Pair', 'Bond', 'Neigh', 'Modify', 'Loop'):
    rat = [r['cement'][sec] / r['bpm'][sec] for r in reps if r['bpm'].get(sec, 0) > 0]
    if not rat:
        continue
    tb = statistics.median(r['bpm'][sec] for r in reps)
    tc = statistics.median(r['cement'][sec] for r in reps)
    name = 'whole loop' if sec == 'Loop' else sec
    print(f'| {name} | {statistics.median(rat):.3f} | {min(rat):.3f} .. {max(rat):.3f} | {len(rat)} | {tb:.3g} | {tc:.3g} |')
print()
print(f'{sum(made)} masses, {reps[0]["bpm"]["steps"]} steps per run; times: LAMMPS\'s breakdown '
      '(medians over the repetitions).')
PY
)
  if command -v valgrind > /dev/null && command -v callgrind_annotate > /dev/null; then
    for st in bpm cement; do
      cg "plate_$st" bpm_plate.in "${BPM_SIZE[@]}" -var styles $st -var steps $BPM_CG -var reps 1
    done
    PBS=$(ir plate_bpm 'PairBPMSpring::compute\(int, int\)')
    PBU=$(ir plate_cement 'PairBumper::compute\(int, int\)')
    BBS=$(ir plate_bpm 'BondBPMSpring::compute\(int, int\)')
    BCE=$(ir plate_cement 'BondCement::compute\(int, int\)')
    T_BPM_PLATE+="

Instructions (callgrind, inclusive, $BPM_CG steps of each style alone: \`valgrind --tool=callgrind \$LMP -in tools/bench/bpm_plate.in -var styles bpm|cement -var steps $BPM_CG -var reps 1\`):

| compute function | instructions | ratio |
|---|---|---|
| PairBPMSpring::compute | $PBS | 1 |
| PairBumper::compute | $PBU | $(awk -v a="$PBU" -v b="$PBS" 'BEGIN { if (b > 0) printf "%.2f", a / b; else print "n/a" }') |
| BondBPMSpring::compute | $BBS | 1 |
| BondCement::compute | $BCE | $(awk -v a="$BCE" -v b="$BBS" 'BEGIN { if (b > 0) printf "%.2f", a / b; else print "n/a" }') |"
  fi
  STEPS=$BPM_STEPS save bpm T_BPM_PLATE
else
  load bpm T_BPM_PLATE
fi

# ---- whole scene: the Lego wall of inputs/large_wall.in on 1 and 2 ranks ------------------------
if [ $QUICK = 1 ]; then WARGS="-var nx 10 -var ny 2 -var nz 10"; WSTEPS=5; else WARGS=""; WSTEPS=20; fi
wall() {    # wall NP
  echo "== wall on $1 rank(s): mpirun -np $1 \$LMP -in tools/bench/wall_run.in $WARGS -var steps $WSTEPS" >&2
  # the resident memory a user measures: the largest rank's max RSS (GNU time's %M of mpirun;
  # without GNU time, Debian's package time, the column says so)
  local timer=()
  rm -f "$WORK/wall$1.rss"
  if [ -x /usr/bin/time ]; then timer=(/usr/bin/time -f %M -o "$WORK/wall$1.rss"); fi
  # shellcheck disable=SC2086
  (cd "$ROOT" && "${timer[@]}" \
      mpirun -np "$1" "$LMP" -in tools/bench/wall_run.in $WARGS -var steps $WSTEPS \
      -log "$WORK/wall$1.log" -screen none > /dev/null) ||
    { echo "wall on $1 ranks failed" >&2; tail -20 "$WORK/wall$1.log" >&2; exit 1; }
}
if want wall; then
  wall 1
  wall 2
  T_WALL=$(python3 - "$WORK" <<'PY'
import re, sys
w = sys.argv[1]
rows = {}
for np_ in (1, 2):
    txt = open(f'{w}/wall{np_}.log').read()
    part = txt[txt.index('BENCH wall'):]
    m = re.search(r'Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms', part)
    loop, steps, atoms = float(m.group(1)), int(m.group(3)), int(m.group(4))
    mem = re.findall(r'Per MPI rank memory allocation \(min/avg/max\) = \S+ \| (\S+) \|', part)[0]
    bonds = int(re.search(r'WALL_RUN masses \d+ bonds (\d+)', part).group(1))
    bond_t = float(re.search(r'^Bond\s+\|\s*\S+\s*\|\s*(\S+)', part, re.M).group(1))
    try:
        rss_kb = float(open(f'{w}/wall{np_}.rss').read().split()[-1])
    except OSError:
        rss_kb = float('nan')    # no /usr/bin/time
    rows[np_] = dict(loop=loop, steps=steps, atoms=atoms, mem=float(mem) * np_, bonds=bonds,
                     bond=bond_t, rss=rss_kb * 1024 * np_)
print('| ranks | masses | bonds | steps/s | simulated s per wall-clock s at 1 kHz | bond evaluations / s | Bond share of the step | resident memory per mass (bytes) | of which LAMMPS arrays | parallel efficiency |')
print('|---|---|---|---|---|---|---|---|---|---|')
for np_, r in rows.items():
    sps = r['steps'] / r['loop']
    eff = sps / (np_ * rows[1]['steps'] / rows[1]['loop'])
    print(f"| {np_} | {r['atoms']} | {r['bonds']} | {sps:.3g} | {sps / 1000:.3g} | {sps * r['bonds']:.3g} "
          f"| {100 * r['bond'] / r['loop']:.0f} % | {'-' if r['rss'] != r['rss'] else format(r['rss'] / r['atoms'], '.0f')} | {r['mem'] * 2**20 / r['atoms']:.0f} | {eff:.2f} |")
r = rows[1]
print()
print(f"Links one rank of this machine evaluates in real time at 1 kHz (bond evaluations per second "
      f"/ 1000): **{r['steps'] / r['loop'] * r['bonds'] / 1000:.3g}**, against the paper's about "
      f"3,000 links in real time at its 1 kHz on its 1997 hardware (Luciani & Godard 1997, section 6: \"des situations en temps réels pour les scènes comportant environ 3 milliers de liaisons\"). Our figure is for links and cement alone (no bumpers, no ground).")
PY
)
  save wall T_WALL
else
  load wall T_WALL
fi

# ---- whole scenes of the paper on 1 and 2 ranks ---------------------------------------------------
if want scenes; then
  echo "== scenes: tools/bench/scenes.sh" >&2
  T_SCENES=$(cd "$ROOT" && CEMENT_BUILD=$BUILD/cement-build "$B/scenes.sh" "${QUICK_ARG[@]}")
  save scenes T_SCENES
else
  load scenes T_SCENES
fi

# ---- real time: instant set on a network of mixed rest lengths, and the scenes --------------------
# (1) bond_style cement with r0 set against harmonic on the network with face diagonals (two rest
# lengths per type for the built-ins, one per bond for the set law), newton_bond on and off, timed
# (same run, round-robin) and in instructions (callgrind); (2) every scene on 1 core: its loop's
# split, neighbour builds, simulated s per CPU s and per wall-clock s (tools/bench/realtime.sh)
if [ $QUICK = 1 ]; then ND=8; else ND=36; fi
NDB=$((9 * ND * ND * ND))
if want realtime; then
  for nbo in on off; do
    run "diag_$nbo" bonds.in -var n "$ND" -var diag yes -var newton_bond "$nbo" -var steps "$STEPS" \
        -var reps "$REPS" -var styles "harmonic cement_zones cement_set"
  done
  T_RT_BONDS="newton_bond on:

$(python3 "$B/bench.py" "$WORK/diag_on.log" Bond harmonic $NDB - harmonic cement_zones cement_set)

newton_bond off:

$(python3 "$B/bench.py" "$WORK/diag_off.log" Bond harmonic $NDB - harmonic cement_zones cement_set)"
  if command -v valgrind > /dev/null && command -v callgrind_annotate > /dev/null; then
    # Each style twice, for CGS and 2 x CGS steps: the first gives the cost per evaluation over
    # CGS + 1 evaluations (the set-up one included: for cement_set it captures every rest length,
    # once in a bond's life), the difference the steady cost of one more evaluation (no set-up,
    # no first evaluation): what a long run pays per bond and step.
    T_RT_CG="| newton_bond | style | instructions per evaluation ($((CGS + 1)) evaluations) | ratio to harmonic | steady: per evaluation of the next $CGS steps | ratio to harmonic |
|---|---|---|---|---|---|"
    CGD=12; [ $QUICK = 1 ] && CGD=6
    CGDB=$((9 * CGD * CGD * CGD))
    for nbo in on off; do
      for st in harmonic cement_zones cement_set; do
        fn='BondCement::compute\(int, int\)'
        [ $st = harmonic ] && fn='BondHarmonic::compute\(int, int\)'
        for steps in $CGS $((2 * CGS)); do
          cg "d$nbo.$st.$steps" bonds.in -var n "$CGD" -var diag yes -var newton_bond "$nbo" \
              -var steps "$steps" -var reps 1 -var styles "$st"
        done
        v=$(ir "d$nbo.$st.$CGS" "$fn")
        v2=$(ir "d$nbo.$st.$((2 * CGS))" "$fn")
        if [ $st = harmonic ]; then href=$v; href2=$v2; fi
        T_RT_CG+="
| $nbo | $st | $(awk -v a="$v" -v n=$CGDB -v s=$((CGS + 1)) 'BEGIN { printf "%.1f", a / n / s }') | $(awk -v a="$v" -v b="$href" 'BEGIN { printf "%.2f", a / b }') | $(awk -v a="$v" -v c="$v2" -v n=$CGDB -v s=$CGS 'BEGIN { printf "%.1f", (c - a) / n / s }') | $(awk -v a="$v" -v c="$v2" -v b="$href" -v d="$href2" 'BEGIN { printf "%.2f", (d > b) ? (c - a) / (d - b) : 0 }') |"
      done
    done
    T_RT_CG+="

    valgrind --tool=callgrind \$LMP -in tools/bench/bonds.in -var n $CGD -var diag yes -var newton_bond on|off -var steps $CGS|$((2 * CGS)) -var reps 1 -var styles STYLE

$CGDB bonds; the first figure over $CGS steps + 1 set-up evaluation (which for \`cement_set\` captures every rest length), the steady one the difference between $((2 * CGS)) and $CGS steps, per bond and step."
  else
    T_RT_CG="valgrind not found: no instruction counts"
  fi
  echo "== real time: tools/bench/realtime.sh" >&2
  T_RT_SCENES=$(cd "$ROOT" && CEMENT_BUILD=$BUILD/cement-build "$B/realtime.sh" "${QUICK_ARG[@]}")
  save realtime T_RT_BONDS T_RT_CG T_RT_SCENES
else
  load realtime T_RT_BONDS T_RT_CG T_RT_SCENES
fi

# ---- speed against accuracy: the Figure 12 column -------------------------------------------------
if want accuracy12; then
  echo "== speed against accuracy: tools/bench/accuracy.sh" >&2
  T_ACC=$(cd "$ROOT" && CEMENT_BUILD=$BUILD/cement-build "$B/accuracy.sh" "$OUT" "${QUICK_ARG[@]}")
  save accuracy12 T_ACC
else
  load accuracy12 T_ACC
fi
if want accuracy15; then
  echo "== speed against accuracy: SCENE=fig15_lego_wall tools/bench/accuracy.sh" >&2
  T_ACC15=$(cd "$ROOT" && CEMENT_BUILD=$BUILD/cement-build SCENE=fig15_lego_wall "$B/accuracy.sh" "$OUT" \
            "${QUICK_ARG[@]}")
  save accuracy15 T_ACC15
else
  load accuracy15 T_ACC15
fi

# plot: median cost ratios against the built-in reference
for t in "$T_BONDS" "$T_BPM" "$T_PAIRS" "$T_GROUND"; do
  echo "$t" | awk -F'|' 'NR > 2 { gsub(/ /, "", $2); print $2, $3 }'
done | awk '!seen[$1]++' > "$WORK/ratios.dat"
PLOT=img/bench_cost_ratios.png
if command -v gnuplot > /dev/null; then
  gnuplot <<GP
set terminal pngcairo size 900,420 noenhanced
set output "$OUT/$PLOT"
set style fill solid 0.6
set boxwidth 0.6
set ylabel "time / built-in reference (same run, median; harmonic, harmonic_cut, wall_gran = 1)"
set xtics rotate by -30
set grid ytics
set yrange [0:*]
set title "lammps-cement: cost against LAMMPS built-ins ($(date -u +%F))"
plot "$WORK/ratios.dat" using 0:2:xtic(1) with boxes notitle, 1 with lines lt 2 notitle
GP
fi

CPU=$(lscpu | sed -n 's/^Model name: *//p' | sed -n 1p)
NCPU=$(nproc --all)
MEM=$(free -g | awk '/^Mem:/ { print $2 " GB" }')
LOAD=$(cut -d' ' -f1-3 /proc/loadavg)
GITREV=$(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo unknown)
{
cat <<MD
# Benchmarks

<!-- doc-test: skip-file its commands are the benchmarks themselves (minutes to hours); ctest bench.quick runs them on tiny sizes -->

Generated by \`tools/run-benchmarks.sh$([ $QUICK = 1 ] && echo " --quick")\` on $(date -u '+%F %H:%M UTC')
(commit $GITREV). Do not edit by hand: rerun the script (\`--only SECTIONS\` reruns some
sections and keeps the others' stored results). Each section was last run:

$(for sec in $SECTIONS; do echo "- $(cat "$DATA/$sec.stamp" 2>/dev/null || echo "$sec: not run yet")"; done)

**Machine**: $CPU, $NCPU cores, $MEM RAM, load average at the start $LOAD (a shared machine:
other work was running, hence ratios in the same run rather than absolute times).
LAMMPS: $LV, OMP_NUM_THREADS=1; 1 MPI rank except where a table says otherwise.

Every cost below is a **ratio measured in the same LAMMPS run**: the styles are run one after the
other on the same atoms, round-robin, $REPS repetition(s) of $STEPS steps each; the ratio is formed
within each repetition, then the median and the spread (min .. max) are given. Times are LAMMPS's
own timing breakdown (the Bond, Pair or Modify line, average over ranks). The "ns per evaluation"
column is the median absolute time divided by steps and by the number of bonds / contacts /
masses: it depends on the machine's load and is given only as an order of magnitude.

![cost ratios]($PLOT)

## Bonds: bond_style cement against the built-ins

$NBONDS bonds (periodic simple-cubic lattice, ${NB}^3 masses, 6 bonds each, no pairs), every bond
evaluated at every step, none breaking; small thermal motion, so the bonds go back and forth across
their rest length (stop zone / cohesion zone). \`newton on on\`:

    $CMD_B

$T_BONDS

\`cement_zones\` is the 4-zone law, \`cement_nodes\` the same law given as 6 nodes,
\`cement_stateless\` the 4-zone law in \`mode stateless\`, \`cement_set\` the 4-zone law with
\`r0 set\` (instant set: a rest length per bond, as in the paper's scenes); \`table\` is the harmonic law tabulated by
\`bond_write\` (2000 points, linear); \`quartic\` is LAMMPS's breakable quartic bond.

bpm/spring (breaking on) needs \`newton on off\`, so it has a run of its own, with its own harmonic
reference:

    $CMD_B -var newton_bond off -var styles "harmonic cement_zones bpm_spring"

$T_BPM

Target: cement <= 1.10x harmonic.

### The same on each LAMMPS version

The first run above, with each plugin build's own LAMMPS in turn (\`--only versions\`; the
build folders are \`VERSION_BUILDS\`, by default \`build\` and \`build-20250204\`):

$T_VERSIONS

## Bumpers: pair_style bumper against harmonic/cut and gran/hooke

$NPAIRS contacts (periodic simple-cubic lattice of ${NP}^3 spheres of diameter 1.05 lattice
spacings, each overlapping its 6 neighbours), the same linear repulsion in the three styles:

    \$LMP -in tools/bench/pairs.in -var n $NP -var steps $STEPS -var reps $REPS

$T_PAIRS

Target: bumper <= 1.05x harmonic/cut.

## Ground: fix ground against fix wall/gran hooke/history

$NGROUND masses on the plane z = 0, each pressed in by 1% of its radius and sliding (friction
history active). Modify time minus that of a run with fix nve alone:

    \$LMP -in tools/bench/ground.in -var n $NG -var steps $STEPS -var reps $REPS

$T_GROUND

Target: ground <= 1.0x wall/gran.

## Friction between masses: pair_style bumper with friction against pair_style granular

The packing of the bumper table ($NPAIRS contacts of ${NP}^3 spheres), jiggled (\`velocity
create 0.05\`: contacts stick and slide), the same normal law k (L - r) with damping, the same
tangential spring kt and coefficient mu. pair_style granular needs \`atom_style sphere\` and
integrates no torques here (fix nve), but computes them; the bumper's masses have none. One run,
styles round-robin:

    \$LMP -in tools/bench/friction.in -var n $NP -var steps $STEPS -var reps $REPS

The frictionless bumper in the same run (its path is unchanged by the friction option; target
<= 1.05x harmonic/cut):

$T_FRIC_BASE

With friction (\`pair_coeff * * k L gamma kt KT gamma_t GAMMA mu_s MU mu_d MU\` against
\`pair_coeff * * hooke k gamma tangential mindlin KT 1.0 MU damping mass_velocity\`; target
<= 1.0x granular mindlin):

$T_FRIC

## A bonded-particle solid: cement and bumpers against LAMMPS's BPM styles

The scene of LAMMPS's \`examples/bpm/impact/in.bpm.impact.spring\` (a disk of masses on an fcc
lattice bonded to their 12 neighbours, struck by a bonded ball: 11118 masses, 7500 steps of
0.1), with \`special_bonds lj 0 1 1 coul 1 1 1\`: the bonded pairs stay in the neighbour lists,
masked, and nearly every listed neighbour is one. Once with bpm/spring's bond and pair styles
(\`bond_style bpm/spring smooth no\`, no bond damping), once with \`bond_style cement
special/update yes\` (zones k1 = k2 = 1, \`r0 set\`, breaking at the same strain in tension) and
\`pair_style bumper\` with bpm/spring's pair stiffness, threshold and damping; both from the same
start, round-robin, $REPS repetition(s):

    \$LMP -in tools/bench/bpm_plate.in -var steps $BPM_STEPS -var reps $REPS${BPM_SIZE[*]:+ ${BPM_SIZE[*]}}

$T_BPM_PLATE

Targets: Pair <= 1.1x pair bpm/spring, the whole loop <= 1.05x.

## Instruction counts (callgrind)

The machine is shared and its load varies by a factor of several between runs (see the spreads
above): the instruction counts below do not depend on it.

$T_CG

## Whole scene: the Lego wall on 1 and 2 ranks

\`inputs/large_wall.in\` (masses, links and cement made in LAMMPS), then $WSTEPS steps of free
motion (fix nve; links and cement, no bumpers, no ground), from LAMMPS's Loop time. "Simulated s
per wall-clock s at 1 kHz" is steps/s / 1000 (the paper's 1 ms step); memory per mass is what a
user measures, the resident memory (the largest rank's maximum resident set size, \`/usr/bin/time
-v\`'s "Maximum resident set size", times the ranks) divided by the masses, beside LAMMPS's own
per-rank allocation ("Per MPI rank memory allocation") summed the same way.

    mpirun -np 1 \$LMP -in tools/bench/wall_run.in $WARGS -var steps $WSTEPS
    mpirun -np 2 \$LMP -in tools/bench/wall_run.in $WARGS -var steps $WSTEPS

$T_WALL

## Whole scenes of the paper on 1 and 2 ranks

Each scene at its own defaults (\`inputs/fig11.in\` .. \`fig15_lego_wall.in\`, pictures off), timed
by its SUMMARY line (the strike phase$([ $QUICK = 1 ] && echo ", quick mode: 0.02 s of it")):

    mpirun -np 1 \$LMP -in inputs/fig12.in -var frames 0      # likewise -np 2 and the other scenes

$T_SCENES

These scenes have a few hundred to about 1,500 masses, so on 2 ranks the communication of every
step weighs against the halved work: compare the steps/s of the two rows of each scene. The outcome
columns show whether 1 and 2 ranks agree.

## Real time: the instant-set cement on a network of mixed rest lengths

A periodic simple-cubic lattice of ${ND}^3 masses with its edges and face diagonals as bonds
($NDB bonds, rest lengths a and a sqrt(2): two bond types for \`harmonic\` and the fixed-r0
\`cement_zones\`, one rest length per bond for \`cement_set\`), timed in one run as above:

    \$LMP -in tools/bench/bonds.in -var n $ND -var diag yes -var newton_bond on|off -var steps $STEPS -var reps $REPS -var styles "harmonic cement_zones cement_set"

$T_RT_BONDS

Instruction counts of the same (callgrind, inclusive, per bond evaluation):

$T_RT_CG

Targets: \`cement_set\` <= 1.10x harmonic, \`cement_zones\` <= 1.05x.

## Real time: the scenes on one core

Each scene's strike (its last run) on 1 MPI rank, at its defaults and with the faster choices of
the speed-accuracy tables below: LAMMPS's breakdown of the loop time (% of it), the neighbour-list
builds, simulated seconds per CPU second (loop time x LAMMPS's CPU use: what the strike costs on
a core of its own) and per wall-clock second (what one waited, on this shared machine), the
outcome:

    CASES="fig15_lego_wall:atoms=rigid,dt=1e-3 ..." tools/bench/realtime.sh     # runs: \$LMP -in inputs/fig15_lego_wall.in -var frames 0 -var atoms rigid -var dt 1e-3

$T_RT_SCENES

Targets: Pair + Bond >= 75 % of the loop in every scene; the walls >= 1 simulated s per s at their
defaults and >= 5 with the fastest model that keeps the outcome; the columns >= 10.

## Speed against accuracy: the Figure 12 column

\`inputs/fig12.in\` (the column of \`inputs/column.in\` with cement fig12, struck by the pendulum),
each choice over an ensemble of five strikes (\`-var member 1..5\`: the release angle + 0.05 (k - 3)
degrees; the fracture is chaotic: one run's count is a sample), everything else at the scene's
defaults (dt = 1e-4 s, 5e-5 s before 22 Dec 2026; deformable atoms, irreversible cement, bumpers between atoms, a 0.05 kg bob
released at 90 degrees hitting at 0.55 of the height, air = 1e-4 N s/m, bumper_k = 500 N/m,
bumper_gamma = 0.01 N s/m, bob_gamma = 0.1, ground_gamma = 0.05, links
undamped). Outcome and cost from the scene's SUMMARY line (0.9 simulated s of strike$([ $QUICK = 1 ] && echo "; quick mode: 0.05 s only, one run each")):
broken cement bonds and fragments (ensemble mean and range), the time after the release of the
first break and of 50 % and 90 % of the final count (to one timestep), the energy error (largest
|E(t) - E(release)| over the strike of the ledger kinetic + potential + compute cement/dissipated
+ air, divided by the bob's energy at the bottom of its swing, 0.147 J), all three as medians,
and the median CPU time of the strike (its loop time times LAMMPS's CPU use: the machine may be
shared) with its ratio to the default's first row; the last row repeats the default. "damping
off" = \`bumper_gamma=0,bob_gamma=0,ground_gamma=0,air=0\`; \`atoms=rigid\` = each atom one
\`fix rigid\` body, its links off (doc/scenes.md).

    tools/bench/accuracy.sh OUTDIR      # runs: \$LMP -in inputs/fig12.in -var frames 0 -var dt 1e-4 ...

$T_ACC

![Figure 12 column against the timestep](img/bench_accuracy_fig12.png)

![Figure 12 column: outcome against cost](img/bench_accuracy_fig12_choices.png)

## Speed against accuracy: the Lego wall of Figure 15

\`inputs/fig15_lego_wall.in\` (\`inputs/scene_wall.in\`: 24 Lego atoms, 1272 masses, bottom row on
breakable foundations, dry friction, built by assembly, cement wall15, a 5 kg projectile at 1 m/s,
1.5 simulated s), everything else at the scene's defaults (dt = 1e-4 s, link_gamma = 1.8 N s/m,
bumper_gamma = 0.2, proj_gamma = 0.1, ground_gamma = 5; before 22 Dec 2026, commit f88090b:
5e-5 s, 2 and 4.5), each choice over three strikes
(\`-var member 2, 3, 4\`: the projectile's speed x 0.9985, 1, 1.0015; with \`atoms=rigid\` the wall is
assembled of deformable atoms at build_dt 1e-4 s, then each atom made one rigid body; \`bumpers=all\` cannot be assembled);
columns as above, the energy error relative to the projectile's kinetic energy (2.5 J); "damping
off" = \`bumper_gamma=0,link_gamma=0,proj_gamma=0,ground_gamma=0\`:

    SCENE=fig15_lego_wall tools/bench/accuracy.sh OUTDIR   # runs: \$LMP -in inputs/fig15_lego_wall.in -var frames 0 -var dt 5e-5 ...

$T_ACC15

![Lego wall against the timestep](img/bench_accuracy_fig15_lego_wall.png)

![Lego wall: outcome against cost](img/bench_accuracy_fig15_lego_wall_choices.png)
MD
[ -f "$B/notes.md" ] && cat "$B/notes.md"
} > "$OUT/benchmarks.md"
echo "wrote $OUT/benchmarks.md" >&2

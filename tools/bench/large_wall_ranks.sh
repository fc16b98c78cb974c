#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
# The large wall's strike on 1 rank, 2 ranks and 1 rank of 2 threads, without and with huge
# pages for malloc (GLIBC_TUNABLES=glibc.malloc.hugetlb=1), from a restart file written once.
# On a shared machine the LAMMPS processes are raised to SCHED_FIFO once they are past MPI_Init
# (an RT rank polling for the launcher, which is not RT, would starve it): other jobs keep the
# 5 % the kernel's RT throttling leaves them. A 1-rank run keeps the other core busy with an RT
# spin loop. Needs root (chrt). Prints one line a run: the strike's loop time and its Bond and
# Comm (min avg max over ranks) from the run's log.
#   tools/bench/large_wall_ranks.sh COLUMNS T_STRIKE TAG [MODES] [THPS]
#   e.g. tools/bench/large_wall_ranks.sh 1887 0.02 A "r1 r2 t2" "0 1"
# MODES: r1 (1 rank, core 0, the other core spun), r1n (1 rank, the other core left to others),
# r2 (2 ranks), t2 (1 rank, -sf omp -pk omp 2), h2 (two independent 1-rank runs of the whole
# wall at once, one on each core: what the machine gives two ranks that never communicate, the
# ceiling of r2's efficiency, r1's loop / h2's). THPS: 0 (default malloc), 1 (huge pages).
# BYMODE=1: each mode without and with huge pages in turn (else all modes without, then with).
# The restart file (DIR/wCOLUMNS.restart, DIR=${OUT:-/tmp/large_wall_ranks}) is written first
# if missing: the wall of 10 rows, settled for 0.05 s, cemented.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
root=$PWD
source build/lammps.env
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
c=$1 ts=$2 tag=$3 modes=${4:-r1 r2 t2} thps=${5:-0 1}
out=${OUT:-/tmp/large_wall_ranks}
mkdir -p "$out"
cd "$out"
scene=$root/inputs/large_wall_scene.in
base=(-var rows 10 -var columns "$c" -var frames 0 -var selfweight no)
[ -f "w$c.restart" ] || "$LMP" -log none -in "$scene" "${base[@]}" -var settle_max 0.05 -var t_strike 0.001 \
  -var restart "$out/w$c.restart" -var name "w$c" > "w$c.out" 2>&1
C=("${base[@]}" -var t_strike "$ts" -var resume "$out/w$c.restart")
sp=
trap '[ -n "$sp" ] && kill $sp 2>/dev/null || true' EXIT
raise() {
  for _ in $(seq 1 300); do grep -q "^LAMMPS (" "$1.out" 2>/dev/null && break; sleep 0.05; done
  sleep 0.2
  for p in $(pgrep -f "lmp .*-var name $1( |$)"); do chrt -a -f -p 10 "$p"; done
}
one() {   # name, huge pages (0/1), mode
  local name=$1 tun="" mode=$3 pid
  [ "$2" = 1 ] && tun="glibc.malloc.hugetlb=1"
  local run=(-log none -in "$scene" "${C[@]}" -var name "$name")
  case $mode in
    r1|r1n) GLIBC_TUNABLES=$tun mpirun -np 1 --cpu-set 0 --bind-to core -x GLIBC_TUNABLES "$LMP" "${run[@]}" > "$name.out" 2>&1 &
       pid=$!
       raise "$name"
       if [ "$mode" = r1 ]; then chrt -f 10 taskset -c 1 sh -c 'while :; do :; done' > /dev/null 2>&1 & sp=$!; fi
       wait $pid; [ -z "$sp" ] || kill "$sp"; sp= ;;
    r2) GLIBC_TUNABLES=$tun mpirun -np 2 --bind-to core -x GLIBC_TUNABLES "$LMP" "${run[@]}" > "$name.out" 2>&1 &
       pid=$!; raise "$name"; wait $pid ;;
    t2) GLIBC_TUNABLES=$tun mpirun -np 1 --bind-to none -x GLIBC_TUNABLES -x OMP_NUM_THREADS=2 "$LMP" -sf omp -pk omp 2 "${run[@]}" > "$name.out" 2>&1 &
       pid=$!; raise "$name"; wait $pid ;;
    h2) local k pids=()
       for k in 0 1; do
         GLIBC_TUNABLES=$tun mpirun -np 1 --cpu-set $k --bind-to core -x GLIBC_TUNABLES "$LMP" \
           -log none -in "$scene" "${C[@]}" -var name "${name}_$k" > "${name}_$k.out" 2>&1 &
         pids+=($!)
       done
       raise "${name}_0"; raise "${name}_1"; wait "${pids[@]}"
       report "${name}_0" "$2" "$mode"; report "${name}_1" "$2" "$mode"; return ;;
    *) echo "unknown mode $mode (r1, r1n, r2, t2, h2)" >&2; exit 2 ;;
  esac
  report "$name" "$2" "$mode"
}
report() {   # name, huge pages, mode: one line from the run's log
  local name=$1 log=$1/log.lammps
  echo "$name masses $(grep -o 'masses [0-9]*' "$name.out" | tail -1 | cut -d' ' -f2) mode $3 hugepages $2" \
    "loop $(grep 'Loop time' "$log" | tail -1 | awk '{print $4, "s", $9, "steps"}')" \
    "bond [$(grep '^Bond  ' "$log" | tail -1 | awk -F'|' '{print $2 $3 $4}' | tr -s ' ')]" \
    "comm [$(grep '^Comm  ' "$log" | tail -1 | awk -F'|' '{print $2 $3 $4}' | tr -s ' ')] $(date -u +%H:%M:%S)"
}
if [ -n "${BYMODE:-}" ]; then
  for mode in $modes; do for thp in $thps; do one "${tag}_c${c}_${mode}_thp$thp" "$thp" "$mode"; done; done
else
  for thp in $thps; do for mode in $modes; do one "${tag}_c${c}_${mode}_thp$thp" "$thp" "$mode"; done; done
fi

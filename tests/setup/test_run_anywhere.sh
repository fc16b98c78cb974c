#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
# The scenes run from any working folder (doc/scenes.md, "Where the scenes run and write"): from a
# fresh temporary folder, with only the environment of build/lammps.env (LMP,
# LAMMPS_PLUGIN_PATH, LAMMPS_POTENTIALS), Figure 12 by its absolute path and the own arch find
# their includes, the builder and the plotter, write their files into a folder of the working
# folder named after the scene, and nothing into the repository's inputs/out/.
#
#   tests/setup/test_run_anywhere.sh      (after: source build/lammps.env; about 5 s)
set -euo pipefail
REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
[ -n "${LMP:-}" ] || { echo "LMP is not set (source build/lammps.env)" >&2; exit 1; }
[ -n "${LAMMPS_POTENTIALS:-}" ] || { echo "LAMMPS_POTENTIALS is not set (source build/lammps.env)" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
stamp=$tmp/stamp
touch "$stamp"
cd "$tmp"

"$LMP" -in "$REPO/inputs/fig12.in" -var t_strike 0.05 -log none > fig12.out 2>&1 \
  || { tail -n 20 fig12.out >&2; fail "fig12.in from $tmp stopped"; }
grep -q '^SUMMARY scene fig12 ' fig12.out || fail "fig12: no SUMMARY line"
for f in log.lammps column.data history.txt frame.000500.png; do
  [ -s "fig12/$f" ] || fail "fig12: no fig12/$f in the working folder"
done
if command -v gnuplot > /dev/null; then
  [ -s fig12/history.png ] || fail "fig12: the plotter (tools/plot_scene.sh) made no history.png"
fi
! grep -q 'Cannot open\|not found' fig12.out || fail "fig12: $(grep -m1 'Cannot open\|not found' fig12.out)"

"$LMP" -in "$REPO/inputs/own/arch.in" -var t_load 0.01 -log none > arch.out 2>&1 \
  || { tail -n 20 arch.out >&2; fail "own/arch.in from $tmp stopped"; }
grep -q '^SUMMARY scene arch ' arch.out || fail "arch: no SUMMARY line"
[ -s own_arch/log.lammps ] || fail "arch: no own_arch/log.lammps in the working folder"

# nothing written into the repository's scene folders by these runs
if [ -d "$REPO/inputs/out" ] && [ -n "$(find "$REPO/inputs/out" -newer "$stamp" -print -quit)" ]; then
  fail "a run wrote into $REPO/inputs/out: $(find "$REPO/inputs/out" -newer "$stamp" | head -n 3)"
fi
echo "scenes ran from $tmp"

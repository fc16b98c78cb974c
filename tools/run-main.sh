#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
# The main job: set everything up on a fresh machine, then run the main scene end to end.
#   tools/run-main.sh [input.in] [extra lmp args...]     (default: the scene named below)
# Pictures and logs go to inputs/out/<scene>/ (git ignores it; a scene run by hand writes into
# a folder of the current working folder instead: doc/scenes.md).
set -euo pipefail
REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
MAIN_SCENE=inputs/fig12.in    # the paper's Figure 12: a cemented column broken by a pendulum
BUILD=${CEMENT_BUILD_DIR:-$REPO/build}
bash "$REPO/tools/setup.sh"
# shellcheck source=/dev/null
source "$BUILD/lammps.env"
cd "$REPO"
input=${1:-$MAIN_SCENE}
[ $# -gt 0 ] && shift
scene=$(basename "$input" .in)
out=$REPO/inputs/out/$scene
mkdir -p "$out"
rc=0
"$LMP" -in "$input" -var out "$out" -log "$out/log.lammps" -screen none "$@" || rc=$?
grep -E '^(SUMMARY|ERROR|WARNING|NOTE)' "$out/log.lammps" || true
[ "$rc" -eq 0 ] || { echo "the scene failed (exit $rc): see $out/log.lammps" >&2; exit 1; }
echo "pictures and log: $out/ (frame.*.png, history.png, log.lammps)"

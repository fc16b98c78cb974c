#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
# Every shell script of the project parses (bash -n) and passes shellcheck.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
mapfile -t scripts < <(ls tools/*.sh tools/bench/*.sh tests/setup/*.sh tests/intree/*.sh .ci/run)
for f in "${scripts[@]}"; do bash -n "$f"; done
command -v shellcheck >/dev/null || { echo "shellcheck is not installed (tools/setup.sh installs it)" >&2; exit 1; }
shellcheck -x "${scripts[@]}"
echo "${#scripts[@]} scripts: bash -n and shellcheck clean"

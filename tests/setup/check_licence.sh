#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
# Every source of the project carries its licence: the GPL-2 text in LICENSE, the LAMMPS-style
# notice at the top of every C++ file, an SPDX line in every script and CMake file.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
fail=0
if ! grep -q 'GNU GENERAL PUBLIC LICENSE' LICENSE || ! grep -q 'Version 2, June 1991' LICENSE; then
  echo "LICENSE is not the GPL-2 text" >&2; fail=1
fi
n=0
while IFS= read -r f; do
  n=$((n + 1))
  case "$f" in
    *.cpp|*.h)
      head -n 8 "$f" | grep -q 'GNU General Public License' \
        || { echo "$f: no licence notice in its first 8 lines" >&2; fail=1; } ;;
    *)
      head -n 3 "$f" | grep -q 'SPDX-License-Identifier: GPL-2.0-only' \
        || { echo "$f: no SPDX-License-Identifier line in its first 3 lines" >&2; fail=1; } ;;
  esac
done < <(git ls-files | grep -E '\.(cpp|h|sh|py|pl|cmake)$|(^|/)CMakeLists\.txt$|^\.ci/run$')
[ "$fail" -eq 0 ] || exit 1
echo "$n sources carry the GPL-2 notice"

#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
# Runs a command inside the Debian sid chroot that tools/setup.sh --kokkos builds in the cache
# when the host cannot build Kokkos (provide_sid_chroot in setup.sh):
#
#   tools/sid-chroot.sh ROOT CMD ARGS...
#
# in the working folder of the caller, with this clone, the cache (LAMMPS_CEMENT_CACHE), /tmp and
# /dev bind-mounted at the same paths inside ROOT, and /proc mounted. The mounts are made in a
# mount namespace of the command's own (unshare --mount, propagation private): no other process
# of the host sees them, and they are unmounted when the command ends (the trap below unmounts
# them first, in reverse order, however the command ends). Needs root (as setup.sh does).
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: $0 ROOT CMD ARGS..." >&2; exit 2; }
REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
CACHE=${LAMMPS_CEMENT_CACHE:-/var/cache/lammps-cement}
ROOT=$(cd "$1" && pwd)
shift
[ -x "$ROOT/usr/bin/env" ] || { echo "sid-chroot: $ROOT is not a chroot (no usr/bin/env)" >&2; exit 2; }
command -v unshare >/dev/null || { echo "sid-chroot: unshare (util-linux) not found" >&2; exit 2; }
CHROOT=$(command -v chroot) || { echo "sid-chroot: chroot (coreutils) not found" >&2; exit 2; }

if [ -z "${SID_CHROOT_INSIDE:-}" ]; then
  SID_CHROOT_INSIDE=1 exec unshare --mount --propagation private bash "${BASH_SOURCE[0]}" "$ROOT" "$@"
fi

# in the new mount namespace
mounted=()
# shellcheck disable=SC2317  # (run by the trap)
cleanup() {
  local i
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do umount -l "${mounted[i]}" 2>/dev/null || true; done
}
trap cleanup EXIT
bind() { # bind HOST_PATH: the same path inside ROOT
  mkdir -p "$ROOT$1"
  mount --bind "$1" "$ROOT$1"
  mounted+=("$ROOT$1")
}
mount -t proc proc "$ROOT/proc"; mounted+=("$ROOT/proc")
bind /dev
[ ! -d /dev/shm ] || { mount --bind /dev/shm "$ROOT/dev/shm"; mounted+=("$ROOT/dev/shm"); }  # Open MPI's shared memory
bind /tmp
bind "$CACHE"
bind "$REPO"
here=$PWD
[ -d "$ROOT$here" ] || { echo "sid-chroot: the working folder $here is not inside the chroot (only $REPO, $CACHE and /tmp are)" >&2; exit 2; }
# the host's library path and plugin path name host libraries the chroot's programs must not load
rc=0
# shellcheck disable=SC2016  # ($1 and $@ are the inner shell's)
env -u LD_LIBRARY_PATH -u LAMMPS_PLUGIN_PATH PATH=/usr/local/bin:/usr/bin:/bin \
  "$CHROOT" "$ROOT" /bin/sh -c 'cd "$1" && shift && exec "$@"' sh "$here" "$@" || rc=$?
exit "$rc"

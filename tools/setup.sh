#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
# lammps-cement set-up: the one path both README commands go through.
#
#   tools/setup.sh               install what is missing, provide a LAMMPS, build the plugin and tests
#   tools/setup.sh --fetch-only  only fetch, check and patch the LAMMPS source into the cache
#   tools/setup.sh --in-tree [-- CMD ARGS...]
#                                build LAMMPS with the package inside its tree, as src/CEMENT
#                                (build_in_tree below), write build/lammps-intree.env (LMP_INTREE);
#                                then run CMD, if given, while no one else may rebuild it
#   tools/setup.sh --kokkos [-- CMD ARGS...]
#                                the same with LAMMPS's KOKKOS package (the /kk styles), in a cache
#                                folder of its own, against Kokkos built into the cache (provide_kokkos
#                                below), write build/lammps-intree-kokkos.env (LMP_KOKKOS); never part
#                                of the two README commands. KOKKOS_BACKEND=openmp (default: the OpenMP
#                                and Serial back-ends) or cuda (CUDA and Serial, tools/check-gpu.sh);
#                                KOKKOS_DIR=/path/to/prefix uses a Kokkos installed there instead.
#                                Where Debian's Kokkos source cannot be fetched, Debian sid's
#                                libkokkos-dev in a sid chroot in the cache (provide_sid_chroot;
#                                KOKKOS_SID_CHROOT=1 asks for it): LMP_KOKKOS is then
#                                build/lmp-kokkos, which runs that LAMMPS in the chroot.
#
# Which LAMMPS: LAMMPS_CEMENT_LAMMPS=20260704 (LAMMPS 4Jul2026, the default) or 20250204 (4Feb2025,
# Debian stable's). The plugin and tests are built into CEMENT_BUILD_DIR (default build/).
#
# Where LAMMPS comes from, in order:
#   1. LAMMPS_SOURCE_DIR=/path/to/lammps   a user's own source tree (it is built into the cache,
#      unless LAMMPS_BUILD_DIR names a build of that tree with liblammps.so and lmp in it);
#   2. Debian's `lammps` source package of that version (select_lammps below), fetched with
#      `apt-get source` through a private, temporary deb-src list whose URI is read from this
#      machine's own apt sources, its tarball checked against a pinned SHA256, then patched with
#      tools/lammps-patches/<version>/*.patch (each says why, and whether upstream has it).
# The LAMMPS build is cached outside the clone in ${LAMMPS_CEMENT_CACHE:-/var/cache/lammps-cement},
# keyed by LAMMPS version, patches and configuration; it is rebuilt only when that key changes.
#
# On success it writes build/lammps.env (LMP, LAMMPS_SOURCE_DIR, LAMMPS_BUILD_DIR, LAMMPS_PLUGIN_PATH,
# LAMMPS_POTENTIALS, MPIRUN) for the other scripts to source.
set -euo pipefail

REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
CACHE=${LAMMPS_CEMENT_CACHE:-/var/cache/lammps-cement}
JOBS=${JOBS:-$(nproc)}
BUILD=${CEMENT_BUILD_DIR:-$REPO/build}   # the plugin and tests
case "$BUILD" in /*) ;; *) BUILD="$PWD/$BUILD" ;; esac

# The LAMMPS versions we support, each Debian's source package with its tarball pinned by SHA256.
# LAMMPS_CEMENT_LAMMPS picks one (default: the newest); patches/<tag>/*.patch are applied to it.
SUPPORTED_LAMMPS=(20260704 20250204)
select_lammps() {
  case "$1" in
    20260704) # LAMMPS 4Jul2026 (Debian forky/sid)
      DEB_VERSION=20260704+dfsg-2 DEB_SUITE=sid DEB_TARBALL=lammps_20260704+dfsg.orig.tar.gz
      DEB_SHA256=cddbc45a047416bd48a4a0b87f24a5b61b3446982b74d18cafe619c22b17eb62
      DEB_TOPDIR=.  LAMMPS_VERSION_STRING="4 Jul 2026"  # (this tarball has no top folder)
      VERSION_CMAKE_FLAGS=(-D PKG_GRAPHICS=on) ;;  # dump image moved to the GRAPHICS package
    20250204) # LAMMPS 4Feb2025 (Debian trixie, stable)
      DEB_VERSION=20250204+dfsg.1-2 DEB_SUITE=trixie DEB_TARBALL=lammps_20250204+dfsg.1.orig.tar.xz
      DEB_SHA256=3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7
      DEB_TOPDIR=lammps-4Feb2025  LAMMPS_VERSION_STRING="4 Feb 2025"
      VERSION_CMAKE_FLAGS=() ;;
    *) die "LAMMPS_CEMENT_LAMMPS=$1 is not supported; choose one of: ${SUPPORTED_LAMMPS[*]}" ;;
  esac
  LAMMPS_TAG=$1
  LAMMPS_CMAKE_FLAGS+=("${VERSION_CMAKE_FLAGS[@]}")
}
DEB_PKG=lammps
PATCH_DIR="$REPO/tools/lammps-patches"

# The LAMMPS configuration. Changing anything here changes the cache key.
LAMMPS_CMAKE_FLAGS=(
  -D CMAKE_BUILD_TYPE=Release
  -D BUILD_SHARED_LIBS=on
  -D BUILD_MPI=on
  -D BUILD_OMP=on -D PKG_OPENMP=on   # threads: the /omp styles (doc/accelerated.md)
  -D LAMMPS_EXCEPTIONS=on
  -D WITH_PNG=on -D WITH_JPEG=on -D WITH_GZIP=on -D WITH_FFMPEG=off
  -D DOWNLOAD_POTENTIALS=off
  -D PKG_PLUGIN=on -D PKG_MOLECULE=on -D PKG_GRANULAR=on -D PKG_BPM=on
  -D PKG_EXTRA-PAIR=on -D PKG_RIGID=on -D PKG_MC=on -D PKG_EXTRA-FIX=on
)

# Debian packages the project needs (build, MPI, tests, pictures and plots).
DEB_PACKAGES=(build-essential cmake pkg-config xz-utils ca-certificates
  libopenmpi-dev openmpi-bin libeigen3-dev libgtest-dev libgmock-dev libyaml-dev
  libpng-dev libjpeg-dev zlib1g-dev gnuplot-nox python3 python3-numpy python3-matplotlib patch
  shellcheck imagemagick gifsicle fonts-dejavu-core time)  # imagemagick, gifsicle, fonts: tools/figure_pictures.sh; time: the benchmarks' resident memory

say() { printf '[setup] %s\n' "$*" >&2; }
die() { printf '[setup] ERROR: %s\n' "$*" >&2; exit 1; }

ensure_packages() {   # [PACKAGE...]: these, else DEB_PACKAGES
  local missing=() p want=("$@")
  [ $# -gt 0 ] || want=("${DEB_PACKAGES[@]}")
  for p in "${want[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  say "installing with apt-get: ${missing[*]}"
  command -v apt-get >/dev/null || die "apt-get not found; install by hand: ${missing[*]}"
  local sudo=""; [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -q >/dev/null || die "apt-get update failed"
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}" >/dev/null \
    || die "apt-get install failed for: ${missing[*]}"
}

# The first Debian archive URI (not the security archive) configured on this machine.
debian_uri() {
  local f
  {
    for f in /etc/apt/sources.list.d/*.sources; do
      [ -r "$f" ] && awk '
        /^[[:space:]]*$/ { if (uri != "" && suites !~ /security/ && types ~ /deb/) print uri; uri=""; suites=""; types=""; next }
        /^Types:/ { types=$0 } /^URIs:/ { uri=$2 } /^Suites:/ { suites=$0 }
        END { if (uri != "" && suites !~ /security/ && types ~ /deb/) print uri }' "$f"
    done
    for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
      [ -r "$f" ] && awk '$1 ~ /^deb(-src)?$/ { u=$2; if ($2 ~ /^\[/) { for (i=2;i<=NF;i++) if ($i ~ /\]$/) { u=$(i+1); break } }
        if (u !~ /security/) print u }' "$f"
    done
  } 2>/dev/null | grep -E '^(https?|file|mirror[^:]*):' | grep -v -i -E 'security|nodesource|google' | sed -n 1p
}

# Fetch, check and unpack the selected Debian source package into $1, then apply its patches.
# Runs in a subshell so that its temporary folder is removed however it ends (a `trap ... RETURN`
# would stay set for every later function return, where $tmp is out of scope under set -u).
# The package is DEB_PKG (lammps, or kokkos: fetch_kokkos_source); DEB_CHECK_FILE is a file its
# source must have.
fetch_debian_source() (
  dest=$1 check=${DEB_CHECK_FILE:-src/lammps.h}
  uri=$(debian_uri || true)
  [ -n "$uri" ] || die "no Debian archive found in /etc/apt/sources*: cannot fetch the $DEB_PKG source.
  ${DEB_OWN_HINT:-Bring your own LAMMPS tree instead: LAMMPS_SOURCE_DIR=/path/to/lammps $0}"
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp" "$dest.partial"' EXIT
  mkdir -p "$tmp/lists/partial"
  echo "deb-src [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] $uri $DEB_SUITE main" >"$tmp/sources.list"
  aptopts=(-o "Dir::Etc::SourceList=$tmp/sources.list" -o Dir::Etc::SourceParts=/dev/null
           -o "Dir::State::Lists=$tmp/lists" -o Debug::NoLocking=1)
  say "fetching Debian source package $DEB_PKG=$DEB_VERSION ($DEB_SUITE) through a temporary deb-src list"
  apt-get "${aptopts[@]}" update -q >"$tmp/update.log" 2>&1 \
    || die "could not read the $DEB_SUITE source index: $(tail -n 2 "$tmp/update.log")"
  # apt-get source may fail on the .dsc (the archive can drop a Debian revision while the
  # tarball stays) and exit non-zero while the tarball arrived intact: the SHA256 is what we trust.
  (cd "$tmp" && apt-get "${aptopts[@]}" source --download-only "$DEB_PKG=$DEB_VERSION" >"$tmp/source.log" 2>&1) || true
  [ -f "$tmp/$DEB_TARBALL" ] || die "apt-get source did not deliver $DEB_TARBALL: $(grep -E '^(E|Err):' "$tmp/source.log" | tail -n 3)${DEB_OWN_HINT:+
  $DEB_OWN_HINT}"
  echo "$DEB_SHA256  $tmp/$DEB_TARBALL" | sha256sum -c --quiet - \
    || die "$DEB_TARBALL does not match its pinned SHA256; refusing to build it"
  say "unpacking $DEB_TARBALL"
  rm -rf "$dest.partial"; mkdir -p "$dest.partial"
  tar -xf "$tmp/$DEB_TARBALL" -C "$dest.partial"
  [ -f "$dest.partial/$DEB_TOPDIR/$check" ] || die "$DEB_TARBALL has no $DEB_TOPDIR/$check"
  [ "$DEB_PKG" != lammps ] || apply_patches "$dest.partial/$DEB_TOPDIR"
  if [ "$DEB_TOPDIR" = . ]; then mv "$dest.partial" "$dest"; else mv "$dest.partial/$DEB_TOPDIR" "$dest"; fi
)

# The patches this LAMMPS version needs (tools/lammps-patches/<tag>/*.patch, in name order).
patch_files() { ls "$PATCH_DIR/$LAMMPS_TAG"/*.patch 2>/dev/null || true; }

apply_patches() {
  local tree=$1 p
  for p in $(patch_files); do
    say "patching LAMMPS: $(basename "$p")"
    patch -s -p1 -d "$tree" <"$p" || die "patch $p does not apply to $tree"
  done
}

lammps_version() { # the LAMMPS_VERSION string of a source tree, e.g. "4 Feb 2025"
  sed -n 's/^#define LAMMPS_VERSION "\(.*\)"/\1/p' "$1/src/version.h"
}

# The cache key of a LAMMPS build of main's $src ($version, $patches_key) configured with the
# CMake flags given as arguments, and of the compilers.
build_key() {
  { echo "$src"; echo "$version"; echo "$patches_key"; printf '%s\n' "$@"; c++ --version | sed -n 1p; mpicxx --showme:version 2>/dev/null || true; } \
    | sha256sum | cut -c1-12
}

# The package built inside LAMMPS: a copy of the LAMMPS source in the cache (the cached source
# itself stays as fetched) into which tools/install-in-tree.sh installs src/CEMENT as the package
# is now, built with the same configuration plus PKG_CEMENT. The build folder is kept: the next
# run recompiles only the package files that changed (the installer writes only those). The clones
# on this machine share it under a lock, held until CMD (the arguments) has run.
# The layout of the installed tree is part of the key: a tree installed by an installer that put
# the /omp forms nowhere (before src/OPENMP) must not be shared with one that does.
# A variant (IN_TREE_VARIANT, e.g. kokkos) adds IN_TREE_FLAGS to the configuration, in a cache
# folder and an env file (build/lammps-intree-<variant>.env, LMP_<VARIANT>) of its own.
IN_TREE_LAYOUT="src/CEMENT src/OPENMP src/KOKKOS"
# IN_TREE_RUN is a command prefix that configures, builds and runs that LAMMPS elsewhere (the sid
# chroot: tools/sid-chroot.sh), IN_TREE_KEY what of it goes into the key; the env file's LMP_<VARIANT>
# is then a wrapper, build/lmp-<variant>, that runs lmp there.
IN_TREE_VARIANT="" IN_TREE_FLAGS=() IN_TREE_RUN=() IN_TREE_KEY=""
build_in_tree() {
  local key dir tree build e pkgs flags variant=$IN_TREE_VARIANT envfile envvar=LMP_INTREE lmp nice=() installed
  flags=("${LAMMPS_CMAKE_FLAGS[@]}" -D PKG_CEMENT=on "${IN_TREE_FLAGS[@]}")
  key=$(build_key "${flags[@]}" "layout: $IN_TREE_LAYOUT" ${IN_TREE_KEY:+"$IN_TREE_KEY"})
  [ -z "$variant" ] || nice=(nice -n 10)  # (beside the other builds and runs of the machine)
  dir="$CACHE/intree${variant:+-$variant}-$LAMMPS_TAG-$key"
  envfile="$BUILD/lammps-intree${variant:+-$variant}.env"
  [ -z "$variant" ] || envvar="LMP_$(tr '[:lower:]' '[:upper:]' <<<"$variant")"
  tree="$dir/lammps" build="$dir/build"
  command -v flock >/dev/null || die "flock (util-linux) not found"
  mkdir -p "$dir" "$BUILD"
  exec 9>"$dir/lock"
  flock -n 9 || { say "waiting for another clone's use of $dir (its lock)"; flock 9; }
  if [ ! -f "$tree/.copied" ]; then
    say "copying the LAMMPS source $src to $tree (without doc/, examples/, bench/)"
    rm -rf "$tree" "$tree.partial"
    mkdir -p "$tree.partial/examples"
    for e in "$src"/*; do
      case "${e##*/}" in doc|examples|bench) ;; *) cp -a "$e" "$tree.partial/" ;; esac
    done
    touch "$tree.partial/.copied"
    mv "$tree.partial" "$tree"
  fi
  bash "$REPO/tools/install-in-tree.sh" "$tree"
  # LAMMPS's CMake finds the accelerated forms (foo_omp.h, foo_kokkos.h) when it configures: a file
  # the package added or removed since then configures the kept build again
  installed=$(cat "$tree"/src/*/.lammps-cement 2>/dev/null | sort | sha256sum | cut -c1-12)
  [ -f "$build/.configured" ] || rm -rf "$build"
  if [ "$(cat "$build/.configured" 2>/dev/null)" != "$installed" ]; then
    "${IN_TREE_RUN[@]}" cmake -S "$tree/cmake" -B "$build" "${flags[@]}" >"$dir/configure.log" 2>&1 \
      || die "configuring LAMMPS with CEMENT${variant:+ ($variant)} failed, see $dir/configure.log"
    echo "$installed" >"$build/.configured"
  fi
  say "building LAMMPS '$version' with CEMENT in $build (the first time a whole LAMMPS, about 7 minutes on 2 cores; then what changed)"
  if ! "${IN_TREE_RUN[@]}" "${nice[@]}" cmake --build "$build" -j "$JOBS" >"$dir/build.log" 2>&1; then
    grep -E -A5 ': (error|fatal error):' "$dir/build.log" | head -n 60 >&2 || tail -n 40 "$dir/build.log" >&2
    die "building LAMMPS with CEMENT failed: see $dir/build.log"
  fi
  lmp="$build/lmp"
  if [ ${#IN_TREE_RUN[@]} -gt 0 ]; then
    lmp="$BUILD/lmp-$variant"
    printf '#!/bin/sh\n# written by tools/setup.sh --%s: runs the LAMMPS of %s where it was built\nexec %s "%s" "$@"\n' \
      "$variant" "$build" "${IN_TREE_RUN[*]}" "$build/lmp" >"$lmp"
    chmod +x "$lmp"
  fi
  pkgs=$(cd "$BUILD" && "$lmp" -h 2>/dev/null | sed -n '/^Installed packages:/,/^List of/p')
  grep -q -w CEMENT <<<"$pkgs" || die "the LAMMPS in $build lacks package CEMENT"
  [ "$variant" != kokkos ] || grep -q -w KOKKOS <<<"$pkgs" || die "the LAMMPS in $build lacks package KOKKOS"
  cat >"$envfile" <<EOF
# written by tools/setup.sh --${variant:-in-tree}: LAMMPS with the CEMENT package in its tree (src/CEMENT)
export LAMMPS_INTREE_SOURCE_DIR="$tree"
export $envvar="$lmp"
EOF
  say "ready: $envvar=$lmp (in $envfile)"
  if [ $# -gt 0 ]; then "$@"; fi
}

# ---- Kokkos, for LAMMPS's KOKKOS package (--kokkos) ---------------------------------------------
# LAMMPS 4Jul2026 builds KOKKOS only against an external Kokkos >= 5.1.0 (Debian's LAMMPS source
# has no lib/kokkos). It comes from Debian's `kokkos` source package, fetched as LAMMPS is
# (fetch_debian_source), and is built and installed into the cache keyed by its version, its
# configuration (KOKKOS_BACKEND) and the compilers. The SHA256 is the one in sid's signed Sources
# index (Checksums-Sha256 of kokkos 5.2.2-2), and its top folder that of Kokkos's release
# tarballs: the archive this was written on did not deliver the tarball (doc/accelerated.md).
KOKKOS_VERSION=5.2.2
select_kokkos_backend() {
  KOKKOS_LAMMPS_FLAGS=() KOKKOS_CXX_WRAPPER=""
  case "${KOKKOS_BACKEND:-openmp}" in
    openmp) KOKKOS_CMAKE_FLAGS=(-D Kokkos_ENABLE_OPENMP=ON -D Kokkos_ENABLE_SERIAL=ON) ;;
    cuda)   KOKKOS_CMAKE_FLAGS=(-D Kokkos_ENABLE_CUDA=ON -D Kokkos_ENABLE_SERIAL=ON)
            # nvcc_wrapper (installed with Kokkos) compiles Kokkos's and LAMMPS's sources for the device
            KOKKOS_CXX_WRAPPER=bin/nvcc_wrapper ;;
    *) die "KOKKOS_BACKEND=$KOKKOS_BACKEND is not supported; choose openmp or cuda" ;;
  esac
  KOKKOS_CMAKE_FLAGS+=(-D CMAKE_BUILD_TYPE=Release -D CMAKE_CXX_STANDARD=20 -D BUILD_SHARED_LIBS=ON
    -D Kokkos_ENABLE_IMPL_VIEW_LEGACY=ON)  # the view implementation LAMMPS's KOKKOS.cmake asks for
}

fetch_kokkos_source() {
  DEB_PKG=kokkos DEB_VERSION=$KOKKOS_VERSION-2 DEB_SUITE=sid DEB_TARBALL=kokkos_$KOKKOS_VERSION.orig.tar.gz \
  DEB_SHA256=491fe02cb127559dd3c996f6693686f1eab00a53fd5c184e18e663896884175e \
  DEB_TOPDIR=kokkos-$KOKKOS_VERSION DEB_CHECK_FILE=core/src/Kokkos_Core.hpp \
  DEB_OWN_HINT="Or use a Kokkos >= 5.1.0 installed with the OpenMP and Serial back-ends: KOKKOS_DIR=/its/prefix $0 --kokkos" \
    fetch_debian_source "$1"
}

# ---- a Debian sid chroot, when the host cannot have a Kokkos (provide_kokkos) --------------------
# Debian sid's binary packages libkokkos-dev/libkokkos5.2 (5.2.2-2: OpenMP back-end only, no
# Serial) need a newer C library and libstdc++ than Debian 12's, so they are installed into a
# minimal sid chroot in the cache (debootstrap from this machine's own Debian archive,
# debian_uri), keyed by suite and package list, built once (.complete) under a lock; LAMMPS is
# then configured, built and run inside it (tools/sid-chroot.sh), against KOKKOS_DIR=/usr there.
SID_SUITE=sid
SID_PACKAGES=(g++ cmake make python3-minimal libkokkos-dev libopenmpi-dev openmpi-bin libpng-dev libjpeg-dev zlib1g-dev pkg-config)  # (python3: LAMMPS's CMake requires it)
provide_sid_chroot() {
  local key dir uri lib a
  key=$(printf '%s\n' "$SID_SUITE" "${SID_PACKAGES[@]}" | sha256sum | cut -c1-12)
  dir="$CACHE/sid-chroot-$key"
  SID_ROOT="$dir/root" SID_KEY=$key
  mkdir -p "$dir"
  exec 8>"$dir.lock"
  flock -n 8 || { say "waiting for another clone's build of $dir (its lock)"; flock 8; }
  if [ ! -f "$dir/.complete" ]; then
    command -v debootstrap >/dev/null || ensure_packages debootstrap
    uri=$(debian_uri || true)
    [ -n "$uri" ] || die "no Debian archive found in /etc/apt/sources*: cannot build the $SID_SUITE chroot for Kokkos.
  Or use a Kokkos >= 5.1.0 installed with the OpenMP and Serial back-ends: KOKKOS_DIR=/its/prefix $0 --kokkos"
    say "building a Debian $SID_SUITE chroot with libkokkos-dev into $dir (about 3 minutes, 1.4 GB; cached afterwards)"
    rm -rf "$SID_ROOT"
    nice -n 10 debootstrap --variant=minbase --include="$(IFS=,; echo "${SID_PACKAGES[*]}")" \
        "$SID_SUITE" "$SID_ROOT" "$uri" >"$dir/debootstrap.log" 2>&1 \
      || die "debootstrap of the $SID_SUITE chroot failed, see $dir/debootstrap.log"
    # Debian's libkokkos-dev 5.2.2-2 has a packaging bug: its KokkosTargets-none.cmake names
    # libkokkosalgorithms.a and libkokkossimd.a, which the package does not ship, so that
    # find_package(Kokkos) fails. Empty archives in their place let it configure; LAMMPS uses
    # neither library (Kokkos's algorithms and SIMD parts are header-only in this version).
    lib=$(chroot "$SID_ROOT" gcc -print-multiarch)
    for a in libkokkosalgorithms.a libkokkossimd.a; do
      [ -e "$SID_ROOT/usr/lib/$lib/$a" ] || chroot "$SID_ROOT" ar rc "/usr/lib/$lib/$a"
    done
    touch "$dir/.complete"
  fi
  flock -u 8
}

# Sets KOKKOS_PREFIX: KOKKOS_DIR, or the cached build of Debian's Kokkos (built if missing), or,
# when Debian's Kokkos source cannot be fetched, the sid chroot's Kokkos (SID_ROOT set; its
# prefix /usr is a path inside the chroot). KOKKOS_SID_CHROOT=1 takes the chroot at once.
provide_kokkos() {
  local ksrc key kdir cxx=()
  select_kokkos_backend
  SID_ROOT=""
  if [ -n "${KOKKOS_DIR:-}" ]; then
    KOKKOS_PREFIX=$(cd "$KOKKOS_DIR" 2>/dev/null && pwd) || die "KOKKOS_DIR=$KOKKOS_DIR does not exist"
  else
    ksrc="$CACHE/src/kokkos-$KOKKOS_VERSION"
    rm -f "$CACHE/kokkos-fetch.log"
    if [ ! -f "$ksrc/CMakeLists.txt" ] && { [ "${KOKKOS_SID_CHROOT:-0}" = 1 ] \
         || compgen -G "$CACHE/sid-chroot-*/.complete" >/dev/null \
         || ! { mkdir -p "$CACHE/src" && rm -rf "$ksrc" && fetch_kokkos_source "$ksrc" 2>"$CACHE/kokkos-fetch.log"; }; }; then
      [ ! -s "$CACHE/kokkos-fetch.log" ] \
        || say "note: Debian's kokkos source could not be fetched ($CACHE/kokkos-fetch.log): $(grep -o 'Failed to fetch [^ ]*' "$CACHE/kokkos-fetch.log" | sed -n 1p)"
      [ "${KOKKOS_BACKEND:-openmp}" = openmp ] \
        || die "KOKKOS_BACKEND=$KOKKOS_BACKEND: the $SID_SUITE chroot's Kokkos has the OpenMP back-end only"
      say "no Kokkos source for the host: using Debian $SID_SUITE's libkokkos-dev in a chroot"
      provide_sid_chroot
      KOKKOS_PREFIX=/usr
      return 0
    fi
    [ -z "$KOKKOS_CXX_WRAPPER" ] || cxx=(-D "CMAKE_CXX_COMPILER=$ksrc/$KOKKOS_CXX_WRAPPER")
    # (build_key of Kokkos's source, version and configuration, not LAMMPS's)
    key=$(src=$ksrc version=$KOKKOS_VERSION patches_key="" build_key "${KOKKOS_CMAKE_FLAGS[@]}" "${cxx[@]}")
    kdir="$CACHE/kokkos-$KOKKOS_VERSION-${KOKKOS_BACKEND:-openmp}-$key"
    KOKKOS_PREFIX="$kdir/install"
    if [ ! -f "$kdir/.complete" ]; then
      say "building Kokkos $KOKKOS_VERSION (${KOKKOS_BACKEND:-openmp}) into $kdir"
      rm -rf "$kdir"; mkdir -p "$kdir"
      { cmake -S "$ksrc" -B "$kdir/build" "${KOKKOS_CMAKE_FLAGS[@]}" "${cxx[@]}" -D "CMAKE_INSTALL_PREFIX=$KOKKOS_PREFIX" \
          && cmake --build "$kdir/build" -j "$JOBS" && cmake --install "$kdir/build"; } >"$kdir/build.log" 2>&1 \
        || die "building Kokkos failed, see $kdir/build.log"
      touch "$kdir/.complete"
    fi
  fi
  compgen -G "$KOKKOS_PREFIX/lib*/cmake/Kokkos/KokkosConfig.cmake" >/dev/null \
    || compgen -G "$KOKKOS_PREFIX/lib/*/cmake/Kokkos/KokkosConfig.cmake" >/dev/null \
    || die "$KOKKOS_PREFIX has no lib*/cmake/Kokkos/KokkosConfig.cmake (not a Kokkos installation)"
  [ -z "$KOKKOS_CXX_WRAPPER" ] || KOKKOS_LAMMPS_FLAGS=(-D "CMAKE_CXX_COMPILER=$KOKKOS_PREFIX/$KOKKOS_CXX_WRAPPER")
}

main() {
  local fetch_only=0 in_tree=0 kokkos=0
  case "${1:-}" in
    --fetch-only) fetch_only=1 ;;  # fetch, check and patch the LAMMPS source, then stop (a test uses it)
    --in-tree) in_tree=1; shift; [ "${1:-}" != -- ] || shift ;;
    --kokkos) in_tree=1 kokkos=1; shift; [ "${1:-}" != -- ] || shift ;;
    "") ;;
    -h|--help) sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d'; exit 0 ;;
    *) die "unknown argument '$1' (allowed: --fetch-only, --in-tree [-- CMD ...], --kokkos [-- CMD ...], --help)" ;;
  esac
  select_lammps "${LAMMPS_CEMENT_LAMMPS:-${SUPPORTED_LAMMPS[0]}}"
  ensure_packages
  mkdir -p "$CACHE"

  local src patches_key
  patches_key=$(patch_files | xargs -r cat | sha256sum | cut -c1-8)
  if [ -n "${LAMMPS_SOURCE_DIR:-}" ]; then
    src=$(cd "$LAMMPS_SOURCE_DIR" 2>/dev/null && pwd) || die "LAMMPS_SOURCE_DIR=$LAMMPS_SOURCE_DIR does not exist"
    if [ ! -f "$src/src/lammps.h" ] || [ ! -f "$src/cmake/CMakeLists.txt" ]; then
      die "LAMMPS_SOURCE_DIR=$src is not a LAMMPS source tree (no src/lammps.h or cmake/CMakeLists.txt)"
    fi
  else
    # the patched source, keyed by version and by the patches applied to it
    src="$CACHE/src/lammps-$LAMMPS_TAG-p$patches_key"
    if [ ! -f "$src/src/lammps.h" ]; then
      mkdir -p "$CACHE/src"
      rm -rf "$src"
      fetch_debian_source "$src"
    fi
  fi
  local version; version=$(lammps_version "$src")
  [ -n "$version" ] || die "cannot read LAMMPS_VERSION from $src/src/version.h"
  if [ -z "${LAMMPS_SOURCE_DIR:-}" ] && [ "$version" != "$LAMMPS_VERSION_STRING" ]; then
    die "$src holds LAMMPS '$version', not '$LAMMPS_VERSION_STRING'"
  fi
  case "$version" in
    "4 Feb 2025"|"4 Jul 2026") ;;
    *) say "note: LAMMPS '$version' (tested with '4 Feb 2025' and '4 Jul 2026')" ;;
  esac
  if [ "$fetch_only" -eq 1 ]; then
    say "source ready: $src (LAMMPS '$version', patches key $patches_key)"
    return 0
  fi
  if [ "$kokkos" -eq 1 ]; then
    provide_kokkos
    IN_TREE_VARIANT=kokkos
    # the packages the styles and their tests need (CEMENT needs BPM and MOLECULE; OPENMP for the
    # /omp forms they are measured against): LAMMPS's KOKKOS package compiles a /kk form of every
    # enabled package's styles, and the others would double the build for nothing
    IN_TREE_FLAGS=(-D PKG_KOKKOS=on -D EXTERNAL_KOKKOS=on -D "Kokkos_ROOT=$KOKKOS_PREFIX"
      -D CMAKE_CXX_STANDARD=20 "${KOKKOS_LAMMPS_FLAGS[@]}"
      -D PKG_GRANULAR=off -D PKG_EXTRA-PAIR=off -D PKG_RIGID=off -D PKG_MC=off -D PKG_EXTRA-FIX=off)
    if [ -n "$SID_ROOT" ]; then
      IN_TREE_RUN=(bash "$REPO/tools/sid-chroot.sh" "$SID_ROOT")
      IN_TREE_KEY="chroot $SID_KEY"
    fi
  fi
  if [ "$in_tree" -eq 1 ]; then
    build_in_tree "$@"
    return
  fi

  local build
  if [ -n "${LAMMPS_BUILD_DIR:-}" ]; then
    build=$(cd "$LAMMPS_BUILD_DIR" && pwd) || die "LAMMPS_BUILD_DIR=$LAMMPS_BUILD_DIR does not exist"
    if [ ! -x "$build/lmp" ] || ! ls "$build"/liblammps*.so >/dev/null 2>&1; then
      die "LAMMPS_BUILD_DIR=$build has no lmp and liblammps.so (build LAMMPS with -D BUILD_SHARED_LIBS=on -D PKG_PLUGIN=on)"
    fi
  else
    local key
    key=$(build_key "${LAMMPS_CMAKE_FLAGS[@]}")
    build="$CACHE/build-$LAMMPS_TAG-$key"
    if [ ! -f "$build/.complete" ]; then
      say "building LAMMPS '$version' into $build (about 6 minutes on 2 cores; cached afterwards)"
      rm -rf "$build"
      cmake -S "$src/cmake" -B "$build" "${LAMMPS_CMAKE_FLAGS[@]}" >"$CACHE/configure-$key.log" 2>&1 \
        || die "LAMMPS configuration failed, see $CACHE/configure-$key.log"
      cmake --build "$build" -j "$JOBS" >"$CACHE/build-$key.log" 2>&1 \
        || die "LAMMPS build failed, see $CACHE/build-$key.log"
      touch "$build/.complete"
    fi
  fi
  local pkgs  # (read whole: `lmp -h | grep -q` would die of SIGPIPE under pipefail)
  pkgs=$("$build/lmp" -h 2>/dev/null | sed -n '/^Installed packages:/,/^List of/p')
  for pkg in PLUGIN MOLECULE GRANULAR BPM EXTRA-PAIR RIGID; do
    grep -q -w -- "$pkg" <<<"$pkgs" || die "the LAMMPS in $build lacks package $pkg"
  done

  say "building the CEMENT plugin and tests in $BUILD"
  cmake -S "$REPO" -B "$BUILD" -D CMAKE_BUILD_TYPE=Release \
        -D LAMMPS_SOURCE_DIR="$src" -D LAMMPS_BUILD_DIR="$build" >"$BUILD.configure.log" 2>&1 \
    || { tail -n 30 "$BUILD.configure.log" >&2; die "configuring the plugin failed"; }
  rm -f "$BUILD.configure.log"
  if ! cmake --build "$BUILD" -j "$JOBS" >"$BUILD/build.log" 2>&1; then
    grep -E -A5 ': (error|fatal error):' "$BUILD/build.log" | head -n 60 >&2 || tail -n 40 "$BUILD/build.log" >&2
    die "building the plugin failed: see $BUILD/build.log"
  fi
  grep -E ': warning:' "$BUILD/build.log" >&2 || true

  cat >"$BUILD/lammps.env" <<EOF
# written by tools/setup.sh
export LAMMPS_CEMENT_LAMMPS="$LAMMPS_TAG"
export LAMMPS_SOURCE_DIR="$src"
export LAMMPS_BUILD_DIR="$build"
export LMP="$build/lmp"
export LAMMPS_PLUGIN_PATH="$BUILD"
export LAMMPS_POTENTIALS="$REPO/potentials"
# cement-build on PATH; LAMMPS's Python module (its source tree's python/ folder) and the
# liblammps.so it loads, for "from lammps import lammps" (README.md, Python)
export PATH="$BUILD:\$PATH"
export PYTHONPATH="$src/python\${PYTHONPATH:+:\$PYTHONPATH}"
export LD_LIBRARY_PATH="$build\${LD_LIBRARY_PATH:+:\$LD_LIBRARY_PATH}"
export MPIRUN="mpirun"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1
EOF
  say "ready: source $BUILD/lammps.env, then \$LMP -in your.in"
}

main "$@"

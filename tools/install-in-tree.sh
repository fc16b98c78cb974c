#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
# Install the CEMENT package into a LAMMPS source tree, to be built with LAMMPS itself (CMake):
#
#   tools/install-in-tree.sh /path/to/lammps
#   cmake -S /path/to/lammps/cmake -B build-lammps -D PKG_CEMENT=on -D PKG_BPM=on -D PKG_MOLECULE=on
#   cmake --build build-lammps -j 4
#
# It writes into the tree, and nowhere else:
#   src/CEMENT/                  the package: lammps-package/*.cpp, *.h without the plugin entry
#                                (cementplugin.cpp: LAMMPS's own style_*.h files register the
#                                styles from their BondStyle()/PairStyle()/... lines), and
#                                src/CEMENT/kernels/ (the header-only force laws)
#   src/OPENMP/, src/KOKKOS/     the /omp and /kk forms (lammps-package/OPENMP, lammps-package/KOKKOS),
#                                beside LAMMPS's own, listed in .lammps-cement there
#   cmake/Modules/Packages/CEMENT.cmake   its CMake settings (tools/in-tree/CEMENT.cmake)
#   cmake/CMakeLists.txt         CEMENT in the package list, pkg_depends(CEMENT BPM) (the breaks
#                                use BPM's fix update/special/bonds), the include of CEMENT.cmake
#   examples/PACKAGES/cement/    the examples (this repository's examples/PACKAGES/cement)
#   potentials/luciani_godard_1997.cement
# Run it again after changing the package: only files whose content differs are written, so that
# an incremental build recompiles only those, and files the package no longer has are removed
# (src/CEMENT/.lammps-cement lists what was installed). It refuses a folder that is not a LAMMPS
# source tree, a src/CEMENT it did not install, and a package header named like a LAMMPS one.
# Only the CMake build is supported (no `make yes-cement`).
set -euo pipefail
export LC_ALL=C
REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
MANIFEST=.lammps-cement

say() { printf '[install-in-tree] %s\n' "$*" >&2; }
die() { printf '[install-in-tree] ERROR: %s\n' "$*" >&2; exit 1; }

case "${1:-}" in
  -h|--help) sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d'; exit 0 ;;
  "") die "usage: $0 LAMMPS_SOURCE_TREE (the folder with src/ and cmake/)" ;;
esac
[ $# -eq 1 ] || die "usage: $0 LAMMPS_SOURCE_TREE (one argument, got $#)"
TREE=$(cd "$1" 2>/dev/null && pwd) || die "$1 is not a folder"
for f in src/lammps.h src/version.h cmake/CMakeLists.txt; do
  [ -f "$TREE/$f" ] || die "$TREE is not a LAMMPS source tree (no $f)"
done
grep -q '^set(STANDARD_PACKAGES' "$TREE/cmake/CMakeLists.txt" \
  || die "$TREE/cmake/CMakeLists.txt has no set(STANDARD_PACKAGES ...): not a LAMMPS CMake build this script knows"
[ -d "$TREE/src/BPM" ] || die "$TREE has no src/BPM: CEMENT needs LAMMPS's BPM package"
VERSION=$(sed -n 's/^#define LAMMPS_VERSION "\(.*\)"/\1/p' "$TREE/src/version.h")
CEMENT_VERSION=$(sed -n 's/^project(lammps-cement VERSION \([0-9.]*\).*/\1/p' "$REPO/CMakeLists.txt")
[ -n "$CEMENT_VERSION" ] || die "cannot read the package version from $REPO/CMakeLists.txt"

changed=0
# install_file SRC DEST: copy SRC to DEST only if DEST differs (keeps the time stamp of an
# unchanged file, so that make does not rebuild what includes it)
install_file() {
  if ! cmp -s "$1" "$2"; then
    mkdir -p "$(dirname "$2")"
    cp "$1" "$2.tmp.$$" && chmod 644 "$2.tmp.$$" && mv -f "$2.tmp.$$" "$2"
    changed=$((changed + 1))
  fi
}
# install_text DEST: the same for text on stdin
install_text() {
  local tmp; tmp=$(mktemp)
  cat >"$tmp"
  install_file "$tmp" "$1"
  rm -f "$tmp"
}

# sync_dir DEST SRC_ROOT RELPATH...: install SRC_ROOT/RELPATH as DEST/RELPATH for each RELPATH, then
# remove what an earlier install put in DEST (listed in DEST/.lammps-cement) and is no longer given.
# With SHARED=1 DEST is a folder of LAMMPS's own (src/OPENMP, src/KOKKOS): there the files listed in
# its manifest are ours, and a file of the same name that is not listed is LAMMPS's, never replaced.
sync_dir() {
  local dest=$1 root=$2 rel
  shift 2
  if [ "${SHARED:-0}" -eq 1 ]; then
    for rel in "$@"; do
      if [ -e "$dest/$rel" ] && ! grep -qxF -- "$rel" "$dest/$MANIFEST" 2>/dev/null; then
        die "$dest/$rel is LAMMPS's own (not in $dest/$MANIFEST): rename the package's $rel"
      fi
    done
  elif [ -d "$dest" ] && [ ! -f "$dest/$MANIFEST" ] && [ -n "$(ls -A "$dest")" ]; then
    die "$dest exists and was not installed by this script (no $MANIFEST in it): remove or rename it first"
  fi
  mkdir -p "$dest"
  for rel in "$@"; do install_file "$root/$rel" "$dest/$rel"; done
  if [ -f "$dest/$MANIFEST" ]; then
    while IFS= read -r rel; do
      [ -n "$rel" ] || continue
      case " $* " in *" $rel "*) ;; *) rm -f "$dest/$rel"; say "removed $dest/$rel"; changed=$((changed + 1)) ;; esac
    done <"$dest/$MANIFEST"
  fi
  printf '%s\n' "$@" | install_text "$dest/$MANIFEST"
}

# ---- src/CEMENT: the package's sources as they are now, without the plugin entry
cd "$REPO/lammps-package"
pkg_files=()
for f in *.cpp *.h kernels/*.h; do
  if [ -f "$f" ] && [ "$f" != cementplugin.cpp ]; then pkg_files+=("$f"); fi
done
[ ${#pkg_files[@]} -gt 0 ] || die "no sources in $REPO/lammps-package"
# a header named like one of LAMMPS's would be found instead of it (or the other way round): every
# package folder is on the include path of the whole library
clashes=$(comm -12 <(printf '%s\n' "${pkg_files[@]}" | grep '\.h$' | sed 's|.*/||' | sort -u) \
  <(find "$TREE/src" -path "$TREE/src/CEMENT" -prune -o -name '*.h' -printf '%f\n' | sort -u))
[ -z "$clashes" ] || die "package headers named like LAMMPS headers (rename them): $(echo "$clashes" | tr '\n' ' ')"
cd "$REPO"
sync_dir "$TREE/src/CEMENT" "$REPO/lammps-package" "${pkg_files[@]}"
install_text "$TREE/src/CEMENT/README" <<EOF
CEMENT package (lammps-cement $CEMENT_VERSION), installed by lammps-cement's
tools/install-in-tree.sh: do not edit here, edit lammps-cement's lammps-package/ and install again.

Objects built out of small unbreakable atoms (networks of point masses) held together by an
immaterial cement that breaks irreversibly, after Luciani & Godard, AFIG 1997:
bond_style cement and viscoelastic, pair_style bumper, fix ground, fix dt/advisor, compute
cement/breaks, cement/damage/atom, cement/dissipated and cement/fragments.
Needs the BPM package (-D PKG_BPM=on). Examples: examples/PACKAGES/cement. Doc pages: the
doc/*.rst files of lammps-cement.
EOF

# ---- the accelerated forms, in LAMMPS's accelerator packages: lammps-package/OPENMP/* to src/OPENMP,
# lammps-package/KOKKOS/* to src/KOKKOS. LAMMPS's CMake (RegisterStylesExt) builds a style's
# foo_omp.cpp / foo_kokkos.cpp there when that package is on and the style's base header foo.h is
# registered (src/CEMENT/foo.h with PKG_CEMENT); their helper headers come along.
for accel in OPENMP KOKKOS; do
  [ -d "$REPO/lammps-package/$accel" ] || continue
  [ -d "$TREE/src/$accel" ] || die "$TREE has no src/$accel (LAMMPS's $accel package) for lammps-package/$accel"
  cd "$REPO/lammps-package/$accel"
  accel_files=()
  for f in *.cpp *.h; do if [ -f "$f" ]; then accel_files+=("$f"); fi; done
  cd "$REPO"
  # a helper header named like one elsewhere in LAMMPS would shadow it (one include path for all)
  for f in "${accel_files[@]}"; do
    case "$f" in *.h) ;; *) continue ;; esac
    other=$(find "$TREE/src" -path "$TREE/src/$accel/$f" -prune -o -name "$f" -print -quit)
    [ -z "$other" ] || die "lammps-package/$accel/$f is named like LAMMPS's $other (rename it)"
  done
  SHARED=1 sync_dir "$TREE/src/$accel" "$REPO/lammps-package/$accel" "${accel_files[@]}"
done

# ---- the CMake glue: the package's settings, and its place in LAMMPS's package list
sed "s/@CEMENT_VERSION@/$CEMENT_VERSION/" "$REPO/tools/in-tree/CEMENT.cmake" \
  | install_text "$TREE/cmake/Modules/Packages/CEMENT.cmake"
cmakelists=$(mktemp)
awk '
  function emit(s) { out[++n] = s }
  # CEMENT in the package list, in alphabetical order (one name per line, as LAMMPS writes it)
  /^set\(STANDARD_PACKAGES[[:space:]]*$/ { inlist = 1; emit($0); next }
  inlist && /^[[:space:]]+[A-Z0-9-]+\)?[[:space:]]*$/ {
    name = $1; last = sub(/\)$/, "", name)
    if (name == "CEMENT") listed = 1
    if (!listed && name > "CEMENT") { emit("  CEMENT"); listed = 1 }
    if (last) {
      inlist = 0
      if (!listed) { emit("  " name); emit("  CEMENT)"); listed = 1; next }
    }
    emit($0); next
  }
  { inlist = 0 }
  # the hard dependency (fix update/special/bonds), after the last of LAMMPS own
  /^pkg_depends\(CEMENT BPM\)/ { depends = 1 }
  # the include of Packages/CEMENT.cmake, with the packages that set options on their sources
  /^foreach\(PKG_WITH_INCL (CEMENT )?CORESHELL / {
    if ($0 !~ / CEMENT[ )]/) sub(/PKG_WITH_INCL CORESHELL /, "PKG_WITH_INCL CEMENT CORESHELL ")
    included = 1
  }
  { emit($0) }
  /^pkg_depends\(/ { last_dep = n }
  END {
    if (!listed || !last_dep || !included) {
      print "cannot find" (listed ? "" : " the STANDARD_PACKAGES list") (last_dep ? "" : " the pkg_depends() lines") \
            (included ? "" : " the foreach(PKG_WITH_INCL CORESHELL ...) line") > "/dev/stderr"
      exit 1
    }
    for (i = 1; i <= n; i++) {
      print out[i]
      if (i == last_dep && !depends) print "pkg_depends(CEMENT BPM)"
    }
  }' "$TREE/cmake/CMakeLists.txt" >"$cmakelists" \
  || { rm -f "$cmakelists"; die "$TREE/cmake/CMakeLists.txt is not laid out as this script knows"; }
install_file "$cmakelists" "$TREE/cmake/CMakeLists.txt"
rm -f "$cmakelists"

# ---- the examples and the parameter file they read (through LAMMPS_POTENTIALS)
cd "$REPO/examples/PACKAGES/cement"
example_files=()
for f in *; do if [ -f "$f" ]; then example_files+=("$f"); fi; done
cd "$REPO"
sync_dir "$TREE/examples/PACKAGES/cement" "$REPO/examples/PACKAGES/cement" "${example_files[@]}"
install_file "$REPO/potentials/luciani_godard_1997.cement" "$TREE/potentials/luciani_godard_1997.cement"

case "$VERSION" in
  "4 Feb 2025"|"4 Jul 2026") ;;
  *) say "note: LAMMPS '$VERSION' (the package is tested with '4 Feb 2025' and '4 Jul 2026')" ;;
esac
if [ "$changed" -eq 0 ]; then
  say "$TREE: CEMENT $CEMENT_VERSION already installed, nothing changed"
else
  say "$TREE: CEMENT $CEMENT_VERSION installed ($changed files written or removed); build with -D PKG_CEMENT=on"
fi

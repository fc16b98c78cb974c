# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
# The CEMENT package (lammps-cement) built into LAMMPS: cmake/Modules/Packages/CEMENT.cmake,
# included by cmake/CMakeLists.txt when PKG_CEMENT is on. Installed into a LAMMPS source tree by
# lammps-cement's tools/install-in-tree.sh, with the sources in src/CEMENT.

# the force laws: header-only kernels that need no LAMMPS, shared with the package's builders and
# kernel tests; the style headers include them by name (and every style header is included by
# LAMMPS's generated style_*.h files, hence on the whole library)
target_include_directories(lammps PRIVATE ${LAMMPS_SOURCE_DIR}/CEMENT/kernels)

# the LAMMPS version as yyyymmdd for CEMENT/cement_compat.h (get_lammps_version() gives
# year.month.day.update), and the package's version
get_lammps_version(${LAMMPS_SOURCE_DIR}/version.h _cement_lammps_version)
string(REPLACE "." ";" _cement_lammps_version "${_cement_lammps_version}")
list(GET _cement_lammps_version 0 _cement_year)
list(GET _cement_lammps_version 1 _cement_month)
list(GET _cement_lammps_version 2 _cement_day)
math(EXPR CEMENT_LAMMPS_VERSION "${_cement_year} * 10000 + ${_cement_month} * 100 + ${_cement_day}")
target_compile_definitions(lammps PRIVATE CEMENT_LAMMPS_VERSION=${CEMENT_LAMMPS_VERSION}
  CEMENT_VERSION="@CEMENT_VERSION@")

# the bond loops of cement and viscoelastic: sqrt() without the errno check for a negative
# argument (the argument is a sum of squares), as the plugin build compiles them
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  foreach(_cement_src bond_cement.cpp bond_viscoelastic.cpp)
    if(EXISTS ${LAMMPS_SOURCE_DIR}/CEMENT/${_cement_src})
      set_source_files_properties(${LAMMPS_SOURCE_DIR}/CEMENT/${_cement_src} PROPERTIES
        COMPILE_OPTIONS -fno-math-errno)
    endif()
  endforeach()
endif()

# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
# lammps-cement: the CEMENT package for LAMMPS, built as a plugin (cementplugin.so),
# with its builders (tools/) and tests (tests/).
#
#   cmake -S . -B build -D LAMMPS_SOURCE_DIR=/path/to/lammps [-D LAMMPS_BUILD_DIR=/path/to/lammps/build]
#
# tools/setup.sh does all of this (and provides a LAMMPS) for you.
cmake_minimum_required(VERSION 3.16)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "In-source builds are not allowed: use cmake -S . -B build")
endif()

project(lammps-cement VERSION 0.1.0 LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(LAMMPS_SOURCE_DIR "" CACHE PATH "LAMMPS source tree (the folder with src/ and cmake/)")
set(LAMMPS_BUILD_DIR "" CACHE PATH "LAMMPS build folder with liblammps.so and lmp (for the tests)")
if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/src/lammps.h")
  message(FATAL_ERROR "LAMMPS_SOURCE_DIR='${LAMMPS_SOURCE_DIR}' is not a LAMMPS source tree "
    "(no src/lammps.h). Run tools/setup.sh, or pass -D LAMMPS_SOURCE_DIR=/path/to/lammps")
endif()

# the LAMMPS version as a number (yyyymmdd) from version.h, for lammps-package/cement_compat.h
# and the tests
file(STRINGS ${LAMMPS_SOURCE_DIR}/src/version.h _lammps_version REGEX "^#define LAMMPS_VERSION ")
string(REGEX REPLACE ".*\"([0-9]+) ([A-Za-z]+) ([0-9]+)\".*" "\\3;\\2;\\1" _v "${_lammps_version}")
list(GET _v 0 _year)
list(GET _v 1 _month)
list(GET _v 2 _day)
set(_months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
list(FIND _months ${_month} _m)
math(EXPR CEMENT_LAMMPS_VERSION "${_year} * 10000 + (${_m} + 1) * 100 + ${_day}")
message(STATUS "CEMENT: building against LAMMPS ${CEMENT_LAMMPS_VERSION}")

set(MPI_CXX_SKIP_MPICXX TRUE)
find_package(MPI REQUIRED COMPONENTS CXX)

# header-only force laws, shared by the styles, the builders and the kernel tests (no LAMMPS needed)
add_library(cement_kernels INTERFACE)
target_include_directories(cement_kernels INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/lammps-package/kernels)

add_subdirectory(lammps-package)
add_subdirectory(tools)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

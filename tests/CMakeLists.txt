# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
# lammps-cement tests. Every test is found by its file name, so adding a test needs no edit here:
#   unit/test_*.cpp          kernel tests (GoogleTest, no LAMMPS)
#   lammps/test_*.cpp        LAMMPS-driven tests through the library interface (GoogleTest)
#   lammps/mpi_*.cpp         the same, run on 2 MPI ranks (serial reference on rank 0 alone)
#   tools/test_*.cpp         builder tests (GoogleTest)
#   force-styles/*-*.yaml    LAMMPS's own unittest/force-styles harness, compiled from the LAMMPS
#                            source tree, on our styles (newton on/off, restart, data file,
#                            single() vs compute(), extract(), forces against numerical -dE/dx)
find_package(GTest REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)

set(CEMENT_TEST_ENV
  "LAMMPS_POTENTIALS=${PROJECT_SOURCE_DIR}/potentials"
  "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1" "OMPI_MCA_rmaps_base_oversubscribe=1"
  "OMP_NUM_THREADS=1"
  # auto-load the plugin at start-up and after every `clear`, as a user with the env file would
  "LAMMPS_PLUGIN_PATH=${PROJECT_BINARY_DIR}")

# ---- kernel tests --------------------------------------------------------------------------
file(GLOB UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp)
foreach(src IN LISTS UNIT_TESTS)
  get_filename_component(name ${src} NAME_WE)
  add_executable(unit_${name} ${src})
  target_link_libraries(unit_${name} PRIVATE cement_kernels GTest::gtest GTest::gtest_main)
  add_test(NAME unit.${name} COMMAND unit_${name})
endforeach()

# ---- the LAMMPS library we were built against ---------------------------------------------------
if(NOT LAMMPS_BUILD_DIR OR NOT EXISTS "${LAMMPS_BUILD_DIR}/lmp")
  message(WARNING "LAMMPS_BUILD_DIR not set (or has no lmp): only the kernel tests are built")
  return()
endif()
# (not cached: a build folder reconfigured for another LAMMPS_BUILD_DIR must link that one's)
unset(LIBLAMMPS CACHE)
find_library(LIBLAMMPS NAMES lammps PATHS ${LAMMPS_BUILD_DIR} NO_DEFAULT_PATH REQUIRED)
add_library(lammps SHARED IMPORTED)
set_target_properties(lammps PROPERTIES IMPORTED_LOCATION ${LIBLAMMPS}
  INTERFACE_INCLUDE_DIRECTORIES "${LAMMPS_SOURCE_DIR}/src")
target_link_libraries(lammps INTERFACE MPI::MPI_CXX)
set(LMP_EXECUTABLE ${LAMMPS_BUILD_DIR}/lmp)

add_library(cement_lammps_test STATIC lammps/cement_test.cpp)
target_include_directories(cement_lammps_test PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/lammps
  ${PROJECT_SOURCE_DIR}/lammps-package)    # (the layout of what styles write to restart files)
target_link_libraries(cement_lammps_test PUBLIC lammps cement_kernels GTest::gtest GTest::gmock)
target_compile_definitions(cement_lammps_test PUBLIC
  CEMENT_PLUGIN="$<TARGET_FILE:cementplugin>"
  CEMENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CEMENT_BINARY_DIR="${PROJECT_BINARY_DIR}"
  LMP_EXECUTABLE="${LMP_EXECUTABLE}")
add_dependencies(cement_lammps_test cementplugin)

file(GLOB LAMMPS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lammps/test_*.cpp)
foreach(src IN LISTS LAMMPS_TESTS)
  get_filename_component(name ${src} NAME_WE)
  add_executable(lammps_${name} ${src})
  target_link_libraries(lammps_${name} PRIVATE cement_lammps_test)
  add_test(NAME lammps.${name} COMMAND lammps_${name})
  set_tests_properties(lammps.${name} PROPERTIES ENVIRONMENT "${CEMENT_TEST_ENV}"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()

# the OPENMP forms are looked at as LAMMPS's ThrOMP
if(TARGET lammps_test_omp_styles)
  target_include_directories(lammps_test_omp_styles PRIVATE ${LAMMPS_SOURCE_DIR}/src/OPENMP)
endif()

# the bad-input suite (tests/bad_input) runs cement-build for its builder cases; it and the fuzzer
# bound every case themselves, the timeouts catch what they cannot
if(TARGET lammps_test_bad_input AND TARGET cement-build)
  add_dependencies(lammps_test_bad_input cement-build)
endif()
if(TEST lammps.test_bad_input)
  set_tests_properties(lammps.test_bad_input PROPERTIES TIMEOUT 900)
endif()
if(TEST lammps.test_fuzz)
  set_tests_properties(lammps.test_fuzz PROPERTIES TIMEOUT 300)
endif()

file(GLOB MPI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lammps/mpi_*.cpp)
foreach(src IN LISTS MPI_TESTS)
  get_filename_component(name ${src} NAME_WE)
  add_executable(lammps_${name} ${src})
  target_link_libraries(lammps_${name} PRIVATE cement_lammps_test)
  add_test(NAME lammps.${name}
    COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 $<TARGET_FILE:lammps_${name}>)
  # an exception on one rank leaves the other waiting: the timeout turns a hang into a failure
  set_tests_properties(lammps.${name} PROPERTIES ENVIRONMENT "${CEMENT_TEST_ENV}"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} TIMEOUT 300)
endforeach()

# ---- LAMMPS's force-style harness on our styles --------------------------------------------------
set(FS ${LAMMPS_SOURCE_DIR}/unittest/force-styles)
# its YAML writer and error statistics sit in force-styles/ up to LAMMPS 4Feb2025, one folder up
# (unittest/, shared with other testers) in LAMMPS 4Jul2026
set(FS_SHARED ${FS})
if(NOT EXISTS ${FS}/yaml_writer.cpp)
  set(FS_SHARED ${LAMMPS_SOURCE_DIR}/unittest)
endif()
if(EXISTS ${FS}/test_bond_style.cpp)
  add_library(style_tests STATIC ${FS_SHARED}/yaml_writer.cpp ${FS_SHARED}/error_stats.cpp
    ${FS}/test_config_reader.cpp ${FS}/test_main.cpp)
  target_compile_definitions(style_tests PRIVATE
    TEST_INPUT_FOLDER=${CMAKE_CURRENT_SOURCE_DIR}/force-styles)
  target_include_directories(style_tests PUBLIC ${FS} ${FS_SHARED} ${LAMMPS_SOURCE_DIR}/src)
  target_link_libraries(style_tests PUBLIC GTest::gmock GTest::gtest PkgConfig::YAML lammps)
  foreach(kind bond pair fix)
    if(kind STREQUAL "fix")
      set(tester test_fix_timestep)
      set(prefix fix-timestep)
    else()
      set(tester test_${kind}_style)
      set(prefix ${kind})
    endif()
    file(GLOB YAMLS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/force-styles/${prefix}-*.yaml)
    if(NOT YAMLS)
      continue()
    endif()
    add_executable(cement_${tester} ${FS}/${tester}.cpp)
    target_link_libraries(cement_${tester} PRIVATE style_tests)
    add_dependencies(cement_${tester} cementplugin)
    foreach(yaml IN LISTS YAMLS)
      get_filename_component(tname ${yaml} NAME_WE)
      # a LAMMPS whose harness differs takes its own references, where we have them:
      # force-styles/lammps-<version>/ (LAMMPS 4 Jul 2026's fix tests read their groups from
      # an input_coeffs file, coeffs.ground, and without it are all skipped)
      set(_own ${CMAKE_CURRENT_SOURCE_DIR}/force-styles/lammps-${CEMENT_LAMMPS_VERSION}/${tname}.yaml)
      if(EXISTS ${_own})
        set(yaml ${_own})
      endif()
      add_test(NAME force-styles.${tname} COMMAND cement_${tester} ${yaml})
      # the plugin is loaded at start-up from LAMMPS_PLUGIN_PATH, as users may load it
      set_tests_properties(force-styles.${tname} PROPERTIES
        ENVIRONMENT "${CEMENT_TEST_ENV}"
        WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    endforeach()
  endforeach()
endif()

# ---- builder tests (tools/builders, cement-build) ------------------------------------------------
# test_*.cpp in tests/tools: GoogleTest on the builder library; the *_lammps ones also run the
# cement-build executable and read its files back with the lmp executable (plugin from
# LAMMPS_PLUGIN_PATH).
file(GLOB TOOL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_*.cpp)
foreach(src IN LISTS TOOL_TESTS)
  get_filename_component(name ${src} NAME_WE)
  add_executable(tools_${name} ${src})
  target_link_libraries(tools_${name} PRIVATE cement_builders cement_kernels GTest::gtest GTest::gtest_main)
  target_compile_definitions(tools_${name} PRIVATE LMP_EXECUTABLE="${LMP_EXECUTABLE}"
    CEMENT_BUILD_EXE="$<TARGET_FILE:cement-build>" CEMENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(tools_${name} cement-build cementplugin)
  add_test(NAME tools.${name} COMMAND tools_${name})
  set_tests_properties(tools.${name} PROPERTIES ENVIRONMENT "${CEMENT_TEST_ENV}"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()

# ---- Python and the docs as tests ----------------------------------------------------
# Debian's python3 (python3-numpy, python3-matplotlib from tools/setup.sh), with LAMMPS's own
# Python module from the source tree the plugin is built against and its liblammps.so
find_program(CEMENT_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT CEMENT_PYTHON)
  find_program(CEMENT_PYTHON NAMES python3 REQUIRED)
endif()
set(CEMENT_PYTHON_ENV "PYTHONPATH=${LAMMPS_SOURCE_DIR}/python" "LD_LIBRARY_PATH=${LAMMPS_BUILD_DIR}")
add_test(NAME python.test_python_scene
  COMMAND ${CEMENT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_python_scene.py
          ${CMAKE_CURRENT_BINARY_DIR}/python_scene.png)
set_tests_properties(python.test_python_scene PROPERTIES TIMEOUT 300
  ENVIRONMENT "${CEMENT_TEST_ENV};${CEMENT_PYTHON_ENV}" WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# every code example of README.md, doc/*.md, doc/*.rst, run as written (tests/docs/run_doc_examples.py;
# the convention is in doc/CONTRIBUTING.md); needs the build's lammps.env (tools/setup.sh writes it)
add_test(NAME docs.examples
  COMMAND ${CEMENT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/run_doc_examples.py ${PROJECT_SOURCE_DIR}
          ${PROJECT_BINARY_DIR})
set_tests_properties(docs.examples PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77
  ENVIRONMENT "DOC_TEST_PYTHON=${CEMENT_PYTHON}")
# the extractor itself: failing examples and convention errors are caught and named
add_test(NAME docs.extractor
  COMMAND ${CEMENT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/test_doc_examples.py ${PROJECT_SOURCE_DIR}
          ${PROJECT_BINARY_DIR})
set_tests_properties(docs.extractor PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)

# ---- the KOKKOS forms (/kk) against the plain styles ----------------------------------------------
# with the LAMMPS of tools/setup.sh --kokkos (build/lammps-intree-kokkos.env, never made by the two
# README commands): setup.sh installs the package as it is now into that tree and rebuilds what
# changed, then tests/kokkos/compare_kk.py runs a bar pulled apart with each plain bond style and its
# /kk form, a block of pressed masses with pair_style bumper and bumper/kk, masses sliding and
# sticking on a slope with fix ground and ground/kk (newton on and off, 1
# and 2 threads of the OpenMP back-end). Skipped (77) where
# that build was never made; tools/check-gpu.sh runs them (label kokkos) with the CUDA back-end.
# Against LAMMPS 4Jul2026 only (setup.sh's KOKKOS build is of that version).
foreach(_kk_style viscoelastic cement bumper ground)
  if(NOT CEMENT_LAMMPS_VERSION EQUAL 20260704)
    break()
  endif()
  add_test(NAME kokkos.${_kk_style} COMMAND sh -c
    "[ -f ${PROJECT_BINARY_DIR}/lammps-intree-kokkos.env ] || { echo 'skipped: no KOKKOS build (tools/setup.sh --kokkos)'; exit 77; }; \
     CEMENT_BUILD_DIR=${PROJECT_BINARY_DIR} exec ${PROJECT_SOURCE_DIR}/tools/setup.sh --kokkos -- \
       ${CEMENT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/kokkos/compare_kk.py ${PROJECT_BINARY_DIR} ${_kk_style}")
  set_tests_properties(kokkos.${_kk_style} PROPERTIES LABELS kokkos TIMEOUT 3600 SKIP_RETURN_CODE 77
    PROCESSORS 2 RESOURCE_LOCK kokkos_build)
endforeach()
# the kernel functions the /kk styles call, compiled as CUDA device code by nvcc (compile only, no
# GPU needed; skipped where there is no nvcc)
add_test(NAME cuda.kernels_nvcc COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cuda/check_kernels_nvcc.sh
  ${CMAKE_CURRENT_BINARY_DIR}/cuda)
set_tests_properties(cuda.kernels_nvcc PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)

# ---- benchmark smoke run ----------------------------------------------------------------
# tools/run-benchmarks.sh --quick: the benchmark inputs run on tiny sizes and their logs are parsed
# into a benchmarks page in the build folder. Fails only on a LAMMPS error or an unreadable log,
# never on a timing.
add_test(NAME bench.quick
  COMMAND ${PROJECT_SOURCE_DIR}/tools/run-benchmarks.sh --quick ${PROJECT_BINARY_DIR}/bench-quick
          --build ${PROJECT_BINARY_DIR})
set_tests_properties(bench.quick PROPERTIES LABELS bench TIMEOUT 600
  ENVIRONMENT "${CEMENT_TEST_ENV};LMP=${LMP_EXECUTABLE}")

# ---- the set-up itself -------------------------------------------------------------------
# every script parses and passes shellcheck; and a first set-up's fetch of the LAMMPS source (the
# Debian source package, its SHA256, its patches) into an empty cache, through the same code path
# as tools/setup.sh on a fresh machine, without the build
add_test(NAME setup.scripts COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/setup/check_scripts.sh)
add_test(NAME setup.licence COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/setup/check_licence.sh)
# tools/setup.sh --kokkos refuses bad settings before any build; tools/check-gpu.sh skips (exit 0)
# where nvidia-smi finds no GPU
add_test(NAME setup.kokkos_settings COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/setup/test_kokkos_setup.sh)
set_tests_properties(setup.kokkos_settings PROPERTIES TIMEOUT 300
  ENVIRONMENT "LAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR};LAMMPS_CEMENT_LAMMPS=${CEMENT_LAMMPS_VERSION}")
if(CEMENT_LAMMPS_VERSION EQUAL 20250204 OR CEMENT_LAMMPS_VERSION EQUAL 20260704)
  add_test(NAME setup.fetch_fresh COMMAND sh -c
    "cache=$(mktemp -d) && LAMMPS_CEMENT_CACHE=$cache LAMMPS_CEMENT_LAMMPS=${CEMENT_LAMMPS_VERSION} \
     ${PROJECT_SOURCE_DIR}/tools/setup.sh --fetch-only; rc=$?; rm -rf $cache; exit $rc")
  set_tests_properties(setup.fetch_fresh PROPERTIES TIMEOUT 600 ENVIRONMENT "LAMMPS_SOURCE_DIR=")
endif()

# ---- the package built inside LAMMPS, as src/CEMENT ----------------------------------------------
# tools/setup.sh --in-tree installs the package as it is now into a copy of this LAMMPS's source in
# the cache (tools/install-in-tree.sh) and builds that LAMMPS (once whole, about 7 minutes on 2
# cores; later only the package files that changed), then tests/intree/run_examples.sh runs the
# examples of examples/PACKAGES/cement with it and with the plugin, on 1 and 2 ranks. On by default
# against the default LAMMPS (CI's first suite); `ctest -LE intree` leaves it out.
if(CEMENT_LAMMPS_VERSION EQUAL 20260704)
  set(_in_tree_default ON)
else()
  set(_in_tree_default OFF)
endif()
option(CEMENT_TEST_IN_TREE "test the package built inside LAMMPS (a second LAMMPS build)" ${_in_tree_default})
if(CEMENT_TEST_IN_TREE)
  # without LD_LIBRARY_PATH: build/lammps.env puts the plugin's liblammps.so there, which the
  # in-tree lmp would load in place of its own (which has CEMENT); each lmp finds its own by RUNPATH
  add_test(NAME intree.examples
    COMMAND ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH
            ${PROJECT_SOURCE_DIR}/tools/setup.sh --in-tree -- ${CMAKE_CURRENT_SOURCE_DIR}/intree/run_examples.sh
            ${PROJECT_BINARY_DIR})
  # the build and the 2-rank runs take both cores; started first (COST), as the longest test
  set_tests_properties(intree.examples PROPERTIES LABELS intree TIMEOUT 3600 PROCESSORS 2 COST 10000
    ENVIRONMENT "${CEMENT_TEST_ENV};LMP=${LMP_EXECUTABLE};CEMENT_BUILD_DIR=${PROJECT_BINARY_DIR};LAMMPS_CEMENT_LAMMPS=${CEMENT_LAMMPS_VERSION};LAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR}")
endif()

# ---- the figures' outcomes as the paper tells them ----------------------------------
# tools/scene_outcome.py: each figure's scene over an ensemble of 5 perturbed strikes; at least 4
# of them must show the paper's outcome (doc/scenes.md, "The figures' outcomes"), at the scene's
# timestep, at half of it, and on 2 MPI ranks. The classifier itself: tests/python/test_scene_outcome.py.
add_test(NAME python.test_scene_outcome
  COMMAND ${CEMENT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_scene_outcome.py)
foreach(fig 12 13 14 15)
  foreach(mode dt dt_half np2)
    set(args "")
    if(mode STREQUAL "dt_half")
      set(args --dt-factor 0.5)
    elseif(mode STREQUAL "np2")
      set(args --np 2)
    endif()
    add_test(NAME scenes.outcome_fig${fig}_${mode}
      COMMAND ${CEMENT_PYTHON} ${PROJECT_SOURCE_DIR}/tools/scene_outcome.py ensemble ${fig} --need 4
              ${args} -- -var builder ${PROJECT_BINARY_DIR}/cement-build)
    set_tests_properties(scenes.outcome_fig${fig}_${mode} PROPERTIES LABELS scenes TIMEOUT 900
      ENVIRONMENT "${CEMENT_TEST_ENV};LMP=${LMP_EXECUTABLE}")
    if(mode STREQUAL "np2")
      set_tests_properties(scenes.outcome_fig${fig}_${mode} PROPERTIES PROCESSORS 2)
    endif()
  endforeach()
endforeach()
# the scenes run from any working folder, writing there (doc/scenes.md)
add_test(NAME setup.run_anywhere COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/setup/test_run_anywhere.sh)
set_tests_properties(setup.run_anywhere PROPERTIES TIMEOUT 300
  ENVIRONMENT "${CEMENT_TEST_ENV};LMP=${LMP_EXECUTABLE}")
# the shipped scenes with the OPENMP forms (-sf omp -pk omp 2): they run, and the strikes of
# Figures 12 and 15 give the plain runs' SUMMARY
add_test(NAME setup.omp_scenes COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/setup/test_omp_scenes.sh)
set_tests_properties(setup.omp_scenes PROPERTIES TIMEOUT 900 PROCESSORS 2
  ENVIRONMENT "${CEMENT_TEST_ENV};LMP=${LMP_EXECUTABLE}")
# the figures' pictures (tools/figure_pictures.sh): panels and GIF of short strikes, its errors
add_test(NAME setup.figure_pictures COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/setup/test_figure_pictures.sh)
set_tests_properties(setup.figure_pictures PROPERTIES TIMEOUT 300
  ENVIRONMENT "${CEMENT_TEST_ENV};LMP=${LMP_EXECUTABLE}")
# ---- masonry validation, part 2 (doc/validation_arch.md) ------------------------------------
# tests/python/test_validation_arch.py: the thrust-line limit against the classical arch; the dry
# arch of 11 voussoirs stands at t/R 0.13 and falls at 0.09 with the predicted hinges; the
# cemented beam in three-point bending breaks first at mid-span on its tension face at beam
# theory's load (on 1 and 2 ranks)
foreach(case limit arch beam)
  add_test(NAME validation.arch_${case}
    COMMAND ${CEMENT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_validation_arch.py ${case})
  set_tests_properties(validation.arch_${case} PROPERTIES TIMEOUT 300
    ENVIRONMENT "${CEMENT_TEST_ENV};LMP=${LMP_EXECUTABLE}" WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()
set_tests_properties(validation.arch_beam PROPERTIES PROCESSORS 2)

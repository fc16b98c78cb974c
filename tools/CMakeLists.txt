# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
# lammps-cement tools: the atom builders (cement-build), C++17 with Eigen, no LAMMPS needed.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(cement_builders STATIC
  builders/geometry.cpp builders/network.cpp builders/atom_check.cpp builders/assembly.cpp
  builders/sparse.cpp builders/size.cpp builders/writer.cpp builders/scene.cpp builders/scene_check.cpp builders/dry_check.cpp builders/material.cpp builders/cli.cpp)
target_include_directories(cement_builders PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/builders)
target_link_libraries(cement_builders PUBLIC cement_kernels Eigen3::Eigen)
target_compile_options(cement_builders PRIVATE -Wall -Wextra)

add_executable(cement-build builders/main.cpp)
target_link_libraries(cement-build PRIVATE cement_builders)
set_target_properties(cement-build PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

cmake_minimum_required(VERSION 3.13.4)

find_package(deal.II 9.4 REQUIRED
  HINTS ${DEAL_II_DIR} ../ ../../ $ENV{DEAL_II_DIR})

# meshfrac needs a deal.II with these features: fail early and clearly.
foreach(_feature MPI P4EST TRILINOS GMSH)
  if(NOT DEAL_II_WITH_${_feature})
    message(FATAL_ERROR
      "\nmeshfrac needs deal.II configured with ${_feature} "
      "(DEAL_II_WITH_${_feature} is OFF in ${deal.II_DIR}). "
      "On Debian 12 install the package libdeal.ii-dev, which has it.\n")
  endif()
endforeach()
if(NOT DEAL_II_GMSH_WITH_API)
  message(FATAL_ERROR
    "\nmeshfrac needs deal.II built against the gmsh API (DEAL_II_GMSH_WITH_API).\n")
endif()

deal_ii_initialize_cached_variables()

# Debian's deal.II carries its packaging flags into DEAL_II_CXX_FLAGS, -g among
# them: debug information makes every compile about 20% slower and the objects
# ten times larger. A Release build leaves it out (a Debug build has its own
# -ggdb from DEAL_II_CXX_FLAGS_DEBUG).
string(REGEX REPLACE "(^| )-g( |$)" " " DEAL_II_CXX_FLAGS "${DEAL_II_CXX_FLAGS}")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

project(meshfrac CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_path(GMSH_INCLUDE_DIR gmsh.h)
find_library(GMSH_LIBRARY gmsh)
if(NOT GMSH_INCLUDE_DIR OR NOT GMSH_LIBRARY)
  message(FATAL_ERROR "\nmeshfrac needs the gmsh C++ API (Debian package libgmsh-dev).\n")
endif()

# Executables go straight into the build directory (the contract allows build/ or build/bin/).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# One shared library with everything but the thin mains.
file(GLOB_RECURSE MESHFRAC_LIBRARY_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/source/*.cc)
list(FILTER MESHFRAC_LIBRARY_SOURCES EXCLUDE REGEX "/source/main/")
# The target is meshfrac_library (the executable is called meshfrac); the file is
# libmeshfrac.so.
add_library(meshfrac_library SHARED ${MESHFRAC_LIBRARY_SOURCES})
set_target_properties(meshfrac_library PROPERTIES OUTPUT_NAME meshfrac)
target_include_directories(meshfrac_library PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_include_directories(meshfrac_library SYSTEM PUBLIC ${GMSH_INCLUDE_DIR})
target_link_libraries(meshfrac_library Eigen3::Eigen ${GMSH_LIBRARY})
deal_ii_setup_target(meshfrac_library)
# The deal.II and standard headers that most files include, parsed once
# (about half of a file's compile time): the library's precompiled header
# and the tests' (tests/CMakeLists.txt).
set(MESHFRAC_PRECOMPILED_HEADERS
  <algorithm> <cmath> <filesystem> <fstream> <iomanip> <iostream> <map>
  <sstream> <string> <vector>
  <deal.II/base/bounding_box.h> <deal.II/base/mpi.h>
  <deal.II/base/parameter_handler.h> <deal.II/base/point.h>
  <deal.II/base/symmetric_tensor.h> <deal.II/base/tensor.h>
  <deal.II/distributed/tria.h> <deal.II/dofs/dof_handler.h>
  <deal.II/fe/fe_system.h> <deal.II/grid/grid_generator.h>
  <deal.II/grid/grid_tools.h> <deal.II/lac/full_matrix.h>
  <deal.II/lac/la_parallel_vector.h> <deal.II/lac/vector.h>
  <deal.II/numerics/rtree.h>)
target_precompile_headers(meshfrac_library PRIVATE ${MESHFRAC_PRECOMPILED_HEADERS})
# No fused multiply-add anywhere: the x86-64-v4 clones of the kernels
# (include/meshfrac/core/kernel_clones.h) then round as the portable code,
# and on the portable x86-64 target (no FMA instructions) the flag changes
# nothing.
target_compile_options(meshfrac_library PRIVATE -ffp-contract=off)
option(MESHFRAC_KERNEL_CLONES
  "Compile the explicit step's kernels for x86-64-v4 too (GCC, picked at run time)" ON)
if(MESHFRAC_KERNEL_CLONES)
  target_compile_definitions(meshfrac_library PRIVATE MESHFRAC_WITH_KERNEL_CLONES)
endif()
# The kernels of the explicit step (gather, scatter, material update) run
# 10^4 - 10^5 times per study: -O3 (vectorisation) on top of deal.II's -O2,
# and -fno-semantic-interposition so that the per-point helpers of these
# files may be inlined instead of called through the PLT of the shared
# library (benchmarks/explicit_throughput measures the step; the gain of
# this flag alone was within the noise of the shared machine).
set_source_files_properties(
  ${CMAKE_SOURCE_DIR}/source/efg_solid/efg_explicit_system.cc
  ${CMAKE_SOURCE_DIR}/source/efg_solid/nodal_stabilisation.cc
  ${CMAKE_SOURCE_DIR}/source/material/hypoelastic_model.cc
  ${CMAKE_SOURCE_DIR}/source/shell/shell_explicit_system.cc
  ${CMAKE_SOURCE_DIR}/source/shell/shell_element.cc
  ${CMAKE_SOURCE_DIR}/source/shell/fibre_material.cc
  PROPERTIES COMPILE_OPTIONS
  "$<$<CONFIG:Release>:-O3;-fno-semantic-interposition>"
  # The precompiled header is built with -O2.
  SKIP_PRECOMPILE_HEADERS ON)

# Thin executables: one per file in source/main/.
file(GLOB MESHFRAC_MAINS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/source/main/*.cc)
foreach(_main ${MESHFRAC_MAINS})
  get_filename_component(_name ${_main} NAME_WE)
  add_executable(${_name} ${_main})
  target_link_libraries(${_name} meshfrac_library)
  deal_ii_setup_target(${_name})
endforeach()

enable_testing()
add_subdirectory(tests)

option(MESHFRAC_BENCHMARKS
  "Build the benchmark programs in benchmarks/ (not part of ctest)" OFF)
if(MESHFRAC_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# The API reference (doc/Doxyfile.in): `make doc`, if doxygen is installed.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  configure_file(${CMAKE_SOURCE_DIR}/doc/Doxyfile.in
                 ${CMAKE_BINARY_DIR}/doc/Doxyfile @ONLY)
  add_custom_target(doc
    COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_BINARY_DIR}/doc/Doxyfile
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
    COMMENT "Doxygen: build/doc/html/index.html")
endif()

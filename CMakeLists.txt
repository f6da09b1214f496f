# Mesh_gradation: anisotropic mesh gradation control for CGAL-style meshes.
cmake_minimum_required(VERSION 3.16)
project(CGAL_Mesh_gradation VERSION 0.1.0 LANGUAGES CXX)

# Pitfall (CGAL 5.5.1): testing must be enabled before find_package(CGAL).
include(CTest)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost REQUIRED)
# Optional: MPI and Boost.MPI, for distributed grading (<CGAL/Mesh_gradation/distributed.h>);
# with them, the distributed test and example are built.
find_package(MPI QUIET COMPONENTS CXX)
find_package(Boost QUIET COMPONENTS mpi serialization)
if(MPI_CXX_FOUND AND TARGET Boost::mpi)
  set(MESH_GRADATION_WITH_MPI ON)
  message(STATUS "Mesh_gradation: MPI and Boost.MPI found, distributed test and example enabled")
  # Tests run more processes than a small machine has cores: Open MPI wants to be told.
  set(MESH_GRADATION_MPIEXEC_FLAGS ${MPIEXEC_PREFLAGS})
  execute_process(COMMAND ${MPIEXEC_EXECUTABLE} --version OUTPUT_VARIABLE mpiexec_version ERROR_QUIET)
  if(mpiexec_version MATCHES "Open MPI|OpenRTE")
    list(APPEND MESH_GRADATION_MPIEXEC_FLAGS --oversubscribe)
  endif()
  # Open MPI refuses to run as root (CI runs as root) unless told so, and looks for ssh even to
  # start processes on this machine only (/bin/false stands in for it); these do nothing elsewhere.
  set(MESH_GRADATION_MPIEXEC_ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_plm_rsh_agent=false")
else()
  set(MESH_GRADATION_WITH_MPI OFF)
endif()
# TBB is optional; with it, the tests also run Mesh_3's parallel mode on a graded field.
find_package(TBB QUIET)
include(CGAL_TBB_support)
if(TARGET CGAL::TBB_support)
  message(STATUS "Mesh_gradation: TBB found, parallel tests enabled")
endif()

option(MESH_GRADATION_WARNINGS_AS_ERRORS "Treat warnings of the project's own targets as errors" OFF)
option(MESH_GRADATION_BUILD_EXAMPLES "Build the examples" ON)
# The benchmarks (benchmark/README.md) are not needed by any test and cost about as much
# to compile as the tests: off by default, -DMESH_GRADATION_BUILD_BENCHMARKS=ON adds them.
option(MESH_GRADATION_BUILD_BENCHMARKS "Build the benchmarks" OFF)

# The library: header only.
add_library(CGAL_Mesh_gradation INTERFACE)
add_library(CGAL::Mesh_gradation ALIAS CGAL_Mesh_gradation)
target_include_directories(CGAL_Mesh_gradation INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(CGAL_Mesh_gradation INTERFACE cxx_std_17)
target_link_libraries(CGAL_Mesh_gradation INTERFACE CGAL::CGAL Eigen3::Eigen)
set_target_properties(CGAL_Mesh_gradation PROPERTIES EXPORT_NAME Mesh_gradation)

# Flags for the project's own executables (tests, examples, benchmarks), not for users.
add_library(mesh_gradation_project_flags INTERFACE)
target_compile_options(mesh_gradation_project_flags INTERFACE -Wall -Wextra
  $<$<BOOL:${MESH_GRADATION_WARNINGS_AS_ERRORS}>:-Werror>)

set(MESH_GRADATION_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
# The Medit files of the tests, which the tool's tests read too.
set(MESH_GRADATION_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/test/Mesh_gradation/data")
# The examples' headers that tests and benchmarks include (the structured cube, the pipes domain).
set(MESH_GRADATION_EXAMPLES_DIR "${CMAKE_CURRENT_SOURCE_DIR}/examples/Mesh_gradation")

if(BUILD_TESTING)
  add_subdirectory(test/Mesh_gradation)
endif()
# CGAL's layout: the examples the manual cites, then the command-line tool and the
# drawer of the manual's pictures, each in a folder of its own.
if(MESH_GRADATION_BUILD_EXAMPLES)
  add_subdirectory(examples/Mesh_gradation)
  add_subdirectory(examples/Mesh_gradation_tool)
  add_subdirectory(examples/Mesh_gradation_figures)
endif()
if(MESH_GRADATION_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/Mesh_gradation)
endif()

# `cmake --build <dir> --target mesh_gradation_tests` builds what `ctest -LE example` runs: the
# test executables and the command-line tool, without the examples. CI's sanitizer pass uses it:
# there each translation unit costs minutes, and the examples, which call the headers that the
# tests call, run in the Release pass.
if(BUILD_TESTING)
  get_property(test_targets GLOBAL PROPERTY MESH_GRADATION_TEST_TARGETS)
  add_custom_target(mesh_gradation_tests)
  add_dependencies(mesh_gradation_tests ${test_targets})
  if(TARGET mesh_gradation)
    add_dependencies(mesh_gradation_tests mesh_gradation)
  endif()
endif()

# Installation and a CMake package, so that find_package(CGAL_Mesh_gradation) works.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS CGAL_Mesh_gradation EXPORT CGAL_Mesh_gradationTargets)
set(MESH_GRADATION_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/CGAL_Mesh_gradation)
install(EXPORT CGAL_Mesh_gradationTargets NAMESPACE CGAL:: DESTINATION ${MESH_GRADATION_CMAKE_DIR})
configure_package_config_file(cmake/CGAL_Mesh_gradationConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/CGAL_Mesh_gradationConfig.cmake
  INSTALL_DESTINATION ${MESH_GRADATION_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/CGAL_Mesh_gradationConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/CGAL_Mesh_gradationConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/CGAL_Mesh_gradationConfigVersion.cmake
        DESTINATION ${MESH_GRADATION_CMAKE_DIR})

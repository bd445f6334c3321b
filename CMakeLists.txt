# pendular: header-only C++20 library, CMake package pendular::pendular.
#
# Options (cache variables; "top level" = pendular is the top project, not added
# with add_subdirectory):
#   PENDULAR_BUILD_TESTS       ON at top level   doctest suite (ctest), needs doctest
#   PENDULAR_BUILD_TOOLS       ON at top level   tools/pendular-* and the examples/ programs
#   PENDULAR_INSTALL_TOOLS     ON if BUILD_TOOLS install tools/pendular-* into bin/ (OFF,
#                                                and hidden, when tools are not built);
#                                                a tool not yet built is skipped, so
#                                                `cmake --install` works before any build
#   PENDULAR_BUILD_BENCHMARKS  OFF               Google Benchmark suite (bench/)
#   PENDULAR_SANITIZE          OFF               ASan + UBSan on tests, tools, benchmarks
#   PENDULAR_WERROR            ON at top level   -Werror on tests, tools, benchmarks
#   PENDULAR_NVCC              found if present  nvcc for the CUDA compile test (tests/)
#   PENDULAR_BUILD_PYTHON      ON at top level   Python module (python/, docs/python.md); built
#                                                when pybind11 and Python3 are found (skipped
#                                                with a message otherwise, and under SANITIZE)
#   PENDULAR_BUILD_LAMMPS      ON at top level   LAMMPS pair style (integrations/lammps/,
#                                                docs/lammps.md); built when LAMMPS and its
#                                                fetched headers are found (skipped with a
#                                                message otherwise, and under SANITIZE)
# None of these changes the installed headers or pendular::pendular.
#
# Build type: single-config generators default to Release when CMAKE_BUILD_TYPE is
# empty at top level (the tools are meant to run fast); the presets set their own.
#
# Install (header-only, nothing to build first):
#   cmake -S . -B build && cmake --install build --prefix <prefix>
# installs include/pendular/, share/cmake/pendular/ (pendularConfig.cmake, version
# file, targets) and, if built, bin/pendular-*. Components: pendular_Development
# (headers + package files), pendular_Runtime (tools).
#
# Dependencies of pendular::pendular: Eigen 3.4 (Eigen3::Eigen, used by dem/,
# homogenize/ and theory/fit.hpp; found here and by the installed package config).
cmake_minimum_required(VERSION 3.25)
project(pendular VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Header-only C++20 wet-granular micromechanics (pendular regime)")

# Top-level builds get tests/tools; consumers via add_subdirectory get only the target.
set(_pendular_top OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(_pendular_top ON)
endif()
option(PENDULAR_BUILD_TESTS      "Build the doctest suite"                 ${_pendular_top})
option(PENDULAR_BUILD_TOOLS      "Build the command-line tools and demos" ${_pendular_top})
include(CMakeDependentOption)
cmake_dependent_option(PENDULAR_INSTALL_TOOLS "Install the command-line tools that were built"
                       ON PENDULAR_BUILD_TOOLS OFF)
option(PENDULAR_BUILD_BENCHMARKS "Build the Google Benchmark suite"        OFF)
option(PENDULAR_SANITIZE         "Build with AddressSanitizer + UBSan"     OFF)
option(PENDULAR_WERROR           "Treat warnings as errors"                ${_pendular_top})
option(PENDULAR_BUILD_PYTHON     "Build the Python module if pybind11 is found" ${_pendular_top})
option(PENDULAR_BUILD_LAMMPS     "Build the LAMMPS pair style if LAMMPS is found" ${_pendular_top})

# Default build type (single-config generators, top level only; a parent project's
# choice is left alone).
get_property(_pendular_multi_config GLOBAL PROPERTY GENERATOR_IS_MULTI_CONFIG)
if(_pendular_top AND NOT _pendular_multi_config AND NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING
      "Build type: Debug, Release, RelWithDebInfo or MinSizeRel" FORCE)
  set_property(CACHE CMAKE_BUILD_TYPE PROPERTY STRINGS Debug Release RelWithDebInfo MinSizeRel)
  message(STATUS "pendular: no CMAKE_BUILD_TYPE given, using Release "
                 "(pass -DCMAKE_BUILD_TYPE=... or use a preset to choose)")
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# dem/, homogenize/ and theory/fit.hpp use Eigen; the target carries it so that a
# consumer linking pendular::pendular can include any layer. The installed
# pendularConfig.cmake finds the same (find_dependency(Eigen3 3.4 NO_MODULE)).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(pendular INTERFACE)
add_library(pendular::pendular ALIAS pendular)
target_include_directories(pendular INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(pendular INTERFACE cxx_std_20)
target_link_libraries(pendular INTERFACE Eigen3::Eigen)

# ---- install + export ------------------------------------------------------
# Header-only: these rules need nothing built. Tools add theirs in tools/.
install(TARGETS pendular EXPORT pendularTargets COMPONENT pendular_Development)
install(DIRECTORY include/pendular DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        COMPONENT pendular_Development)
set(PENDULAR_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/pendular)
install(EXPORT pendularTargets NAMESPACE pendular:: DESTINATION ${PENDULAR_CMAKE_DIR}
        COMPONENT pendular_Development)
configure_package_config_file(cmake/pendularConfig.cmake.in
  ${PROJECT_BINARY_DIR}/pendularConfig.cmake INSTALL_DESTINATION ${PENDULAR_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/pendularConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/pendularConfig.cmake
              ${PROJECT_BINARY_DIR}/pendularConfigVersion.cmake
        DESTINATION ${PENDULAR_CMAKE_DIR} COMPONENT pendular_Development)

# ---- project-internal builds -----------------------------------------------
if(PENDULAR_BUILD_TESTS OR PENDULAR_BUILD_TOOLS OR PENDULAR_BUILD_BENCHMARKS OR PENDULAR_BUILD_PYTHON
   OR PENDULAR_BUILD_LAMMPS)
  include(cmake/pendular_internal.cmake)
endif()
if(PENDULAR_BUILD_TOOLS)
  add_subdirectory(tools)
  add_subdirectory(examples)
endif()
if(PENDULAR_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(PENDULAR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PENDULAR_BUILD_LAMMPS)
  add_subdirectory(integrations/lammps)
endif()
if(PENDULAR_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# The LAMMPS pair style `pendular` (docs/lammps.md): libpendular_lammps.so (the style and
# pendular_lammps_register(), for Python), the driver pendular-lmp, the example input
# and the tests (label `lammps`).
#
# Needs Debian's LAMMPS (liblammps-dev, found with find_package(LAMMPS CONFIG); no
# version asked: its version check is exact) and the headers liblammps-dev lacks,
# fetched by scripts/fetch-lammps-headers into PENDULAR_LAMMPS_HEADERS. Without
# either, this directory is skipped with one status line.

# Under ASan + UBSan the style is skipped: liblammps and Open MPI are not
# instrumented, so the sanitizers would see half of every call and report the
# other library's allocations (and Open MPI's own leaks) as ours.
if(PENDULAR_SANITIZE)
  message(STATUS "pendular: LAMMPS pair style skipped under PENDULAR_SANITIZE (liblammps is not instrumented)")
  return()
endif()

find_package(LAMMPS CONFIG QUIET)
if(NOT LAMMPS_FOUND)
  message(STATUS "pendular: LAMMPS pair style skipped (no LAMMPS CMake package: apt-get install liblammps-dev)")
  return()
endif()

if(NOT PENDULAR_LAMMPS_HEADERS)
  # The script's cache path, if it fetched before (it fetches nothing with --path).
  execute_process(COMMAND ${PROJECT_SOURCE_DIR}/scripts/fetch-lammps-headers --path
                  OUTPUT_VARIABLE _lmp_inc RESULT_VARIABLE _lmp_rc OUTPUT_STRIP_TRAILING_WHITESPACE
                  ERROR_QUIET)
  if(_lmp_rc EQUAL 0)
    set(PENDULAR_LAMMPS_HEADERS "${_lmp_inc}" CACHE PATH
        "LAMMPS headers liblammps-dev lacks (scripts/fetch-lammps-headers prints it)")
  endif()
endif()
if(NOT PENDULAR_LAMMPS_HEADERS OR NOT EXISTS "${PENDULAR_LAMMPS_HEADERS}/fix_neigh_history.h"
   OR NOT EXISTS "${PENDULAR_LAMMPS_HEADERS}/fmt/format.h")
  message(STATUS "pendular: LAMMPS pair style skipped (LAMMPS headers missing: run scripts/fetch-lammps-headers)")
  return()
endif()
message(STATUS "pendular: LAMMPS pair style with LAMMPS ${LAMMPS_VERSION}, headers in ${PENDULAR_LAMMPS_HEADERS}")

add_library(pendular_lammps SHARED pair_pendular.cpp)
# LAMMPS's headers (imported target, the fetched ones) are SYSTEM: the project's
# warnings-as-errors apply to our code only.
target_include_directories(pendular_lammps SYSTEM PUBLIC ${PENDULAR_LAMMPS_HEADERS})
target_include_directories(pendular_lammps PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pendular_lammps PUBLIC LAMMPS::lammps PRIVATE pendular_internal)
set_target_properties(pendular_lammps PROPERTIES OUTPUT_NAME pendular_lammps)

add_executable(pendular-lmp pendular_lmp.cpp)
target_link_libraries(pendular-lmp PRIVATE pendular_lammps pendular_internal)

add_subdirectory(tests)

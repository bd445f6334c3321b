# Tests of the LAMMPS pair style (label `lammps`; built only with the style).
add_executable(test_lammps_two_spheres two_spheres.cpp)
target_link_libraries(test_lammps_two_spheres PRIVATE pendular_lammps pendular_internal)
add_test(NAME lammps/two_spheres COMMAND test_lammps_two_spheres ${CMAKE_CURRENT_BINARY_DIR}/two_spheres.pendtab)
add_executable(test_lammps_restart restart.cpp)
target_link_libraries(test_lammps_restart PRIVATE pendular_lammps pendular_internal)
add_test(NAME lammps/restart_write COMMAND test_lammps_restart write ${CMAKE_CURRENT_BINARY_DIR}/restart.bin)
add_test(NAME lammps/restart_read COMMAND test_lammps_restart read ${CMAKE_CURRENT_BINARY_DIR}/restart.bin)
set_tests_properties(lammps/restart_write PROPERTIES LABELS lammps FIXTURES_SETUP lammps_restart)
# A restart file with damaged pair settings is refused (needs /usr/bin/python3, found below).
set_tests_properties(lammps/restart_read PROPERTIES LABELS lammps FIXTURES_REQUIRED lammps_restart)

find_program(PENDULAR_MPIEXEC NAMES mpirun mpiexec)
find_program(PENDULAR_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(PENDULAR_MPIEXEC AND PENDULAR_PYTHON3)
  add_test(NAME lammps/packing_mpi
           COMMAND ${PENDULAR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/packing_mpi.py $<TARGET_FILE:pendular-lmp>
                   ${CMAKE_CURRENT_SOURCE_DIR}/../examples/wet_packing.in ${PENDULAR_MPIEXEC}
                   ${CMAKE_CURRENT_BINARY_DIR}/packing_mpi)
  set_tests_properties(lammps/packing_mpi PROPERTIES TIMEOUT 600)
  add_test(NAME lammps/packing_mpi_suction
           COMMAND ${PENDULAR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/packing_mpi.py $<TARGET_FILE:pendular-lmp>
                   ${CMAKE_CURRENT_SOURCE_DIR}/../examples/wet_packing.in ${PENDULAR_MPIEXEC}
                   ${CMAKE_CURRENT_BINARY_DIR}/packing_mpi_suction suction)
  set_tests_properties(lammps/packing_mpi_suction PROPERTIES TIMEOUT 600 LABELS lammps)
else()
  message(STATUS "pendular: LAMMPS MPI test skipped (no mpirun or /usr/bin/python3)")
endif()
set_property(TEST lammps/two_spheres PROPERTY LABELS lammps)
if(TEST lammps/packing_mpi)
  set_property(TEST lammps/packing_mpi PROPERTY LABELS lammps)
endif()

if(PENDULAR_PYTHON3)
  add_test(NAME lammps/restart_damaged
           COMMAND ${PENDULAR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/restart_damaged.py $<TARGET_FILE:pendular-lmp>
                   ${CMAKE_CURRENT_SOURCE_DIR}/refuse ${CMAKE_CURRENT_BINARY_DIR}/restart_damaged)
  set_tests_properties(lammps/restart_damaged PROPERTIES LABELS lammps)
endif()

# The Python route (python3-lammps, registration through ctypes): a smoke test that
# the example runs and forms bridges.
if(PENDULAR_PYTHON3)
  execute_process(COMMAND ${PENDULAR_PYTHON3} -c "import lammps" RESULT_VARIABLE _no_lammps_py
                  OUTPUT_QUIET ERROR_QUIET)
  if(_no_lammps_py EQUAL 0)
    add_test(NAME lammps/python_example
             COMMAND ${PENDULAR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/../examples/wet_packing.py
                     $<TARGET_FILE:pendular_lammps> 1000)
    set_tests_properties(lammps/python_example PROPERTIES LABELS lammps
                         PASS_REGULAR_EXPRESSION "spheres 2352, bridges [1-9][0-9]*, ")
  endif()
endif()

# Bad input is refused with a LAMMPS error naming the keyword, value and range.
foreach(_case theta newton film volume min_fraction tabulate cutoff gamma table redefine)
  add_test(NAME lammps/refuse_${_case}
           COMMAND pendular-lmp -in ${CMAKE_CURRENT_SOURCE_DIR}/refuse/${_case}.in -var dir
                   ${CMAKE_CURRENT_SOURCE_DIR}/refuse -log none -echo none)
  set_tests_properties(lammps/refuse_${_case} PROPERTIES LABELS lammps)
endforeach()
set_tests_properties(lammps/refuse_theta PROPERTIES PASS_REGULAR_EXPRESSION
  "ERROR: pair_style pendular: .*invalid parameter theta = 2: allowed range \\[0, 0.87")
set_tests_properties(lammps/refuse_newton PROPERTIES PASS_REGULAR_EXPRESSION
  "ERROR: pair pendular: needs newton off")
set_tests_properties(lammps/refuse_film PROPERTIES PASS_REGULAR_EXPRESSION
  "ERROR: pair pendular: needs the per-atom film volume d_film")
set_tests_properties(lammps/refuse_redefine PROPERTIES PASS_REGULAR_EXPRESSION
  "ERROR: pair_style pendular: cannot be redefined after a run")
set_tests_properties(lammps/refuse_gamma PROPERTIES PASS_REGULAR_EXPRESSION
  "ERROR: pair_style pendular: .*invalid parameter gamma = -0.072: allowed range \\(0, inf\\)")
set_tests_properties(lammps/refuse_table PROPERTIES PASS_REGULAR_EXPRESSION
  "ERROR: pair_style pendular: .*invalid parameter table = some.bin: allowed only with law tabulated")
set_tests_properties(lammps/refuse_cutoff PROPERTIES PASS_REGULAR_EXPRESSION
  "ERROR: pair pendular: cutoff = 0.0009 m: allowed >= 0.00")
set_tests_properties(lammps/refuse_volume PROPERTIES PASS_REGULAR_EXPRESSION
  "ERROR: pair pendular: radii .* invalid parameter V/R_D\\^3 = 8000: allowed range")
# a bridge of 0.001 x 1e-12 m^3 between spheres of 0.5 mm: V/R^3 8e-6, below Willett's 1e-5
set_tests_properties(lammps/refuse_min_fraction PROPERTIES PASS_REGULAR_EXPRESSION
  "ERROR: pair pendular: radii .* invalid parameter min_fraction = 0.001: allowed range \\[0.00125, 1\\]")

# radii of 0.5 mm against a constant-suction table over 0.1-0.4 mm
set_tests_properties(lammps/refuse_tabulate PROPERTIES PASS_REGULAR_EXPRESSION
  "ERROR: pair pendular: radii .* invalid parameter R1 \\(table range\\) = 0.0005: allowed range \\[0.0001, 0.0004\\] m")

# The same scene in LAMMPS and in pendular's stepper: the same trajectory over the
# first 3,000 steps (docs/lammps.md has the longer, statistical comparison).
add_executable(test_lammps_stepper_compare stepper_compare.cpp)
target_link_libraries(test_lammps_stepper_compare PRIVATE pendular_lammps pendular_internal)
add_test(NAME lammps/stepper_compare COMMAND test_lammps_stepper_compare first 3000 250)
set_tests_properties(lammps/stepper_compare PROPERTIES LABELS lammps)

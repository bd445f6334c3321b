find_package(doctest REQUIRED)

# One doctest main shared by all test programs.
add_library(pendular_doctest_main OBJECT doctest_main.cpp)
target_link_libraries(pendular_doctest_main PUBLIC pendular_internal doctest::doctest)

# Every tests/<group>/*.cpp is its own test program, labelled with its group.
foreach(group unit stability reference scenes)
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${group}/*.cpp)
  foreach(_src IN LISTS _srcs)
    get_filename_component(_stem ${_src} NAME_WE)
    set(_name test_${group}_${_stem})
    add_executable(${_name} ${_src})
    target_link_libraries(${_name} PRIVATE pendular_doctest_main)
    # the example scenes (examples/<scene>/scene.hpp), not installed with the library
    target_include_directories(${_name} PRIVATE ${PROJECT_SOURCE_DIR}/examples)
    target_compile_definitions(${_name} PRIVATE
      PENDULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      PENDULAR_BINARY_DIR="${PROJECT_BINARY_DIR}")
    add_test(NAME ${group}/${_stem} COMMAND ${_name})
    set_tests_properties(${group}/${_stem} PROPERTIES LABELS ${group})
  endforeach()
endforeach()

# Fuzz targets of the text readers, run by a bounded mutation loop (tests/fuzz/).
add_subdirectory(fuzz)

# Command-line tools, exercised end to end by shell scripts.
file(GLOB _cli CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(_script IN LISTS _cli)
  get_filename_component(_stem ${_script} NAME_WE)
  add_test(NAME cli/${_stem} COMMAND bash ${_script} $<TARGET_FILE_DIR:pendular-force>)
  set_tests_properties(cli/${_stem} PROPERTIES LABELS cli)
endforeach()

# The installed package (installed right after configuring, nothing built) and
# add_subdirectory both work for a consumer project that includes every layer.
# The consumer is built without a build type (quickest to compile; it runs for a
# moment). Not under the sanitizers: it tests packaging, and every header it
# includes is compiled and run under them by the other tests.
if(NOT PENDULAR_SANITIZE)
  add_test(NAME package/consumer
    COMMAND ${CMAKE_COMMAND}
      -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-work
      -DGENERATOR=${CMAKE_GENERATOR} -DCXX=${CMAKE_CXX_COMPILER}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
  set_tests_properties(package/consumer PROPERTIES LABELS package TIMEOUT 1500)
endif()

# GPU codes can embed the laws: compile (not run) a __global__ kernel calling each law.
find_program(PENDULAR_NVCC nvcc HINTS /usr/local/cuda/bin)
if(PENDULAR_NVCC AND NOT PENDULAR_SANITIZE)
  add_test(NAME cuda/compile_laws
    COMMAND ${PENDULAR_NVCC} -std=c++20 --expt-relaxed-constexpr -Werror all-warnings
            -I${PROJECT_SOURCE_DIR}/include -c ${CMAKE_CURRENT_SOURCE_DIR}/cuda/all_laws.cu
            -o ${CMAKE_CURRENT_BINARY_DIR}/all_laws.o)
  set_tests_properties(cuda/compile_laws PROPERTIES LABELS cuda)
endif()

# The README's minimal example (examples/minimal/) end to end.
add_test(NAME examples/minimal
         COMMAND bash ${PROJECT_SOURCE_DIR}/examples/minimal/check.sh $<TARGET_FILE:minimal>
                 $<TARGET_FILE:pendular-homogenize> ${PROJECT_SOURCE_DIR})
set_tests_properties(examples/minimal PROPERTIES LABELS examples)

# triaxial --packing: read back to the bit; a file of other settings or a damaged one is
# refused and left alone (the scene programs are not built under the sanitizers).
if(TARGET triaxial)
  add_test(NAME examples/triaxial_packing
           COMMAND bash ${PROJECT_SOURCE_DIR}/examples/triaxial/check_packing.sh $<TARGET_FILE:triaxial>)
  set_tests_properties(examples/triaxial_packing PROPERTIES LABELS examples)
endif()

# The demos, as tests (scripts/demo, README command 1, runs the programs directly;
# the `demo` test preset runs label `demo`):
# force-vs-gap curves of every law, and the main demo, [AgglomerateImpact]'s agglomerate
# impact at its default size (2,000 spheres, under two minutes of CPU), which the
# `dev` test preset leaves out (label demo-main); tests/scenes runs it reduced.
add_test(NAME demo/force_curves COMMAND force_curves --out ${PROJECT_BINARY_DIR}/demo)
set_tests_properties(demo/force_curves PROPERTIES LABELS demo)
add_test(NAME demo/agglomerate_impact
         COMMAND agglomerate_impact --out ${PROJECT_BINARY_DIR}/demo/agglomerate_impact)
set_tests_properties(demo/agglomerate_impact PROPERTIES LABELS "demo;demo-main" TIMEOUT 1500)

# The Python module's pytest suite (tests/python, docs/python.md), with the built
# module first on PYTHONPATH. Not under the sanitize preset: the module is not built
# there (python/CMakeLists.txt), nor without numpy and pytest.
if(TARGET pendular_python AND PENDULAR_PYTHON_TESTS)
  add_test(NAME python/pytest
           COMMAND ${PENDULAR_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python/pytest PROPERTIES LABELS python
                       ENVIRONMENT "PYTHONPATH=${PENDULAR_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1;PENDULAR_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/python-tmp")
endif()

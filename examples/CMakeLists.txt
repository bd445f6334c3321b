# Programs of the examples, named as the docs, tests and scripts call them:
#   examples/<name>.cpp        -> program <name> (force_curves);
#   examples/<scene>/main.cpp  -> program <scene>, next to the scene's scene.hpp
#                                 (triaxial, tensile_cohesion, agglomerate_impact).
# A folder without main.cpp (bench_scene) holds a scene shared by other programs.
# Scene headers are not part of the installed library; tests/ and bench/ reach them
# through the include directory ${PROJECT_SOURCE_DIR}/examples.
pendular_add_programs(PENDULAR_EXAMPLES ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB _scene_mains CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/main.cpp)
# Under the sanitizers no test runs a scene's program (tests/scenes include the scenes'
# headers; the demos run in the dev build), so only the minimal example is built there.
if(PENDULAR_SANITIZE)
  list(FILTER _scene_mains INCLUDE REGEX "/minimal/main\\.cpp$")
endif()
foreach(_main IN LISTS _scene_mains)
  get_filename_component(_dir ${_main} DIRECTORY)
  get_filename_component(_name ${_dir} NAME)
  add_executable(${_name} ${_main})
  target_link_libraries(${_name} PRIVATE pendular_internal)
  target_include_directories(${_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  list(APPEND PENDULAR_EXAMPLES ${_name})
endforeach()
foreach(_ex IN LISTS PENDULAR_EXAMPLES)
  target_compile_definitions(${_ex} PRIVATE PENDULAR_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
endforeach()

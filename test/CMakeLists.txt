find_package(Catch2 2.13 REQUIRED)
include(Catch)

# One Catch2 executable for the library (few TUs: CGAL templates compile slowly).
file(GLOB HOLES3D_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(holes3d_tests main.cpp ${HOLES3D_TEST_SOURCES})
target_include_directories(holes3d_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(holes3d_tests PRIVATE holes3d holes3d_io holes3d_tools holes3d_warnings Catch2::Catch2)
# GUDHI is the oracle for Betti numbers; header-only, found as a system include.
find_path(GUDHI_INCLUDE_DIR gudhi/Simplex_tree.h)
if(NOT GUDHI_INCLUDE_DIR)
  message(FATAL_ERROR "GUDHI headers not found (apt-get install libgudhi-dev): the tests need the oracle")
endif()
target_include_directories(holes3d_tests SYSTEM PRIVATE ${GUDHI_INCLUDE_DIR})
catch_discover_tests(holes3d_tests)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
add_subdirectory(view)
add_subdirectory(compile_fail)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/install/CMakeLists.txt)
  add_subdirectory(install)
endif()

# holes3d evaluate: bad inputs, a hand-made scene and reference meshes (inputs made by the driver).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME evaluate_command
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/eval/evaluate_cli.py
                 $<TARGET_FILE:holes3d_cli>)
set_tests_properties(evaluate_command PROPERTIES TIMEOUT 300)

# holes3d evaluate against the holebench scorer, on the shared scenes when they are there. Under
# the sanitizers detect is ~10x slower: two small scenes (one with an axis-only hole) only.
set(HOLES3D_SHARED_DIR ${PROJECT_SOURCE_DIR}/../shared)
find_program(HOLES3D_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(EXISTS ${HOLES3D_SHARED_DIR}/data AND EXISTS ${HOLES3D_SHARED_DIR}/eval/score.py
   AND HOLES3D_SYSTEM_PYTHON)
  if(HOLES3D_SANITIZE)
    set(HOLES3D_AGREEMENT_SCENES --scenes d09_pipe,d10_mug)
  endif()
  add_test(NAME evaluate_agrees_with_score_py
           COMMAND ${HOLES3D_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/eval/evaluate_agreement.py
                   $<TARGET_FILE:holes3d_cli> ${HOLES3D_SHARED_DIR}/data
                   ${HOLES3D_SHARED_DIR}/eval/score.py ${HOLES3D_AGREEMENT_SCENES})
  set_tests_properties(evaluate_agrees_with_score_py PROPERTIES TIMEOUT 900)
endif()

# The README's stage-by-stage code is the example's (which compiles and runs as a test).
add_test(NAME readme_quotes_stage_example
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/readme_snippet.py
                 ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/examples/stage_by_stage.cpp)

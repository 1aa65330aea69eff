# End-to-end tests of the holes3d executable (bash driver; inputs generated with python3).
find_program(HOLES3D_BASH bash REQUIRED)
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME cli_inputs_and_parameters
         COMMAND ${HOLES3D_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/run_cli_tests.sh
                 $<TARGET_FILE:holes3d_cli> ${PROJECT_SOURCE_DIR}/data)
set_tests_properties(cli_inputs_and_parameters PROPERTIES TIMEOUT 900)

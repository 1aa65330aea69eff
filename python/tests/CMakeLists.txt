# The module's tests (pytest, Debian's python3-pytest) against the command line on the bundled
# data.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest"
                RESULT_VARIABLE pytest_missing OUTPUT_QUIET ERROR_QUIET)
if(pytest_missing)
  message(FATAL_ERROR "${Python3_EXECUTABLE} cannot import pytest (apt-get install python3-pytest)")
endif()
set(environment
    PYTHONPATH=${CMAKE_BINARY_DIR}/python
    PYTHONDONTWRITEBYTECODE=1
    HOLES3D_CLI=$<TARGET_FILE:holes3d_cli>
    HOLES3D_DATA=${PROJECT_SOURCE_DIR}/data
    HOLES3D_BUILD_DIR=${CMAKE_BINARY_DIR}
    HOLES3D_CMAKE=${CMAKE_COMMAND})
add_test(NAME python_module
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_module PROPERTIES ENVIRONMENT "${environment}" TIMEOUT 300)
# The Open3D example: skipped (exit code 77) where python3-open3d is not installed.
add_test(NAME python_open3d_example
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/python/examples/open3d_interop.py
                 ${PROJECT_SOURCE_DIR}/data/plane_holes.ply)
set_tests_properties(python_open3d_example PROPERTIES ENVIRONMENT "${environment}"
                     SKIP_RETURN_CODE 77 TIMEOUT 120)

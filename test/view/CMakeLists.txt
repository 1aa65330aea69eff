# The picture of a result: its writers on plain data, in the one Catch2 executable; and
# view.html and --svg looked at in headless Chromium, skipped (exit code 77) only when Chromium
# cannot start.
find_package(nlohmann_json 3 REQUIRED)
target_sources(holes3d_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/result_view_test.cpp)
target_link_libraries(holes3d_tests PRIVATE holes3d_view nlohmann_json::nlohmann_json)

# Debian's python3, for PIL and NumPy.
find_program(HOLES3D_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT HOLES3D_SYSTEM_PYTHON)
  message(FATAL_ERROR "/usr/bin/python3 not found: the view test needs Debian's python3 with "
                      "python3-pil and python3-numpy (scripts/install-dependencies)")
endif()
add_test(NAME view_in_chromium
         COMMAND ${HOLES3D_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/view_test.py
                 $<TARGET_FILE:holes3d_cli> ${PROJECT_SOURCE_DIR}/data
                 --artefacts ${CMAKE_CURRENT_BINARY_DIR}/screenshots)
set_tests_properties(view_in_chromium PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)

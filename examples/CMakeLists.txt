# Each example is also a test: its output is compared with examples/expected/NAME.txt.
add_executable(betti_numbers betti_numbers.cpp)
target_link_libraries(betti_numbers PRIVATE holes3d holes3d_warnings)
if(HOLES3D_BUILD_TESTS)
  add_test(NAME example_betti_numbers
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:betti_numbers>
      -DARGUMENTS=${CMAKE_SOURCE_DIR}/data/plane_holes.ply
      -DEXPECTED=${CMAKE_CURRENT_SOURCE_DIR}/expected/betti_numbers.txt
      -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_output.cmake)
endif()

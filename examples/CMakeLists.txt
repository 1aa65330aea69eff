# Each example is also a test: its output is compared with examples/expected/NAME.txt.
function(holes3d_example name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE holes3d holes3d_warnings)
  if(HOLES3D_BUILD_TESTS)
    add_test(NAME example_${name}
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${name}> "-DARGUMENTS=${ARGN}"
        -DEXPECTED=${CMAKE_CURRENT_SOURCE_DIR}/expected/${name}.txt
        -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_output.cmake)
  endif()
endfunction()

holes3d_example(betti_numbers ${CMAKE_SOURCE_DIR}/data/plane_holes.ply)
holes3d_example(detect_holes ${CMAKE_SOURCE_DIR}/data/plane_holes.ply)
holes3d_example(detect_holes_with_normals)
holes3d_example(boundary_probabilities ${CMAKE_SOURCE_DIR}/data/plane_holes.ply)
holes3d_example(stage_by_stage ${CMAKE_SOURCE_DIR}/data/plane_holes.ply)

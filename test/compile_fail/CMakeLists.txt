# Named parameters a function would ignore do not compile: each program here must fail to build
# with the function's sentence. The targets are built by their test only.
foreach(case geom_traits ignored_parameter)
  add_executable(compile_fail_${case} EXCLUDE_FROM_ALL ${case}.cpp)
  target_link_libraries(compile_fail_${case} PRIVATE holes3d)
  add_test(NAME compile_fail_${case}
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target compile_fail_${case})
  # Two builds of one tree at once would race on its state.
  set_tests_properties(compile_fail_${case} PROPERTIES RESOURCE_LOCK build_tree TIMEOUT 600)
endforeach()
set_tests_properties(compile_fail_geom_traits PROPERTIES
  PASS_REGULAR_EXPRESSION "detect_holes: geom_traits is not taken")
set_tests_properties(compile_fail_ignored_parameter PROPERTIES
  PASS_REGULAR_EXPRESSION "build_neighborhood: a named parameter it does not take")

# Proves the installed CMake package works: install into a scratch prefix, then configure,
# build and run a tiny outside project that does find_package(holes3d).
if(HOLES3D_SANITIZE)
  return() # a sanitized static library needs a sanitized consumer; the Release build covers this
endif()
set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch)
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DSCRATCH=${scratch}
    -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DBUILD_TYPE=$<CONFIG>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(install_consumer PROPERTIES TIMEOUT 600)

# cmake --build BUILD --target doc: Doxygen over the public headers into BUILD/doc/html.
find_package(Doxygen)
if(NOT DOXYGEN_FOUND)
  message(STATUS "doxygen not found: no doc target (apt-get install doxygen)")
  return()
endif()
option(HOLES3D_DOC_WERROR "Doxygen warnings are errors in the doc target" ON)
if(HOLES3D_DOC_WERROR)
  set(HOLES3D_DOC_WARN_AS_ERROR FAIL_ON_WARNINGS)
else()
  set(HOLES3D_DOC_WARN_AS_ERROR NO)
endif()
configure_file(Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)
add_custom_target(doc
  COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "Reference documentation: ${CMAKE_CURRENT_BINARY_DIR}/html/index.html"
  VERBATIM)

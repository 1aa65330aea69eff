find_package(Catch2 2.13 REQUIRED)
include(Catch)

# One Catch2 executable for the library (few TUs: CGAL templates compile slowly).
file(GLOB HOLES3D_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(holes3d_tests main.cpp ${HOLES3D_TEST_SOURCES})
target_include_directories(holes3d_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(holes3d_tests PRIVATE holes3d holes3d_warnings Catch2::Catch2)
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
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/install/CMakeLists.txt)
  add_subdirectory(install)
endif()

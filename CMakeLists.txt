cmake_minimum_required(VERSION 3.16)
project(holes3d VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HOLES3D_BUILD_TESTS "Build the test suite" ON)
option(HOLES3D_BUILD_EXAMPLES "Build the examples" ON)
option(HOLES3D_BUILD_BENCHMARKS "Build the benchmarks" OFF)
option(HOLES3D_BUILD_PEERS "Build the PCL and Open3D boundary estimators benchmarks/quality compares with" OFF)
option(HOLES3D_WERROR "Treat warnings in holes3d's own code as errors" OFF)
option(HOLES3D_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HOLES3D_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
option(HOLES3D_BUILD_PYTHON "Build the Python module (python/; pybind11-dev, python3-dev)" OFF)

# CGAL is header-only; it adds -frounding-math itself. TBB gives the parallel paths.
find_package(CGAL 5.5 REQUIRED)
find_package(TBB REQUIRED)
include(CGAL_TBB_support)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)

include(GNUInstallDirs)

# Warnings (and sanitizers) for our own targets only: CGAL and Boost are system headers.
add_library(holes3d_warnings INTERFACE)
target_compile_options(holes3d_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                  -Wnon-virtual-dtor -Wold-style-cast)
if(HOLES3D_WERROR)
  target_compile_options(holes3d_warnings INTERFACE -Werror)
endif()
if(HOLES3D_SANITIZE)
  target_compile_options(holes3d_warnings INTERFACE -fsanitize=address,undefined
                                                    -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(holes3d_warnings INTERFACE -fsanitize=address,undefined)
  # GCC 12's flow analysis gives false maybe-uninitialized reports on ASan-instrumented
  # standard-library code (std::function inside std::regex, used by Catch2).
  target_compile_options(holes3d_warnings INTERFACE -Wno-maybe-uninitialized)
endif()

# Three libraries, each linking only the ones before it:
# holes3d     the algorithm (installed): ids and doubles in, ids and doubles out;
# holes3d_io  reading point clouds and writing PLY (installed);
# holes3d_tools (tools/) the benchmarking tools: scorer, scene generator, ground truth,
#             reference meshes; used by the CLI's evaluate and generate, never installed.
file(GLOB HOLES3D_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/core/*.cpp)
add_library(holes3d ${HOLES3D_CORE_SOURCES})
add_library(holes3d::holes3d ALIAS holes3d)
target_include_directories(holes3d PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(holes3d PUBLIC CGAL::CGAL CGAL::TBB_support CGAL::Eigen3_support
                              PRIVATE $<BUILD_INTERFACE:holes3d_warnings>)
set_target_properties(holes3d PROPERTIES POSITION_INDEPENDENT_CODE ON)

file(GLOB HOLES3D_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/io/*.cpp)
add_library(holes3d_io ${HOLES3D_IO_SOURCES})
add_library(holes3d::io ALIAS holes3d_io)
target_link_libraries(holes3d_io PUBLIC holes3d PRIVATE $<BUILD_INTERFACE:holes3d_warnings>)
set_target_properties(holes3d_io PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME io)

add_subdirectory(tools)
add_subdirectory(doc)

add_subdirectory(src/cli)

if(HOLES3D_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(HOLES3D_BUILD_EXAMPLES AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/examples/CMakeLists.txt)
  add_subdirectory(examples)
endif()
if(HOLES3D_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(HOLES3D_BUILD_PEERS)
  add_subdirectory(benchmarks/peers)
endif()
if(HOLES3D_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
if(HOLES3D_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# Installed CMake package: find_package(holes3d) gives holes3d::holes3d.
include(CMakePackageConfigHelpers)
install(DIRECTORY include/holes3d DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS holes3d holes3d_io EXPORT holes3dTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT holes3dTargets NAMESPACE holes3d:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/holes3d)
configure_package_config_file(cmake/holes3dConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/holes3dConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/holes3d)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/holes3dConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/holes3dConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/holes3dConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/holes3d)

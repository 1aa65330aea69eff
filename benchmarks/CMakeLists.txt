# Speed and memory figures; not part of the test suite (see doc/benchmarks.md).
add_executable(betti_benchmark betti_benchmark.cpp)
target_include_directories(betti_benchmark PRIVATE ${CMAKE_SOURCE_DIR}/test)
target_link_libraries(betti_benchmark PRIVATE holes3d holes3d_warnings)
find_path(GUDHI_BENCHMARK_INCLUDE_DIR gudhi/Simplex_tree.h)
if(GUDHI_BENCHMARK_INCLUDE_DIR)
  target_include_directories(betti_benchmark SYSTEM PRIVATE ${GUDHI_BENCHMARK_INCLUDE_DIR})
  target_compile_definitions(betti_benchmark PRIVATE HOLES3D_BENCHMARK_WITH_GUDHI)
endif()

add_executable(detect_benchmark detect_benchmark.cpp)
target_include_directories(detect_benchmark PRIVATE ${CMAKE_SOURCE_DIR}/test)
target_link_libraries(detect_benchmark PRIVATE holes3d holes3d_warnings)

add_executable(read_benchmark read_benchmark.cpp)
target_include_directories(read_benchmark PRIVATE ${CMAKE_SOURCE_DIR}/test)
target_link_libraries(read_benchmark PRIVATE holes3d_io holes3d_warnings)

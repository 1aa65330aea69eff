# Peer boundary estimators for benchmarks/quality (HOLES3D_BUILD_PEERS, off by default; CI does
# not build them). PCL: apt-get install libpcl-dev.
find_package(PCL 1.10 QUIET COMPONENTS common search features)
if(NOT PCL_FOUND)
  message(WARNING "HOLES3D_BUILD_PEERS: PCL not found (apt-get install libpcl-dev); "
                  "benchmarks/quality runs without the PCL column")
  return()
endif()
add_executable(pcl_boundary pcl_boundary.cpp)
target_include_directories(pcl_boundary SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(pcl_boundary PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(pcl_boundary PRIVATE holes3d holes3d_warnings ${PCL_LIBRARIES})
set_target_properties(pcl_boundary PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/benchmarks)

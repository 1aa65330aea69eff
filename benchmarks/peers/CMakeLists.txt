# Peer boundary estimators for benchmarks/quality (HOLES3D_BUILD_PEERS, off by default; CI does
# not build them). Each builds when its library is found. PCL: apt-get install libpcl-dev;
# Open3D: apt-get install libopen3d-dev.
set(peer_output_directory ${CMAKE_BINARY_DIR}/benchmarks)

# PCL's VTK dependency looks for MPI's C bindings, which needs the C language.
enable_language(C)
find_package(PCL 1.10 QUIET COMPONENTS common search features)
if(PCL_FOUND)
  add_executable(pcl_boundary pcl_boundary.cpp)
  target_include_directories(pcl_boundary SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(pcl_boundary PRIVATE ${PCL_DEFINITIONS})
  target_link_libraries(pcl_boundary PRIVATE holes3d_io holes3d_warnings ${PCL_LIBRARIES})
  set_target_properties(pcl_boundary PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${peer_output_directory})
else()
  message(WARNING "HOLES3D_BUILD_PEERS: PCL not found (apt-get install libpcl-dev); "
                  "benchmarks/quality runs without the PCL column")
endif()

find_package(Open3D CONFIG QUIET)
if(Open3D_FOUND)
  add_executable(open3d_boundary open3d_boundary.cpp)
  target_link_libraries(open3d_boundary PRIVATE holes3d_io holes3d_warnings Open3D::Open3D)
  set_target_properties(open3d_boundary PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                   ${peer_output_directory})
else()
  message(WARNING "HOLES3D_BUILD_PEERS: Open3D not found (apt-get install libopen3d-dev); "
                  "benchmarks/quality runs without the Open3D column")
endif()

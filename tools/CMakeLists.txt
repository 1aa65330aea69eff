# The benchmarking tools: scorer (evaluation), scene generator, ground-truth files, reference
# meshes, detector output files. Built for the CLI's evaluate and generate and for the tests;
# not part of the installed package.
find_package(nlohmann_json 3 REQUIRED)
file(GLOB HOLES3D_TOOLS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(holes3d_tools STATIC ${HOLES3D_TOOLS_SOURCES})
target_include_directories(holes3d_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(holes3d_tools PUBLIC holes3d holes3d_io
                                    PRIVATE holes3d_warnings nlohmann_json::nlohmann_json)
# The Python module links it.
set_target_properties(holes3d_tools PROPERTIES POSITION_INDEPENDENT_CODE ON)

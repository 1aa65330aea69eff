find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
file(GLOB HOLES3D_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER HOLES3D_CLI_SOURCES EXCLUDE REGEX "/result_view[^/]*\\.cpp$")
add_executable(holes3d_cli ${HOLES3D_CLI_SOURCES})
set_target_properties(holes3d_cli PROPERTIES OUTPUT_NAME holes3d RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(holes3d_cli PRIVATE holes3d holes3d_io holes3d_tools holes3d_view holes3d_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(holes3d_cli PRIVATE HOLES3D_VERSION="${PROJECT_VERSION}")
install(TARGETS holes3d_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# view.html inlines three.js: Debian's libjs-three, embedded at build time, so that the binary
# (installed or not) needs nothing at run time and the page nothing from the network.
set(HOLES3D_THREE_DIR /usr/share/javascript/three CACHE PATH
    "three.js r111 with its examples/js (Debian's libjs-three)")
set(three ${HOLES3D_THREE_DIR})
set(lines ${three}/examples/js/lines)
set(view_assets
    three_js=${three}/build/three.min.js
    orbit_controls_js=${three}/examples/js/controls/OrbitControls.js
    line_segments_geometry_js=${lines}/LineSegmentsGeometry.js
    line_geometry_js=${lines}/LineGeometry.js
    line_material_js=${lines}/LineMaterial.js
    line_segments2_js=${lines}/LineSegments2.js
    line2_js=${lines}/Line2.js
    page_template=${CMAKE_CURRENT_SOURCE_DIR}/view/view.html
    page_js=${CMAKE_CURRENT_SOURCE_DIR}/view/view.js)
set(view_asset_files "")
foreach(asset IN LISTS view_assets)
  string(REGEX REPLACE "^[^=]*=" "" file ${asset})
  if(NOT EXISTS ${file})
    message(FATAL_ERROR "${file} not found: view.html inlines three.js r111 from Debian's "
                        "libjs-three (apt-get install libjs-three, or set HOLES3D_THREE_DIR)")
  endif()
  list(APPEND view_asset_files ${file})
endforeach()
string(REPLACE ";" "|" view_assets_argument "${view_assets}")
set(view_assets_cpp ${CMAKE_CURRENT_BINARY_DIR}/view_assets.cpp)
add_custom_command(
  OUTPUT ${view_assets_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${view_assets_cpp} -DNAMESPACE=holes3d::cli::view_assets
          -DASSETS=${view_assets_argument} -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${view_asset_files} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding three.js and the view.html template"
  VERBATIM)
# The picture of a result (result_view.h): plain data in, text out; a library of its own so that
# the tests reach it.
file(GLOB HOLES3D_VIEW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/result_view*.cpp)
add_library(holes3d_view STATIC ${HOLES3D_VIEW_SOURCES} ${view_assets_cpp})
target_include_directories(holes3d_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(holes3d_view PUBLIC holes3d
                                   PRIVATE holes3d_warnings nlohmann_json::nlohmann_json)

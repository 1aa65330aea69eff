# The Python module holes3d (pybind11, Debian's pybind11-dev and python3-dev) over the compiled
# core: build/python/holes3d.*.so, so that PYTHONPATH=build/python finds it; installed into
# PREFIX/lib/python3.X/dist-packages (on the default path of Debian's python3 for the prefixes
# /usr/local and /usr).
# Not in the sanitized build (HOLES3D_SANITIZE): an ASan-instrumented extension loads only into an
# interpreter started with libasan preloaded, and then reports the interpreter's own leaks; the
# Release build (scripts/check) builds and tests the module.
if(HOLES3D_SANITIZE)
  message(WARNING "HOLES3D_SANITIZE: the Python module (HOLES3D_BUILD_PYTHON) is not built")
  return()
endif()

# Debian's python3 (NumPy, pytest): the python3 first on PATH may be another interpreter.
set(HOLES3D_PYTHON /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
set(Python3_EXECUTABLE ${HOLES3D_PYTHON})
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy"
                RESULT_VARIABLE numpy_missing OUTPUT_QUIET ERROR_QUIET)
if(numpy_missing)
  message(FATAL_ERROR "${Python3_EXECUTABLE} cannot import numpy (apt-get install python3-numpy)")
endif()

file(GLOB HOLES3D_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# detection_json.cpp (and run_record.cpp, which it uses): the options the module returns are
# report.json's, from the same code.
# NO_EXTRAS: without pybind11's link-time optimisation (GCC 12 then warns falsely in
# pybind11's list caster, and the core's time is all in the static library anyway).
pybind11_add_module(holes3d_python MODULE NO_EXTRAS ${HOLES3D_PYTHON_SOURCES}
                    ${PROJECT_SOURCE_DIR}/src/cli/detection_json.cpp
                    ${PROJECT_SOURCE_DIR}/src/cli/run_record.cpp)
target_include_directories(holes3d_python PRIVATE ${PROJECT_SOURCE_DIR}/src/cli)
if(CMAKE_BUILD_TYPE MATCHES "^(Release|MinSizeRel)$")
  pybind11_strip(holes3d_python)
endif()
set_target_properties(holes3d_python PROPERTIES OUTPUT_NAME holes3d
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(holes3d_python PRIVATE holes3d holes3d_io holes3d_tools holes3d_warnings
                      nlohmann_json::nlohmann_json)
target_compile_definitions(holes3d_python PRIVATE HOLES3D_VERSION="${PROJECT_VERSION}")

set(HOLES3D_PYTHON_INSTALL_DIR
    lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages
    CACHE STRING "Where the module is installed, relative to the prefix")
install(TARGETS holes3d_python LIBRARY DESTINATION ${HOLES3D_PYTHON_INSTALL_DIR})

if(HOLES3D_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(HOLES3D_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# libFuzzer targets with AddressSanitizer and UndefinedBehaviorSanitizer (clang only):
#   CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -DHOLES3D_BUILD_FUZZERS=ON
#   cmake --build build-fuzz --target holes3d_fuzz_ply holes3d_fuzz_xyz holes3d_fuzz_off holes3d_fuzz_detect
#   python3 fuzz/make_corpus.py build-fuzz/corpus && build-fuzz/fuzz/holes3d_fuzz_ply build-fuzz/corpus/ply
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "HOLES3D_BUILD_FUZZERS needs clang for libFuzzer: configure a fresh build "
                      "directory with CC=clang-14 CXX=clang++-14")
endif()
if(HOLES3D_SANITIZE)
  message(FATAL_ERROR "HOLES3D_BUILD_FUZZERS brings its own sanitizers: leave HOLES3D_SANITIZE off")
endif()

set(HOLES3D_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all
                            -fno-omit-frame-pointer)
# The library gets coverage instrumentation; each target links libFuzzer's main.
foreach(library holes3d holes3d_io)
  target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link ${HOLES3D_FUZZ_SANITIZERS})
endforeach()
target_link_options(holes3d INTERFACE -fsanitize=address,undefined)

function(holes3d_add_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE holes3d holes3d_io holes3d_warnings)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${HOLES3D_FUZZ_SANITIZERS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_compile_definitions(${name} PRIVATE ${ARGN})
endfunction()

# One reader target per extension: the bytes become a file of that format.
foreach(extension ply xyz off)
  holes3d_add_fuzzer(holes3d_fuzz_${extension} fuzz_read_points.cpp
                     HOLES3D_FUZZ_EXTENSION=".${extension}")
endforeach()
holes3d_add_fuzzer(holes3d_fuzz_detect fuzz_detect.cpp)

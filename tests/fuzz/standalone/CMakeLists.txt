# The libFuzzer harnesses, built with clang (-fsanitize=fuzzer,address,undefined) as a project of their
# own, separate from the suite's g++ build: scripts/fuzz.sh configures it in build-fuzz/ (or the suite
# in <build>/fuzz, tests/fuzz/CMakeLists.txt). Only the parsing code is compiled: the trajectory,
# analysis and protocol libraries, and single sources of the renderer (layouts) and net (targets).
cmake_minimum_required(VERSION 3.25)
project(synopset_fuzz LANGUAGES CXX)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz build needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
get_filename_component(repo "${CMAKE_CURRENT_SOURCE_DIR}/../../.." ABSOLUTE)

# Everything is instrumented for coverage and the sanitizers; only the harnesses link libFuzzer's main.
set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_compile_options(-fsanitize=fuzzer-no-link ${sanitizers} -Wall -Wextra)
add_link_options(${sanitizers})

find_package(Threads REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)  # the trajectory reader's zstd frames
add_subdirectory(${repo}/protocol protocol)
add_subdirectory(${repo}/server/parallel parallel)
add_subdirectory(${repo}/server/trajectory trajectory)
add_subdirectory(${repo}/server/analysis analysis)

add_library(fuzz_layout_src STATIC ${repo}/renderer/src/layout.cpp)
target_include_directories(fuzz_layout_src PUBLIC ${repo}/renderer/include)
target_link_libraries(fuzz_layout_src PUBLIC glm::glm)
add_library(fuzz_http_src STATIC ${repo}/server/net/src/http_types.cpp)
target_include_directories(fuzz_http_src PUBLIC ${repo}/server/net/include)
target_link_libraries(fuzz_http_src PRIVATE nlohmann_json::nlohmann_json)

set(harness_dir "${repo}/tests/fuzz")
function(synopset_fuzzer name)
  add_executable(${name} ${harness_dir}/${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()
synopset_fuzzer(fuzz_topology synopset::trajectory)
synopset_fuzzer(fuzz_frame synopset::trajectory)
synopset_fuzzer(fuzz_layout fuzz_layout_src)
synopset_fuzzer(fuzz_design synopset::analysis)
synopset_fuzzer(fuzz_client_message synopset::protocol)
synopset_fuzzer(fuzz_server_message synopset::protocol)
synopset_fuzzer(fuzz_http_target fuzz_http_src)

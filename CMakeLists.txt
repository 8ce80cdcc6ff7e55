cmake_minimum_required(VERSION 3.20)
project(accel_bounds LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# No contraction into FMA: native and WebAssembly builds must round every
# operation the same way so they return the same doubles.
add_compile_options(-Wall -Wextra -Werror -ffp-contract=off)

# The WebAssembly core is optimised for size (web/bindings links it with -Oz
# too): measured, -Oz gave 183 kB (82 kB gzipped) against -O3's 323 kB (118 kB
# gzipped). No optimisation level changes a double: only -ffp-contract does.
if(EMSCRIPTEN)
  set(CMAKE_CXX_FLAGS_RELEASE "-Oz -DNDEBUG")
endif()

option(ACCEL_BENCHMARKS "Build the native benchmarks in bench/ (needs Google Benchmark)" OFF)
option(ACCEL_WASM_SIMD "Compile the WebAssembly core with WebAssembly SIMD (-msimd128)" OFF)
option(ACCEL_FUZZERS "Build the libFuzzer targets in tests/fuzz/ under ASan and UBSan (needs clang)" OFF)

if(ACCEL_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ACCEL_FUZZERS needs clang++ (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  # Everything instrumented for coverage and checked; the targets link the fuzzer's main.
  add_compile_options(-g -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(core)

include(CTest)
if(EMSCRIPTEN)
  if(ACCEL_WASM_SIMD)
    add_compile_options(-msimd128)
  endif()
  add_subdirectory(web/bindings)
  if(BUILD_TESTING)
    add_subdirectory(tests/wasm)
  endif()
else()
  add_subdirectory(cli)
  if(BUILD_TESTING)
    add_subdirectory(tests)
    add_subdirectory(tests/wasm)
  endif()
  if(ACCEL_FUZZERS)
    add_subdirectory(tests/fuzz)
  endif()
  if(ACCEL_BENCHMARKS)
    add_subdirectory(bench)
  endif()
endif()

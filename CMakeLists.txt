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

add_subdirectory(core)

option(ACCEL_BENCHMARKS "Build the native benchmarks in bench/ (needs Google Benchmark)" OFF)
option(ACCEL_WASM_SIMD "Compile the WebAssembly core with WebAssembly SIMD (-msimd128)" OFF)

if(EMSCRIPTEN)
  if(ACCEL_WASM_SIMD)
    add_compile_options(-msimd128)
  endif()
  add_subdirectory(web/bindings)
else()
  add_subdirectory(cli)
  include(CTest)
  if(BUILD_TESTING)
    add_subdirectory(tests)
  endif()
  if(ACCEL_BENCHMARKS)
    add_subdirectory(bench)
  endif()
endif()

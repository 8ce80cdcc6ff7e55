# The core as an ES module for browsers and Node, at a stable path:
# build/wasm/accel_core.mjs and build/wasm/accel_core.wasm.
add_executable(accel_core_wasm beyond_box_bindings.cpp bounds_many_bindings.cpp core_bindings.cpp conversions.cpp
  heap_blocks.cpp sample_bindings.cpp velocity_bindings.cpp)
target_link_libraries(accel_core_wasm PRIVATE accel_core)
set_target_properties(accel_core_wasm PROPERTIES
  OUTPUT_NAME accel_core
  SUFFIX .mjs
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
target_link_options(accel_core_wasm PRIVATE
  -lembind
  -O3
  -sMODULARIZE
  -sEXPORT_ES6
  -sEXPORT_NAME=createAccelCore
  # Emscripten's Node branch needs require and __dirname, which ES modules lack;
  # in Node web/api/index.mjs passes the wasm bytes itself, so the web branch serves both.
  -sENVIRONMENT=web,worker
  # The page runs under a strict Content-Security-Policy: no eval, no new Function.
  -sDYNAMIC_EXECUTION=0
  -sALLOW_MEMORY_GROWTH
  # The largest call web/api/read-arguments.mjs lets through (a trajectory of
  # 10^7 samples, 0.5 GB) fits this with room to spare, so no allocation fails
  # and aborts the module.
  -sMAXIMUM_MEMORY=2GB
  -sFILESYSTEM=0)

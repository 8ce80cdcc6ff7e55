# The certified digest (scripts/certified-digest.sh runs both): the same
# program built natively (build/digest/certified_digest) and to WebAssembly
# (build/wasm/digest/certified_digest.js, the wasm inside, run by Node) with
# the core's flags; the two must print the same digest.
add_executable(certified_digest certified_digest.cpp)
target_link_libraries(certified_digest PRIVATE accel_core)
set_target_properties(certified_digest PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/digest")
if(EMSCRIPTEN)
  target_link_options(certified_digest PRIVATE -sSINGLE_FILE=1 -sENVIRONMENT=node)
  # Emscripten 3.1.6 writes CommonJS; the repository's package.json says "module".
  file(WRITE "${PROJECT_BINARY_DIR}/digest/package.json" "{\"type\": \"commonjs\"}\n")
endif()

# The libFuzzer targets, built with -DACCEL_FUZZERS=ON by clang (the
# sanitizer flags are the top-level CMakeLists.txt's); scripts/fuzz.sh runs them.
add_executable(certified_fuzz certified_fuzz.cpp)
target_link_libraries(certified_fuzz PRIVATE accel_core gmpxx gmp)

find_package(nlohmann_json 3 REQUIRED)
add_executable(batch_fuzz batch_fuzz.cpp)
target_link_libraries(batch_fuzz PRIVATE accel_cli nlohmann_json::nlohmann_json)

foreach(target certified_fuzz batch_fuzz)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
endforeach()

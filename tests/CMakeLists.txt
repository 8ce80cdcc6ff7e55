find_package(GTest REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
include(GoogleTest)

# The shared fixtures and the CLI under test, found the same way by every test.
set(ACCEL_FIXTURES_DIR "${CMAKE_CURRENT_SOURCE_DIR}/fixtures")

function(accel_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE accel_core GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(${name} PRIVATE
    ACCEL_FIXTURES_DIR="${ACCEL_FIXTURES_DIR}"
    ACCEL_CLI_PATH="$<TARGET_FILE:accel-bounds>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30)
endfunction()

accel_test(seed_cases_test cpp/seed_cases_test.cpp cpp/fixtures.cpp)
accel_test(properties_test cpp/properties_test.cpp)
accel_test(cli_test cpp/cli_test.cpp cpp/fixtures.cpp)
add_dependencies(cli_test accel-bounds)
# The CLI's certified mode against the exact rational reference (GMP).
accel_test(cli_certified_test cpp/cli_certified_test.cpp cpp/fixtures.cpp)
target_link_libraries(cli_certified_test PRIVATE gmpxx gmp)
add_dependencies(cli_certified_test accel-bounds)

# Certified bounds against an exact rational reference (GMP).
accel_test(certified_test cpp/certified_test.cpp)
target_link_libraries(certified_test PRIVATE gmpxx gmp)
# The plain bound's error bounds against the same reference.
accel_test(accuracy_test cpp/accuracy_test.cpp)
target_link_libraries(accuracy_test PRIVATE gmpxx gmp)
accel_test(decimal_text_test cpp/decimal_text_test.cpp)
target_link_libraries(decimal_text_test PRIVATE gmpxx gmp)
accel_test(number_text_test cpp/number_text_test.cpp)
accel_test(trajectory_test cpp/trajectory_test.cpp cpp/fixtures.cpp)
accel_test(model_samples_test cpp/model_samples_test.cpp cpp/fixtures.cpp)
# The band across velocity against the exact rational reference (GMP).
accel_test(velocity_sweep_test cpp/velocity_sweep_test.cpp)
target_link_libraries(velocity_sweep_test PRIVATE gmpxx gmp)
accel_test(cli_sweep_test cpp/cli_sweep_test.cpp)
add_dependencies(cli_sweep_test accel-bounds)
# Beyond the box against its exact rational reference (GMP).
accel_test(beyond_box_test cpp/beyond_box_test.cpp cpp/fixtures.cpp)
target_link_libraries(beyond_box_test PRIVATE gmpxx gmp)
accel_test(cli_beyond_box_test cpp/cli_beyond_box_test.cpp cpp/fixtures.cpp)
add_dependencies(cli_beyond_box_test accel-bounds)

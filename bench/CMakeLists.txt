# The native benchmarks, built only with -DACCEL_BENCHMARKS=ON (bench/run.sh
# does so in its own build directory), with the core's flags.
find_package(benchmark REQUIRED)

add_executable(core_bench core_bench.cpp)
target_link_libraries(core_bench PRIVATE accel_core benchmark::benchmark)

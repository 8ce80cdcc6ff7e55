# The CLI's pieces as a library, so the tests and the fuzz target use them too.
add_library(accel_cli STATIC
  batch.cpp
  json_line.cpp
  json_writer.cpp
  report.cpp
  seed_example.cpp
  sweep.cpp
  trajectory.cpp
)
target_include_directories(accel_cli PUBLIC .)
target_link_libraries(accel_cli PUBLIC accel_core)

add_executable(accel-bounds main.cpp)
target_link_libraries(accel-bounds PRIVATE accel_cli)
# The tests look for the CLI at build/accel-bounds.
set_target_properties(accel-bounds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

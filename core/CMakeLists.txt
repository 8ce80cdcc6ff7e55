add_library(accel_core
  src/beyond_box.cpp
  src/beyond_box_parameters.cpp
  src/bounds.cpp
  src/certified.cpp
  src/decimal.cpp
  src/decimal_text.cpp
  src/expansion.cpp
  src/filter.cpp
  src/messages.cpp
  src/number_text.cpp
  src/parameters.cpp
  src/request_grid.cpp
  src/model_samples.cpp
  src/trajectory.cpp
  src/velocity_sweep.cpp
)
target_include_directories(accel_core PUBLIC include)

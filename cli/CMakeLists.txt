add_executable(accel-bounds main.cpp)

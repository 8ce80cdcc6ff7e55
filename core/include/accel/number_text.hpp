// Numbers as text that parses back to the same double.
#pragma once

#include <string>

namespace accel {

// Shortest round-trip form ("0.7", "1e-300", "inf", "-nan"), as std::to_chars gives.
std::string shortest_text(double value);

}  // namespace accel

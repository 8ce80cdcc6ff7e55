// Numbers as text that parses back to the same double.
#pragma once

#include <string>

namespace accel {

// Shortest round-trip form ("0.7", "1e-300", "inf", "-nan"), as std::to_chars gives.
std::string shortest_text(double value);

// The same text spelt out with printf and strtod, for standard libraries
// without a floating-point std::to_chars (Emscripten 3.1.6's libc++): the
// fewest significant digits that read back as the value (the closest such),
// in fixed or scientific notation, whichever is shorter, fixed on a tie.
std::string shortest_text_without_to_chars(double value);

}  // namespace accel

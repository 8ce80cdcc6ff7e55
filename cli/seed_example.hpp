// The lesson's Python example, computed by the core and printed exactly as
// the lesson's "Expected output".
#pragma once

#include <string>

namespace accel::cli {

std::string seed_example_output();

}  // namespace accel::cli

// --batch: JSON Lines in, exactly one JSON line out per line in, in order.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace accel::cli {

// The answer to one input line: the result or {"error": "..."}. A line is
// answered with certified bounds when it says "certified": true, or says
// nothing and `certified` (the run's --certified) is set.
std::string batch_answer(std::string_view line, bool certified = false);

void run_batch(std::FILE* in, std::FILE* out, bool certified = false);

}  // namespace accel::cli

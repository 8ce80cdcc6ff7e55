// --batch: JSON Lines in, exactly one JSON line out per line in, in order.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace accel::cli {

// The answer to one input line: the result or {"error": "..."}.
std::string batch_answer(std::string_view line);

void run_batch(std::FILE* in, std::FILE* out);

}  // namespace accel::cli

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

// Answers every line of `in` on `out`. The answers are held while more input
// is ready and written as soon as none is, so each line's answer arrives
// before the next line is read when lines come one at a time. False when
// writing failed (errno says why); the rest of the input is then left unread.
bool run_batch(std::FILE* in, std::FILE* out, bool certified = false);

}  // namespace accel::cli

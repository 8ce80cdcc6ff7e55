// --trajectory: the bound at every sample of a CSV file, in one call of the core.
//
// In: the header line "v,a_des", then one sample "v,a_des" a line; blank
// lines may end the file.
// Out: "v,a_des,torque,a_min,a_max,worst_error", then one line a sample, in
// order, every number in shortest round-trip form.
#pragma once

#include <cstdio>

#include "accel/bounds.hpp"
#include "accel/result.hpp"

namespace accel::cli {

// Writes the bounds of every sample read from in to out, and says whether
// that write succeeded; or writes nothing and returns the first error. The
// file's own errors name their line; the core's name the sample, sample i
// being on line i + 2.
Result<bool> run_trajectory(const ModelFamily& family, std::FILE* in, std::FILE* out);

}  // namespace accel::cli

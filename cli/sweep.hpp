// --sweep aDes|v: the band over a range of requests (at the given v) or of
// speeds (at the given a_des) as CSV, plain or certified, from the core's
// sweep_band and sweep_velocity_band (or their certified forms), kinks
// included.
//
// Out: "a_des,a_min,a_max" or "v,a_min,a_max", then one line a point, every
// number in shortest round-trip form (certified: each end a full double on
// its outer side of the exact band).
#pragma once

#include <string>

#include "accel/bounds.hpp"
#include "accel/certified.hpp"
#include "accel/result.hpp"

namespace accel::cli {

enum class SweepAxis { a_des, v };

// The axis named on the command line: "aDes" or "v".
Result<SweepAxis> sweep_axis(const std::string& name);

Result<std::string> sweep_csv(const ParameterSet& parameters, SweepAxis axis,
                              const SweepRange& range);
Result<std::string> certified_sweep_csv(IntervalParameterSet parameters, SweepAxis axis,
                                        const SweepRange& range);

}  // namespace accel::cli

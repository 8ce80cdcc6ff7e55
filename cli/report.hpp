// The CLI's outputs for one case: a readable report, one JSON object, and
// the short JSON line of --batch; each plain or certified. The report shows
// six decimals, in scientific notation (1.000000e+100) from 1e6 up and below
// 1e-4 as the page does, a certified end rounded outward in either.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "accel/beyond_box.hpp"
#include "accel/bounds.hpp"
#include "accel/certified.hpp"
#include "accel/parameters.hpp"

namespace accel::cli {

struct SelectedModel {
  JointModel model;
  ModelResponse response;
};

std::string human_report(const Case& c, const AccelerationBounds& bounds,
                         const std::optional<SelectedModel>& selected);
std::string json_report(const Case& c, const AccelerationBounds& bounds,
                        const std::optional<SelectedModel>& selected);
std::string batch_line(const AccelerationBounds& bounds);
// `inputs` are the parameters the bounds are of, for the state they show.
std::string human_report(const IntervalParameterSet& inputs, const CertifiedBounds& bounds);
std::string json_report(const CertifiedBounds& bounds);
std::string batch_line(const CertifiedBounds& bounds);
// Beyond the box (beyond_box.hpp): the report, and one JSON object that is
// both the --json output and the --batch line: torque, torqueRange (when the
// command depends on the measurement error), acceleration (the hull),
// worstError, pieces ([[lo, hi], ...]); certified adds tightest.
std::string human_report(const BeyondBoxBounds& bounds);
std::string json_line(const BeyondBoxBounds& bounds);
std::string human_report(const CertifiedBeyondBoxBounds& bounds);
std::string json_line(const CertifiedBeyondBoxBounds& bounds);
// {"error": message, "keys": [...]}, the keys of the parameters it concerns.
std::string error_line(const InputError& error);

}  // namespace accel::cli

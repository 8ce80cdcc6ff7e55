#include "accel/velocity_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "accel/number_text.hpp"
#include "accel/trajectory.hpp"
#include "request_grid.hpp"

namespace accel {
namespace {

std::optional<InputError> check_velocity_range(const SweepRange& range) {
  if (!std::isfinite(range.from)) {
    return InputError{"v from must be finite, got " + shortest_text(range.from), {"from"}};
  }
  if (!std::isfinite(range.to)) {
    return InputError{"v to must be finite, got " + shortest_text(range.to), {"to"}};
  }
  if (!(range.from < range.to) || !std::isfinite(range.to - range.from)) {
    return InputError{
        "v to must be > v from = " + shortest_text(range.from) + ", got " + shortest_text(range.to),
        {"to"}};
  }
  if (auto points = sweep_points(range.points); !points.ok()) return points.input_error();
  return std::nullopt;
}

// Where offset + slope v is zero on the side of 0 that sign (+1 or -1) names.
void add_crossing(double offset, double slope, double sign, std::vector<double>& kinks) {
  if (slope == 0) return;
  const double v = -offset / slope;
  if (v * sign > 0) kinks.push_back(v);
}

}  // namespace

std::vector<double> velocity_kinks(const ModelFamily& family, double a_des, double from,
                                   double to) {
  const double torque_at_rest = family.j_hat * a_des;
  const double low = torque_at_rest + family.disturbance.lo;
  const double high = torque_at_rest + family.disturbance.hi;
  // The slopes of N_min and N_max on each side of 0 (the header's formulas).
  const double with_b_min = family.b_hat - family.damping.lo;
  const double with_b_max = family.b_hat - family.damping.hi;
  std::vector<double> kinks{0.0};
  add_crossing(low, with_b_max, +1, kinks);
  add_crossing(low, with_b_min, -1, kinks);
  add_crossing(high, with_b_min, +1, kinks);
  add_crossing(high, with_b_max, -1, kinks);
  std::erase_if(kinks, [&](double v) { return !(v > from && v < to); });
  std::sort(kinks.begin(), kinks.end());
  kinks.erase(std::unique(kinks.begin(), kinks.end()), kinks.end());
  return kinks;
}

Result<VelocityBand> sweep_velocity_band(const ModelFamily& family, double a_des,
                                         const SweepRange& range,
                                         const std::optional<JointModel>& selected) {
  // The request's own rules (a_des finite, a finite torque), at rest.
  if (auto command = nominal_command(family, 0, a_des); !command.ok()) {
    return command.input_error();
  }
  if (auto broken = check_velocity_range(range)) return *broken;
  VelocityBand band;
  band.v = request_grid(range.from, range.to, range.points);
  const std::vector<double> kinks = velocity_kinks(family, a_des, range.from, range.to);
  band.v.insert(band.v.end(), kinks.begin(), kinks.end());
  std::sort(band.v.begin(), band.v.end());
  // A kink on the grid (v = 0 for a symmetric sweep) is held once.
  band.v.erase(std::unique(band.v.begin(), band.v.end()), band.v.end());

  const std::vector<double> requests(band.v.size(), a_des);
  const auto bounds = trajectory_bounds(family, band.v, requests);
  if (!bounds.ok()) return bounds.input_error();
  band.a_min = bounds.value().a_min;
  band.a_max = bounds.value().a_max;
  band.nominal = requests;
  if (!selected) return band;
  band.selected.reserve(band.v.size());
  for (const double v : band.v) {
    const auto response =
        model_response(family, {v, nominal_torque(family, v, a_des), a_des}, *selected);
    if (!response.ok()) return response.input_error();
    band.selected.push_back(response.value().acceleration);
  }
  return band;
}

Result<VelocityBand> certified_velocity_band(const IntervalParameterSet& parameters,
                                             const SweepRange& range,
                                             const std::optional<JointModel>& selected) {
  IntervalParameterSet at_rest = parameters;
  at_rest.set("v", 0.0);
  // The box's and the request's certified rules, once.
  if (const auto checked = certified_bounds(at_rest); !checked.ok()) return checked.input_error();
  const auto family = resolve_family(at_rest.lower());
  if (!family.ok()) return family.input_error();
  auto band = sweep_velocity_band(family.value(), *at_rest.lower().a_des, range, selected);
  if (!band.ok()) return band;
  VelocityBand certified = band.value();
  for (std::size_t i = 0; i < certified.v.size(); ++i) {
    IntervalParameterSet at_speed = parameters;
    at_speed.set("v", certified.v[i]);
    const auto bounds = certified_bounds(at_speed);
    if (!bounds.ok()) return bounds.input_error();
    certified.a_min[i] = bounds.value().acceleration.lo;
    certified.a_max[i] = bounds.value().acceleration.hi;
  }
  return certified;
}

}  // namespace accel

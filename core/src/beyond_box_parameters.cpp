#include <cmath>
#include <string>

#include "accel/beyond_box.hpp"
#include "beyond_box_rules.hpp"
#include "messages.hpp"
#include "validation.hpp"

namespace accel {
namespace {

using P = BeyondBoxParameters;
using Field = std::optional<double> P::*;
using messages::combined;
using messages::Join;
using messages::must;
using messages::Quantity;

}  // namespace

const std::array<BeyondBoxName, kBeyondBoxNames>& beyond_box_names() {
  static const std::array<BeyondBoxName, kBeyondBoxNames> names = [] {
    std::array<BeyondBoxName, kBeyondBoxNames> all{};
    std::size_t i = 0;
    for (const ParameterName& name : parameter_names()) all[i++] = {name.key, name.field, false};
    for (const BeyondBoxName added :
         {BeyondBoxName{"pctJ", &P::pct_j, true}, BeyondBoxName{"pctB", &P::pct_b, true},
          BeyondBoxName{"fcMin", &P::fc_min, true}, BeyondBoxName{"fcMax", &P::fc_max, true},
          BeyondBoxName{"fcHat", &P::fc_hat, true}, BeyondBoxName{"vErr", &P::v_err, true},
          BeyondBoxName{"vMeasured", &P::v_measured, true}}) {
      all[i++] = added;
    }
    return all;
  }();
  return names;
}

const BeyondBoxName* beyond_box_name(std::string_view key) {
  for (const auto& name : beyond_box_names()) {
    if (name.key == key) return &name;
  }
  return nullptr;
}

bool has_beyond_box_key(const BeyondBoxParameters& p) {
  for (const auto& name : beyond_box_names()) {
    if (name.beyond_box && p.*name.field) return true;
  }
  return false;
}

IntervalBeyondBoxParameters IntervalBeyondBoxParameters::points(const BeyondBoxParameters& p) {
  IntervalBeyondBoxParameters set;
  set.lower_ = p;
  set.upper_ = p;
  return set;
}

bool IntervalBeyondBoxParameters::set(std::string_view key, Interval value) {
  const BeyondBoxName* name = beyond_box_name(key);
  if (!name) return false;
  lower_.*name->field = value.lo;
  upper_.*name->field = value.hi;
  return true;
}

std::optional<InputError> IntervalBeyondBoxParameters::set_decimal(std::string_view key,
                                                                   std::string_view text) {
  const auto value = validation::decimal_parameter(key, text);
  if (!value.ok()) return value.input_error();
  if (!set(key, value.value())) return InputError{"unknown parameter " + std::string(key), {}};
  return std::nullopt;
}

namespace beyond_box {
namespace {

std::string key_of(Field field) {
  for (const auto& name : beyond_box_names()) {
    if (name.field == field) return std::string(name.key);
  }
  return {};
}

Quantity input(const P& p, Field field, bool ranges) {
  const std::string key = key_of(field);
  return messages::value(messages::symbol_of(key, ranges), key, *(p.*field));
}

// One parameter's range forms: the first key of each form given.
Result<RangeForm> form_of(const P& p, const char* what, Field half, const char* half_key, Field pct,
                          const char* pct_key, Field lo, const char* lo_key, Field hi,
                          const char* hi_key) {
  std::vector<std::string> given;
  if (p.*half) given.emplace_back(half_key);
  if (p.*pct) given.emplace_back(pct_key);
  if (p.*lo || p.*hi) given.emplace_back(p.*lo ? lo_key : hi_key);
  if (given.size() > 1) {
    return InputError{"give the " + std::string(what) + " range one way: " + given[0] + " or " +
                          given[1] + ", not both",
                      {given[0], given[1]}};
  }
  if (given.empty()) {
    return InputError{"missing parameter " + std::string(half_key) + " (or " + pct_key + ", or " +
                          lo_key + " with " + hi_key + ")",
                      {half_key, pct_key, lo_key, hi_key}};
  }
  if (p.*half) return RangeForm::half_width;
  if (p.*pct) return RangeForm::percent;
  if (!(p.*lo)) return InputError{"missing parameter " + std::string(lo_key), {lo_key}};
  if (!(p.*hi)) return InputError{"missing parameter " + std::string(hi_key), {hi_key}};
  return RangeForm::ends;
}

// J_min, J_max, B_min, B_max as messages show them in each form.
Quantity range_end(const P& p, RangeForm form, bool upper, Field hat, Field half, Field pct,
                   Field end, const char* symbol) {
  const Join join = upper ? Join::plus : Join::minus;
  switch (form) {
    case RangeForm::half_width:
      return combined(symbol, {{Join::first, input(p, hat, false)}, {join, input(p, half, false)}});
    case RangeForm::percent: {
      // Jhat*(1 - pctJ/100), shown as Jhat - Jhat*pctJ/100, which it is.
      const Quantity share = combined("", {{Join::first, input(p, hat, false)},
                                           {Join::times, input(p, pct, false)},
                                           {Join::divided_by, messages::value("", "", 100)}});
      Quantity q = combined(symbol, {{Join::first, input(p, hat, false)}, {join, share}});
      return q;
    }
    case RangeForm::ends:
      break;
  }
  return input(p, end, true);
}

double end_value(const P& p, RangeForm form, bool upper, Field hat, Field half, Field pct,
                 Field end) {
  const double s = upper ? 1 : -1;
  switch (form) {
    case RangeForm::half_width:
      return *(p.*hat) + s * *(p.*half);
    case RangeForm::percent:
      return *(p.*hat) * (1 + s * *(p.*pct) / 100);
    case RangeForm::ends:
      break;
  }
  return *(p.*end);
}

}  // namespace

Result<Forms> forms_of(const P& p) {
  for (const char* key : {"jHat", "bHat"}) {
    if (!(p.*beyond_box_name(key)->field)) {
      return InputError{"missing parameter " + std::string(key), {key}};
    }
  }
  const auto inertia = form_of(p, "inertia's", &P::r_j, "rJ", &P::pct_j, "pctJ", &P::j_min, "jMin",
                               &P::j_max, "jMax");
  if (!inertia.ok()) return inertia.input_error();
  const auto damping = form_of(p, "damping's", &P::r_b, "rB", &P::pct_b, "pctB", &P::b_min, "bMin",
                               &P::b_max, "bMax");
  if (!damping.ok()) return damping.input_error();
  if (!p.d_max) return InputError{"missing parameter dMax", {"dMax"}};
  if (p.velocity && p.v_measured) {
    return InputError{"give either v (the true speed) or vMeasured (the measured speed), not both",
                      {"v", "vMeasured"}};
  }
  if (!p.velocity && !p.v_measured) {
    return InputError{"missing parameter v (or vMeasured)", {"v", "vMeasured"}};
  }
  if (p.a_des && p.torque) {
    return InputError{"give either aDes or torque, not both", {"aDes", "torque"}};
  }
  if (!p.a_des && !p.torque) {
    return InputError{"missing parameter aDes (or torque)", {"aDes", "torque"}};
  }
  return Forms{inertia.value(), damping.value(), p.d_min.has_value(), p.v_measured.has_value()};
}

std::optional<InputError> check(const P& p, const Forms& forms) {
  const bool d_ends = forms.disturbance_ends;
  for (const auto& name : beyond_box_names()) {
    const auto& x = p.*name.field;
    if (x && !std::isfinite(*x)) return messages::not_finite(input(p, name.field, d_ends), *x);
  }
  for (const Field level : std::initializer_list<Field>{
           &P::r_j, &P::pct_j, &P::r_b, &P::pct_b, &P::fc_min, &P::fc_max, &P::fc_hat, &P::v_err}) {
    if (p.*level && !(*(p.*level) >= 0)) return must(input(p, level, d_ends), ">= 0");
  }
  if (!d_ends && !(*p.d_max >= 0)) return must(input(p, &P::d_max, false), ">= 0");
  const auto ordered = [&](Field hi, Field lo) -> std::optional<InputError> {
    if (!(p.*hi) || !(p.*lo) || *(p.*hi) >= *(p.*lo)) return std::nullopt;
    return must(input(p, hi, true), ">= " + messages::with_value(input(p, lo, true)), {key_of(lo)});
  };
  if (auto e = ordered(&P::j_max, &P::j_min)) return e;
  if (auto e = ordered(&P::b_max, &P::b_min)) return e;
  if (d_ends) {
    if (auto e = ordered(&P::d_max, &P::d_min)) return e;
  }
  const double fc_min = p.fc_min.value_or(0);
  const double fc_max = p.fc_max.value_or(0);
  if (!(fc_max >= fc_min)) {
    const Quantity hi = messages::value("F_max", "fcMax", fc_max);
    return must(hi, ">= " + messages::with_value(input(p, &P::fc_min, false)), {"fcMin"});
  }
  if (forms.inertia == RangeForm::percent && !(*p.pct_j < 100)) {
    return must(input(p, &P::pct_j, false), "< 100, so that J_min > 0");
  }
  if (forms.damping == RangeForm::percent && !(*p.pct_b <= 100)) {
    return must(input(p, &P::pct_b, false), "<= 100, so that B_min >= 0");
  }
  const auto j_end = [&](bool upper) {
    return range_end(p, forms.inertia, upper, &P::j_hat, &P::r_j, &P::pct_j,
                     upper ? &P::j_max : &P::j_min, upper ? "J_max" : "J_min");
  };
  const auto b_end = [&](bool upper) {
    return range_end(p, forms.damping, upper, &P::b_hat, &P::r_b, &P::pct_b,
                     upper ? &P::b_max : &P::b_min, upper ? "B_max" : "B_min");
  };
  const double j_min = end_value(p, forms.inertia, false, &P::j_hat, &P::r_j, &P::pct_j, &P::j_min);
  const double j_max = end_value(p, forms.inertia, true, &P::j_hat, &P::r_j, &P::pct_j, &P::j_max);
  const double b_min = end_value(p, forms.damping, false, &P::b_hat, &P::r_b, &P::pct_b, &P::b_min);
  const double b_max = end_value(p, forms.damping, true, &P::b_hat, &P::r_b, &P::pct_b, &P::b_max);
  if (!(*p.j_hat > 0)) return must(input(p, &P::j_hat, false), "> 0");
  if (!(*p.b_hat >= 0)) return must(input(p, &P::b_hat, false), ">= 0");
  if (!(j_min > 0)) return must(j_end(false), "> 0");
  if (!(b_min >= 0)) return must(b_end(false), ">= 0");
  if (!std::isfinite(j_max)) return messages::beyond(j_end(true));
  if (!std::isfinite(b_max)) return messages::beyond(b_end(true));
  const auto inside = [&](Field hat, double lo, double hi, const Quantity& lo_q,
                          const Quantity& hi_q) -> std::optional<InputError> {
    if (*(p.*hat) >= lo && *(p.*hat) <= hi) return std::nullopt;
    const Quantity& side = *(p.*hat) < lo ? lo_q : hi_q;
    return must(input(p, hat, false),
                std::string(*(p.*hat) < lo ? ">= " : "<= ") + messages::with_value(side) +
                    " (the nominal lies in its range)",
                side.keys);
  };
  if (forms.inertia == RangeForm::ends) {
    if (auto e = inside(&P::j_hat, j_min, j_max, j_end(false), j_end(true))) return e;
  }
  if (forms.damping == RangeForm::ends) {
    if (auto e = inside(&P::b_hat, b_min, b_max, b_end(false), b_end(true))) return e;
  }
  return std::nullopt;
}

bool is_today(const P& p, const Forms& forms) {
  const auto zero = [](const std::optional<double>& x) { return !x || *x == 0; };
  if (p.pct_j || p.pct_b || !zero(p.fc_min) || !zero(p.fc_max) || !zero(p.fc_hat) ||
      !zero(p.v_err)) {
    return false;
  }
  const bool half_widths = forms.inertia == RangeForm::half_width &&
                           forms.damping == RangeForm::half_width && !forms.disturbance_ends;
  const bool ranges = forms.inertia == RangeForm::ends && forms.damping == RangeForm::ends &&
                      forms.disturbance_ends;
  return half_widths || ranges;
}

ParameterSet today_parameters(const P& p) {
  ParameterSet today = p;
  if (p.v_measured) today.velocity = p.v_measured;
  return today;
}

}  // namespace beyond_box
}  // namespace accel

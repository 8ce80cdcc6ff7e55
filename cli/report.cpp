#include "report.hpp"

#include <cstdio>
#include <type_traits>

#include "accel/decimal_text.hpp"
#include "json_writer.hpp"

namespace accel::cli {
namespace {

// Six decimals in the notation the page uses too (notation_for in
// decimal_text.hpp): fixed, or scientific from 1e6 up and, away from zero,
// below 1e-4, so that a report's width is bounded and a tiny value is not
// shown as 0.000000. An interval's ends share its notation.

// The lesson's display: six decimals rounded to nearest, as its Python
// example prints them, but a zero never signed.
std::string six(double value, Notation notation) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, notation == Notation::fixed ? "%.6f" : "%.6e", value);
  std::string text = buffer;
  if (text == "-0.000000") text.erase(0, 1);
  return text;
}
std::string six(double value) { return six(value, notation_for({value, value})); }

std::string range(Interval value) {
  const Notation notation = notation_for(value);
  // Appended piece by piece: "[" + std::string trips a false GCC 12 -Wrestrict
  // warning (GCC bug 105329).
  std::string text = "[";
  text += six(value.lo, notation);
  text += ", ";
  text += six(value.hi, notation);
  text += "]";
  return text;
}

// Certified: rounded outward, so that a printed interval still contains the truth.
std::string outward(Interval value) { return format_outward(value, 6); }

const char* end_name(End end) { return end == End::min ? "min" : "max"; }

std::string outside_parameters(const BoxMembership& inside) {
  std::string names;
  for (const auto& [ok, name] : {std::pair{inside.inertia, "J"}, std::pair{inside.damping, "B"},
                                 std::pair{inside.disturbance, "d"}}) {
    if (!ok) names += names.empty() ? name : std::string(", ") + name;
  }
  return names;
}

// The report's lines that read alike in both modes, given their values as text.
std::string family_line(const std::string& inertia, const std::string& damping,
                        const std::string& disturbance) {
  std::string line = "Model family: J in ";
  line.append(inertia).append(" kg·m², B in ").append(damping);
  line.append(" N·m·s/rad, d in ").append(disturbance).append(" N·m\n");
  return line;
}

// `value` is " = x" (plain) or " in [lo, hi]" (certified).
std::string candidate_line(End numerator, End inertia, const std::string& value, bool attains_min,
                           bool attains_max) {
  std::string line = "  N_";
  line.append(end_name(numerator)).append("/J_").append(end_name(inertia)).append(value);
  if (attains_min) line += "  <- a_min";
  if (attains_max) line += "  <- a_max";
  line += "\n";
  return line;
}

std::string numerator_line(const std::string& numerator) {
  std::string line = "Numerator range: N = tau - B v + d in ";
  return line.append(numerator).append(" N·m\n");
}

std::string acceleration_line(const std::string& acceleration) {
  std::string line = "Acceleration range: a in ";
  return line.append(acceleration).append(" rad/s²\n");
}

// A plain value is one number, a certified one an interval around the truth.
void write_value(JsonWriter& json, double value) { json.number(value); }
void write_value(JsonWriter& json, Interval value) { json.interval(value); }

// The fields shared by the full JSON report and the --batch line.
template <class Bounds>
void write_summary(JsonWriter& json, const Bounds& bounds) {
  write_value(json.key("torque"), bounds.torque);
  json.key("numerator").interval(bounds.numerator);
  json.key("acceleration").interval(bounds.acceleration);
  if (bounds.worst_error) json.key("worstError").number(*bounds.worst_error);
}

void write_summary(JsonWriter& json, const CertifiedBounds& bounds) {
  write_summary<CertifiedBounds>(json, bounds);
  json.key("tightest").boolean(bounds.tightest);
}

template <class Candidates>
void write_candidates(JsonWriter& json, const Candidates& candidates) {
  json.key("candidates").begin_array();
  for (const auto& candidate : candidates) {
    json.begin_object();
    json.key("numerator").text(end_name(candidate.numerator));
    json.key("inertia").text(end_name(candidate.inertia));
    write_value(json.key("acceleration"), candidate.acceleration);
    json.key("attainsMin").boolean(candidate.attains_min);
    json.key("attainsMax").boolean(candidate.attains_max);
    json.end_object();
  }
  json.end_array();
}

void write_box(JsonWriter& json, Interval inertia, Interval damping, Interval disturbance) {
  json.key("box").begin_object();
  json.key("inertia").interval(inertia);
  json.key("damping").interval(damping);
  json.key("disturbance").interval(disturbance);
  json.end_object();
}

template <class Bounds>
std::string summary_line(const Bounds& bounds) {
  JsonWriter json;
  json.begin_object();
  write_summary(json, bounds);
  json.end_object();
  return json.str();
}

}  // namespace

std::string human_report(const Case& c, const AccelerationBounds& bounds,
                         const std::optional<SelectedModel>& selected) {
  const ModelFamily& f = c.family;
  std::string out = family_line(range(f.inertia), range(f.damping), range(f.disturbance));
  out += "State: v = " + six(c.command.velocity) + " rad/s";
  if (c.command.a_des) {
    out += ", a_des = " + six(*c.command.a_des) + " rad/s²\n";
    out += "Command: tau = Jhat a_des + Bhat v = " + six(bounds.torque) + " N·m\n";
  } else {
    out += "\nApplied torque: tau = " + six(bounds.torque) + " N·m\n";
  }
  out += numerator_line(range(bounds.numerator));
  out += "Candidates N/J:\n";
  for (const Candidate& candidate : bounds.candidates) {
    out +=
        candidate_line(candidate.numerator, candidate.inertia, " = " + six(candidate.acceleration),
                       candidate.attains_min, candidate.attains_max);
  }
  out += acceleration_line(range(bounds.acceleration));
  if (bounds.worst_error) out += "Worst absolute error: " + six(*bounds.worst_error) + " rad/s²\n";
  if (selected) {
    const JointModel& m = selected->model;
    const ModelResponse& r = selected->response;
    out += "Selected model: J = " + six(m.inertia) + ", B = " + six(m.damping) +
           ", d = " + six(m.disturbance);
    out += r.inside_box.all() ? " (inside the box)\n"
                              : " (OUTSIDE the box in " + outside_parameters(r.inside_box) +
                                    ": the bound's assumptions do not apply)\n";
    out += "  acceleration " + six(r.acceleration) + " rad/s²";
    if (r.error) out += ", error " + six(*r.error) + " rad/s²";
    out += "\n";
  }
  return out;
}

std::string json_report(const Case& c, const AccelerationBounds& bounds,
                        const std::optional<SelectedModel>& selected) {
  JsonWriter json;
  json.begin_object();
  write_summary(json, bounds);
  write_candidates(json, bounds.candidates);
  write_box(json, c.family.inertia, c.family.damping, c.family.disturbance);
  // How far each end may be from the exact value (bounds.hpp, Accuracy).
  const Accuracy& accuracy = bounds.accuracy;
  json.key("errorBound").begin_object();
  json.key("numerator").interval({accuracy.numerator.at_min, accuracy.numerator.at_max});
  json.key("acceleration").interval({accuracy.acceleration.at_min, accuracy.acceleration.at_max});
  if (accuracy.worst_error) json.key("worstError").number(*accuracy.worst_error);
  json.end_object();
  if (selected) {
    const ModelResponse& r = selected->response;
    json.key("selected").begin_object();
    json.key("j").number(selected->model.inertia);
    json.key("b").number(selected->model.damping);
    json.key("d").number(selected->model.disturbance);
    json.key("acceleration").number(r.acceleration);
    if (r.error) json.key("error").number(*r.error);
    json.key("insideBox").boolean(r.inside_box.all());
    json.key("inside").begin_object();
    json.key("inertia").boolean(r.inside_box.inertia);
    json.key("damping").boolean(r.inside_box.damping);
    json.key("disturbance").boolean(r.inside_box.disturbance);
    json.end_object();
    json.end_object();
  }
  json.end_object();
  return json.str();
}

std::string batch_line(const AccelerationBounds& bounds) { return summary_line(bounds); }

std::string human_report(const IntervalParameterSet& inputs, const CertifiedBounds& bounds) {
  const ParameterSet& lo = inputs.lower();
  const ParameterSet& hi = inputs.upper();
  std::string out =
      "Certified bounds: each interval contains the exact value for the inputs, rounded outward "
      "to 6 decimals\n";
  out += family_line(outward(bounds.box.inertia), outward(bounds.box.damping),
                     outward(bounds.box.disturbance));
  out += "State: v in ";
  out += outward({*lo.velocity, *hi.velocity});
  out += " rad/s";
  if (lo.a_des) {
    out += ", a_des in ";
    out += outward({*lo.a_des, *hi.a_des});
    out += " rad/s²\nCommand: tau = Jhat a_des + Bhat v in ";
  } else {
    out += "\nApplied torque: tau in ";
  }
  out += outward(bounds.torque);
  out += " N·m\n";
  out += numerator_line(outward(bounds.numerator));
  out += "Candidates N/J:\n";
  for (const CertifiedCandidate& candidate : bounds.candidates) {
    std::string value = " in ";
    value += outward(candidate.acceleration);
    out += candidate_line(candidate.numerator, candidate.inertia, value, candidate.attains_min,
                          candidate.attains_max);
  }
  out += acceleration_line(outward(bounds.acceleration));
  if (bounds.worst_error) {
    out += "Worst absolute error: at most ";
    out +=
        format_up(*bounds.worst_error, 6, notation_for({*bounds.worst_error, *bounds.worst_error}));
    out += " rad/s²\n";
  }
  out += bounds.tightest
             ? "Tightest doubles: yes, each end is the nearest double on its side of the exact "
               "value\n"
             : "Tightest doubles: no, the ends still enclose the exact values but may be an ulp "
               "or more wider than the nearest doubles\n";
  return out;
}

std::string json_report(const CertifiedBounds& bounds) {
  JsonWriter json;
  json.begin_object();
  write_summary(json, bounds);
  write_candidates(json, bounds.candidates);
  write_box(json, bounds.box.inertia, bounds.box.damping, bounds.box.disturbance);
  json.end_object();
  return json.str();
}

std::string batch_line(const CertifiedBounds& bounds) { return summary_line(bounds); }

namespace {

template <class Bounds>
std::string beyond_box_json(const Bounds& bounds) {
  JsonWriter json;
  json.begin_object();
  write_value(json.key("torque"), bounds.torque);
  if (bounds.torque_range) json.key("torqueRange").interval(*bounds.torque_range);
  json.key("acceleration").interval(bounds.acceleration);
  if (bounds.worst_error) json.key("worstError").number(*bounds.worst_error);
  json.key("pieces").begin_array();
  for (const Interval& piece : bounds.pieces) json.interval(piece);
  json.end_array();
  if constexpr (std::is_same_v<Bounds, CertifiedBeyondBoxBounds>) {
    json.key("tightest").boolean(bounds.tightest);
  }
  json.end_object();
  return json.str();
}

// The lines both modes share, with each interval as text.
template <class Bounds, class Text>
std::string beyond_box_lines(const Bounds& bounds, Text text) {
  std::string out = "Acceleration range (hull): a in ";
  out.append(text(bounds.acceleration)).append(" rad/s²\n");
  out += "Pieces:";
  for (std::size_t i = 0; i < bounds.pieces.size(); ++i) {
    out.append(i == 0 ? " " : " ∪ ").append(text(bounds.pieces[i]));
  }
  out += " rad/s²\n";
  if (bounds.pieces.size() > 1) {
    out +=
        "The set is disconnected: the hull claims accelerations between the pieces that no model "
        "in the box gives\n";
  }
  if (bounds.torque_range) {
    out.append("Command over the measurement error: tau in ")
        .append(text(*bounds.torque_range))
        .append(" N·m\n");
  }
  return out;
}

}  // namespace

std::string human_report(const BeyondBoxBounds& bounds) {
  std::string out = "Beyond the box: measurement error, Coulomb friction and sticking\n";
  out.append("Command at the nominal speed: tau = ").append(six(bounds.torque)).append(" N·m\n");
  out += beyond_box_lines(bounds, range);
  if (bounds.worst_error) {
    out.append("Worst absolute error: ").append(six(*bounds.worst_error)).append(" rad/s²\n");
  }
  return out;
}

std::string json_line(const BeyondBoxBounds& bounds) { return beyond_box_json(bounds); }

std::string human_report(const CertifiedBeyondBoxBounds& bounds) {
  std::string out =
      "Certified beyond-box bounds: each interval contains the exact value for the inputs, "
      "rounded outward to 6 decimals\n";
  out.append("Command at the nominal speed: tau in ").append(outward(bounds.torque));
  out += " N·m\n";
  out += beyond_box_lines(bounds, outward);
  if (bounds.worst_error) {
    out += "Worst absolute error: at most ";
    out +=
        format_up(*bounds.worst_error, 6, notation_for({*bounds.worst_error, *bounds.worst_error}));
    out += " rad/s²\n";
  }
  out += bounds.tightest ? "Tightest doubles: yes\n" : "Tightest doubles: no\n";
  return out;
}

std::string json_line(const CertifiedBeyondBoxBounds& bounds) { return beyond_box_json(bounds); }

std::string error_line(const InputError& error) {
  JsonWriter json;
  json.begin_object().key("error").text(error.text());
  json.key("keys").begin_array();
  for (const std::string& key : error.keys) json.text(key);
  json.end_array().end_object();
  return json.str();
}

}  // namespace accel::cli

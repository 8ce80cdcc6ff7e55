#include "report.hpp"

#include <cstdio>

#include "json_writer.hpp"

namespace accel::cli {
namespace {

// The lesson's display: six decimals.
std::string six(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6f", value);
  return buffer;
}

std::string range(Interval value) {
  std::string text = "[";
  text += six(value.lo);
  text += ", ";
  text += six(value.hi);
  text += "]";
  return text;
}

const char* end_name(End end) { return end == End::min ? "min" : "max"; }

std::string outside_parameters(const BoxMembership& inside) {
  std::string names;
  for (const auto& [ok, name] : {std::pair{inside.inertia, "J"}, std::pair{inside.damping, "B"},
                                 std::pair{inside.disturbance, "d"}}) {
    if (!ok) names += names.empty() ? name : std::string(", ") + name;
  }
  return names;
}

// The fields shared by the full JSON report and the --batch line.
void write_summary(JsonWriter& json, const AccelerationBounds& bounds) {
  json.key("torque").number(bounds.torque);
  json.key("numerator").interval(bounds.numerator);
  json.key("acceleration").interval(bounds.acceleration);
  if (bounds.worst_error) json.key("worstError").number(*bounds.worst_error);
}

}  // namespace

std::string human_report(const Case& c, const AccelerationBounds& bounds,
                         const std::optional<SelectedModel>& selected) {
  const ModelFamily& f = c.family;
  std::string out;
  out += "Model family: J in " + range(f.inertia) + " kg·m², B in " + range(f.damping) +
         " N·m·s/rad, d in " + range(f.disturbance) + " N·m\n";
  out += "State: v = " + six(c.command.velocity) + " rad/s";
  if (c.command.a_des) {
    out += ", a_des = " + six(*c.command.a_des) + " rad/s²\n";
    out += "Command: tau = Jhat a_des + Bhat v = " + six(bounds.torque) + " N·m\n";
  } else {
    out += "\nApplied torque: tau = " + six(bounds.torque) + " N·m\n";
  }
  out += "Numerator range: N = tau - B v + d in " + range(bounds.numerator) + " N·m\n";
  out += "Candidates N/J:\n";
  for (const Candidate& candidate : bounds.candidates) {
    out += std::string("  N_") + end_name(candidate.numerator) + "/J_" +
           end_name(candidate.inertia) + " = " + six(candidate.acceleration);
    if (candidate.attains_min) out += "  <- a_min";
    if (candidate.attains_max) out += "  <- a_max";
    out += "\n";
  }
  out += "Acceleration range: a in " + range(bounds.acceleration) + " rad/s²\n";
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
  json.key("candidates").begin_array();
  for (const Candidate& candidate : bounds.candidates) {
    json.begin_object();
    json.key("numerator").text(end_name(candidate.numerator));
    json.key("inertia").text(end_name(candidate.inertia));
    json.key("acceleration").number(candidate.acceleration);
    json.key("attainsMin").boolean(candidate.attains_min);
    json.key("attainsMax").boolean(candidate.attains_max);
    json.end_object();
  }
  json.end_array();
  json.key("box").begin_object();
  json.key("inertia").interval(c.family.inertia);
  json.key("damping").interval(c.family.damping);
  json.key("disturbance").interval(c.family.disturbance);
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

std::string batch_line(const AccelerationBounds& bounds) {
  JsonWriter json;
  json.begin_object();
  write_summary(json, bounds);
  json.end_object();
  return json.str();
}

std::string error_line(std::string_view message) {
  JsonWriter json;
  json.begin_object().key("error").text(message).end_object();
  return json.str();
}

}  // namespace accel::cli

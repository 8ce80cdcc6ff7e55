// accel-bounds: the acceleration bound of the lesson from the command line.
#include <cctype>
#include <cstdio>
#include <cstring>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "accel/parameters.hpp"
#include "batch.hpp"
#include "number.hpp"
#include "report.hpp"
#include "seed_example.hpp"
#include "trajectory.hpp"

namespace {

using namespace accel;

constexpr const char* kUsage = R"(Usage:
  accel-bounds [box] [state] [--actual-j X --actual-b X --actual-d X | --s-j X --s-b X --s-d X] [--json]
  accel-bounds --batch        JSON Lines on stdin -> one JSON line per input line on stdout
  accel-bounds --trajectory FILE [box]   CSV samples v,a_des -> their bounds as CSV (FILE - is stdin)
  accel-bounds --example      the lesson's Python example output
  accel-bounds --help

Bounds the acceleration of a horizontal rigid joint, J a = tau - B v + d, over
the box J in [Jhat - rJ, Jhat + rJ], B in [Bhat - rB, Bhat + rB], d in [-D, D].

Box (defaults: the lesson's Jhat 1, Bhat 0.2, rJ 0.2, rB 0.1, D 0.2):
  --j-hat X --b-hat X        nominal inertia (kg·m²) and damping (N·m·s/rad)
  --r-j X --r-b X --d-max X  half-widths and the disturbance bound D (N·m)
  --j-min X --j-max X --b-min X --b-max X --d-min X --d-max X
                             the box as explicit ranges instead of half-widths
State (defaults: v 1, a_des 1):
  --v X                      joint velocity (rad/s)
  --a-des X                  requested acceleration (rad/s²): tau = Jhat a_des + Bhat v
  --torque X                 or the applied torque tau (N·m) directly
Selected actual model:
  --actual-j X --actual-b X --actual-d X   a model (J, B, d), inside the box or not
  --s-j X --s-b X --s-d X                  a relative position in the box, each in [-1, 1]
Output:
  --json                     one JSON object instead of the readable report

--batch lines use the keys jHat, bHat, rJ, rB, dMax (or jMin, jMax, bMin, bMax,
dMin, dMax), v, and aDes or torque; the answer is {"torque", "numerator",
"acceleration", "worstError"} or {"error": "..."}.

--trajectory reads CSV: the header v,a_des, then one sample a line. It writes
v,a_des,torque,a_min,a_max,worst_error for every sample, under the nominal
command and the box given by the box flags. The file's errors name the line;
the bound's name the sample: v[i] is the sample on line i + 2.

Exit status: 0 on success, 2 on invalid input or usage.
)";

// --j-hat for jHat, --d-max for dMax: one flag for every parameter key.
std::string flag_for(std::string_view key) {
  std::string flag = "--";
  for (const char c : key) {
    if (std::isupper(static_cast<unsigned char>(c))) {
      flag += '-';
      flag += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else {
      flag += c;
    }
  }
  return flag;
}

struct Options {
  ParameterSet parameters;
  std::map<std::string, double> selection;  // --actual-* or --s-*
  bool json = false;
  std::optional<std::string> trajectory;  // the CSV file, - for stdin
};

int usage_error(const std::string& message) {
  std::fprintf(stderr, "accel-bounds: %s\n(see accel-bounds --help)\n", message.c_str());
  return 2;
}

// The lesson's default case; a flag of the other box form or --torque
// replaces the defaults it conflicts with.
ParameterSet with_defaults(ParameterSet given) {
  ParameterSet p = given;
  const bool ranges = given.j_min || given.j_max || given.b_min || given.b_max || given.d_min;
  if (!p.j_hat) p.j_hat = 1.0;
  if (!p.b_hat) p.b_hat = 0.2;
  if (!ranges && !p.r_j) p.r_j = 0.2;
  if (!ranges && !p.r_b) p.r_b = 0.1;
  if (!ranges && !p.d_max) p.d_max = 0.2;
  if (!p.velocity) p.velocity = 1.0;
  if (!p.a_des && !p.torque) p.a_des = 1.0;
  return p;
}

Result<std::optional<JointModel>> selected_model(const Options& options,
                                                 const ModelFamily& family) {
  const auto& s = options.selection;
  const auto all = [&](const char* a, const char* b, const char* c) {
    return s.count(a) && s.count(b) && s.count(c);
  };
  if (s.empty()) return std::optional<JointModel>{};
  if (s.size() == 3 && all("--actual-j", "--actual-b", "--actual-d")) {
    return std::optional<JointModel>{
        JointModel{s.at("--actual-j"), s.at("--actual-b"), s.at("--actual-d")}};
  }
  if (s.size() == 3 && all("--s-j", "--s-b", "--s-d")) {
    const auto model = model_at(family, {s.at("--s-j"), s.at("--s-b"), s.at("--s-d")});
    if (!model.ok()) return InputError{model.error()};
    return std::optional<JointModel>{model.value()};
  }
  return InputError{"give all of --actual-j, --actual-b, --actual-d or all of --s-j, --s-b, --s-d"};
}

int run_single(const Options& options) {
  const auto c = resolve_case(with_defaults(options.parameters));
  if (!c.ok()) return usage_error(c.error());
  const auto bounds = acceleration_bounds(c.value().family, c.value().command);
  if (!bounds.ok()) return usage_error(bounds.error());
  const auto model = selected_model(options, c.value().family);
  if (!model.ok()) return usage_error(model.error());
  std::optional<cli::SelectedModel> selected;
  if (model.value()) {
    const auto response = model_response(c.value().family, c.value().command, *model.value());
    if (!response.ok()) return usage_error(response.error());
    selected = cli::SelectedModel{*model.value(), response.value()};
  }
  const std::string out = options.json
                              ? cli::json_report(c.value(), bounds.value(), selected) + "\n"
                              : cli::human_report(c.value(), bounds.value(), selected);
  std::fputs(out.c_str(), stdout);
  return 0;
}

int run_trajectory(const Options& options) {
  const ParameterSet& given = options.parameters;
  if (given.velocity || given.a_des || given.torque || !options.selection.empty() || options.json) {
    return usage_error("--trajectory takes only the box options: v and a_des come from the file");
  }
  const auto family = resolve_family(with_defaults(given));
  if (!family.ok()) return usage_error(family.error());
  const std::string& path = *options.trajectory;
  std::FILE* in = path == "-" ? stdin : std::fopen(path.c_str(), "rb");
  if (!in) return usage_error("cannot read " + path);
  const auto error = cli::run_trajectory(family.value(), in, stdout);
  if (in != stdin) std::fclose(in);
  if (!error) return 0;
  std::string message = path == "-" ? "stdin" : path;
  return usage_error(message.append(": ").append(*error));
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (arg == "--example" || arg == "--batch") {
      if (argc != 2) return usage_error(std::string(arg) + " takes no other options");
      if (arg == "--example") {
        std::fputs(cli::seed_example_output().c_str(), stdout);
      } else {
        cli::run_batch(stdin, stdout);
      }
      return 0;
    }
    if (arg == "--json") {
      options.json = true;
      continue;
    }
    if (arg == "--trajectory") {
      if (i + 1 >= argc) return usage_error("--trajectory expects a file name (- for stdin)");
      options.trajectory = argv[++i];
      continue;
    }
    std::optional<double> ParameterSet::*field = nullptr;
    for (const auto& name : parameter_names()) {
      if (flag_for(name.key) == arg) field = name.field;
    }
    const bool selection = arg.rfind("--actual-", 0) == 0 || arg.rfind("--s-", 0) == 0;
    const bool known_selection = arg == "--actual-j" || arg == "--actual-b" ||
                                 arg == "--actual-d" || arg == "--s-j" || arg == "--s-b" ||
                                 arg == "--s-d";
    if (!field && !(selection && known_selection)) {
      return usage_error("unknown option " + std::string(arg));
    }
    if (i + 1 >= argc) return usage_error(std::string(arg) + " expects a number");
    const auto value = cli::number(argv[++i]);
    if (!value) {
      return usage_error(std::string(arg) + " expects a number, got '" + argv[i] + "'");
    }
    if (field) {
      options.parameters.*field = *value;
    } else {
      options.selection[std::string(arg)] = *value;
    }
  }
  return options.trajectory ? run_trajectory(options) : run_single(options);
}

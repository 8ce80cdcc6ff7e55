// accel-bounds: the acceleration bound of the lesson from the command line.
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "accel/beyond_box.hpp"
#include "accel/certified.hpp"
#include "accel/parameters.hpp"
#include "batch.hpp"
#include "number.hpp"
#include "report.hpp"
#include "seed_example.hpp"
#include "sweep.hpp"
#include "trajectory.hpp"

namespace {

using namespace accel;

constexpr const char* kUsage = R"(Usage:
  accel-bounds [box] [state] [--actual-j X --actual-b X --actual-d X | --s-j X --s-b X --s-d X] [--json]
  accel-bounds --certified [box] [state] [--json]   bounds that contain the exact real values
  accel-bounds [--certified] --batch   JSON Lines on stdin -> one JSON line per input line on stdout
  accel-bounds --trajectory FILE [box]   CSV samples v,a_des -> their bounds as CSV (FILE - is stdin)
  accel-bounds [--certified] --sweep aDes|v [--sweep-from X --sweep-to X --sweep-points N] [box] [state]
                              the band over a_des (at v) or over v (at a_des) as CSV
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
Beyond the box (docs/beyond-box.md; any of these switches to that bound):
  --fc-min X --fc-max X      the Coulomb friction level F in [F_min, F_max] (default 0, 0)
  --fc-hat X                 the level the command compensates, Fhat sgn(v_c) (default 0)
  --v-err X                  the measurement error E >= 0 of the speed (default 0)
  --v-measured X             the measured speed v_m instead of --v: the true speed is in
                             [v_m - E, v_m + E] (with --v the controller reads v +- E)
  --pct-j X --pct-b X        J or B as a percentage of the nominal, Jhat (1 +- pctJ/100);
                             each parameter takes one form of its own (rJ, pctJ or jMin with
                             jMax), and with --d-min, --d-max is the upper end d_max
Selected actual model:
  --actual-j X --actual-b X --actual-d X   a model (J, B, d), inside the box or not
  --s-j X --s-b X --s-d X                  a relative position in the box, each in [-1, 1]
Output:
  --json                     one JSON object instead of the readable report
  --certified                certified bounds: every value X, and every default, is the
                             exact decimal typed (--r-j 0.2 is the real 0.2), and each
                             interval printed contains the exact value for those inputs,
                             rounded outward (to 6 decimals in the report, to a full double
                             in JSON, where an infinity is 1e999). It bounds the box only:
                             no selected model, --trajectory or --example.

--batch lines use the keys jHat, bHat, rJ, rB, dMax (or jMin, jMax, bMin, bMax,
dMin, dMax), v, and aDes or torque; the answer is {"torque", "numerator",
"acceleration", "worstError"} or {"error": "..."}. A line with any of fcMin,
fcMax, fcHat, vErr, vMeasured, pctJ, pctB is answered by the beyond-box bound:
{"torque", "torqueRange", "acceleration", "worstError", "pieces"}. A line with "certified": true
is answered with certified bounds, and its values may be numbers (that double
exactly) or decimal strings ("0.2", the real 0.2): {"torque": [lo, hi],
"numerator", "acceleration", "worstError" (an upper bound), "tightest" (whether
each end is the nearest double)}. After --certified --batch every line is,
unless it says "certified": false.

--trajectory reads CSV: the header v,a_des, then one sample a line (blank
lines may end the file). It writes v,a_des,torque,a_min,a_max,worst_error for
every sample, under the nominal command and the box given by the box flags.
The file's errors name the line; the bound's name the sample: sample i is on
line i + 2.

--sweep writes a_des,a_min,a_max (or v,a_min,a_max) at --sweep-points evenly
spaced points from --sweep-from to --sweep-to (defaults -2, 2, 201) and at the
kinks between them, where the band's slope changes: straight lines between the
points draw it exactly. Over v the kinks are v = 0, where the damping term's
extreme switches ends, and the speeds where N_min or N_max crosses zero.

Every number is read as its nearest double in plain mode; one beyond the
largest double is refused by the rule it breaks, and a nonzero one closer to
0 than the smallest (1e-400) is refused as such rather than read as 0. Each
option may be given once. Invalid input names the rule it breaks, in one
order: the parameters' presence, each one a finite number (in the order
jHat, bHat, rJ, rB, dMax, jMin, jMax, bMin, bMax, dMin, v, aDes, torque), the
box, the command, the bound. With --json the error is also written as
{"error": "...", "keys": [...]} on stdout, keys naming the parameters.

Exit status: 0 on success, 1 when the output cannot be written (a full disk,
a closed pipe), 2 on invalid input or usage.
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

// The parameters given, by API key, as the text typed: plain mode reads it
// as the nearest double, certified mode as the exact decimal.
using ParameterTexts = std::map<std::string_view, std::string>;

struct Options {
  ParameterTexts parameters;
  std::map<std::string, double> selection;  // --actual-* or --s-*
  bool json = false;
  bool certified = false;
  std::optional<std::string> trajectory;  // the CSV file, - for stdin
  std::optional<std::string> sweep;       // aDes or v
  std::map<std::string, double> sweep_range{
      {"--sweep-from", -2}, {"--sweep-to", 2}, {"--sweep-points", 201}};
};

// Set by main once the options are read: whether the case's errors go to
// stdout as JSON too.
bool json_errors = false;

int usage_error(const InputError& error) {
  std::fprintf(stderr, "accel-bounds: %s\n(see accel-bounds --help)\n", error.text().c_str());
  if (json_errors) std::printf("%s\n", cli::error_line(error).c_str());
  return 2;
}
int usage_error(const std::string& message) { return usage_error(InputError{message}); }

// The output is lost if it cannot be written: say so and fail.
int written(bool ok) {
  if (ok && std::fflush(stdout) == 0 && !std::ferror(stdout)) return 0;
  const int error = errno;
  std::fprintf(stderr, "accel-bounds: cannot write the output: %s\n",
               error != 0 ? std::strerror(error) : "write error");
  return 1;
}
int print(const std::string& text) {
  return written(std::fwrite(text.data(), 1, text.size(), stdout) == text.size());
}

bool beyond_box_given(const ParameterTexts& given) {
  for (const auto& name : beyond_box_names()) {
    if (name.beyond_box && given.count(name.key)) return true;
  }
  return false;
}

// The lesson's default case, as text so that both modes read the defaults as
// they read a flag; a flag of the other box form or --torque replaces the
// defaults it conflicts with.
ParameterTexts with_defaults(ParameterTexts given) {
  const auto has = [&](std::string_view key) { return given.count(key) > 0; };
  if (beyond_box_given(given)) {
    // Each parameter takes its own form there: a default only where none is given.
    given.try_emplace("jHat", "1");
    given.try_emplace("bHat", "0.2");
    if (!has("rJ") && !has("pctJ") && !has("jMin") && !has("jMax")) given.emplace("rJ", "0.2");
    if (!has("rB") && !has("pctB") && !has("bMin") && !has("bMax")) given.emplace("rB", "0.1");
    if (!has("dMin")) given.try_emplace("dMax", "0.2");
    if (!has("vMeasured")) given.try_emplace("v", "1");
    if (!has("torque")) given.try_emplace("aDes", "1");
    return given;
  }
  const bool ranges = has("jMin") || has("jMax") || has("bMin") || has("bMax") || has("dMin");
  given.try_emplace("jHat", "1");
  given.try_emplace("bHat", "0.2");
  if (!ranges) {
    given.try_emplace("rJ", "0.2");
    given.try_emplace("rB", "0.1");
    given.try_emplace("dMax", "0.2");
  }
  given.try_emplace("v", "1");
  if (!has("torque")) given.try_emplace("aDes", "1");
  return given;
}

// A flag's number, read as every text layer reads one (number.hpp).
Result<double> flag_number(std::string_view flag, const std::string& text,
                           std::vector<std::string> keys = {}) {
  const auto value = cli::number(text);
  if (!value) {
    std::string message(flag);
    return InputError{message.append(" expects a number, got '").append(text).append("'"), keys};
  }
  if (value->underflows) return InputError{cli::underflow_message(flag, text), keys};
  return value->value;
}

// Both modes read the parameters in the core's key order, so that the first
// one refused is the one the JS API refuses first.
Result<ParameterSet> plain_parameters(const ParameterTexts& texts) {
  ParameterSet parameters;
  for (const ParameterName& name : parameter_names()) {
    const auto text = texts.find(name.key);
    if (text == texts.end()) continue;
    const auto value = flag_number(flag_for(name.key), text->second, {std::string(name.key)});
    if (!value.ok()) return value.input_error();
    parameters.*name.field = value.value();
  }
  return parameters;
}

Result<IntervalParameterSet> certified_parameters(const ParameterTexts& texts) {
  IntervalParameterSet parameters;
  for (const ParameterName& name : parameter_names()) {
    const auto text = texts.find(name.key);
    if (text == texts.end()) continue;
    if (auto error = parameters.set_decimal(name.key, text->second)) return *error;
  }
  return parameters;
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
    if (!model.ok()) return model.input_error();
    return std::optional<JointModel>{model.value()};
  }
  return InputError{"give all of --actual-j, --actual-b, --actual-d or all of --s-j, --s-b, --s-d"};
}

// Beyond the box: the parameters as the plain or the certified bound reads them.
template <class Parameters, class Read>
Result<Parameters> beyond_box_parameters(const ParameterTexts& texts, Read read) {
  Parameters parameters;
  for (const auto& name : beyond_box_names()) {
    const auto text = texts.find(name.key);
    if (text == texts.end()) continue;
    if (auto error = read(parameters, name, text->second)) return *error;
  }
  return parameters;
}

int run_beyond_box(const Options& options) {
  if (!options.selection.empty()) {
    return usage_error(
        "a selected model (--actual-*, --s-*) is not part of the beyond-box bound; give it "
        "without the beyond-box options");
  }
  const ParameterTexts texts = with_defaults(options.parameters);
  if (options.certified) {
    const auto parameters = beyond_box_parameters<IntervalBeyondBoxParameters>(
        texts, [](IntervalBeyondBoxParameters& p, const BeyondBoxName& name,
                  const std::string& text) { return p.set_decimal(name.key, text); });
    if (!parameters.ok()) return usage_error(parameters.input_error());
    const auto bounds = certified_beyond_box_bounds(parameters.value());
    if (!bounds.ok()) return usage_error(bounds.input_error());
    return print(options.json ? cli::json_line(bounds.value()) + "\n"
                              : cli::human_report(bounds.value()));
  }
  const auto parameters = beyond_box_parameters<BeyondBoxParameters>(
      texts,
      [](BeyondBoxParameters& p, const BeyondBoxName& name,
         const std::string& text) -> std::optional<InputError> {
        const auto value = flag_number(flag_for(name.key), text, {std::string(name.key)});
        if (!value.ok()) return value.input_error();
        p.*name.field = value.value();
        return std::nullopt;
      });
  if (!parameters.ok()) return usage_error(parameters.input_error());
  const auto bounds = beyond_box_bounds(parameters.value());
  if (!bounds.ok()) return usage_error(bounds.input_error());
  return print(options.json ? cli::json_line(bounds.value()) + "\n"
                            : cli::human_report(bounds.value()));
}

int run_single(const Options& options) {
  const auto parameters = plain_parameters(with_defaults(options.parameters));
  if (!parameters.ok()) return usage_error(parameters.input_error());
  const auto c = resolve_case(parameters.value());
  if (!c.ok()) return usage_error(c.input_error());
  const auto bounds = acceleration_bounds(c.value().family, c.value().command);
  if (!bounds.ok()) return usage_error(bounds.input_error());
  const auto model = selected_model(options, c.value().family);
  if (!model.ok()) return usage_error(model.input_error());
  std::optional<cli::SelectedModel> selected;
  if (model.value()) {
    const auto response = model_response(c.value().family, c.value().command, *model.value());
    if (!response.ok()) return usage_error(response.input_error());
    selected = cli::SelectedModel{*model.value(), response.value()};
  }
  return print(options.json ? cli::json_report(c.value(), bounds.value(), selected) + "\n"
                            : cli::human_report(c.value(), bounds.value(), selected));
}

// Certified mode bounds the box, so a single model is no part of it.
int run_certified(const Options& options) {
  if (!options.selection.empty()) {
    return usage_error(
        "--certified bounds the whole box; a selected model (--actual-*, --s-*) is not part of "
        "it");
  }
  const auto parameters = certified_parameters(with_defaults(options.parameters));
  if (!parameters.ok()) return usage_error(parameters.input_error());
  const auto bounds = certified_bounds(parameters.value());
  if (!bounds.ok()) return usage_error(bounds.input_error());
  std::string out;
  if (options.json) {
    out = cli::json_report(bounds.value());
    out += '\n';
  } else {
    out = cli::human_report(parameters.value(), bounds.value());
  }
  return print(out);
}

int run_trajectory(const Options& options) {
  const auto given = [&](std::string_view key) { return options.parameters.count(key) > 0; };
  if (options.certified) {
    return usage_error("--trajectory has no certified mode: its bounds are the plain ones");
  }
  if (given("v") || given("aDes") || given("torque") || !options.selection.empty() ||
      options.json) {
    return usage_error("--trajectory takes only the box options: v and a_des come from the file");
  }
  const auto parameters = plain_parameters(with_defaults(options.parameters));
  if (!parameters.ok()) return usage_error(parameters.input_error());
  const auto family = resolve_family(parameters.value());
  if (!family.ok()) return usage_error(family.input_error());
  const std::string& path = *options.trajectory;
  std::FILE* in = path == "-" ? stdin : std::fopen(path.c_str(), "rb");
  if (!in) return usage_error("cannot read " + path);
  const auto outcome = cli::run_trajectory(family.value(), in, stdout);
  if (in != stdin) std::fclose(in);
  if (outcome.ok()) return written(outcome.value());
  InputError error = outcome.input_error();
  error.marked = (path == "-" ? "stdin" : path) + ": " + error.marked;
  return usage_error(error);
}

int run_sweep(const Options& options) {
  const auto axis = cli::sweep_axis(*options.sweep);
  if (!axis.ok()) return usage_error(axis.input_error());
  if (!options.selection.empty() || options.json) {
    return usage_error("--sweep takes the box and state options and its range only");
  }
  const auto points = sweep_points(options.sweep_range.at("--sweep-points"));
  if (!points.ok()) return usage_error(points.input_error());
  const SweepRange range{options.sweep_range.at("--sweep-from"),
                         options.sweep_range.at("--sweep-to"), points.value()};
  ParameterTexts texts = with_defaults(options.parameters);
  // The swept quantity's own value is not used: the sweep sets it.
  if (axis.value() == cli::SweepAxis::a_des) texts.erase("aDes");
  Result<std::string> out = std::string();
  if (options.certified) {
    const auto parameters = certified_parameters(texts);
    if (!parameters.ok()) return usage_error(parameters.input_error());
    out = cli::certified_sweep_csv(parameters.value(), axis.value(), range);
  } else {
    texts.try_emplace("aDes", "0");
    const auto parameters = plain_parameters(texts);
    if (!parameters.ok()) return usage_error(parameters.input_error());
    out = cli::sweep_csv(parameters.value(), axis.value(), range);
  }
  if (!out.ok()) return usage_error(out.input_error());
  return print(out.value());
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  // --batch and --example take no options but --certified (--batch only),
  // which may come before or after them.
  std::optional<std::string_view> alone;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (arg == "--example" || arg == "--batch") {
      alone = arg;
      continue;
    }
    if (arg == "--certified") {
      options.certified = true;
      continue;
    }
    if (arg == "--json") {
      options.json = true;
      continue;
    }
    if (arg == "--trajectory") {
      if (i + 1 >= argc) return usage_error("--trajectory expects a file name (- for stdin)");
      if (options.trajectory) return usage_error("--trajectory is given twice; give it once");
      options.trajectory = argv[++i];
      continue;
    }
    if (arg == "--sweep") {
      if (i + 1 >= argc) return usage_error("--sweep expects aDes or v");
      options.sweep = argv[++i];
      continue;
    }
    if (options.sweep_range.count(std::string(arg))) {
      if (i + 1 >= argc) return usage_error(std::string(arg) + " expects a number");
      const auto value = flag_number(arg, argv[++i]);
      if (!value.ok()) return usage_error(value.input_error());
      options.sweep_range[std::string(arg)] = value.value();
      continue;
    }
    std::optional<std::string_view> key;
    for (const auto& name : beyond_box_names()) {
      if (flag_for(name.key) == arg) key = name.key;
    }
    const bool selection = arg.rfind("--actual-", 0) == 0 || arg.rfind("--s-", 0) == 0;
    const bool known_selection = arg == "--actual-j" || arg == "--actual-b" ||
                                 arg == "--actual-d" || arg == "--s-j" || arg == "--s-b" ||
                                 arg == "--s-d";
    if (!key && !(selection && known_selection)) {
      return usage_error("unknown option " + std::string(arg));
    }
    // A selection flag's key is the API's: --actual-j is the model's j, --s-j is sJ.
    std::vector<std::string> keys;
    if (key) {
      keys.emplace_back(*key);
    } else if (arg.rfind("--s-", 0) == 0) {
      keys.push_back(
          {'s', static_cast<char>(std::toupper(static_cast<unsigned char>(arg.back())))});
    } else {
      keys.emplace_back(1, arg.back());
    }
    if (i + 1 >= argc) return usage_error(InputError{std::string(arg) + " expects a number", keys});
    const char* text = argv[++i];
    // A repeat would otherwise silently replace the first value, where
    // --batch refuses a repeated key.
    const auto earlier = key ? options.parameters.find(*key) : options.parameters.end();
    const bool repeated =
        key ? earlier != options.parameters.end() : options.selection.count(std::string(arg)) > 0;
    if (repeated) {
      std::string message(arg);
      message.append(" is given twice");
      if (key)
        message.append(" (").append(earlier->second).append(", then ").append(text).append(")");
      return usage_error(InputError{message.append("; give each option once"), keys});
    }
    if (key) {
      options.parameters[*key] = text;
      continue;
    }
    const auto value = flag_number(arg, text, keys);
    if (!value.ok()) return usage_error(value.input_error());
    options.selection[std::string(arg)] = value.value();
  }
  if (alone) {
    const bool batch = *alone == "--batch";
    if (argc != 2 + (batch && options.certified ? 1 : 0)) {
      std::string message(*alone);
      return usage_error(
          message.append(" takes no other options").append(batch ? " but --certified" : ""));
    }
    if (batch) return written(cli::run_batch(stdin, stdout, options.certified));
    return print(cli::seed_example_output());
  }
  if ((options.trajectory || options.sweep) && beyond_box_given(options.parameters)) {
    return usage_error(
        "--trajectory and --sweep take today's box; the beyond-box options (--fc-min, --fc-max, "
        "--fc-hat, --v-err, --v-measured, --pct-j, --pct-b) go with a single case or --batch");
  }
  if (options.trajectory) return run_trajectory(options);
  if (options.sweep) return run_sweep(options);
  // The case's own errors, not the options', are the --json output then.
  json_errors = options.json;
  if (beyond_box_given(options.parameters)) return run_beyond_box(options);
  return options.certified ? run_certified(options) : run_single(options);
}

#include "cli_options.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "compensim/errors.h"
#include "compensim/file_io.h"
#include "compensim/limits.h"
#include "compensim/presets.h"

namespace compensim::cli {
namespace {

std::uint64_t parse_whole(const std::string& option, const std::string& text, std::uint64_t minimum) {
  char* end = nullptr;
  errno = 0;
  const unsigned long long value = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text[0] == '-' || end != text.c_str() + text.size() || errno == ERANGE ||
      value < minimum)
    throw InputError(option + ": must be a whole number >= " + std::to_string(minimum) + ", got '" + text +
                     "'");
  return value;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, separator)) parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.emplace_back();
  return parts;
}

std::vector<EstimatorKind> parse_estimators(const std::string& text) {
  if (text == "all") return all_estimators();
  std::vector<EstimatorKind> kinds;
  for (const std::string& name : split(text, ',')) {
    const auto kind = estimator_from_string(name);
    if (!kind)
      throw InputError("--estimator: unknown estimator '" + name + "'; use " + estimator_names() + " or all");
    for (EstimatorKind k : kinds)
      if (k == *kind) throw InputError("--estimator: '" + name + "' is named twice");
    kinds.push_back(*kind);
  }
  return kinds;
}

double parse_seconds(const std::string& option, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value) ||
      !(value > 0))
    throw InputError(option + ": must be a number of seconds > 0, got '" + text + "'");
  return value;
}

/// optimize's options (CLI.md, METHOD.md §9); report --optimize takes the budget too.
void check_optimize_options(const CliOptions& o) {
  const bool optimize = o.command == "optimize", report = o.command == "report";
  if (o.report_optimize && !report) throw InputError("--optimize belongs to report");
  const bool budget_allowed = optimize || (report && o.report_optimize);
  if (!budget_allowed && (o.readings || o.duration_s))
    throw InputError(std::string(o.readings ? "--readings" : "--duration") +
                     " belongs to optimize (and report --optimize)");
  if (o.readings && o.duration_s)
    throw InputError("optimize: give one budget, --readings N or --duration S, not both");
  if (optimize && !o.readings && !o.duration_s)
    throw InputError("optimize: a budget is required, --readings N or --duration S");
  if (o.objective != "bound" && o.objective != "mc")
    throw InputError("--objective: must be bound or mc, got '" + o.objective + "'");
  if (optimize && o.estimators_given && o.estimators.size() != 1)
    throw InputError("--estimator: optimize takes one estimator, got " + std::to_string(o.estimators.size()));
}

/// A scenario file, through the shared reader (docs/cli.md, "Input and output files"); "" when
/// nothing is at `path`, so the name is reported as an unknown preset.
std::string read_file(const std::string& path) {
  try {
    return read_text_file(path, kMaxScenarioFileBytes);
  } catch (const FileError& e) {
    if (e.reason() == FileError::Reason::Missing) return {};
    throw InputError(std::string("SCENARIO ") + e.what());
  }
}

}  // namespace

CliOptions parse_command_line(const std::vector<std::string>& args) {
  CliOptions o;
  if (args.empty()) throw InputError("no command given\n" + usage());
  o.command = args[0];
  if (o.command == "--help" || o.command == "-h" || o.command == "help") {
    o.command = "help";
    return o;
  }
  if (o.command != "presets" && o.command != "preset" && o.command != "run" && o.command != "sweep" &&
      o.command != "report" && o.command != "bound" && o.command != "optimize" && o.command != "budget")
    throw InputError(
        "unknown command '" + o.command +
        "'; commands: presets, preset, run, sweep, report, bound, budget, optimize (see --help)");

  std::size_t i = 1;
  const auto value_of = [&](const std::string& option) -> std::string {
    if (i + 1 >= args.size()) throw InputError(option + ": missing value");
    return args[++i];
  };
  std::optional<std::string> param_path, param2_path;
  std::optional<std::vector<double>> values1, values2;
  std::vector<std::string> given;  // the options named, for the per-command checks below
  for (; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.size() > 2 && a.compare(0, 2, "--") == 0) given.push_back(a);
    if (a == "--trials")
      o.trials = parse_whole(a, value_of(a), 1);
    else if (a == "--seed")
      o.seed = parse_whole(a, value_of(a), 0);
    else if (a == "--threads")
      o.threads = static_cast<unsigned>(parse_whole(a, value_of(a), 1));
    else if (a == "--estimator")
      o.estimators = parse_estimators(value_of(a)), o.estimators_given = true;
    else if (a == "--readings")
      o.readings = parse_whole(a, value_of(a), 1);
    else if (a == "--duration")
      o.duration_s = parse_seconds(a, value_of(a));
    else if (a == "--objective")
      o.objective = value_of(a);
    else if (a == "--quantity")
      o.quantity = value_of(a);
    else if (a == "--top")
      o.top = parse_whole(a, value_of(a), 1);
    else if (a == "--optimize")
      o.report_optimize = true;
    else if (a == "--set") {
      const std::string assignment = value_of(a);
      const auto eq = assignment.find('=');
      if (eq == std::string::npos || eq == 0)
        throw InputError("--set: expected PATH=VALUE, got '" + assignment + "'");
      o.overrides.emplace_back(assignment.substr(0, eq), assignment.substr(eq + 1));
    } else if (a == "--json")
      o.json_path = value_of(a);
    else if (a == "--csv")
      o.csv_path = value_of(a);
    else if (a == "--quiet")
      o.quiet = true;
    else if (a == "--allow-large")
      o.allow_large = true;
    else if (a == "--out")
      o.out_dir = value_of(a);
    else if (a == "--budget")
      o.budget = true;
    else if (a == "--figure-size") {
      const std::string size = value_of(a);
      const auto x = size.find('x');
      if (x == std::string::npos)
        throw InputError("--figure-size: expected WIDTHxHEIGHT in pixels, got '" + size + "'");
      o.figure_width_px = static_cast<int>(parse_whole(a, size.substr(0, x), 200));
      o.figure_height_px = static_cast<int>(parse_whole(a, size.substr(x + 1), 150));
      if (o.figure_width_px > 8000 || o.figure_height_px > 8000)
        throw InputError("--figure-size: at most 8000x8000");
    } else if (a == "--param")
      param_path = value_of(a);
    else if (a == "--param2")
      param2_path = value_of(a);
    else if (a == "--values")
      values1 = sweep_values_from_list(a, value_of(a));
    else if (a == "--values2")
      values2 = sweep_values_from_list(a, value_of(a));
    else if (a == "--range")
      values1 = sweep_values_from_range(a, value_of(a));
    else if (a == "--range2")
      values2 = sweep_values_from_range(a, value_of(a));
    else if (!a.empty() && a[0] == '-' && a != "-")
      throw InputError("unknown option '" + a + "' (see --help)");
    else if (o.scenario.empty())
      o.scenario = a;
    else
      throw InputError("unexpected argument '" + a + "'");
  }

  if (o.command == "presets") {
    if (!o.scenario.empty()) throw InputError("presets: takes no argument");
    return o;
  }
  if (o.scenario.empty())
    throw InputError(o.command + ": missing SCENARIO (a preset name or a scenario file)");
  if (o.command == "bound")  // the limit comes from the model: no trials, no estimators, no table
    for (const char* option : {"--csv", "--trials", "--seed", "--threads", "--estimator", "--figure-size"})
      if (std::find(given.begin(), given.end(), option) != given.end())
        throw InputError(std::string(option) + " does not apply to bound, which runs no Monte Carlo");
  if (o.csv_path && *o.csv_path == "-") throw InputError("--csv: needs a file path ('-' is for --json)");
  if (o.command == "optimize" && o.csv_path) throw InputError("--csv: optimize writes --json only");
  if (o.command == "report" && !o.out_dir) throw InputError("report: --out DIR is required");
  if (o.command != "report" && o.out_dir) throw InputError("--out belongs to report");
  check_optimize_options(o);
  if (o.command != "report" && o.budget)
    throw InputError("--budget belongs to report (the command is budget)");
  const bool optional_sweep = o.command == "report" && !param_path && !param2_path && !values1 && !values2;
  if (o.command == "sweep" || (o.command == "report" && !optional_sweep)) {
    if (!param_path) throw InputError(o.command + ": --param PATH is required");
    if (!values1) throw InputError(o.command + ": --values or --range is required for --param");
    o.param = SweepAxis{*param_path, *values1};
    if (param2_path) {
      if (!values2) throw InputError("sweep: --values2 or --range2 is required for --param2");
      o.param2 = SweepAxis{*param2_path, *values2};
    } else if (values2) {
      throw InputError("sweep: --values2/--range2 given without --param2");
    }
  } else if (!optional_sweep && (param_path || param2_path || values1 || values2)) {
    throw InputError(o.command + ": --param/--values/--range belong to sweep and report");
  }
  return o;
}

Scenario resolve_scenario(const CliOptions& o) {
  Scenario scenario;
  if (auto preset = find_preset(o.scenario)) {
    scenario = *preset;
  } else {
    const std::string text = read_file(o.scenario);
    if (text.empty()) {
      std::string names;
      for (const auto& p : preset_list()) names += (names.empty() ? "" : ", ") + p.name;
      throw InputError("SCENARIO " + quote_for_message(o.scenario) +
                       ": no such preset, and no readable scenario file (presets: " + names + ")");
    }
    try {
      scenario = parse_scenario(text);
    } catch (const InputError& e) {
      throw InputError(o.scenario + ": " + e.what());
    }
  }
  for (const auto& [path, value] : o.overrides) {
    try {
      scenario = with_override(scenario, path, value);
    } catch (const InputError& e) {
      throw InputError(std::string("--set ") + e.what());
    }
  }
  if (o.trials) scenario.trials = *o.trials;
  if (o.seed) scenario.seed = *o.seed;
  return scenario;
}

std::string usage() {
  return R"(usage:
  compensim-cli presets                       list built-in presets, one line each
  compensim-cli preset NAME                   print that preset's scenario JSON
  compensim-cli run SCENARIO [options]        one Monte Carlo study
  compensim-cli sweep SCENARIO --param PATH (--values v1,v2,... | --range from:to:step)
                [--param2 PATH (--values2 ... | --range2 ...)] [options]
  compensim-cli report SCENARIO --out DIR [--param ... as sweep] [--budget] [--figure-size WxH] [options]
                                              headless figures, report.html, results.json/.csv
  compensim-cli bound SCENARIO [--set ...] [--json FILE|-]
                                              the accuracy limit (Cramer-Rao bound) of the plan
  compensim-cli budget SCENARIO [options]     error budget: each error source alone, beside the full run
  compensim-cli optimize SCENARIO --readings N | --duration S [--objective bound|mc]
                [--quantity H|Z|a|P|a_m|P_m|field] [--estimator E] [--top K] [options]
                                              the best plans under a budget (default: bound,
                                              field, joint, top 10); report --optimize adds
                                              a best-plans table to the report

SCENARIO is a preset name or a scenario JSON file (schema compensim.scenario/1).
options:
  --trials N          override the scenario's trial count
  --seed S            override the seed
  --threads K         worker threads (default: all cores); results never depend on K
  --estimator E       paper | paper-pm | refined | joint | all, or a comma list (default all)
  --set PATH=VALUE    override a scenario field, e.g. --set errors.magnetometer_uT=0.001
  --json FILE|-       machine-readable result (- = stdout, and nothing else goes there)
  --csv FILE          flat table: one row per (sweep point, estimator, view, quantity)
  --quiet             no progress on stderr
  --allow-large       run a sweep over the size limit (points x trials x readings, docs/cli.md)
exit status: 0 success; 2 rejected input; 1 anything else.
)";
}

}  // namespace compensim::cli

#include "compensim/sweep.h"

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "compensim/angle_grid.h"
#include "compensim/errors.h"
#include "compensim/limits.h"
#include "compensim/text.h"

namespace compensim {
namespace {

std::string point_label(const SweepSpec& spec, double v1, const double* v2) {
  std::ostringstream out;
  out.precision(12);
  out << "sweep point " << spec.first.path << "=" << v1;
  if (v2) out << ", " << spec.second->path << "=" << *v2;
  return out.str();
}

Scenario point_scenario(const Scenario& base, const SweepSpec& spec, double v1, const double* v2) {
  try {
    Scenario s = with_number(base, spec.first.path, v1);
    if (v2) s = with_number(s, spec.second->path, *v2);
    return s;
  } catch (const InputError& e) {
    throw InputError(point_label(spec, v1, v2) + ": " + e.what());
  }
}

double parse_value(const std::string& option, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value))
    throw InputError(option + ": '" + text + "' is not a finite number");
  return value;
}

}  // namespace

std::vector<double> sweep_values_from_list(const std::string& option, const std::string& text) {
  const std::vector<std::string> parts = split(text, ',');
  // docs/limits.md: a list is a sweep axis like a range, with the same most positions.
  if (parts.size() > kMaxGridPositions)
    throw InputError(option + ": " + std::to_string(parts.size()) + " values; at most " +
                     std::to_string(kMaxGridPositions) + " are allowed (docs/limits.md)");
  std::vector<double> values;
  for (const std::string& part : parts) values.push_back(parse_value(option, part));
  return values;
}

std::vector<double> sweep_values_from_range(const std::string& option, const std::string& text) {
  const auto parts = split(text, ':');
  if (parts.size() != 3) throw InputError(option + ": expected from:to:step, got '" + text + "'");
  const double from = parse_value(option, parts[0]), to = parse_value(option, parts[1]),
               step = parse_value(option, parts[2]);
  if (!(step > 0)) throw InputError(option + ": step must be > 0, got " + parts[2]);
  if (from > to) throw InputError(option + ": from (" + parts[0] + ") must be <= to (" + parts[1] + ")");
  // grid_size saturates instead of wrapping, so 0:1e300:1 is refused here, not converted
  // (docs/limits.md).
  if (grid_size(from, to, step) > kMaxGridPositions)
    throw InputError(option + ": more than " + std::to_string(kMaxGridPositions) +
                     " values (docs/limits.md)");
  return grid_values(from, to, step);
}

std::vector<Scenario> sweep_scenarios(const Scenario& base, const SweepSpec& spec) {
  if (spec.first.values.empty()) throw InputError(spec.first.path + ": the sweep has no values");
  if (spec.second && spec.second->values.empty())
    throw InputError(spec.second->path + ": the sweep has no values");
  if (spec.second && spec.second->path == spec.first.path)
    throw InputError(spec.second->path + ": the second sweep parameter repeats the first");
  number_at(base, spec.first.path);  // names an unknown or non-numeric path up front
  if (spec.second) number_at(base, spec.second->path);
  std::vector<Scenario> scenarios;
  for (double v1 : spec.first.values) {
    if (!spec.second) {
      scenarios.push_back(point_scenario(base, spec, v1, nullptr));
      continue;
    }
    for (double v2 : spec.second->values) scenarios.push_back(point_scenario(base, spec, v1, &v2));
  }
  return scenarios;
}

SweepResult run_sweep(const Scenario& base, const SweepSpec& spec, const std::vector<EstimatorKind>& kinds,
                      const RunOptions& options,
                      const std::function<void(std::size_t, const SweepPoint&)>& on_point) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<Scenario> scenarios = sweep_scenarios(base, spec);
  std::vector<std::unique_ptr<PreparedStudy>> prepared;
  std::vector<const PreparedStudy*> studies;
  for (const Scenario& s : scenarios) {
    prepared.push_back(std::make_unique<PreparedStudy>(s, kinds, /*refuse_degenerate=*/false));
    studies.push_back(prepared.back().get());
  }

  SweepResult sweep;
  sweep.spec = spec;
  sweep.base = base;
  sweep.threads = resolve_thread_count(options.threads);
  sweep.points.resize(scenarios.size());
  const std::size_t inner = spec.second ? spec.second->values.size() : 1;
  run_studies(studies, options, [&](std::size_t i, StudyResult&& result) {
    SweepPoint& point = sweep.points[i];
    point.value = spec.first.values[i / inner];
    if (spec.second) point.value2 = spec.second->values[i % inner];
    if (prepared[i]->all_degenerate()) {
      std::string reasons;
      for (std::size_t e = 0; e < kinds.size(); ++e)
        reasons +=
            (e ? "; " : "") + std::string(to_string(kinds[e])) + ": " + prepared[i]->degenerate_reasons()[e];
      point.degenerate = reasons;
    }
    sweep.cancelled = sweep.cancelled || result.cancelled;
    point.result = std::move(result);
    if (on_point) on_point(i, point);
  });
  sweep.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return sweep;
}

}  // namespace compensim

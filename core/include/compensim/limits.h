#pragma once
// Every input limit compensim states, in one table (docs/limits.md). Each limit is checked
// before work starts; the validation, the CLI's --help and the docs all read the value from here.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace compensim {

/// Largest grid accepted, per stage and per sweep axis: beyond it a plan is a typing error, not a
/// study.
inline constexpr std::size_t kMaxGridPositions = 100000;

/// Largest scenario file read: a scenario is a few kilobytes, so anything bigger is not one
/// (docs/cli.md, "Input and output files").
inline constexpr std::size_t kMaxScenarioFileBytes = 4u << 20;
/// Largest sweep accepted without --allow-large: points × trials × readings per trial, the
/// count of simulated readings (docs/cli.md, "Sweeps").
inline constexpr double kMaxSweepReadings = 1e11;

/// One stated limit, for the documentation and --help.
struct LimitInfo {
  const char* name;   ///< what is limited, e.g. "grid positions per stage"
  double value;       ///< the largest (or, for minima, smallest) value accepted
  const char* unit;   ///< unit of `value`, "" for a count
  const char* where;  ///< the input it applies to, e.g. "plan.stageN, --range"
};

/// The table of limits, in the order docs/limits.md lists them.
const std::vector<LimitInfo>& limit_table();

}  // namespace compensim

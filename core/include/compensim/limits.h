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

/// Smallest angular rate accepted, for the carrier (plan.motion.object_rate_deg_s) and for the
/// DFM rate derived from it (× plan.motion.dfm_to_object_rate_ratio): the reading times are
/// angles divided by these rates (METHOD.md §2), and a slower rate, one turn in about 11.4
/// years, is a typing error rather than a plan. It also keeps subnormal rates out.
inline constexpr double kMinRate_deg_s = 1e-6;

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

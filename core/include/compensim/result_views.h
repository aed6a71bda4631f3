// Named access to a study's statistics: the chained view (the whole method) and each stage's
// isolated view, with the quantity names of CLI.md's JSON schema. One map for the JSON and CSV
// writers, the GUI's tables and plots, and the report.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "compensim/monte_carlo.h"

namespace compensim {

enum class ResultView { Chained, Stage1, Stage2, Stage3 };

const char* to_string(ResultView view);  ///< "chained", "stage1", "stage2", "stage3"
std::vector<ResultView> all_views();

/// Quantity names of a view, in schema order. Chained: H Z a P a_m P_m field;
/// stage1: H1 Z1 P_m; stage2: a_m H Z; stage3: a P.
const std::vector<std::string>& view_quantities(ResultView view);

/// Unit of a quantity ("uT" or "" for the dimensionless Poisson parameters and the field error).
const char* quantity_unit(const std::string& quantity);

/// Full statistics of a quantity; nullptr for "field" (a vector error, see error_summary), for
/// an unknown name, and for the isolated views of an estimator without stages.
const QuantityStats* quantity_stats(const EstimatorResult& result, ResultView view,
                                    const std::string& quantity);

/// What every quantity has, "field" included: relative RMS % and its 95 % interval.
struct ErrorSummary {
  double rel_rms_pct, ci95_low_pct, ci95_high_pct;
  std::uint64_t count;
};
std::optional<ErrorSummary> error_summary(const EstimatorResult& result, ResultView view,
                                          const std::string& quantity);

}  // namespace compensim

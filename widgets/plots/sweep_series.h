// From a sweep result to plottable series: relative RMS error against the swept value, one
// series per (estimator, quantity). Pure data, shared by the plot on screen and in the report.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "compensim/result_views.h"
#include "compensim/sweep.h"

namespace compensim::widgets {

struct SeriesPoint {
  double x, rel_rms_pct, ci95_low_pct, ci95_high_pct;
};

struct Series {
  EstimatorKind estimator;
  std::string quantity;
  std::vector<SeriesPoint> points;  ///< in sweep order
  std::vector<double> degenerate_x;  ///< swept values where this estimator's plan was degenerate
};

/// One series per estimator of the sweep and per quantity, over the first `points_ready`
/// points (a running sweep streams in). For a 2-D sweep, the points whose second value is the
/// `value2_index`-th of the second axis. Points with no finite error (degenerate, or every
/// trial failed) are listed in degenerate_x instead of being plotted as numbers.
std::vector<Series> sweep_series(const SweepResult& sweep, ResultView view, const std::vector<std::string>& quantities,
                                 std::size_t points_ready, std::size_t value2_index = 0);

/// The accuracy limit of one quantity against the swept value (docs/accuracy-limit.md).
struct BoundSeries {
  std::string quantity;
  std::vector<std::pair<double, double>> points;  ///< (swept value, bound %), where identifiable
};

/// Whether the bound exists for `quantity`: the unknowns of the model and the field, in any
/// view (in an isolated view it is the limit of the whole method, for reference).
bool has_bound(const std::string& quantity);

/// One bound series per quantity that has one, over the same points as sweep_series.
std::vector<BoundSeries> bound_series(const SweepResult& sweep, const std::vector<std::string>& quantities,
                                      std::size_t points_ready, std::size_t value2_index = 0);

}  // namespace compensim::widgets

// A value range widened to round numbers ("nice" steps 1, 2 or 5 × 10ⁿ), for axes whose ticks
// and labels should be round and should stay put while data stream in: the range changes only
// when a value crosses a step boundary, not with every new point.
#pragma once

#include <optional>
#include <vector>

namespace compensim::widgets {

struct NiceRange {
  double lo, hi;          ///< lo ≤ every value ≤ hi (to 1e-9 of a step), both whole multiples of step
  double step;            ///< 1, 2 or 5 × 10ⁿ
  int intervals() const;  ///< (hi − lo) / step, rounded
  int decimals() const;  ///< decimals that print every multiple of step exactly: 0.1 → 1, 0.0005 → 4, 20 → 0
};

/// The smallest range of whole steps holding [lo, hi], with the step the smallest of 1, 2, 5 × 10ⁿ
/// that keeps it to at most `max_intervals` steps. A single value v gets v ± one step of about
/// |v|/10 (± 1 for v = 0). lo ≤ hi, both finite.
NiceRange nice_range(double lo, double hi, int max_intervals = 10);

/// The smallest 1, 2 or 5 × 10ⁿ that is ≥ x (x > 0).
double nice_ceiling(double x);

/// docs/cli.md, "Report figures": a few points far above the rest (ill-conditioned
/// plans) would squeeze every other curve into the bottom of the plot. With at least 4 positive
/// values and the largest over kOutlierFactor times the upper quartile q, the axis is cut at
/// nice_ceiling(1.5 × the largest value within kOutlierFactor · q); nullopt when nothing needs it.
inline constexpr double kOutlierFactor = 20.0;
std::optional<double> outlier_clip(std::vector<double> values);

/// Whether swept values span decades enough for a logarithmic axis: all positive, the largest
/// at least 50 times the smallest (the plot, the 3-D view and the report share the rule).
bool spans_decades(const std::vector<double>& values);

/// Labelled ticks of a log axis over [lo, hi] (0 < lo < hi): 1, 2 and 5 × 10ⁿ when the axis
/// spans at most three decades, so that it is labelled between the decades; only the decades
/// beyond that (docs/cli.md, "Report figures").
std::vector<double> log_axis_ticks(double lo, double hi);

}  // namespace compensim::widgets

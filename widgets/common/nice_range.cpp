#include "common/nice_range.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace compensim::widgets {
namespace {

/// m × 10ⁿ with m ∈ {1, 2, 5}, as exact as a double allows: for n < 0 divided by 10⁻ⁿ (exact),
/// so that 3 steps of 0.1 are the double 0.3 itself, not 0.30000000000000004.
struct Step {
  double mantissa;
  int exponent;
  double times(double k) const {
    return exponent >= 0 ? k * mantissa * std::pow(10.0, exponent) : k * mantissa / std::pow(10.0, -exponent);
  }
};

/// The smallest m × 10ⁿ, m ∈ {1, 2, 5}, that is ≥ x (x > 0).
Step nice_step_at_least(double x) {
  int exponent = static_cast<int>(std::floor(std::log10(x)));
  for (;;) {
    for (double m : {1.0, 2.0, 5.0}) {
      const Step step{m, exponent};
      if (step.times(1) >= x * (1 - 1e-12)) return step;
    }
    ++exponent;
  }
}

}  // namespace

int NiceRange::intervals() const {
  return static_cast<int>(std::lround((hi - lo) / step));
}

int NiceRange::decimals() const {
  return std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
}

NiceRange nice_range(double lo, double hi, int max_intervals) {
  if (!(hi > lo)) {
    const Step step = lo != 0 ? nice_step_at_least(std::abs(lo) / 10) : Step{1, 0};
    const double k = std::round(lo / step.times(1));
    return {step.times(k - 1), step.times(k + 1), step.times(1)};
  }
  // Steps from span / max_intervals upwards: whole-step rounding can add one interval at each
  // end, so take the next step when it does not fit.
  for (Step step = nice_step_at_least((hi - lo) / max_intervals);;
       step = nice_step_at_least(step.times(1.5))) {
    // A tolerance of 1e-9 steps keeps 0.3 / 0.1 = 2.9999999999999996 from becoming 2 steps.
    const double k_lo = std::floor(lo / step.times(1) + 1e-9);
    const double k_hi = std::ceil(hi / step.times(1) - 1e-9);
    if (k_hi - k_lo <= max_intervals) return {step.times(k_lo), step.times(k_hi), step.times(1)};
  }
}

bool spans_decades(const std::vector<double>& values) {
  if (values.empty()) return false;
  const auto [smallest, largest] = std::minmax_element(values.begin(), values.end());
  return *smallest > 0 && *largest >= 50 * *smallest;
}

double nice_ceiling(double x) {
  return nice_step_at_least(x).times(1);
}

std::optional<double> outlier_clip(std::vector<double> values) {
  values.erase(
      std::remove_if(values.begin(), values.end(), [](double v) { return !(v > 0) || !std::isfinite(v); }),
      values.end());
  if (values.size() < 4) return std::nullopt;
  std::sort(values.begin(), values.end());
  const double upper_quartile = values[(3 * (values.size() - 1)) / 4];
  const double limit = kOutlierFactor * upper_quartile;
  if (values.back() <= limit) return std::nullopt;
  const double kept = *std::prev(std::upper_bound(values.begin(), values.end(), limit));
  return nice_ceiling(1.5 * kept);
}

std::vector<double> log_axis_ticks(double lo, double hi) {
  std::vector<double> ticks;
  if (!(lo > 0) || !(hi > lo)) return ticks;
  const bool between_decades = hi / lo <= 1000 * (1 + 1e-9);
  for (int exponent = static_cast<int>(std::floor(std::log10(lo))); exponent <= std::ceil(std::log10(hi));
       ++exponent)
    for (double m : {1.0, 2.0, 5.0}) {
      const double tick = Step{m, exponent}.times(1);
      if ((m == 1.0 || between_decades) && tick >= lo * (1 - 1e-9) && tick <= hi * (1 + 1e-9))
        ticks.push_back(tick);
    }
  return ticks;
}

}  // namespace compensim::widgets

#include "compensim/angle_grid.h"

#include <cmath>

namespace compensim {

// METHOD.md §2: inclusive within 1e-9 of a step.
std::size_t grid_size(double from, double to, double step) {
  const double steps = (to - from) / step;
  return static_cast<std::size_t>(std::floor(steps + 1e-9)) + 1;
}

std::vector<double> grid_values(double from, double to, double step) {
  const std::size_t n = grid_size(from, to, step);
  std::vector<double> values(n);
  // Multiplying rather than accumulating keeps 0..360/0.2 free of drift.
  for (std::size_t i = 0; i < n; ++i) values[i] = from + static_cast<double>(i) * step;
  return values;
}

}  // namespace compensim

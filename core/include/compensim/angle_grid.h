// Inclusive measurement grids (METHOD.md §2): from, from+step, … up to `to`, where `to` counts
// as reached when it lies within 1e-9 of a step of the last point. `0..360 step 60` therefore
// has 7 positions (360 repeats 0 as another reading).
#pragma once

#include <cstddef>
#include <vector>

namespace compensim {

/// Number of positions of the inclusive grid; requires step > 0 and from <= to.
std::size_t grid_size(double from, double to, double step);

/// The grid's values, in the units given (the core passes degrees here and converts after).
std::vector<double> grid_values(double from, double to, double step);

}  // namespace compensim

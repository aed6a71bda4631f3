// Human-readable results for the terminal; files are written by compensim/file_io.h.
#pragma once

#include <ostream>
#include <string>

#include "compensim/monte_carlo.h"
#include "compensim/sweep.h"

namespace compensim::cli {

/// Human-readable tables for the terminal.
void print_run_summary(std::ostream& out, const StudyResult& result);
void print_sweep_summary(std::ostream& out, const SweepResult& result);

/// The sweep's table printed point by point as the points finish (docs/cli.md, "Sweeps"): the
/// heading at construction, a point's rows per add(), the elapsed time by finish().
class SweepTable {
 public:
  SweepTable(std::ostream& out, const Scenario& base, const SweepSpec& spec);
  void add(const SweepPoint& point);
  void finish(double elapsed_s);

 private:
  std::ostream& out_;
  std::size_t points_ = 0;
  /// Each parameter column is as wide as its name plus a space, at least 12, so that two long
  /// names never run together and the values stay under their names.
  int first_width_ = 12, second_width_ = 12;
};
/// `bound`: the accuracy limit of every quantity (docs/accuracy-limit.md).
void print_bound(std::ostream& out, const Scenario& scenario, const AccuracyBound& bound);

}  // namespace compensim::cli

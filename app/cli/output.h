// Writing results: atomically to files (write, then rename), or to stdout.
#pragma once

#include <ostream>
#include <string>

#include "compensim/monte_carlo.h"
#include "compensim/sweep.h"

namespace compensim::cli {

/// Writes `content` to `path` through a temporary file in the same folder and a rename, so a
/// reader never sees half a file. Throws std::runtime_error naming the path on failure.
void write_file_atomically(const std::string& path, const std::string& content);

/// Human-readable tables for the terminal.
void print_run_summary(std::ostream& out, const StudyResult& result);
void print_sweep_summary(std::ostream& out, const SweepResult& result);
/// `bound`: the accuracy limit of every quantity (docs/accuracy-limit.md).
void print_bound(std::ostream& out, const Scenario& scenario, const AccuracyBound& bound);

}  // namespace compensim::cli

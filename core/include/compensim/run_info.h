// What every study's result says first (docs/cli.md, "Results"): its schema, the scenario,
// the trials run, the seed, the threads, the time it took and whether it was cancelled. The run
// and budget documents and the CLI's text headings are written from it, in one place.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "compensim/scenario.h"

namespace compensim {

struct RunInfo {
  const char* schema;        ///< "compensim.run/1", "compensim.budget/1"
  const Scenario& scenario;  ///< resolved: its seed, and the trials asked for
  std::uint64_t trials_done;
  unsigned threads;
  double elapsed_s;
  bool cancelled;
};

/// The header of a result that has them (StudyResult, ErrorBudget).
template <class Result>
RunInfo run_info(const char* schema, const Result& result) {
  return {schema, result.scenario, result.trials_done, result.threads, result.elapsed_s, result.cancelled};
}

/// The document's first keys, in schema order: schema, scenario, trials, seed, threads,
/// elapsed_s, and for a cancelled run cancelled and trials_requested.
nlohmann::ordered_json run_info_document(const RunInfo& info);

/// The terminal's heading after the scenario's name: "200 trials, seed 1, 2 thread(s), 0.0225 s",
/// `counted` naming what the trials are ("trials", "trials per source"), and for a cancelled
/// run " (cancelled: 120 of 200 trials)".
std::string run_info_text(const RunInfo& info, const std::string& counted);

}  // namespace compensim

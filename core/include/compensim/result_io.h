// Machine-readable results (CLI.md): JSON schemas "compensim.run/1" and "compensim.sweep/1",
// and the flat CSV table (one row per sweep point × estimator × view × quantity).
#pragma once

#include <ostream>

#include <nlohmann/json.hpp>

#include "compensim/monte_carlo.h"
#include "compensim/sweep.h"

namespace compensim {

/// The scenario document of METHOD.md §6, every key written, in schema order.
nlohmann::ordered_json scenario_document(const Scenario& scenario);

/// CLI.md "bound": {"kind", per quantity {"sd", "rel_pct"}, "field": {"rel_pct"}}, or
/// {"unidentifiable": why}.
nlohmann::ordered_json bound_document(const AccuracyBound& bound);
/// The sentence every output gives when AccuracyBound::linearisation_doubtful().
std::string linearisation_warning();
nlohmann::ordered_json run_document(const StudyResult& result);
nlohmann::ordered_json sweep_document(const SweepResult& result);

void write_run_csv(std::ostream& out, const StudyResult& result);
void write_sweep_csv(std::ostream& out, const SweepResult& result);

}  // namespace compensim

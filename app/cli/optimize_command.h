// compensim-cli optimize (CLI.md; METHOD.md §9): the best plans under a budget.
#pragma once

#include <ostream>

#include "cli_options.h"
#include "compensim/plan_search.h"

namespace compensim::cli {

/// The search the options ask for; `report --optimize` without a budget takes the scenario's own
/// plan's (its readings on a still carrier, its duration on a ship). Throws InputError.
PlanSearchSpec search_spec(const CliOptions& options, const Scenario& scenario);

int optimize_command(const CliOptions& options, std::ostream& out);

/// The ranked table: rank, objective %, readings, duration s, MC re-check %, the plan in short
/// form, then the scenario's own plan's rank and value.
void print_optimize_summary(std::ostream& out, const PlanSearchResult& result);

}  // namespace compensim::cli

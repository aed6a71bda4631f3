// The error budget as JSON (CLI.md, schema "compensim.budget/1"), extended compatibly: the
// isolated stages under "isolated" per estimator, the bound's budget by source.
#pragma once

#include <nlohmann/json.hpp>

#include "compensim/error_budget.h"

namespace compensim {

nlohmann::ordered_json budget_document(const ErrorBudget& budget);

/// Why `motion` has no term in the bound's budget, in the words the outputs use.
inline constexpr const char* kMotionHasNoBoundTerm =
    "the bound assumes the estimator's model is exact, so it has no model error from motion";

}  // namespace compensim

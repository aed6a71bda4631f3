#include "plan_search/plan_refiner.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <nlopt.hpp>

namespace compensim::search {
namespace {

/// What NLopt sees for an unusable point: worse than any plan, finite so BOBYQA's model stays
/// defined (NaN would stop it).
constexpr double kUnusablePenalty = 1e6;

struct CallContext {
  const PlanSpace* space;
  const PlanStructure* structure;
  const std::function<double(const Scenario&)>* objective;
  const std::atomic<bool>* cancel;
  nlopt::opt* opt;
  PlanRefiner::Outcome* outcome;
};

double nlopt_objective(const std::vector<double>& x, std::vector<double>& /*gradient*/, void* data) {
  auto& c = *static_cast<CallContext*>(data);
  if (c.cancel && c.cancel->load(std::memory_order_relaxed)) {
    c.opt->force_stop();
    return kUnusablePenalty;
  }
  const ContinuousPlan plan = c.space->from_vector(*c.structure, x);
  const Scenario scenario = c.space->scenario_of(*c.structure, plan);
  ++c.outcome->calls;
  const double value =
      c.space->within_budget(scenario) ? (*c.objective)(scenario) : std::numeric_limits<double>::quiet_NaN();
  if (!std::isfinite(value)) return kUnusablePenalty;
  if (!(value >= c.outcome->value_pct)) {  // also true while value_pct is still NaN
    c.outcome->value_pct = value;
    c.outcome->best = plan;
  }
  return value;
}

}  // namespace

PlanRefiner::PlanRefiner(const PlanSpace& space, std::function<double(const Scenario&)> objective,
                         const std::atomic<bool>* cancel)
    : space_(space), objective_(std::move(objective)), cancel_(cancel) {}

PlanRefiner::Outcome PlanRefiner::refine(const PlanStructure& structure,
                                         const std::vector<ContinuousPlan>& starts) const {
  Outcome outcome{{}, std::numeric_limits<double>::quiet_NaN(), 0};
  const auto box = space_.bounds(structure);
  if (!box) return outcome;
  const auto& [lower, upper] = *box;
  for (const ContinuousPlan& start : starts) {
    if (cancel_ && cancel_->load(std::memory_order_relaxed)) break;
    nlopt::opt opt(nlopt::LN_BOBYQA, static_cast<unsigned>(space_.dimension()));
    opt.set_lower_bounds(lower);
    opt.set_upper_bounds(upper);
    CallContext context{&space_, &structure, &objective_, cancel_, &opt, &outcome};
    opt.set_min_objective(nlopt_objective, &context);
    opt.set_maxeval(kMaxEvaluationsPerStart);
    // Angles to 0.01° and the bound to 1e-6 relative: far below what an instrument can set or
    // the Monte Carlo re-check can resolve.
    opt.set_xtol_abs(0.01);
    opt.set_ftol_rel(1e-6);
    std::vector<double> x = space_.to_vector(structure, start);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], lower[i], upper[i]);
    std::vector<double> steps = space_.initial_steps();
    for (std::size_t i = 0; i < steps.size(); ++i)
      steps[i] = std::min(steps[i], 0.25 * (upper[i] - lower[i]));
    opt.set_initial_step(steps);
    double value = 0;
    try {
      opt.optimize(x, value);
    } catch (const std::exception&) {
      // A forced stop (cancel), round-off or a failed start: the best point is already kept.
    }
  }
  return outcome;
}

}  // namespace compensim::search

#include "common/search_options.h"

namespace compensim::cli {

PlanSearchSpec search_spec(const CliOptions& o, const Scenario& scenario) {
  PlanSearchSpec spec;
  if (o.readings)
    spec.budget.readings = *o.readings;
  else if (o.duration_s)
    spec.budget.duration_s = *o.duration_s;
  else if (scenario.object == ObjectKind::Large)
    spec.budget.duration_s = plan_duration_s(scenario);
  else
    spec.budget.readings = plan_readings(scenario);
  spec.objective = o.objective == "mc" ? SearchObjective::MonteCarlo : SearchObjective::Bound;
  spec.quantity = o.quantity;
  if (o.estimators_given) spec.estimator = o.estimators.front();
  spec.top = o.top;
  validate_search(scenario, spec);
  return spec;
}

}  // namespace compensim::cli

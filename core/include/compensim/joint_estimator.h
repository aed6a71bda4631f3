// The `joint` estimator (docs/estimators.md; METHOD.md §7).
#pragma once

#include <memory>

#include "compensim/estimator.h"

namespace compensim {

/// When the iteration stops (METHOD.md §7): a relative step below the tolerance converges;
/// reaching the iteration limit first is a failed trial.
struct JointSettings {
  double relative_step_tolerance = 1e-10;
  int max_iterations = 30;
};

/// Maximum likelihood of θ from all readings at once, the angle errors marginalised at the
/// linearisation, iterated from the `refined` estimate. Throws DegeneratePlanError (naming
/// `joint`) when refined cannot start it or the plan cannot identify θ.
std::unique_ptr<Estimator> make_joint_estimator(const Scenario& scenario, const NominalPlan& plan,
                                                const JointSettings& settings = {});

}  // namespace compensim

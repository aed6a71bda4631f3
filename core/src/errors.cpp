#include "compensim/errors.h"

namespace compensim {

std::string stage_label(int stage) {
  return stage == 0 ? "all stages" : "stage " + std::to_string(stage);
}

DegeneratePlanError::DegeneratePlanError(std::string estimator, int stage, std::string reason)
    : InputError("degenerate plan: " + stage_label(stage) + ", estimator " + estimator + ": " + reason),
      estimator_(std::move(estimator)),
      stage_(stage),
      reason_(std::move(reason)) {}

}  // namespace compensim

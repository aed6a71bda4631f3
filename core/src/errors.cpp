#include "compensim/errors.h"

namespace compensim {

DegeneratePlanError::DegeneratePlanError(std::string estimator, int stage, std::string reason)
    : InputError("degenerate plan: stage " + std::to_string(stage) + ", estimator " + estimator +
                 ": " + reason),
      estimator_(std::move(estimator)),
      stage_(stage),
      reason_(std::move(reason)) {}

}  // namespace compensim

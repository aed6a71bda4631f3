// Error types the core throws. InputError means "the user's input is wrong" (the CLI exits 2);
// anything else is a failure of the program (exit 1).
#pragma once

#include <stdexcept>
#include <string>

namespace compensim {

/// Rejected input: a bad scenario value, an unknown key, a bad override or option.
/// The message names the key path and the rule, e.g.
/// "plan.stage1.alpha_step_deg: must be > 0, got 0".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A data file the program ships cannot be found or read (the Earth-field model,
/// docs/earth-field.md): a fault of the installation, not of the input, so the CLI exits 1.
/// The message names the file and what is wrong with it, never a library's own text.
class DataFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "stage 2", or "all stages" for 0 (an estimator that solves every stage at once).
std::string stage_label(int stage);

/// A plan whose noise-free design matrix is rank-deficient for an estimator (docs/estimators.md §1);
/// `stage` 0 means the whole plan at once.
class DegeneratePlanError : public InputError {
 public:
  DegeneratePlanError(std::string estimator, int stage, std::string reason);
  const std::string& estimator() const { return estimator_; }
  int stage() const { return stage_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string estimator_;
  int stage_;
  std::string reason_;
};

}  // namespace compensim

// The magnetometer simulator: METHOD.md §1's corrected model evaluated at the true angles,
// with instrument errors drawn exactly as §1 prescribes.
#pragma once

#include <cstdint>
#include <vector>

#include "compensim/nominal_plan.h"
#include "compensim/scenario.h"

namespace compensim {

/// One trial's magnetometer outputs, µT, index-aligned with NominalPlan's readings.
/// Buffers are reused from trial to trial (no allocation per trial).
struct TrialReadings {
  std::vector<double> stage1_uT;
  std::vector<double> stage2_off_uT;
  std::vector<double> stage2_on_uT;
  std::vector<double> stage3_uT;

  /// The simulator's working space: one stage's drawn errors, kept here so that a worker's
  /// buffers serve every trial it runs.
  struct Draws {
    std::vector<double> gyro_rad, dfm_rad, magnetometer_uT, magnetometer_on_uT;
  } draws;
};

/// The errors behind one output, for tests and diagnostics: truth = nominal + deviation.
struct OutputErrors {
  double gyro_rad;         ///< ΔG of the carrier attitude the output was taken at
  double dfm_rad;          ///< ΔA of the DFM position
  double magnetometer_uT;  ///< ΔT of this output
};
struct DrawnErrors {
  std::vector<OutputErrors> stage1, stage2_off, stage2_on, stage3;
  double magnetometer_bias_uT = 0;  ///< the trial's constant magnetometer bias, in every output
};

/// METHOD.md §1 (paper eqs. 2, 5, 10, 13 corrected): the magnetometer output at true carrier
/// angle j and true DFM angle α, with the reference source off (false) or on (true); no ΔT.
/// Plain trig: the reference the fast path is tested against.
double model_output_uT(const Truth& truth, double reference_field_uT, double j_rad, double alpha_rad,
                       bool source_on);

class Simulator {
 public:
  explicit Simulator(const Scenario& scenario);

  const Scenario& scenario() const { return scenario_; }
  const NominalPlan& plan() const { return plan_; }

  /// Fills `out` with trial `trial_index`'s outputs; its errors come from the stream
  /// (scenario.seed, trial_index) only. When `record` is given, every draw is stored there.
  void simulate(std::uint64_t trial_index, TrialReadings& out, DrawnErrors* record = nullptr) const;

 private:
  template <ErrorDistribution D>
  void simulate_with(std::uint64_t trial_index, TrialReadings& out, DrawnErrors* record) const;

  /// The nominal trig of one stage's readings, one array per function, so the output loops
  /// below run over contiguous data (and vectorise).
  struct StageTrig {
    std::vector<double> cos_j, sin_j, cos_alpha, sin_alpha;
    explicit StageTrig(const std::vector<NominalReading>& readings);
    std::size_t size() const { return cos_j.size(); }
  };

  Scenario scenario_;
  NominalPlan plan_;
  // Model coefficients of METHOD.md §1, expanded once.
  double k_H_, k_Z_;  // (1+a)H, (1+a)Z
  double m_H_, m_Z_;  // a_m H, a_m Z
  double source_uT_;  // (1+a_m) X_s
  double gyro_rad_;   // ΔG width in radians
  StageTrig stage1_, stage2_, stage3_;
  // Whether every ΔA / ΔG draw is within the four-term sine–cosine series (a uniform width
  // ≤ kTinyAngleSeriesLimit_rad): the output loops then need no branch per reading.
  bool tiny_dfm_, tiny_gyro_;
};

}  // namespace compensim

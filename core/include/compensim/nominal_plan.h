// The measurement plan as the instruments report it: nominal carrier and DFM angles of every
// reading (METHOD.md §2), with their trig precomputed once per plan. Estimators see only this
// and the magnetometer outputs; the simulator adds the true deviations.
#pragma once

#include <cstdint>
#include <vector>

#include "compensim/scenario.h"

namespace compensim {

/// One reading instant as the instruments report it.
struct NominalReading {
  double time_s;     ///< reading time from the start of stage 1 (docs/error-processes.md#reading-times)
  double j_rad;      ///< nominal carrier angle ĵ in the meridian plane
  double alpha_rad;  ///< nominal DFM angle α̂ relative to the carrier
  double cos_j, sin_j, cos_alpha, sin_alpha;
  std::uint32_t instant = 0;  ///< index of time_s among NominalPlan::instants_s()
};

/// Nominal angles of one scenario's three stages.
class NominalPlan {
 public:
  explicit NominalPlan(const Scenario& scenario);

  /// True for a large object: the carrier moves during stages 1-2, one attitude per reading.
  bool moving_carrier() const { return moving_carrier_; }
  /// Stage 1: one magnetometer output per DFM position.
  const std::vector<NominalReading>& stage1() const { return stage1_; }
  /// Stage 2: one position per entry, each read with the source off and on at the same instant.
  const std::vector<NominalReading>& stage2() const { return stage2_; }
  /// Stage 3: one carrier attitude per entry, the DFM parked.
  const std::vector<NominalReading>& stage3() const { return stage3_; }
  /// The distinct reading times of all stages, ascending: the instants a time-correlated error
  /// is evaluated at (readings at one instant share its value).
  const std::vector<double>& instants_s() const { return instants_s_; }

 private:
  void number_instants();

  bool moving_carrier_;
  std::vector<NominalReading> stage1_, stage2_, stage3_;
  std::vector<double> instants_s_;
};

}  // namespace compensim

#include "compensim/nominal_plan.h"

#include <algorithm>
#include <cmath>

#include "compensim/angle_grid.h"
#include "compensim/units.h"

namespace compensim {
namespace {

NominalReading reading(double time_s, double j_deg, double alpha_deg) {
  const double j = deg_to_rad(j_deg), alpha = deg_to_rad(alpha_deg);
  return {time_s, j, alpha, std::cos(j), std::sin(j), std::cos(alpha), std::sin(alpha)};
}

/// METHOD.md §2: the large object's nominal carrier angle at time t.
double carrier_angle_deg(const Scenario& s, double time_s) {
  const Motion& m = s.plan.motion;
  const double j0_deg = s.plan.stage1.object_angle_deg;
  if (m.profile == MotionProfile::Ramp) return j0_deg + m.object_rate_deg_s * time_s;
  return j0_deg + m.roll_amplitude_deg * std::sin(2.0 * kPi * time_s / m.roll_period_s);
}

/// The DFM's turn from one angle forward to the next, mod 360° (METHOD.md §2's turn between
/// stages), degrees in [0, 360).
double forward_turn_deg(double from_deg, double to_deg) {
  return std::fmod(std::fmod(to_deg - from_deg, 360.0) + 360.0, 360.0);
}

}  // namespace

NominalPlan::NominalPlan(const Scenario& s) : moving_carrier_(s.object == ObjectKind::Large) {
  const auto& p = s.plan;
  const auto alpha1 = grid_values(p.stage1.alpha_from_deg, p.stage1.alpha_to_deg, p.stage1.alpha_step_deg);
  const auto alpha2 = grid_values(p.stage2.alpha_from_deg, p.stage2.alpha_to_deg, p.stage2.alpha_step_deg);
  const auto j3 = grid_values(p.stage3.j_from_deg, p.stage3.j_to_deg, p.stage3.j_step_deg);

  if (!moving_carrier_) {
    // docs/error-processes.md#reading-times: the DFM turns at the timing's rate (forward, mod
    // 360° between stages, as on a ship), and every turn is followed by the settle time.
    const Timing& timing = p.timing;
    double t = timing.settle_s;  // the DFM starts at stage 1's first angle; it settles, then reads
    for (std::size_t i = 0; i < alpha1.size(); ++i) {
      if (i > 0) t += (alpha1[i] - alpha1[i - 1]) / timing.dfm_rate_deg_s + timing.settle_s;
      stage1_.push_back(reading(t, p.stage1.object_angle_deg, alpha1[i]));
    }
    t += forward_turn_deg(alpha1.back(), alpha2.front()) / timing.dfm_rate_deg_s + timing.settle_s;
    for (std::size_t i = 0; i < alpha2.size(); ++i) {
      if (i > 0) t += (alpha2[i] - alpha2[i - 1]) / timing.dfm_rate_deg_s + timing.settle_s;
      stage2_.push_back(reading(t, p.stage1.object_angle_deg, alpha2[i]));
    }
    // Stage 3: the DFM turns on to its park angle, then the carrier from j to the first
    // attitude and on through the others, settling before each reading.
    t += forward_turn_deg(alpha2.back(), p.stage3.dfm_park_deg) / timing.dfm_rate_deg_s +
         std::fabs(j3.front() - p.stage1.object_angle_deg) / timing.carrier_turn_rate_deg_s;
    for (std::size_t k = 0; k < j3.size(); ++k) {
      t += (k > 0 ? (j3[k] - j3[k - 1]) / timing.carrier_turn_rate_deg_s : 0.0) + timing.settle_s;
      stage3_.push_back(reading(t, j3[k], p.stage3.dfm_park_deg));
    }
  } else {
    // METHOD.md §2: t_i = (α_i − α_from)/Ω, Ω = ratio·ω. Stage 2 continues after stage 1: the
    // DFM keeps turning at Ω from stage 1's last angle forward to stage 2's first (mod 360°).
    const double dfm_rate_deg_s = p.motion.dfm_to_object_rate_ratio * p.motion.object_rate_deg_s;
    for (double a : alpha1) {
      const double t = (a - p.stage1.alpha_from_deg) / dfm_rate_deg_s;
      stage1_.push_back(reading(t, carrier_angle_deg(s, t), a));
    }
    const double turn_deg =
        std::fmod(std::fmod(p.stage2.alpha_from_deg - alpha1.back(), 360.0) + 360.0, 360.0);
    const double stage2_start_s = stage1_.back().time_s + turn_deg / dfm_rate_deg_s;
    for (double a : alpha2) {
      const double t = stage2_start_s + (a - p.stage2.alpha_from_deg) / dfm_rate_deg_s;
      stage2_.push_back(reading(t, carrier_angle_deg(s, t), a));
    }
    // Stage 3 readings are taken at the grid's attitudes, the DFM parked (METHOD.md §2), as the
    // carrier passes them at its rate ω from stage 2's end (the duration plan_duration_s counts).
    const double stage3_start_s = stage2_.back().time_s;
    for (double j : j3)
      stage3_.push_back(reading(stage3_start_s + (j - p.stage3.j_from_deg) / p.motion.object_rate_deg_s, j,
                                p.stage3.dfm_park_deg));
  }
  number_instants();
}

void NominalPlan::number_instants() {
  for (const auto* stage : {&stage1_, &stage2_, &stage3_})
    for (const NominalReading& r : *stage) instants_s_.push_back(r.time_s);
  std::sort(instants_s_.begin(), instants_s_.end());
  instants_s_.erase(std::unique(instants_s_.begin(), instants_s_.end()), instants_s_.end());
  for (auto* stage : {&stage1_, &stage2_, &stage3_})
    for (NominalReading& r : *stage)
      r.instant = static_cast<std::uint32_t>(
          std::lower_bound(instants_s_.begin(), instants_s_.end(), r.time_s) - instants_s_.begin());
}

}  // namespace compensim

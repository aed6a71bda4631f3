#include "compensim/nominal_plan.h"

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

}  // namespace

NominalPlan::NominalPlan(const Scenario& s) : moving_carrier_(s.object == ObjectKind::Large) {
  const auto& p = s.plan;
  const auto alpha1 = grid_values(p.stage1.alpha_from_deg, p.stage1.alpha_to_deg, p.stage1.alpha_step_deg);
  const auto alpha2 = grid_values(p.stage2.alpha_from_deg, p.stage2.alpha_to_deg, p.stage2.alpha_step_deg);
  const auto j3 = grid_values(p.stage3.j_from_deg, p.stage3.j_to_deg, p.stage3.j_step_deg);

  if (!moving_carrier_) {
    for (double a : alpha1) stage1_.push_back(reading(0.0, p.stage1.object_angle_deg, a));
    for (double a : alpha2) stage2_.push_back(reading(0.0, p.stage1.object_angle_deg, a));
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
  }
  // Stage 3 readings are taken at the grid's attitudes, the DFM parked (METHOD.md §2).
  const double stage3_start_s = stage2_.back().time_s;
  for (double j : j3) stage3_.push_back(reading(stage3_start_s, j, p.stage3.dfm_park_deg));
}

}  // namespace compensim

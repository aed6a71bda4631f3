// METHOD.md §5, the presets table.
#include "compensim/presets.h"

namespace compensim {
namespace {

Scenario small_object(const char* name, double magnetometer_uT) {
  Scenario s;  // defaults are the small-object paper plan (METHOD.md §5, §6)
  s.name = name;
  s.object = ObjectKind::Small;
  s.errors.magnetometer_uT = magnetometer_uT;
  return s;
}

Scenario large_object(const char* name, double magnetometer_uT) {
  Scenario s;
  s.name = name;
  s.object = ObjectKind::Large;
  s.errors.magnetometer_uT = magnetometer_uT;
  s.errors.gyro_deg = 0.1;             // paper §3.2: ΔG = ±0.1°
  s.plan.stage1.object_angle_deg = 0;  // METHOD.md §5: 0° for the large object
  s.plan.stage3.j_from_deg = -10;      // paper §3.2: −10..10° step 0.2°
  s.plan.stage3.j_to_deg = 10;
  s.plan.stage3.j_step_deg = 0.2;
  s.plan.motion.profile = MotionProfile::Ramp;  // paper: ω = 1°/s, ratio 100
  s.plan.motion.object_rate_deg_s = 1;
  s.plan.motion.dfm_to_object_rate_ratio = 100;
  return s;
}

struct Preset {
  PresetInfo info;
  Scenario scenario;
};

std::vector<Preset> presets() {
  Scenario ideal = small_object("ideal", 0);
  ideal.errors.dfm_angle_rad = 0;
  ideal.errors.gyro_deg = 0;
  return {
      {{"small-object-paper", "small object (UAV), paper section 3.1: dT 0.005 uT, dA 3e-3 rad, dG 0.5 deg"},
       small_object("small-object-paper", 0.005)},
      {{"small-object-conclusion", "small object, paper conclusions: dT 0.001 uT, dA 3e-3 rad, dG 0.5 deg"},
       small_object("small-object-conclusion", 0.001)},
      {{"large-object-paper",
        "large object (ship), paper section 3.2: ramp 1 deg/s, DFM 100x, dT 0.005 uT, dG 0.1 deg"},
       large_object("large-object-paper", 0.005)},
      {{"large-object-conclusion", "large object, paper conclusions: dT 0.001 uT, dG 0.1 deg"},
       large_object("large-object-conclusion", 0.001)},
      {{"ideal", "small object with no instrument errors: every estimator must recover the truth"}, ideal},
  };
}

}  // namespace

std::vector<PresetInfo> preset_list() {
  std::vector<PresetInfo> list;
  for (const auto& p : presets()) list.push_back(p.info);
  return list;
}

std::optional<Scenario> find_preset(std::string_view name) {
  for (auto& p : presets())
    if (p.info.name == name) return p.scenario;
  return std::nullopt;
}

}  // namespace compensim

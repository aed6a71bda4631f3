// Scenario JSON reading, writing and validation (METHOD.md §6).
#include "compensim/scenario.h"

#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "compensim/angle_grid.h"
#include "compensim/errors.h"
#include "compensim/result_io.h"

namespace compensim {
namespace {

using json = nlohmann::ordered_json;  // keeps the schema's key order in written files

std::string format_number(double value) {
  std::ostringstream out;
  out.precision(12);
  out << value;
  return out.str();
}

std::string type_name(const json& value) {
  if (value.is_number()) return "number " + value.dump();
  if (value.is_string()) return "string " + value.dump();
  return std::string(value.type_name());
}

[[noreturn]] void reject(const std::string& path, const std::string& rule) {
  throw InputError(path + ": " + rule);
}

/// Reads one JSON object, remembering which keys were read so that any other key is rejected.
class ObjectReader {
 public:
  ObjectReader(const json& object, std::string path) : object_(object), path_(std::move(path)) {
    if (!object_.is_object()) reject(display(path_), "must be an object, got " + type_name(object_));
  }

  std::string child(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const json* find(const std::string& key) {
    read_.insert(key);
    auto it = object_.find(key);
    return it == object_.end() ? nullptr : &*it;
  }

  void number(const std::string& key, double& out) {
    if (const json* value = find(key)) {
      if (!value->is_number()) reject(child(key), "must be a number, got " + type_name(*value));
      out = value->get<double>();
    }
  }

  void whole(const std::string& key, std::uint64_t& out) {
    if (const json* value = find(key)) {
      if (value->is_number_unsigned()) {
        out = value->get<std::uint64_t>();
        return;
      }
      const bool integral_float =
          value->is_number_float() && std::isfinite(value->get<double>()) && value->get<double>() >= 0 &&
          value->get<double>() == std::floor(value->get<double>()) && value->get<double>() < 1.8e19;
      if (!integral_float) reject(child(key), "must be a whole number >= 0, got " + type_name(*value));
      out = static_cast<std::uint64_t>(value->get<double>());
    }
  }

  std::string text(const std::string& key, const std::string& fallback) {
    const json* value = find(key);
    if (!value) return fallback;
    if (!value->is_string()) reject(child(key), "must be a string, got " + type_name(*value));
    return value->get<std::string>();
  }

  template <typename Enum>
  void choice(const std::string& key, Enum& out,
              std::initializer_list<std::pair<const char*, Enum>> options) {
    const json* value = find(key);
    if (!value) return;
    std::string allowed;
    for (const auto& [name, e] : options) {
      if (value->is_string() && value->get<std::string>() == name) {
        out = e;
        return;
      }
      allowed += (allowed.empty() ? "\"" : ", \"") + std::string(name) + "\"";
    }
    reject(child(key), "must be one of " + allowed + ", got " + type_name(*value));
  }

  /// Rejects every key that was not read.
  void finish() const {
    for (auto it = object_.begin(); it != object_.end(); ++it)
      if (!read_.count(it.key())) reject(child(it.key()), "unknown key");
  }

 private:
  static std::string display(const std::string& path) { return path.empty() ? "(document)" : path; }
  const json& object_;
  std::string path_;
  std::set<std::string> read_;
};

// --- validation rules (METHOD.md §6) -------------------------------------------------------

void require_finite(const std::string& path, double value) {
  if (!std::isfinite(value)) reject(path, "must be a finite number, got " + format_number(value));
}
void require_positive(const std::string& path, double value) {
  require_finite(path, value);
  if (!(value > 0)) reject(path, "must be > 0, got " + format_number(value));
}
void require_non_negative(const std::string& path, double value) {
  require_finite(path, value);
  if (value < 0) reject(path, "must be >= 0, got " + format_number(value));
}
void require_grid(const std::string& path, const std::string& from_key, double from,
                  const std::string& to_key, double to, const std::string& step_key, double step) {
  require_finite(path + "." + from_key, from);
  require_finite(path + "." + to_key, to);
  require_positive(path + "." + step_key, step);
  if (from > to)
    reject(path + "." + from_key,
           "must be <= " + to_key + " (" + format_number(to) + "), got " + format_number(from));
  const double positions = std::floor((to - from) / step + 1e-9) + 1;
  if (positions > static_cast<double>(kMaxGridPositions))
    reject(path + "." + step_key, "gives " + format_number(positions) + " positions; at most " +
                                      std::to_string(kMaxGridPositions) + " are allowed");
}

// --- JSON reading --------------------------------------------------------------------------

Scenario read_scenario(const json& document) {
  Scenario s;
  ObjectReader root(document, "");
  const json* schema = root.find("schema");
  if (!schema) reject("schema", "missing; must be \"" + std::string(kScenarioSchema) + "\"");
  if (!schema->is_string() || schema->get<std::string>() != kScenarioSchema)
    reject("schema", "must be \"" + std::string(kScenarioSchema) + "\", got " + type_name(*schema));
  s.name = root.text("name", s.name);
  root.choice("object", s.object, {{"small", ObjectKind::Small}, {"large", ObjectKind::Large}});
  // METHOD.md §5: the stage-1 carrier angle defaults to 30° for a small object, 0° for a large.
  s.plan.stage1.object_angle_deg = s.object == ObjectKind::Small ? 30.0 : 0.0;

  if (const json* truth = root.find("truth")) {
    ObjectReader r(*truth, "truth");
    r.number("H_uT", s.truth.H_uT);
    r.number("Z_uT", s.truth.Z_uT);
    r.number("a", s.truth.a);
    r.number("P_uT", s.truth.P_uT);
    r.number("a_m", s.truth.a_m);
    r.number("P_m_uT", s.truth.P_m_uT);
    r.finish();
  }
  root.number("reference_field_uT", s.reference_field_uT);
  if (const json* errors = root.find("errors")) {
    ObjectReader r(*errors, "errors");
    r.choice("distribution", s.errors.distribution,
             {{"uniform", ErrorDistribution::Uniform}, {"gaussian", ErrorDistribution::Gaussian}});
    r.number("magnetometer_uT", s.errors.magnetometer_uT);
    r.number("dfm_angle_rad", s.errors.dfm_angle_rad);
    r.number("gyro_deg", s.errors.gyro_deg);
    r.finish();
  }
  if (const json* plan = root.find("plan")) {
    ObjectReader r(*plan, "plan");
    if (const json* stage1 = r.find("stage1")) {
      ObjectReader q(*stage1, "plan.stage1");
      q.number("alpha_from_deg", s.plan.stage1.alpha_from_deg);
      q.number("alpha_to_deg", s.plan.stage1.alpha_to_deg);
      q.number("alpha_step_deg", s.plan.stage1.alpha_step_deg);
      q.number("object_angle_deg", s.plan.stage1.object_angle_deg);
      q.finish();
    }
    if (const json* stage2 = r.find("stage2")) {
      ObjectReader q(*stage2, "plan.stage2");
      q.number("alpha_from_deg", s.plan.stage2.alpha_from_deg);
      q.number("alpha_to_deg", s.plan.stage2.alpha_to_deg);
      q.number("alpha_step_deg", s.plan.stage2.alpha_step_deg);
      q.finish();
    }
    if (const json* stage3 = r.find("stage3")) {
      ObjectReader q(*stage3, "plan.stage3");
      q.number("j_from_deg", s.plan.stage3.j_from_deg);
      q.number("j_to_deg", s.plan.stage3.j_to_deg);
      q.number("j_step_deg", s.plan.stage3.j_step_deg);
      q.number("dfm_park_deg", s.plan.stage3.dfm_park_deg);
      q.finish();
    }
    if (const json* motion = r.find("motion")) {
      ObjectReader q(*motion, "plan.motion");
      q.choice("profile", s.plan.motion.profile,
               {{"ramp", MotionProfile::Ramp}, {"roll", MotionProfile::Roll}});
      q.number("object_rate_deg_s", s.plan.motion.object_rate_deg_s);
      q.number("dfm_to_object_rate_ratio", s.plan.motion.dfm_to_object_rate_ratio);
      q.number("roll_amplitude_deg", s.plan.motion.roll_amplitude_deg);
      q.number("roll_period_s", s.plan.motion.roll_period_s);
      q.finish();
    }
    r.finish();
  }
  root.whole("trials", s.trials);
  root.whole("seed", s.seed);
  root.finish();
  return s;
}

json write_scenario_document(const Scenario& s) {
  const auto& p = s.plan;
  return json{{"schema", kScenarioSchema},
              {"name", s.name},
              {"object", to_string(s.object)},
              {"truth",
               {{"H_uT", s.truth.H_uT},
                {"Z_uT", s.truth.Z_uT},
                {"a", s.truth.a},
                {"P_uT", s.truth.P_uT},
                {"a_m", s.truth.a_m},
                {"P_m_uT", s.truth.P_m_uT}}},
              {"reference_field_uT", s.reference_field_uT},
              {"errors",
               {{"distribution", to_string(s.errors.distribution)},
                {"magnetometer_uT", s.errors.magnetometer_uT},
                {"dfm_angle_rad", s.errors.dfm_angle_rad},
                {"gyro_deg", s.errors.gyro_deg}}},
              {"plan",
               {{"stage1",
                 {{"alpha_from_deg", p.stage1.alpha_from_deg},
                  {"alpha_to_deg", p.stage1.alpha_to_deg},
                  {"alpha_step_deg", p.stage1.alpha_step_deg},
                  {"object_angle_deg", p.stage1.object_angle_deg}}},
                {"stage2",
                 {{"alpha_from_deg", p.stage2.alpha_from_deg},
                  {"alpha_to_deg", p.stage2.alpha_to_deg},
                  {"alpha_step_deg", p.stage2.alpha_step_deg}}},
                {"stage3",
                 {{"j_from_deg", p.stage3.j_from_deg},
                  {"j_to_deg", p.stage3.j_to_deg},
                  {"j_step_deg", p.stage3.j_step_deg},
                  {"dfm_park_deg", p.stage3.dfm_park_deg}}},
                {"motion",
                 {{"profile", to_string(p.motion.profile)},
                  {"object_rate_deg_s", p.motion.object_rate_deg_s},
                  {"dfm_to_object_rate_ratio", p.motion.dfm_to_object_rate_ratio},
                  {"roll_amplitude_deg", p.motion.roll_amplitude_deg},
                  {"roll_period_s", p.motion.roll_period_s}}}}},
              {"trials", s.trials},
              {"seed", s.seed}};
}

json parse_json(std::string_view text, const std::string& what) {
  try {
    return json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {  // syntax errors and numbers beyond double range
    throw InputError(what + ": not valid JSON (" + e.what() + ")");
  }
}

/// The JSON node at a dotted path of the fully written scenario; InputError if there is none.
json& node_at(json& document, std::string_view path) {
  json* node = &document;
  std::string walked;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t dot = std::min(path.find('.', start), path.size());
    const std::string key(path.substr(start, dot - start));
    walked += (walked.empty() ? "" : ".") + key;
    if (!node->is_object() || !node->contains(key)) reject(walked, "unknown key");
    node = &(*node)[key];
    start = dot + 1;
  }
  return *node;
}

}  // namespace

nlohmann::ordered_json scenario_document(const Scenario& scenario) {
  return write_scenario_document(scenario);
}

void validate(const Scenario& s) {
  if (s.name.empty()) reject("name", "must not be empty");
  const auto& t = s.truth;
  require_finite("truth.H_uT", t.H_uT);
  require_finite("truth.Z_uT", t.Z_uT);
  require_finite("truth.a", t.a);
  require_finite("truth.P_uT", t.P_uT);
  require_finite("truth.a_m", t.a_m);
  require_finite("truth.P_m_uT", t.P_m_uT);
  // Paper eq. (8): H = H1/a_m — the method cannot separate the product when a_m = 0.
  if (t.a_m == 0) reject("truth.a_m", "must be != 0 (stage 2 divides by it, paper eq. (8)), got 0");
  if (t.H_uT == 0 && t.Z_uT == 0) reject("truth.H_uT", "H and Z must not both be 0");
  require_positive("reference_field_uT", s.reference_field_uT);
  require_non_negative("errors.magnetometer_uT", s.errors.magnetometer_uT);
  require_non_negative("errors.dfm_angle_rad", s.errors.dfm_angle_rad);
  require_non_negative("errors.gyro_deg", s.errors.gyro_deg);
  const auto& p = s.plan;
  require_grid("plan.stage1", "alpha_from_deg", p.stage1.alpha_from_deg, "alpha_to_deg",
               p.stage1.alpha_to_deg, "alpha_step_deg", p.stage1.alpha_step_deg);
  require_finite("plan.stage1.object_angle_deg", p.stage1.object_angle_deg);
  require_grid("plan.stage2", "alpha_from_deg", p.stage2.alpha_from_deg, "alpha_to_deg",
               p.stage2.alpha_to_deg, "alpha_step_deg", p.stage2.alpha_step_deg);
  require_grid("plan.stage3", "j_from_deg", p.stage3.j_from_deg, "j_to_deg", p.stage3.j_to_deg, "j_step_deg",
               p.stage3.j_step_deg);
  require_finite("plan.stage3.dfm_park_deg", p.stage3.dfm_park_deg);
  require_positive("plan.motion.object_rate_deg_s", p.motion.object_rate_deg_s);
  require_positive("plan.motion.dfm_to_object_rate_ratio", p.motion.dfm_to_object_rate_ratio);
  require_non_negative("plan.motion.roll_amplitude_deg", p.motion.roll_amplitude_deg);
  require_positive("plan.motion.roll_period_s", p.motion.roll_period_s);
  if (s.trials < 1) reject("trials", "must be >= 1, got 0");
}

Scenario parse_scenario(std::string_view json_text) {
  Scenario s = read_scenario(parse_json(json_text, "scenario"));
  validate(s);
  return s;
}

std::string to_json_text(const Scenario& scenario, int indent) {
  return write_scenario_document(scenario).dump(indent);
}

Scenario with_override(const Scenario& scenario, std::string_view path, std::string_view value) {
  json document = write_scenario_document(scenario);
  json parsed;
  try {
    parsed = json::parse(value.begin(), value.end());
  } catch (const json::parse_error&) {
    parsed = std::string(value);  // a bare word, e.g. --set object=large
  } catch (const json::out_of_range&) {
    reject(std::string(path), "must be a finite number, got " + std::string(value));
  }
  node_at(document, path) = parsed;
  Scenario s = read_scenario(document);
  validate(s);
  return s;
}

Scenario with_number(const Scenario& scenario, std::string_view path, double value) {
  json document = write_scenario_document(scenario);
  json& node = node_at(document, path);
  if (!node.is_number()) reject(std::string(path), "is not a numeric field");
  node = value;
  Scenario s = read_scenario(document);
  validate(s);
  return s;
}

double number_at(const Scenario& scenario, std::string_view path) {
  json document = write_scenario_document(scenario);
  const json& node = node_at(document, path);
  if (!node.is_number()) reject(std::string(path), "is not a numeric field");
  return node.get<double>();
}

std::vector<std::string> numeric_paths() {
  std::vector<std::string> paths;
  const auto walk = [&paths](const auto& self, const json& node, const std::string& prefix) -> void {
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string path = prefix.empty() ? it.key() : prefix + "." + it.key();
      if (it->is_object())
        self(self, *it, path);
      else if (it->is_number())
        paths.push_back(path);
    }
  };
  // ordered_json keeps the schema order, which is the order users read the fields in.
  walk(walk, write_scenario_document(Scenario{}), "");
  return paths;
}

const char* to_string(ObjectKind kind) {
  return kind == ObjectKind::Small ? "small" : "large";
}
const char* to_string(ErrorDistribution d) {
  return d == ErrorDistribution::Uniform ? "uniform" : "gaussian";
}
const char* to_string(MotionProfile p) {
  return p == MotionProfile::Ramp ? "ramp" : "roll";
}

}  // namespace compensim

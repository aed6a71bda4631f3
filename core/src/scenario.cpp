// Scenario JSON reading, writing and validation (docs/scenario.md §2), all derived from the table of
// fields in scenario_fields.cpp (docs/scenario.md).
#include "compensim/scenario.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "compensim/angle_grid.h"
#include "compensim/earth_field.h"
#include "compensim/errors.h"
#include "compensim/limits.h"
#include "compensim/result_io.h"
#include "compensim/scenario_fields.h"
#include "compensim/stored_sweep.h"
#include "scenario_json.h"

namespace compensim {
namespace {

using json = nlohmann::ordered_json;  // keeps the schema's key order in written files

std::string format_number(double value) {
  std::ostringstream out;
  out.precision(12);
  out << value;
  return out.str();
}

/// Values are echoed in messages escaped (never raw bytes) and cut to a readable length.
std::string quoted(const json& value) {
  constexpr std::size_t kShown = 60;
  std::string text = value.dump(-1, ' ', false, json::error_handler_t::replace);
  if (text.size() > kShown) text = text.substr(0, kShown) + "…";
  return text;
}

std::string type_name(const json& value) {
  if (value.is_number()) return "number " + quoted(value);
  if (value.is_string()) return "string " + quoted(value);
  return std::string(value.type_name());
}

// --- reading -------------------------------------------------------------------------------

/// Reads one JSON object, remembering which keys were read so that any other key is rejected.
class ObjectReader {
 public:
  ObjectReader(const json& object, std::string path) : object_(object), path_(std::move(path)) {
    if (!object_.is_object()) reject(display(path_), "must be an object, got " + type_name(object_));
  }

  const json* find(const std::string& key) {
    read_.insert(key);
    auto it = object_.find(key);
    return it == object_.end() ? nullptr : &*it;
  }

  /// Rejects every key that was not read.
  void finish() const {
    for (auto it = object_.begin(); it != object_.end(); ++it)
      if (!read_.count(it.key())) reject(child_path(path_, it.key()), "unknown key");
  }

 private:
  const json& object_;
  std::string path_;
  std::set<std::string> read_;
};

/// Stores one field's JSON value in the scenario, or rejects a value of the wrong type.
void read_field(const ScenarioField& f, const json& value, Scenario& s) {
  const std::string path = f.path;
  switch (f.type) {
    case FieldType::Number:
      if (!value.is_number()) reject(path, "must be a number, got " + type_name(value));
      f.number(s) = value.get<double>();
      return;
    case FieldType::Whole: {
      if (value.is_number_unsigned()) {
        f.whole(s) = value.get<std::uint64_t>();
        return;
      }
      const bool integral_float =
          value.is_number_float() && std::isfinite(value.get<double>()) && value.get<double>() >= 0 &&
          value.get<double>() == std::floor(value.get<double>()) && value.get<double>() < 1.8e19;
      if (!integral_float) reject(path, "must be a whole number >= 0, got " + type_name(value));
      f.whole(s) = static_cast<std::uint64_t>(value.get<double>());
      return;
    }
    case FieldType::Text:
      if (!value.is_string()) reject(path, "must be a string, got " + type_name(value));
      f.text(s) = value.get<std::string>();
      return;
    case FieldType::Choice: {
      std::string allowed;
      for (std::size_t i = 0; i < f.choices.size(); ++i) {
        if (value.is_string() && value.get<std::string>() == f.choices[i].value) {
          f.choice_set(s, static_cast<int>(i));
          return;
        }
        allowed += (allowed.empty() ? "\"" : ", \"") + std::string(f.choices[i].value) + "\"";
      }
      reject(path, "must be one of " + allowed + ", got " + type_name(value));
    }
  }
}

/// The document's objects as a tree of the table's rows, in table order: each object lists its
/// fields and its sub-objects where they first appear.
struct ObjectNode {
  std::string path;
  struct Child {
    std::string key;
    const ScenarioField* field;  ///< null: the sub-object `objects[object]`
    std::size_t object;
  };
  std::vector<Child> children;
  std::vector<ObjectNode> objects;
};

const ObjectNode& document_tree() {
  static const ObjectNode root = [] {
    ObjectNode tree;
    for (const ScenarioField& f : scenario_fields()) {
      ObjectNode* node = &tree;
      const std::string path = f.path;
      std::size_t start = 0;
      for (std::size_t dot = path.find('.'); dot != std::string::npos; dot = path.find('.', start)) {
        const std::string key = path.substr(start, dot - start);
        auto it = std::find_if(node->children.begin(), node->children.end(),
                               [&](const ObjectNode::Child& c) { return !c.field && c.key == key; });
        if (it == node->children.end()) {
          node->objects.push_back({path.substr(0, dot), {}, {}});
          node->children.push_back({key, nullptr, node->objects.size() - 1});
          it = node->children.end() - 1;
        }
        node = &node->objects[it->object];
        start = dot + 1;
      }
      node->children.push_back({path.substr(start), &f, 0});
    }
    return tree;
  }();
  return root;
}

/// docs/scenario.md, "Optional objects": one that is given has every one of its keys.
void require_whole(const OptionalObject& object, Scenario& s, const std::set<std::string>& present) {
  std::string keys;
  std::vector<std::string> missing;
  for (const ScenarioField& f : scenario_fields()) {
    if (optional_object_of(f.path) != &object) continue;
    const std::string key = std::string(f.path).substr(std::string_view(object.path).size() + 1);
    keys += (keys.empty() ? "" : ", ") + key;
    if (!present.count(f.path)) missing.push_back(f.path);
  }
  if (!missing.empty())
    reject(missing.front(), "missing; " + std::string(object.path) + " is given whole, with " + keys);
  object.given(s) = true;
}

// --- the sweep set-up (docs/scenario.md, "The sweep set-up") ------------------------------

/// The keys of the stored sweep, the CLI's option names: one axis each.
struct StoredAxisKeys {
  const char* param;
  const char* values;
  const char* range;
};
constexpr StoredAxisKeys kFirstAxisKeys{"param", "values", "range"};
constexpr StoredAxisKeys kSecondAxisKeys{"param2", "values2", "range2"};

/// One axis from the `sweep` object, types only; what the values must be, validate() checks.
StoredSweepAxis read_stored_axis(ObjectReader& reader, const StoredAxisKeys& keys) {
  StoredSweepAxis axis;
  const std::string param_path = child_path("sweep", keys.param);
  // docs/scenario.md, "The sweep set-up": a key given null is as if it were absent.
  const auto given = [&reader](const char* key) {
    const json* value = reader.find(key);
    return value && !value->is_null() ? value : nullptr;
  };
  const json* param = given(keys.param);
  if (!param) reject(param_path, "missing; the sweep names the field it varies");
  if (!param->is_string()) reject(param_path, "must be a string, got " + type_name(*param));
  axis.param = param->get<std::string>();
  const json* values = given(keys.values);
  const json* range = given(keys.range);
  if (values && range)
    reject(child_path("sweep", keys.range),
           std::string("give ") + keys.values + " or " + keys.range + ", not both");
  if (!values && !range)
    reject(param_path, std::string("needs its values: ") + keys.values + " (a list of numbers) or " +
                           keys.range + " (\"from:to:step\")");
  if (range) {
    if (!range->is_string())
      reject(child_path("sweep", keys.range), "must be a string \"from:to:step\", got " + type_name(*range));
    axis.range = range->get<std::string>();
    return axis;
  }
  const std::string values_path = child_path("sweep", keys.values);
  if (!values->is_array()) reject(values_path, "must be a list of numbers, got " + type_name(*values));
  for (std::size_t i = 0; i < values->size(); ++i) {
    const json& v = (*values)[i];
    if (!v.is_number())
      reject(values_path + "[" + std::to_string(i) + "]", "must be a number, got " + type_name(v));
    axis.values.push_back(v.get<double>());
  }
  return axis;
}

void read_stored_sweep(const json& object, Scenario& s) {
  ObjectReader reader(object, "sweep");
  s.sweep.given = true;
  s.sweep.first = read_stored_axis(reader, kFirstAxisKeys);
  for (const char* key : {kSecondAxisKeys.param, kSecondAxisKeys.values, kSecondAxisKeys.range})
    reader.find(key);  // known keys, null or not
  for (const char* key : {kSecondAxisKeys.param, kSecondAxisKeys.values, kSecondAxisKeys.range})
    if (object.contains(key) && !object[key].is_null()) {
      s.sweep.second = read_stored_axis(reader, kSecondAxisKeys);
      break;
    }
  reader.finish();
}

void write_stored_axis(json& object, const StoredSweepAxis& axis, const StoredAxisKeys& keys) {
  object[keys.param] = axis.param;
  if (axis.range.empty())
    object[keys.values] = axis.values;
  else
    object[keys.range] = axis.range;
}

json stored_sweep_document(const StoredSweep& sweep) {
  json object = json::object();
  write_stored_axis(object, sweep.first, kFirstAxisKeys);
  if (sweep.second) write_stored_axis(object, *sweep.second, kSecondAxisKeys);
  return object;
}

void read_object(const json& object, const ObjectNode& node, Scenario& s, std::set<std::string>& present) {
  ObjectReader reader(object, node.path);
  if (node.path.empty()) {
    const json* schema = reader.find("schema");
    if (!schema) reject("schema", "missing; must be \"" + std::string(kScenarioSchema) + "\"");
    if (!schema->is_string() || schema->get<std::string>() != kScenarioSchema)
      reject("schema", "must be \"" + std::string(kScenarioSchema) + "\", got " + type_name(*schema));
    if (const json* sweep = reader.find("sweep"); sweep && !sweep->is_null()) read_stored_sweep(*sweep, s);
  }
  for (const ObjectNode::Child& child : node.children) {
    const json* value = reader.find(child.key);
    if (!value) continue;
    if (child.field) {
      read_field(*child.field, *value, s);
      present.insert(child.field->path);
      continue;
    }
    const ObjectNode& object = node.objects[child.object];
    const OptionalObject* optional = optional_object_of(object.path);
    if (optional && optional->path != object.path) optional = nullptr;  // inside one, not one
    if (optional && value->is_null()) continue;                         // left out, as if absent
    read_object(*value, object, s, present);
    if (optional) require_whole(*optional, s, present);
  }
  reader.finish();
}

void validate_field(const ScenarioField& f, const Scenario& s);
void require_agreement(const OptionalObject& object, const ScenarioField& field, double given,
                       double computed);

/// Computes what every given optional object resolves (docs/scenario.md, "Optional objects"),
/// once its own fields are valid. A value the document gave itself (`given_in_document`) must
/// agree with the computed one; the computed one is kept either way.
void resolve_objects(Scenario& s, const std::set<std::string>& given_in_document) {
  for (const OptionalObject& object : optional_objects()) {
    if (!object.given(s)) continue;
    for (const ScenarioField& f : scenario_fields())
      if (optional_object_of(f.path) == &object) validate_field(f, s);
    Scenario computed = s;
    object.resolve(computed);
    for (const char* path : object.resolves) {
      const ScenarioField& f = *find_field(path);
      if (given_in_document.count(path)) require_agreement(object, f, f.number(s), f.number(computed));
      f.number(s) = f.number(computed);
    }
  }
}

Scenario read_scenario(const json& document) {
  Scenario s;
  std::set<std::string> present;
  read_object(document, document_tree(), s, present);
  for (const ScenarioField& f : scenario_fields())
    if (f.default_from && !present.count(f.path)) f.number(s) = f.default_from(s);
  resolve_objects(s, present);
  return s;
}

// --- writing -------------------------------------------------------------------------------

json field_value(const ScenarioField& f, const Scenario& scenario) {
  auto& s = const_cast<Scenario&>(scenario);  // the accessors only read here
  switch (f.type) {
    case FieldType::Number:
      return f.number(s);
    case FieldType::Whole:
      return f.whole(s);
    case FieldType::Text:
      return f.text(s);
    case FieldType::Choice:
      return f.choices[static_cast<std::size_t>(f.choice_get(s))].value;
  }
  return nullptr;
}

/// Whether a written scenario holds its sweep set-up: a scenario file does, a result's
/// `scenario` object does not (it describes the study, which the set-up is not part of).
enum class WrittenSweep { Included, Left };

json write_scenario_document(const Scenario& s, WrittenKeys keys,
                             WrittenSweep sweep = WrittenSweep::Included) {
  static const Scenario defaults;
  json document{{"schema", kScenarioSchema}};
  for (const ScenarioField& f : scenario_fields()) {
    if (!field_present(s, f)) continue;  // an optional object left out is not written
    // docs/scenario.md: a newer key at its default is left out, as the scenarios before it were.
    if (keys == WrittenKeys::OmitDefaults && f.omitted_at_default &&
        field_value(f, s) == field_value(f, defaults))
      continue;
    json* node = &document;
    const std::string path = f.path;
    std::size_t start = 0;
    for (std::size_t dot = path.find('.'); dot != std::string::npos; dot = path.find('.', start)) {
      node = &(*node)[path.substr(start, dot - start)];  // ordered_json: created in table order
      start = dot + 1;
    }
    (*node)[path.substr(start)] = field_value(f, s);
  }
  if (s.sweep.given && sweep == WrittenSweep::Included) document["sweep"] = stored_sweep_document(s.sweep);
  return document;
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

/// --set and sweeps may not change a field that a given optional object computes.
void refuse_resolved_change(const Scenario& s, const std::string& path) {
  const OptionalObject* object = resolving_object(path);
  if (!object || !object->given(const_cast<Scenario&>(s))) return;
  reject(path, std::string("is computed from ") + object->path + " while the scenario gives it; to set " +
                   path + " yourself, leave " + object->path + " out first (--set " + object->path +
                   "=null)");
}

/// A field inside an optional object can be changed only while the object is given.
void require_given_unless_whole(const OptionalObject& object, const Scenario& s, const std::string& path) {
  if (path == object.path || object.given(const_cast<Scenario&>(s))) return;
  reject(path, std::string("the scenario has no ") + object.path + "; give it whole first (--set " +
                   object.path + "={…}, docs/scenario.md)");
}

const ScenarioField& numeric_field(std::string_view path) {
  if (const ScenarioField* f = find_field(path); f && f->numeric()) return *f;
  if (path == "schema" || find_field(path) || is_object_path(path))
    reject(std::string(path), "is not a numeric field");
  return field_at(path);  // throws, naming the first unknown part of the path
}

// --- validation (docs/scenario.md §2) -------------------------------------------------------------

void require_finite(const std::string& path, double value) {
  if (!std::isfinite(value)) reject(path, "must be a finite number, got " + format_number(value));
}
/// Positive and normal: a subnormal divisor would overflow what is derived from it.
void require_positive(const std::string& path, double value, double minimum = DBL_MIN,
                      const char* why = "smaller numbers are subnormal") {
  require_finite(path, value);
  if (!(value > 0)) reject(path, "must be > 0, got " + format_number(value));
  if (value < minimum)
    reject(path, "must be >= " + format_number(minimum) + " (" + why + "), got " + format_number(value));
}
void require_non_negative(const std::string& path, double value) {
  require_finite(path, value);
  if (value < 0) reject(path, "must be >= 0, got " + format_number(value));
}

/// docs/earth-field.md: a calendar date, strictly YYYY-MM-DD, whose decimal year lies in the
/// model's validity window kEarthFieldFirstYear ≤ t < kEarthFieldEndYear (limits.h).
void require_model_date(const std::string& path, const std::string& date) {
  static_assert(kEarthFieldFirstYear == static_cast<int>(kEarthFieldFirstYear) &&
                    kEarthFieldEndYear == static_cast<int>(kEarthFieldEndYear),
                "the window's first and last days below assume whole years");
  if (const std::string problem = calendar_date_problem(date); !problem.empty())
    reject(path, problem + ", got " + quoted(json(date)));
  const double year = decimal_year(date);
  if (!(year >= kEarthFieldFirstYear && year < kEarthFieldEndYear))
    reject(path, "must lie in WMM2025's validity, " + std::to_string(static_cast<int>(kEarthFieldFirstYear)) +
                     "-01-01 to " + std::to_string(static_cast<int>(kEarthFieldEndYear) - 1) +
                     "-12-31 (decimal year " + format_number(kEarthFieldFirstYear) + " <= t < " +
                     format_number(kEarthFieldEndYear) + ", docs/earth-field.md), got " + date +
                     " (t = " + format_number(year) + ")");
}

/// The row of `rule` in the same object as `f` (the grid's from, to and step).
const ScenarioField& sibling(const ScenarioField& f, FieldRule rule) {
  const std::string parent(f.path, std::string_view(f.path).rfind('.'));
  for (const ScenarioField& g : scenario_fields())
    if (g.rule == rule && std::string_view(g.path).rfind('.') == parent.size() &&
        std::string_view(g.path).substr(0, parent.size()) == parent)
      return g;
  throw std::logic_error(std::string("scenario_fields: no grid partner for ") + f.path);
}

std::string last_key(const ScenarioField& f) {
  const std::string path = f.path;
  return path.substr(path.rfind('.') + 1);
}

/// The inclusive grid (docs/model.md §3) of a step row: from <= to, and not too many positions.
void require_grid(const ScenarioField& step_field, const Scenario& s) {
  const ScenarioField& from_field = sibling(step_field, FieldRule::GridFrom);
  const ScenarioField& to_field = sibling(step_field, FieldRule::GridTo);
  const double from = from_field.number_value(s), to = to_field.number_value(s),
               step = step_field.number_value(s);
  if (from > to)
    reject(from_field.path,
           "must be <= " + last_key(to_field) + " (" + format_number(to) + "), got " + format_number(from));
  const double positions = grid_positions(from, to, step);
  if (!(positions <= static_cast<double>(kMaxGridPositions)))
    reject(step_field.path, "gives " + format_number(positions) + " positions; at most " +
                                std::to_string(kMaxGridPositions) + " are allowed");
}

/// No number of the model is meaningful beyond this size in its unit (µT, °, s, rad, a ratio),
/// and squares of larger ones overflow inside the maths (docs/limits.md); some rows have a
/// smaller maximum of their own.
void require_number_size(const ScenarioField& f, const Scenario& s) {
  const double value = f.number_value(s);
  // A row's own, smaller maximum first: it is the one a user needs to know (docs/limits.md); a
  // maximum at or above the general size is that size.
  if (f.number_max < kMaxNumberMagnitude && value > f.number_max)
    reject(f.path, "must be <= " + format_number(f.number_max) + (*f.unit ? " " : "") + f.unit +
                       " (docs/limits.md), got " + format_number(value));
  if (std::isfinite(value) && std::fabs(value) > kMaxNumberMagnitude)
    reject(f.path, "must be within ±" + format_number(kMaxNumberMagnitude) + (*f.unit ? " " : "") + f.unit +
                       " (docs/limits.md), got " + format_number(value));
}

/// A name is printed into tables, titles and file headers: one line of text, of a size a title
/// can show (docs/limits.md).
void require_one_line_name(const std::string& path, const std::string& text) {
  if (text.empty()) reject(path, "must not be empty");
  if (text.size() > kMaxTextBytes)
    reject(path, "at most " + std::to_string(kMaxTextBytes) + " bytes, got " + std::to_string(text.size()));
  // C0 and DEL; C1 (U+0080..U+009F, UTF-8 C2 80..C2 9F, CSI among them); and the bidirectional
  // overrides and isolates (U+202A..U+202E, U+2066..U+2069), which reorder what a terminal shows.
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto byte = [&](std::size_t k) {
      return k < text.size() ? static_cast<unsigned char>(text[k]) : 0;
    };
    const bool c0 = byte(i) < 0x20 || byte(i) == 0x7f;
    const bool c1 = byte(i) == 0xc2 && byte(i + 1) >= 0x80 && byte(i + 1) <= 0x9f;
    const bool bidi =
        byte(i) == 0xe2 && ((byte(i + 1) == 0x80 && byte(i + 2) >= 0xaa && byte(i + 2) <= 0xae) ||
                            (byte(i + 1) == 0x81 && byte(i + 2) >= 0xa6 && byte(i + 2) <= 0xa9));
    if (c0 || c1 || bidi)
      reject(path, "must be one line of text, without control characters, got " + quoted(json(text)));
  }
}

void require_count(const ScenarioField& f, std::uint64_t n) {
  if (n < f.count_min)
    reject(f.path, "must be >= " + std::to_string(f.count_min) + ", got " + std::to_string(n));
  if (n > f.count_max)
    reject(f.path, "must be <= " + std::to_string(f.count_max) + ", got " + std::to_string(n));
}

void require_in_range(const ScenarioField& f, double value) {
  require_finite(f.path, value);
  if (!(value >= f.range_min && value <= f.range_max))
    reject(f.path, "must be within " + format_number(f.range_min) + " … " + format_number(f.range_max) + " " +
                       f.unit + " (docs/limits.md), got " + format_number(value));
}

/// The row's rule (scenario_fields.h, FieldRule) applied to its value in `s`.
void validate_field(const ScenarioField& f, const Scenario& s) {
  const std::string path = f.path;
  if (f.type == FieldType::Number) require_number_size(f, s);
  switch (f.rule) {
    case FieldRule::None:
      return;
    case FieldRule::Finite:
    case FieldRule::GridFrom:
    case FieldRule::GridTo:
      return require_finite(path, f.number_value(s));
    case FieldRule::Positive:
      if (f.number_min > 0) return require_positive(path, f.number_value(s), f.number_min, "docs/limits.md");
      return require_positive(path, f.number_value(s));
    case FieldRule::Rate:
      return require_positive(path, f.number_value(s), kMinRate_deg_s, "the smallest rate accepted");
    case FieldRule::NonNegative:
      return require_non_negative(path, f.number_value(s));
    case FieldRule::GridStep:
      require_positive(path, f.number_value(s));
      return require_grid(f, s);
    case FieldRule::NonEmpty:
      return require_one_line_name(path, f.text(const_cast<Scenario&>(s)));
    case FieldRule::Count:
      return require_count(f, f.whole(const_cast<Scenario&>(s)));
    case FieldRule::Range:
      return require_in_range(f, f.number_value(s));
    case FieldRule::ModelDate:
      return require_model_date(path, f.text(const_cast<Scenario&>(s)));
  }
}

/// How far a value given beside its optional object may lie from what the object resolves to.
void require_agreement(const OptionalObject& object, const ScenarioField& field, double given,
                       double computed) {
  if (std::fabs(given - computed) <= object.agreement) return;
  reject(field.path, format_number(given) + " " + field.unit + " differs from the " +
                         format_number(computed) + " " + field.unit + " that " + object.path +
                         " gives by more than " + format_number(object.agreement) + " " + field.unit +
                         "; leave " + field.path + " out (it is computed), or leave " + object.path +
                         " out to give it yourself");
}

/// Paper eq. (8): H = H1/a_m, so the method cannot separate the product when a_m = 0, and a
/// subnormal a_m overflows the quotient.
void check_truth(const Scenario& s) {
  const auto& t = s.truth;
  if (t.a_m == 0) reject("truth.a_m", "must be != 0 (stage 2 divides by it, paper eq. (8)), got 0");
  if (std::fabs(t.a_m) < DBL_MIN)
    reject("truth.a_m", "must be at least " + format_number(DBL_MIN) +
                            " in size (stage 2 divides by it, paper eq. (8)), got " + format_number(t.a_m));
  if (t.H_uT == 0 && t.Z_uT == 0) reject("truth.H_uT", "H and Z must not both be 0");
}

/// The quantities the motion derives from the fields (docs/model.md §3, as NominalPlan computes
/// them): the DFM rate, the reading times and the carrier angle must all be finite numbers.
void check_motion(const Scenario& s) {
  const auto& p = s.plan;
  const auto& m = p.motion;
  const double dfm_rate_deg_s = m.dfm_to_object_rate_ratio * m.object_rate_deg_s;
  if (!(std::isfinite(dfm_rate_deg_s) && dfm_rate_deg_s >= kMinRate_deg_s))
    reject("plan.motion.dfm_to_object_rate_ratio",
           "gives a DFM rate (ratio × object_rate_deg_s) of " + format_number(dfm_rate_deg_s) +
               " °/s; it must be finite and at least " + format_number(kMinRate_deg_s) + " °/s");
  if (s.object != ObjectKind::Large) return;  // a still carrier reads everything at t = 0
  const double stage1_last_deg =
      p.stage1.alpha_from_deg +
      static_cast<double>(grid_size(p.stage1.alpha_from_deg, p.stage1.alpha_to_deg, p.stage1.alpha_step_deg) -
                          1) *
          p.stage1.alpha_step_deg;
  const double stage1_end_s = (stage1_last_deg - p.stage1.alpha_from_deg) / dfm_rate_deg_s;
  if (!std::isfinite(stage1_end_s))
    reject("plan.stage1.alpha_to_deg",
           "the stage-1 turn at the DFM rate of " + format_number(dfm_rate_deg_s) +
               " °/s ends at t = " + format_number(stage1_end_s) + " s; it must be finite");
  // The DFM turns on from stage 1's last angle to stage 2's first (mod 360°), then through stage 2.
  const double turn_deg =
      std::fmod(std::fmod(p.stage2.alpha_from_deg - stage1_last_deg, 360.0) + 360.0, 360.0);
  const double stage2_span_deg =
      static_cast<double>(grid_size(p.stage2.alpha_from_deg, p.stage2.alpha_to_deg, p.stage2.alpha_step_deg) -
                          1) *
      p.stage2.alpha_step_deg;
  const double stage2_end_s = stage1_end_s + (turn_deg + stage2_span_deg) / dfm_rate_deg_s;
  if (!std::isfinite(stage2_end_s))
    reject("plan.stage2.alpha_to_deg",
           "the stage-2 turn at the DFM rate of " + format_number(dfm_rate_deg_s) +
               " °/s ends at t = " + format_number(stage2_end_s) + " s; it must be finite");
  if (m.profile == MotionProfile::Ramp) {
    const double angle_deg = p.stage1.object_angle_deg + m.object_rate_deg_s * stage2_end_s;
    if (!std::isfinite(angle_deg))
      reject("plan.motion.object_rate_deg_s",
             "turns the carrier to " + format_number(angle_deg) + "° by the last reading; it must be finite");
  } else {
    const double phase_rad = 2.0 * 3.14159265358979323846 * stage2_end_s / m.roll_period_s;
    if (!std::isfinite(phase_rad))
      reject("plan.motion.roll_period_s", "gives a roll phase of " + format_number(phase_rad) +
                                              " rad at the last reading; it must be finite");
  }
}

/// Checks that combine fields, each run after the row it follows in the table.
struct ScenarioCheck {
  const char* after;
  void (*check)(const Scenario&);
};
const ScenarioCheck kChecks[] = {{"truth.P_m_uT", &check_truth},
                                 {"plan.motion.roll_period_s", &check_motion}};

}  // namespace

nlohmann::ordered_json scenario_document(const Scenario& scenario) {
  return write_scenario_document(scenario, WrittenKeys::OmitDefaults, WrittenSweep::Left);
}

bool same_study(const Scenario& a, const Scenario& b) {
  return scenario_document(a) == scenario_document(b);
}

void validate(const Scenario& s) {
  for (const ScenarioField& f : scenario_fields()) {
    if (!field_present(s, f)) continue;  // an optional object left out
    validate_field(f, s);
    for (const ScenarioCheck& c : kChecks)
      if (std::string_view(c.after) == f.path) c.check(s);
  }
  // What a given optional object resolves must be what it resolves to (a scenario built in code
  // may have changed the object and not the fields).
  for (const OptionalObject& object : optional_objects()) {
    if (!object.given(const_cast<Scenario&>(s))) continue;
    Scenario computed = s;
    object.resolve(computed);
    for (const char* path : object.resolves) {
      const ScenarioField& f = *find_field(path);
      require_agreement(object, f, f.number_value(s), f.number_value(computed));
    }
  }
  // The sweep set-up is not part of the study (docs/scenario.md, "The sweep set-up"): only what a
  // document can hold of it here; what it means is checked by `sweep`, which runs it.
  check_stored_sweep_shape(s.sweep);
}

Scenario resolved(const Scenario& scenario) {
  Scenario s = scenario;
  resolve_objects(s, {});
  return s;
}

Scenario parse_scenario(std::string_view json_text) {
  // JSON text holds no NUL; one would otherwise end what some readers see of the file.
  if (const std::size_t nul = json_text.find('\0'); nul != std::string_view::npos)
    reject("scenario", "holds a NUL byte (byte " + std::to_string(nul + 1) + "); a scenario is JSON text");
  json document;
  parse_json_document(json_text, "scenario", "", document);
  Scenario s = read_scenario(document);
  validate(s);
  return s;
}

std::string to_json_text(const Scenario& scenario, int indent, WrittenKeys keys) {
  return write_scenario_document(scenario, keys).dump(indent);
}

Scenario with_override(const Scenario& scenario, std::string_view path, std::string_view value) {
  return with_overrides(scenario, {{std::string(path), std::string(value)}});
}

Scenario with_overrides(const Scenario& scenario,
                        const std::vector<std::pair<std::string, std::string>>& sets) {
  json document = write_scenario_document(scenario, WrittenKeys::All);  // every path can be set
  // Whether each optional object is given, as the changes so far leave it (docs/scenario.md,
  // "Optional objects"): a change inside one needs it given, a change of what it resolves needs
  // it left out.
  std::map<const OptionalObject*, bool> given;
  for (const OptionalObject& object : optional_objects())
    given[&object] = object.given(const_cast<Scenario&>(scenario));
  for (const auto& [key, value] : sets) {
    if (const std::size_t bad = invalid_utf8_at(value); bad != std::string_view::npos)
      reject(key, "the value is not valid UTF-8 text (byte " + std::to_string(bad + 1) + ")");
    if (const OptionalObject* resolving = resolving_object(key); resolving && given[resolving])
      reject(key, std::string("is computed from ") + resolving->path +
                      " while the scenario gives it; to set " + key + " yourself, leave " + resolving->path +
                      " out first (--set " + resolving->path + "=null)");
    json parsed;
    if (!parse_json_document(value, key, key, parsed, /*syntax_errors_throw=*/false)) {
      // A value that starts as JSON text does ("abc, {…, […) is JSON with a mistake, named as
      // such; anything else is a bare word, e.g. --set object=large.
      if (!value.empty() && (value[0] == '"' || value[0] == '{' || value[0] == '['))
        parse_json_document(value, key, key, parsed, /*syntax_errors_throw=*/true);
      parsed = value;
    }
    // The sweep set-up (docs/scenario.md, "The sweep set-up"): set whole (null leaves it out),
    // or a key of one the scenario stores.
    if (key == "sweep") {
      if (parsed.is_null())
        document.erase("sweep");
      else
        document["sweep"] = parsed;
      continue;
    }
    if (key.rfind("sweep.", 0) == 0) {
      if (!document.contains("sweep"))
        reject(key,
               "the scenario stores no sweep set-up; give it whole first (--set 'sweep={\"param\": …, "
               "\"values\": […]}', docs/scenario.md)");
      // One of its keys, new or not: the reader names a key it does not know, and a range
      // given beside values.
      document["sweep"][key.substr(std::string_view("sweep.").size())] = parsed;
      continue;
    }
    const OptionalObject* object = optional_object_of(key);
    if (!object) {
      node_at(document, key) = parsed;
      continue;
    }
    if (key != object->path && !given[object])
      reject(key, std::string("the scenario has no ") + object->path + "; give it whole first (--set " +
                      object->path + "={…}, docs/scenario.md)");
    const bool left_out = key == object->path && parsed.is_null();
    if (key != object->path) {
      node_at(document, key) = parsed;
    } else {  // the whole object, which the document may not hold yet; null leaves it out
      const std::string object_path = object->path;
      json& parent = node_at(document, object_path.substr(0, object_path.rfind('.')));
      const std::string last = object_path.substr(object_path.rfind('.') + 1);
      if (left_out)
        parent.erase(last);
      else
        parent[last] = parsed;
      given[object] = !left_out;
    }
    // Computed again from the new value. Left out, the object leaves its last values behind as
    // given ones (docs/scenario.md, "Optional objects").
    if (!left_out)
      for (const char* resolved_path : object->resolves) {
        const std::string resolved_key = resolved_path;
        node_at(document, resolved_key.substr(0, resolved_key.rfind('.')))
            .erase(resolved_key.substr(resolved_key.rfind('.') + 1));
      }
  }
  // Checked once, all changes made: rules that tie fields together (a grid's from <= to) see
  // the scenario the user asked for, whatever the order of the changes (docs/cli.md).
  Scenario s = read_scenario(document);
  validate(s);
  return s;
}

Scenario with_number(const Scenario& scenario, std::string_view path, double value) {
  const ScenarioField& f = numeric_field(path);
  // docs/limits.md: from 2^53 on a double is no longer every whole number, so such a swept value
  // would be a rounded one, not the one typed.
  if (f.type == FieldType::Whole && std::fabs(value) > kMaxSweptWholeNumber)
    reject(f.path,
           "a swept whole number must be at most 2^53 - 1 = " + limit_value_text(kMaxSweptWholeNumber) +
               " to be exact, got " + format_number(value) + "; set a larger one with --set or --seed");
  refuse_resolved_change(scenario, f.path);
  if (const OptionalObject* object = optional_object_of(f.path))
    require_given_unless_whole(*object, scenario, f.path);
  Scenario s = scenario;
  read_field(f, json(value), s);  // the same rules as a number read from a file
  resolve_objects(s, {});
  validate(s);
  return s;
}

double number_at(const Scenario& scenario, std::string_view path) {
  return numeric_field(path).number_value(scenario);
}

std::vector<std::string> numeric_paths() {
  std::vector<std::string> paths;
  for (const ScenarioField& f : scenario_fields())
    if (f.numeric()) paths.push_back(f.path);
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

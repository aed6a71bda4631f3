#include "scenario/input_messages.h"

#include <cstring>
#include <iterator>
#include <optional>
#include <utility>
#include <vector>

#include <QCoreApplication>
#include <QRegularExpression>

#include "common/param_labels.h"
#include "compensim/scenario_fields.h"

namespace compensim::widgets {
namespace {

/// One rule text of the core (core/src/scenario.cpp, core/src/earth_field.cpp), as a pattern
/// of its words, and how it reads for people; %1, %2, … are the pattern's captures.
struct RuleWording {
  const char* pattern;
  const char* wording;
  /// Field rules: %1 is a key of the same object ("alpha_to_deg"), shown as its label. Plan
  /// reasons: %1 is a list "A, B and C", its "and" in the interface's language.
  bool first_is_key = false;
};

// Anchored whole-rule patterns, in the order they are tried (a more specific one first).
const RuleWording kRuleWordings[] = {
    {R"(must be a number)", QT_TRANSLATE_NOOP("compensim::InputMessages", "must be a number")},
    {R"(must be a finite number)", QT_TRANSLATE_NOOP("compensim::InputMessages", "must be a finite number")},
    {R"(must be > 0)", QT_TRANSLATE_NOOP("compensim::InputMessages", "must be greater than 0")},
    {R"(must be >= 0)", QT_TRANSLATE_NOOP("compensim::InputMessages", "must not be negative")},
    {R"(must be >= (\S+)(?: \(.*\))?)", QT_TRANSLATE_NOOP("compensim::InputMessages", "must be at least %1")},
    {R"(must be at least (\S+) in size \(.*\))",
     QT_TRANSLATE_NOOP("compensim::InputMessages", "must be at least %1 in size: stage 2 divides by it")},
    {R"(must be <= ([-+.\deE]+) ?(.*) \(docs/limits\.md\))",
     QT_TRANSLATE_NOOP("compensim::InputMessages", "must be at most %1 %2")},
    {R"(must be <= ([a-z_0-9]+) \((\S+)\))",
     QT_TRANSLATE_NOOP("compensim::InputMessages", "must not exceed %1 (%2)"), true},
    {R"(must be within ±(\S+) ?(.*) \(docs/limits\.md\))",
     QT_TRANSLATE_NOOP("compensim::InputMessages", "must lie within ±%1 %2")},
    {R"(must be within (\S+) … (\S+) ?(.*) \(docs/limits\.md\))",
     QT_TRANSLATE_NOOP("compensim::InputMessages", "must lie between %1 and %2 %3")},
    {R"(must be != 0 \(stage 2 divides by it.*\))",
     QT_TRANSLATE_NOOP("compensim::InputMessages", "must not be 0: stage 2 divides by it")},
    {R"(must be one of (.+))", QT_TRANSLATE_NOOP("compensim::InputMessages", "must be one of %1")},
    {R"(must be a string)", QT_TRANSLATE_NOOP("compensim::InputMessages", "must be text")},
    {R"(must not be empty)", QT_TRANSLATE_NOOP("compensim::InputMessages", "must not be empty")},
    {R"(at most (\d+) bytes)", QT_TRANSLATE_NOOP("compensim::InputMessages", "may be at most %1 bytes long")},
    {R"(must be one line of text, without control characters)",
     QT_TRANSLATE_NOOP("compensim::InputMessages", "must be one line of text, without control characters")},
    {R"(gives (\S+) positions; at most (\d+) are allowed)",
     QT_TRANSLATE_NOOP("compensim::InputMessages", "gives %1 grid positions; at most %2 are allowed")},
    {R"(H and Z must not both be 0)",
     QT_TRANSLATE_NOOP("compensim::InputMessages", "H and Z must not both be 0")},
    {R"(gives a DFM rate \(ratio × object_rate_deg_s\) of (\S+) °/s; it must be finite and at least (\S+) °/s)",
     QT_TRANSLATE_NOOP("compensim::InputMessages",
                       "gives a DFM rate of %1 °/s; it must be finite and at least %2 °/s")},
    {R"(the stage-(\d) turn at the DFM rate of (\S+) °/s ends at t = (\S+) s; it must be finite)",
     QT_TRANSLATE_NOOP("compensim::InputMessages",
                       "makes the stage-%1 turn at %2 °/s end at t = %3 s; it must end at a finite time")},
    {R"(turns the carrier to (\S+)° by the last reading; it must be finite)",
     QT_TRANSLATE_NOOP("compensim::InputMessages",
                       "turns the carrier to %1° by the last reading; it must be finite")},
    {R"(gives a roll phase of (\S+) rad at the last reading; it must be finite)",
     QT_TRANSLATE_NOOP("compensim::InputMessages",
                       "gives a roll phase of %1 rad at the last reading; it must be finite")},
    {R"(must be a date written YYYY-MM-DD, e\.g\. (\S+))",
     QT_TRANSLATE_NOOP("compensim::InputMessages", "must be a date written YYYY-MM-DD, e.g. %1")},
    {R"(must be a date from year 0001 on)",
     QT_TRANSLATE_NOOP("compensim::InputMessages", "must be a date from year 0001 on")},
    {R"(has no month (\d+) \(months are 01 to 12\))",
     QT_TRANSLATE_NOOP("compensim::InputMessages", "has no month %1 (months are 01 to 12)")},
    {R"(is not a calendar date: month (\d+) of (\d+) has days 01 to (\d+))",
     QT_TRANSLATE_NOOP("compensim::InputMessages",
                       "is not a calendar date: month %1 of %2 has days 01 to %3")},
    {R"(must lie in WMM2025's validity, (\S+) to (\S+) \(.*\))",
     QT_TRANSLATE_NOOP("compensim::InputMessages", "must lie within WMM2025's validity, %1 to %2")},
    {R"(is computed from (\S+) while the scenario gives it.*)",
     QT_TRANSLATE_NOOP("compensim::InputMessages",
                       "is computed from the place and date; choose “H and Z given” to type it")},
};

// The sweep parser's rule texts (core/src/sweep.cpp), after "PATH: ".
const RuleWording kSweepValueWordings[] = {
    {R"re("(.*)" is not a finite decimal number)re",
     QT_TRANSLATE_NOOP("compensim::InputMessages", "“%1” is not a number")},
    {R"re("(.*)" is smaller than the smallest normal number.*)re",
     QT_TRANSLATE_NOOP("compensim::InputMessages",
                       "“%1” is too small to compute with; use 0 or a larger value")},
    {R"re(expected from:to:step, got '(.*)')re",
     QT_TRANSLATE_NOOP("compensim::InputMessages", "a range is from:to:step, e.g. 15:75:15")},
    {R"re(step must be > 0, got (.*))re",
     QT_TRANSLATE_NOOP("compensim::InputMessages", "the step must be greater than 0")},
    {R"re(from \((.*)\) must be <= to \((.*)\))re",
     QT_TRANSLATE_NOOP("compensim::InputMessages", "“from” (%1) must not exceed “to” (%2)")},
    {R"re((\d+) values; at most (\d+) are allowed.*)re",
     QT_TRANSLATE_NOOP("compensim::InputMessages", "%1 values; at most %2 are allowed")},
    {R"re(more than (\d+) values.*)re", QT_TRANSLATE_NOOP("compensim::InputMessages", "more than %1 values")},
};

// The reasons the core gives for a degenerate plan (core/src/estimators/stage1.cpp, stage2.cpp,
// stage3.cpp, least_squares.cpp's rank_deficiency), an unidentifiable one (accuracy_limit.cpp's
// unidentifiable_combination) and the plan search's refusals (plan_search.cpp), whole.
const RuleWording kPlanWordings[] = {
    {R"(the grid has (\d+) position\(s\); at least (\d+) are needed)",
     QT_TRANSLATE_NOOP("compensim::InputMessages", "the grid has %1 position(s); at least %2 are needed")},
    {R"(the stage-1 grid has no alpha = (0|180) deg position, needed for P_m = \(T\(0 deg\) - T\(180 deg\)\)/2)",
     QT_TRANSLATE_NOOP("compensim::InputMessages",
                       "the stage-1 grid has no α = %1° position, needed for Pₘ = (T(0°) − T(180°))/2")},
    {R"(the grid has one position; formula \(7\) needs two)",
     QT_TRANSLATE_NOOP("compensim::InputMessages", "the grid has one position; formula (7) needs two")},
    {R"(every consecutive pair of positions has the same cos alpha, so formula \(7\) has no pair to use)",
     QT_TRANSLATE_NOOP(
         "compensim::InputMessages",
         "every two consecutive positions have the same cos α, so formula (7) has no pair to use")},
    {R"(cos alpha = 0 at every position, so the reference field's term \(1\+a_m\) X_s cos alpha vanishes)",
     QT_TRANSLATE_NOOP(
         "compensim::InputMessages",
         "cos α = 0 at every position, so the reference field's term (1 + aₘ) Xₛ cos α vanishes")},
    {R"(the attitude grid has (\d+) attitude\(s\); at least (\d+) are needed)",
     QT_TRANSLATE_NOOP("compensim::InputMessages",
                       "the attitude grid has %1 attitude(s); at least %2 are needed")},
    {R"(only (\d+) equations? for (\d+) unknowns; the grid needs more positions)",
     QT_TRANSLATE_NOOP("compensim::InputMessages",
                       "only %1 equation(s) for %2 unknowns; the grid needs more positions")},
    {R"(the column (.+) is zero on this grid \(rank (\d+) of (\d+)\))",
     QT_TRANSLATE_NOOP("compensim::InputMessages", "the column %1 is zero on this grid (rank %2 of %3)")},
    {R"(the columns (.+) are proportional on this grid \(rank (\d+) of (\d+)\))",
     QT_TRANSLATE_NOOP("compensim::InputMessages",
                       "the columns %1 are proportional on this grid (rank %2 of %3)"),
     true},
    {R"(the columns (.+) are linearly dependent on this grid \(rank (\d+) of (\d+)\))",
     QT_TRANSLATE_NOOP("compensim::InputMessages",
                       "the columns %1 are linearly dependent on this grid (rank %2 of %3)"),
     true},
    {R"(the readings carry no information on the unknowns)",
     QT_TRANSLATE_NOOP("compensim::InputMessages", "the readings carry no information on the unknowns")},
    {R"((\S+) does not change any reading of this plan)",
     QT_TRANSLATE_NOOP("compensim::InputMessages", "%1 does not change any reading of this plan")},
    {R"(the plan cannot tell apart (.+): one combination of them changes no reading \(information rank (\d+) of (\d+)\))",
     QT_TRANSLATE_NOOP("compensim::InputMessages",
                       "the plan cannot tell %1 apart: one combination of them changes no reading "
                       "(information rank %2 of %3)"),
     true},
    {R"(too small for any plan; the search's smallest plan has (\d+) readings \(.*\), or on a ship, too short .*)",
     QT_TRANSLATE_NOOP(
         "compensim::InputMessages",
         "too small for any plan: the smallest has %1 readings, and on a ship too short for any "
         "DFM rate ratio up to 1000")},
    {R"(too small for any plan; the search's smallest plan has (\d+) readings \(.*\))",
     QT_TRANSLATE_NOOP("compensim::InputMessages",
                       "too small for any plan: the smallest has %1 readings (4 stage-1 positions, 2 stage-2 "
                       "positions read twice, 2 stage-3 attitudes)")},
    {R"(no plan within this budget is usable by (\S+) \((\d+) plan structures: (\d+) degenerate, (\d+) unidentifiable\))",
     QT_TRANSLATE_NOOP("compensim::InputMessages",
                       "no plan within this budget is usable by %1 (plan structures: %2, degenerate: %3, "
                       "unidentifiable: %4)")},
    {R"(--duration: applies to a ship \(object large\); .*)",
     QT_TRANSLATE_NOOP("compensim::InputMessages",
                       "a duration budget is for a ship; for this carrier choose “readings at most”")},
    {R"(--duration: must be a finite number of seconds > 0)",
     QT_TRANSLATE_NOOP("compensim::InputMessages",
                       "the duration budget must be a finite number of seconds over 0")},
    {R"(--duration: at most (\S+) s, got .*)",
     QT_TRANSLATE_NOOP("compensim::InputMessages", "the duration budget may be at most %1 s")},
    {R"(--readings: at most (\d+) \(the search's largest plan\), got .*)",
     QT_TRANSLATE_NOOP("compensim::InputMessages",
                       "the readings budget may be at most %1 (the search's largest plan)")},
};

/// A refusal split into the field it names and its rule: the core's message after "path: " and
/// before its last ", got …" (what was typed, which the GUI shows as the user typed it). A
/// change can be refused on another field than the one typed into (a grid's "from" beyond its
/// new "to"): then `subject` is that field's path.
struct Refusal {
  std::string subject;
  QString rule;
};

Refusal refusalOf(const std::string& path, const QString& core_message) {
  Refusal r{path, core_message};
  const int colon = core_message.indexOf(QStringLiteral(": "));
  if (colon > 0 && find_field(core_message.left(colon).toStdString())) {
    r.subject = core_message.left(colon).toStdString();
    r.rule = core_message.mid(colon + 2);
  }
  const int got = r.rule.lastIndexOf(QStringLiteral(", got "));
  if (got >= 0) r.rule.truncate(got);
  return r;
}

/// The field's label, or, for a key of a grid ("alpha_to_deg" beside "plan.stage1.…"), its
/// sibling's label.
QString labelOfKey(const std::string& path, const QString& key) {
  const std::string parent = path.substr(0, path.rfind('.') + 1);
  if (find_field(parent + key.toStdString())) return fieldLabel(parent + key.toStdString()).name;
  return key;
}

/// A whole-number field's one message for every refusal: its range (docs/limits.md).
std::optional<QString> wholeNumberRule(const std::string& path) {
  const ScenarioField* f = find_field(path);
  if (!f || f->type != FieldType::Whole) return std::nullopt;
  return QCoreApplication::translate("compensim::InputMessages", "must be a whole number from %1 to %2")
      .arg(f->count_min)
      .arg(f->count_max);
}

/// A table of wordings with its patterns compiled once; `reword` finds a rule's wording.
class Wordings {
 public:
  template <std::size_t N>
  explicit Wordings(const RuleWording (&table)[N]) : rows_(table, table + N) {
    for (const RuleWording& w : rows_)
      patterns_.emplace_back(QRegularExpression::anchoredPattern(QString::fromUtf8(w.pattern)));
  }
  /// `rule` of the field at `path` for people, or nullopt when no row knows it.
  std::optional<QString> reword(const std::string& path, const QString& rule) const {
    return reword(rule, [&path](const QString& key) { return labelOfKey(path, key); });
  }
  /// The same, a row's flagged first capture shown through `first`.
  template <typename First>
  std::optional<QString> reword(const QString& rule, First first) const {
    for (std::size_t k = 0; k < rows_.size(); ++k) {
      const QRegularExpressionMatch m = patterns_[k].match(rule);
      if (!m.hasMatch()) continue;
      QString text = QCoreApplication::translate("compensim::InputMessages", rows_[k].wording);
      // A wording may leave a capture out (the object that computes a field is named in words).
      for (int i = 1; i <= m.lastCapturedIndex(); ++i)
        if (text.contains(QLatin1Char('%') + QString::number(i)))
          text = text.arg(i == 1 && rows_[k].first_is_key ? first(m.captured(i)) : m.captured(i));
      return text.trimmed();
    }
    return std::nullopt;
  }

 private:
  std::vector<RuleWording> rows_;
  std::vector<QRegularExpression> patterns_;
};

std::optional<QString> reworded(const std::string& path, const QString& rule) {
  static const Wordings field_rules(kRuleWordings);
  return field_rules.reword(path, rule);
}

/// A plan reason or search refusal (kPlanWordings) with the prefixes the core puts before it
/// ("degenerate plan: stage 1, estimator paper-pm: …", "stage 1: …", "unidentifiable: …",
/// "--readings 8: …"), each prefix worded too; nullopt when some part is not known.
std::optional<QString> plan_reworded(const QString& message) {
  static const Wordings plan_rules(kPlanWordings);
  static const QRegularExpression degenerate(
      QStringLiteral(R"(^degenerate plan: (.+?), estimator (\S+): (.*)$)"));
  static const QRegularExpression staged(QStringLiteral(R"(^(stage (\d)|all stages): (.*)$)"));
  static const QRegularExpression budget(QStringLiteral(R"(^--(readings|duration) (\S+): (.*)$)"));
  static const QRegularExpression stage_only(QStringLiteral(R"(^stage (\d)$)"));
  const auto say = [](const char* text) {
    return QCoreApplication::translate("compensim::InputMessages", text);
  };
  const auto stage = [&say](const QString& label) {
    const QRegularExpressionMatch m = stage_only.match(label);
    return m.hasMatch() ? say("stage %1").arg(m.captured(1)) : say("all stages");
  };
  constexpr char kStarts[] = "it starts from refined, which is degenerate here: ";
  constexpr char kUnidentifiable[] = "unidentifiable: ";
  if (const auto m = degenerate.match(message); m.hasMatch()) {
    const auto reason = plan_reworded(m.captured(3));
    if (!reason) return std::nullopt;
    return say("degenerate plan: %1, estimator %2: %3").arg(stage(m.captured(1)), m.captured(2), *reason);
  }
  if (const auto m = staged.match(message); m.hasMatch()) {
    const auto reason = plan_reworded(m.captured(3));
    if (!reason) return std::nullopt;
    return say("%1: %2").arg(stage(m.captured(1)), *reason);
  }
  if (const auto m = budget.match(message); m.hasMatch()) {
    const auto reason = plan_reworded(m.captured(3));
    if (!reason) return std::nullopt;
    return (m.captured(1) == QLatin1String("readings") ? say("a budget of %1 readings: %2")
                                                       : say("a budget of %1 s: %2"))
        .arg(m.captured(2), *reason);
  }
  for (const auto& [prefix, wording] :
       {std::pair{kStarts, "it starts from refined, which is degenerate here: %1"},
        std::pair{kUnidentifiable, "unidentifiable: %1"}})
    if (message.startsWith(QLatin1String(prefix))) {
      const auto reason = plan_reworded(message.mid(static_cast<int>(std::strlen(prefix))));
      if (!reason) return std::nullopt;
      return say(wording).arg(*reason);
    }
  return plan_rules.reword(
      message, [&say](QString list) { return list.replace(QStringLiteral(" and "), say(" and ")); });
}

// The prefixes' wordings, for lupdate: plan_reworded translates them by their text.
[[maybe_unused]] const char* const kPlanPrefixWordings[] = {
    QT_TRANSLATE_NOOP("compensim::InputMessages", "stage %1"),
    QT_TRANSLATE_NOOP("compensim::InputMessages", "all stages"),
    QT_TRANSLATE_NOOP("compensim::InputMessages", "degenerate plan: %1, estimator %2: %3"),
    QT_TRANSLATE_NOOP("compensim::InputMessages", "a budget of %1 readings: %2"),
    QT_TRANSLATE_NOOP("compensim::InputMessages", "a budget of %1 s: %2"),
    QT_TRANSLATE_NOOP("compensim::InputMessages", "it starts from refined, which is degenerate here: %1"),
    QT_TRANSLATE_NOOP("compensim::InputMessages", "unidentifiable: %1"),
    QT_TRANSLATE_NOOP("compensim::InputMessages", " and "),
};

}  // namespace

QString planMessageForPeople(const QString& core_message) {
  return plan_reworded(core_message).value_or(core_message);
}

bool isKnownPlanMessage(const QString& core_message) {
  return plan_reworded(core_message).has_value();
}

bool isKnownRule(const std::string& path, const QString& core_message) {
  const Refusal r = refusalOf(path, core_message);
  return wholeNumberRule(r.subject).has_value() || reworded(r.subject, r.rule).has_value();
}

QString fieldRuleForPeople(const std::string& path, const QString& core_message, const QString& typed) {
  const Refusal r = refusalOf(path, core_message);
  const std::optional<QString> whole = wholeNumberRule(r.subject);
  const std::optional<QString> known = whole ? whole : reworded(r.subject, r.rule);
  QString text = known ? *known : r.rule;
  if (r.subject != path)  // the change is refused on another field: name it
    text = QCoreApplication::translate("compensim::InputMessages", "%1: %2")
               .arg(fieldLabel(r.subject).name, text);
  if (typed.trimmed().isEmpty())
    return QCoreApplication::translate("compensim::InputMessages", "%1; the field is empty").arg(text);
  return QCoreApplication::translate("compensim::InputMessages", "%1; you entered %2")
      .arg(text, typed.trimmed());
}

QString refusalForPeople(const QString& core_message) {
  // A sweep's refusal names its point first (docs/cli.md): "sweep point PATH=VALUE[, PATH2=VALUE2]: …".
  static const QRegularExpression point(QStringLiteral(R"(^sweep point (.+?): (.*)$)"));
  static const QRegularExpression coordinate(QStringLiteral(R"(^([a-zA-Z_0-9.]+)=(.+)$)"));
  if (const QRegularExpressionMatch m = point.match(core_message); m.hasMatch()) {
    QStringList where;
    for (const QString& part : m.captured(1).split(QStringLiteral(", "))) {
      const QRegularExpressionMatch c = coordinate.match(part);
      if (!c.hasMatch() || !find_field(c.captured(1).toStdString())) return core_message;
      where << fieldLabel(c.captured(1).toStdString()).withValue(c.captured(2));
    }
    return QCoreApplication::translate("compensim::InputMessages", "At %1 of the sweep: %2")
        .arg(where.join(QStringLiteral(", ")), refusalForPeople(m.captured(2)));
  }
  const int colon = core_message.indexOf(QStringLiteral(": "));
  if (colon <= 0 || !find_field(core_message.left(colon).toStdString()))
    return planMessageForPeople(core_message);
  const Refusal r = refusalOf(core_message.left(colon).toStdString(), core_message);
  const std::optional<QString> known = reworded(r.subject, r.rule);
  return QCoreApplication::translate("compensim::InputMessages", "%1: %2")
      .arg(fieldLabel(r.subject).name, known ? *known : r.rule);
}

QString sweepValuesForPeople(const std::string& path, const QString& core_message, bool range_mode,
                             const QString& typed) {
  static const Wordings sweep_rules(kSweepValueWordings);
  const QString prefix = QString::fromStdString(path) + QStringLiteral(": ");
  const QString rule = core_message.startsWith(prefix) ? core_message.mid(prefix.size()) : core_message;
  QString text = sweep_rules.reword(path, rule).value_or(rule);
  if (!range_mode && typed.contains(QLatin1Char(':')))
    text += QCoreApplication::translate("compensim::InputMessages",
                                        "; for from:to:step, choose “range from:to:step” beside the values");
  return QCoreApplication::translate("compensim::InputMessages", "%1: %2").arg(fieldLabel(path).name, text);
}

QString fieldMessageForPeople(const std::string& path, const QString& core_message, const QString& typed) {
  return QCoreApplication::translate("compensim::InputMessages", "%1: %2")
      .arg(fieldLabel(path).name, fieldRuleForPeople(path, core_message, typed));
}

QString withDecimalPoint(const QString& typed) {
  QString text = typed;
  return text.replace(QLatin1Char(','), QLatin1Char('.'));
}

}  // namespace compensim::widgets

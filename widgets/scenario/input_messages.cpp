#include "scenario/input_messages.h"

#include <iterator>
#include <optional>
#include <vector>

#include <QCoreApplication>
#include <QRegularExpression>

#include "compensim/scenario_fields.h"
#include "plots/param_labels.h"

namespace compensim::widgets {
namespace {

/// One rule text of the core (core/src/scenario.cpp, core/src/earth_field.cpp), as a pattern
/// of its words, and how it reads for people; %1, %2, … are the pattern's captures.
struct RuleWording {
  const char* pattern;
  const char* wording;
  bool first_is_key = false;  ///< %1 is a key of the same object ("alpha_to_deg"): shown as its label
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
    for (std::size_t k = 0; k < rows_.size(); ++k) {
      const QRegularExpressionMatch m = patterns_[k].match(rule);
      if (!m.hasMatch()) continue;
      QString text = QCoreApplication::translate("compensim::InputMessages", rows_[k].wording);
      // A wording may leave a capture out (the object that computes a field is named in words).
      for (int i = 1; i <= m.lastCapturedIndex(); ++i)
        if (text.contains(QLatin1Char('%') + QString::number(i)))
          text = text.arg(i == 1 && rows_[k].first_is_key ? labelOfKey(path, m.captured(i)) : m.captured(i));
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

}  // namespace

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
  if (colon <= 0 || !find_field(core_message.left(colon).toStdString())) return core_message;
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

// The core's refusals of a typed value, for people (docs/gui.md, "Messages"): the field named by
// its label, the rule in the interface's language, and what was typed. The core's messages stay
// the English contract of the CLI and the files (docs/cli.md); the GUI only rewords them here,
// from one table of the core's rule texts, so no rule is coded twice.
#pragma once

#include <string>

#include <QString>

namespace compensim::widgets {

/// The rule of a core refusal `core_message` ("plan.stage1.alpha_step_deg: must be > 0, got 0")
/// of the field at `path`, reworded in the current language with what the user `typed`:
/// "must be greater than 0; you entered 0". A whole-number field (trials, seed) states its
/// whole range for every refusal, so "abc", "-5" and "0" read alike. A rule the table does not
/// know is shown as the core gives it, after the path.
QString fieldRuleForPeople(const std::string& path, const QString& core_message, const QString& typed);

/// "Stage-1 α step: must be greater than 0; you entered 0": the field's label and its rule.
QString fieldMessageForPeople(const std::string& path, const QString& core_message, const QString& typed);

/// A refusal of the core that names a field ("truth.H_uT: is computed from …"), as the window
/// shows it: "Earth field H: is computed from the place and date; …", in the interface's
/// language. A plan's reason is worded by planMessageForPeople; any other message is returned
/// as it is.
QString refusalForPeople(const QString& core_message);

/// Why the core finds a plan degenerate or unidentifiable, or refuses a plan search
/// ("degenerate plan: stage 1, estimator paper-pm: the stage-1 grid has no alpha = 180 deg
/// position, …", "stage 3: …", "unidentifiable: …", "--readings 8: too small for any plan; …"),
/// in the interface's language, every part of it; a message of another kind is returned as it is.
QString planMessageForPeople(const QString& core_message);
/// Whether planMessageForPeople knows every part of `core_message` (tests).
bool isKnownPlanMessage(const QString& core_message);

/// A refusal of a sweep's values by the core's parser (sweep_values_from_list/range, `option`
/// the swept field's path) for people: "Stage-1 α step: “abc” is not a number", in the
/// interface's language; `range_mode` false adds, for a list typed as a range, which mode takes
/// it.
QString sweepValuesForPeople(const std::string& path, const QString& core_message, bool range_mode,
                             const QString& typed);

/// Whether fieldRuleForPeople knows the rule of `core_message` (for the tests that walk every
/// refusal a field can give).
bool isKnownRule(const std::string& path, const QString& core_message);

/// The text typed into a number field, with the decimal comma of Ukrainian and Russian (and
/// many other locales) read as the point the core expects: "0,005" → "0.005". A comma is never
/// part of a valid number otherwise, so this is done in every language.
QString withDecimalPoint(const QString& typed);

}  // namespace compensim::widgets

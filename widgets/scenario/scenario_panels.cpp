#include "scenario/scenario_panels.h"

#include <algorithm>

#include <QComboBox>
#include <QCoreApplication>
#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>

#include "compensim/scenario_fields.h"
#include "plots/param_labels.h"
#include "scenario/field_editors.h"

namespace compensim::widgets {

ScenarioPanel::ScenarioPanel(ScenarioModel* model, const char* title, QWidget* parent)
    : QGroupBox(parent), model_(model), title_(title), form_(new QFormLayout(this)) {
  form_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  retranslate();
  connect(model_, &ScenarioModel::scenarioChanged, this, &ScenarioPanel::updateVisibility);
}

void ScenarioPanel::addNumber(const std::string& path) {
  auto* label = new QLabel;
  auto* editor = new NumberEditor(model_, path);
  label->setBuddy(editor->lineEdit());
  form_->addRow(label, editor);
  rows_.push_back({path, nullptr, label, editor});
  retranslate();
}

void ScenarioPanel::addChoice(const std::string& path, const char* label_text,
                              std::vector<std::pair<std::string, const char*>> options) {
  auto* label = new QLabel;
  auto* editor = new ChoiceEditor(model_, path, std::move(options));
  label->setBuddy(editor->comboBox());
  form_->addRow(label, editor);
  rows_.push_back({path, label_text, label, editor});
  retranslate();
}

void ScenarioPanel::setRowsVisibleWhen(std::vector<std::string> paths,
                                       std::function<bool(const Scenario&)> visible) {
  conditional_ = std::move(paths);
  visible_ = std::move(visible);
  updateVisibility();
}

void ScenarioPanel::updateVisibility() {
  if (!visible_) return;
  const bool on = visible_(model_->scenario());
  for (const Row& row : rows_)
    if (std::find(conditional_.begin(), conditional_.end(), row.path) != conditional_.end()) {
      row.label_widget->setVisible(on);
      row.editor->setVisible(on);
    }
}

void ScenarioPanel::retranslate() {
  setTitle(QCoreApplication::translate("compensim::Panels", title_));
  for (const Row& row : rows_)
    row.label_widget->setText(row.label ? QCoreApplication::translate("compensim::Panels", row.label)
                                        : fieldLabel(row.path).name);
}

void ScenarioPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QGroupBox::changeEvent(event);
}

void ScenarioPanel::addFields(std::initializer_list<FieldGroup> groups) {
  for (const ScenarioField& field : scenario_fields()) {
    if (std::find(groups.begin(), groups.end(), field.group) == groups.end()) continue;
    if (field.type == FieldType::Choice) {
      std::vector<std::pair<std::string, const char*>> options;
      for (const FieldChoice& c : field.choices) options.emplace_back(c.value, c.label.text);
      addChoice(field.path, field.label.text, std::move(options));
    } else {
      addNumber(field.path);
    }
  }
}

// Each panel shows the table's fields of its groups, in table order (docs/scenario.md).
ScenarioPanel* makeObjectPanel(ScenarioModel* model, QWidget* parent) {
  auto* panel = new ScenarioPanel(model, QT_TRANSLATE_NOOP("compensim::Panels", "Object"), parent);
  panel->addFields({FieldGroup::Object, FieldGroup::Motion});
  std::vector<std::string> motion;
  for (const ScenarioField& field : scenario_fields())
    if (field.group == FieldGroup::Motion) motion.push_back(field.path);
  panel->setRowsVisibleWhen(motion, [](const Scenario& s) { return s.object == ObjectKind::Large; });
  return panel;
}

ScenarioPanel* makeTruthPanel(ScenarioModel* model, QWidget* parent) {
  auto* panel = new ScenarioPanel(model, QT_TRANSLATE_NOOP("compensim::Panels", "Truth"), parent);
  panel->addFields({FieldGroup::Truth});
  return panel;
}

ScenarioPanel* makeErrorsPanel(ScenarioModel* model, QWidget* parent) {
  auto* panel = new ScenarioPanel(model, QT_TRANSLATE_NOOP("compensim::Panels", "Instrument errors"), parent);
  panel->addFields({FieldGroup::Errors});
  return panel;
}

std::vector<ScenarioPanel*> makePlanPanels(ScenarioModel* model, QWidget* parent) {
  auto* stage1 = new ScenarioPanel(
      model, QT_TRANSLATE_NOOP("compensim::Panels", "Plan, stage 1: DFM turns, no source"), parent);
  stage1->addFields({FieldGroup::Stage1});
  auto* stage2 = new ScenarioPanel(
      model, QT_TRANSLATE_NOOP("compensim::Panels", "Plan, stage 2: source off and on"), parent);
  stage2->addFields({FieldGroup::Stage2});
  auto* stage3 = new ScenarioPanel(
      model, QT_TRANSLATE_NOOP("compensim::Panels", "Plan, stage 3: carrier turns, DFM parked"), parent);
  stage3->addFields({FieldGroup::Stage3});
  return {stage1, stage2, stage3};
}

}  // namespace compensim::widgets

#include "scenario_panels.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>

#include "field_editors.h"
#include "param_labels.h"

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

ScenarioPanel* makeObjectPanel(ScenarioModel* model, QWidget* parent) {
  auto* panel = new ScenarioPanel(model, QT_TRANSLATE_NOOP("compensim::Panels", "Object"), parent);
  panel->addChoice(
      "object", QT_TRANSLATE_NOOP("compensim::Panels", "Carrier"),
      {{"small", QT_TRANSLATE_NOOP("compensim::Choices", "small object (UAV), still carrier")},
       {"large", QT_TRANSLATE_NOOP("compensim::Choices", "large object (ship), moving carrier")}});
  panel->addChoice("plan.motion.profile", QT_TRANSLATE_NOOP("compensim::Panels", "Motion profile"),
                   {{"ramp", QT_TRANSLATE_NOOP("compensim::Choices", "ramp: j = j0 + ωt")},
                    {"roll", QT_TRANSLATE_NOOP("compensim::Choices", "roll: j = j0 + A sin(2πt/T)")}});
  const std::vector<std::string> motion = {"plan.motion.profile", "plan.motion.object_rate_deg_s",
                                           "plan.motion.dfm_to_object_rate_ratio",
                                           "plan.motion.roll_amplitude_deg", "plan.motion.roll_period_s"};
  for (std::size_t i = 1; i < motion.size(); ++i) panel->addNumber(motion[i]);
  panel->setRowsVisibleWhen(motion, [](const Scenario& s) { return s.object == ObjectKind::Large; });
  return panel;
}

ScenarioPanel* makeTruthPanel(ScenarioModel* model, QWidget* parent) {
  auto* panel = new ScenarioPanel(model, QT_TRANSLATE_NOOP("compensim::Panels", "Truth"), parent);
  for (const char* path : {"truth.H_uT", "truth.Z_uT", "truth.a", "truth.P_uT", "truth.a_m", "truth.P_m_uT",
                           "reference_field_uT"})
    panel->addNumber(path);
  return panel;
}

ScenarioPanel* makeErrorsPanel(ScenarioModel* model, QWidget* parent) {
  auto* panel = new ScenarioPanel(model, QT_TRANSLATE_NOOP("compensim::Panels", "Instrument errors"), parent);
  panel->addChoice("errors.distribution", QT_TRANSLATE_NOOP("compensim::Panels", "Distribution"),
                   {{"uniform", QT_TRANSLATE_NOOP("compensim::Choices", "uniform (value = ± half-width)")},
                    {"gaussian", QT_TRANSLATE_NOOP("compensim::Choices", "gaussian (value = σ)")}});
  for (const char* path : {"errors.magnetometer_uT", "errors.dfm_angle_rad", "errors.gyro_deg"})
    panel->addNumber(path);
  return panel;
}

std::vector<ScenarioPanel*> makePlanPanels(ScenarioModel* model, QWidget* parent) {
  auto* stage1 = new ScenarioPanel(
      model, QT_TRANSLATE_NOOP("compensim::Panels", "Plan, stage 1: DFM turns, no source"), parent);
  for (const char* path : {"plan.stage1.alpha_from_deg", "plan.stage1.alpha_to_deg",
                           "plan.stage1.alpha_step_deg", "plan.stage1.object_angle_deg"})
    stage1->addNumber(path);
  auto* stage2 = new ScenarioPanel(
      model, QT_TRANSLATE_NOOP("compensim::Panels", "Plan, stage 2: source off and on"), parent);
  for (const char* path :
       {"plan.stage2.alpha_from_deg", "plan.stage2.alpha_to_deg", "plan.stage2.alpha_step_deg"})
    stage2->addNumber(path);
  auto* stage3 = new ScenarioPanel(
      model, QT_TRANSLATE_NOOP("compensim::Panels", "Plan, stage 3: carrier turns, DFM parked"), parent);
  for (const char* path : {"plan.stage3.j_from_deg", "plan.stage3.j_to_deg", "plan.stage3.j_step_deg",
                           "plan.stage3.dfm_park_deg"})
    stage3->addNumber(path);
  return {stage1, stage2, stage3};
}

}  // namespace compensim::widgets

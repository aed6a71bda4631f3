#include "scenario/field_editors.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QVBoxLayout>

#include "plots/param_labels.h"

namespace compensim::widgets {

NumberEditor::NumberEditor(ScenarioModel* model, std::string path, QWidget* parent)
    : QWidget(parent),
      model_(model),
      path_(std::move(path)),
      edit_(new QLineEdit),
      unit_(new QLabel),
      error_(new QLabel) {
  auto* column = new QVBoxLayout(this);
  column->setContentsMargins(0, 0, 0, 0);
  column->setSpacing(1);
  auto* row = new QHBoxLayout;
  row->addWidget(edit_, 1);
  unit_->setText(fieldLabel(path_).unit);
  unit_->setMinimumWidth(28);
  row->addWidget(unit_);
  column->addLayout(row);
  error_->setStyleSheet(QStringLiteral("color: #b00020; font-size: 90%;"));
  error_->setWordWrap(true);
  error_->hide();
  column->addWidget(error_);
  edit_->setObjectName(QString::fromStdString(path_));
  edit_->setToolTip(QString::fromStdString(path_));
  refresh();
  connect(edit_, &QLineEdit::textEdited, this,
          [this](const QString& text) { model_->setField(path_, text); });
  connect(model_, &ScenarioModel::scenarioReplaced, this, &NumberEditor::refresh);
  connect(model_, &ScenarioModel::valueChanged, this, [this](const QString& p) {
    if (p.toStdString() == path_) refresh();
  });
  connect(model_, &ScenarioModel::fieldErrorChanged, this, [this](const QString& p) {
    if (p.toStdString() == path_) showError();
  });
}

void NumberEditor::refresh() {
  edit_->setText(model_->fieldText(path_));
  showError();
}

void NumberEditor::showError() {
  const QString message = model_->fieldError(path_);
  // The core's message starts with the path; next to the field the path goes without saying.
  const QString prefix = QString::fromStdString(path_) + QStringLiteral(": ");
  error_->setText(message.startsWith(prefix) ? message.mid(prefix.size()) : message);
  error_->setToolTip(message);
  error_->setVisible(!message.isEmpty());
  edit_->setStyleSheet(message.isEmpty() ? QString() : QStringLiteral("border: 1px solid #b00020;"));
}

ChoiceEditor::ChoiceEditor(ScenarioModel* model, std::string path,
                           std::vector<std::pair<std::string, const char*>> options, QWidget* parent)
    : QWidget(parent),
      model_(model),
      path_(std::move(path)),
      options_(std::move(options)),
      combo_(new QComboBox) {
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(0, 0, 0, 0);
  row->addWidget(combo_);
  combo_->setObjectName(QString::fromStdString(path_));
  retranslate();
  connect(combo_, QOverload<int>::of(&QComboBox::activated), this, [this](int index) {
    if (index >= 0)
      model_->setField(path_, QString::fromStdString(options_[static_cast<std::size_t>(index)].first));
  });
  connect(model_, &ScenarioModel::scenarioReplaced, this, &ChoiceEditor::refresh);
  connect(model_, &ScenarioModel::valueChanged, this, [this](const QString& p) {
    if (p.toStdString() == path_) refresh();
  });
}

void ChoiceEditor::refresh() {
  const std::string current = model_->fieldText(path_).toStdString();
  for (std::size_t i = 0; i < options_.size(); ++i)
    if (options_[i].first == current) combo_->setCurrentIndex(static_cast<int>(i));
}

void ChoiceEditor::retranslate() {
  const QSignalBlocker block(combo_);
  combo_->clear();
  for (const auto& [value, label] : options_)
    combo_->addItem(QCoreApplication::translate("compensim::Choices", label));
  refresh();
}

void ChoiceEditor::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

}  // namespace compensim::widgets

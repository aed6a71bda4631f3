#include "budget/budget_panel.h"

#include <QButtonGroup>
#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QRadioButton>
#include <QVBoxLayout>

#include "budget/budget_controller.h"
#include "common/count_text.h"
#include "common/start_cancel_buttons.h"
#include "run/run_panels.h"
#include "scenario/scenario_model.h"

namespace compensim::widgets {
namespace {}  // namespace

BudgetPanel::BudgetPanel(ScenarioModel* model, MonteCarloPanel* monte_carlo, QWidget* parent)
    : QWidget(parent),
      model_(model),
      monte_carlo_(monte_carlo),
      controller_(new BudgetController(this)),
      chart_(new BudgetChart),
      estimator_(new QComboBox),
      monte_carlo_button_(new QRadioButton),
      bound_button_(new QRadioButton),
      run_(new QPushButton),
      cancel_(new QPushButton),
      progress_(new QProgressBar),
      estimator_label_(new QLabel),
      show_label_(new QLabel),
      caption_(new QLabel),
      legend_note_(new QLabel) {
  for (const EstimatorInfo& info : estimator_registry())
    estimator_->addItem(QString::fromUtf8(info.name), static_cast<int>(info.kind));
  auto* basis = new QButtonGroup(this);
  basis->addButton(monte_carlo_button_);
  basis->addButton(bound_button_);
  monte_carlo_button_->setChecked(true);
  progress_->setRange(0, 1000);
  progress_->setValue(0);
  progress_->setTextVisible(false);
  cancel_->setEnabled(false);
  caption_->setObjectName(QStringLiteral("budgetCaption"));
  caption_->setWordWrap(true);
  caption_->setTextFormat(Qt::PlainText);  // scenario names are the user's text, not markup
  legend_note_->setWordWrap(true);

  auto* controls = new QHBoxLayout;
  controls->addWidget(run_);
  controls->addWidget(cancel_);
  controls->addWidget(progress_, 1);
  controls->addSpacing(12);
  controls->addWidget(estimator_label_);
  controls->addWidget(estimator_);
  controls->addSpacing(12);
  controls->addWidget(show_label_);
  controls->addWidget(monte_carlo_button_);
  controls->addWidget(bound_button_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(controls);
  layout->addWidget(caption_);
  layout->addWidget(chart_, 1);
  layout->addWidget(legend_note_);

  connect(run_, &QPushButton::clicked, this, &BudgetPanel::startBudget);
  connect(cancel_, &QPushButton::clicked, this, &BudgetPanel::cancelBudget);
  connect(estimator_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, &BudgetPanel::showBudget);
  connect(monte_carlo_button_, &QRadioButton::toggled, this, &BudgetPanel::showBudget);
  connect(model_, &ScenarioModel::scenarioChanged, this, &BudgetPanel::scenarioEdited);
  connect(model_, &ScenarioModel::scenarioChanged, this, &BudgetPanel::updateAllowed);
  connect(model_, &ScenarioModel::fieldErrorChanged, this, &BudgetPanel::updateAllowed);
  connect(monte_carlo_, &MonteCarloPanel::estimatorsChanged, this, &BudgetPanel::updateAllowed);
  connect(controller_, &BudgetController::started, this, [this] {
    edits_at_start_ = edits_;
    progress_->setValue(0);
    updateAllowed();
  });
  connect(controller_, &BudgetController::progress, this, [this](quint64 done, quint64 total, double) {
    progress_->setValue(total ? static_cast<int>(1000 * done / total) : 0);
  });
  connect(controller_, &BudgetController::finished, this, &BudgetPanel::finished);
  connect(controller_, &BudgetController::failed, this, [this](const QString& message) {
    budget_.reset();
    ended_ = Ended::Failed;
    failure_ = message;
    showBudget();
  });
  connect(controller_, &BudgetController::idle, this, &BudgetPanel::updateAllowed);
  retranslate();
  updateAllowed();
}

QString BudgetPanel::title() {
  return tr("Budget");
}

void BudgetPanel::startBudget() {
  if (controller_->isRunning() || model_->hasErrors()) return;
  const auto kinds = monte_carlo_->estimators();
  if (kinds.empty()) return;
  controller_->start(model_->scenario(), kinds, monte_carlo_->threads());
}

void BudgetPanel::cancelBudget() {
  controller_->cancel();
}

void BudgetPanel::finished(const ErrorBudget& budget) {
  if (budget.cancelled) {
    // An incomplete budget compares sources over different numbers of trials: not shown.
    budget_.reset();
    ended_ = Ended::Cancelled;
    cancelled_name_ = QString::fromStdString(budget.scenario.name);
    cancelled_done_ = budget.trials_done;
    cancelled_total_ = budget.scenario.trials;
  } else {
    budget_ = budget;
    ended_ = Ended::Nothing;
    stale_ = edits_ != edits_at_start_;  // edited while it ran: stale on arrival
    // Keep the chosen estimator if the budget has it, else show its first.
    const auto chosen = static_cast<EstimatorKind>(estimator_->currentData().toInt());
    if (!budget_->estimator(chosen) && !budget_->estimators.empty()) {
      const int index = estimator_->findData(static_cast<int>(budget_->estimators.front().kind));
      const QSignalBlocker block(estimator_);
      estimator_->setCurrentIndex(index);
    }
  }
  progress_->setValue(progress_->maximum());
  showBudget();
}

void BudgetPanel::scenarioEdited() {
  ++edits_;
  if (!budget_ || stale_) return;
  stale_ = true;
  refreshCaption();
}

void BudgetPanel::showBudget() {
  if (budget_) {
    chart_->setBudget(*budget_, static_cast<EstimatorKind>(estimator_->currentData().toInt()),
                      bound_button_->isChecked() ? BudgetBasis::Bound : BudgetBasis::MonteCarlo);
  } else {
    chart_->clearBudget();
  }
  refreshCaption();
}

void BudgetPanel::refreshCaption() {
  QString text, note;
  if (budget_) {
    const QString name = QString::fromStdString(budget_->scenario.name);
    text = tr("Budget of %1: %n trials per source, seed %2, %3 s", nullptr, pluralCount(budget_->trials_done))
               .arg(name)
               .arg(budget_->scenario.seed)
               .arg(secondsText(budget_->elapsed_s));
    if (stale_) note = tr("Budget of %1 — the scenario has changed since; run the budget again.").arg(name);
  } else if (ended_ == Ended::Cancelled) {
    text = tr("Budget of %1 cancelled after %2 of %n trials: an incomplete budget is not shown, since its "
              "sources would not share the same trials.",
              nullptr, pluralCount(cancelled_total_))
               .arg(cancelled_name_)
               .arg(cancelled_done_);
  } else if (ended_ == Ended::Failed) {
    text = tr("The budget could not be run: %1").arg(failure_);
  } else {
    text = tr("No budget yet: press Run budget to run each error source alone beside the full run.");
  }
  // The chart's empty state names the same state, in short.
  chart_->setEmptyText(ended_ == Ended::Cancelled ? tr("No budget: the last one was cancelled.")
                       : ended_ == Ended::Failed  ? tr("No budget: it could not be run.")
                                                  : tr("No budget yet."));
  caption_->setText(note.isEmpty() ? text : text + QLatin1Char('\n') + note);
  // As the other result captions: stale numbers turn the label amber.
  caption_->setStyleSheet(note.isEmpty()
                              ? QString()
                              : QStringLiteral("QLabel { background: #fff3cd; color: #5c4400; border: 1px "
                                               "solid #e0c36a; padding: 2px 4px; }"));
}

void BudgetPanel::updateAllowed() {
  const bool running = controller_->isRunning();
  set_start_and_cancel_enabled(run_, !running && !model_->hasErrors() && !monte_carlo_->estimators().empty(),
                               cancel_, running);
}

void BudgetPanel::retranslate() {
  run_->setText(tr("Run budget"));
  run_->setToolTip(
      tr("Runs the Monte Carlo once with all errors and once with each error source alone, with the "
         "same seed and trials."));
  cancel_->setText(tr("Cancel"));
  estimator_label_->setText(tr("Estimator:"));
  show_label_->setText(tr("Show:"));
  monte_carlo_button_->setText(tr("Monte Carlo"));
  bound_button_->setText(tr("Bound"));
  legend_note_->setText(
      tr("Each bar stacks the sources' shares of the error, so its height is their quadrature sum; "
         "the black tick is the full run with every source on. On a moving carrier, motion is the "
         "estimator's model error with every instrument error zero; the bound has no term for it."));
  refreshCaption();
}

void BudgetPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

}  // namespace compensim::widgets

#include "run/run_bar.h"

#include <QEvent>
#include <QLabel>
#include <QPushButton>
#include <QShortcut>

#include "common/start_cancel_buttons.h"
#include "run/trials_progress_bar.h"
#include "ui_run_bar.h"

namespace compensim::widgets {

RunBar::RunBar(QWidget* parent) : QWidget(parent), ui_(std::make_unique<Ui::RunBar>()) {
  ui_->setupUi(this);
  connect(ui_->run, &QPushButton::clicked, this, &RunBar::runRequested);
  connect(ui_->sweep, &QPushButton::clicked, this, &RunBar::sweepRequested);
  connect(ui_->cancel, &QPushButton::clicked, this, &RunBar::cancelRequested);
  // Keyboard: F5 or Ctrl+R runs, Ctrl+Shift+R sweeps, Esc cancels, anywhere in the window; a
  // shortcut does what its button would, so it is off whenever the button is.
  const auto bind = [this](QPushButton* button, std::initializer_list<QKeySequence> keys) {
    for (const QKeySequence& key : keys) {
      auto* shortcut = new QShortcut(key, this);
      shortcut->setContext(Qt::WindowShortcut);
      connect(shortcut, &QShortcut::activated, button, [button] {
        if (button->isEnabled()) button->click();
      });
    }
  };
  bind(ui_->run, {QKeySequence(Qt::Key_F5), QKeySequence(Qt::CTRL | Qt::Key_R)});
  bind(ui_->sweep, {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R)});
  bind(ui_->cancel, {QKeySequence(Qt::Key_Escape)});
  ui_->status->setMinimumHeight(kReservedMessageLines * ui_->status->fontMetrics().lineSpacing());
  retranslate();
}

RunBar::~RunBar() = default;

QPushButton* RunBar::runButton() const {
  return ui_->run;
}
QPushButton* RunBar::sweepButton() const {
  return ui_->sweep;
}
QPushButton* RunBar::cancelButton() const {
  return ui_->cancel;
}
QLabel* RunBar::statusLabel() const {
  return ui_->status;
}

void RunBar::setAllowed(bool run_allowed, bool sweep_allowed, const QString& why_not,
                        const QString& details) {
  ui_->status->setToolTip(details);
  run_allowed_ = run_allowed;
  sweep_allowed_ = sweep_allowed;
  ui_->run->setEnabled(!busy_ && run_allowed_);
  ui_->sweep->setEnabled(!busy_ && sweep_allowed_);
  if (!busy_) showMessage(why_not);
}

void RunBar::setBusy(bool busy) {
  busy_ = busy;
  set_start_and_cancel_enabled({{ui_->run, !busy && run_allowed_}, {ui_->sweep, !busy && sweep_allowed_}},
                               ui_->cancel, busy);
  if (busy) ui_->progress->showStarting();
}

void RunBar::showProgress(quint64 done, quint64 total, double elapsed_s) {
  ui_->progress->showProgress(done, total, elapsed_s);
}

void RunBar::showEnded(quint64 done, quint64 total, bool cancelled) {
  ui_->progress->showEnded(done, total, cancelled);
}

void RunBar::showIdle() {
  ui_->progress->showIdle();
}

void RunBar::showMessage(const QString& message) {
  ui_->status->setText(message);
}

void RunBar::retranslate() {
  ui_->retranslateUi(this);
  ui_->run->setToolTip(tr("Run one Monte Carlo study of the scenario (F5 or Ctrl+R)"));
  ui_->sweep->setToolTip(tr("Run a study at every value of the sweep (Ctrl+Shift+R)"));
  ui_->cancel->setToolTip(tr("Stop the computation between chunks of trials (Esc)"));
}

void RunBar::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

}  // namespace compensim::widgets

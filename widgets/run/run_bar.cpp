#include "run_bar.h"

#include <QEvent>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>

#include "ui_run_bar.h"

namespace compensim::widgets {

RunBar::RunBar(QWidget* parent) : QWidget(parent), ui_(std::make_unique<Ui::RunBar>()) {
  ui_->setupUi(this);
  connect(ui_->run, &QPushButton::clicked, this, &RunBar::runRequested);
  connect(ui_->sweep, &QPushButton::clicked, this, &RunBar::sweepRequested);
  connect(ui_->cancel, &QPushButton::clicked, this, &RunBar::cancelRequested);
  retranslate();
}

RunBar::~RunBar() = default;

QPushButton* RunBar::runButton() const { return ui_->run; }
QPushButton* RunBar::sweepButton() const { return ui_->sweep; }
QPushButton* RunBar::cancelButton() const { return ui_->cancel; }
QLabel* RunBar::statusLabel() const { return ui_->status; }

void RunBar::setAllowed(bool run_allowed, bool sweep_allowed, const QString& why_not) {
  run_allowed_ = run_allowed;
  sweep_allowed_ = sweep_allowed;
  ui_->run->setEnabled(!busy_ && run_allowed_);
  ui_->sweep->setEnabled(!busy_ && sweep_allowed_);
  if (!busy_) showMessage(why_not);
}

void RunBar::setBusy(bool busy) {
  busy_ = busy;
  ui_->run->setEnabled(!busy && run_allowed_);
  ui_->sweep->setEnabled(!busy && sweep_allowed_);
  ui_->cancel->setEnabled(busy);
}

void RunBar::showProgress(quint64 done, quint64 total, double elapsed_s) {
  const double fraction = total ? static_cast<double>(done) / static_cast<double>(total) : 0.0;
  const double rate = elapsed_s > 0 ? static_cast<double>(done) / elapsed_s : 0.0;
  const double left_s = rate > 0 ? static_cast<double>(total - done) / rate : 0.0;
  // QProgressBar::setValue repaints at once, outside the event loop's coalescing, and with an
  // OpenGL widget in the window every paint recomposes the whole window (10–20 ms with software
  // OpenGL). Updates held off, the new text and value arrive as one ordinary update.
  ui_->progress->setUpdatesEnabled(false);
  ui_->progress->setFormat(tr("%1 / %2 trials, %3 s left").arg(done).arg(total).arg(left_s, 0, 'f', 1));
  ui_->progress->setValue(static_cast<int>(1000 * fraction));
  ui_->progress->setUpdatesEnabled(true);  // schedules the one update
}

void RunBar::showMessage(const QString& message) { ui_->status->setText(message); }

void RunBar::retranslate() {
  ui_->retranslateUi(this);
  if (ui_->progress->value() == 0) ui_->progress->setFormat(tr("idle"));
}

void RunBar::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

}  // namespace compensim::widgets

#include "run_bar.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

namespace compensim::widgets {

RunBar::RunBar(QWidget* parent)
    : QWidget(parent), run_(new QPushButton), sweep_(new QPushButton), cancel_(new QPushButton),
      progress_(new QProgressBar), status_(new QLabel) {
  auto* column = new QVBoxLayout(this);
  auto* row = new QHBoxLayout;
  run_->setObjectName(QStringLiteral("run"));
  sweep_->setObjectName(QStringLiteral("sweep"));
  cancel_->setObjectName(QStringLiteral("cancel"));
  run_->setDefault(true);
  row->addWidget(run_);
  row->addWidget(sweep_);
  row->addWidget(cancel_);
  row->addWidget(progress_, 1);
  column->addLayout(row);
  status_->setWordWrap(true);
  status_->setObjectName(QStringLiteral("run-status"));
  column->addWidget(status_);
  progress_->setRange(0, 1000);
  progress_->setValue(0);
  progress_->setTextVisible(true);
  cancel_->setEnabled(false);
  connect(run_, &QPushButton::clicked, this, &RunBar::runRequested);
  connect(sweep_, &QPushButton::clicked, this, &RunBar::sweepRequested);
  connect(cancel_, &QPushButton::clicked, this, &RunBar::cancelRequested);
  retranslate();
}

void RunBar::setAllowed(bool run_allowed, bool sweep_allowed, const QString& why_not) {
  run_allowed_ = run_allowed;
  sweep_allowed_ = sweep_allowed;
  run_->setEnabled(!busy_ && run_allowed_);
  sweep_->setEnabled(!busy_ && sweep_allowed_);
  if (!busy_) showMessage(why_not);
}

void RunBar::setBusy(bool busy) {
  busy_ = busy;
  run_->setEnabled(!busy && run_allowed_);
  sweep_->setEnabled(!busy && sweep_allowed_);
  cancel_->setEnabled(busy);
}

void RunBar::showProgress(quint64 done, quint64 total, double elapsed_s) {
  const double fraction = total ? static_cast<double>(done) / static_cast<double>(total) : 0.0;
  const double rate = elapsed_s > 0 ? static_cast<double>(done) / elapsed_s : 0.0;
  const double left_s = rate > 0 ? static_cast<double>(total - done) / rate : 0.0;
  // QProgressBar::setValue repaints at once, outside the event loop's coalescing, and with an
  // OpenGL widget in the window every paint recomposes the whole window (10–20 ms with software
  // OpenGL). Updates held off, the new text and value arrive as one ordinary update.
  progress_->setUpdatesEnabled(false);
  progress_->setFormat(tr("%1 / %2 trials, %3 s left").arg(done).arg(total).arg(left_s, 0, 'f', 1));
  progress_->setValue(static_cast<int>(1000 * fraction));
  progress_->setUpdatesEnabled(true);  // schedules the one update
}

void RunBar::showMessage(const QString& message) { status_->setText(message); }

void RunBar::retranslate() {
  run_->setText(tr("Run"));
  run_->setToolTip(tr("One Monte Carlo study of the scenario"));
  sweep_->setText(tr("Sweep"));
  sweep_->setToolTip(tr("A study at every value of the sweep parameter(s)"));
  cancel_->setText(tr("Cancel"));
  if (progress_->value() == 0) progress_->setFormat(tr("idle"));
}

void RunBar::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

}  // namespace compensim::widgets

// Run / Sweep / Cancel, the progress bar with trials done and time left, and a line that
// explains in words why the buttons are disabled (an invalid field, a degenerate plan).
#pragma once

#include <chrono>

#include <QWidget>

class QLabel;
class QProgressBar;
class QPushButton;

namespace compensim::widgets {

class RunBar : public QWidget {
  Q_OBJECT

 public:
  explicit RunBar(QWidget* parent = nullptr);

  QPushButton* runButton() const { return run_; }
  QPushButton* sweepButton() const { return sweep_; }
  QPushButton* cancelButton() const { return cancel_; }
  QLabel* statusLabel() const { return status_; }

  /// Whether a run / a sweep may start, and why not (shown under the buttons).
  void setAllowed(bool run_allowed, bool sweep_allowed, const QString& why_not);
  void setBusy(bool busy);
  void showProgress(quint64 done, quint64 total, double elapsed_s);
  void showMessage(const QString& message);

 signals:
  void runRequested();
  void sweepRequested();
  void cancelRequested();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslate();
  QPushButton* run_;
  QPushButton* sweep_;
  QPushButton* cancel_;
  QProgressBar* progress_;
  QLabel* status_;
  bool busy_ = false, run_allowed_ = true, sweep_allowed_ = true;
};

}  // namespace compensim::widgets

// Run / Sweep / Cancel, the progress bar with trials done and time left (and, once a
// computation has ended, whether it finished or was cancelled), and above them a line that
// explains in words why the buttons are disabled (an invalid field, a degenerate plan). The
// layout is run_bar.ui (Qt Designer); this class gives it its behaviour.
#pragma once

#include <memory>

#include <QWidget>

class QLabel;
class QPushButton;

namespace compensim::widgets {
namespace Ui {
class RunBar;
}

class RunBar : public QWidget {
  Q_OBJECT

 public:
  explicit RunBar(QWidget* parent = nullptr);
  ~RunBar() override;

  QPushButton* runButton() const;
  QPushButton* sweepButton() const;
  QPushButton* cancelButton() const;
  QLabel* statusLabel() const;

  /// Whether a run / a sweep may start, and why not (shown under the buttons).
  /// `details`, when given, is the status line's tooltip (the reasons in full, docs/gui.md).
  void setAllowed(bool run_allowed, bool sweep_allowed, const QString& why_not, const QString& details = {});
  /// Busy: a computation has started, and the bar says so until its first progress (what an
  /// earlier one ended with, "cancelled", is not this one's).
  void setBusy(bool busy);
  void showProgress(quint64 done, quint64 total, double elapsed_s);
  /// A computation ended after `done` of `total` trials, finished or cancelled.
  void showEnded(quint64 done, quint64 total, bool cancelled);
  /// Nothing has run, or the last start failed.
  void showIdle();
  void showMessage(const QString& message);

 signals:
  void runRequested();
  void sweepRequested();
  void cancelRequested();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslate();

  /// Lines of text the message above the buttons may take before the bar grows (one line per
  /// degenerate estimator is common): the buttons sit at the bottom and never move, and the
  /// usual messages come and go without resizing the tabs above either.
  static constexpr int kReservedMessageLines = 2;

  std::unique_ptr<Ui::RunBar> ui_;
  bool busy_ = false, run_allowed_ = true, sweep_allowed_ = true;
};

}  // namespace compensim::widgets

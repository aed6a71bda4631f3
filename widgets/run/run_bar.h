// Run / Sweep / Cancel, the progress bar with trials done and time left, and a line that
// explains in words why the buttons are disabled (an invalid field, a degenerate plan).
// The layout is run_bar.ui (Qt Designer); this class gives it its behaviour.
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
  std::unique_ptr<Ui::RunBar> ui_;
  bool busy_ = false, run_allowed_ = true, sweep_allowed_ = true;
};

}  // namespace compensim::widgets

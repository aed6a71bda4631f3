// The progress bar of a computation that runs trials (the Run bar's runs and sweeps, the Budget
// tab's budget): while it runs, trials done of all and the time left; once it has ended, the
// trials it did and whether it finished (with its time, where given) or was cancelled. Its text
// follows the interface's language.
#pragma once

#include <QProgressBar>

namespace compensim::widgets {

class TrialsProgressBar : public QProgressBar {
  Q_OBJECT

 public:
  explicit TrialsProgressBar(QWidget* parent = nullptr);

  /// Nothing has run, or the last start failed.
  void showIdle();
  /// A computation has started: "starting…" until its first progress (what an earlier one ended
  /// with, "cancelled", is not this one's).
  void showStarting();
  void showProgress(quint64 done, quint64 total, double elapsed_s);
  /// It ended after `done` of `total` trials; `elapsed_s` < 0: no time is shown.
  void showEnded(quint64 done, quint64 total, bool cancelled, double elapsed_s = -1);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  /// The text and value for the state below, in the current language.
  void showPhase();

  enum class Phase { Idle, Starting, Running, Finished, Cancelled } phase_ = Phase::Idle;
  quint64 done_ = 0, total_ = 0;
  double left_s_ = 0, elapsed_s_ = -1;
};

}  // namespace compensim::widgets

// Every quantity × estimator of one study: true, mean, bias, std, relative RMS % and its 95 %
// interval, chained and per stage; copy to the clipboard as tab-separated text. For a sweep,
// a selector picks the point shown. The layout is results_panel.ui (Qt Designer).
#pragma once

#include <memory>
#include <optional>

#include <QWidget>

#include "compensim/monte_carlo.h"
#include "compensim/sweep.h"

class QTableWidget;

namespace compensim::widgets {
namespace Ui {
class ResultsPanel;
}

class ResultsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ResultsPanel(QWidget* parent = nullptr);
  ~ResultsPanel() override;
  void showStudy(const StudyResult& result);
  /// A sweep: the point selector lists its points; `ready` of them have arrived.
  void showSweep(const SweepResult& sweep, std::size_t ready);
  QTableWidget* table() const;
  /// The table as tab-separated text (what Copy puts on the clipboard).
  QString tableText() const;

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void fill(const StudyResult& result);
  void showPoint(int index);
  /// Everything shown is built from translated labels: a language change rebuilds it.
  void retranslate();

  std::unique_ptr<Ui::ResultsPanel> ui_;
  std::optional<StudyResult> study_;  ///< what is shown: a study, or a sweep's points
  std::optional<SweepResult> sweep_;
  std::size_t ready_ = 0;
};

}  // namespace compensim::widgets

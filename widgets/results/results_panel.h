// Every quantity × estimator of one study: true, mean, bias, std, relative RMS % and its 95 %
// interval, chained and per stage; copy to the clipboard as tab-separated text. For a sweep,
// a selector picks the point shown.
#pragma once

#include <optional>

#include <QWidget>

#include "compensim/monte_carlo.h"
#include "compensim/sweep.h"

class QComboBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace compensim::widgets {

class ResultsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ResultsPanel(QWidget* parent = nullptr);
  void showStudy(const StudyResult& result);
  /// A sweep: the point selector lists its points; `ready` of them have arrived.
  void showSweep(const SweepResult& sweep, std::size_t ready);
  QTableWidget* table() const { return table_; }
  /// The table as tab-separated text (what Copy puts on the clipboard).
  QString tableText() const;

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void fill(const StudyResult& result);
  void retranslate();

  QLabel* caption_;
  QComboBox* point_;
  QPushButton* copy_;
  QTableWidget* table_;
  std::optional<SweepResult> sweep_;
};

}  // namespace compensim::widgets

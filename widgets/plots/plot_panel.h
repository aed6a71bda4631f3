// The error-against-parameter plot with its controls: chained or per-stage view, which
// quantities, log or linear y, the slice of a 2-D sweep, and Save as PNG/SVG/PDF.
#pragma once

#include <optional>
#include <vector>

#include <QWidget>

#include "compensim/sweep.h"
#include "error_plot.h"

class QCheckBox;
class QComboBox;
class QHBoxLayout;
class QPushButton;

namespace compensim::widgets {

class PlotPanel : public QWidget {
  Q_OBJECT

 public:
  explicit PlotPanel(QWidget* parent = nullptr);
  /// Shows a sweep whose first `ready` points have arrived (call again as more arrive).
  void showSweep(const SweepResult& sweep, std::size_t ready);
  ErrorPlot* plot() const { return plot_; }
  QComboBox* viewBox() const { return view_; }
  QCheckBox* logBox() const { return log_; }
  /// Save the plot to `path` (PNG/SVG/PDF by suffix); false on error.
  bool saveTo(const QString& path) const;

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void rebuildQuantityBoxes();
  /// The second parameter's values in the slice selector, in the current language.
  void fillSliceLabels();
  void redraw();
  void retranslate();

  ErrorPlot* plot_;
  QComboBox* view_;
  QComboBox* slice_;
  QCheckBox* log_;
  QPushButton* save_;
  QHBoxLayout* quantity_row_;
  std::vector<std::pair<std::string, QCheckBox*>> quantity_boxes_;
  std::optional<SweepResult> sweep_;
  std::size_t ready_ = 0;
};

}  // namespace compensim::widgets

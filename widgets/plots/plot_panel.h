// The error-against-parameter plot with its controls: chained or per-stage view, which
// quantities, log or linear y, the slice of a 2-D sweep, and Save as PNG/SVG/PDF. It plots the
// latest computation of a ResultModel when that is a sweep, and says what it is either way.
#pragma once

#include <cstdint>
#include <vector>

#include <QWidget>

#include "compensim/sweep.h"
#include "plots/error_plot.h"

class QCheckBox;
class QComboBox;
class QHBoxLayout;
class QPushButton;

namespace compensim::widgets {

class RedrawWhenShown;
class ResultCaption;
class ResultModel;

class PlotPanel : public QWidget {
  Q_OBJECT

 public:
  explicit PlotPanel(const ResultModel* results, QWidget* parent = nullptr);
  ErrorPlot* plot() const { return plot_; }
  QComboBox* viewBox() const { return view_; }
  QCheckBox* logBox() const { return log_; }
  /// Shows or hides the accuracy limit's curves.
  QCheckBox* limitBox() const { return limit_; }
  /// Save the plot to `path` (PNG/SVG/PDF by suffix); false on error.
  bool saveTo(const QString& path) const;

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void rebuildQuantityBoxes();
  /// The second parameter's values in the slice selector, in the current language.
  void fillSliceLabels();
  /// Follows the model: a new sweep resets the slice selector; anything but a sweep clears the plot.
  void showLatest();
  void redraw();
  void retranslate();
  QString hintText() const;  ///< before the first computation: how to make a sweep
  QString runText() const;   ///< when the latest computation is a run

  const ResultModel* results_;
  ResultCaption* caption_;
  RedrawWhenShown* redraw_;
  std::uint64_t shown_serial_ = 0;  ///< the sweep the slice selector lists

  ErrorPlot* plot_;
  QComboBox* view_;
  QComboBox* slice_;
  QCheckBox* log_;
  QCheckBox* limit_;
  QPushButton* save_;
  QHBoxLayout* quantity_row_;
  std::vector<std::pair<std::string, QCheckBox*>> quantity_boxes_;
};

}  // namespace compensim::widgets

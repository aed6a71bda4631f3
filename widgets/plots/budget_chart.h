// The error budget's chart (METHOD.md §8): one stacked bar per chained quantity, a segment per
// error source. Segments stack the shares, share_s × quadrature, so a bar's height is the
// quadrature sum sqrt(Σ rms_s²); the full run's value is a marker on each bar, so a gap between
// the two is seen, not hidden. The same class draws on screen and into PNG for the report.
#pragma once

#include <memory>
#include <optional>

#include <qwt_plot.h>
#include <QSize>
#include <QString>
#include <QStringList>
#include <QVector>

#include "compensim/error_budget.h"

class QwtPlotCurve;
class QwtPlotMultiBarChart;
class QwtPlotTextLabel;

namespace compensim::widgets {

/// Which numbers the bars show: the one-source Monte Carlo runs, or the one-source bounds.
enum class BudgetBasis { MonteCarlo, Bound };

class BudgetChart : public QwtPlot {
  Q_OBJECT

 public:
  explicit BudgetChart(QWidget* parent = nullptr);

  /// Shows `estimator`'s budget (Monte Carlo) or the bound's; an unidentifiable bound shows a note.
  void setBudget(const ErrorBudget& budget, EstimatorKind estimator, BudgetBasis basis);
  void clearBudget();
  /// Shown in the middle of the canvas while there are no bars.
  void setEmptyText(const QString& text);

  /// As drawn, for tests and the report: the quantities along x, the sources stacked, each
  /// bar's segments (one per source, in sources' order), and each bar's full-run marker.
  QStringList quantities() const { return quantities_; }
  const std::vector<ErrorSource>& sources() const { return sources_; }
  QVector<QVector<double>> segments() const { return segments_; }
  QVector<double> fullValues() const { return full_; }

  /// A source's name as the chart's legend writes it ("magnetometer ΔT").
  static QString sourceLabel(ErrorSource source);

  /// Writes the chart to `path` as PNG, exactly size_px. false on error.
  bool exportTo(const QString& path, QSize size_px) const;

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void redraw();

  std::optional<ErrorBudget> budget_;
  EstimatorKind estimator_ = EstimatorKind::Paper;
  BudgetBasis basis_ = BudgetBasis::MonteCarlo;
  QString empty_text_;
  QStringList quantities_;
  std::vector<ErrorSource> sources_;
  QVector<QVector<double>> segments_;
  QVector<double> full_;
  QwtPlotMultiBarChart* bars_;
  QwtPlotCurve* full_markers_;
  QwtPlotTextLabel* note_;
};

}  // namespace compensim::widgets

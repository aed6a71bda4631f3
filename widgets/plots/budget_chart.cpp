#include "plots/budget_chart.h"

#include <cmath>

#include <qwt_column_symbol.h>
#include <qwt_legend.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_multi_barchart.h>
#include <qwt_plot_renderer.h>
#include <qwt_plot_textlabel.h>
#include <qwt_scale_div.h>
#include <qwt_scale_draw.h>
#include <qwt_symbol.h>
#include <QEvent>
#include <QImage>
#include <QPainter>

#include "plots/write_bytes.h"

namespace compensim::widgets {
namespace {

/// Quantity names under the bars, at x = 0, 1, 2, …
class QuantityScaleDraw : public QwtScaleDraw {
 public:
  explicit QuantityScaleDraw(QStringList names) : names_(std::move(names)) {}
  QwtText label(double value) const override {
    const int i = static_cast<int>(std::lround(value));
    if (std::fabs(value - i) > 1e-9 || i < 0 || i >= names_.size()) return {};
    return QwtText(names_[i]);
  }

 private:
  QStringList names_;
};

/// One colour per source, the same on screen and in the report.
QColor sourceColor(ErrorSource source) {
  switch (source) {
    case ErrorSource::Magnetometer:
      return QColor(0x1f, 0x77, 0xb4);
    case ErrorSource::DfmAngle:
      return QColor(0xff, 0x7f, 0x0e);
    case ErrorSource::Gyro:
      return QColor(0x2c, 0xa0, 0x2c);
    case ErrorSource::Motion:
      return QColor(0x94, 0x67, 0xbd);
    // Each error process in a lighter shade of its instrument's colour.
    case ErrorSource::MagnetometerBias:
      return QColor(0x17, 0xbe, 0xcf);
    case ErrorSource::MagnetometerScale:
      return QColor(0xae, 0xc7, 0xe8);
    case ErrorSource::DfmQuantisation:
      return QColor(0xff, 0xbb, 0x78);
    case ErrorSource::GyroBias:
      return QColor(0x98, 0xdf, 0x8a);
    case ErrorSource::GyroMarkov:
      return QColor(0xbc, 0xbd, 0x22);
  }
  return Qt::gray;
}

}  // namespace

BudgetChart::BudgetChart(QWidget* parent)
    : QwtPlot(parent),
      bars_(new QwtPlotMultiBarChart),
      full_markers_(new QwtPlotCurve),
      note_(new QwtPlotTextLabel) {
  setCanvasBackground(Qt::white);
  insertLegend(new QwtLegend, QwtPlot::RightLegend);
  auto* grid = new QwtPlotGrid;
  grid->enableX(false);
  grid->setMajorPen(QColor(0xdd, 0xdd, 0xdd), 0, Qt::DotLine);
  grid->attach(this);
  bars_->setStyle(QwtPlotMultiBarChart::Stacked);
  bars_->setLayoutPolicy(QwtPlotMultiBarChart::ScaleSamplesToAxes);  // hint in x units: 0.6 of a slot
  bars_->setLayoutHint(0.6);
  bars_->attach(this);
  // The full run's value on each bar: a bold horizontal tick, drawn over the stack.
  full_markers_->setStyle(QwtPlotCurve::NoCurve);
  full_markers_->setSymbol(new QwtSymbol(QwtSymbol::HLine, QBrush(), QPen(Qt::black, 3), QSize(36, 3)));
  full_markers_->setZ(bars_->z() + 1);
  full_markers_->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
  full_markers_->attach(this);
  note_->setZ(full_markers_->z() + 1);
  note_->attach(this);
  redraw();
}

QString BudgetChart::sourceLabel(ErrorSource source) {
  switch (source) {
    case ErrorSource::Magnetometer:
      return tr("magnetometer ΔT");
    case ErrorSource::DfmAngle:
      return tr("DFM angle ΔA");
    case ErrorSource::Gyro:
      return tr("gyro ΔG");
    case ErrorSource::Motion:
      return tr("carrier motion (model error)");
    case ErrorSource::MagnetometerBias:
      return tr("magnetometer bias");
    case ErrorSource::MagnetometerScale:
      return tr("magnetometer scale factor");
    case ErrorSource::DfmQuantisation:
      return tr("DFM encoder quantisation");
    case ErrorSource::GyroBias:
      return tr("gyro bias");
    case ErrorSource::GyroMarkov:
      return tr("gyro Gauss–Markov drift");
  }
  return {};
}

void BudgetChart::setBudget(const ErrorBudget& budget, EstimatorKind estimator, BudgetBasis basis) {
  budget_ = budget;
  estimator_ = estimator;
  basis_ = basis;
  redraw();
}

void BudgetChart::clearBudget() {
  budget_.reset();
  redraw();
}

void BudgetChart::setEmptyText(const QString& text) {
  empty_text_ = text;
  redraw();
}

void BudgetChart::redraw() {
  quantities_.clear();
  sources_.clear();
  segments_.clear();
  full_.clear();
  QString note = empty_text_;
  const std::vector<BudgetLine>* lines = nullptr;
  if (budget_) {
    if (basis_ == BudgetBasis::Bound) {
      if (!budget_->bound.unidentifiable.empty())
        note = tr("The plan is unidentifiable, so there is no bound to split by source: %1")
                   .arg(QString::fromStdString(budget_->bound.unidentifiable));
      else
        lines = &budget_->bound.lines;
    } else if (const EstimatorBudget* e = budget_->estimator(estimator_)) {
      if (const BudgetView* v = e->view(ResultView::Chained)) lines = &v->lines;
    } else {
      note = tr("This budget has no results for %1: run it with that estimator selected.")
                 .arg(QString::fromUtf8(to_string(estimator_)));
    }
  }
  std::vector<std::size_t> source_index;
  if (lines) {
    note.clear();
    for (std::size_t s = 0; s < budget_->sources.size(); ++s)
      if (basis_ == BudgetBasis::MonteCarlo || source_has_bound_term(budget_->sources[s])) {
        sources_.push_back(budget_->sources[s]);
        source_index.push_back(s);
      }
    QVector<QwtSetSample> samples;
    QVector<QPointF> markers;
    for (std::size_t q = 0; q < lines->size(); ++q) {
      const BudgetLine& line = (*lines)[q];
      quantities_ << QString::fromStdString(line.quantity);
      // METHOD.md §8: share_s = rms_s² / Σ rms_s²; stacked as share_s · quadrature, the
      // segments add up to the quadrature sum.
      QVector<double> stack;
      for (std::size_t s : source_index) {
        const double share = line.share[s];
        stack << (std::isfinite(share) ? share * line.quadrature_pct : 0.0);
      }
      segments_ << stack;
      full_ << line.full_pct;
      samples << QwtSetSample(static_cast<double>(q), stack);
      markers << QPointF(static_cast<double>(q), line.full_pct);
    }
    bars_->setSamples(samples);
    full_markers_->setSamples(markers);
  } else {
    bars_->setSamples(QVector<QwtSetSample>());
    full_markers_->setSamples(QVector<QPointF>());
  }
  QList<QwtText> titles;
  for (std::size_t k = 0; k < sources_.size(); ++k) {
    titles << QwtText(sourceLabel(sources_[k]));
    auto* symbol = new QwtColumnSymbol(QwtColumnSymbol::Box);
    // No frame: a framed segment of zero height would still show as a band as thick as a few
    // per cent, making an absent source look present.
    symbol->setFrameStyle(QwtColumnSymbol::NoFrame);
    symbol->setPalette(QPalette(sourceColor(sources_[k])));
    bars_->setSymbol(static_cast<int>(k), symbol);
  }
  bars_->setBarTitles(titles);
  bars_->legendChanged();  // Qwt does not refresh the legend for new bar titles by itself
  full_markers_->setTitle(basis_ == BudgetBasis::Bound ? tr("bound, all sources")
                                                       : tr("full run, all sources"));
  full_markers_->setVisible(lines != nullptr);
  // The budget's answer in words (METHOD.md §8): the source with the largest share of the field.
  QString dominant;
  if (lines)
    for (const BudgetLine& line : *lines)
      if (line.quantity == "field")
        if (const auto s = line.dominant())
          dominant = tr("Largest share of the field error:\n%1 (%2 %)")
                         .arg(sourceLabel(budget_->sources[*s]))
                         .arg(100 * line.share[*s], 0, 'g', 3);
  QwtText title(dominant);
  title.setFont(axisTitle(QwtPlot::yLeft).font());
  setTitle(title);

  QwtText text(note);
  text.setColor(Qt::darkGray);
  note_->setText(text);
  setAxisScaleDraw(QwtPlot::xBottom, new QuantityScaleDraw(quantities_));
  QList<double> ticks;
  for (int i = 0; i < quantities_.size(); ++i) ticks << i;
  setAxisScaleDiv(QwtPlot::xBottom, QwtScaleDiv(-0.5, std::max(0.5, quantities_.size() - 0.5),
                                                QList<double>(), QList<double>(), ticks));
  setAxisAutoScale(QwtPlot::yLeft, true);
  updateAxes();
  setAxisTitle(QwtPlot::yLeft,
               basis_ == BudgetBasis::Bound ? tr("bound, relative %") : tr("relative RMS error, %"));
  setAxisTitle(QwtPlot::xBottom, tr("quantity (chained: the whole method)"));
  replot();
}

bool BudgetChart::exportTo(const QString& path, QSize size_px) const {
  QwtPlotRenderer renderer;
  renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, false);
  renderer.setDiscardFlag(QwtPlotRenderer::DiscardCanvasFrame, true);
  QImage image(size_px, QImage::Format_ARGB32);
  image.fill(Qt::white);
  {
    QPainter painter(&image);
    renderer.render(const_cast<BudgetChart*>(this), &painter, QRectF(QPointF(0, 0), QSizeF(size_px)));
  }
  return writeBytes(path, pngBytes(image));
}

void BudgetChart::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) redraw();
  QwtPlot::changeEvent(event);
}

}  // namespace compensim::widgets

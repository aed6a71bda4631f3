#include "results_panel.h"

#include <cmath>

#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "compensim/result_views.h"
#include "param_labels.h"

namespace compensim::widgets {
namespace {

/// A cell showing `value` rounded, holding the exact double under Qt::UserRole (tests, copy).
QTableWidgetItem* number_cell(double value, int precision) {
  auto* item = new QTableWidgetItem(std::isfinite(value) ? QString::number(value, 'g', precision) : QStringLiteral("–"));
  item->setData(Qt::UserRole, value);
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  item->setFlags(item->flags() & ~Qt::ItemIsEditable);
  return item;
}

QTableWidgetItem* text_cell(const QString& text) {
  auto* item = new QTableWidgetItem(text);
  item->setFlags(item->flags() & ~Qt::ItemIsEditable);
  return item;
}

}  // namespace

ResultsPanel::ResultsPanel(QWidget* parent)
    : QWidget(parent), caption_(new QLabel), point_(new QComboBox), copy_(new QPushButton), table_(new QTableWidget) {
  auto* column = new QVBoxLayout(this);
  auto* row = new QHBoxLayout;
  row->addWidget(caption_, 1);
  row->addWidget(point_);
  row->addWidget(copy_);
  column->addLayout(row);
  column->addWidget(table_, 1);
  point_->setVisible(false);
  table_->setColumnCount(10);
  table_->verticalHeader()->setVisible(false);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setObjectName(QStringLiteral("results-table"));
  connect(copy_, &QPushButton::clicked, this, [this] { QApplication::clipboard()->setText(tableText()); });
  connect(point_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this](int index) {
    if (sweep_ && index >= 0 && static_cast<std::size_t>(index) < sweep_->points.size()) fill(sweep_->points[static_cast<std::size_t>(index)].result);
  });
  retranslate();
}

void ResultsPanel::showStudy(const StudyResult& result) {
  sweep_.reset();
  point_->setVisible(false);
  caption_->setText(tr("%1: %2 trials, seed %3, %4 s").arg(QString::fromStdString(result.scenario.name)).arg(result.trials_done)
                        .arg(result.scenario.seed).arg(result.elapsed_s, 0, 'f', 2) +
                    (result.cancelled ? tr(" (cancelled)") : QString()));
  fill(result);
}

void ResultsPanel::showSweep(const SweepResult& sweep, std::size_t ready) {
  const int keep = point_->currentIndex();
  sweep_ = sweep;
  const QSignalBlocker block(point_);
  point_->clear();
  const FieldLabel x = fieldLabel(sweep.spec.first.path);
  for (std::size_t i = 0; i < std::min(ready, sweep.points.size()); ++i) {
    const SweepPoint& p = sweep.points[i];
    QString label = QStringLiteral("%1 = %2 %3").arg(x.name).arg(p.value).arg(x.unit);
    if (p.value2) label += QStringLiteral(", %1 = %2").arg(fieldLabel(sweep.spec.second->path).name).arg(*p.value2);
    point_->addItem(label);
  }
  point_->setVisible(true);
  caption_->setText(tr("Sweep: %1 of %2 points").arg(std::min(ready, sweep.points.size())).arg(sweep.points.size()));
  const int index = keep >= 0 && keep < point_->count() ? keep : point_->count() - 1;
  point_->setCurrentIndex(index);
  if (index >= 0) fill(sweep.points[static_cast<std::size_t>(index)].result);
}

void ResultsPanel::fill(const StudyResult& result) {
  table_->setRowCount(0);
  for (const EstimatorResult& e : result.estimators) {
    if (!e.degenerate.empty()) {
      const int row = table_->rowCount();
      table_->insertRow(row);
      table_->setItem(row, 0, text_cell(QString::fromLatin1(to_string(e.kind))));
      table_->setItem(row, 1, text_cell(tr("degenerate plan: %1").arg(QString::fromStdString(e.degenerate))));
      table_->setSpan(row, 1, 1, 9);
      continue;
    }
    for (ResultView view : all_views())
      for (const std::string& q : view_quantities(view)) {
        const auto summary = error_summary(e, view, q);
        if (!summary) continue;
        const QuantityStats* s = quantity_stats(e, view, q);
        const int row = table_->rowCount();
        table_->insertRow(row);
        const QString unit = quantityUnit(q);
        table_->setItem(row, 0, text_cell(QString::fromLatin1(to_string(e.kind))));
        table_->setItem(row, 1, text_cell(viewLabel(view)));
        table_->setItem(row, 2, text_cell(quantityLabel(q) + (unit.isEmpty() ? QString() : QStringLiteral(", ") + unit)));
        const double nan = std::nan("");
        table_->setItem(row, 3, number_cell(s ? s->truth : nan, 8));
        table_->setItem(row, 4, number_cell(s ? s->mean : nan, 8));
        table_->setItem(row, 5, number_cell(s ? s->bias : nan, 4));
        table_->setItem(row, 6, number_cell(s ? s->std : nan, 4));
        table_->setItem(row, 7, number_cell(summary->rel_rms_pct, 4));
        table_->setItem(row, 8, number_cell(summary->ci95_low_pct, 4));
        table_->setItem(row, 9, number_cell(summary->ci95_high_pct, 4));
      }
  }
  table_->resizeColumnsToContents();
}

QString ResultsPanel::tableText() const {
  QString text;
  for (int c = 0; c < table_->columnCount(); ++c)
    text += (c ? QStringLiteral("\t") : QString()) + table_->horizontalHeaderItem(c)->text();
  text += QLatin1Char('\n');
  for (int r = 0; r < table_->rowCount(); ++r) {
    for (int c = 0; c < table_->columnCount(); ++c) {
      const QTableWidgetItem* item = table_->item(r, c);
      QString cell;
      if (item) cell = item->data(Qt::UserRole).isValid() ? QString::number(item->data(Qt::UserRole).value<double>(), 'g', 17) : item->text();
      text += (c ? QStringLiteral("\t") : QString()) + cell;
    }
    text += QLatin1Char('\n');
  }
  return text;
}

void ResultsPanel::retranslate() {
  table_->setHorizontalHeaderLabels({tr("estimator"), tr("view"), tr("quantity"), tr("true"), tr("mean"), tr("bias"),
                                     tr("std"), tr("rel. RMS, %"), tr("95 % CI low, %"), tr("95 % CI high, %")});
  copy_->setText(tr("Copy table"));
  if (caption_->text().isEmpty()) caption_->setText(tr("No results yet: press Run or Sweep."));
}

void ResultsPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

}  // namespace compensim::widgets

#include "results_panel.h"

#include <cmath>

#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QEvent>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>

#include "compensim/result_views.h"
#include "param_labels.h"
#include "ui_results_panel.h"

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

ResultsPanel::ResultsPanel(QWidget* parent) : QWidget(parent), ui_(std::make_unique<Ui::ResultsPanel>()) {
  ui_->setupUi(this);
  ui_->table->setObjectName(QStringLiteral("results-table"));
  connect(ui_->copy, &QPushButton::clicked, this, [this] { QApplication::clipboard()->setText(tableText()); });
  connect(ui_->point, QOverload<int>::of(&QComboBox::currentIndexChanged), this, &ResultsPanel::showPoint);
  retranslate();
}

ResultsPanel::~ResultsPanel() = default;

QTableWidget* ResultsPanel::table() const { return ui_->table; }

void ResultsPanel::showStudy(const StudyResult& result) {
  study_ = result;
  sweep_.reset();
  ui_->point->setVisible(false);
  ui_->caption->setText(tr("%1: %2 trials, seed %3, %4 s").arg(QString::fromStdString(result.scenario.name)).arg(result.trials_done)
                            .arg(result.scenario.seed).arg(result.elapsed_s, 0, 'f', 2) +
                        (result.cancelled ? tr(" (cancelled)") : QString()));
  fill(result);
}

void ResultsPanel::showSweep(const SweepResult& sweep, std::size_t ready) {
  QComboBox* point = ui_->point;
  const int keep = point->currentIndex();
  study_.reset();
  sweep_ = sweep;
  ready_ = ready;
  const QSignalBlocker block(point);
  point->clear();
  const FieldLabel x = fieldLabel(sweep.spec.first.path);
  for (std::size_t i = 0; i < std::min(ready, sweep.points.size()); ++i) {
    const SweepPoint& p = sweep.points[i];
    QString label = x.withValue(QString::number(p.value));
    if (p.value2) label += QStringLiteral(", ") + fieldLabel(sweep.spec.second->path).withValue(QString::number(*p.value2));
    point->addItem(label);
  }
  point->setVisible(true);
  ui_->caption->setText(tr("Sweep: %1 of %2 points").arg(std::min(ready, sweep.points.size())).arg(sweep.points.size()));
  const int index = keep >= 0 && keep < point->count() ? keep : point->count() - 1;
  point->setCurrentIndex(index);
  showPoint(index);
}

void ResultsPanel::showPoint(int index) {
  if (sweep_ && index >= 0 && static_cast<std::size_t>(index) < sweep_->points.size())
    fill(sweep_->points[static_cast<std::size_t>(index)].result);
}

void ResultsPanel::fill(const StudyResult& result) {
  ui_->table->setRowCount(0);
  for (const EstimatorResult& e : result.estimators) {
    if (!e.degenerate.empty()) {
      const int row = ui_->table->rowCount();
      ui_->table->insertRow(row);
      ui_->table->setItem(row, 0, text_cell(QString::fromLatin1(to_string(e.kind))));
      ui_->table->setItem(row, 1, text_cell(tr("degenerate plan: %1").arg(QString::fromStdString(e.degenerate))));
      ui_->table->setSpan(row, 1, 1, 9);
      continue;
    }
    for (ResultView view : all_views())
      for (const std::string& q : view_quantities(view)) {
        const auto summary = error_summary(e, view, q);
        if (!summary) continue;
        const QuantityStats* s = quantity_stats(e, view, q);
        const int row = ui_->table->rowCount();
        ui_->table->insertRow(row);
        const QString unit = quantityUnit(q);
        ui_->table->setItem(row, 0, text_cell(QString::fromLatin1(to_string(e.kind))));
        ui_->table->setItem(row, 1, text_cell(viewLabel(view)));
        ui_->table->setItem(row, 2, text_cell(quantityLabel(q) + (unit.isEmpty() ? QString() : QStringLiteral(", ") + unit)));
        const double nan = std::nan("");
        ui_->table->setItem(row, 3, number_cell(s ? s->truth : nan, 8));
        ui_->table->setItem(row, 4, number_cell(s ? s->mean : nan, 8));
        ui_->table->setItem(row, 5, number_cell(s ? s->bias : nan, 4));
        ui_->table->setItem(row, 6, number_cell(s ? s->std : nan, 4));
        ui_->table->setItem(row, 7, number_cell(summary->rel_rms_pct, 4));
        ui_->table->setItem(row, 8, number_cell(summary->ci95_low_pct, 4));
        ui_->table->setItem(row, 9, number_cell(summary->ci95_high_pct, 4));
      }
  }
  ui_->table->resizeColumnsToContents();
}

QString ResultsPanel::tableText() const {
  QString text;
  for (int c = 0; c < ui_->table->columnCount(); ++c)
    text += (c ? QStringLiteral("\t") : QString()) + ui_->table->horizontalHeaderItem(c)->text();
  text += QLatin1Char('\n');
  for (int r = 0; r < ui_->table->rowCount(); ++r) {
    for (int c = 0; c < ui_->table->columnCount(); ++c) {
      const QTableWidgetItem* item = ui_->table->item(r, c);
      QString cell;
      if (item) cell = item->data(Qt::UserRole).isValid() ? QString::number(item->data(Qt::UserRole).value<double>(), 'g', 17) : item->text();
      text += (c ? QStringLiteral("\t") : QString()) + cell;
    }
    text += QLatin1Char('\n');
  }
  return text;
}

void ResultsPanel::retranslate() {
  ui_->retranslateUi(this);  // headers, button, tool tips
  if (sweep_) {
    const SweepResult shown = *sweep_;
    showSweep(shown, ready_);
  } else if (study_) {
    const StudyResult shown = *study_;
    showStudy(shown);
  }
  else ui_->caption->setText(tr("No results yet: press Run or Sweep."));
}

void ResultsPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

}  // namespace compensim::widgets

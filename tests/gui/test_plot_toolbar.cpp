// The plot's toolbar (issue 13, item 11; docs/gui.md "Plots"): zoom or pan with the left button,
// reset, copy to the clipboard, export at a chosen size and resolution; the note on CI bars that
// the markers hide; long legend samples.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include <qwt_legend.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_scale_div.h>
#include <qwt_text_label.h>
#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QDockWidget>
#include <QFileInfo>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QPainter>
#include <QPixmap>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>

#include "gui/main_window.h"
#include "gui_test_helpers.h"
#include "plots_qwt/error_plot.h"
#include "plots_qwt/plot_panel.h"
#include "run/run_bar.h"
#include "run/run_controller.h"
#include "run/run_panels.h"

#include <qwt_abstract_legend.h>
#include <QCheckBox>
#include <QComboBox>
#include <QTabWidget>
#include <QTableWidget>
#include "results/result_model.h"
#include "results/results_panel.h"

using namespace compensim;
using namespace compensim::gui;
using namespace compensim::gui::testing;

namespace {

/// A small sweep of the stage-1 step, shown in a real window.
void sweep(MainWindow& w, const QString& trials) {
  w.loadPreset(QStringLiteral("small-object-paper"));
  type_into(w, "trials", trials);
  w.findChild<QLineEdit*>(QStringLiteral("sweep-values"))->setText(QStringLiteral("30, 45, 60"));
  QTest::mouseClick(w.runBar()->sweepButton(), Qt::LeftButton);
  ASSERT_TRUE(wait_idle(w));
  QCoreApplication::processEvents();
}

std::pair<double, double> x_range(const widgets::ErrorPlot* plot) {
  const QwtScaleDiv& div = plot->axisScaleDiv(QwtPlot::xBottom);
  return {div.lowerBound(), div.upperBound()};
}

/// A left drag across the canvas, from `from` to `to` (fractions of its size).
void drag(QWidget* canvas, QPointF from, QPointF to) {
  const QPoint a(static_cast<int>(from.x() * canvas->width()), static_cast<int>(from.y() * canvas->height()));
  const QPoint b(static_cast<int>(to.x() * canvas->width()), static_cast<int>(to.y() * canvas->height()));
  QTest::mousePress(canvas, Qt::LeftButton, Qt::NoModifier, a);
  for (int step = 1; step <= 5; ++step) {
    QMouseEvent move(QEvent::MouseMove, a + (b - a) * step / 5, Qt::LeftButton, Qt::LeftButton,
                     Qt::NoModifier);
    QApplication::sendEvent(canvas, &move);
  }
  QTest::mouseRelease(canvas, Qt::LeftButton, Qt::NoModifier, b);
  QCoreApplication::processEvents();
}

/// A window on screen, at a size where the plot has room.
class PlotToolbar : public ::testing::Test {
 protected:
  void SetUp() override {
    w.resize(1400, 900);
    w.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  }
  MainWindow w;
};

}  // namespace

TEST_F(PlotToolbar, ZoomPanAndResetDoWhatTheySay) {
  sweep(w, QStringLiteral("300"));
  widgets::PlotPanel* panel = w.plotPanel();
  widgets::ErrorPlot* plot = panel->plot();
  const auto whole = x_range(plot);
  EXPECT_TRUE(panel->zoomAction()->isChecked());  // zoom is what a left drag does at first
  drag(plot->canvas(), {0.3, 0.3}, {0.6, 0.7});
  const auto zoomed = x_range(plot);
  EXPECT_GT(zoomed.first, whole.first);
  EXPECT_LT(zoomed.second, whole.second);
  panel->resetAction()->trigger();
  EXPECT_EQ(x_range(plot), whole);

  panel->panAction()->trigger();
  EXPECT_TRUE(panel->panAction()->isChecked());
  EXPECT_FALSE(panel->zoomAction()->isChecked());
  EXPECT_EQ(plot->dragMode(), widgets::ErrorPlot::DragMode::Pan);
  drag(plot->canvas(), {0.6, 0.5}, {0.3, 0.5});  // the view moves right: both ends grow
  const auto panned = x_range(plot);
  EXPECT_GT(panned.first, whole.first);
  EXPECT_GT(panned.second, whole.second);
  EXPECT_NEAR(panned.second - panned.first, whole.second - whole.first, 1e-9 * (whole.second - whole.first));
  panel->resetAction()->trigger();
  EXPECT_EQ(x_range(plot), whole);
}

TEST_F(PlotToolbar, CopyAndExportWriteThePlotAndSaySo) {
  sweep(w, QStringLiteral("300"));
  widgets::PlotPanel* panel = w.plotPanel();
  panel->copyAction()->trigger();
  const QImage copied = QApplication::clipboard()->image();
  EXPECT_EQ(copied.size(), panel->plot()->size());
  EXPECT_TRUE(w.statusBar()->currentMessage().contains(QStringLiteral("clipboard")));

  QTemporaryDir dir;
  // A print-sized PNG: 2400 × 1500 px at 300 dpi, the name given without its extension.
  const QString written = panel->exportTo(dir.filePath(QStringLiteral("figure")), {2400, 1500}, 300);
  EXPECT_EQ(written, dir.filePath(QStringLiteral("figure.png")));
  const QImage png(written);
  ASSERT_FALSE(png.isNull());
  EXPECT_EQ(png.size(), QSize(2400, 1500));
  EXPECT_NEAR(png.dotsPerMeterX() * 0.0254, 300, 0.5);
  EXPECT_TRUE(w.statusBar()->currentMessage().contains(QStringLiteral("figure.png")));
  // The same plot at 96 dpi draws its texts smaller: fewer ink pixels at the same size.
  const QImage screen = panel->plot()->toImage({2400, 1500}, 96);
  const auto ink = [](const QImage& image) {
    long dark = 0;
    for (int y = 0; y < image.height(); y += 2)
      for (int x = 0; x < image.width(); x += 2) dark += qGray(image.pixel(x, y)) < 128;
    return dark;
  };
  EXPECT_GT(ink(png), ink(screen));
  // SVG and PDF take the size at that resolution as their physical size.
  EXPECT_FALSE(panel->exportTo(dir.filePath(QStringLiteral("figure.svg")), {2400, 1500}, 300).isEmpty());
  EXPECT_TRUE(QFileInfo(dir.filePath(QStringLiteral("figure.svg"))).size() > 1000);
}

TEST_F(PlotToolbar, TheNoteSaysWhenTheMarkersHideTheConfidenceIntervals) {
  // 20000 trials: the 95 % CI of each error is about ±1 % of it, well under a marker's 7 px on
  // an axis of a few decades: every bar is hidden.
  sweep(w, QStringLiteral("20000"));
  widgets::ErrorPlot* plot = w.plotPanel()->plot();
  const auto [hidden, drawn] = plot->intervalsHiddenByMarkers();
  EXPECT_GT(drawn, 0);
  EXPECT_EQ(hidden, drawn);
  EXPECT_EQ(plot->intervalNote(), QStringLiteral("95 % CI narrower than the markers at every point"));
  // 20 trials: the intervals are tens of % wide and most bars stand out.
  sweep(w, QStringLiteral("20"));
  const auto [hidden_few, drawn_few] = plot->intervalsHiddenByMarkers();
  EXPECT_LT(hidden_few, drawn_few);
  // Each curve's legend sample is long enough for its dash pattern.
  for (QwtPlotItem* item : plot->itemList(QwtPlotItem::Rtti_PlotCurve))
    EXPECT_GE(item->legendIconSize().width(), 36) << item->title().text().toStdString();
}

// The review of issue 13: after a two-parameter sweep the plot tab showed its slice in half the
// area with no legend. The slice is drawn over the tab's width, with its legend, and the window
// does not widen.
TEST_F(PlotToolbar, ASliceOfATwoParameterSweepFillsThePlotTab) {
  w.resize(1366, 740);
  w.loadPreset(QStringLiteral("small-object-paper"));
  type_into(w, "trials", QStringLiteral("100"));
  w.findChild<QLineEdit*>(QStringLiteral("sweep-values"))->setText(QStringLiteral("30, 45, 60"));
  w.sweepPanel()->secondEnabled()->setChecked(true);
  w.findChild<QLineEdit*>(QStringLiteral("sweep-values2"))->setText(QStringLiteral("0.1, 0.5"));
  const int width_before = w.width();
  QTest::mouseClick(w.runBar()->sweepButton(), Qt::LeftButton);
  ASSERT_TRUE(wait_idle(w));
  w.tabs()->setCurrentWidget(w.plotPanel());
  QTest::qWait(100);
  widgets::ErrorPlot* plot = w.plotPanel()->plot();
  EXPECT_GT(plot->width(), w.plotPanel()->width() * 9 / 10)
      << plot->width() << " of " << w.plotPanel()->width();
  EXPECT_GT(plot->canvas()->width(), plot->width() / 2);
  ASSERT_NE(plot->legend(), nullptr);
  EXPECT_TRUE(plot->legend()->isVisible());
  EXPECT_FALSE(plot->curvePoints(EstimatorKind::Paper, "H").isEmpty());
  EXPECT_EQ(w.width(), width_before);
}

// The review of issue 13: after a sweep, the results table's numbers were cut ("0….").
TEST_F(PlotToolbar, TheResultsTableOfASweepPointShowsWholeNumbers) {
  w.resize(1100, 740);
  w.loadPreset(QStringLiteral("small-object-paper"));
  type_into(w, "trials", QStringLiteral("200"));
  w.findChild<QLineEdit*>(QStringLiteral("sweep-values"))->setText(QStringLiteral("30, 45"));
  w.sweepPanel()->secondEnabled()->setChecked(true);
  w.findChild<QLineEdit*>(QStringLiteral("sweep-values2"))->setText(QStringLiteral("0.1, 1"));
  QTest::mouseClick(w.runBar()->sweepButton(), Qt::LeftButton);
  ASSERT_TRUE(wait_idle(w));
  w.tabs()->setCurrentWidget(w.resultsPanel());
  QTest::qWait(100);
  // And a cancelled sweep whose first points arrived while the table was on screen.
  w.findChild<QLineEdit*>(QStringLiteral("sweep-values"))
      ->setText(QStringLiteral("10, 15, 20, 30, 36, 45, 60, 72"));
  type_into(w, "trials", QStringLiteral("20000"));
  QSignalSpy points(w.controller(), &widgets::RunController::sweepPointReady);
  QTest::mouseClick(w.runBar()->sweepButton(), Qt::LeftButton);
  w.tabs()->setCurrentWidget(w.resultsPanel());
  ASSERT_TRUE(points.wait(30000));
  w.controller()->cancel();
  ASSERT_TRUE(wait_idle(w));
  w.tabs()->setCurrentWidget(w.resultsPanel());
  auto* point = w.resultsPanel()->findChild<QComboBox*>(QStringLiteral("point"));
  ASSERT_TRUE(point);
  for (int i = 0; i < point->count(); ++i)
    if (!point->itemText(i).contains(QStringLiteral("not computed")) &&
        !point->itemText(i).contains(QStringLiteral("cancelled"))) {
      point->setCurrentIndex(i);
      break;
    }
  QTest::qWait(100);
  auto* table = w.resultsPanel()->findChild<QTableWidget*>(QStringLiteral("results-table"));
  ASSERT_TRUE(table);
  ASSERT_GT(table->rowCount(), 5);
  QStringList cut;
  for (int row = 0; row < table->rowCount(); ++row)
    for (int column = 0; column < table->columnCount(); ++column) {
      const QTableWidgetItem* item = table->item(row, column);
      if (!item || table->columnSpan(row, column) > 1) continue;
      const int needed = table->fontMetrics().horizontalAdvance(item->text());
      if (table->columnWidth(column) < needed)
        cut << QStringLiteral("(%1, %2) '%3': %4 < %5")
                   .arg(row)
                   .arg(column)
                   .arg(item->text())
                   .arg(table->columnWidth(column))
                   .arg(needed);
    }
  EXPECT_TRUE(cut.isEmpty()) << cut.mid(0, 6).join(QStringLiteral("; ")).toStdString();
}

// Issue 21, item 9: Copy put an image with a cut legend on the clipboard, drawn at the widget's
// size, while Export drew another at its own. Copy is the PNG Export writes, pixel for pixel.
TEST_F(PlotToolbar, CopyIsTheImageExportWrites) {
  sweep(w, QStringLiteral("200"));
  widgets::PlotPanel* panel = w.plotPanel();
  QSettings settings;
  settings.setValue(QStringLiteral("plotExport/width_px"), 1000);
  settings.setValue(QStringLiteral("plotExport/height_px"), 640);
  settings.setValue(QStringLiteral("plotExport/dpi"), 150);
  QTemporaryDir dir;
  const QString written = panel->exportTo(dir.filePath(QStringLiteral("plot.png")), {1000, 640}, 150);
  ASSERT_FALSE(written.isEmpty());
  panel->copyAction()->trigger();
  const QImage copied = QApplication::clipboard()->image().convertToFormat(QImage::Format_ARGB32);
  const QImage exported = QImage(written).convertToFormat(QImage::Format_ARGB32);
  ASSERT_EQ(copied.size(), QSize(1000, 640));
  ASSERT_EQ(exported.size(), copied.size());
  long differing = 0;
  for (int y = 0; y < copied.height(); ++y)
    for (int x = 0; x < copied.width(); ++x) differing += copied.pixel(x, y) != exported.pixel(x, y);
  EXPECT_EQ(differing, 0);
  for (const char* key : {"plotExport/width_px", "plotExport/height_px", "plotExport/dpi"})
    settings.remove(QString::fromLatin1(key));
}

// Issue 21, item 5: after a 2-D sweep with the stale note on, the caption wrapped into a column
// 6 to 14 lines tall beside the toolbar, the plot shrank to about 230 px, the title lost both
// ends, and the rotated "ill-conditioned" and "no paper-pm" labels lay over the curves.
TEST_F(PlotToolbar, ATwoParameterSweepWithAStaleNoteKeepsThePlotsHeightAndItsWords) {
  w.resize(1366, 708);
  w.loadPreset(QStringLiteral("large-object-paper"));
  type_into(w, "trials", QStringLiteral("100"));
  w.monteCarloPanel()->estimatorBox(EstimatorKind::Refined)->setChecked(false);
  w.monteCarloPanel()->estimatorBox(EstimatorKind::Joint)->setChecked(false);
  w.findChild<QLineEdit*>(QStringLiteral("sweep-values"))->setText(QStringLiteral("60, 75"));
  w.sweepPanel()->secondEnabled()->setChecked(true);
  w.findChild<QLineEdit*>(QStringLiteral("sweep-values2"))->setText(QStringLiteral("0.1, 0.5"));
  QTest::mouseClick(w.runBar()->sweepButton(), Qt::LeftButton);
  ASSERT_TRUE(wait_idle(w));
  type_into(w, "errors.gyro_deg", QStringLiteral("0.3"));  // the stale note
  for (QDockWidget* dock : w.findChildren<QDockWidget*>()) dock->show();
  for (const char* code : {"en", "ru"}) {
    w.setLanguage(QString::fromLatin1(code));
    w.tabs()->setCurrentWidget(w.plotPanel());
    QTest::qWait(150);
    widgets::PlotPanel* panel = w.plotPanel();
    widgets::ErrorPlot* plot = panel->plot();
    ASSERT_FALSE(w.results()->staleNote().isEmpty());
    // The caption wraps over the tab's width: a few lines, not a column.
    auto* caption = panel->findChild<QLabel*>(QStringLiteral("caption"));
    ASSERT_NE(caption, nullptr);
    EXPECT_LE(caption->height(), 4 * caption->fontMetrics().lineSpacing() + 12) << code;
    // The canvas keeps at least a fifth of the tab's height, at 1366 × 708 with the sweep's two
    // axes and the dock open, in Russian's longer words too (before: 0 of 393 px).
    EXPECT_GE(plot->canvas()->height(), panel->height() / 5)
        << code << ": canvas " << plot->canvas()->height() << " of " << panel->height();
    // The title is whole: its label is as tall as its text needs at its width.
    QwtTextLabel* title_label = plot->titleLabel();
    const QwtText title = plot->title();
    if (!(title.renderFlags() & Qt::TextWordWrap))
      EXPECT_LE(QFontMetrics(title_label->font()).horizontalAdvance(title.text()), title_label->width())
          << code;
    EXPECT_GE(title_label->height(), title_label->heightForWidth(title_label->width())) << code;
    EXPECT_GE(title_label->width(), 10);
    // The legend names the curves.
    ASSERT_NE(plot->legend(), nullptr);
    EXPECT_TRUE(plot->legend()->isVisible());
    EXPECT_FALSE(plot->legend()->isEmpty());
    // The notes are in the footer, none up a line over the curves.
    EXPECT_FALSE(plot->noteMarkers().isEmpty());
    for (const QwtPlotItem* item : plot->itemList(QwtPlotItem::Rtti_PlotMarker)) {
      const auto* marker = static_cast<const QwtPlotMarker*>(item);
      const QString text = marker->label().text();
      EXPECT_FALSE(text.contains(QStringLiteral("paper")) || text.contains(QStringLiteral("ill-cond")))
          << text.toStdString();
    }
    for (const auto& [x, note] : plot->noteMarkers())
      EXPECT_TRUE(plot->footer().text().contains(note)) << note.toStdString();
  }
  w.setLanguage(QStringLiteral("en"));
}

namespace {

/// What of the plot's title is not drawn: how much taller its words are, as its own label paints
/// them at its width given room enough, than the label is (0 when whole). Qwt's layout measured
/// the title as one line; the painter wrapped it into a second that had no room (D2).
int title_cut_px(widgets::ErrorPlot* plot) {
  QwtTextLabel* label = plot->titleLabel();
  const QRect kept = label->geometry();
  label->resize(kept.width(), 6 * kept.height() + 200);
  const QImage ink = label->grab().toImage();
  label->setGeometry(kept);
  int top = -1, bottom = -1;
  for (int y = 0; y < ink.height(); ++y)
    for (int x = 0; x < ink.width(); ++x)
      if (qGray(ink.pixel(x, y)) < 128) {
        if (top < 0) top = y;
        bottom = y;
        break;
      }
  return top < 0 ? 0 : std::max(0, bottom - top + 1 - label->contentsRect().height());
}

/// The legend's entries that a user sees: shown, of non-zero size, and inside the legend's viewport.
int legend_entries_seen(widgets::ErrorPlot* plot) {
  auto* legend = qobject_cast<QwtLegend*>(plot->legend());
  if (!legend || !legend->isVisible() || legend->width() <= 0 || legend->height() <= 0) return 0;
  QWidget* contents = legend->contentsWidget();
  if (!contents || !contents->isVisible() || contents->width() <= 0) return 0;
  QWidget* viewport = contents->parentWidget();
  int seen = 0;
  for (QWidget* entry : contents->findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly)) {
    // An entry whose updates are off is never painted: the column stays white (D3).
    if (!entry->isVisible() || !entry->updatesEnabled() || entry->width() <= 0 || entry->height() <= 0)
      continue;
    const QRect in_viewport(entry->mapTo(viewport, QPoint(0, 0)), entry->size());
    if (viewport->rect().intersects(in_viewport)) ++seen;
  }
  return seen;
}

}  // namespace

// The fresh-eyes review after issue 21, item 5 (D2, D3): after the sweep set-up's own 2-D sweep
// (stage-1 α step × gyro error), the title ended at "…; Gyro-horizon error ΔG =" at 1600 × 1000
// and at "…; Gyro-horizon" at 1366 × 768, and the legend beside the plot was blank white.
TEST_F(PlotToolbar, TheSliceOfASweepSetUpsTwoDSweepShowsItsWholeTitleAndItsLegend) {
  for (QDockWidget* dock : w.findChildren<QDockWidget*>()) dock->show();  // the narrowest plot
  for (const QSize size : {QSize(1600, 1000), QSize(1366, 768)}) {
    w.resize(size);
    w.loadPreset(QStringLiteral("small-object-paper"));
    type_into(w, "trials", QStringLiteral("100"));
    w.findChild<QLineEdit*>(QStringLiteral("sweep-values"))->setText(QStringLiteral("15, 30, 45"));
    w.sweepPanel()->secondEnabled()->setChecked(true);
    w.findChild<QLineEdit*>(QStringLiteral("sweep-values2"))->setText(QStringLiteral("0.1, 0.5"));
    QTest::mouseClick(w.runBar()->sweepButton(), Qt::LeftButton);
    ASSERT_TRUE(wait_idle(w));
    w.tabs()->setCurrentWidget(w.plotPanel());
    QTest::qWait(200);
    widgets::ErrorPlot* plot = w.plotPanel()->plot();
    const QString where = QStringLiteral("%1 x %2").arg(size.width()).arg(size.height());
    if (const QString shot = qEnvironmentVariable("COMPENSIM_TEST_SCREENSHOT"); !shot.isEmpty())
      w.grab().save(shot + QStringLiteral("-%1x%2.png").arg(size.width()).arg(size.height()));
    // The slice's value with its unit, from the sweep set-up's first value of the second axis.
    const QString value = widgets::fieldLabel("errors.gyro_deg").withValue(QStringLiteral("0.1"));
    EXPECT_TRUE(plot->title().text().contains(value)) << plot->title().text().toStdString();
    EXPECT_EQ(title_cut_px(plot), 0) << where.toStdString() << ": '" << plot->title().text().toStdString()
                                     << "' in " << plot->titleLabel()->textRect().width() << " x "
                                     << plot->titleLabel()->textRect().height() << " px";
    // Every curve of the slice has its entry, and the user sees them.
    const int curves = static_cast<int>(plot->itemList(QwtPlotItem::Rtti_PlotCurve).size());
    ASSERT_GT(curves, 0);
    EXPECT_GT(legend_entries_seen(plot), 0) << where.toStdString();
    // And the column as drawn in the window has their words: dark pixels, not white only.
    const QImage drawn = plot->grab(plot->legend()->geometry()).toImage();
    long dark = 0;
    for (int y = 0; y < drawn.height(); ++y)
      for (int x = 0; x < drawn.width() - 20; ++x)
        dark += qGray(drawn.pixel(x, y)) < 100;  // not the scroll bar
    EXPECT_GT(dark, 50) << where.toStdString();
    auto* legend = qobject_cast<QwtLegend*>(plot->legend());
    ASSERT_NE(legend, nullptr);
    EXPECT_EQ(
        static_cast<int>(
            legend->contentsWidget()->findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly).size()),
        curves)
        << where.toStdString();
  }
}

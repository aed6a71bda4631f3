// The results table (issue 21, items 4 and 11d): no number is ever cut, in any language, after a
// run, at a sweep point and after a cancelled run; Copy table writes what a spreadsheet should
// read back (docs/gui.md, "Results table").
#include <cmath>

#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QStyle>
#include <QTabWidget>
#include <QTableWidget>
#include <QTest>

#include "gui/main_window.h"
#include "gui_test_helpers.h"
#include "results/results_panel.h"
#include "run/run_bar.h"
#include "run/run_controller.h"
#include "run/run_panels.h"

using namespace compensim;
using namespace compensim::gui;
using namespace compensim::gui::testing;

namespace {

/// The cells whose text is wider than the room QTableView paints it in: the column less the
/// grid line, less the style's text margin on either side (QCommonStyle's viewItemDrawText),
/// each as "(row, column) 'text': room < needed".
QStringList cut_cells(const QTableWidget* table) {
  const int margin = table->style()->pixelMetric(QStyle::PM_FocusFrameHMargin, nullptr, table) + 1;
  const int grid = table->showGrid() ? 1 : 0;
  QStringList cut;
  for (int row = 0; row < table->rowCount(); ++row)
    for (int column = 0; column < table->columnCount(); ++column) {
      const QTableWidgetItem* item = table->item(row, column);
      if (!item || table->columnSpan(row, column) > 1) continue;
      const int needed = QFontMetrics(item->font()).horizontalAdvance(item->text());
      const int room = table->columnWidth(column) - grid - 2 * margin;
      if (room < needed)
        cut << QStringLiteral("(%1, %2) '%3': %4 < %5")
                   .arg(row)
                   .arg(column)
                   .arg(item->text())
                   .arg(room)
                   .arg(needed);
    }
  return cut;
}

QTableWidget* results_table(MainWindow& w) {
  return w.resultsPanel()->table();
}

/// The table in English, Ukrainian and Russian: no cut cell in any.
void expect_whole_in_every_language(MainWindow& w, const char* when) {
  for (const char* code : {"en", "uk", "ru", "en"}) {
    w.setLanguage(QString::fromLatin1(code));
    w.tabs()->setCurrentWidget(w.resultsPanel());
    QTest::qWait(50);
    ASSERT_GT(results_table(w)->rowCount(), 5) << when;
    const QStringList cut = cut_cells(results_table(w));
    EXPECT_TRUE(cut.isEmpty()) << when << ", " << code << ": "
                               << cut.mid(0, 6).join(QStringLiteral("; ")).toStdString();
  }
}

class ResultsTable : public ::testing::Test {
 protected:
  void SetUp() override {
    w.resize(1366, 740);  // a laptop screen less the panel
    w.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    w.loadPreset(QStringLiteral("small-object-paper"));
  }
  MainWindow w;
};

}  // namespace

TEST_F(ResultsTable, NoNumberIsCutAfterARunASweepPointOrACancelledRun) {
  type_into(w, "trials", QStringLiteral("300"));
  QTest::mouseClick(w.runBar()->runButton(), Qt::LeftButton);
  ASSERT_TRUE(wait_idle(w));
  expect_whole_in_every_language(w, "run");

  w.findChild<QLineEdit*>(QStringLiteral("sweep-values"))->setText(QStringLiteral("30, 45"));
  QTest::mouseClick(w.runBar()->sweepButton(), Qt::LeftButton);
  ASSERT_TRUE(wait_idle(w));
  QTest::qWait(150);  // the coalesced redraw of the streamed points
  auto* point = w.resultsPanel()->findChild<QComboBox*>(QStringLiteral("point"));
  ASSERT_NE(point, nullptr);
  point->setCurrentIndex(1);
  expect_whole_in_every_language(w, "sweep point");

  type_into(w, "trials", QStringLiteral("500000000"));
  QSignalSpy progress(w.controller(), &widgets::RunController::progress);
  QTest::mouseClick(w.runBar()->runButton(), Qt::LeftButton);
  ASSERT_TRUE(progress.wait(10000));
  QTest::qWait(200);
  QTest::mouseClick(w.runBar()->cancelButton(), Qt::LeftButton);
  ASSERT_TRUE(wait_idle(w));
  expect_whole_in_every_language(w, "cancelled run");
}

// Copy table wrote "nan" where the table shows "–", and 0.1 as 0.10000000000000001 (%.17g).
TEST_F(ResultsTable, CopyWritesTheShortestExactNumberAndNothingForNoValue) {
  type_into(w, "trials", QStringLiteral("200"));
  QTest::mouseClick(w.runBar()->runButton(), Qt::LeftButton);
  ASSERT_TRUE(wait_idle(w));
  w.tabs()->setCurrentWidget(w.resultsPanel());
  QTest::qWait(50);
  QTest::mouseClick(w.resultsPanel()->findChild<QPushButton*>(QStringLiteral("copy")), Qt::LeftButton);
  const QStringList lines = QApplication::clipboard()->text().split(QLatin1Char('\n'), Qt::SkipEmptyParts);
  const QTableWidget* table = results_table(w);
  ASSERT_EQ(lines.size(), table->rowCount() + 1);
  int blanks = 0, numbers = 0;
  for (int row = 0; row < table->rowCount(); ++row) {
    const QStringList cells = lines[row + 1].split(QLatin1Char('\t'));
    ASSERT_EQ(cells.size(), table->columnCount()) << lines[row + 1].toStdString();
    for (int column = 0; column < table->columnCount(); ++column) {
      const QTableWidgetItem* item = table->item(row, column);
      const QString& cell = cells[column];
      EXPECT_FALSE(cell.contains(QStringLiteral("nan"), Qt::CaseInsensitive)) << row << " " << column;
      if (!item || !item->data(Qt::UserRole).isValid()) continue;
      const double value = item->data(Qt::UserRole).toDouble();
      if (!std::isfinite(value)) {  // the table's "–": an empty cell
        EXPECT_EQ(item->text(), QStringLiteral("–"));
        EXPECT_TRUE(cell.isEmpty()) << cell.toStdString();
        ++blanks;
        continue;
      }
      // It reads back as the very double, and no shorter text does: the shortest such text.
      bool ok = false;
      EXPECT_EQ(cell.toDouble(&ok), value) << cell.toStdString();
      EXPECT_TRUE(ok);
      QString mantissa =
          cell.section(QLatin1Char('e'), 0, 0).remove(QLatin1Char('-')).remove(QLatin1Char('.'));
      while (mantissa.startsWith(QLatin1Char('0'))) mantissa.remove(0, 1);
      while (mantissa.endsWith(QLatin1Char('0'))) mantissa.chop(1);
      if (mantissa.size() > 1) {
        EXPECT_NE(QString::number(value, 'g', mantissa.size() - 1).toDouble(), value) << cell.toStdString();
      }
      ++numbers;
    }
  }
  EXPECT_GT(blanks, 0);  // the isolated stages have no limit: "–" in the window
  EXPECT_GT(numbers, 20);
  // A value typed as 0.1 is copied as "0.1", not as %.17g's 0.10000000000000001.
  type_into(w, "truth.a_m", QStringLiteral("0.1"));
  QTest::mouseClick(w.runBar()->runButton(), Qt::LeftButton);
  ASSERT_TRUE(wait_idle(w));
  w.tabs()->setCurrentWidget(w.resultsPanel());
  QTest::qWait(50);
  const QString text = w.resultsPanel()->tableText();
  EXPECT_TRUE(text.contains(QStringLiteral("\t0.1\t"))) << text.left(600).toStdString();
  EXPECT_FALSE(text.contains(QStringLiteral("0.10000000000000001")));
}

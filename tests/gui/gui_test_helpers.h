// Helpers shared by the GUI tests: drive the window as a user would and read what it shows.
#pragma once

#include <cmath>

#include <QLineEdit>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>

#include <gtest/gtest.h>

#include "gui/main_window.h"
#include "run/run_controller.h"

namespace compensim::gui::testing {

/// Types into a scenario field as a user would.
inline void type_into(MainWindow& w, const char* path, const QString& text) {
  auto* edit = w.findChild<QLineEdit*>(QString::fromLatin1(path));
  ASSERT_NE(edit, nullptr) << path;
  edit->selectAll();
  QTest::keyClick(edit, Qt::Key_Backspace);
  QTest::keyClicks(edit, text);
}

inline bool wait_idle(MainWindow& w, int timeout_ms = 60000) {
  if (!w.controller()->isRunning()) return true;
  QSignalSpy idle(w.controller(), &widgets::RunController::idle);
  return idle.wait(timeout_ms);
}

/// The table cell (column) of one estimator × view × quantity row, as the exact double.
inline double table_value(const QTableWidget* table, const QString& estimator, const QString& view,
                          const QString& quantity, int column) {
  for (int r = 0; r < table->rowCount(); ++r)
    if (table->item(r, 0)->text() == estimator && table->item(r, 1) && table->item(r, 1)->text() == view &&
        table->item(r, 2) && table->item(r, 2)->text() == quantity)
      return table->item(r, column)->data(Qt::UserRole).value<double>();
  return std::nan("");
}

}  // namespace compensim::gui::testing

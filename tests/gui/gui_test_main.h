// Shared set-up for the GUI tests: a QApplication, QSettings kept out of the user's folder.
#pragma once

#include <gtest/gtest.h>

#include <ostream>

#include <QVTKOpenGLNativeWidget.h>
#include <QApplication>
#include <QStandardPaths>
#include <QSurfaceFormat>

/// Failed comparisons print QStrings as text, not as arrays of UTF-16 code units.
inline void PrintTo(const QString& text, std::ostream* os) {
  *os << '"' << text.toStdString() << '"';
}

#define COMPENSIM_GUI_TEST_MAIN                                                                   \
  int main(int argc, char** argv) {                                                               \
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && qEnvironmentVariableIsEmpty("DISPLAY")) \
      qputenv("QT_QPA_PLATFORM", "offscreen");                                                    \
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());                    \
    QApplication app(argc, argv);                                                                 \
    QStandardPaths::setTestModeEnabled(true);                                                     \
    QCoreApplication::setOrganizationName(QStringLiteral("compensim-tests"));                     \
    QCoreApplication::setApplicationName(QStringLiteral("compensim-tests"));                      \
    ::testing::InitGoogleTest(&argc, argv);                                                       \
    return RUN_ALL_TESTS();                                                                       \
  }

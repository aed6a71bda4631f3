// Shared set-up for the GUI tests: a QApplication, QSettings kept out of the user's folder and
// apart for each test process.
#pragma once

#include <gtest/gtest.h>

#include <ostream>

#include <QVTKOpenGLNativeWidget.h>
#include <QApplication>
#include <QSettings>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <QTemporaryDir>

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
    /* Settings of this process only: CTest runs tests in parallel processes, and one's */        \
    /* language or session must not reach another's window. */                                    \
    QTemporaryDir settings_dir;                                                                   \
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings_dir.path());       \
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settings_dir.path());          \
    ::testing::InitGoogleTest(&argc, argv);                                                       \
    return RUN_ALL_TESTS();                                                                       \
  }

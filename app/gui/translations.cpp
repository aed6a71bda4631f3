#include "gui/translations.h"

#include <memory>

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QTranslator>

namespace compensim::gui {

std::vector<std::pair<QString, QString>> availableLanguages() {
  return {{QStringLiteral("en"), QStringLiteral("English")},
          {QStringLiteral("uk"), QStringLiteral("Українська")},
          {QStringLiteral("ru"), QStringLiteral("Русский")}};
}

namespace {

/// Qt's own translations (the standard buttons, the file dialog), from Debian's
/// qttranslations5-l10n; absent, those texts stay English and the switch still succeeds.
QString qtTranslationsDir() {
#if QT_VERSION >= QT_VERSION_CHECK(6, 0, 0)
  return QLibraryInfo::path(QLibraryInfo::TranslationsPath);
#else
  return QLibraryInfo::location(QLibraryInfo::TranslationsPath);
#endif
}

}  // namespace

bool applyLanguage(const QString& code) {
  static std::unique_ptr<QTranslator> installed, qt_installed;
  for (auto* old : {&installed, &qt_installed})
    if (*old) {
      QCoreApplication::removeTranslator(old->get());
      old->reset();
    }
  auto qt_translator = std::make_unique<QTranslator>();
  if (code != QLatin1String("en") &&
      qt_translator->load(QStringLiteral("qtbase_") + code, qtTranslationsDir())) {
    QCoreApplication::installTranslator(qt_translator.get());
    qt_installed = std::move(qt_translator);
  }
  auto translator = std::make_unique<QTranslator>();
  // Beside the binary in the build tree, under share/ once installed (docs/install.md).
  const QString dir = QCoreApplication::applicationDirPath();
  const QString name = QStringLiteral("compensim_") + code;
  if (!translator->load(name, dir + QStringLiteral("/translations")) &&
      !translator->load(name, dir + QStringLiteral("/../share/compensim/translations")))
    // English is the source language: without its file only the plural forms ("1 trial") are
    // lost, so the switch still succeeds (docs/translations.md).
    return code == QLatin1String("en");
  QCoreApplication::installTranslator(translator.get());
  installed = std::move(translator);
  return true;
}

}  // namespace compensim::gui

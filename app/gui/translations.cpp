#include "translations.h"

#include <memory>

#include <QCoreApplication>
#include <QTranslator>

namespace compensim::gui {

std::vector<std::pair<QString, QString>> availableLanguages() {
  return {{QStringLiteral("en"), QStringLiteral("English")},
          {QStringLiteral("uk"), QStringLiteral("Українська")},
          {QStringLiteral("ru"), QStringLiteral("Русский")}};
}

bool applyLanguage(const QString& code) {
  static std::unique_ptr<QTranslator> installed;
  if (installed) {
    QCoreApplication::removeTranslator(installed.get());
    installed.reset();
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

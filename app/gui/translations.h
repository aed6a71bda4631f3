// The user-interface languages: English (the source language), Ukrainian and Russian (the
// papers' languages). Compiled .qm files sit in translations/ next to the executable.
#pragma once

#include <utility>
#include <vector>

#include <QString>

namespace compensim::gui {

/// (code, the language's name in itself).
std::vector<std::pair<QString, QString>> availableLanguages();
/// Installs the translator for `code` ("en" removes any); every widget then gets a LanguageChange.
bool applyLanguage(const QString& code);

}  // namespace compensim::gui

#pragma once
// The Help menu's windows: the short user guide (resources/guide/user-guide.<language>.md) and
// About.

#include <QString>

class QWidget;

namespace compensim::gui {

/// The guide's Markdown in `language` ("en", "uk", "ru"), English for any other; never empty.
QString userGuideMarkdown(const QString& language);

/// Help → About: the program, its version and the libraries it was built with, translated.
QString aboutText();

/// Opens (or raises) the guide window, in the window's current language.
void showUserGuide(QWidget* parent, const QString& language);

}  // namespace compensim::gui

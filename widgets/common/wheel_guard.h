// The one rule for the mouse wheel over a combo box or a spin box, anywhere in the application
// (docs/gui.md, "Keyboard"): it changes the value only once that field has the focus (a click
// or Tab gives it). Without the focus the wheel scrolls the scroll area the field sits in, if
// any, and otherwise does nothing, so that scrolling past a field never edits it.
#pragma once

#include <QObject>

class QCoreApplication;

namespace compensim::widgets {

class WheelGuard : public QObject {
  Q_OBJECT

 public:
  /// Installs the rule on `app` once, however often it is called (each window calls it).
  static void install(QCoreApplication* app);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  explicit WheelGuard(QObject* parent) : QObject(parent) {}
};

}  // namespace compensim::widgets

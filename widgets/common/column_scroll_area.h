// A column of panels that scrolls up and down but never sideways: it stays as wide as its
// widest row needs (labels, fields and units in full), also after a language switch makes the
// labels longer. The mouse wheel scrolls the column, also over a field without the focus
// (wheel_guard.h, the application's one rule for the wheel).
#pragma once

#include <QScrollArea>

namespace compensim::widgets {

class ColumnScrollArea : public QScrollArea {
  Q_OBJECT

 public:
  /// Takes ownership of `column`.
  explicit ColumnScrollArea(QWidget* column, QWidget* parent = nullptr);
  /// As wide as the column's widest row needs, no wider: the window's spare width goes to the
  /// plots beside it (the user may still drag the splitter).
  QSize sizeHint() const override;

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void fitWidth();
};

}  // namespace compensim::widgets

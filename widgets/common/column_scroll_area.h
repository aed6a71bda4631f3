// A column of panels that scrolls up and down but never sideways: it stays as wide as its
// widest row needs (labels, fields and units in full), also after a language switch makes the
// labels longer. The mouse wheel scrolls the column: over a combo box or spin box it changes the
// value only once that field has the focus (a click or Tab gives it).
#pragma once

#include <QScrollArea>

namespace compensim::widgets {

class ColumnScrollArea : public QScrollArea {
  Q_OBJECT

 public:
  /// Takes ownership of `column`.
  explicit ColumnScrollArea(QWidget* column, QWidget* parent = nullptr);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void fitWidth();
  /// Routes the wheel of every combo box and spin box in the column through eventFilter.
  void guardWheels();
};

}  // namespace compensim::widgets

// The 3-D error surface of a two-parameter sweep in a QVTKOpenGLNativeWidget (rotate: left
// drag, zoom: wheel), with the estimator and quantity to show, and Save as PNG. The VTK widget
// is created on first use, so windows that never show a surface never need OpenGL.
#pragma once

#include <memory>
#include <optional>

#include <QWidget>

#include "compensim/sweep.h"
#include "surface_scene.h"

class QComboBox;
class QLabel;
class QPushButton;
class QVBoxLayout;
class QVTKOpenGLNativeWidget;

namespace compensim::widgets {

class SurfacePanel : public QWidget {
  Q_OBJECT

 public:
  explicit SurfacePanel(QWidget* parent = nullptr);
  ~SurfacePanel() override;
  void showSweep(const SweepResult& sweep, std::size_t ready);
  bool saveTo(const QString& path);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void redraw();
  void retranslate();

  QVBoxLayout* column_;
  QComboBox* estimator_;
  QComboBox* quantity_;
  QPushButton* save_;
  QLabel* hint_;
  QVTKOpenGLNativeWidget* view_ = nullptr;
  SurfaceScene scene_;
  std::optional<SweepResult> sweep_;
  std::size_t ready_ = 0;
};

}  // namespace compensim::widgets

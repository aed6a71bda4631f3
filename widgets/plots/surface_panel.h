// The 3-D error surface of a two-parameter sweep in a QVTKOpenGLNativeWidget (rotate: left
// drag, zoom: wheel), with the estimator and quantity to show, and Save as PNG. The VTK widget
// is created on first use, so windows that never show a surface never need OpenGL.
#pragma once

#include <memory>
#include <optional>

#include <QElapsedTimer>
#include <QTimer>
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
  /// Creates the VTK view and paints it once now. OpenGL's first initialisation is slow under
  /// software rendering (≈ 0.5 s with llvmpipe), so the window calls this when a two-parameter
  /// sweep is started — before the run, not in the middle of it — drawing the sweep's grid
  /// flat so that the surface's shaders and fonts are ready too. The panel must be visible.
  void prepareView(const SweepSpec& spec);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void redraw();
  void retranslate();
  void createView();
  SurfaceTitles titles(const SweepSpec& spec) const;

  /// Renders cost tens of ms with software OpenGL: while points stream in, at most one per
  /// kStreamingRenderInterval_ms; the last point renders at the next turn of the event loop.
  static constexpr int kStreamingRenderInterval_ms = 400;

  QVBoxLayout* column_;
  QComboBox* estimator_;
  QComboBox* quantity_;
  QPushButton* save_;
  QLabel* hint_;
  QVTKOpenGLNativeWidget* view_ = nullptr;
  SurfaceScene scene_;
  std::optional<SweepResult> sweep_;
  std::size_t ready_ = 0;
  QTimer pending_render_;
  QElapsedTimer since_render_;
};

}  // namespace compensim::widgets

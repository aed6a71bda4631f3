#include "view3d/surface_panel.h"

#include <algorithm>

#include <QVTKInteractor.h>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QVBoxLayout>

#include "common/gui_timing.h"
#include "common/param_labels.h"
#include "common/redraw_when_shown.h"
#include "common/write_bytes.h"
#include "results/result_caption.h"
#include "results/result_model.h"
#include "view3d/opengl_renderer.h"

namespace compensim::widgets {
namespace {

/// VTK's trackball camera with only the keys docs/gui.md ("The 3-D view") names: r puts the
/// view back where it opened. VTK's own keys (w wireframe, s surface, 3 stereo, e and q quit,
/// f fly to, p pick, j and t joystick or trackball, u, c, a) would change the picture with
/// nothing on screen to undo them, so they do nothing here.
class SurfaceInteractorStyle : public vtkInteractorStyleTrackballCamera {
 public:
  static SurfaceInteractorStyle* New();
  vtkTypeMacro(SurfaceInteractorStyle, vtkInteractorStyleTrackballCamera);
  SurfaceScene* scene = nullptr;

  void OnChar() override {
    vtkRenderWindowInteractor* rwi = GetInteractor();
    if (!rwi || !scene) return;
    if (rwi->GetKeyCode() == 'r' || rwi->GetKeyCode() == 'R') {
      scene->placeCamera();
      rwi->Render();
    }
  }
};
vtkStandardNewMacro(SurfaceInteractorStyle);

}  // namespace

SurfacePanel::SurfacePanel(const ResultModel* results, QWidget* parent)
    : QWidget(parent),
      results_(results),
      caption_(new ResultCaption),
      redraw_(new RedrawWhenShown(this, [this] { showLatest(); })),
      column_(new QVBoxLayout(this)),
      estimator_(new QComboBox),
      quantity_(new QComboBox),
      shared_scale_(new QCheckBox),
      save_(new QPushButton),
      hint_(new QLabel) {
  auto* controls = new QHBoxLayout;
  controls->addWidget(estimator_);
  controls->addWidget(quantity_);
  controls->addWidget(shared_scale_);
  controls->addStretch(1);
  controls->addWidget(save_);
  column_->addWidget(caption_);
  caption_->setModel(results_);
  column_->addLayout(controls);
  hint_->setAlignment(Qt::AlignCenter);
  hint_->setWordWrap(true);
  column_->addWidget(hint_, 1);
  for (EstimatorKind k : all_estimators())
    estimator_->addItem(QString::fromLatin1(to_string(k)), static_cast<int>(k));
  for (const std::string& q : view_quantities(ResultView::Chained))
    quantity_->addItem(quantityLabel(q), QString::fromStdString(q));
  quantity_->setCurrentIndex(quantity_->findData(QStringLiteral("field")));
  pending_render_.setSingleShot(true);
  connect(&pending_render_, &QTimer::timeout, this, &SurfacePanel::redraw);
  connect(estimator_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, &SurfacePanel::redraw);
  connect(quantity_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, &SurfacePanel::redraw);
  shared_scale_->setObjectName(QStringLiteral("surface-shared-scale"));
  connect(shared_scale_, &QCheckBox::toggled, this, &SurfacePanel::redraw);
  connect(save_, &QPushButton::clicked, this, [this] {
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Save 3-D view"), QString(), tr("PNG image (*.png)"));
    if (!path.isEmpty() && !saveTo(path))
      QMessageBox::warning(this, tr("Save 3-D view"), tr("Cannot write %1").arg(path));
  });
  connect(results_, &ResultModel::changed, redraw_, &RedrawWhenShown::request);
  retranslate();
}

SurfacePanel::~SurfacePanel() = default;

void SurfacePanel::createView() {
  if (view_) return;
  view_ = new QVTKOpenGLNativeWidget;
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  if (isSoftwareRenderer(defaultOpenGLRenderer())) window->SetMultiSamples(0);  // see opengl_renderer.h
  view_->setRenderWindow(window);
  view_->renderWindow()->AddRenderer(scene_.renderer());
  vtkNew<SurfaceInteractorStyle> style;
  style->scene = &scene_;
  view_->interactor()->SetInteractorStyle(style);
  column_->addWidget(view_, 1);
  showHint(false);
}

void SurfacePanel::showHint(bool hint) {
  hint_->setVisible(hint);
  if (view_) view_->setVisible(!hint);
}

void SurfacePanel::prepareView(const SweepSpec& spec) {
  createView();
  showHint(false);
  scene_.setFlatGrid(spec, titles(spec));
  view_->grabFramebuffer();  // initialises OpenGL and renders once, synchronously
  // The window's first composition with an OpenGL widget in it is slow too under software
  // OpenGL: the pending layout and paint are handled now and repaint() composes at once, so
  // it happens before the run starts, not in the middle of it.
  QCoreApplication::processEvents(QEventLoop::ExcludeUserInputEvents);
  window()->repaint();
}

SurfaceTitles SurfacePanel::titles(const SweepSpec& spec) const {
  const std::string q = quantity_->currentData().toString().toStdString();
  return {fieldLabel(spec.first.path).withUnit().toStdString(),
          spec.second ? fieldLabel(spec.second->path).withUnit().toStdString() : std::string(),
          tr("%1 error, %").arg(quantityLabel(q)).toStdString()};
}

void SurfacePanel::showLatest() {
  const auto sweep = results_->sweep();
  if (!sweep || !sweep->spec.second) {  // a run, a 1-D sweep or nothing: no surface of it
    pending_render_.stop();
    showHint(true);
    return;
  }
  createView();
  showHint(false);
  // Always through the timer, even for the last point: the render then runs as a timer event of
  // its own, not chained behind the queued events it arrived with (the event loop breathes).
  const bool complete = results_->pointsArrived() >= sweep->points.size();
  const qint64 wait_ms =
      complete || !since_render_.isValid() ? 0 : kStreamingRenderInterval_ms - since_render_.elapsed();
  if (complete || !pending_render_.isActive())
    pending_render_.start(static_cast<int>(std::max<qint64>(0, wait_ms)));
}

void SurfacePanel::redraw() {
  const auto sweep = results_->sweep();
  if (!sweep || !sweep->spec.second || !view_) return;
  since_render_.start();
  SweepResult shown = *sweep;
  shown.points.resize(std::min(results_->pointsArrived(), shown.points.size()));  // only what has arrived
  const std::string q = quantity_->currentData().toString().toStdString();
  if (scene_.setSweep(shown, static_cast<EstimatorKind>(estimator_->currentData().toInt()),
                      ResultView::Chained, q, titles(shown.spec), shared_scale_->isChecked()) == 0)
    scene_.setFlatGrid(shown.spec, titles(shown.spec));  // no value yet: keep the grid in view
  // Render now, compose a moment later: with updates held off, the frame waits for a 0 ms
  // timer, so the event loop handles input (and anything due) between the two. Each is costly
  // under software OpenGL; chained they made the longest stall of a 2-D sweep.
  view_->setUpdatesEnabled(false);
  view_->renderWindow()->Render();
  QTimer::singleShot(0, view_, [view = view_] { view->setUpdatesEnabled(true); });  // schedules the paint
}

bool SurfacePanel::saveTo(const QString& requested_path) {
  if (!view_) return false;
  // A name typed without its extension gets the format's, as the results' exports do.
  const QString path =
      QFileInfo(requested_path).suffix().isEmpty() ? requested_path + QStringLiteral(".png") : requested_path;
  if (!writeBytes(path, pngBytes(view_->grabFramebuffer()))) return false;
  emit saved(path);
  return true;
}

void SurfacePanel::retranslate() {
  save_->setText(tr("Save 3-D view…"));
  hint_->setText(tr("Run a sweep with a second parameter to see the error surface here."));
  estimator_->setToolTip(tr("Estimator"));
  quantity_->setToolTip(tr("Quantity"));
  shared_scale_->setText(tr("Same scale for every estimator"));
  shared_scale_->setToolTip(
      tr("One colour and height scale over every estimator's surface, so that switching "
         "between estimators compares them"));
  redraw();  // the axis titles follow the language
}

void SurfacePanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

}  // namespace compensim::widgets

// Issue 21, the window on a real screen (items 3, 10 and 11c): a session saved on a larger
// screen comes back inside this one, the 3-D view takes only its documented key, and the two
// plane axes' labels do not touch where the axes meet. They need OpenGL and a real screen:
// gui.xvfb_trust runs them under Xvfb at 1366 × 768 (tests/gui/CMakeLists.txt); offscreen they
// are skipped.
#include <QVTKInteractor.h>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkCamera.h>
#include <vtkCubeAxesActor.h>
#include <vtkInteractorStyle.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QGuiApplication>
#include <QImage>
#include <QPushButton>
#include <QScreen>
#include <QSettings>

#include <array>
#include <string>
#include <vector>

#include "gui_test_helpers.h"
#include "optimize/optimize_panel.h"
#include "run/run_bar.h"
#include "run/run_panels.h"
#include "scenario/scenario_model.h"
#include "view3d/surface_panel.h"

using namespace compensim;
using namespace compensim::gui;
using namespace compensim::gui::testing;

namespace {

bool needs_real_screen() {
  return QGuiApplication::platformName() == QLatin1String("offscreen");
}

/// Saves the geometry of a window at `frame` as the last session's.
void save_session_geometry(const QRect& frame) {
  MainWindow w;
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  w.setGeometry(frame);
  QTest::qWait(50);
  QSettings().setValue(QStringLiteral("geometry"), w.saveGeometry());
}

/// `w`'s frame and its Run button lie inside the screen's available area.
void expect_on_screen(MainWindow& w, const char* when) {
  const QRect available = QGuiApplication::primaryScreen()->availableGeometry();
  EXPECT_TRUE(available.contains(w.frameGeometry()))
      << when << ": frame " << w.frameGeometry().x() << "," << w.frameGeometry().y() << " "
      << w.frameGeometry().width() << "x" << w.frameGeometry().height() << " on " << available.width() << "x"
      << available.height();
  QPushButton* run = w.runBar()->runButton();
  const QRect button(run->mapToGlobal(QPoint(0, 0)), run->size());
  EXPECT_TRUE(available.contains(button)) << when << ": Run at y " << button.bottom();
}

}  // namespace

TEST(TrustXvfb, ASessionSavedOnALargerScreenComesBackInsideThisOne) {
  if (needs_real_screen()) GTEST_SKIP() << "offscreen's screen is 800 x 600; gui.xvfb_trust runs this";
  const QRect available = QGuiApplication::primaryScreen()->availableGeometry();
  // 1280 x 850 at +160+75 on a 1366 x 768 screen, as the review found it.
  save_session_geometry(QRect(160, 75, available.width() - 86, available.height() + 82));
  MainWindow w;
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  QTest::qWait(50);
  expect_on_screen(w, "restored");
  QSettings().remove(QStringLiteral("geometry"));
}

// Item 3 with item 2's dock sizing: the Best plan dock opened in the restored window keeps it on
// the screen.
TEST(TrustXvfb, ARestoredWindowStaysOnTheScreenWithTheBestPlanDockOpen) {
  if (needs_real_screen()) GTEST_SKIP() << "offscreen's screen is 800 x 600; gui.xvfb_trust runs this";
  const QRect available = QGuiApplication::primaryScreen()->availableGeometry();
  save_session_geometry(QRect(160, 75, available.width() - 86, available.height() + 82));
  MainWindow w;
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  w.findChild<widgets::OptimizePanel*>()->show();
  QTest::qWait(50);
  expect_on_screen(w, "restored, with the Best plan dock");
  QSettings().remove(QStringLiteral("geometry"));
}

namespace {

struct ViewState {
  std::vector<int> representations;  ///< each actor's
  int stereo = 0;
  int props = 0;
  std::array<double, 3> position{}, focal{};
  vtkInteractorObserver* style = nullptr;
};

ViewState view_state(QVTKOpenGLNativeWidget* view, vtkRenderer* renderer) {
  ViewState s;
  vtkActorCollection* actors = renderer->GetActors();
  actors->InitTraversal();
  while (vtkActor* actor = actors->GetNextActor())
    s.representations.push_back(actor->GetProperty()->GetRepresentation());
  s.stereo = view->renderWindow()->GetStereoRender();
  s.props = renderer->GetViewProps()->GetNumberOfItems();
  renderer->GetActiveCamera()->GetPosition(s.position.data());
  renderer->GetActiveCamera()->GetFocalPoint(s.focal.data());
  s.style = view->interactor()->GetInteractorStyle();
  return s;
}

void expect_same_view(const ViewState& a, const ViewState& b, const std::string& after) {
  EXPECT_EQ(a.representations, b.representations) << "after " << after << ": representation (w: wireframe)";
  EXPECT_EQ(a.stereo, b.stereo) << "after " << after << ": stereo (3)";
  EXPECT_EQ(a.props, b.props) << "after " << after << ": props (p: the pick outline)";
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(a.position[k], b.position[k], 1e-9) << "after " << after << ": camera";
    EXPECT_NEAR(a.focal[k], b.focal[k], 1e-9) << "after " << after << ": focal point (f: fly to)";
  }
  EXPECT_EQ(a.style, b.style) << "after " << after << ": interactor style (j, t)";
}

/// A small two-parameter sweep shown in the 3-D tab.
void show_surface(MainWindow& w) {
  w.loadPreset(QStringLiteral("small-object-paper"));
  type_into(w, "trials", QStringLiteral("200"));
  w.findChild<QLineEdit*>(QStringLiteral("sweep-values"))->setText(QStringLiteral("30, 45, 60"));
  w.sweepPanel()->secondEnabled()->setChecked(true);
  w.findChild<QLineEdit*>(QStringLiteral("sweep-values2"))->setText(QStringLiteral("0.1, 0.5, 1"));
  QTest::mouseClick(w.runBar()->sweepButton(), Qt::LeftButton);
  ASSERT_TRUE(wait_idle(w));
  QTest::qWait(300);  // the surface's render
}

}  // namespace

// Item 10: VTK's default keys were live in the 3-D view: w turned the surface to wireframe and 3
// to magenta stereo, with nothing on screen to undo them.
TEST(TrustXvfb, VtksDefaultKeysLeaveTheThreeDViewAsItWasAndROpensItAgain) {
  if (needs_real_screen()) GTEST_SKIP() << "the 3-D view needs OpenGL; gui.xvfb_trust runs this";
  MainWindow w;
  w.resize(1366, 740);
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));  // Xvfb has no window manager to activate it
  show_surface(w);
  QVTKOpenGLNativeWidget* view = w.surfacePanel()->view();
  ASSERT_NE(view, nullptr);
  vtkRenderer* renderer = w.surfacePanel()->scene().renderer();
  const ViewState opened = view_state(view, renderer);
  ASSERT_FALSE(opened.representations.empty());
  for (int r : opened.representations) ASSERT_EQ(r, VTK_SURFACE);
  ASSERT_EQ(opened.stereo, 0);
  for (char key : std::string("ws3eqfpjtuca")) {
    QTest::keyClick(view, key);
    QTest::qWait(20);
    ASSERT_TRUE(w.isVisible()) << "after " << key;
    expect_same_view(view_state(view, renderer), opened, std::string(1, key));
  }
  // r puts a turned view back where it opened.
  renderer->GetActiveCamera()->Azimuth(40);
  renderer->GetActiveCamera()->Elevation(10);
  QTest::keyClick(view, 'r');
  QTest::qWait(20);
  expect_same_view(view_state(view, renderer), opened, "r");
}

namespace {

/// The boxes of the clusters of pixels of one colour: glyphs closer than 3 px are one label.
std::vector<QRect> colour_boxes(const QImage& image, bool (*is)(QRgb)) {
  const int w = image.width(), h = image.height();
  std::vector<char> mask(static_cast<std::size_t>(w) * h), seen(mask.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) mask[static_cast<std::size_t>(y) * w + x] = is(image.pixel(x, y));
  std::vector<QRect> boxes;
  for (int start = 0; start < w * h; ++start) {
    if (!mask[start] || seen[start]) continue;
    QRect box(start % w, start / w, 1, 1);
    std::vector<int> todo{start};
    seen[start] = 1;
    while (!todo.empty()) {
      const int at = todo.back();
      todo.pop_back();
      box |= QRect(at % w, at / w, 1, 1);
      for (int dy = -3; dy <= 3; ++dy)
        for (int dx = -3; dx <= 3; ++dx) {
          const int x = at % w + dx, y = at / w + dy;
          if (x < 0 || y < 0 || x >= w || y >= h) continue;
          const int next = y * w + x;
          if (mask[next] && !seen[next]) {
            seen[next] = 1;
            todo.push_back(next);
          }
        }
    }
    boxes.push_back(box);
  }
  return boxes;
}

bool reddish(QRgb c) {
  return qRed(c) > 200 && qGreen(c) < 170 && qBlue(c) < 170;
}
bool bluish(QRgb c) {
  return qBlue(c) > 200 && qRed(c) < 170 && qGreen(c) < 170;
}

/// The view drawn with only its axes, the x labels red and the y labels blue: no x label's box
/// touches a y label's (one pixel apart at least).
void expect_corner_apart(MainWindow& w, const char* which) {
  QVTKOpenGLNativeWidget* view = w.surfacePanel()->view();
  ASSERT_NE(view, nullptr);
  vtkRenderer* renderer = w.surfacePanel()->scene().renderer();
  vtkCubeAxesActor* axes = nullptr;
  vtkPropCollection* props = renderer->GetViewProps();
  props->InitTraversal();
  std::vector<vtkProp*> hidden;
  while (vtkProp* prop = props->GetNextProp()) {
    if (auto* cube = vtkCubeAxesActor::SafeDownCast(prop))
      axes = cube;
    else if (prop->GetVisibility()) {
      prop->VisibilityOff();
      hidden.push_back(prop);
    }
  }
  ASSERT_NE(axes, nullptr);
  double x_colour[3], y_colour[3];
  axes->GetLabelTextProperty(0)->GetColor(x_colour);
  axes->GetLabelTextProperty(1)->GetColor(y_colour);
  axes->GetLabelTextProperty(0)->SetColor(1, 0, 0);
  axes->GetLabelTextProperty(1)->SetColor(0, 0, 1);
  view->renderWindow()->Render();
  const QImage image = view->grabFramebuffer();
  axes->GetLabelTextProperty(0)->SetColor(x_colour);
  axes->GetLabelTextProperty(1)->SetColor(y_colour);
  for (vtkProp* prop : hidden) prop->VisibilityOn();
  const auto xs = colour_boxes(image, reddish), ys = colour_boxes(image, bluish);
  ASSERT_GE(xs.size(), 2u) << which;
  ASSERT_GE(ys.size(), 2u) << which;
  bool apart = true;
  for (const QRect& x : xs)
    for (const QRect& y : ys)
      if (x.adjusted(-1, -1, 1, 1).intersects(y)) {
        apart = false;
        ADD_FAILURE() << which << ": the x label at (" << x.x() << ", " << x.y() << ") " << x.width() << " x "
                      << x.height() << " px touches the y label at (" << y.x() << ", " << y.y() << ") "
                      << y.width() << " x " << y.height();
      }
  if (!apart) {
    const QString saved = QDir::temp().filePath(QStringLiteral("compensim-corner-labels.png"));
    image.save(saved);
    ADD_FAILURE() << "the view, axes only: " << saved.toStdString();
  }
}

}  // namespace

// Item 11c: the last x label and the first y label overlapped where the axes meet, at the
// corner nearest the camera.
TEST(TrustXvfb, TheTwoAxesLabelsDoNotTouchWhereTheAxesMeet) {
  if (needs_real_screen()) GTEST_SKIP() << "the 3-D view needs OpenGL; gui.xvfb_trust runs this";
  MainWindow w;
  w.resize(1366, 740);
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));  // Xvfb has no window manager to activate it
  show_surface(w);
  expect_corner_apart(w, "30 … 60 by 0.1 … 1");
  // Longer labels on both axes: five steps of a decimal range, and a second field's decades.
  w.findChild<QLineEdit*>(QStringLiteral("sweep-values"))->setText(QStringLiteral("15, 30, 45, 60, 75"));
  auto* second = w.findChild<QComboBox*>(QStringLiteral("sweep-param2"));
  second->setCurrentIndex(second->findData(QStringLiteral("errors.gyro_markov_tau_s")));
  w.findChild<QLineEdit*>(QStringLiteral("sweep-values2"))->setText(QStringLiteral("1, 10, 100, 1000"));
  w.model()->setField("errors.gyro_markov_sigma_deg", QStringLiteral("0.05"));
  QTest::mouseClick(w.runBar()->sweepButton(), Qt::LeftButton);
  ASSERT_TRUE(wait_idle(w));
  QTest::qWait(300);
  expect_corner_apart(w, "15 … 75 by 1 … 1000 s");
}

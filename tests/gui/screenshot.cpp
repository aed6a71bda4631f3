// Takes the screenshots of the README and docs/gui.md in a real window (run under xvfb-run by
// CTest): the main window after a stage-1 step sweep over 15…75°, then after a two-parameter sweep with its
// error surface. Saves build/artifacts/main-window-sweep.png and main-window-surface.png.
#include <functional>

#include <QVTKOpenGLNativeWidget.h>
#include <QCheckBox>
#include <QDir>
#include <QElapsedTimer>
#include <QLineEdit>
#include <QPushButton>
#include <QSet>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTest>

#include "common/event_loop_probe.h"
#include "gui/main_window.h"
#include "gui_test_main.h"
#include "plots_qwt/error_plot.h"
#include "plots_qwt/plot_panel.h"
#include "run/run_bar.h"
#include "run/run_controller.h"
#include "run/run_panels.h"
#include "scenario/scenario_model.h"
#include "view3d/opengl_renderer.h"
#include "view3d/surface_panel.h"

using namespace compensim::gui;

namespace {
/// Rests the mouse on the plotted point of `quantity` (paper estimator) at swept value `x`, so
/// the screenshot shows the picker's read-out.
void hover_point(MainWindow& w, const std::string& quantity, double x) {
  compensim::widgets::ErrorPlot* plot = w.plotPanel()->plot();
  for (const QPointF& p : plot->curvePoints(compensim::EstimatorKind::Paper, quantity))
    if (p.x() == x) {
      const QPoint at(static_cast<int>(plot->canvasMap(QwtPlot::xBottom).transform(p.x())),
                      static_cast<int>(plot->canvasMap(QwtPlot::yLeft).transform(p.y())));
      QTest::mouseMove(plot->canvas(), at);
      QTest::qWait(100);
    }
}

void sweep_and_save(MainWindow& w, const QString& file, const std::function<void()>& before_grab = {}) {
  QSignalSpy idle(w.controller(), &compensim::widgets::RunController::idle);
  // A real window: the redraws as points stream in. The click itself may take a while for a
  // surface (OpenGL's first set-up, before the run starts): it is reported apart.
  compensim::widgets::EventLoopProbe probe;
  QElapsedTimer click;
  click.start();
  QTest::mouseClick(w.runBar()->sweepButton(), Qt::LeftButton);
  std::printf("[probe] %s: the Sweep click returned after %.1f ms\n", qPrintable(file),
              click.nsecsElapsed() / 1e6);
  probe.start();
  ASSERT_TRUE(idle.wait(120000));
  probe.stop();
  std::printf("[probe] %s: longest event-loop gap during the sweep %.1f ms\n", qPrintable(file),
              probe.longestGapMs());
  QTest::qWait(500);  // let the last redraw land
  if (before_grab) before_grab();
  QDir().mkpath(QStringLiteral(COMPENSIM_ARTIFACTS));
  const QString path = QStringLiteral(COMPENSIM_ARTIFACTS "/") + file;
  ASSERT_TRUE(w.grab().save(path));
  std::printf("screenshot: %s\n", qPrintable(path));
}
}  // namespace

TEST(Screenshot, MainWindowAfterSweeps) {
  std::printf("[probe] OpenGL renderer: %s\n", qPrintable(compensim::widgets::defaultOpenGLRenderer()));
  MainWindow w;
  w.resize(1500, 940);
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  w.loadPreset(QStringLiteral("small-object-paper"));
  w.model()->setField("trials", QStringLiteral("20000"));
  w.findChild<QLineEdit*>(QStringLiteral("sweep-values"))
      ->setText(QStringLiteral("15, 20, 30, 36, 45, 60, 72, 75"));
  sweep_and_save(w, QStringLiteral("main-window-sweep.png"), [&w] { hover_point(w, "a", 45); });
  // Long enough (≈ 2.5 s) for the surface to redraw several times as its points stream in. The
  // stage-wise estimators only: that is the load docs/gui.md's responsiveness figures were
  // measured under, and joint's iterations would make the sweep some thirty times longer.
  w.monteCarloPanel()->estimatorBox(compensim::EstimatorKind::Joint)->setChecked(false);
  w.model()->setField("trials", QStringLiteral("200000"));
  w.sweepPanel()->secondEnabled()->setChecked(true);
  w.findChild<QLineEdit*>(QStringLiteral("sweep-values2"))
      ->setText(QStringLiteral("0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8"));
  sweep_and_save(w, QStringLiteral("main-window-surface.png"));
  // The last frame reached the screen: updates are back on, and the view shows a coloured surface.
  auto* view = w.surfacePanel()->findChild<QVTKOpenGLNativeWidget*>();
  ASSERT_NE(view, nullptr);
  EXPECT_TRUE(view->updatesEnabled());
  const QImage shown = view->grab().toImage();
  QSet<QRgb> colours;
  for (int y = 0; y < shown.height(); y += 4)
    for (int x = 0; x < shown.width(); x += 4) colours.insert(shown.pixel(x, y));
  EXPECT_GT(colours.size(), 200) << "the 3-D view looks empty";
}

COMPENSIM_GUI_TEST_MAIN

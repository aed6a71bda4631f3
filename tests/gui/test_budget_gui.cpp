// The Budget tab (METHOD.md §8): a budget run from the tab on large-object-paper shows the
// core's numbers as stacked bars and full-run markers, cancel stops it, a scenario edit marks
// it stale, and the Monte Carlo / bound toggle switches the values; the title names the dominant
// source.
#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QRadioButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTest>

#include "budget/budget_controller.h"
#include "budget/budget_panel.h"
#include "compensim/error_budget.h"
#include "compensim/presets.h"
#include "gui/main_window.h"
#include "gui_test_helpers.h"
#include "plots/budget_chart.h"
#include "run/run_panels.h"
#include "scenario/scenario_model.h"

using namespace compensim;
using namespace compensim::gui;
using namespace compensim::gui::testing;

namespace {

bool wait_budget_idle(widgets::BudgetPanel* panel, int timeout_ms = 120000) {
  if (!panel->controller()->isRunning()) return true;
  QSignalSpy idle(panel->controller(), &widgets::BudgetController::idle);
  return idle.wait(timeout_ms);
}

/// The window on large-object-paper with `trials`, paper and joint only (keeps the test short).
void prepare(MainWindow& w, const QString& trials) {
  w.loadPreset(QStringLiteral("large-object-paper"));
  type_into(w, "trials", trials);
  w.monteCarloPanel()->estimatorBox(EstimatorKind::PaperPm)->setChecked(false);
  w.monteCarloPanel()->estimatorBox(EstimatorKind::Refined)->setChecked(false);
}

void select_estimator(widgets::BudgetPanel* panel, EstimatorKind kind) {
  panel->estimatorCombo()->setCurrentIndex(panel->estimatorCombo()->findData(static_cast<int>(kind)));
}

}  // namespace

TEST(BudgetTab, IsATabBesideTheResultsAndShowsTheCoresNumbers) {
  MainWindow w;
  prepare(w, QStringLiteral("3000"));
  widgets::BudgetPanel* panel = w.budgetPanel();
  ASSERT_NE(panel, nullptr);
  EXPECT_GE(w.tabs()->indexOf(panel), 0);
  EXPECT_EQ(w.tabs()->tabText(w.tabs()->indexOf(panel)), QStringLiteral("Budget"));
  EXPECT_TRUE(panel->caption()->text().startsWith(QStringLiteral("No budget yet")));
  w.tabs()->setCurrentWidget(panel);
  ASSERT_TRUE(panel->runButton()->isEnabled());
  QTest::mouseClick(panel->runButton(), Qt::LeftButton);
  EXPECT_TRUE(panel->controller()->isRunning());
  ASSERT_TRUE(wait_budget_idle(panel));
  ASSERT_TRUE(panel->budget().has_value());

  Scenario s = *find_preset("large-object-paper");
  s.trials = 3000;
  const ErrorBudget core = run_error_budget(s, {EstimatorKind::Paper, EstimatorKind::Joint});
  EXPECT_TRUE(panel->caption()->text().startsWith(
      QStringLiteral("Budget of large-object-paper: 3000 trials per source, seed 1, ")))
      << panel->caption()->text().toStdString();

  for (EstimatorKind kind : {EstimatorKind::Paper, EstimatorKind::Joint}) {
    select_estimator(panel, kind);
    const widgets::BudgetChart* chart = panel->chart();
    ASSERT_EQ(chart->sources().size(), 4u);  // a ship: the motion source too
    const auto& lines = core.estimator(kind)->view(ResultView::Chained)->lines;
    ASSERT_EQ(chart->quantities().size(), static_cast<int>(lines.size()));
    for (int q = 0; q < chart->quantities().size(); ++q) {
      const BudgetLine& line = lines[static_cast<std::size_t>(q)];
      EXPECT_EQ(chart->quantities()[q].toStdString(), line.quantity);
      EXPECT_EQ(chart->fullValues()[q], line.full_pct) << line.quantity;
      double height = 0;
      for (int s_index = 0; s_index < 4; ++s_index) {
        const double expected = line.share[static_cast<std::size_t>(s_index)] * line.quadrature_pct;
        EXPECT_DOUBLE_EQ(chart->segments()[q][s_index], std::isfinite(expected) ? expected : 0.0)
            << line.quantity;
        height += chart->segments()[q][s_index];
      }
      EXPECT_NEAR(height, line.quadrature_pct, 1e-12 * (1 + line.quadrature_pct)) << line.quantity;
    }
    // The title names the source with the largest share of the field error, and its share.
    const BudgetLine* field = core.estimator(kind)->line(ResultView::Chained, "field");
    ASSERT_TRUE(field && field->dominant());
    const QString title = chart->title().text();
    EXPECT_TRUE(title.startsWith(QStringLiteral("Largest share of the field error:\n")))
        << title.toStdString();
    EXPECT_TRUE(
        title.endsWith(QStringLiteral(" (%1 %)").arg(100 * field->share[*field->dominant()], 0, 'g', 3)))
        << title.toStdString();
  }
}

TEST(BudgetTab, TheToggleSwitchesBetweenMonteCarloAndTheBound) {
  MainWindow w;
  prepare(w, QStringLiteral("2000"));
  widgets::BudgetPanel* panel = w.budgetPanel();
  panel->startBudget();
  ASSERT_TRUE(wait_budget_idle(panel));
  ASSERT_TRUE(panel->budget().has_value());
  select_estimator(panel, EstimatorKind::Paper);
  const ErrorBudget& b = *panel->budget();
  const double mc_H = panel->chart()->fullValues()[0];
  EXPECT_EQ(mc_H, b.estimator(EstimatorKind::Paper)->line(ResultView::Chained, "H")->full_pct);

  panel->boundButton()->click();
  const widgets::BudgetChart* chart = panel->chart();
  EXPECT_EQ(chart->sources().size(), 3u);  // motion has no bound term
  EXPECT_EQ(chart->fullValues()[0], b.bound.line("H")->full_pct);
  EXPECT_NE(chart->fullValues()[0], mc_H);
  for (int s = 0; s < 3; ++s)
    EXPECT_DOUBLE_EQ(chart->segments()[0][s], b.bound.line("H")->share[static_cast<std::size_t>(s)] *
                                                  b.bound.line("H")->quadrature_pct);

  panel->monteCarloButton()->click();
  EXPECT_EQ(panel->chart()->fullValues()[0], mc_H);
  EXPECT_EQ(panel->chart()->sources().size(), 4u);
}

TEST(BudgetTab, ACancelledBudgetIsNotShownAndSaysSo) {
  MainWindow w;
  prepare(w, QStringLiteral("20000000"));
  widgets::BudgetPanel* panel = w.budgetPanel();
  QSignalSpy progress(panel->controller(), &widgets::BudgetController::progress);
  panel->startBudget();
  ASSERT_TRUE(panel->cancelButton()->isEnabled());
  ASSERT_TRUE(progress.wait(30000));
  QTest::mouseClick(panel->cancelButton(), Qt::LeftButton);
  ASSERT_TRUE(wait_budget_idle(panel, 30000));
  EXPECT_FALSE(panel->budget().has_value());
  EXPECT_TRUE(panel->chart()->quantities().isEmpty());
  EXPECT_TRUE(
      panel->caption()->text().startsWith(QStringLiteral("Budget of large-object-paper cancelled after ")))
      << panel->caption()->text().toStdString();
  EXPECT_TRUE(panel->runButton()->isEnabled());
  EXPECT_FALSE(panel->cancelButton()->isEnabled());
}

TEST(BudgetTab, AScenarioEditMarksTheBudgetStale) {
  MainWindow w;
  prepare(w, QStringLiteral("1000"));
  widgets::BudgetPanel* panel = w.budgetPanel();
  panel->startBudget();
  ASSERT_TRUE(wait_budget_idle(panel));
  ASSERT_TRUE(panel->budget().has_value());
  EXPECT_FALSE(panel->isStale());
  EXPECT_FALSE(panel->caption()->text().contains(QStringLiteral("has changed")));
  const QVector<double> before = panel->chart()->fullValues();
  type_into(w, "trials", QStringLiteral("1200"));
  EXPECT_TRUE(panel->isStale());
  EXPECT_TRUE(panel->caption()->text().startsWith(
      QStringLiteral("Budget of large-object-paper: 1000 trials per source")));
  EXPECT_TRUE(panel->caption()->text().contains(
      QStringLiteral("Budget of large-object-paper — the scenario has changed since; run the budget again.")))
      << panel->caption()->text().toStdString();
  EXPECT_EQ(panel->chart()->fullValues(), before);  // what was computed, still shown, marked stale
  // A new budget is current again.
  panel->startBudget();
  ASSERT_TRUE(wait_budget_idle(panel));
  EXPECT_FALSE(panel->isStale());
  EXPECT_TRUE(panel->caption()->text().startsWith(
      QStringLiteral("Budget of large-object-paper: 1200 trials per source")));
}

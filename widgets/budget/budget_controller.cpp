#include "budget/budget_controller.h"

#include <memory>

#include <QMetaObject>

#include "run/background_priority.h"
#include "run/run_controller.h"

Q_DECLARE_METATYPE(compensim::ErrorBudget)

namespace compensim::widgets {

BudgetController::BudgetController(QObject* parent) : QObject(parent) {
  qRegisterMetaType<compensim::ErrorBudget>("compensim::ErrorBudget");
}

BudgetController::~BudgetController() {
  worker_.stop();
}

void BudgetController::start(const Scenario& scenario, const std::vector<EstimatorKind>& kinds,
                             unsigned threads) {
  // Progress is called from the engine's threads, serialised; emitting is thread-safe, delivery queued.
  const RunOptions options = throttledRunOptions(
      threads, worker_.cancelFlag(), [this](std::uint64_t done, std::uint64_t total, double elapsed_s) {
        emit progress(done, total, elapsed_s);
      });
  worker_.start(
      this, [this] { emit started(); },
      [this, scenario, kinds, options] { emit finished(run_error_budget(scenario, kinds, options)); },
      [this](const QString& message, const std::shared_ptr<const InputError>&) { emit failed(message); },
      [this] { emit idle(); });
}

void BudgetController::cancel() {
  worker_.cancel();
}

}  // namespace compensim::widgets

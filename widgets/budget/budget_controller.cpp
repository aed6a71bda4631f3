#include "budget_controller.h"

#include <memory>

#include <QMetaObject>

#include "background_priority.h"
#include "run_controller.h"

Q_DECLARE_METATYPE(compensim::ErrorBudget)

namespace compensim::widgets {

BudgetController::BudgetController(QObject* parent) : QObject(parent) {
  qRegisterMetaType<compensim::ErrorBudget>("compensim::ErrorBudget");
}

BudgetController::~BudgetController() {
  cancel_ = true;
  if (worker_.joinable()) worker_.join();
}

void BudgetController::start(const Scenario& scenario, const std::vector<EstimatorKind>& kinds, unsigned threads) {
  if (running_) return;
  if (worker_.joinable()) worker_.join();  // the previous budget has ended (idle was sent)
  cancel_ = false;
  running_ = true;
  emit started();
  // Called from the engine's threads, serialised; emitting is thread-safe, delivery queued.
  const RunOptions options = throttledRunOptions(threads, &cancel_, [this](std::uint64_t done, std::uint64_t total,
                                                                           double elapsed_s) {
    emit progress(done, total, elapsed_s);
  });
  worker_ = std::thread([this, scenario, kinds, options] {
    lowerCurrentThreadPriority();  // the core's pool, spawned from here, inherits it
    try {
      emit finished(run_error_budget(scenario, kinds, options));
    } catch (const std::exception& e) {
      emit failed(QString::fromUtf8(e.what()));
    }
    QMetaObject::invokeMethod(this, [this] {
      running_ = false;
      emit idle();
    }, Qt::QueuedConnection);
  });
}

void BudgetController::cancel() { cancel_ = true; }

}  // namespace compensim::widgets

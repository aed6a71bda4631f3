#include "budget_controller.h"

#include <memory>

#include <QMetaObject>

#include "background_priority.h"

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
  RunOptions options;
  options.threads = threads;
  options.cancel = &cancel_;
  auto last = std::make_shared<std::chrono::steady_clock::time_point>();
  // Called from the engine's threads, serialised; emitting is thread-safe, delivery queued.
  options.on_progress = [this, last](const Progress& p) {
    const auto now = std::chrono::steady_clock::now();
    if (p.trials_done != p.trials_total && now - *last < kProgressInterval) return;
    *last = now;
    emit progress(p.trials_done, p.trials_total, p.elapsed_s);
  };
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

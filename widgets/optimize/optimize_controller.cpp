#include "optimize/optimize_controller.h"

#include <QMetaObject>
#include <QPointer>

#include "run/background_priority.h"

namespace compensim::widgets {

OptimizeController::OptimizeController(QObject* parent) : QObject(parent) {}

OptimizeController::~OptimizeController() {
  cancel_ = true;
  join();
}

void OptimizeController::join() {
  if (worker_.joinable()) worker_.join();
}

void OptimizeController::cancel() {
  cancel_ = true;
}

void OptimizeController::start(const Scenario& scenario, const PlanSearchSpec& spec) {
  if (running_) return;
  join();  // the previous worker has posted its last event already
  running_ = true;
  cancel_ = false;
  top_.clear();
  result_.reset();
  emit started();
  emit topChanged();
  // Everything the worker reports is posted to this object's (the GUI) thread; QPointer drops
  // events that arrive after the controller is gone (it joins first, so none should).
  QPointer<OptimizeController> self(this);
  const auto post = [self](auto&& call) {
    QMetaObject::invokeMethod(self.data(), std::forward<decltype(call)>(call), Qt::QueuedConnection);
  };
  worker_ = std::thread([this, post, scenario, spec] {
    lowerCurrentThreadPriority();  // as the run controller's thread: the window stays responsive
    SearchOptions options;
    options.cancel = &cancel_;
    options.on_progress = [post, this](const SearchProgress& p) {
      const QString phase = QString::fromLatin1(p.phase);
      post([this, phase, p] { emit progress(phase, static_cast<int>(p.done), static_cast<int>(p.total)); });
    };
    options.on_top = [post, this](const std::vector<RankedPlan>& top) {
      post([this, top] {
        top_ = top;
        emit topChanged();
      });
    };
    try {
      auto result = std::make_shared<PlanSearchResult>(search_best_plan(scenario, spec, options));
      post([this, result] {
        top_ = result->best;
        result_ = std::make_unique<PlanSearchResult>(*result);
        running_ = false;
        emit topChanged();
        emit finished(result_->cancelled);
        emit idle();
      });
    } catch (const std::exception& e) {
      const QString message = QString::fromStdString(e.what());
      const auto* input = dynamic_cast<const InputError*>(&e);
      std::shared_ptr<const InputError> refusal =
          input ? std::make_shared<const InputError>(*input) : nullptr;
      post([this, message, refusal] {
        running_ = false;
        emit failed(message, refusal);
        emit idle();
      });
    }
  });
}

}  // namespace compensim::widgets

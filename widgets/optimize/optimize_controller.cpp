#include "optimize/optimize_controller.h"

namespace compensim::widgets {

OptimizeController::OptimizeController(QObject* parent) : QObject(parent) {}

OptimizeController::~OptimizeController() {
  worker_.stop();
}

void OptimizeController::cancel() {
  worker_.cancel();
}

void OptimizeController::start(const Scenario& scenario, const PlanSearchSpec& spec) {
  const auto begin = [this] {
    top_.clear();
    result_.reset();
    emit started();
    emit topChanged();
  };
  // The ranking and the result live on the GUI thread: the worker posts them there, in order,
  // and the worker's idle() comes after its last post.
  const auto work = [this, scenario, spec] {
    SearchOptions options;
    options.cancel = worker_.cancelFlag();
    options.on_progress = [this](const SearchProgress& p) {
      const QString phase = QString::fromLatin1(p.phase);
      post([this, phase, p] { emit progress(phase, static_cast<int>(p.done), static_cast<int>(p.total)); });
    };
    options.on_top = [this](const std::vector<RankedPlan>& top) {
      post([this, top] {
        top_ = top;
        emit topChanged();
      });
    };
    auto result = std::make_shared<PlanSearchResult>(search_best_plan(scenario, spec, options));
    post([this, result] {
      top_ = result->best;
      result_ = std::make_unique<PlanSearchResult>(*result);
      emit topChanged();
      emit finished(result_->cancelled);
    });
  };
  const auto report_failure = [this](const QString& message, std::shared_ptr<const InputError> refusal) {
    post([this, message, refusal] { emit failed(message, refusal); });
  };
  worker_.start(this, begin, work, report_failure, [this] { emit idle(); });
}

}  // namespace compensim::widgets

#include "compensim/monte_carlo.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <map>
#include <mutex>
#include <string>
#include <system_error>
#include <thread>

#include "compensim/errors.h"
#include "compensim/limits.h"
#include "compensim/result_views.h"

namespace compensim {
namespace {

constexpr std::size_t kViewCount = std::size(kResultViews);

/// The accumulators of one estimator: one per row of kViewQuantities (result_views.h), and the
/// failed trials per view.
struct EstimatorSums {
  PowerSums slot[kViewQuantityCount];
  std::uint64_t failed[kViewCount] = {};
  std::uint64_t unconverged = 0;
  /// Each Scalar row's true value: a chunk is one study's, so its first trial fills them once.
  double truth[kViewQuantityCount] = {};
  bool truth_known = false;
};

struct EstimatorMoments {
  Moments slot[kViewQuantityCount];
  std::uint64_t failed[kViewCount] = {};
  std::uint64_t unconverged = 0;

  void merge(const EstimatorSums& sums) {
    for (std::size_t k = 0; k < kViewQuantityCount; ++k) slot[k].merge(sums.slot[k].moments());
    for (std::size_t v = 0; v < kViewCount; ++v) failed[v] += sums.failed[v];
    unconverged += sums.unconverged;
  }
};

struct ChunkStats {
  std::uint64_t trials = 0;
  std::vector<EstimatorSums> per_estimator;
};

/// Adds one trial's errors against the truth (docs/model.md §4): each view's quantities where the
/// trial gave that view's estimates, else one failed trial of that view. A Scalar quantity adds
/// q̂ − q, a Vector one the squared norm of its components' errors. The tables are constant
/// data: unrolled, the loop reads each estimate at a fixed place, as a hand-written one would.
void accumulate(const TrialEstimate& e, const Truth& t, EstimatorSums& sums) {
  if (!sums.truth_known) {
    for (std::size_t k = 0; k < kViewQuantityCount; ++k)
      if (const auto truth = kViewQuantities[k].quantity->truth) sums.truth[k] = truth(t);
    sums.truth_known = true;
  }
  bool ok[kViewCount];
  for (std::size_t v = 0; v < kViewCount; ++v) {
    ok[v] = e.*kResultViews[v].ok;
    if (ok[v]) continue;
    ++sums.failed[v];
    if (!kResultViews[v].isolated() && e.unconverged) ++sums.unconverged;
  }
  double error[kViewQuantityCount];
#pragma GCC unroll 64
  for (std::size_t k = 0; k < kViewQuantityCount; ++k) {
    const ViewQuantity& q = kViewQuantities[k];
    if (!ok[static_cast<std::size_t>(q.view)]) continue;
    if (q.quantity->kind == ErrorKind::Vector) {
      const double d0 = error[component_row(k, 0)], d1 = error[component_row(k, 1)];
      error[k] = d0 * d0 + d1 * d1;
    } else {
      error[k] = q.estimate.of(e) - sums.truth[k];
    }
    sums.slot[k].add(error[k]);
  }
}

/// The true value of a Vector quantity's c-th component (the field's H and Z).
double component_truth(std::size_t row, int c, const Truth& t) {
  return kViewQuantities[component_row(row, c)].quantity->truth(t);
}

EstimatorResult summarize(EstimatorKind kind, const Estimator& estimator, const EstimatorMoments& m,
                          const Truth& t) {
  EstimatorResult r;
  r.kind = kind;
  r.unconverged_trials = m.unconverged;
  r.has_isolated = estimator.has_isolated_stages();
  for (std::size_t v = 0; v < kViewCount; ++v)
    if (!kResultViews[v].isolated() || r.has_isolated) kResultViews[v].failed_trials(r) = m.failed[v];
  for (std::size_t k = 0; k < kViewQuantityCount; ++k) {
    const ViewQuantity& q = kViewQuantities[k];
    if (view_info(q.view).isolated() && !r.has_isolated) continue;
    if (q.quantity->kind == ErrorKind::Vector)
      q.field_stats(r) =
          summarize_squared_field_errors(m.slot[k], component_truth(k, 0, t), component_truth(k, 1, t));
    else
      q.stats(r) = summarize_errors(m.slot[k], q.quantity->truth(t));
  }
  return r;
}

/// A study while it runs: its ordered merge state.
struct StudyRun {
  std::shared_ptr<const PreparedStudy> study;  // released once the study's result is out
  std::uint64_t chunks = 0, next_merge = 0, trials_merged = 0;
  std::map<std::uint64_t, ChunkStats> pending;  // finished out of order; at most ~threads entries
  std::vector<EstimatorMoments> totals;
  bool finished = false;
  double elapsed_s = 0;
};

StudyResult finalize(const StudyRun& run, unsigned threads, bool cancelled) {
  const PreparedStudy& study = *run.study;
  StudyResult result;
  result.scenario = study.simulator().scenario();
  result.trials_done = run.trials_merged;
  result.threads = threads;
  result.elapsed_s = run.elapsed_s;
  result.cancelled = cancelled;
  result.bound = study.bound();
  for (std::size_t e = 0; e < study.kinds().size(); ++e) {
    if (!study.estimators()[e]) {
      EstimatorResult r;
      r.kind = study.kinds()[e];
      r.degenerate = study.degenerate_reasons()[e];
      result.estimators.push_back(r);
      continue;
    }
    result.estimators.push_back(
        summarize(study.kinds()[e], *study.estimators()[e], run.totals[e], result.scenario.truth));
  }
  return result;
}

}  // namespace

PreparedStudy::PreparedStudy(const Scenario& scenario, const std::vector<EstimatorKind>& kinds,
                             bool refuse_degenerate)
    : PreparedStudy(scenario, scenario, kinds, refuse_degenerate) {}

PreparedStudy::PreparedStudy(const Scenario& scenario, const Scenario& estimated_for,
                             const std::vector<EstimatorKind>& kinds, bool refuse_degenerate)
    : simulator_(scenario),
      kinds_(kinds),
      // Once per scenario, never per trial (docs/accuracy-limit.md §7).
      bound_(accuracy_bound(scenario, LinearisedModel(scenario, simulator_.plan()),
                            ErrorSigmas::of(scenario.errors))) {
  for (EstimatorKind kind : kinds) {
    try {
      estimators_.push_back(make_estimator(kind, estimated_for, simulator_.plan()));
      degenerate_.emplace_back();
    } catch (const DegeneratePlanError& e) {
      if (refuse_degenerate) throw;
      estimators_.push_back(nullptr);
      degenerate_.push_back(stage_label(e.stage()) + ": " + e.reason());
    }
  }
}

bool PreparedStudy::all_degenerate() const {
  return std::all_of(estimators_.begin(), estimators_.end(), [](const auto& e) { return !e; });
}

unsigned resolve_thread_count(unsigned requested) {
  // docs/limits.md: the pool never exceeds kMaxThreads, the default (all cores) included.
  if (requested > kMaxThreads)
    throw InputError("threads: at most " + std::to_string(kMaxThreads) + ", got " +
                     std::to_string(requested));
  if (requested > 0) return requested;
  return std::min(kMaxThreads, std::max(1u, std::thread::hardware_concurrency()));
}

std::uint64_t chunk_count(std::uint64_t trials) {
  // Not (trials + kChunkTrials - 1) / kChunkTrials: that sum wraps to 0 chunks near 2^64.
  return trials / kChunkTrials + (trials % kChunkTrials != 0 ? 1 : 0);
}

void check_trial_count(std::uint64_t trials) {
  if (trials > kMaxTrials)
    throw InputError("trials: at most " + std::to_string(kMaxTrials) + ", got " + std::to_string(trials));
}

namespace {

/// The studies of a vector the caller owns and has prepared.
class PreparedStudies final : public StudySource {
 public:
  explicit PreparedStudies(const std::vector<const PreparedStudy*>& studies) : studies_(studies) {}
  std::size_t size() const override { return studies_.size(); }
  std::uint64_t trials(std::size_t i) const override { return studies_[i]->simulator().scenario().trials; }
  std::shared_ptr<const PreparedStudy> prepare(std::size_t i) const override {
    return {studies_[i], [](const PreparedStudy*) {}};  // not owned
  }

 private:
  const std::vector<const PreparedStudy*>& studies_;
};

}  // namespace

void run_studies(const std::vector<const PreparedStudy*>& studies, const RunOptions& options,
                 const std::function<void(std::size_t, StudyResult&&)>& on_done) {
  run_studies(PreparedStudies(studies), options, on_done);
}

namespace {

/// One call of run_studies: the studies' chunks handed to a pool of workers, merged in chunk
/// order, and the results emitted in study order (docs/limits.md, "Sweeps": studies are prepared
/// when their first chunk is due and released once their result is out, at most `window_` held
/// at once, so memory does not grow with the number of studies). Everything below the mutex is
/// guarded by it.
class StudyScheduler {
 public:
  StudyScheduler(const StudySource& source, const RunOptions& options,
                 const std::function<void(std::size_t, StudyResult&&)>& on_done)
      : source_(source),
        options_(options),
        on_done_(on_done),
        threads_(resolve_thread_count(options.threads)),
        start_(std::chrono::steady_clock::now()),
        study_count_(source.size()),
        // Emission is in study order; the window only makes a worker wait while the oldest
        // study is still being computed by another.
        window_(4 * static_cast<std::size_t>(threads_) + 4) {
    progress_.studies_total = study_count_;
    for (std::size_t s = 0; s < study_count_; ++s) {
      const std::uint64_t trials = source.trials(s);
      check_trial_count(trials);  // before any work starts
      progress_.trials_total += trials;
      most_chunks_ = std::min<std::uint64_t>(most_chunks_ + chunk_count(trials), threads_);
    }
  }

  void run() {
    run_pool();
    if (failure_) std::rethrow_exception(failure_);
    emit_the_rest();
  }

 private:
  struct Task {
    StudyRun* run;
    std::uint64_t chunk;
  };

  double seconds_since_start() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  /// Under the mutex: emits the finished studies at the front, in order, and releases them.
  void emit_ready() {
    bool moved = false;
    while (!runs_.empty() && runs_.front().finished) {
      on_done_(next_emit_, finalize(runs_.front(), threads_, false));
      runs_.pop_front();
      ++next_emit_;
      moved = true;
    }
    if (moved) window_moved_.notify_all();
  }

  /// Under the mutex: the next study prepared and queued (a study degenerate for every
  /// estimator has nothing to run and is finished at once).
  void prepare_next() {
    StudyRun run;
    run.study = source_.prepare(next_prepare_);
    const PreparedStudy& study = *run.study;
    const std::uint64_t trials = study.simulator().scenario().trials;
    run.chunks = study.all_degenerate() ? 0 : chunk_count(trials);
    run.totals.resize(study.kinds().size());
    ++next_prepare_;
    next_chunk_ = 0;
    if (run.chunks == 0) {
      run.finished = true;
      run.elapsed_s = seconds_since_start();
      progress_.trials_done += trials;
      ++progress_.studies_done;
    }
    runs_.push_back(std::move(run));
    if (runs_.back().finished) emit_ready();
  }

  /// Under the mutex: the next chunk to compute, preparing studies as they are reached; false
  /// when there is nothing left, or the run stopped or was cancelled.
  bool next_task(std::unique_lock<std::mutex>& lock, Task& task) {
    for (;;) {
      if (stop_ || (options_.cancel && options_.cancel->load(std::memory_order_relaxed))) return false;
      if (!runs_.empty() && next_chunk_ < runs_.back().chunks) {
        task = {&runs_.back(), next_chunk_++};
        return true;
      }
      if (next_prepare_ == study_count_) return false;
      if (next_prepare_ - next_emit_ >= window_) {
        window_moved_.wait(lock);
        continue;
      }
      prepare_next();
    }
  }

  /// Under the mutex: a computed chunk, merged in chunk order only, so that the floating-point
  /// sums never depend on scheduling; then progress, and whatever can be emitted.
  void merge(StudyRun& run, std::uint64_t chunk, ChunkStats&& stats) {
    run.pending.emplace(chunk, std::move(stats));
    for (auto it = run.pending.find(run.next_merge); it != run.pending.end();
         it = run.pending.find(run.next_merge)) {
      for (std::size_t e = 0; e < run.totals.size(); ++e) run.totals[e].merge(it->second.per_estimator[e]);
      run.trials_merged += it->second.trials;
      progress_.trials_done += it->second.trials;
      run.pending.erase(it);
      ++run.next_merge;
    }
    if (run.next_merge == run.chunks && !run.finished) {
      run.finished = true;
      run.elapsed_s = seconds_since_start();
      ++progress_.studies_done;
    }
    if (options_.on_progress) {
      progress_.elapsed_s = seconds_since_start();
      options_.on_progress(progress_);
    }
    emit_ready();
    window_moved_.notify_all();  // a waiting worker rechecks cancel and the window
  }

  /// One chunk's trials of one study, outside the mutex.
  static ChunkStats compute(const PreparedStudy& study, std::uint64_t chunk, TrialReadings& readings,
                            TrialEstimate& estimate) {
    const Scenario& scenario = study.simulator().scenario();
    const std::uint64_t begin = chunk * kChunkTrials;
    const std::uint64_t end = std::min(scenario.trials, begin + kChunkTrials);
    ChunkStats stats;
    stats.trials = end - begin;
    stats.per_estimator.resize(study.kinds().size());
    for (std::uint64_t trial = begin; trial < end; ++trial) {
      study.simulator().simulate(trial, readings);
      for (std::size_t e = 0; e < study.estimators().size(); ++e) {
        const Estimator* estimator = study.estimators()[e].get();
        if (!estimator) continue;
        estimator->estimate(readings, estimate);
        accumulate(estimate, scenario.truth, stats.per_estimator[e]);
      }
    }
    return stats;
  }

  void work() {
    TrialReadings readings;
    TrialEstimate estimate;
    std::unique_lock<std::mutex> lock(mutex_);
    try {
      Task task{};
      while (next_task(lock, task)) {
        // A deque keeps its elements in place when it grows or shrinks at the ends, and a run
        // is popped only once finished, which needs this chunk: `task.run` stays valid.
        StudyRun& run = *task.run;
        lock.unlock();
        ChunkStats stats = compute(*run.study, task.chunk, readings, estimate);
        lock.lock();
        merge(run, task.chunk, std::move(stats));
      }
    } catch (...) {
      if (!lock.owns_lock()) lock.lock();
      if (!failure_) failure_ = std::current_exception();
      stop_ = true;  // stop the others
      window_moved_.notify_all();
    }
  }

  /// The workers: this thread alone when one is enough, else a pool that never outnumbers the
  /// chunks (a degenerate study's chunks never run).
  void run_pool() {
    const unsigned spawned = static_cast<unsigned>(std::max<std::uint64_t>(most_chunks_, 1));
    if (spawned <= 1) return work();
    std::vector<std::thread> pool;
    pool.reserve(spawned);
    for (unsigned t = 0; t < spawned; ++t) {
      try {
        pool.emplace_back([this] { work(); });
      } catch (const std::system_error& e) {
        // The system refused a thread (memory, process limits): stop the ones started, join
        // them, and fail with a message instead of destroying joinable threads (which aborts).
        {
          std::lock_guard<std::mutex> lock(mutex_);
          stop_ = true;
          window_moved_.notify_all();
        }
        for (auto& thread : pool) thread.join();
        throw std::runtime_error("cannot start worker thread " + std::to_string(t + 1) + " of " +
                                 std::to_string(spawned) + " (" + e.code().message() +
                                 "); use fewer threads");
      }
    }
    for (auto& thread : pool) thread.join();
  }

  /// Cancelled: what was merged in order stands, marked as cancelled; the rest is reported empty
  /// (prepared now, so that a point degenerate for every estimator is still named as such).
  void emit_the_rest() {
    for (std::size_t s = next_emit_; s < study_count_; ++s) {
      StudyRun run;
      if (!runs_.empty()) {
        run = std::move(runs_.front());
        runs_.pop_front();
      } else {
        run.study = source_.prepare(s);
        run.totals.resize(run.study->kinds().size());
        run.finished = run.study->all_degenerate();
      }
      if (!run.finished) run.elapsed_s = seconds_since_start();
      on_done_(s, finalize(run, threads_, !run.finished));
    }
  }

  const StudySource& source_;
  const RunOptions& options_;
  const std::function<void(std::size_t, StudyResult&&)>& on_done_;
  const unsigned threads_;
  const std::chrono::steady_clock::time_point start_;
  const std::size_t study_count_;
  const std::size_t window_;
  std::uint64_t most_chunks_ = 0;  // sizes the pool

  std::mutex mutex_;
  std::condition_variable window_moved_;
  Progress progress_;
  std::deque<StudyRun> runs_;  // studies next_emit_, next_emit_ + 1, … (prepared, not yet emitted)
  std::size_t next_emit_ = 0, next_prepare_ = 0;
  std::uint64_t next_chunk_ = 0;  // of runs_.back(), the study being dispatched
  bool stop_ = false;
  std::exception_ptr failure_;
};

}  // namespace

void run_studies(const StudySource& source, const RunOptions& options,
                 const std::function<void(std::size_t, StudyResult&&)>& on_done) {
  StudyScheduler(source, options, on_done).run();
}

StudyResult run_study(const Scenario& scenario, const std::vector<EstimatorKind>& kinds,
                      const RunOptions& options) {
  const PreparedStudy study(scenario, kinds, /*refuse_degenerate=*/true);
  StudyResult result;
  run_studies({&study}, options, [&](std::size_t, StudyResult&& r) { result = std::move(r); });
  return result;
}

}  // namespace compensim

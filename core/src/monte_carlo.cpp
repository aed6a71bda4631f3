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

/// Adds one trial's errors against the truth (METHOD.md §4): each view's quantities where the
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
      // Once per scenario, never per trial (METHOD.md §7).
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

void run_studies(const StudySource& source, const RunOptions& options,
                 const std::function<void(std::size_t, StudyResult&&)>& on_done) {
  const unsigned threads = resolve_thread_count(options.threads);
  const auto start = std::chrono::steady_clock::now();
  const auto seconds_since_start = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };

  const std::size_t study_count = source.size();
  Progress progress;
  progress.studies_total = study_count;
  std::uint64_t most_chunks = 0;  // sizes the pool; a degenerate study's chunks never run
  for (std::size_t s = 0; s < study_count; ++s) {
    const std::uint64_t trials = source.trials(s);
    check_trial_count(trials);  // before any work starts
    progress.trials_total += trials;
    most_chunks = std::min<std::uint64_t>(most_chunks + chunk_count(trials), threads);
  }

  // docs/limits.md, "Sweeps": studies are prepared when their first chunk is due and released
  // once their result is out, and no more than `window` are held at once, so memory does not
  // grow with the number of studies (a sweep's points). Emission is in study order; the window
  // only makes a worker wait while the oldest study is still being computed by another.
  const std::size_t window = 4 * static_cast<std::size_t>(threads) + 4;
  std::mutex mutex;  // guards everything below
  std::condition_variable window_moved;
  std::deque<StudyRun> runs;  // studies next_emit, next_emit + 1, … (prepared, not yet emitted)
  std::size_t next_emit = 0, next_prepare = 0;
  bool stop = false;
  std::exception_ptr failure;

  // Under the mutex: emit finished studies in order and release them.
  const auto emit_ready = [&] {
    bool moved = false;
    while (!runs.empty() && runs.front().finished) {
      on_done(next_emit, finalize(runs.front(), threads, false));
      runs.pop_front();
      ++next_emit;
      moved = true;
    }
    if (moved) window_moved.notify_all();
  };

  struct Task {
    StudyRun* run;
    std::uint64_t chunk;
  };
  std::uint64_t next_chunk = 0;  // of runs.back(), the study being dispatched
  // Under the mutex: the next chunk to compute, preparing studies as they are reached; false
  // when there is nothing left (or the run stopped).
  const auto next_task = [&](std::unique_lock<std::mutex>& lock, Task& task) {
    for (;;) {
      if (stop || (options.cancel && options.cancel->load(std::memory_order_relaxed))) return false;
      if (!runs.empty() && next_chunk < runs.back().chunks) {
        task = {&runs.back(), next_chunk++};
        return true;
      }
      if (next_prepare == study_count) return false;
      if (next_prepare - next_emit >= window) {
        window_moved.wait(lock);
        continue;
      }
      StudyRun run;
      run.study = source.prepare(next_prepare);
      const PreparedStudy& study = *run.study;
      const std::uint64_t trials = study.simulator().scenario().trials;
      run.chunks = study.all_degenerate() ? 0 : chunk_count(trials);
      run.totals.resize(study.kinds().size());
      ++next_prepare;
      next_chunk = 0;
      if (run.chunks == 0) {  // all estimators degenerate: nothing to run, known at once
        run.finished = true;
        run.elapsed_s = seconds_since_start();
        progress.trials_done += trials;
        ++progress.studies_done;
      }
      runs.push_back(std::move(run));
      if (runs.back().finished) emit_ready();
    }
  };

  const auto merge = [&](StudyRun& run, std::uint64_t chunk, ChunkStats&& stats) {
    run.pending.emplace(chunk, std::move(stats));
    // Merge in chunk order only: the floating-point sums then never depend on scheduling.
    for (auto it = run.pending.find(run.next_merge); it != run.pending.end();
         it = run.pending.find(run.next_merge)) {
      for (std::size_t e = 0; e < run.totals.size(); ++e) run.totals[e].merge(it->second.per_estimator[e]);
      run.trials_merged += it->second.trials;
      progress.trials_done += it->second.trials;
      run.pending.erase(it);
      ++run.next_merge;
    }
    if (run.next_merge == run.chunks && !run.finished) {
      run.finished = true;
      run.elapsed_s = seconds_since_start();
      ++progress.studies_done;
    }
    if (options.on_progress) {
      progress.elapsed_s = seconds_since_start();
      options.on_progress(progress);
    }
    emit_ready();
    window_moved.notify_all();  // a waiting worker rechecks cancel and the window
  };

  const auto worker = [&] {
    TrialReadings readings;
    TrialEstimate estimate;
    std::unique_lock<std::mutex> lock(mutex);
    try {
      Task task{};
      while (next_task(lock, task)) {
        // A deque keeps its elements in place when it grows or shrinks at the ends, and a run
        // is popped only once finished, which needs this chunk: `task.run` stays valid.
        StudyRun& run = *task.run;
        lock.unlock();
        const PreparedStudy& study = *run.study;
        const Scenario& scenario = study.simulator().scenario();
        const std::uint64_t begin = task.chunk * kChunkTrials;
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
        lock.lock();
        merge(run, task.chunk, std::move(stats));
      }
    } catch (...) {
      if (!lock.owns_lock()) lock.lock();
      if (!failure) failure = std::current_exception();
      stop = true;  // stop the others
      window_moved.notify_all();
    }
  };

  const unsigned spawned = static_cast<unsigned>(std::max<std::uint64_t>(most_chunks, 1));
  if (spawned <= 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    pool.reserve(spawned);
    for (unsigned t = 0; t < spawned; ++t) {
      try {
        pool.emplace_back(worker);
      } catch (const std::system_error& e) {
        // The system refused a thread (memory, process limits): stop the ones started, join
        // them, and fail with a message instead of destroying joinable threads (which aborts).
        {
          std::lock_guard<std::mutex> lock(mutex);
          stop = true;
          window_moved.notify_all();
        }
        for (auto& thread : pool) thread.join();
        throw std::runtime_error("cannot start worker thread " + std::to_string(t + 1) + " of " +
                                 std::to_string(spawned) + " (" + e.code().message() +
                                 "); use fewer threads");
      }
    }
    for (auto& thread : pool) thread.join();
  }
  if (failure) std::rethrow_exception(failure);

  // Cancelled: what was merged in order stands, marked as cancelled; the rest is reported empty
  // (prepared now, so that a point degenerate for every estimator is still named as such).
  for (std::size_t s = next_emit; s < study_count; ++s) {
    StudyRun run;
    if (!runs.empty()) {
      run = std::move(runs.front());
      runs.pop_front();
    } else {
      run.study = source.prepare(s);
      run.totals.resize(run.study->kinds().size());
      run.finished = run.study->all_degenerate();
    }
    if (!run.finished) run.elapsed_s = seconds_since_start();
    on_done(s, finalize(run, threads, !run.finished));
  }
}

StudyResult run_study(const Scenario& scenario, const std::vector<EstimatorKind>& kinds,
                      const RunOptions& options) {
  const PreparedStudy study(scenario, kinds, /*refuse_degenerate=*/true);
  StudyResult result;
  run_studies({&study}, options, [&](std::size_t, StudyResult&& r) { result = std::move(r); });
  return result;
}

}  // namespace compensim

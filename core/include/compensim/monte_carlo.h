// The Monte Carlo engine (docs/model.md §4): N trials of simulate → estimate, chained and
// isolated per-stage statistics, multi-threaded over fixed chunks of trials whose statistics
// merge in chunk order — so a seed gives bit-identical results for any thread count.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "compensim/accuracy_limit.h"
#include "compensim/estimator.h"
#include "compensim/scenario.h"
#include "compensim/simulator.h"
#include "compensim/statistics.h"

namespace compensim {

/// Trials per chunk: the unit of work and of ordered merging. A constant, not an option —
/// changing it changes the rounding of the merged statistics.
inline constexpr std::uint64_t kChunkTrials = 4096;

struct ChainedStats {
  QuantityStats H, Z, a, P, a_m, P_m;
  FieldStats field;
};
/// Each stage fed the truth of the stages before it (docs/model.md §4 "isolated").
struct IsolatedStats {
  QuantityStats stage1_H1, stage1_Z1, stage1_P_m;  ///< H1 = a_m H, Z1 = a_m Z, P_m
  QuantityStats stage2_a_m, stage2_H, stage2_Z;
  QuantityStats stage3_a, stage3_P;
  std::uint64_t failed_trials[3] = {0, 0, 0};  ///< per stage
};

struct EstimatorResult {
  EstimatorKind kind;
  std::string degenerate;                ///< non-empty: the plan is degenerate for it; no statistics
  std::uint64_t failed_trials = 0;       ///< chained failures (ill-conditioned, a_m ≈ 0, or unconverged)
  std::uint64_t unconverged_trials = 0;  ///< of those, an iterative estimator's non-converged trials
  ChainedStats chained;
  bool has_isolated = false;
  IsolatedStats isolated;
};

struct StudyResult {
  Scenario scenario;              ///< fully resolved
  std::uint64_t trials_done = 0;  ///< == scenario.trials unless cancelled
  unsigned threads = 1;
  double elapsed_s = 0;
  bool cancelled = false;
  std::vector<EstimatorResult> estimators;
  AccuracyBound bound;  ///< the scenario's accuracy limit (docs/accuracy-limit.md §2)
};

/// One study ready to run: the simulator and the estimators prepared for its plan.
class PreparedStudy {
 public:
  /// With `refuse_degenerate`, a plan degenerate for any estimator throws DegeneratePlanError
  /// (docs/estimators.md §1: refused before any trial); otherwise that estimator is marked and skipped.
  PreparedStudy(const Scenario& scenario, const std::vector<EstimatorKind>& kinds, bool refuse_degenerate);
  /// Readings simulated from `simulated`, estimators prepared for `estimated_for` (same truth
  /// and plan, other instrument errors): an error budget's one-source runs keep the full
  /// scenario's estimators, so an estimator that weights by the errors (joint) is the same
  /// estimator in every run (docs/budget.md §2).
  PreparedStudy(const Scenario& simulated, const Scenario& estimated_for,
                const std::vector<EstimatorKind>& kinds, bool refuse_degenerate);

  const Simulator& simulator() const { return simulator_; }
  const std::vector<EstimatorKind>& kinds() const { return kinds_; }
  /// Null where the plan is degenerate for that estimator.
  const std::vector<std::unique_ptr<Estimator>>& estimators() const { return estimators_; }
  const std::vector<std::string>& degenerate_reasons() const { return degenerate_; }
  bool all_degenerate() const;
  const AccuracyBound& bound() const { return bound_; }

 private:
  Simulator simulator_;
  std::vector<EstimatorKind> kinds_;
  AccuracyBound bound_;
  std::vector<std::unique_ptr<Estimator>> estimators_;
  std::vector<std::string> degenerate_;
};

struct Progress {
  std::uint64_t trials_done = 0, trials_total = 0;
  std::size_t studies_done = 0, studies_total = 0;
  double elapsed_s = 0;
};

struct RunOptions {
  unsigned threads = 0;  ///< worker threads; 0 = all cores. Results never depend on it.
  /// Called after each merged chunk, serialised, from whichever thread merged it: keep it short.
  std::function<void(const Progress&)> on_progress;
  /// Checked between chunks (a chunk is kChunkTrials trials): set it to stop early.
  const std::atomic<bool>* cancel = nullptr;
};

/// Studies made on demand: run_studies prepares each one when its first chunk is due and releases
/// it once its result is out, so the memory of a long sweep does not grow with its points
/// (docs/limits.md, "Sweeps"). The calls come one at a time, from any worker thread.
class StudySource {
 public:
  virtual ~StudySource() = default;
  virtual std::size_t size() const = 0;
  /// Study i's trial count, without preparing it (progress and the trial limit need all of them
  /// before any work starts).
  virtual std::uint64_t trials(std::size_t i) const = 0;
  virtual std::shared_ptr<const PreparedStudy> prepare(std::size_t i) const = 0;
};

/// Runs the studies over one shared pool (chunks of all studies interleave, so no core idles
/// while one study ends). `on_done(i, result)` is called in study order, serialised.
void run_studies(const std::vector<const PreparedStudy*>& studies, const RunOptions& options,
                 const std::function<void(std::size_t, StudyResult&&)>& on_done);
/// The same over studies made on demand; at most a few per thread are held at once.
void run_studies(const StudySource& source, const RunOptions& options,
                 const std::function<void(std::size_t, StudyResult&&)>& on_done);

/// One study; throws DegeneratePlanError for a degenerate plan (docs/estimators.md §1).
StudyResult run_study(const Scenario& scenario, const std::vector<EstimatorKind>& kinds,
                      const RunOptions& options = {});

/// The pool's size: `requested`, or all cores for 0, capped at kMaxThreads (docs/limits.md);
/// throws InputError for more than kMaxThreads.
unsigned resolve_thread_count(unsigned requested);

/// Chunks of kChunkTrials for `trials`, the last one partial; exact up to 2^64 - 1.
std::uint64_t chunk_count(std::uint64_t trials);

/// Throws InputError("trials: at most …") above kMaxTrials (docs/limits.md); run_studies checks
/// every study with it before any trial runs.
void check_trial_count(std::uint64_t trials);

}  // namespace compensim

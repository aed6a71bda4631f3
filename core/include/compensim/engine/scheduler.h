// The engine (docs/architecture.md, "The engine and the study"): studies cut into fixed chunks of
// trials on one pool of threads, each chunk's sums merged in chunk order, so that a seed gives
// bit-identical results for any thread count; cancel between chunks, progress after each merge,
// and a window of studies made on demand so that a long sweep's memory does not grow with it.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "compensim/engine/study.h"

namespace compensim::engine {

/// Trials per chunk: the unit of work and of ordered merging. A constant, not an option —
/// changing it changes the rounding of the merged statistics.
inline constexpr std::uint64_t kChunkTrials = 4096;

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

/// Studies made on demand: run_studies makes each one when its first chunk is due and releases
/// it once its result is out, so the memory of a long sweep does not grow with its points
/// (docs/limits.md, "Sweeps"). The calls come one at a time, from any worker thread.
class StudySource {
 public:
  virtual ~StudySource() = default;
  virtual std::size_t size() const = 0;
  /// Study i's trial count, without making it (progress and the trial limit need all of them
  /// before any work starts).
  virtual std::uint64_t trials(std::size_t i) const = 0;
  virtual std::shared_ptr<const Study> study(std::size_t i) const = 0;
};

/// A source whose studies are all of one method's type S: its results come back typed.
template <class S>
class TypedStudySource : public StudySource {
 public:
  virtual std::shared_ptr<const S> prepare(std::size_t i) const = 0;
  std::shared_ptr<const Study> study(std::size_t i) const final { return prepare(i); }
};

/// Studies that the caller owns and has made.
template <class S>
class BorrowedStudies final : public TypedStudySource<S> {
 public:
  explicit BorrowedStudies(const std::vector<const S*>& studies) : studies_(studies) {}
  std::size_t size() const override { return studies_.size(); }
  std::uint64_t trials(std::size_t i) const override { return studies_[i]->trials(); }
  std::shared_ptr<const S> prepare(std::size_t i) const override {
    return {studies_[i], [](const S*) {}};  // not owned
  }

 private:
  const std::vector<const S*>& studies_;
};

/// Called in study order, serialised, with each study and what the engine made of it.
using OnStudyDone = std::function<void(std::size_t, const Study&, FinishedStudy&&)>;

/// Runs the studies over one shared pool (chunks of all studies interleave, so no core idles
/// while one study ends). Cancelled, the studies not finished come back with what was merged in
/// order, marked cancelled. Throws InputError for a study over kMaxTrials or a pool over
/// kMaxThreads before any trial runs; a study's own exception stops the pool and is rethrown.
void run_studies(const StudySource& source, const RunOptions& options, const OnStudyDone& on_done);

/// The same, each study handed back as the S that `source` made.
template <class S, class OnDone>
void run_typed_studies(const TypedStudySource<S>& source, const RunOptions& options, const OnDone& on_done) {
  run_studies(source, options, [&on_done](std::size_t i, const Study& study, FinishedStudy&& finished) {
    // TypedStudySource::study() makes nothing but S.
    on_done(i, static_cast<const S&>(study), std::move(finished));
  });
}

/// The pool's size: `requested`, or all cores for 0, capped at kMaxThreads (docs/limits.md);
/// throws InputError for more than kMaxThreads.
unsigned resolve_thread_count(unsigned requested);

/// Chunks of kChunkTrials for `trials`, the last one partial; exact up to 2^64 - 1.
std::uint64_t chunk_count(std::uint64_t trials);

/// Throws InputError("trials: at most …") above kMaxTrials (docs/limits.md); run_studies checks
/// every study with it before any trial runs.
void check_trial_count(std::uint64_t trials);

}  // namespace compensim::engine

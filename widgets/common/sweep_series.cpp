#include "common/sweep_series.h"

#include <cmath>

namespace compensim::widgets {

PointState point_state(const SweepPoint& point) {
  // A plan degenerate for every estimator runs no trials, cancelled or not: it is known anyway.
  if (!point.degenerate.empty()) return PointState::Degenerate;
  if (!point.result.cancelled) return PointState::Computed;
  return point.result.trials_done > 0 ? PointState::Partial : PointState::NotComputed;
}

std::vector<Series> sweep_series(const SweepResult& sweep, ResultView view,
                                 const std::vector<std::string>& quantities, std::size_t points_ready,
                                 std::size_t value2_index) {
  std::vector<Series> series;
  const std::size_t inner = sweep.spec.second ? sweep.spec.second->values.size() : 1;
  // The estimator list is the same at every point; take it from the first point that ran.
  std::vector<EstimatorKind> kinds;
  for (const auto& p : sweep.points)
    if (!p.result.estimators.empty()) {
      for (const auto& e : p.result.estimators) kinds.push_back(e.kind);
      break;
    }
  for (EstimatorKind kind : kinds) {
    // An estimator without stages (joint) has no isolated view: no series, no legend entry.
    if (view != ResultView::Chained && !estimator_info(kind).has_isolated_stages) continue;
    for (const std::string& q : quantities) series.push_back({kind, q, {}, {}, {}});
  }

  const std::size_t ready = std::min(points_ready, sweep.points.size());
  for (std::size_t i = 0; i < ready; ++i) {
    if (i % inner != value2_index) continue;
    const SweepPoint& p = sweep.points[i];
    const PointState state = point_state(p);
    if (state == PointState::Partial || state == PointState::NotComputed) {
      for (Series& s : series) s.not_computed_x.push_back(p.value);
      continue;
    }
    for (Series& s : series) {
      std::optional<ErrorSummary> e;
      for (const auto& r : p.result.estimators)
        if (r.kind == s.estimator) e = error_summary(r, view, s.quantity);
      if (e && std::isfinite(e->rel_rms_pct))
        s.points.push_back({p.value, e->rel_rms_pct, e->ci95_low_pct, e->ci95_high_pct});
      else
        s.degenerate_x.push_back(p.value);
    }
  }
  return series;
}

bool has_bound(const std::string& quantity) {
  const QuantityInfo* q = find_quantity(quantity);
  return q && compensim::has_bound(*q);
}

std::vector<BoundSeries> bound_series(const SweepResult& sweep, const std::vector<std::string>& quantities,
                                      std::size_t points_ready, std::size_t value2_index) {
  std::vector<BoundSeries> series;
  for (const std::string& q : quantities)
    if (has_bound(q)) series.push_back({q, {}});
  const std::size_t inner = sweep.spec.second ? sweep.spec.second->values.size() : 1;
  const std::size_t ready = std::min(points_ready, sweep.points.size());
  for (std::size_t i = 0; i < ready; ++i) {
    if (i % inner != value2_index) continue;
    const SweepPoint& p = sweep.points[i];
    for (BoundSeries& s : series) {
      const double limit = p.result.bound.rel_pct(s.quantity);
      if (std::isfinite(limit)) s.points.emplace_back(p.value, limit);
    }
  }
  return series;
}

}  // namespace compensim::widgets

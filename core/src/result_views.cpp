#include "compensim/result_views.h"

namespace compensim {

const char* to_string(ResultView view) {
  switch (view) {
    case ResultView::Chained:
      return "chained";
    case ResultView::Stage1:
      return "stage1";
    case ResultView::Stage2:
      return "stage2";
    case ResultView::Stage3:
      return "stage3";
  }
  return "?";
}

std::vector<ResultView> all_views() {
  return {ResultView::Chained, ResultView::Stage1, ResultView::Stage2, ResultView::Stage3};
}

const std::vector<std::string>& view_quantities(ResultView view) {
  static const std::vector<std::string> chained = {"H", "Z", "a", "P", "a_m", "P_m", "field"};
  static const std::vector<std::string> stage1 = {"H1", "Z1", "P_m"};
  static const std::vector<std::string> stage2 = {"a_m", "H", "Z"};
  static const std::vector<std::string> stage3 = {"a", "P"};
  switch (view) {
    case ResultView::Chained:
      return chained;
    case ResultView::Stage1:
      return stage1;
    case ResultView::Stage2:
      return stage2;
    case ResultView::Stage3:
      return stage3;
  }
  return chained;
}

const char* quantity_unit(const std::string& q) {
  return (q == "a" || q == "a_m" || q == "field") ? "" : "uT";
}

const QuantityStats* quantity_stats(const EstimatorResult& r, ResultView view, const std::string& q) {
  if (view == ResultView::Chained) {
    const ChainedStats& c = r.chained;
    if (q == "H") return &c.H;
    if (q == "Z") return &c.Z;
    if (q == "a") return &c.a;
    if (q == "P") return &c.P;
    if (q == "a_m") return &c.a_m;
    if (q == "P_m") return &c.P_m;
    return nullptr;
  }
  if (!r.has_isolated) return nullptr;
  const IsolatedStats& s = r.isolated;
  if (view == ResultView::Stage1) {
    if (q == "H1") return &s.stage1_H1;
    if (q == "Z1") return &s.stage1_Z1;
    if (q == "P_m") return &s.stage1_P_m;
  } else if (view == ResultView::Stage2) {
    if (q == "a_m") return &s.stage2_a_m;
    if (q == "H") return &s.stage2_H;
    if (q == "Z") return &s.stage2_Z;
  } else {
    if (q == "a") return &s.stage3_a;
    if (q == "P") return &s.stage3_P;
  }
  return nullptr;
}

std::optional<ErrorSummary> error_summary(const EstimatorResult& r, ResultView view, const std::string& q) {
  if (!r.degenerate.empty()) return std::nullopt;
  if (view == ResultView::Chained && q == "field") {
    const FieldStats& f = r.chained.field;
    return ErrorSummary{f.rel_rms_pct, f.ci95_low_pct, f.ci95_high_pct, f.count};
  }
  const QuantityStats* s = quantity_stats(r, view, q);
  if (!s) return std::nullopt;
  return ErrorSummary{s->rel_rms_pct, s->ci95_low_pct, s->ci95_high_pct, s->count};
}

}  // namespace compensim

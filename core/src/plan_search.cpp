// The best-plan search (METHOD.md §9): enumerate the structures, screen them by the bound,
// refine the best with NLopt, rank, and re-check by Monte Carlo. See plan_search.h for the
// strategy and plan_search/ for its parts.
#include "compensim/plan_search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "compensim/accuracy_limit.h"
#include "compensim/angle_grid.h"
#include "compensim/errors.h"
#include "compensim/nominal_plan.h"
#include "plan_search/plan_objective.h"
#include "plan_search/plan_refiner.h"
#include "plan_search/plan_space.h"

namespace compensim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using search::ContinuousPlan;
using search::PlanStructure;

/// Carrier and park angles each structure is screened at, as offsets from the scenario's: j
/// enters the stage-1/2 designs through j + α and the park angle weighs the DFM's terms in
/// stage 3, so a coarse grid of both tells a structure that is good somewhere from one that is
/// good nowhere; NLopt then finds the optimum near the best grid points.
constexpr double kScreenAngleOffsetsDeg[] = {0, 60, 120, 180, 240, 300};
constexpr double kScreenParkOffsetsDeg[] = {0, -60, 60};
/// Structures refined with NLopt: at least this many, and at least 3 × the plans reported.
constexpr std::size_t kMinRefined = 32;
/// NLopt starts per refined structure: its best screening points and the scenario's own angles.
/// The bound has several basins in (j, park) (e.g. near j and j + 180°), so a local optimiser
/// needs starts in more than one.
constexpr std::size_t kScreenStarts = 3;
/// Monte Carlo mode: plans screened by a short run (a tenth of the trials, at least this many).
constexpr std::uint64_t kMinScreenTrials = 1000;
constexpr std::size_t kMinMonteCarloScreened = 12;

/// One structure and the best plan found for it.
struct Candidate {
  PlanStructure structure;
  std::vector<std::pair<double, ContinuousPlan>> screened;  ///< by value, best first
  ContinuousPlan best;
  double bound_pct = kNaN;  ///< the bound of the best plan
  double value_pct = kNaN;  ///< the objective (the bound, or the Monte Carlo RMS)
  double mc_check_pct = kNaN;
  bool mc_scored = false;  ///< the Monte Carlo mode scored it with the full trials
};

bool better(const Candidate& a, const Candidate& b) {
  // NaNs last; ties broken by fewer readings, then by enumeration order (stable sort).
  if (std::isnan(a.value_pct) != std::isnan(b.value_pct)) return !std::isnan(a.value_pct);
  return a.value_pct < b.value_pct;
}

std::string format_deg(double value_deg) {
  std::ostringstream out;
  out.precision(4);
  out << value_deg;
  return out.str();
}

class PlanSearch {
 public:
  PlanSearch(const Scenario& scenario, const PlanSearchSpec& spec, const SearchOptions& options)
      : scenario_(scenario),
        spec_(spec),
        options_(options),
        space_(scenario, spec.budget, spec.max_readings),
        scorer_(spec.estimator, spec.quantity, options.threads, options.cancel) {}

  PlanSearchResult run() {
    const auto start = std::chrono::steady_clock::now();
    PlanSearchResult result;
    result.scenario = scenario_;
    result.spec = spec_;
    if (space_.structures().empty()) throw InputError(no_plan_message(result));
    screen(result);
    if (!cancelled()) refine(result);
    if (spec_.objective == SearchObjective::MonteCarlo && !cancelled()) monte_carlo(result);
    if (candidates_.empty() && !cancelled()) throw InputError(no_plan_message(result));
    rank(result);
    result.cancelled = cancelled();
    result.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  }

 private:
  bool cancelled() const { return options_.cancel && options_.cancel->load(std::memory_order_relaxed); }

  double bound_objective(const Scenario& s) {
    ++objective_calls_;
    return search::bound_pct(s, spec_.quantity);
  }

  void progress(const char* phase, std::size_t done, std::size_t total) {
    if (!options_.on_progress) return;
    double best = kNaN;
    for (const Candidate& c : candidates_)
      if (!std::isnan(c.value_pct) && !(c.value_pct >= best)) best = c.value_pct;
    options_.on_progress({phase, done, total, best});
  }

  /// Phase 1: every structure at the scenario's continuous values, at a few carrier angles.
  void screen(PlanSearchResult& result) {
    const auto& structures = space_.structures();
    for (std::size_t i = 0; i < structures.size(); ++i) {
      if (cancelled()) break;
      if (i % 64 == 0) progress("screen", i, structures.size());
      Candidate c;
      c.structure = structures[i];
      const ContinuousPlan base = space_.base_continuous(c.structure);
      // METHOD.md §9: steps degenerate for the estimator are skipped (and counted).
      if (!search::degenerate_reason(space_.scenario_of(c.structure, base), spec_.estimator).empty()) {
        ++result.skipped_degenerate;
        continue;
      }
      for (double park_offset_deg : kScreenParkOffsetsDeg)
        for (double offset_deg : kScreenAngleOffsetsDeg) {
          ContinuousPlan p = base;
          p.object_angle_deg = std::remainder(base.object_angle_deg + offset_deg, 360.0);
          // Reflected into [0°, 180°], the park angle's search box.
          p.dfm_park_deg = std::fabs(std::remainder(base.dfm_park_deg + park_offset_deg, 360.0));
          const double value = bound_objective(space_.scenario_of(c.structure, p));
          if (!std::isnan(value)) c.screened.emplace_back(value, p);
        }
      if (c.screened.empty()) {
        ++result.skipped_unidentifiable;
        continue;
      }
      std::stable_sort(c.screened.begin(), c.screened.end(),
                       [](const auto& a, const auto& b) { return a.first < b.first; });
      c.best = c.screened.front().second;
      c.bound_pct = c.value_pct = c.screened.front().first;
      ++result.evaluated;
      candidates_.push_back(std::move(c));
    }
    std::stable_sort(candidates_.begin(), candidates_.end(), better);
    publish_top();
  }

  /// Phase 2: NLopt on the continuous values of the best structures (METHOD.md §9).
  void refine(PlanSearchResult& result) {
    const std::size_t count = std::min(candidates_.size(), std::max(kMinRefined, 3 * spec_.top));
    search::PlanRefiner refiner(
        space_, [this](const Scenario& s) { return bound_objective(s); }, options_.cancel);
    for (std::size_t i = 0; i < count; ++i) {
      if (cancelled()) break;
      progress("refine", i, count);
      Candidate& c = candidates_[i];
      std::vector<ContinuousPlan> starts;
      for (std::size_t k = 0; k < std::min(kScreenStarts, c.screened.size()); ++k)
        starts.push_back(c.screened[k].second);
      starts.push_back(space_.base_continuous(c.structure));
      const auto outcome = refiner.refine(c.structure, starts);
      if (!(outcome.value_pct < c.bound_pct)) continue;
      // The refined angles must keep the plan usable by the estimator (METHOD.md §3).
      if (!search::degenerate_reason(space_.scenario_of(c.structure, outcome.best), spec_.estimator).empty())
        continue;
      c.best = outcome.best;
      c.bound_pct = c.value_pct = outcome.value_pct;
      ++result.evaluated;
      std::stable_sort(candidates_.begin(), candidates_.begin() + static_cast<std::ptrdiff_t>(count), better);
      publish_top();
    }
    std::stable_sort(candidates_.begin(), candidates_.end(), better);
    publish_top();
  }

  /// Phase 3 (Monte Carlo objective): a short run over the best plans by the bound, then the full
  /// trials on the best of those; one seed for all (common random numbers, METHOD.md §9).
  void monte_carlo(PlanSearchResult& result) {
    const std::size_t screened =
        std::min(candidates_.size(), std::max(kMinMonteCarloScreened, 4 * spec_.top));
    const std::uint64_t screen_trials =
        std::min(scenario_.trials, std::max(kMinScreenTrials, scenario_.trials / 10));
    progress("monte-carlo", 0, 2);
    std::vector<Scenario> plans;
    for (std::size_t i = 0; i < screened; ++i) plans.push_back(scenario_of(candidates_[i]));
    const std::vector<double> short_pct = scorer_.rms_pct(plans, screen_trials);
    if (cancelled()) return;
    for (std::size_t i = 0; i < screened; ++i) candidates_[i].value_pct = short_pct[i];
    candidates_.resize(screened);  // the bound alone does not rank against Monte Carlo values
    std::stable_sort(candidates_.begin(), candidates_.end(), better);
    progress("monte-carlo", 1, 2);

    const std::size_t full = std::min(candidates_.size(), spec_.top);
    plans.clear();
    for (std::size_t i = 0; i < full; ++i) plans.push_back(scenario_of(candidates_[i]));
    const std::vector<double> full_pct = scorer_.rms_pct(plans, scenario_.trials);
    if (cancelled()) return;
    for (std::size_t i = 0; i < full; ++i) {
      candidates_[i].value_pct = candidates_[i].mc_check_pct = full_pct[i];
      candidates_[i].mc_scored = true;
    }
    candidates_.resize(full);
    std::stable_sort(candidates_.begin(), candidates_.end(), better);
    result.evaluated += screened;
    publish_top();
  }

  Scenario scenario_of(const Candidate& c) const { return space_.scenario_of(c.structure, c.best); }

  RankedPlan ranked(const Candidate& c, std::size_t rank) const {
    const Scenario s = scenario_of(c);
    return {
        rank, s.plan, c.value_pct, plan_readings(s), plan_duration_s(s), c.mc_check_pct, plan_short_form(s)};
  }

  void publish_top() {
    if (!options_.on_top) return;
    std::vector<RankedPlan> top;
    for (std::size_t i = 0; i < std::min(spec_.top, candidates_.size()); ++i) {
      if (std::isnan(candidates_[i].value_pct)) break;
      top.push_back(ranked(candidates_[i], i + 1));
    }
    options_.on_top(top);
  }

  /// The top plans, their Monte Carlo re-check, and the scenario's own plan among the candidates.
  void rank(PlanSearchResult& result) {
    result.objective_calls = objective_calls_;
    const std::size_t top = std::min(spec_.top, candidates_.size());
    OwnPlanStanding& own = result.own_plan;
    own.readings = plan_readings(scenario_);
    own.duration_s = plan_duration_s(scenario_);
    own.within_budget = space_.within_budget(scenario_);
    own.objective_pct = own.mc_check_pct = kNaN;
    own.unusable = search::degenerate_reason(scenario_, spec_.estimator);
    const AccuracyBound own_bound = accuracy_bound(scenario_);
    if (own.unusable.empty() && !own_bound.valid())
      own.unusable = "unidentifiable: " + own_bound.unidentifiable;

    // The Monte Carlo re-check of the reported plans and of the scenario's own plan, together.
    std::vector<Scenario> plans;
    std::vector<std::size_t> index;
    if (!cancelled())
      for (std::size_t i = 0; i < top; ++i)
        if (!candidates_[i].mc_scored && !std::isnan(candidates_[i].value_pct)) {
          plans.push_back(scenario_of(candidates_[i]));
          index.push_back(i);
        }
    if (own.unusable.empty() && !cancelled()) plans.push_back(scenario_);
    if (!plans.empty()) {
      progress("monte-carlo", 0, 1);
      const std::vector<double> pct = scorer_.rms_pct(plans, scenario_.trials);
      for (std::size_t k = 0; k < index.size(); ++k) candidates_[index[k]].mc_check_pct = pct[k];
      if (own.unusable.empty() && !cancelled()) own.mc_check_pct = pct.back();
    }
    if (own.unusable.empty()) {
      own.objective_pct =
          spec_.objective == SearchObjective::Bound ? own_bound.rel_pct(spec_.quantity) : own.mc_check_pct;
      // "Among all candidates evaluated". By the bound: against every structure's best value of
      // the screening pass, which scores them all alike (the refinement reaches only the best
      // few, as many as --top asks for, so counting refined values would make the rank depend
      // on --top). By Monte Carlo: against the plans re-run with the full trials.
      if (!std::isnan(own.objective_pct)) {
        own.rank = 1;  // among the candidates and itself
        for (const Candidate& c : candidates_) {
          const double value = spec_.objective == SearchObjective::Bound
                                   ? (c.screened.empty() ? kNaN : c.screened.front().first)
                                   : c.value_pct;
          if (!std::isnan(value) && value < own.objective_pct) ++own.rank;
        }
      }
    }
    for (std::size_t i = 0; i < top; ++i) {
      if (std::isnan(candidates_[i].value_pct)) break;
      result.best.push_back(ranked(candidates_[i], i + 1));
    }
    result.candidates_ranked = std::count_if(candidates_.begin(), candidates_.end(),
                                             [](const Candidate& c) { return !std::isnan(c.value_pct); });
  }

  std::string no_plan_message(const PlanSearchResult& r) const {
    std::ostringstream out;
    if (spec_.budget.readings)
      out << "--readings " << *spec_.budget.readings;
    else
      out << "--duration " << *spec_.budget.duration_s;
    if (space_.structures().empty()) {
      out << ": too small for any plan; the search's smallest plan has " << search::kMinSearchReadings
          << " readings (4 stage-1 positions, 2 stage-2 positions read twice, 2 stage-3 attitudes)";
      if (space_.ship() && spec_.budget.duration_s)
        out << ", or on a ship, too short for any DFM rate ratio up to 1000";
    } else {
      out << ": no plan within this budget is usable by " << to_string(spec_.estimator) << " ("
          << space_.structures().size() << " plan structures: " << r.skipped_degenerate << " degenerate, "
          << r.skipped_unidentifiable << " unidentifiable)";
    }
    return out.str();
  }

  Scenario scenario_;
  PlanSearchSpec spec_;
  SearchOptions options_;
  search::PlanSpace space_;
  search::MonteCarloScorer scorer_;
  std::vector<Candidate> candidates_;
  std::size_t objective_calls_ = 0;
};

}  // namespace

const char* to_string(SearchObjective objective) {
  return objective == SearchObjective::Bound ? "bound" : "mc";
}

std::size_t plan_readings(const Scenario& s) {
  const Plan& p = s.plan;
  // METHOD.md §9: n1 + 2·n2 + n3 (stage 2 reads each position with the source off and on).
  return grid_size(p.stage1.alpha_from_deg, p.stage1.alpha_to_deg, p.stage1.alpha_step_deg) +
         2 * grid_size(p.stage2.alpha_from_deg, p.stage2.alpha_to_deg, p.stage2.alpha_step_deg) +
         grid_size(p.stage3.j_from_deg, p.stage3.j_to_deg, p.stage3.j_step_deg);
}

double plan_duration_s(const Scenario& s) {
  const NominalPlan plan(s);
  // docs/error-processes.md#reading-times: a still carrier's plan ends with its last reading.
  if (s.object == ObjectKind::Small) return plan.stage3().back().time_s;
  // METHOD.md §2's reading times for stages 1–2, then stage 3's span at the carrier rate ω.
  return plan.stage2().back().time_s +
         (s.plan.stage3.j_to_deg - s.plan.stage3.j_from_deg) / s.plan.motion.object_rate_deg_s;
}

std::string plan_short_form(const Scenario& s) {
  const Plan& p = s.plan;
  std::ostringstream out;
  out << "a1 " << format_deg(p.stage1.alpha_from_deg) << ".." << format_deg(p.stage1.alpha_to_deg) << "/"
      << format_deg(p.stage1.alpha_step_deg) << " j=" << format_deg(p.stage1.object_angle_deg) << " | a2 "
      << format_deg(p.stage2.alpha_from_deg) << ".." << format_deg(p.stage2.alpha_to_deg) << "/"
      << format_deg(p.stage2.alpha_step_deg) << " | j3 " << format_deg(p.stage3.j_from_deg) << ".."
      << format_deg(p.stage3.j_to_deg) << "/" << format_deg(p.stage3.j_step_deg)
      << " park=" << format_deg(p.stage3.dfm_park_deg);
  if (s.object == ObjectKind::Large) out << " | ratio=" << format_deg(p.motion.dfm_to_object_rate_ratio);
  return out.str();
}

void validate_search(const Scenario& scenario, const PlanSearchSpec& spec) {
  if (spec.budget.readings.has_value() == spec.budget.duration_s.has_value())
    throw InputError("optimize: give exactly one budget, --readings N or --duration S");
  if (spec.budget.duration_s) {
    if (scenario.object != ObjectKind::Large)
      throw InputError(
          "--duration: applies to a ship (object large); a still carrier's plan search budgets its "
          "readings (METHOD.md §9), use --readings");
    if (!(*spec.budget.duration_s > 0) || !std::isfinite(*spec.budget.duration_s))
      throw InputError("--duration: must be a finite number of seconds > 0");
  }
  if (!is_bounded_quantity(spec.quantity))
    throw InputError("--quantity: unknown quantity '" + spec.quantity +
                     "'; use H, Z, a, P, a_m, P_m or field");
  if (spec.top < 1) throw InputError("--top: must be >= 1");
  if (spec.budget.duration_s && *spec.budget.duration_s > kMaxNumberMagnitude)
    throw InputError("--duration: at most " + limit_value_text(kMaxNumberMagnitude) + " s, got " +
                     std::to_string(*spec.budget.duration_s));
  // A stated limit, refused before work starts rather than silently capped (docs: README, Best plan).
  if (spec.budget.readings && *spec.budget.readings > spec.max_readings)
    throw InputError("--readings: at most " + std::to_string(spec.max_readings) +
                     " (the search's largest plan), got " + std::to_string(*spec.budget.readings));
  if (spec.max_readings < search::kMinSearchReadings)
    throw InputError("max_readings: must be >= " + std::to_string(search::kMinSearchReadings));
  validate(scenario);
}

PlanSearchResult search_best_plan(const Scenario& scenario, const PlanSearchSpec& spec,
                                  const SearchOptions& options) {
  validate_search(scenario, spec);
  return PlanSearch(scenario, spec, options).run();
}

}  // namespace compensim

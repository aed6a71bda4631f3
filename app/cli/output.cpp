#include "output.h"

#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "compensim/result_io.h"
#include "compensim/result_views.h"

namespace compensim::cli {
namespace {

struct Row {
  const char* name;
  const char* unit;
  const QuantityStats* stats;
};

/// The bound and efficiency columns of a chained quantity (blank where there is no bound).
void print_bound_columns(std::ostream& out, const AccuracyBound& bound, const std::string& quantity,
                         double rms_pct) {
  if (!bound.valid()) return;
  const double limit = bound.rel_pct(quantity);
  const double efficiency = compensim::efficiency(limit, rms_pct);
  out << " " << std::setw(10) << std::setprecision(4) << limit << " " << std::setw(7);
  if (std::isfinite(efficiency))
    out << std::fixed << std::setprecision(3) << efficiency << std::defaultfloat;
  else
    out << "-";
}

void print_estimator(std::ostream& out, const EstimatorResult& r, const AccuracyBound& bound) {
  out << "\n" << to_string(r.kind);
  if (!r.degenerate.empty()) {
    out << ": degenerate plan (" << r.degenerate << ")\n";
    return;
  }
  out << "  (failed trials: " << r.failed_trials;
  if (estimator_info(r.kind).iterative) out << ", of them not converged: " << r.unconverged_trials;
  out << ")\n";
  if (r.failed_trials > 0 && bound.valid())
    out << "  note: the statistics are over the trials that did not fail; an efficiency above 1 can come "
           "from "
           "leaving the failed ones out\n";
  out << "  " << std::left << std::setw(16) << "quantity" << std::right << std::setw(13) << "true"
      << std::setw(15) << "mean" << std::setw(13) << "bias" << std::setw(13) << "std" << std::setw(12)
      << "rel RMS %" << std::left << std::setw(22) << "   95 % CI of RMS %" << std::right;
  if (bound.valid()) out << std::setw(11) << "bound %" << std::setw(8) << "eff.";
  out << "\n";
  const ChainedStats& c = r.chained;
  const IsolatedStats& s = r.isolated;
  const Row rows[] = {{"H", "uT", &c.H},
                      {"Z", "uT", &c.Z},  // chained first: see `chained` below
                      {"a", "", &c.a},
                      {"P", "uT", &c.P},
                      {"a_m", "", &c.a_m},
                      {"P_m", "uT", &c.P_m},
                      {"stage1 H1", "uT", &s.stage1_H1},
                      {"stage1 Z1", "uT", &s.stage1_Z1},
                      {"stage1 P_m", "uT", &s.stage1_P_m},
                      {"stage2 a_m", "", &s.stage2_a_m},
                      {"stage2 H", "uT", &s.stage2_H},
                      {"stage2 Z", "uT", &s.stage2_Z},
                      {"stage3 a", "", &s.stage3_a},
                      {"stage3 P", "uT", &s.stage3_P}};
  const auto ci = [](double low, double high) {
    std::ostringstream text;
    text << std::setprecision(4) << "   [" << low << ", " << high << "]";
    return text.str();
  };
  for (const Row& row : rows) {
    const bool chained = std::strncmp(row.name, "stage", 5) != 0;
    if (!r.has_isolated && !chained) continue;
    const QuantityStats& q = *row.stats;
    const std::string label = std::string(row.name) + (*row.unit ? std::string(" [") + row.unit + "]" : "");
    out << "  " << std::left << std::setw(16) << label << std::right << std::setprecision(6) << std::setw(13)
        << q.truth << std::setw(15) << q.mean << std::setw(13) << q.bias << std::setw(13) << q.std
        << std::setw(12) << std::setprecision(4) << q.rel_rms_pct << std::left << std::setw(22)
        << ci(q.ci95_low_pct, q.ci95_high_pct) << std::right;
    if (chained) print_bound_columns(out, bound, row.name, q.rel_rms_pct);
    out << "\n";
  }
  out << "  " << std::left << std::setw(16) << "field |(H,Z)|" << std::right << std::setw(66)
      << std::setprecision(4) << c.field.rel_rms_pct << std::left << std::setw(22)
      << ci(c.field.ci95_low_pct, c.field.ci95_high_pct) << std::right;
  print_bound_columns(out, bound, "field", c.field.rel_rms_pct);
  out << "\n";
}

const char* kBoundExplanation =
    "bound % = the accuracy limit (Cramer-Rao bound) of any unbiased estimator with these instruments and "
    "this "
    "plan; eff. = bound / RMS (1 = reaches it)";

void print_bound_line(std::ostream& out, const AccuracyBound& bound) {
  if (!bound.valid()) {
    out << "bound: none, the plan is unidentifiable (" << bound.unidentifiable << ")\n";
    return;
  }
  out << kBoundExplanation << "; " << bound.kind()
      << (bound.gaussian_equivalent ? " (uniform errors: the bound of gaussian errors with the same sigma)"
                                    : "")
      << "\n";
  if (bound.linearisation_doubtful()) out << "warning: " << linearisation_warning() << "\n";
}

}  // namespace

void print_run_summary(std::ostream& out, const StudyResult& r) {
  out << r.scenario.name << ": " << r.trials_done << " trials, seed " << r.scenario.seed << ", " << r.threads
      << " thread(s), " << std::setprecision(3) << r.elapsed_s << " s" << (r.cancelled ? " (cancelled)" : "")
      << "\nchained = the whole method; stageN = that stage fed the truth of the stages before it\n";
  print_bound_line(out, r.bound);
  for (const auto& e : r.estimators) print_estimator(out, e, r.bound);
}

void print_bound(std::ostream& out, const Scenario& scenario, const AccuracyBound& bound) {
  out << scenario.name << ": accuracy limit, " << bound.kind()
      << (bound.gaussian_equivalent ? " (uniform errors: the bound of gaussian errors with the same sigma)"
                                    : "")
      << "\nthe smallest RMS error any unbiased estimator can reach with these instruments and this plan\n";
  if (bound.linearisation_doubtful()) out << "warning: " << linearisation_warning() << "\n";
  out << "  " << std::left << std::setw(16) << "quantity" << std::right << std::setw(13) << "true"
      << std::setw(15) << "sd" << std::setw(12) << "bound %"
      << "\n";
  const ParameterVector truth = parameters_of(scenario.truth);
  for (int p = 0; p < kParameterCount; ++p) {
    const std::string unit = quantity_unit(parameter_name(p));
    const std::string label = std::string(parameter_name(p)) + (unit.empty() ? "" : " [" + unit + "]");
    out << "  " << std::left << std::setw(16) << label << std::right << std::setprecision(6) << std::setw(13)
        << truth(p) << std::setw(15) << bound.parameter[p].sd << std::setw(12) << std::setprecision(4)
        << bound.parameter[p].rel_pct << "\n";
  }
  out << "  " << std::left << std::setw(16) << "field |(H,Z)|" << std::right << std::setw(40)
      << std::setprecision(4) << bound.field_rel_pct << "\n";
}

void print_sweep_summary(std::ostream& out, const SweepResult& sweep) {
  SweepTable table(out, sweep.base, sweep.spec);
  for (const auto& p : sweep.points) table.add(p);
  table.finish(sweep.elapsed_s);
}

SweepTable::SweepTable(std::ostream& out, const Scenario& base, const SweepSpec& spec) : out_(out) {
  out << base.name << ": sweep of " << spec.first.path
      << (spec.second ? " x " + spec.second->path : std::string()) << ", " << base.trials
      << " trials per point, seed " << base.seed
      << "\nrelative RMS error, % (chained); bound = the accuracy limit of any unbiased estimator\n";
  const auto column_name = [](const std::string& path) { return path.substr(path.rfind('.') + 1); };
  const auto width_for = [](const std::string& name) {
    return std::max(12, static_cast<int>(name.size()) + 1);
  };
  first_width_ = width_for(column_name(spec.first.path));
  out << std::left << std::setw(first_width_) << column_name(spec.first.path);
  if (spec.second) {
    second_width_ = width_for(column_name(spec.second->path));
    out << std::setw(second_width_) << column_name(spec.second->path);
  }
  out << std::setw(10) << "estimator" << std::right;
  for (const char* q : {"H", "Z", "a", "P", "a_m", "P_m", "field"}) out << std::setw(11) << q;
  out << "\n";
  out.flush();
}

void SweepTable::add(const SweepPoint& p) {
  std::ostream& out = out_;
  ++points_;
  const auto lead = [&] {
    out << std::left << std::setprecision(6) << std::setw(first_width_) << p.value;
    if (p.value2) out << std::setw(second_width_) << *p.value2;
  };
  if (!p.degenerate.empty()) {
    lead();
    out << "degenerate: " << p.degenerate << "\n";
  }
  for (const auto& e : p.result.estimators) {
    if (!p.degenerate.empty()) break;
    lead();
    out << std::setw(10) << to_string(e.kind) << std::right;
    if (!e.degenerate.empty()) {
      out << "  degenerate: " << e.degenerate << "\n";
      continue;
    }
    const ChainedStats& c = e.chained;
    for (double v : {c.H.rel_rms_pct, c.Z.rel_rms_pct, c.a.rel_rms_pct, c.P.rel_rms_pct, c.a_m.rel_rms_pct,
                     c.P_m.rel_rms_pct, c.field.rel_rms_pct})
      out << std::setw(11) << std::setprecision(4) << v;
    out << "\n";
  }
  const AccuracyBound& b = p.result.bound;
  lead();
  out << std::setw(10) << "bound" << std::right;
  if (!b.valid()) {
    out << "  unidentifiable: " << b.unidentifiable << "\n";
  } else {
    for (const char* q : {"H", "Z", "a", "P", "a_m", "P_m", "field"})
      out << std::setw(11) << std::setprecision(4) << b.rel_pct(q);
    out << "\n";
  }
  out.flush();
}

void SweepTable::finish(double elapsed_s) {
  out_ << points_ << " point(s) in " << std::setprecision(3) << elapsed_s << " s\n";
}

}  // namespace compensim::cli

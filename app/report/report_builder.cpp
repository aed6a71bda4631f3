#include "report/report_builder.h"

#include <sys/stat.h>
#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include <QImage>
#include <QString>

#include "common/param_labels.h"
#include "common/progress_reporter.h"
#include "common/result_outputs.h"
#include "common/search_options.h"
#include "compensim/budget_io.h"
#include "compensim/error_budget.h"
#include "compensim/errors.h"
#include "compensim/file_io.h"
#include "compensim/presets.h"
#include "compensim/result_io.h"
#include "compensim/result_views.h"
#include "compensim/scenario_fields.h"
#include "plots_qwt/budget_chart.h"
#include "plots_qwt/error_plot.h"
#include "plots_qwt/plot_style.h"
#include "report/headless_vtk.h"
#include "report/report_folder.h"
#include "view3d/surface_scene.h"

namespace compensim::report {
namespace {

namespace fs = std::filesystem;
using widgets::fieldLabel;

struct Figure {
  std::string file;     ///< PNG name inside the report folder
  std::string caption;  ///< HTML
};

struct SweepStudy {
  std::string id;     ///< file stem
  std::string title;  ///< HTML heading
  SweepSpec spec;
};

std::string html_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string number(double v, int precision = 4) {
  if (!std::isfinite(v)) return "&ndash;";
  std::ostringstream out;
  out.precision(precision);
  out << v;
  return out.str();
}

std::string join(const std::vector<double>& values) {
  std::ostringstream out;
  out.precision(6);
  for (std::size_t i = 0; i < values.size(); ++i) out << (i ? ", " : "") << values[i];
  return out.str();
}

/// What the broad pale curves of a line figure are.
std::string bound_caption(const SweepResult& sweep) {
  const bool uniform = sweep.base.errors.distribution == ErrorDistribution::Uniform;
  return std::string("Broad pale curves: the accuracy limit (Cram&eacute;r&ndash;Rao bound") +
         (uniform ? ", Gaussian-equivalent for these uniform errors" : "") +
         ") of any unbiased estimator at each point";
}

/// The range of the field's accuracy limit over a 2-D sweep's grid, for a surface's caption.
std::string bound_range(const SweepResult& sweep) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& p : sweep.points) {
    const double b = p.result.bound.rel_pct("field");
    if (std::isfinite(b)) lo = std::min(lo, b), hi = std::max(hi, b);
  }
  if (!(lo <= hi)) return "The accuracy limit is undefined on this grid (unidentifiable plans)";
  return "The accuracy limit of |(H, Z)| over this grid (Cram&eacute;r&ndash;Rao bound) runs from " +
         number(lo) + " % to " + number(hi) + " %";
}

/// The paper's headline quantities (H, Z, a, P), which the line figures draw.
std::vector<std::string> headline_quantities() {
  std::vector<std::string> out;
  for (const std::string& q : view_quantities(ResultView::Chained))
    if (find_quantity(q)->headline) out.push_back(q);
  return out;
}

/// "H, Z, a and P".
std::string label_list(const std::vector<std::string>& quantities) {
  std::string out;
  for (std::size_t i = 0; i < quantities.size(); ++i)
    out += (i == 0                       ? ""
            : i + 1 == quantities.size() ? " and "
                                         : ", ") +
           html_escape(widgets::quantityLabel(quantities[i]).toStdString());
  return out;
}

std::string estimator_key(const std::vector<EstimatorKind>& kinds) {
  std::string out;
  for (EstimatorKind k : kinds)
    out += (out.empty() ? "" : "; ") + std::string(to_string(k)) + " (" +
           widgets::estimatorStyleDescription(k) + ")";
  return out;
}

/// The paper's plan studies (error against the stage-1 α step, the stage-2 α step, the stage-3
/// j step, and for a large object against the DFM-to-carrier rate ratio), each over values
/// that span the paper's choice, plus the stage-1 step × ΔG surface.
std::vector<SweepStudy> default_sweeps(const Scenario& s) {
  std::vector<SweepStudy> sweeps = {
      {"stage1-alpha-step",
       "Stage 1: DFM step",
       {{"plan.stage1.alpha_step_deg", {10, 15, 20, 30, 36, 40, 45, 60, 72, 90, 120}}, {}}},
      {"stage2-alpha-step",
       "Stage 2: DFM step with the reference source",
       {{"plan.stage2.alpha_step_deg", {30, 45, 60, 90, 120, 180, 360}}, {}}},
  };
  const double span = s.plan.stage3.j_to_deg - s.plan.stage3.j_from_deg;
  std::vector<double> j_steps;
  for (double fraction :
       {1.0 / 200, 1.0 / 100, 1.0 / 40, 1.0 / 20, 1.0 / 12, 1.0 / 8, 1.0 / 6, 1.0 / 4, 1.0 / 3})
    j_steps.push_back(std::round(span * fraction * 1000) / 1000);
  sweeps.push_back(
      {"stage3-j-step", "Stage 3: carrier attitude step", {{"plan.stage3.j_step_deg", j_steps}, {}}});
  if (s.object == ObjectKind::Large)
    sweeps.push_back({"dfm-rate-ratio",
                      "Large object: DFM-to-carrier rate ratio",
                      {{"plan.motion.dfm_to_object_rate_ratio", {10, 20, 50, 100, 200, 500, 1000}}, {}}});
  const double gyro = s.errors.gyro_deg > 0 ? s.errors.gyro_deg : 0.5;
  std::vector<double> gyros;
  for (int k = 1; k <= 10; ++k) gyros.push_back(std::round(gyro * 0.2 * k * 1e6) / 1e6);
  sweeps.push_back(
      {"surface-stage1-step-gyro",
       "Stage-1 DFM step × gyro-horizon error",
       {{"plan.stage1.alpha_step_deg", {15, 20, 30, 36, 45, 60}}, SweepAxis{"errors.gyro_deg", gyros}}});
  return sweeps;
}

class ReportWriter {
 public:
  ReportWriter(const cli::CliOptions& o, Scenario scenario, const fs::path& dir)
      : o_(o), scenario_(std::move(scenario)), dir_(dir) {}

  void write_text(const std::string& name, const std::string& content) {
    write_file((dir_ / name).string(), content);
  }

  RunOptions run_options(cli::ProgressReporter& progress) const {
    RunOptions options;
    options.threads = o_.threads;
    options.on_progress = [&progress](const Progress& p) { progress.update(p); };
    return options;
  }

  StudyResult run_scenario() {
    cli::ProgressReporter progress("report: " + scenario_.name, o_.quiet);
    StudyResult r = run_study(scenario_, o_.estimators, run_options(progress));
    progress.finish();
    return r;
  }

  SweepResult run(const SweepStudy& study, std::size_t index, std::size_t count) {
    cli::ProgressReporter progress(
        "report: sweep " + std::to_string(index + 1) + "/" + std::to_string(count) + " " + study.id,
        o_.quiet);
    SweepResult r = run_sweep(scenario_, study.spec, o_.estimators, run_options(progress));
    progress.finish();
    return r;
  }

  ErrorBudget run_budget() {
    cli::ProgressReporter progress("report: budget " + scenario_.name, o_.quiet);
    ErrorBudget b = run_error_budget(scenario_, o_.estimators, run_options(progress));
    progress.finish();
    return b;
  }

  /// The budget chart (the GUI's Budget tab) of one estimator, or of the bound, as PNG.
  Figure budget_figure(const ErrorBudget& budget, std::optional<EstimatorKind> estimator) {
    widgets::BudgetChart chart;
    chart.setBudget(budget, estimator.value_or(EstimatorKind::Paper),
                    estimator ? widgets::BudgetBasis::MonteCarlo : widgets::BudgetBasis::Bound);
    chart.resize(o_.figure_width_px, o_.figure_height_px);
    chart.replot();
    const std::string file =
        "fig-budget-" + std::string(estimator ? to_string(*estimator) : "bound") + ".png";
    save_atomically(file, [&](const std::string& path) {
      return chart.exportTo(QString::fromStdString(path), {o_.figure_width_px, o_.figure_height_px});
    });
    const std::string what =
        estimator ? "relative RMS error (Monte Carlo) of estimator " + std::string(to_string(*estimator))
                  : std::string("accuracy limit (bound)");
    return {
        file,
        "Error budget, " + what + ", by source (docs/budget.md &sect;3), chained quantities. " +
            std::to_string(budget.trials_done) + " trials per source, seed " +
            std::to_string(budget.scenario.seed) +
            ". Each bar stacks the sources' shares, so its height is the quadrature sum; the black tick is " +
            (estimator ? "the full run with every source on." : "the full bound with every source in C.")};
  }

  /// What a line figure marks beyond its curves, for its caption: the points where some
  /// estimators have no number or an ill-conditioned one (the plot's note markers), and a y
  /// axis cut above outliers, with the points above it (docs/cli.md, "Report figures").
  static std::string figure_notes(const widgets::ErrorPlot& plot, const SweepResult& sweep) {
    std::string notes;
    const std::string unit = html_escape(fieldLabel(sweep.spec.first.path).unit.toStdString());
    for (const auto& [x, text] : plot.noteMarkers())
      notes += " At " + number(x) + (unit.empty() ? "" : " " + unit) + ": " +
               html_escape(text.toStdString()) + ".";
    if (const auto clip = plot.yClip()) {
      const auto& above = plot.clippedPoints();
      const auto top = std::max_element(above.begin(), above.end(),
                                        [](const auto& a, const auto& b) { return a.pct < b.pct; });
      notes += " The y axis is cut at " + number(*clip) +
               " % so that the other points can be read: " + std::to_string(above.size()) +
               (above.size() == 1 ? " point lies" : " points lie") +
               " above it (stars on the top edge), the highest " + to_string(top->estimator) + " " +
               html_escape(widgets::quantityLabel(top->quantity).toStdString()) + " at " + number(top->x) +
               (unit.empty() ? "" : " " + unit) + ", " + number(top->pct) +
               " %; the tables and results.csv hold every value.";
    }
    return notes;
  }

  /// The line figure of a 1-D sweep (or the first slice of a 2-D one).
  Figure line_figure(const SweepResult& sweep, const std::string& id) {
    widgets::ErrorPlot plot;
    plot.setClipOutliers(true);  // docs/cli.md, "Report figures"
    plot.setLogScale(true);
    plot.setLogX(widgets::ErrorPlot::spansDecades(sweep.spec.first.values));
    const std::vector<std::string> quantities = headline_quantities();
    plot.setSweep(sweep, ResultView::Chained, quantities, sweep.points.size());
    plot.resize(o_.figure_width_px, o_.figure_height_px);
    plot.replot();
    const std::string file = "fig-" + id + ".png";
    save_atomically(file, [&](const std::string& path) {
      return plot.exportTo(QString::fromStdString(path), {o_.figure_width_px, o_.figure_height_px});
    });
    const widgets::FieldLabel swept = fieldLabel(sweep.spec.first.path);
    std::string degenerate;
    for (const auto& p : sweep.points)
      if (!p.degenerate.empty())
        degenerate += (degenerate.empty() ? "" : ", ") +
                      html_escape(swept.valueText(QString::fromStdString(number(p.value))).toStdString());
    std::string caption = "Relative RMS error (log scale) of " + label_list(quantities) +
                          ", whole method (chained), against " +
                          html_escape(fieldLabel(sweep.spec.first.path).withUnit().toStdString()) + ". " +
                          trials_per_point_text(sweep.base, sweep.spec) + ", seed " +
                          std::to_string(sweep.base.seed) + "; estimators " + estimator_key(o_.estimators) +
                          ". Bars: 95 % confidence intervals. " + bound_caption(sweep) + ".";
    if (sweep.spec.second)
      caption += " Slice at " +
                 html_escape(fieldLabel(sweep.spec.second->path)
                                 .withValue(QString::fromStdString(number(sweep.spec.second->values[0])))
                                 .toStdString()) +
                 ".";
    if (!degenerate.empty())
      caption += " Degenerate plans (dashed vertical lines, not plotted): " + degenerate + ".";
    caption += figure_notes(plot, sweep);
    return {file, caption};
  }

  /// One VTK surface per estimator of a 2-D sweep: the Earth-field vector error.
  std::vector<Figure> surface_figures(const SweepResult& sweep, const std::string& id) {
    std::vector<Figure> figures;
    const widgets::SurfaceTitles titles{fieldLabel(sweep.spec.first.path).withUnit().toStdString(),
                                        fieldLabel(sweep.spec.second->path).withUnit().toStdString(),
                                        widgets::quantityLabel("field").toStdString() + " error, %"};
    for (EstimatorKind kind : o_.estimators) {
      widgets::SurfaceScene scene;
      const std::size_t finite = scene.setSweep(sweep, kind, ResultView::Chained, "field", titles);
      if (finite == 0) continue;
      // Holes only where some point has no number for this estimator (a degenerate or failed plan).
      const std::string holes =
          finite < sweep.points.size() ? ". Holes: plans degenerate for this estimator, or failed" : "";
      const std::string file = id + "-" + to_string(kind) + ".png";
      render_png_headless(scene.renderer(), o_.figure_width_px, o_.figure_height_px, (dir_ / file).string());
      figures.push_back(
          {file, "Earth-field vector error |(H, Z)| (relative RMS, %), estimator " +
                     std::string(to_string(kind)) + ", over " + html_escape(titles.x) + " × " +
                     html_escape(titles.y) + ". " + trials_per_point_text(sweep.base, sweep.spec) +
                     ", seed " + std::to_string(sweep.base.seed) + holes + ". " + bound_range(sweep) + "."});
    }
    return figures;
  }

  /// A figure saved by `save(path)` (which writes through write_file); false from it is an error.
  template <class Save>
  void save_atomically(const std::string& name, Save&& save) {
    const fs::path final_path = dir_ / name;
    if (!save(final_path.string())) throw std::runtime_error("cannot write " + final_path.string());
  }

  const Scenario& scenario() const { return scenario_; }
  const cli::CliOptions& options() const { return o_; }

 private:
  const cli::CliOptions& o_;
  Scenario scenario_;
  fs::path dir_;
};

std::string scenario_table(const Scenario& s) {
  std::string html = "<table><tr><th>field</th><th>value</th><th>unit</th></tr>\n";
  const auto row = [&](const std::string& name, const std::string& value, const std::string& unit) {
    html += "<tr><td>" + html_escape(name) + "</td><td>" + html_escape(value) + "</td><td>" +
            html_escape(unit) + "</td></tr>\n";
  };
  row("Name", s.name, "");
  row("Object", to_string(s.object), "");
  row("Error distribution", to_string(s.errors.distribution), "");
  if (s.object == ObjectKind::Large) row("Motion profile", to_string(s.plan.motion.profile), "");
  // An optional object's rows only where the scenario gives it (docs/scenario.md); its model and
  // date are words, not numbers.
  for (const ScenarioField& f : scenario_fields())
    if (optional_object_of(f.path) && field_present(s, f) && !f.numeric())
      row(fieldLabel(f.path).name.toStdString() + "  (" + f.path + ")", text_at(s, f.path), "");
  for (const std::string& path : numeric_paths()) {
    if (s.object == ObjectKind::Small && path.rfind("plan.motion.", 0) == 0) continue;
    if (!field_present(s, *find_field(path))) continue;
    const auto label = fieldLabel(path);
    std::ostringstream value;
    value.precision(10);
    value << number_at(s, path);
    row(label.name.toStdString() + "  (" + path + ")", value.str(), label.unit.toStdString());
  }
  return html + "</table>\n";
}

std::string result_tables(const StudyResult& r) {
  std::string html;
  for (const auto& e : r.estimators) {
    html += "<h3>" + std::string(to_string(e.kind)) + "</h3>\n";
    if (!e.degenerate.empty()) {
      html += "<p>Degenerate plan: " + html_escape(e.degenerate) + "</p>\n";
      continue;
    }
    html +=
        "<p>Failed trials (ill-conditioned, a<sub>m</sub> &asymp; 0" +
        std::string(estimator_info(e.kind).iterative ? ", or not converged" : "") +
        "; not averaged): " + std::to_string(e.failed_trials) +
        (estimator_info(e.kind).iterative ? ", of them not converged: " + std::to_string(e.unconverged_trials)
                                          : "") +
        "</p>\n<table><tr><th>view</th><th>quantity</th><th>true</th><th>mean</th><th>bias</th><th>std</th>"
        "<th>rel. RMS, %</th><th>95 % CI, %</th></tr>\n";
    for (ResultView view : all_views())
      for (const std::string& q : view_quantities(view)) {
        const auto summary = error_summary(e, view, q);
        if (!summary) continue;
        const QuantityStats* s = quantity_stats(e, view, q);
        const std::string unit = widgets::quantityUnit(q).toStdString();
        html += "<tr><td>" + html_escape(widgets::viewLabel(view).toStdString()) + "</td><td>" +
                html_escape(widgets::quantityLabel(q).toStdString()) + (unit.empty() ? "" : ", " + unit) +
                "</td><td>" + (s ? number(s->truth, 6) : "") + "</td><td>" + (s ? number(s->mean, 8) : "") +
                "</td><td>" + (s ? number(s->bias, 3) : "") + "</td><td>" + (s ? number(s->std, 3) : "") +
                "</td><td>" + number(summary->rel_rms_pct) + "</td><td>" + number(summary->ci95_low_pct) +
                " &ndash; " + number(summary->ci95_high_pct) + "</td></tr>\n";
      }
    html += "</table>\n";
  }
  return html;
}

/// "How close each estimator comes to the limit": per chained quantity, the bound and each
/// estimator's efficiency, limit / RMS (1 = reaches it), as the CLI and the GUI give it.
std::string limit_table(const StudyResult& r) {
  if (!r.bound.valid()) return "<p>No accuracy limit: " + html_escape(r.bound.unidentifiable) + ".</p>\n";
  std::string warning;
  for (const std::string& w : bound_warnings(r.bound))
    warning += "<p><strong>Warning:</strong> " + html_escape(w) + ".</p>\n";
  const auto& quantities = view_quantities(ResultView::Chained);
  std::string html = "<table><tr><th></th>";
  for (const std::string& q : quantities)
    html += "<th>" + html_escape(widgets::quantityLabel(q).toStdString()) + "</th>";
  html += "</tr>\n<tr><td>limit (" + std::string(r.bound.kind()) + "), %</td>";
  for (const std::string& q : quantities) html += "<td>" + number(r.bound.rel_pct(q)) + "</td>";
  html += "</tr>\n";
  for (const auto& e : r.estimators) {
    html += "<tr><td>" + std::string(to_string(e.kind)) + ": efficiency</td>";
    for (const std::string& q : quantities) {
      const auto summary = error_summary(e, ResultView::Chained, q);
      char cell[32] = "&ndash;";
      if (summary && std::isfinite(r.bound.rel_pct(q) / summary->rel_rms_pct))
        std::snprintf(cell, sizeof cell, "%.3f", r.bound.rel_pct(q) / summary->rel_rms_pct);
      html += std::string("<td>") + cell + "</td>";
    }
    html += "</tr>\n";
  }
  return warning + html +
         "</table>\n<p>Efficiency = limit / RMS error; 1 means the estimator uses all the "
         "information in the readings.</p>\n";
}

/// A sweep's table: its columns are the chained view's quantities, in the order of the CLI's
/// sweep table and of the result schema.
std::string sweep_table(const SweepResult& sweep) {
  const std::vector<const ViewQuantity*>& quantities = quantities_of(ResultView::Chained);
  const std::string span = std::to_string(quantities.size());
  const auto label = fieldLabel(sweep.spec.first.path);
  std::string html = "<table><tr><th>" + html_escape(label.withUnit().toStdString()) + "</th>";
  if (sweep.spec.second)
    html += "<th>" + html_escape(fieldLabel(sweep.spec.second->path).withUnit().toStdString()) + "</th>";
  html += "<th>estimator</th>";
  for (const ViewQuantity* q : quantities)
    html += "<th>" + html_escape(widgets::quantityLabel(q->quantity->name).toStdString()) + ", %</th>";
  html += "</tr>\n";
  for (const auto& p : sweep.points) {
    std::string lead = "<td>" + number(p.value, 6) + "</td>";
    if (p.value2) lead += "<td>" + number(*p.value2, 6) + "</td>";
    if (!p.degenerate.empty())
      html += "<tr>" + lead + "<td colspan=\"" + std::to_string(quantities.size() + 1) +
              "\">degenerate: " + html_escape(p.degenerate) + "</td></tr>\n";
    for (const auto& e : p.result.estimators) {
      if (!p.degenerate.empty()) break;
      html += "<tr>" + lead + "<td>" + to_string(e.kind) + "</td>";
      if (!e.degenerate.empty()) {
        html += "<td colspan=\"" + span + "\">degenerate: " + html_escape(e.degenerate) + "</td></tr>\n";
        continue;
      }
      for (const ViewQuantity* q : quantities)
        html += "<td>" + number(error_summary(e, *q)->rel_rms_pct) + "</td>";
      html += "</tr>\n";
    }
    html += "<tr>" + lead + "<td><em>limit</em></td>";
    if (!p.result.bound.valid()) {
      html += "<td colspan=\"" + span + "\">unidentifiable: " + html_escape(p.result.bound.unidentifiable) +
              "</td></tr>\n";
      continue;
    }
    for (const ViewQuantity* q : quantities)
      html += "<td><em>" + number(p.result.bound.rel_pct(q->quantity->name)) + "</em></td>";
    html += "</tr>\n";
  }
  return html + "</table>\n";
}

/// One budget table (docs/budget.md §3): quantity, full, each source's part and share, quadrature, diff.
std::string budget_table(const ErrorBudget& b, const std::vector<BudgetLine>& lines, bool bound) {
  std::string html =
      "<table><tr><th>quantity</th><th>" + std::string(bound ? "bound" : "full run") + " %</th>";
  for (ErrorSource s : b.sources)
    if (!bound || source_has_bound_term(s)) html += "<th>" + std::string(to_string(s)) + " % (share)</th>";
  html += "<th>quadrature %</th><th>difference</th><th>dominant source</th></tr>\n";
  for (const BudgetLine& line : lines) {
    html += "<tr><td>" + html_escape(line.quantity) + "</td><td>" + number(line.full_pct) + "</td>";
    for (std::size_t s = 0; s < b.sources.size(); ++s)
      if (!bound || source_has_bound_term(b.sources[s]))
        html += "<td>" + number(line.source_pct[s]) + " (" + number(100 * line.share[s], 3) + " %)</td>";
    const auto dominant = line.dominant();
    html += "<td>" + number(line.quadrature_pct) + "</td><td>" + number(line.difference_pct(), 3) +
            "</td><td>" +
            (dominant ? std::string(to_string(b.sources[*dominant])) + " (" +
                            number(100 * line.share[*dominant], 3) + " %)"
                      : std::string("&ndash;")) +
            "</td></tr>\n";
  }
  return html + "</table>\n";
}

/// The report's chapters: the page puts a table of contents of them after the summary.
struct Section {
  std::string id, title, html;
};

std::string section_html(const Section& section) {
  return "<section id=\"" + section.id + "\"><h2>" + section.title + "</h2>\n" + section.html +
         "</section>\n";
}

/// The contents: one link per section, the appendix's tables under it.
std::string contents_html(const std::vector<Section>& sections, const std::vector<Section>& tables) {
  std::string html = "<nav><h2>Contents</h2>\n<ol>";
  for (const Section& section : sections)
    html += "<li><a href=\"#" + section.id + "\">" + section.title + "</a></li>";
  html += "<li><a href=\"#appendix\">Appendix: tables</a><ol>";
  for (const Section& table : tables)
    html += "<li><a href=\"#" + table.id + "\">" + table.title + "</a></li>";
  return html + "</ol></li></ol></nav>\n";
}

/// The appendix: the detail tables the sections link to, each under its own heading.
std::string appendix_html(const std::vector<Section>& tables) {
  std::string html = "<section id=\"appendix\"><h2>Appendix: tables</h2>\n";
  for (const Section& table : tables)
    html += "<section id=\"" + table.id + "\"><h3>" + table.title + "</h3>\n" + table.html + "</section>\n";
  return html + "</section>\n";
}

/// The quantities the summary answers with: the Earth field first.
const std::vector<std::string>& summary_quantities() {
  static const std::vector<std::string> quantities = {"H", "Z", "field", "a", "P"};
  return quantities;
}

/// The estimator with the smallest chained field error of `r`, or nullptr when none has one.
const EstimatorResult* most_accurate(const StudyResult& r) {
  const EstimatorResult* best = nullptr;
  double best_pct = std::numeric_limits<double>::infinity();
  for (const auto& e : r.estimators)
    if (const auto summary = error_summary(e, ResultView::Chained, "field");
        summary && std::isfinite(summary->rel_rms_pct) && summary->rel_rms_pct < best_pct) {
      best = &e;
      best_pct = summary->rel_rms_pct;
    }
  return best;
}

/// The answer first (docs/cli.md, "The report"): the Earth field's error of the most accurate
/// estimator and of the paper's method, then the chained relative RMS of H, Z, the field, a
/// and P per estimator beside the limit and, for the paper's own scenarios, what it reports.
std::string run_summary(const StudyResult& r) {
  std::string html;
  const auto field_pct = [&](const EstimatorResult& e) {
    const auto summary = error_summary(e, ResultView::Chained, "field");
    return summary ? summary->rel_rms_pct : std::numeric_limits<double>::quiet_NaN();
  };
  if (const EstimatorResult* best = most_accurate(r)) {
    html += "<p><strong>The Earth field |(H, Z)| is found to " + number(field_pct(*best), 3) +
            " % (relative RMS) by " + std::string(to_string(best->kind)) + "</strong>";
    if (r.bound.valid())
      html +=
          "; the limit of any estimator is " + number(r.bound.field_rel_pct, 3) + " %" +
          (r.bound.gaussian_equivalent ? " (gaussian-equivalent: for these uniform errors a reference, not a "
                                         "strict floor, docs/accuracy-limit.md)"
                                       : "");
    for (const auto& e : r.estimators)
      if (e.kind == EstimatorKind::Paper && &e != best)
        html += "; the paper's method gives " + number(field_pct(e), 3) + " %";
    html +=
        ". " + std::to_string(r.trials_done) + " trials, seed " + std::to_string(r.scenario.seed) + ".</p>\n";
  } else {
    html += "<p><strong>No estimator has a result for this plan</strong> (see the appendix for why).</p>\n";
  }
  const std::optional<PaperReport> paper = paper_report_for(r.scenario);
  html += "<table><tr><th>relative RMS, %</th>";
  for (const std::string& q : summary_quantities())
    html += "<th>" + html_escape(widgets::quantityLabel(q).toStdString()) + "</th>";
  html += "</tr>\n";
  for (const auto& e : r.estimators) {
    html += "<tr><td>" + std::string(to_string(e.kind)) + "</td>";
    for (const std::string& q : summary_quantities()) {
      const auto summary = error_summary(e, ResultView::Chained, q);
      html += "<td>" + (summary ? number(summary->rel_rms_pct) : std::string("&ndash;")) + "</td>";
    }
    html += "</tr>\n";
  }
  if (r.bound.valid()) {
    html += "<tr><td><em>limit (" + std::string(r.bound.kind()) + ")</em></td>";
    for (const std::string& q : summary_quantities())
      html += "<td><em>" + number(r.bound.rel_pct(q)) + "</em></td>";
    html += "</tr>\n";
  }
  if (paper) {
    // docs/model.md §5: the paper's "Earth-field components" figure, set under H as docs/findings.md §1 does.
    html += "<tr><td><em>the paper reports (100 trials)</em></td><td><em>" + number(paper->earth_field_pct) +
            "</em></td><td></td><td></td><td><em>" + number(paper->a_pct) + "</em></td><td><em>" +
            number(paper->P_pct) + "</em></td></tr>\n";
  }
  html += "</table>\n";
  if (paper)
    html +=
        "<p>The paper's figures are its \"Earth-field components\", Poisson parameter and hard iron, "
        "from 100 trials; docs/findings.md (section 1) explains where and why they differ.</p>\n";
  return html;
}

/// A sweep's answer first: per estimator, its smallest chained field error and where.
std::string sweep_summary(const SweepResult& sweep) {
  std::string html = "<table><tr><th>estimator</th><th>smallest |(H, Z)| error, %</th><th>at</th></tr>\n";
  std::vector<EstimatorKind> kinds;
  for (const auto& p : sweep.points)
    for (const auto& e : p.result.estimators)
      if (std::find(kinds.begin(), kinds.end(), e.kind) == kinds.end()) kinds.push_back(e.kind);
  for (EstimatorKind kind : kinds) {
    double best_pct = std::numeric_limits<double>::infinity();
    const SweepPoint* best = nullptr;
    for (const auto& p : sweep.points)
      for (const auto& e : p.result.estimators)
        if (e.kind == kind)
          if (const auto summary = error_summary(e, ResultView::Chained, "field");
              summary && std::isfinite(summary->rel_rms_pct) && summary->rel_rms_pct < best_pct) {
            best_pct = summary->rel_rms_pct;
            best = &p;
          }
    html += "<tr><td>" + std::string(to_string(kind)) + "</td>";
    if (!best) {
      html += "<td>&ndash;</td><td>no point</td></tr>\n";
      continue;
    }
    std::string at = html_escape(fieldLabel(sweep.spec.first.path)
                                     .withValue(QString::fromStdString(number(best->value)))
                                     .toStdString());
    if (sweep.spec.second)
      at += ", " + html_escape(fieldLabel(sweep.spec.second->path)
                                   .withValue(QString::fromStdString(number(best->value2.value_or(0))))
                                   .toStdString());
    html += "<td>" + number(best_pct) + "</td><td>" + at + "</td></tr>\n";
  }
  return html + "</table>\n<p>" + trials_per_point_text(sweep.base, sweep.spec) + ", seed " +
         std::to_string(sweep.base.seed) + ".</p>\n";
}

std::string figure_html(const Figure& f) {
  return "<figure><img src=\"" + f.file + "\" alt=\"" + f.file + "\"><figcaption>" + f.caption +
         "</figcaption></figure>\n";
}

std::string page(const std::string& title, const std::string& body) {
  std::time_t now = std::time(nullptr);
  char stamp[64];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + html_escape(title) +
         "</title>\n<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}"
         "table{border-collapse:collapse;margin:0.5em 0 1.5em}td,th{border:1px solid #ccc;padding:2px "
         "8px;text-align:right}"
         "td:first-child,th:first-child{text-align:left}figure{margin:1.5em 0}img{max-width:100%;border:1px "
         "solid #ddd}"
         "figcaption{font-size:0.9em;color:#444}</style></head><body>\n<h1>" +
         html_escape(title) + "</h1>\n<p>Generated " + stamp +
         " by compensim. Relative RMS error = 100&middot;sqrt(mean((q&#770; &minus; q)&sup2;))/|q| "
         "(docs/model.md &sect;4). <em>Chained</em>: the whole three-stage method; "
         "<em>stage N isolated</em>: that stage "
         "fed the truth of the stages before it. Machine-readable: <a "
         "href=\"results.json\">results.json</a>, "
         "<a href=\"results.csv\">results.csv</a>.</p>\n" +
         body + "</body></html>\n";
}

/// report --optimize: the best plans under the scenario's own budget (or --readings/--duration),
/// by the bound (docs/plan-search.md §1), against the scenario's own plan.
std::string best_plans_section(const cli::CliOptions& o, const Scenario& s, std::string& json_text) {
  cli::CliOptions bound_options = o;
  bound_options.objective = "bound";  // the report's table is the fast search; mc is the CLI's
  const PlanSearchSpec spec = cli::search_spec(bound_options, s);
  const PlanSearchResult r = search_best_plan(s, spec);
  json_text = optimize_document(r).dump(2) + "\n";
  const std::string budget = spec.budget.readings ? std::to_string(*spec.budget.readings) + " readings"
                                                  : number(*spec.budget.duration_s) + " s";
  std::string html =
      "<p>The plans with the smallest accuracy limit of " + html_escape(spec.quantity) + " within " + budget +
      " (docs/plan-search.md &sect;1), each re-checked by a Monte Carlo run of " +
      html_escape(to_string(spec.estimator)) + " (" + std::to_string(s.trials) + " trials, seed " +
      std::to_string(s.seed) + "), against the scenario's own plan. " + std::to_string(r.evaluated) +
      " candidates scored; " + std::to_string(r.skipped_degenerate) + " degenerate and " +
      std::to_string(r.skipped_unidentifiable) +
      " unidentifiable structures skipped. Data: <a href=\"best-plans.json\">best-plans.json</a>.</p>\n"
      "<table><tr><th>rank</th><th>bound %</th><th>Monte Carlo %</th><th>readings</th><th>duration, s</th>"
      "<th>plan</th></tr>\n";
  const auto row = [&](const std::string& rank, double bound_pct, double mc_pct, std::size_t readings,
                       double duration_s, const std::string& plan, bool own) {
    html += std::string(own ? "<tr class=\"own\">" : "<tr>") + "<td>" + rank + "</td><td>" +
            number(bound_pct) + "</td><td>" + number(mc_pct) + "</td><td>" + std::to_string(readings) +
            "</td><td>" + number(duration_s) + "</td><td>" + html_escape(plan) + "</td></tr>\n";
  };
  for (const RankedPlan& p : r.best)
    row(std::to_string(p.rank), p.objective_pct, p.mc_check_pct, p.readings, p.duration_s, p.short_form,
        false);
  const OwnPlanStanding& own = r.own_plan;
  row(own.rank ? std::to_string(own.rank) + " (own plan)" : "own plan", own.objective_pct, own.mc_check_pct,
      own.readings, own.duration_s, plan_short_form(s), true);
  html += "</table>\n";
  if (!r.best.empty() && std::isfinite(own.objective_pct))
    html += "<p>The best plan's bound is " + number(own.objective_pct / r.best.front().objective_pct, 3) +
            "&times; smaller than the scenario's own plan's (rank " + std::to_string(own.rank) + " of " +
            std::to_string(r.candidates_ranked + 1) + ").</p>\n";
  return html;
}

}  // namespace

/// report --budget: the error budget's figures and tables (docs/budget.md §3), with the dominant source
/// of the field named first.
std::string budget_section(ReportWriter& writer, const Scenario& s) {
  const ErrorBudget budget = writer.run_budget();
  writer.write_text("budget.json", budget_document(budget).dump(2) + "\n");
  std::string html =
      "<p>Each error source alone &mdash; the same Monte Carlo, same seed and trials, every other source "
      "zero "
      "&mdash; beside the full run. Share = rms<sub>s</sub>&sup2; / &Sigma; rms<sub>s</sub>&sup2;; "
      "quadrature = "
      "sqrt(&Sigma; rms<sub>s</sub>&sup2;); difference = quadrature &minus; full. Data: <a "
      "href=\"budget.json\">budget.json</a>.";
  if (s.object == ObjectKind::Large)
    html +=
        " Motion: every instrument error zero, the estimator's model error from the carrier's motion; it is "
        "in "
        "every one-source run, so " +
        std::string(kSignedPartsOnAShip) +
        ". Motion has no bound term: " + std::string(kMotionHasNoBoundTerm) + ".";
  html += "</p>\n";
  for (const EstimatorBudget& e : budget.estimators) {
    html += "<h3>" + std::string(to_string(e.kind)) + "</h3>\n" +
            figure_html(writer.budget_figure(budget, e.kind));
    for (const BudgetView& v : e.views)
      html += (v.view == ResultView::Chained ? std::string()
                                             : "<p>" + std::string(to_string(v.view)) + " isolated</p>\n") +
              budget_table(budget, v.lines, false);
  }
  html += "<h3>Bound</h3>\n";
  if (!budget.bound.unidentifiable.empty())
    return html + "<p>No bound: the plan is unidentifiable (" + html_escape(budget.bound.unidentifiable) +
           ").</p>\n";
  return html + figure_html(writer.budget_figure(budget, std::nullopt)) +
         budget_table(budget, budget.bound.lines, true);
}

void write_report(const cli::CliOptions& o) {
  const Scenario scenario = cli::resolve_scenario(o);
  // Every sweep's size is checked before any work (docs/cli.md, "Sweeps").
  if (o.param)
    check_sweep_size(scenario, {*o.param, o.param2}, o.allow_large);
  else
    for (const SweepStudy& study : default_sweeps(scenario))
      check_sweep_size(scenario, study.spec, o.allow_large);
  cli::check_outputs(o);  // --json and --csv take results.json and results.csv too (docs/cli.md)
  ReportFolder folder(*o.out_dir);
  ReportWriter writer(o, scenario, folder.path());
  const Scenario& s = writer.scenario();
  // Answer first (docs/cli.md, "The report"): the summary, the contents, the figures' sections,
  // and the detail tables in an appendix that the sections link to.
  Section summary{"summary", "Summary", ""};
  std::vector<Section> sections, tables;
  std::string results_json, results_csv;
  const auto table_link = [](const std::string& id, const std::string& what) {
    return "<p>" + what + ": <a href=\"#" + id + "\">in the appendix</a>.</p>\n";
  };

  if (o.param) {  // the sweep the user asked for replaces the default studies
    const SweepStudy study{"sweep", "Sweep", {*o.param, o.param2}};
    const SweepResult sweep = writer.run(study, 0, 1);
    results_json = sweep_document(sweep).dump(2) + "\n";
    std::ostringstream csv;
    write_sweep_csv(csv, sweep);
    results_csv = csv.str();
    summary.html = sweep_summary(sweep);
    Section section{
        "sweep",
        "Sweep of " + html_escape(fieldLabel(sweep.spec.first.path).withUnit().toStdString()) +
            (sweep.spec.second
                 ? " &times; " + html_escape(fieldLabel(sweep.spec.second->path).withUnit().toStdString())
                 : ""),
        ""};
    if (sweep.spec.second)
      for (const Figure& f : writer.surface_figures(sweep, "surface")) section.html += figure_html(f);
    section.html +=
        figure_html(writer.line_figure(sweep, "sweep")) + table_link("table-sweep", "Every point's numbers");
    sections.push_back(section);
    tables.push_back({"table-sweep", "The sweep's points", sweep_table(sweep)});
  } else {
    const StudyResult run = writer.run_scenario();
    results_json = run_document(run).dump(2) + "\n";
    std::ostringstream csv;
    write_run_csv(csv, run);
    results_csv = csv.str();
    summary.html = run_summary(run);
    sections.push_back({"limit", "How close each estimator comes to the limit",
                        "<p>The limit is the Cram&eacute;r&ndash;Rao bound: the smallest RMS error any "
                        "unbiased estimator can "
                        "reach with these instruments and this plan" +
                            std::string(run.bound.gaussian_equivalent
                                            ? " (for these uniform errors, the bound of Gaussian errors "
                                              "of the same &sigma;, so it is a reference, not a strict limit)"
                                            : "") +
                            ".</p>\n" + limit_table(run) +
                            table_link("table-results", "Every estimator's statistics")});
    tables.push_back(
        {"table-results", "The scenario's result, every estimator and view", result_tables(run)});
    const auto sweeps = default_sweeps(s);
    for (std::size_t i = 0; i < sweeps.size(); ++i) {
      const SweepResult sweep = writer.run(sweeps[i], i, sweeps.size());
      writer.write_text("sweep-" + sweeps[i].id + ".json", sweep_document(sweep).dump(2) + "\n");
      std::ostringstream sweep_csv;
      write_sweep_csv(sweep_csv, sweep);
      writer.write_text("sweep-" + sweeps[i].id + ".csv", sweep_csv.str());
      Section section{"sweep-" + sweeps[i].id, html_escape(sweeps[i].title),
                      "<p>Values: " + join(sweeps[i].spec.first.values) +
                          (sweeps[i].spec.second ? " &times; " + join(sweeps[i].spec.second->values) : "") +
                          ". Data: <a href=\"sweep-" + sweeps[i].id + ".json\">JSON</a>, <a href=\"sweep-" +
                          sweeps[i].id + ".csv\">CSV</a>.</p>\n"};
      if (sweep.spec.second) {
        for (const Figure& f : writer.surface_figures(sweep, sweeps[i].id)) section.html += figure_html(f);
      } else {
        section.html += figure_html(writer.line_figure(sweep, sweeps[i].id));
      }
      section.html += table_link("table-" + sweeps[i].id, "Every point's numbers");
      tables.push_back({"table-" + sweeps[i].id, html_escape(sweeps[i].title), sweep_table(sweep)});
      sections.push_back(section);
    }
  }
  if (o.report_optimize) {
    std::string json_text;
    sections.push_back({"best-plans", "Best plans", best_plans_section(o, s, json_text)});
    writer.write_text("best-plans.json", json_text);
  }
  if (o.budget) sections.push_back({"budget", "Error budget", budget_section(writer, s)});
  tables.push_back({"table-scenario", "The scenario", scenario_table(s)});
  const std::string body = section_html(summary) + contents_html(sections, tables) + [&] {
    std::string html;
    for (const Section& section : sections) html += section_html(section);
    return html;
  }() + appendix_html(tables);
  writer.write_text("results.json", results_json);
  writer.write_text("results.csv", results_csv);
  writer.write_text("report.html", page("compensim report — " + s.name, body));
  folder.commit();
  cli::emit_json(o, results_json, std::cout);
  cli::emit_csv(o, results_csv);
  if (!o.quiet) std::fprintf(stderr, "report: wrote %s/report.html\n", o.out_dir->c_str());
}

}  // namespace compensim::report

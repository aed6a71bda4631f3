#include "param_labels.h"

#include <QCoreApplication>

namespace compensim::widgets {
namespace {

QString translated(const char* text) {
  return QCoreApplication::translate("compensim::FieldLabels", text);
}

QString unitFromSuffix(const std::string& path) {
  const auto ends = [&](const char* suffix) {
    const std::string s(suffix);
    return path.size() >= s.size() && path.compare(path.size() - s.size(), s.size(), s) == 0;
  };
  if (ends("_deg_s")) return QStringLiteral("°/s");
  if (ends("_deg")) return QStringLiteral("°");
  if (ends("_uT")) return QStringLiteral("µT");
  if (ends("_rad")) return QStringLiteral("rad");
  if (ends("_s")) return QStringLiteral("s");
  return {};
}

}  // namespace

FieldLabel fieldLabel(const std::string& path) {
  struct Known {
    const char* path;
    const char* name;
  };
  static const Known known[] = {
      {"truth.H_uT", QT_TRANSLATE_NOOP("compensim::FieldLabels", "Earth field H")},
      {"truth.Z_uT", QT_TRANSLATE_NOOP("compensim::FieldLabels", "Earth field Z")},
      {"truth.a", QT_TRANSLATE_NOOP("compensim::FieldLabels", "Carrier Poisson parameter a")},
      {"truth.P_uT", QT_TRANSLATE_NOOP("compensim::FieldLabels", "Carrier hard iron P")},
      {"truth.a_m", QT_TRANSLATE_NOOP("compensim::FieldLabels", "DFM Poisson parameter aₘ")},
      {"truth.P_m_uT", QT_TRANSLATE_NOOP("compensim::FieldLabels", "DFM hard iron Pₘ")},
      {"reference_field_uT", QT_TRANSLATE_NOOP("compensim::FieldLabels", "Reference field Xₛ")},
      {"errors.magnetometer_uT", QT_TRANSLATE_NOOP("compensim::FieldLabels", "Magnetometer error ΔT")},
      {"errors.dfm_angle_rad", QT_TRANSLATE_NOOP("compensim::FieldLabels", "DFM angle error ΔA")},
      {"errors.gyro_deg", QT_TRANSLATE_NOOP("compensim::FieldLabels", "Gyro-horizon error ΔG")},
      {"plan.stage1.alpha_from_deg", QT_TRANSLATE_NOOP("compensim::FieldLabels", "Stage-1 α from")},
      {"plan.stage1.alpha_to_deg", QT_TRANSLATE_NOOP("compensim::FieldLabels", "Stage-1 α to")},
      {"plan.stage1.alpha_step_deg", QT_TRANSLATE_NOOP("compensim::FieldLabels", "Stage-1 α step")},
      {"plan.stage1.object_angle_deg", QT_TRANSLATE_NOOP("compensim::FieldLabels", "Carrier angle j")},
      {"plan.stage2.alpha_from_deg", QT_TRANSLATE_NOOP("compensim::FieldLabels", "Stage-2 α from")},
      {"plan.stage2.alpha_to_deg", QT_TRANSLATE_NOOP("compensim::FieldLabels", "Stage-2 α to")},
      {"plan.stage2.alpha_step_deg", QT_TRANSLATE_NOOP("compensim::FieldLabels", "Stage-2 α step")},
      {"plan.stage3.j_from_deg", QT_TRANSLATE_NOOP("compensim::FieldLabels", "Stage-3 j from")},
      {"plan.stage3.j_to_deg", QT_TRANSLATE_NOOP("compensim::FieldLabels", "Stage-3 j to")},
      {"plan.stage3.j_step_deg", QT_TRANSLATE_NOOP("compensim::FieldLabels", "Stage-3 j step")},
      {"plan.stage3.dfm_park_deg", QT_TRANSLATE_NOOP("compensim::FieldLabels", "DFM park angle")},
      {"plan.motion.object_rate_deg_s", QT_TRANSLATE_NOOP("compensim::FieldLabels", "Carrier rate ω")},
      {"plan.motion.dfm_to_object_rate_ratio",
       QT_TRANSLATE_NOOP("compensim::FieldLabels", "DFM-to-carrier rate ratio")},
      {"plan.motion.roll_amplitude_deg", QT_TRANSLATE_NOOP("compensim::FieldLabels", "Roll amplitude")},
      {"plan.motion.roll_period_s", QT_TRANSLATE_NOOP("compensim::FieldLabels", "Roll period")},
      {"trials", QT_TRANSLATE_NOOP("compensim::FieldLabels", "Trials")},
      {"seed", QT_TRANSLATE_NOOP("compensim::FieldLabels", "Seed")},
  };
  QString unit = unitFromSuffix(path);
  if (path == "errors.dfm_angle_rad") unit = QStringLiteral("rad");
  if (path == "plan.motion.dfm_to_object_rate_ratio") unit = QStringLiteral("×");
  for (const Known& k : known)
    if (path == k.path) return {translated(k.name), unit};
  return {QString::fromStdString(path), unit};
}

QString quantityLabel(const std::string& q) {
  if (q == "a_m") return QStringLiteral("aₘ");
  if (q == "P_m") return QStringLiteral("Pₘ");
  if (q == "H1") return QStringLiteral("H₁");
  if (q == "Z1") return QStringLiteral("Z₁");
  if (q == "field") return QStringLiteral("|(H, Z)|");
  return QString::fromStdString(q);
}

QString quantityUnit(const std::string& q) {
  return std::string(quantity_unit(q)) == "uT" ? QStringLiteral("µT") : QString();
}

QString boundExplanation() {
  return QCoreApplication::translate(
      "compensim::FieldLabels",
      "The accuracy limit (Cramér–Rao bound) is the smallest RMS error that any unbiased estimator can reach "
      "with these instruments and this measurement plan. It is computed from the model itself, not by Monte "
      "Carlo, so it has no confidence interval. Efficiency = limit / RMS error: 1 means the estimator uses "
      "all "
      "the information in the readings.\n\nWith gaussian errors it is a true lower bound. With uniform "
      "errors "
      "it is the bound of gaussian errors of the same σ (half-width/√3), a reference rather than a strict "
      "limit: "
      "an estimator may then come slightly below it.\n\nIn an isolated stage view the curve is the limit of "
      "the whole method, for reference: a stage fed the truth of the stages before it may go below it.");
}

QString estimatorSummary(EstimatorKind kind) {
  switch (kind) {
    case EstimatorKind::Paper:
      return QCoreApplication::translate("compensim::FieldLabels",
                                         "The paper's three-stage algorithm, literally");
    case EstimatorKind::PaperPm:
      return QCoreApplication::translate("compensim::FieldLabels",
                                         "The paper's variant: Pₘ from the 0° and 180° outputs");
    case EstimatorKind::Refined:
      return QCoreApplication::translate("compensim::FieldLabels",
                                         "Same readings, better algebra, stage by stage");
    case EstimatorKind::Joint:
      return QCoreApplication::translate("compensim::FieldLabels",
                                         "All readings of all stages at once, with the angle errors' "
                                         "correlations taken into account; it reaches "
                                         "the accuracy limit. No isolated stage results.");
  }
  return {};
}

QString viewLabel(ResultView view) {
  switch (view) {
    case ResultView::Chained:
      return QCoreApplication::translate("compensim::FieldLabels", "chained (whole method)");
    case ResultView::Stage1:
      return QCoreApplication::translate("compensim::FieldLabels", "stage 1 isolated");
    case ResultView::Stage2:
      return QCoreApplication::translate("compensim::FieldLabels", "stage 2 isolated");
    case ResultView::Stage3:
      return QCoreApplication::translate("compensim::FieldLabels", "stage 3 isolated");
  }
  return {};
}

}  // namespace compensim::widgets

#include "plot_style.h"

#include <qwt_symbol.h>

namespace compensim::widgets {

QColor quantityColor(const std::string& q) {
  // Colour-blind-safe palette (Okabe & Ito); a quantity keeps its colour in every view.
  if (q == "H" || q == "H1") return QColor(0, 114, 178);
  if (q == "Z" || q == "Z1") return QColor(230, 159, 0);
  if (q == "a") return QColor(0, 158, 115);
  if (q == "P") return QColor(213, 94, 0);
  if (q == "a_m") return QColor(204, 121, 167);
  if (q == "P_m") return QColor(86, 180, 233);
  return QColor(40, 40, 40);  // field
}

Qt::PenStyle estimatorPenStyle(EstimatorKind kind) {
  switch (kind) {
    case EstimatorKind::Paper:
      return Qt::SolidLine;
    case EstimatorKind::PaperPm:
      return Qt::DashLine;
    case EstimatorKind::Refined:
      return Qt::DotLine;
    case EstimatorKind::Joint:
      return Qt::DashDotLine;
  }
  return Qt::SolidLine;
}

int estimatorSymbolStyle(EstimatorKind kind) {
  switch (kind) {
    case EstimatorKind::Paper:
      return QwtSymbol::Ellipse;
    case EstimatorKind::PaperPm:
      return QwtSymbol::Rect;
    case EstimatorKind::Refined:
      return QwtSymbol::Triangle;
    case EstimatorKind::Joint:
      return QwtSymbol::Diamond;
  }
  return QwtSymbol::Ellipse;
}

QPen boundPen(const std::string& quantity) {
  QColor colour = quantityColor(quantity);
  colour.setAlpha(90);
  return QPen(colour, 5.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
}

const char* estimatorStyleDescription(EstimatorKind kind) {
  switch (kind) {
    case EstimatorKind::Paper:
      return "solid line, circles";
    case EstimatorKind::PaperPm:
      return "dashed line, squares";
    case EstimatorKind::Refined:
      return "dotted line, triangles";
    case EstimatorKind::Joint:
      return "dash-dot line, diamonds";
  }
  return "";
}

}  // namespace compensim::widgets

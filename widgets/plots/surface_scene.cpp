#include "surface_scene.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <vector>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCubeAxesActor.h>
#include <vtkDoubleArray.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>

namespace compensim::widgets {
namespace {

double normalise(double v, double lo, double hi) { return hi > lo ? (v - lo) / (hi - lo) : 0.5; }

/// VTK's embedded fonts are Latin-only: α, Δ and ° need a system font (fonts-dejavu-core).
void use_unicode_font(vtkTextProperty* text) {
  static const char* const kFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  static const bool available = std::ifstream(kFont).good();
  if (!available) return;
  text->SetFontFamily(VTK_FONT_FILE);
  text->SetFontFile(kFont);
}

}  // namespace

SurfaceScene::SurfaceScene()
    : renderer_(vtkSmartPointer<vtkRenderer>::New()), surface_(vtkSmartPointer<vtkPolyData>::New()) {
  renderer_->SetBackground(1, 1, 1);
}

vtkRenderer* SurfaceScene::renderer() const { return renderer_; }
vtkPolyData* SurfaceScene::surface() const { return surface_; }

std::size_t SurfaceScene::setSweep(const SweepResult& sweep, EstimatorKind estimator, ResultView view,
                                   const std::string& quantity, const SurfaceTitles& titles) {
  if (!sweep.spec.second) {
    renderer_->RemoveAllViewProps();
    return 0;
  }
  const auto& xs = sweep.spec.first.values;
  const auto& ys = sweep.spec.second->values;
  std::vector<double> z(xs.size() * ys.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < std::min(sweep.points.size(), z.size()); ++i)
    for (const auto& r : sweep.points[i].result.estimators)
      if (r.kind == estimator)
        if (auto e = error_summary(r, view, quantity)) z[i] = e->rel_rms_pct;
  return build(xs, ys, z, titles);
}

void SurfaceScene::setFlatGrid(const SweepSpec& spec, const SurfaceTitles& titles) {
  if (!spec.second) return;
  build(spec.first.values, spec.second->values, std::vector<double>(spec.first.values.size() * spec.second->values.size(), 0.0),
        titles);
}

std::size_t SurfaceScene::build(const std::vector<double>& xs, const std::vector<double>& ys, const std::vector<double>& z,
                                const SurfaceTitles& titles) {
  renderer_->RemoveAllViewProps();
  const std::size_t nx = xs.size(), ny = ys.size();
  double z_lo = std::numeric_limits<double>::infinity(), z_hi = -z_lo;
  std::size_t finite = 0;
  for (double v : z)
    if (std::isfinite(v)) {
      z_lo = std::min(z_lo, v);
      z_hi = std::max(z_hi, v);
      ++finite;
    }
  if (finite == 0) return 0;
  const auto [x_lo, x_hi] = std::minmax_element(xs.begin(), xs.end());
  const auto [y_lo, y_hi] = std::minmax_element(ys.begin(), ys.end());

  // Geometry in the unit cube (the axes carry the real ranges): parameters of different units
  // and magnitudes then share one well-proportioned view.
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto scalars = vtkSmartPointer<vtkDoubleArray>::New();
  scalars->SetName("rel_rms_pct");
  for (std::size_t i = 0; i < nx; ++i)
    for (std::size_t j = 0; j < ny; ++j) {
      const double v = z[i * ny + j];
      points->InsertNextPoint(normalise(xs[i], *x_lo, *x_hi), normalise(ys[j], *y_lo, *y_hi),
                              std::isfinite(v) ? normalise(v, z_lo, z_hi) : 0.0);
      scalars->InsertNextValue(std::isfinite(v) ? v : z_lo);
    }
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  const auto id = [ny](std::size_t i, std::size_t j) { return static_cast<vtkIdType>(i * ny + j); };
  for (std::size_t i = 0; i + 1 < nx; ++i)
    for (std::size_t j = 0; j + 1 < ny; ++j) {
      if (!(std::isfinite(z[i * ny + j]) && std::isfinite(z[(i + 1) * ny + j]) && std::isfinite(z[i * ny + j + 1]) &&
            std::isfinite(z[(i + 1) * ny + j + 1])))
        continue;
      const vtkIdType quad[4] = {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)};
      cells->InsertNextCell(4, quad);
    }
  surface_ = vtkSmartPointer<vtkPolyData>::New();
  surface_->SetPoints(points);
  surface_->SetPolys(cells);
  surface_->GetPointData()->SetScalars(scalars);

  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  lut->SetHueRange(0.667, 0.0);  // blue (small error) to red (large)
  lut->SetTableRange(z_lo, z_hi > z_lo ? z_hi : z_lo + 1e-12);
  lut->Build();
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(surface_);
  mapper->SetLookupTable(lut);
  mapper->SetScalarRange(lut->GetTableRange());
  mapper->SetInterpolateScalarsBeforeMapping(true);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetEdgeVisibility(true);
  actor->GetProperty()->SetEdgeColor(0.25, 0.25, 0.25);
  actor->GetProperty()->SetLineWidth(0.5);
  renderer_->AddActor(actor);

  auto axes = vtkSmartPointer<vtkCubeAxesActor>::New();
  axes->SetBounds(0, 1, 0, 1, 0, 1);
  axes->SetXAxisRange(*x_lo, *x_hi);
  axes->SetYAxisRange(*y_lo, *y_hi);
  axes->SetZAxisRange(z_lo, z_hi);
  axes->SetXTitle(titles.x.c_str());
  axes->SetYTitle(titles.y.c_str());
  axes->SetZTitle(titles.z.c_str());
  axes->SetCamera(renderer_->GetActiveCamera());
  axes->SetFlyModeToOuterEdges();
  axes->SetGridLineLocation(vtkCubeAxesActor::VTK_GRID_LINES_FURTHEST);
  axes->DrawXGridlinesOn();
  axes->DrawYGridlinesOn();
  axes->DrawZGridlinesOn();
  for (int k = 0; k < 3; ++k) {
    axes->GetTitleTextProperty(k)->SetColor(0, 0, 0);
    axes->GetLabelTextProperty(k)->SetColor(0.1, 0.1, 0.1);
    use_unicode_font(axes->GetTitleTextProperty(k));
    use_unicode_font(axes->GetLabelTextProperty(k));
    axes->GetTitleTextProperty(k)->SetFontSize(13);
    axes->GetLabelTextProperty(k)->SetFontSize(11);
  }
  axes->SetUse2DMode(true);  // screen-aligned FreeType text (the font above), not ASCII vector text
  axes->SetScreenSize(8.0);  // smaller labels: ten ticks on a short axis stay apart
  axes->SetXLabelFormat("%-#6.3g");
  axes->SetYLabelFormat("%-#6.3g");
  axes->SetZLabelFormat("%-#6.3g");
  for (auto* p : {axes->GetXAxesLinesProperty(), axes->GetYAxesLinesProperty(), axes->GetZAxesLinesProperty(),
                  axes->GetXAxesGridlinesProperty(), axes->GetYAxesGridlinesProperty(), axes->GetZAxesGridlinesProperty()})
    p->SetColor(0.45, 0.45, 0.45);
  renderer_->AddActor(axes);

  auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
  bar->SetLookupTable(lut);
  bar->SetTitle(titles.z.c_str());
  bar->SetNumberOfLabels(5);
  bar->GetTitleTextProperty()->SetColor(0, 0, 0);
  bar->GetLabelTextProperty()->SetColor(0, 0, 0);
  use_unicode_font(bar->GetTitleTextProperty());
  use_unicode_font(bar->GetLabelTextProperty());
  bar->GetTitleTextProperty()->SetFontSize(14);
  bar->GetTitleTextProperty()->ItalicOff();
  bar->GetLabelTextProperty()->ItalicOff();
  bar->SetUnconstrainedFontSize(true);
  bar->GetLabelTextProperty()->SetFontSize(13);
  bar->SetWidth(0.1);
  bar->SetHeight(0.6);
  bar->SetPosition(0.87, 0.2);
  renderer_->AddActor2D(bar);

  vtkCamera* camera = renderer_->GetActiveCamera();
  camera->SetFocalPoint(0.5, 0.5, 0.4);
  camera->SetPosition(2.3, -1.6, 1.9);
  camera->SetViewUp(0, 0, 1);
  renderer_->ResetCamera();
  camera->Zoom(0.75);
  return finite;
}

}  // namespace compensim::widgets

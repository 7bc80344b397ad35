#include "render/scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>
#include <limits>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkColorTransferFunction.h>
#include <vtkCoordinate.h>
#include <vtkDataArray.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "render/offscreen_context.h"
#include "render/snapshot_polydata.h"
#include "render/text_style.h"

namespace upanel::render {

namespace {

// Layout in normalised viewport coordinates (origin bottom-left).
constexpr double kBarBottom = 0.10, kBarHeight = 0.74, kBarWidth = 0.11;
constexpr double kCpBarLeft = 0.875, kWakeBarLeft = 0.015;

// Diverging maps: Cp blue (suction) - white (0) - red (pressure), the wake green - grey - purple.
constexpr std::array<double, 3> kCpLow = {0.230, 0.299, 0.754}, kCpMid = {0.865, 0.865, 0.865},
                                kCpHigh = {0.706, 0.016, 0.150};
constexpr std::array<double, 3> kWakeLow = {0.106, 0.471, 0.216},
                                kWakeMid = {0.75, 0.75, 0.75},
                                kWakeHigh = {0.463, 0.165, 0.514};

void FillDiverging(vtkColorTransferFunction* f, double lo, double hi,
                   const std::array<double, 3>& low, const std::array<double, 3>& mid,
                   const std::array<double, 3>& high) {
  f->RemoveAllPoints();
  f->SetColorSpaceToDiverging();
  f->AddRGBPoint(lo, low[0], low[1], low[2]);
  // The neutral colour marks zero when the range straddles it, else the middle of the range.
  const double centre = (lo < 0.0 && hi > 0.0) ? 0.0 : 0.5 * (lo + hi);
  if (centre > lo && centre < hi) f->AddRGBPoint(centre, mid[0], mid[1], mid[2]);
  f->AddRGBPoint(hi, high[0], high[1], high[2]);
  f->Build();
}

std::array<double, 2> DataRange(vtkPolyData* data, const char* name, bool symmetric) {
  vtkDataArray* a = data != nullptr ? data->GetCellData()->GetArray(name) : nullptr;
  if (a == nullptr || a->GetNumberOfTuples() == 0) return {-1.0, 1.0};
  double r[2];
  a->GetRange(r, 0);
  if (symmetric) {
    const double m = std::max(std::abs(r[0]), std::abs(r[1]));
    return m > 0.0 ? std::array<double, 2>{-m, m} : std::array<double, 2>{-1.0, 1.0};
  }
  if (!(r[1] > r[0])) return {r[0] - 0.5, r[0] + 0.5};
  return {r[0], r[1]};
}

// A colour-bar scale: the range and a label on every round step (1, 2, 2.5 or 5 x 10^k) with at
// most 8 intervals. An automatic range is widened to whole steps; a fixed one is kept, and gets
// a label per step only when its ends are whole steps (else 5 labels).
struct BarScale {
  double lo, hi;
  int labels;
};

BarScale NiceScale(double lo, double hi, bool widen) {
  const double base = std::pow(10.0, std::floor(std::log10((hi - lo) / 4.0)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    const double step = m * base;
    const double a = std::floor(lo / step + 1e-9) * step, b = std::ceil(hi / step - 1e-9) * step;
    const long n = std::lround((b - a) / step);
    if (n > 8) continue;
    if (widen) return {a, b, static_cast<int>(n) + 1};
    const double tolerance = 1e-9 * step;
    if (std::abs(a - lo) < tolerance && std::abs(b - hi) < tolerance)
      return {lo, hi, static_cast<int>(n) + 1};
    break;
  }
  return {lo, hi, 5};
}

void ViewAxes(ViewPreset view, Vec3* direction, Vec3* up) {
  switch (view) {
    case ViewPreset::kTop: *direction = Vec3(0, 0, -1); *up = Vec3(-1, 0, 0); break;
    case ViewPreset::kFront: *direction = Vec3(1, 0, 0); *up = Vec3(0, 0, 1); break;
    case ViewPreset::kSide: *direction = Vec3(0, 1, 0); *up = Vec3(0, 0, 1); break;
    case ViewPreset::kIso:
    default: {
      *direction = Vec3(1, 1, -1).normalized();
      // Up: z made perpendicular to the line of sight.
      *up = (Vec3::UnitZ() - direction->dot(Vec3::UnitZ()) * *direction).normalized();
    }
  }
}

// Each surface quantity once: its name, VTK array, bar title, snapshot values, whether its range
// is centred on zero, what the captions call it and why a snapshot may lack it.
struct SurfaceArray {
  SurfaceQuantity quantity;
  const char* name;
  const char* array;
  const char* title;
  std::vector<double> SimulationSnapshot::*values;
  bool centred;
  const char* description;
  const char* missing;
};

const SurfaceArray kSurfaceArrays[] = {
    {SurfaceQuantity::kCp, "cp", array_names::kCp, "Cp", &SimulationSnapshot::cp, false, "Cp", ""},
    {SurfaceQuantity::kCpUpper, "cp_upper", array_names::kCpUpper, "Cp\nupper",
     &SimulationSnapshot::cp_upper, false, "Cp of the upper (normal) side of sheets",
     " (each side's Cp is written only for meshes with thin sheets)"},
    {SurfaceQuantity::kCpLower, "cp_lower", array_names::kCpLower, "Cp\nlower",
     &SimulationSnapshot::cp_lower, false, "Cp of the lower side of sheets",
     " (each side's Cp is written only for meshes with thin sheets)"},
    {SurfaceQuantity::kMu, "mu", array_names::kMu, "\u03bc\n[m\u00b2/s]", &SimulationSnapshot::mu,
     true, "the doublet strength mu (m^2/s)", ""},
    {SurfaceQuantity::kSigma, "sigma", array_names::kSigma, "\u03c3\n[m/s]",
     &SimulationSnapshot::sigma, true, "the source strength sigma (m/s)", ""},
    {SurfaceQuantity::kTranspiration, "vn", array_names::kTranspiration, "v\u2099\n[m/s]",
     &SimulationSnapshot::transpiration, true, "the transpiration velocity v_N (outward, m/s)",
     " (the case has no transpiration patches)"},
};

const SurfaceArray& SurfaceArrayOf(SurfaceQuantity q) {
  for (const SurfaceArray& a : kSurfaceArrays)
    if (a.quantity == q) return a;
  return kSurfaceArrays[0];
}

}  // namespace

bool ParseSurfaceQuantity(const std::string& text, SurfaceQuantity* quantity) {
  for (const SurfaceArray& a : kSurfaceArrays) {
    if (text == a.name) {
      *quantity = a.quantity;
      return true;
    }
  }
  return false;
}

const char* SurfaceQuantityName(SurfaceQuantity quantity) { return SurfaceArrayOf(quantity).name; }

const char* SurfaceQuantityDescription(SurfaceQuantity quantity) {
  return SurfaceArrayOf(quantity).description;
}

std::vector<std::string> SurfaceQuantityNames() {
  std::vector<std::string> names;
  for (const SurfaceArray& a : kSurfaceArrays) names.push_back(a.name);
  return names;
}

bool ParseViewPreset(const std::string& text, ViewPreset* view) {
  if (text == "iso") *view = ViewPreset::kIso;
  else if (text == "top") *view = ViewPreset::kTop;
  else if (text == "front") *view = ViewPreset::kFront;
  else if (text == "side") *view = ViewPreset::kSide;
  else return false;
  return true;
}

const char* ViewPresetName(ViewPreset view) {
  switch (view) {
    case ViewPreset::kTop: return "top";
    case ViewPreset::kFront: return "front";
    case ViewPreset::kSide: return "side";
    default: return "iso";
  }
}

bool ParseCameraPose(const std::string& text, CameraPose* pose) {
  std::vector<double> v;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string cell = text.substr(start, comma - start);
    char* end = nullptr;
    const double x = std::strtod(cell.c_str(), &end);
    if (cell.empty() || end == cell.c_str() || *end != '\0' || !std::isfinite(x)) return false;
    v.push_back(x);
    start = comma + 1;
  }
  if (v.size() != 6 && v.size() != 9 && v.size() != 10) return false;
  CameraPose p;
  p.position = Vec3(v[0], v[1], v[2]);
  p.focal_point = Vec3(v[3], v[4], v[5]);
  if (v.size() >= 9) p.view_up = Vec3(v[6], v[7], v[8]);
  if (v.size() == 10) p.view_angle_deg = v[9];
  if (!((p.position - p.focal_point).norm() > 0.0) || !(p.view_up.norm() > 0.0) ||
      !(p.view_angle_deg > 0.0 && p.view_angle_deg < 180.0))
    return false;
  *pose = p;
  return true;
}

bool SceneOptions::IsValid(std::string* error) const {
  const auto fail = [&](const std::string& m) {
    if (error) *error = "SceneOptions: " + m;
    return false;
  };
  if (width < 16 || height < 16 || width > 16384 || height > 16384)
    return fail("size must be 16..16384 pixels each way, got " + std::to_string(width) + "x" +
                std::to_string(height));
  if (!surface_range.automatic && !(surface_range.max > surface_range.min))
    return fail("a fixed surface colour range needs max > min");
  if (!wake_range.automatic && !(wake_range.max > wake_range.min))
    return fail("a fixed wake range needs max > min");
  if (!(wake_frame_lengths >= 0.0)) return fail("wake_frame_lengths must be >= 0");
  if (camera) {
    if (!((camera->position - camera->focal_point).norm() > 0.0))
      return fail("camera position and focal point coincide");
    if (!(camera->view_angle_deg > 0.0 && camera->view_angle_deg < 180.0))
      return fail("camera view angle must lie in (0, 180) degrees");
    if (!(camera->view_up.norm() > 0.0)) return fail("camera view_up is zero");
  }
  return true;
}

struct SceneRenderer::Impl {
  SceneOptions options;
  std::string font_file;
  std::unique_ptr<OffscreenContext> context;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkPolyDataMapper> body_mapper, wake_mapper;
  vtkNew<vtkActor> body, wake;
  vtkNew<vtkColorTransferFunction> cp_colours, wake_colours;
  vtkNew<vtkScalarBarActor> cp_bar, wake_bar;
  vtkNew<vtkTextActor> caption;
  std::array<double, 2> surface_range = {-1.0, 1.0};

  void Build();
  void Frame(const SimulationSnapshot& s, vtkPolyData* surface, vtkPolyData* wake_data);
  PixelRect BarRect(double left) const {
    const int w = options.width, h = options.height;
    return {static_cast<int>(std::floor(left * w)),
            static_cast<int>(std::floor((1.0 - kBarBottom - kBarHeight) * h)),
            static_cast<int>(std::ceil((left + kBarWidth) * w)),
            static_cast<int>(std::ceil((1.0 - kBarBottom) * h))};
  }
};

void SceneRenderer::Impl::Build() {
  const SceneOptions& o = options;
  const Rgb& bg = o.background;
  renderer->SetBackground(bg[0] / 255.0, bg[1] / 255.0, bg[2] / 255.0);
  // Lights: one with the camera, and one from overhead so that an upper surface seen at a
  // grazing angle (iso view) is not dim; a surface facing the camera gets its map colour.
  renderer->AutomaticLightCreationOff();
  vtkNew<vtkLight> head, overhead;
  head->SetLightTypeToHeadlight();
  head->SetIntensity(0.75);
  overhead->SetLightTypeToSceneLight();
  overhead->SetPositional(false);
  overhead->SetPosition(0.0, 0.0, 1.0);
  overhead->SetFocalPoint(0.0, 0.0, 0.0);
  overhead->SetIntensity(0.3);
  renderer->AddLight(head);
  renderer->AddLight(overhead);
  context->window()->AddRenderer(renderer);
  // The text sizes follow the picture height (about 2.2 % of it for labels).
  const int label_size = std::max(10, static_cast<int>(std::lround(0.022 * o.height)));
  const int title_size = std::max(11, static_cast<int>(std::lround(0.027 * o.height)));

  body_mapper->SetScalarModeToUseCellFieldData();
  body_mapper->SelectColorArray(SurfaceArrayOf(o.surface).array);
  body_mapper->SetColorModeToMapScalars();
  body_mapper->ScalarVisibilityOn();
  body_mapper->SetLookupTable(cp_colours);
  body_mapper->UseLookupTableScalarRangeOn();
  body->SetMapper(body_mapper);
  vtkProperty* bp = body->GetProperty();
  bp->SetInterpolationToFlat();
  bp->SetAmbient(0.3);
  bp->SetDiffuse(0.7);
  bp->SetSpecular(0.0);
  bp->SetEdgeVisibility(o.panel_edges);
  bp->SetEdgeColor(0.35, 0.35, 0.35);
  bp->SetLineWidth(1.0);
  renderer->AddActor(body);

  wake_mapper->SetScalarModeToUseCellFieldData();
  wake_mapper->SelectColorArray(o.wake == WakeStyle::kVortexLines ? array_names::kCirculation
                                                                   : array_names::kMu);
  wake_mapper->SetColorModeToMapScalars();
  wake_mapper->ScalarVisibilityOn();
  wake_mapper->SetLookupTable(wake_colours);
  wake_mapper->UseLookupTableScalarRangeOn();
  wake->SetMapper(wake_mapper);
  vtkProperty* wp = wake->GetProperty();
  wp->SetRepresentationToWireframe();
  wp->SetLighting(false);
  wp->SetLineWidth(o.width >= 1600 ? 2.0 : 1.0);
  wake->SetVisibility(o.wake != WakeStyle::kHidden);
  renderer->AddActor(wake);

  const auto style_bar = [&](vtkScalarBarActor* bar, double left, const char* title,
                             vtkColorTransferFunction* colours) {
    bar->SetLookupTable(colours);
    bar->SetOrientationToVertical();
    bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    bar->SetPosition(left, kBarBottom);
    bar->SetWidth(kBarWidth);
    bar->SetHeight(kBarHeight);
    bar->SetTitle(title);
    bar->SetNumberOfLabels(5);
    bar->SetLabelFormat("%.3g");
    bar->SetUnconstrainedFontSize(true);
    bar->SetBarRatio(0.3);
    bar->SetMaximumNumberOfColors(256);
    StyleText(bar->GetTitleTextProperty(), font_file, title_size, {0.1, 0.1, 0.1}, true);
    StyleText(bar->GetLabelTextProperty(), font_file, label_size);
    renderer->AddViewProp(bar);
  };
  style_bar(cp_bar, kCpBarLeft, SurfaceArrayOf(o.surface).title, cp_colours);
  cp_bar->SetVisibility(o.scalar_bar);
  style_bar(wake_bar, kWakeBarLeft,
            o.wake == WakeStyle::kVortexLines ? "wake \u0393\n[m\u00b2/s]" : "wake \u03bc\n[m\u00b2/s]",
            wake_colours);
  wake_bar->SetTextPositionToSucceedScalarBar();
  wake_bar->SetVisibility(o.wake != WakeStyle::kHidden && o.wake_scalar_bar);

  caption->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  caption->SetPosition(0.015, 0.975);
  StyleText(caption->GetTextProperty(), font_file, title_size);
  caption->GetTextProperty()->SetVerticalJustificationToTop();
  caption->GetTextProperty()->SetJustificationToLeft();
  caption->SetVisibility(o.caption);
  renderer->AddViewProp(caption);
}

void SceneRenderer::Impl::Frame(const SimulationSnapshot& s, vtkPolyData* surface,
                                vtkPolyData* wake_data) {
  const SceneOptions& o = options;
  const SurfaceArray& quantity = SurfaceArrayOf(o.surface);
  const std::array<double, 2> cp = o.surface_range.automatic
                                       ? DataRange(surface, quantity.array, quantity.centred)
                                       : std::array<double, 2>{o.surface_range.min, o.surface_range.max};
  const BarScale cp_scale = NiceScale(cp[0], cp[1], o.surface_range.automatic);
  surface_range = {cp_scale.lo, cp_scale.hi};
  cp_bar->SetNumberOfLabels(cp_scale.labels);
  FillDiverging(cp_colours, surface_range[0], surface_range[1], kCpLow, kCpMid, kCpHigh);
  body_mapper->SetInputData(surface);

  const bool show_wake = o.wake != WakeStyle::kHidden && wake_data != nullptr &&
                         wake_data->GetNumberOfCells() > 0;
  if (show_wake) {
    const char* name =
        o.wake == WakeStyle::kVortexLines ? array_names::kCirculation : array_names::kMu;
    const std::array<double, 2> r = o.wake_range.automatic
                                        ? DataRange(wake_data, name, true)
                                        : std::array<double, 2>{o.wake_range.min, o.wake_range.max};
    const BarScale scale = NiceScale(r[0], r[1], o.wake_range.automatic);
    wake_bar->SetNumberOfLabels(scale.labels);
    FillDiverging(wake_colours, scale.lo, scale.hi, kWakeLow, kWakeMid, kWakeHigh);
    wake_mapper->SetInputData(wake_data);
  }
  wake->SetVisibility(show_wake);
  wake_bar->SetVisibility(show_wake && o.wake_scalar_bar);

  if (o.caption) {
    char line[512];
    std::snprintf(line, sizeof line, "%s%st = %.6g s   step %d", o.case_name.c_str(),
                  o.case_name.empty() ? "" : "   ", s.time, s.step);
    caption->SetInput(line);
  }

  vtkCamera* camera = renderer->GetActiveCamera();
  if (o.camera) {
    const CameraPose& p = *o.camera;
    camera->ParallelProjectionOff();
    camera->SetPosition(p.position.x(), p.position.y(), p.position.z());
    camera->SetFocalPoint(p.focal_point.x(), p.focal_point.y(), p.focal_point.z());
    camera->SetViewUp(p.view_up.x(), p.view_up.y(), p.view_up.z());
    camera->SetViewAngle(p.view_angle_deg);
    renderer->ResetCameraClippingRange();
    return;
  }

  // Fit: the body, and the wake nodes within wake_frame_lengths body sizes of the body's box.
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
  for (const Vec3& x : s.body_nodes_inertial) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  const double size = (hi - lo).norm();
  const Vec3 margin = Vec3::Constant(o.wake_frame_lengths * size);
  Vec3 direction, up;
  ViewAxes(o.view, &direction, &up);
  const Vec3 right = direction.cross(up).normalized();
  double r0 = std::numeric_limits<double>::max(), r1 = -r0, u0 = r0, u1 = -r0;
  const auto extend = [&](const Vec3& x) {
    r0 = std::min(r0, x.dot(right));
    r1 = std::max(r1, x.dot(right));
    u0 = std::min(u0, x.dot(up));
    u1 = std::max(u1, x.dot(up));
  };
  for (const Vec3& x : s.body_nodes_inertial) extend(x);
  if (show_wake) {
    const Vec3 wlo = lo - margin, whi = hi + margin;
    for (const Vec3& x : s.wake_nodes_inertial)
      if ((x.array() >= wlo.array()).all() && (x.array() <= whi.array()).all()) extend(x);
  }
  // The free part of the picture (normalised, origin bottom-left).
  const double ax0 = (show_wake && o.wake_scalar_bar) ? kWakeBarLeft + kBarWidth + 0.02 : 0.03;
  const double ax1 = o.scalar_bar ? kCpBarLeft - 0.02 : 0.97;
  const double ay0 = 0.04, ay1 = o.caption ? 0.91 : 0.97;
  const double aspect = static_cast<double>(o.width) / o.height;
  const double extent_r = std::max(r1 - r0, 1e-9 * std::max(size, 1.0));
  const double extent_u = std::max(u1 - u0, 1e-9 * std::max(size, 1.0));
  const double scale =
      1.04 * std::max(extent_r / (2.0 * aspect * (ax1 - ax0)), extent_u / (2.0 * (ay1 - ay0)));
  // Centre of the view such that the data's middle lands in the middle of the free part.
  const double cr = 0.5 * (r0 + r1) - (0.5 * (ax0 + ax1) - 0.5) * 2.0 * scale * aspect;
  const double cu = 0.5 * (u0 + u1) - (0.5 * (ay0 + ay1) - 0.5) * 2.0 * scale;
  const Vec3 centre = 0.5 * (lo + hi);
  const Vec3 focal = centre.dot(direction) * direction + cr * right + cu * up;
  const Vec3 eye = focal - (2.0 * size + 1.0) * direction;
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(focal.x(), focal.y(), focal.z());
  camera->SetPosition(eye.x(), eye.y(), eye.z());
  camera->SetViewUp(up.x(), up.y(), up.z());
  camera->SetParallelScale(scale);
  renderer->ResetCameraClippingRange();
}

SceneRenderer::SceneRenderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SceneRenderer::~SceneRenderer() = default;

std::unique_ptr<SceneRenderer> SceneRenderer::Create(SceneOptions options, std::string* error) {
  if (!options.IsValid(error)) return nullptr;
  auto impl = std::make_unique<Impl>();
  impl->context = OffscreenContext::Create(options.width, options.height, error);
  if (impl->context == nullptr) return nullptr;
  impl->font_file = ResolveFontFile(options.font_file);
  impl->options = std::move(options);
  impl->Build();
  return std::unique_ptr<SceneRenderer>(new SceneRenderer(std::move(impl)));
}

bool SceneRenderer::Render(const SimulationSnapshot& snapshot, RgbImage* image,
                           std::string* error) {
  if (snapshot.body_panels.empty() || snapshot.body_nodes_inertial.empty()) {
    if (error) *error = "scene: the snapshot has no body panels";
    return false;
  }
  const SurfaceQuantity q = impl_->options.surface;
  const SurfaceArray& quantity = SurfaceArrayOf(q);
  if ((snapshot.*quantity.values).size() != snapshot.body_panels.size()) {
    if (error)
      *error = std::string("scene: the snapshot has no ") + quantity.array +
               " for every panel, so it cannot be coloured by " + quantity.name + quantity.missing;
    return false;
  }
  vtkSmartPointer<vtkPolyData> surface = BodySurfacePolyData(snapshot);
  vtkSmartPointer<vtkPolyData> wake;
  if (impl_->options.wake == WakeStyle::kPanelEdges) wake = WakePanelPolyData(snapshot);
  if (impl_->options.wake == WakeStyle::kVortexLines) wake = WakeLinePolyData(snapshot);
  impl_->context->MakeCurrent();
  impl_->Frame(snapshot, surface, wake);
  impl_->context->Render();
  return impl_->context->ReadPixels(image, error);
}

bool SceneRenderer::RenderPng(const SimulationSnapshot& snapshot, const std::string& path,
                              std::string* error) {
  RgbImage image;
  return Render(snapshot, &image, error) && WritePng(image, path, error);
}

std::array<double, 2> SceneRenderer::ProjectToPixel(const Vec3& x) const {
  vtkRenderer* r = impl_->renderer;
  r->SetWorldPoint(x.x(), x.y(), x.z(), 1.0);
  r->WorldToDisplay();
  double d[3];
  r->GetDisplayPoint(d);
  return {d[0], impl_->options.height - d[1]};
}

PixelRect SceneRenderer::SurfaceBarRect() const { return impl_->BarRect(kCpBarLeft); }
PixelRect SceneRenderer::WakeBarRect() const { return impl_->BarRect(kWakeBarLeft); }
std::array<double, 2> SceneRenderer::SurfaceRange() const { return impl_->surface_range; }

Rgb SceneRenderer::SurfaceColour(double cp) const {
  double c[3];
  impl_->cp_colours->GetColor(cp, c);
  Rgb out;
  for (int k = 0; k < 3; ++k)
    out[k] = static_cast<std::uint8_t>(std::clamp(std::lround(255.0 * c[k]), 0L, 255L));
  return out;
}

const SceneOptions& SceneRenderer::options() const { return impl_->options; }
std::string SceneRenderer::ContextDescription() { return impl_->context->Description(); }

}  // namespace upanel::render

#include "render/charts.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>
#include <utility>
#include <vector>

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkCommand.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkOpenGLGL2PSExporter.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include "render/atomic_path.h"
#include "render/offscreen_context.h"
#include "render/pdf_compact.h"
#include "render/text_style.h"

namespace upanel::render {

namespace {

// Colour-blind-safe palette (Okabe & Ito), lines by series index; references in black-ish.
constexpr std::array<Rgb, 7> kPalette = {{{0, 114, 178},
                                          {213, 94, 0},
                                          {0, 158, 115},
                                          {204, 121, 167},
                                          {230, 159, 0},
                                          {86, 180, 233},
                                          {120, 120, 120}}};
constexpr std::array<Rgb, 4> kReferencePalette = {{{20, 20, 20}, {150, 30, 30}, {30, 90, 30},
                                                   {90, 60, 150}}};

// Whether the series are cut to the axis ranges before VTK draws them. A picture needs no cut:
// the chart clips its plot area with a GL scissor. GL2PS records primitives before that scissor
// and has no clipping of its own, so a vector file needs the cut, else a curve beyond a fixed
// range (the first-step impulse of a history) runs over the title and the margins.
enum class Clip { kNone, kToAxisRanges };

using Run = std::vector<std::pair<double, double>>;  // points drawn as one connected plot

// The part of the segment p0-p1 inside the box [x] x [y] (Liang-Barsky): the parameters
// 0 <= *t0 <= *t1 <= 1 along it, false when the segment misses the box.
bool ClipSegment(double x0, double y0, double x1, double y1, const AxisRange& x, const AxisRange& y,
                 double* t0, double* t1) {
  const double dx = x1 - x0, dy = y1 - y0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {x0 - x.min, x.max - x0, y0 - y.min, y.max - y0};
  double a = 0.0, b = 1.0;
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;  // parallel to this edge and outside it
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0) {
      a = std::max(a, t);
    } else {
      b = std::min(b, t);
    }
    if (a > b) return false;
  }
  *t0 = a;
  *t1 = b;
  return true;
}

// The series' finite points in order (pairs with a NaN left out, their neighbours joined), as
// one run; with `clip`, only what lies inside the ranges: markers inside them, and lines cut
// where they cross the edges, a new run each time a line comes back in.
std::vector<Run> VisibleRuns(const ChartSeries& s, const AxisRange& x, const AxisRange& y,
                             bool clip) {
  Run finite;
  for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
    if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) finite.emplace_back(s.x[i], s.y[i]);
  if (finite.empty()) return {};
  if (!clip) return {finite};
  const auto inside = [&](const std::pair<double, double>& p) {
    return p.first >= x.min && p.first <= x.max && p.second >= y.min && p.second <= y.max;
  };
  std::vector<Run> runs;
  if (s.style == ChartSeries::Style::kMarkers || finite.size() == 1) {
    Run kept;
    for (const auto& p : finite)
      if (inside(p)) kept.push_back(p);
    if (!kept.empty()) runs.push_back(std::move(kept));
    return runs;
  }
  Run run;
  for (std::size_t i = 1; i < finite.size(); ++i) {
    const auto [x0, y0] = finite[i - 1];
    const auto [x1, y1] = finite[i];
    double t0 = 0.0, t1 = 1.0;
    if (!ClipSegment(x0, y0, x1, y1, x, y, &t0, &t1)) {
      if (!run.empty()) runs.push_back(std::move(run));
      run.clear();
      continue;
    }
    if (t0 > 0.0 && !run.empty()) {  // came back in: a new run
      runs.push_back(std::move(run));
      run.clear();
    }
    if (run.empty()) run.emplace_back(x0 + t0 * (x1 - x0), y0 + t0 * (y1 - y0));
    run.emplace_back(x0 + t1 * (x1 - x0), y0 + t1 * (y1 - y0));
    if (t1 < 1.0) {  // leaves the box
      runs.push_back(std::move(run));
      run.clear();
    }
  }
  if (!run.empty()) runs.push_back(std::move(run));
  return runs;
}

}  // namespace

bool ChartOptions::IsValid(std::string* error) const {
  const auto fail = [&](const std::string& m) {
    if (error) *error = "ChartOptions: " + m;
    return false;
  };
  if (width < 64 || height < 64 || width > 16384 || height > 16384)
    return fail("size must be 64..16384 pixels each way");
  if (x_range && !(x_range->max > x_range->min)) return fail("x range needs max > min");
  if (y_range && !(y_range->max > y_range->min)) return fail("y range needs max > min");
  if (font_size < 0) return fail("font size must be >= 0");
  return true;
}

struct ChartRenderer::Impl {
  std::unique_ptr<OffscreenContext> context;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkContextActor> actor;

  // Sizes the context to the chart, builds the chart and puts it in the actor's scene (the
  // caller draws it and then empties the scene). Null with a message for invalid options or no
  // finite data.
  vtkSmartPointer<vtkChartXY> Compose(const ChartSpec& spec, Clip clip, std::string* error);
};

ChartRenderer::ChartRenderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ChartRenderer::~ChartRenderer() = default;

std::unique_ptr<ChartRenderer> ChartRenderer::Create(std::string* error) {
  auto impl = std::make_unique<Impl>();
  impl->context = OffscreenContext::Create(1000, 700, error);
  if (impl->context == nullptr) return nullptr;
  impl->renderer->SetBackground(1.0, 1.0, 1.0);
  impl->renderer->AddActor(impl->actor);
  impl->context->window()->AddRenderer(impl->renderer);
  return std::unique_ptr<ChartRenderer>(new ChartRenderer(std::move(impl)));
}

vtkSmartPointer<vtkChartXY> ChartRenderer::Impl::Compose(const ChartSpec& spec, Clip clip,
                                                         std::string* error) {
  const ChartOptions& o = spec.options;
  if (!o.IsValid(error)) return nullptr;
  if ((context->width() != o.width || context->height() != o.height) &&
      !context->Resize(o.width, o.height, error))
    return nullptr;

  const std::string font = ResolveFontFile(o.font_file);
  const int size = o.font_size > 0 ? o.font_size
                                   : std::max(10, static_cast<int>(std::lround(0.024 * o.height)));
  auto chart = vtkSmartPointer<vtkChartXY>::New();
  chart->SetTitle(o.title);
  StyleText(chart->GetTitleProperties(), font, size + 3, {0.05, 0.05, 0.05}, true);
  chart->SetShowLegend(o.legend);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  StyleText(chart->GetLegend()->GetLabelProperties(), font, size);

  // Automatic ranges: the data's, padded by 3 % each side so that no marker sits on an axis.
  int points = 0;
  double bounds[4] = {INFINITY, -INFINITY, INFINITY, -INFINITY};
  for (const ChartSeries& s : spec.series) {
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      ++points;
      bounds[0] = std::min(bounds[0], s.x[i]);
      bounds[1] = std::max(bounds[1], s.x[i]);
      bounds[2] = std::min(bounds[2], s.y[i]);
      bounds[3] = std::max(bounds[3], s.y[i]);
    }
  }
  if (points == 0) {
    if (error) *error = "chart '" + o.title + "': no finite data points";
    return nullptr;
  }
  const auto padded = [](double lo, double hi) {
    const double pad = hi > lo ? 0.03 * (hi - lo) : std::max(0.05 * std::abs(lo), 0.05);
    return AxisRange{lo - pad, hi + pad};
  };
  const AxisRange x_range = o.x_range ? *o.x_range : padded(bounds[0], bounds[1]);
  const AxisRange y_range = o.y_range ? *o.y_range : padded(bounds[2], bounds[3]);

  int line_index = 0, reference_index = 0;
  for (const ChartSeries& s : spec.series) {
    const bool markers_only = s.style == ChartSeries::Style::kMarkers;
    const Rgb c =
        s.colour ? *s.colour
                 : (markers_only ? kReferencePalette[reference_index++ % kReferencePalette.size()]
                                 : kPalette[line_index++ % kPalette.size()]);
    // One plot per visible run; the first one carries the legend entry. With clipping, a line
    // with markers draws its markers as a plot of their own, so that none lands where the line
    // leaves the plot area.
    std::vector<Run> runs = VisibleRuns(s, x_range, y_range, clip == Clip::kToAxisRanges);
    const bool separate_markers =
        clip == Clip::kToAxisRanges && s.style == ChartSeries::Style::kLineAndMarkers;
    if (separate_markers) {
      ChartSeries markers = s;
      markers.style = ChartSeries::Style::kMarkers;
      std::vector<Run> inside = VisibleRuns(markers, x_range, y_range, true);
      if (!inside.empty()) runs.push_back(std::move(inside.front()));
    }
    // A series cut away entirely keeps its legend entry, as in the picture: an empty plot.
    if (runs.empty()) runs.emplace_back();
    bool legend_given = false;
    for (std::size_t r = 0; r < runs.size(); ++r) {
      const bool marker_run = markers_only || (separate_markers && r + 1 == runs.size());
      vtkNew<vtkDoubleArray> x, y;
      x->SetName("x");
      y->SetName(s.label.empty() ? "y" : s.label.c_str());
      for (const auto& [px, py] : runs[r]) {
        x->InsertNextValue(px);
        y->InsertNextValue(py);
      }
      vtkNew<vtkTable> table;
      table->AddColumn(x);
      table->AddColumn(y);
      vtkPlot* plot = chart->AddPlot(marker_run ? vtkChart::POINTS : vtkChart::LINE);
      plot->SetInputData(table, 0, 1);
      plot->SetColor(c[0], c[1], c[2], 255);
      plot->SetWidth(static_cast<float>(s.width));
      plot->SetLabel(s.label);
      plot->SetLegendVisibility(!s.label.empty() && !legend_given);
      legend_given = true;
      if (auto* p = vtkPlotPoints::SafeDownCast(plot)) {
        const bool markers =
            marker_run || (s.style == ChartSeries::Style::kLineAndMarkers && !separate_markers);
        p->SetMarkerStyle(markers ? vtkPlotPoints::CIRCLE : vtkPlotPoints::NONE);
        p->SetMarkerSize(static_cast<float>(s.marker_size));
      }
    }
  }

  const auto style_axis = [&](vtkAxis* axis, const std::string& title, const AxisRange& range) {
    axis->SetTitle(title);
    StyleText(axis->GetTitleProperties(), font, size + 1);
    StyleText(axis->GetLabelProperties(), font, size);
    axis->SetGridVisible(o.grid);
    axis->GetGridPen()->SetColor(220, 220, 220, 255);
    axis->SetBehavior(vtkAxis::FIXED);
    axis->SetRange(range.min, range.max);
  };
  style_axis(chart->GetAxis(vtkAxis::BOTTOM), o.x_title, x_range);
  style_axis(chart->GetAxis(vtkAxis::LEFT), o.y_title, y_range);

  actor->GetScene()->ClearItems();
  actor->GetScene()->AddItem(chart);
  return chart;
}

bool ChartRenderer::Render(const ChartSpec& spec, RgbImage* image, ChartLayout* layout,
                           std::string* error) {
  Impl& m = *impl_;
  const vtkSmartPointer<vtkChartXY> chart = m.Compose(spec, Clip::kNone, error);
  if (chart == nullptr) return false;
  const ChartOptions& o = spec.options;
  m.context->Render();
  const bool ok = m.context->ReadPixels(image, error);
  if (ok && layout != nullptr) {
    vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
    vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
    const float* b1 = bottom->GetPoint1();
    const float* b2 = bottom->GetPoint2();
    const float* l2 = left->GetPoint2();
    layout->left = b1[0];
    layout->right = b2[0];
    layout->bottom = o.height - b1[1];
    layout->top = o.height - l2[1];
    layout->x_min = bottom->GetMinimum();
    layout->x_max = bottom->GetMaximum();
    layout->y_min = left->GetMinimum();
    layout->y_max = left->GetMaximum();
  }
  m.actor->GetScene()->ClearItems();
  return ok;
}

bool ChartRenderer::RenderPng(const ChartSpec& spec, const std::string& path, ChartLayout* layout,
                              std::string* error) {
  RgbImage image;
  return Render(spec, &image, layout, error) && WritePng(image, path, error);
}

bool WriteChartPng(const ChartSpec& spec, const std::string& path, ChartLayout* layout,
                   std::string* error) {
  auto renderer = ChartRenderer::Create(error);
  return renderer != nullptr && renderer->RenderPng(spec, path, layout, error);
}

bool ParseVectorFormat(const std::string& name, VectorFormat* format) {
  if (name == "pdf") {
    *format = VectorFormat::kPdf;
  } else if (name == "svg") {
    *format = VectorFormat::kSvg;
  } else {
    return false;
  }
  return true;
}

const char* VectorFormatExtension(VectorFormat format) {
  // GL2PS names its file with the same extensions (vtkGL2PSExporter::GetFileExtension).
  return format == VectorFormat::kPdf ? "pdf" : "svg";
}

namespace {

// The messages a VTK object reports (ErrorEvent, WarningEvent), kept for the caller instead of
// going to VTK's output window: an observer on the event stops VTK from printing it. Errors fail
// the export; warnings are not passed on (none is expected with the settings used here).
class VtkMessages : public vtkCommand {
 public:
  static VtkMessages* New() { return new VtkMessages; }
  void Execute(vtkObject*, unsigned long event, void* data) override {
    std::string text = data != nullptr ? static_cast<const char*>(data) : "";
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    (event == vtkCommand::ErrorEvent ? errors : warnings).push_back(std::move(text));
  }
  std::vector<std::string> errors, warnings;
};

// gl2ps 1.4.2 copies every label into the file byte for byte, unescaped. In a PDF it becomes a
// string "(...) Tj" shown in base-14 Helvetica with MacRomanEncoding, so a backslash or an
// unbalanced parenthesis breaks the page, and UTF-8 shows as other glyphs. VTK lays the chart
// out by measuring the very string gl2ps later writes, so the text is made safe before the chart
// is built: printable ASCII, with the letters upanel's titles use spelled out ("α [deg]" ->
// "alpha [deg]", "m²/s" -> "m^2/s"), other characters as '?', and ( ) \ escaped (each escape
// makes the measured string a backslash wider than the shown one: a centred label sits a few
// tenths of a character off centre).
std::string PdfText(const std::string& utf8) {
  static const std::map<char32_t, const char*> spelled = {
      {U'\u03b1', "alpha"},   {U'\u03b2', "beta"},  {U'\u03b3', "gamma"},  {U'\u03b4', "delta"},
      {U'\u03b5', "epsilon"}, {U'\u03b7', "eta"},   {U'\u03b8', "theta"},  {U'\u03bb', "lambda"},
      {U'\u03bc', "mu"},      {U'\u03bd', "nu"},    {U'\u03be', "xi"},     {U'\u03c0', "pi"},
      {U'\u03c1', "rho"},     {U'\u03c3', "sigma"}, {U'\u03c4', "tau"},    {U'\u03c6', "phi"},
      {U'\u03c7', "chi"},     {U'\u03c8', "psi"},   {U'\u03c9', "omega"},  {U'\u0393', "Gamma"},
      {U'\u0394', "Delta"},   {U'\u0398', "Theta"}, {U'\u039b', "Lambda"}, {U'\u03a0', "Pi"},
      {U'\u03a3', "Sigma"},   {U'\u03a6', "Phi"},   {U'\u03a8', "Psi"},    {U'\u03a9', "Omega"},
      {U'\u00b2', "^2"},      {U'\u00b3', "^3"},    {U'\u00b0', " deg"},   {U'\u00b5', "u"},
      {U'\u00b1', "+/-"},     {U'\u00d7', "x"},     {U'\u00b7', "*"},      {U'\u2212', "-"},
      {U'\u2013', "-"},       {U'\u2014', "--"},    {U'\u2264', "<="},     {U'\u2265', ">="},
      {U'\u2018', "'"},       {U'\u2019', "'"},     {U'\u201c', "\""},     {U'\u201d', "\""},
      {U'\u00a0', " "},       {U'\u221e', "inf"}};
  std::string out;
  for (std::size_t i = 0; i < utf8.size();) {
    const unsigned char lead = static_cast<unsigned char>(utf8[i]);
    const int length = lead < 0x80           ? 1
                       : (lead >> 5) == 0x6  ? 2
                       : (lead >> 4) == 0xe  ? 3
                       : (lead >> 3) == 0x1e ? 4
                                             : 1;
    char32_t code = length == 1 ? lead : lead & (0x7f >> length);
    for (int k = 1; k < length && i + k < utf8.size(); ++k)
      code = (code << 6) | (static_cast<unsigned char>(utf8[i + k]) & 0x3f);
    i += length;
    if (code == '(' || code == ')' || code == '\\') {
      out += '\\';
      out += static_cast<char>(code);
    } else if (code >= 0x20 && code < 0x7f) {
      out += static_cast<char>(code);
    } else if (code < 0x20) {
      out += ' ';
    } else {
      const auto it = spelled.find(code);
      out += it != spelled.end() ? it->second : "?";
    }
  }
  return out;
}

// In an SVG, gl2ps writes each label as one line "<text ATTRIBUTES>LABEL</text>" (and the title
// as "<title>TITLE</title>"), again unescaped: a '&' or '<' in a label ("Katz & Maskew") makes
// the file unreadable XML. SVG is UTF-8, so only the markup characters are escaped, in place.
// An '&' that already starts an entity is kept, in case a later gl2ps escapes for itself.
std::string XmlText(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '<') {
      out += "&lt;";
    } else if (c == '>') {
      out += "&gt;";
    } else if (c == '&') {
      const std::size_t end = text.find(';', i);
      const std::string entity = end == std::string::npos ? "" : text.substr(i, end - i + 1);
      bool numeric = entity.size() > 3 && entity[1] == '#';
      for (std::size_t k = 2; numeric && k + 1 < entity.size(); ++k)
        numeric =
            std::isxdigit(static_cast<unsigned char>(entity[k])) || (k == 2 && entity[k] == 'x');
      const bool known = numeric || entity == "&amp;" || entity == "&lt;" || entity == "&gt;" ||
                         entity == "&quot;" || entity == "&apos;";
      out += known ? "&" : "&amp;";
    } else {
      out += c;
    }
  }
  return out;
}

// gl2ps's SVG with its labels escaped and, below the first group of the drawing, the chart's
// white background as a rectangle (the PDF has it as an image, see charts.h; this gl2ps
// leaves it out of an SVG).
std::string FinishSvg(const std::string& svg, int width, int height) {
  std::string out;
  out.reserve(svg.size() + svg.size() / 16);
  bool background = false;
  std::size_t begin = 0;
  while (begin < svg.size()) {
    std::size_t end = svg.find('\n', begin);
    end = end == std::string::npos ? svg.size() : end + 1;
    const std::string line = svg.substr(begin, end - begin);
    begin = end;
    if (!background && line.rfind("<g>", 0) == 0) {
      out += "<rect x=\"0\" y=\"0\" width=\"" + std::to_string(width) + "\" height=\"" +
             std::to_string(height) + "\" fill=\"#ffffff\"/>\n";
      background = true;
    }
    std::size_t open = std::string::npos, close = std::string::npos;
    if (line.rfind("<text ", 0) == 0) {
      open = line.find('>');
      close = line.rfind("</text>");
    } else if (line.rfind("<title>", 0) == 0) {
      open = 6;
      close = line.rfind("</title>");
    }
    if (open == std::string::npos || close == std::string::npos || close <= open) {
      out += line;
      continue;
    }
    out += line.substr(0, open + 1);
    out += XmlText(line.substr(open + 1, close - open - 1));
    out += line.substr(close);
  }
  return out;
}

}  // namespace

bool ChartRenderer::RenderVector(const ChartSpec& spec, const std::string& path,
                                 VectorFormat format, std::string* error) {
  Impl& m = *impl_;
  ChartSpec pdf_spec;
  if (format == VectorFormat::kPdf) {
    pdf_spec = spec;
    ChartOptions& o = pdf_spec.options;
    o.title = PdfText(o.title);
    o.x_title = PdfText(o.x_title);
    o.y_title = PdfText(o.y_title);
    for (ChartSeries& series : pdf_spec.series) series.label = PdfText(series.label);
  }
  const ChartSpec& drawn = format == VectorFormat::kPdf ? pdf_spec : spec;
  const vtkSmartPointer<vtkChartXY> chart = m.Compose(drawn, Clip::kToAxisRanges, error);
  if (chart == nullptr) return false;
  // The scene holds the chart until the export is done, whichever way this returns.
  struct EmptyScene {
    vtkContextScene* scene;
    ~EmptyScene() { scene->ClearItems(); }
  } empty_scene{m.actor->GetScene()};

  // GL2PS names the file itself, PREFIX.EXT. The prefix is the AtomicPath's temporary name; the
  // file it makes is moved onto that name once complete, and then committed.
  AtomicPath target(path);
  const std::string exported = target.temporary() + "." + VectorFormatExtension(format);
  struct RemoveExported {
    const std::string& file;
    ~RemoveExported() {
      std::error_code ec;
      std::filesystem::remove(file, ec);
    }
  } remove_exported{exported};

  vtkNew<vtkOpenGLGL2PSExporter> exporter;
  vtkNew<VtkMessages> messages;
  exporter->AddObserver(vtkCommand::ErrorEvent, messages);
  exporter->AddObserver(vtkCommand::WarningEvent, messages);
  exporter->SetRenderWindow(m.context->window());
  exporter->SetFilePrefix(target.temporary().c_str());
  exporter->SetFileFormat(format == VectorFormat::kPdf ? vtkGL2PSExporter::PDF_FILE
                                                       : vtkGL2PSExporter::SVG_FILE);
  // The document title (PDF /Title, SVG <title>), escaped as the labels are.
  exporter->SetTitle(drawn.options.title.empty() ? "upanel chart" : drawn.options.title.c_str());
  exporter->SetText(true);
  exporter->SetTextAsPath(false);  // labels as text a reader can select and search
  // PDF streams deflated: the background image the exporter always paints (see charts.h) is
  // 2.1 MB of white samples plain and a few kB deflated. SVG stays plain (compressed, gl2ps
  // would write .svgz).
  exporter->SetCompress(format == VectorFormat::kPdf);
  exporter->SetSortToOff();        // a flat chart: keep the order it is painted in
  exporter->SetSilent(true);       // gl2ps would print its own messages on stderr
  // The exporter renders the window itself (a background pass, then the capture); the context
  // is made current first, as OffscreenContext::Render does.
  m.context->MakeCurrent();
  exporter->Write();

  if (!messages->errors.empty()) {
    if (error) *error = path + ": GL2PS export failed: " + messages->errors.front();
    return false;
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(exported, ec) ||
      std::filesystem::file_size(exported, ec) == 0 || ec) {
    if (error) *error = path + ": GL2PS export wrote nothing";
    return false;
  }
  if (format == VectorFormat::kSvg) {
    std::ifstream in(exported, std::ios::binary);
    std::ostringstream svg;
    svg << in.rdbuf();
    std::ofstream out(target.temporary(), std::ios::binary | std::ios::trunc);
    out << FinishSvg(svg.str(), spec.options.width, spec.options.height);
    out.flush();
    if (!in || !out) {
      if (error) *error = "cannot write " + target.temporary();
      return false;
    }
  } else {
    std::ifstream in(exported, std::ios::binary);
    std::ostringstream pdf;
    pdf << in.rdbuf();
    std::ofstream out(target.temporary(), std::ios::binary | std::ios::trunc);
    out << CompactPdf(pdf.str());
    out.flush();
    if (!in || !out) {
      if (error) *error = "cannot write " + target.temporary();
      return false;
    }
  }
  return target.Commit(error);
}

namespace {

// The reference column of -Cp, as rotor experiments tabulate it.
constexpr const char* kMinusCpColumn = "minus_Cp";

// The first comment line "label: ..." of a reference table, else its file's stem.
std::string ReferenceLabel(const CsvTable& table) {
  for (const std::string& c : table.comments()) {
    if (c.rfind("label:", 0) == 0) {
      const auto b = c.find_first_not_of(' ', 6);
      if (b != std::string::npos) return c.substr(b);
      break;
    }
  }
  return std::filesystem::path(table.source()).stem().string();
}

}  // namespace

bool ReadReferenceCurve(const std::string& path, const std::string& x_column,
                        const std::string& y_column, ReferenceCurve* curve, std::string* error) {
  CsvTable table;
  try {
    table = CsvTable::Read(path);
  } catch (const CsvError& e) {
    if (error) *error = e.what();
    return false;
  }
  if (!table.Has(x_column) || !table.Has(y_column)) {
    if (error) *error = path + ": needs columns " + x_column + " and " + y_column;
    return false;
  }
  curve->x = table.Numbers(x_column);
  curve->y = table.Numbers(y_column);
  curve->label = ReferenceLabel(table);
  return true;
}

std::vector<ReferenceCurve> RadialStationReferences(const CsvTable& table, double r_over_R) {
  std::vector<ReferenceCurve> out;
  const std::string station = columns::kROverR.name, surface = columns::kSurface.name,
                    x = columns::kXOverC.name, y = kMinusCpColumn;
  if (!table.Has(station) || !table.Has(surface) || !table.Has(x) || !table.Has(y)) return out;
  const std::vector<double> r = table.Numbers(station), xs = table.Numbers(x), ys = table.Numbers(y);
  for (const std::string& side : table.Distinct(surface)) {
    ReferenceCurve c;
    c.label = ReferenceLabel(table) + ", " + side;
    for (int i = 0; i < table.rows(); ++i) {
      if (std::abs(r[i] - r_over_R) > 1e-6 || table.Text(i, table.Find(surface)) != side) continue;
      c.x.push_back(xs[i]);
      c.y.push_back(ys[i]);
    }
    if (!c.x.empty()) out.push_back(std::move(c));
  }
  return out;
}

namespace {

// A column name without its unit suffix, '_' read as a space: "psi_rate_deg_s" -> "psi rate",
// and the unit the suffix names ("deg/s"), or "" when it names none.
std::pair<std::string, std::string> SplitUnitSuffix(const std::string& column) {
  // Longest first, so that "_deg_s" is not read as "_s".
  static const std::vector<std::pair<std::string, std::string>> units = {
      {"_deg_s", "deg/s"}, {"_m2_s", "m\u00b2/s"}, {"_m_s", "m/s"}, {"_deg", "deg"},
      {"_rad", "rad"},     {"_m", "m"},             {"_s", "s"}};
  std::string name = column, unit;
  for (const auto& [suffix, u] : units) {
    if (name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      name.resize(name.size() - suffix.size());
      unit = u;
      break;
    }
  }
  std::replace(name.begin(), name.end(), '_', ' ');
  return {name, unit};
}

}  // namespace

std::string ColumnTitle(const std::string& column) {
  // Labels where the column name is not readable as it stands; the units are the schema's.
  using namespace columns;
  static const std::map<std::string, std::string> labels = {
      {kVtOverC.name, "V t / c"},
      {kTime.name, "t"},
      {kAlpha.name, "\u03b1"},
      {kBeta.name, "\u03b2"},
      {kTheta.name, "\u03b8"},
      {kPhi.name, "\u03c6"},
      {kPsi.name, "\u03c8"},
      {kCLWind.name, "CL, wind axes"},
      {kCDWind.name, "CD, wind axes"},
      {kCYWind.name, "CY, wind axes"},
      {kClRoll.name, "Cl, roll (right wing down +)"},
      {kCmPitch.name, "Cm, pitch (nose up +)"},
      {kCnYaw.name, "Cn, yaw (nose right +)"},
      {kCm.name, "Cm (nose up +)"},
      {kSectionCl.name, "section cl"},
      {kSectionCd.name, "section cd"},
      {kSectionCm.name, "section cm about c/4"},
      {kSectionClRef.name, "section lift on V_ref, L' / (q_ref c)"},
      {kXOverC.name, "x / c"},
      {kROverR.name, "r / R"},
      {kCpLocal.name, "Cp on the local speed"},
      {kCp.name, "Cp"},
      {kHeave.name, "heave"},
  };
  const auto [readable, suffix_unit] = SplitUnitSuffix(column);
  const OutputColumn* known = FindOutputColumn(column);
  if (known == nullptr || *known->unit == '\0') {
    return suffix_unit.empty() ? readable : readable + " [" + suffix_unit + "]";
  }
  const auto it = labels.find(column);
  return (it != labels.end() ? it->second : readable) + " [" + known->unit + "]";
}

namespace {

void AddReferences(const std::vector<ReferenceCurve>& references, ChartSpec* spec) {
  for (const ReferenceCurve& r : references) {
    ChartSeries s;
    s.label = r.label;
    s.x = r.x;
    s.y = r.y;
    s.style = ChartSeries::Style::kMarkers;
    spec->series.push_back(std::move(s));
  }
}

// The rows of the table's last step (tables that hold several steps, e.g. sections_history).
CsvTable LastStep(const CsvTable& table) {
  const std::string step = columns::kStep.name;
  if (!table.Has(step) || table.rows() == 0) return table;
  return table.Where(step, table.Text(table.rows() - 1, table.Find(step)));
}

}  // namespace

ChartSpec HistoryChart(const CsvTable& history, const std::string& x_column,
                       const std::vector<std::string>& y_columns,
                       const std::vector<ReferenceCurve>& references) {
  ChartSpec spec;
  spec.options.x_title = ColumnTitle(x_column);
  spec.options.y_title = y_columns.size() == 1 ? ColumnTitle(y_columns[0]) : "[-]";
  spec.options.title = (y_columns.size() == 1 ? y_columns[0] : std::string("coefficients")) +
                       " against " + x_column;
  for (const std::string& y : y_columns) {
    ChartSeries s;
    s.label = y + " (upanel)";
    s.x = history.Numbers(x_column);
    s.y = history.Numbers(y);
    spec.series.push_back(std::move(s));
  }
  AddReferences(references, &spec);
  return spec;
}

ChartSpec SweepChart(const CsvTable& sweep, const std::string& x_column, const std::string& y_column,
                     const std::string& group_column, const std::vector<ReferenceCurve>& references) {
  ChartSpec spec;
  spec.options.x_title = ColumnTitle(x_column);
  spec.options.y_title = ColumnTitle(y_column);
  spec.options.title = y_column + " against " + x_column;
  const CsvTable done = sweep.Where("status", "completed");
  const std::vector<std::string> groups =
      group_column.empty() ? std::vector<std::string>{""} : done.Distinct(group_column);
  for (const std::string& g : groups) {
    const CsvTable rows = group_column.empty() ? done : done.Where(group_column, g);
    const std::vector<double> x = rows.Numbers(x_column), y = rows.Numbers(y_column);
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (std::isfinite(x[i])) order.push_back(i);
    }
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
    ChartSeries s;
    s.label = group_column.empty() ? y_column + " (upanel sweep)" : group_column + " = " + g;
    s.style = ChartSeries::Style::kLineAndMarkers;
    for (std::size_t i : order) {
      s.x.push_back(x[i]);
      s.y.push_back(y[i]);
    }
    if (s.x.size() < 2) s.style = ChartSeries::Style::kMarkers;  // a line needs two points
    spec.series.push_back(std::move(s));
  }
  AddReferences(references, &spec);
  return spec;
}

ChartSpec HysteresisChart(const CsvTable& history, const std::string& coefficient,
                          const std::vector<ReferenceCurve>& references, double from_time,
                          const std::string& alpha_column) {
  ChartSpec spec;
  spec.options.x_title = ColumnTitle(alpha_column);
  spec.options.y_title = ColumnTitle(coefficient);
  spec.options.title = coefficient + " hysteresis loop";
  const std::vector<double> t = history.Numbers(columns::kTime.name);
  const std::vector<double> a = history.Numbers(alpha_column);
  const std::vector<double> c = history.Numbers(coefficient);
  ChartSeries s;
  s.label = coefficient + " (upanel)";
  for (std::size_t i = 0; i < std::min(a.size(), c.size()); ++i) {
    if (!t.empty() && t[i] < from_time) continue;
    s.x.push_back(a[i]);
    s.y.push_back(c[i]);
  }
  spec.series.push_back(std::move(s));
  AddReferences(references, &spec);
  return spec;
}

ChartSpec SpanwiseLoadingChart(const CsvTable& sections, const std::string& quantity,
                               const std::vector<ReferenceCurve>& references,
                               const std::string& x_column) {
  using namespace columns;
  ChartSpec spec;
  spec.options.x_title = ColumnTitle(x_column);
  spec.options.y_title = ColumnTitle(quantity);
  const CsvTable last = LastStep(sections);
  spec.options.title = "spanwise loading";
  if (last.Has(kTime.name) && last.rows() > 0)
    spec.options.title += " at t = " + last.Text(0, last.Find(kTime.name)) + " s";
  const std::vector<std::string> components =
      last.Has(kComponent.name) ? last.Distinct(kComponent.name) : std::vector<std::string>{""};
  for (const std::string& comp : components) {
    const CsvTable part = comp.empty() ? last : last.Where(kComponent.name, comp);
    ChartSeries s;
    s.label = quantity + (comp.empty() ? "" : ", component " + comp) + " (upanel)";
    s.x = part.Numbers(x_column);
    s.y = part.Numbers(quantity);
    if (std::none_of(s.x.begin(), s.x.end(), [](double v) { return std::isfinite(v); })) continue;
    s.style = ChartSeries::Style::kLineAndMarkers;
    s.marker_size = 6.0;
    spec.series.push_back(std::move(s));
  }
  AddReferences(references, &spec);
  return spec;
}

namespace {

// The value of `column` (as written) nearest to `value`, the station a chart was asked for; empty
// when the table has none.
std::string NearestValue(const CsvTable& table, const std::string& column, double value) {
  std::string nearest;
  double best = std::numeric_limits<double>::infinity();
  for (const std::string& v : table.Distinct(column)) {
    const double d = std::abs(std::strtod(v.c_str(), nullptr) - value);
    if (d < best) {
      best = d;
      nearest = v;
    }
  }
  return nearest;
}

}  // namespace

namespace {

// upanel's own -Cp as a line with markers.
ChartSeries MinusCpLine(const std::string& label, std::vector<double> x, const std::vector<double>& cp) {
  ChartSeries s;
  s.label = label;
  s.x = std::move(x);
  for (double v : cp) s.y.push_back(-v);
  s.style = ChartSeries::Style::kLineAndMarkers;
  s.marker_size = 6.0;
  return s;
}

}  // namespace

ChartSpec ChordwiseCpChart(const CsvTable& chordwise, double station_m,
                           const std::vector<ReferenceCurve>& references) {
  using namespace columns;
  ChartSpec spec;
  spec.options.x_title = ColumnTitle(kXOverC.name);
  spec.options.y_title = "\u2212Cp [-]";
  const CsvTable last = LastStep(chordwise);
  const std::string station = NearestValue(last, kStation.name, station_m);
  const CsvTable at = station.empty() ? last : last.Where(kStation.name, station);
  spec.options.title = "chordwise pressure at station " + (station.empty() ? "?" : station) + " m";
  for (const char* surface : {"upper", "lower"}) {
    const CsvTable side = at.Where(kSurface.name, surface);
    spec.series.push_back(MinusCpLine(std::string(surface) + " surface (upanel)",
                                      side.Numbers(kXOverC.name), side.Numbers(kCp.name)));
  }
  for (const ReferenceCurve& r : references) {
    ChartSeries s;
    s.label = r.label;
    s.x = r.x;
    for (double cp : r.y) s.y.push_back(-cp);  // references give Cp
    s.style = ChartSeries::Style::kMarkers;
    spec.series.push_back(std::move(s));
  }
  return spec;
}

ChartSpec SpanwiseCpChart(const CsvTable& spanwise, double x_station_m,
                          const std::vector<ReferenceCurve>& references) {
  using namespace columns;
  ChartSpec spec;
  spec.options.x_title = "y / s(x), span station over the local semispan [-]";
  spec.options.y_title = "\u2212Cp [-]";
  const CsvTable last = LastStep(spanwise);
  const std::string station = NearestValue(last, kXStation.name, x_station_m);
  const CsvTable at = station.empty() ? last : last.Where(kXStation.name, station);
  spec.options.title = "spanwise pressure at body x " + (station.empty() ? "?" : station) + " m";
  const std::vector<std::string> components = at.Distinct(kComponent.name);
  for (const std::string& component : components) {
    const CsvTable part = at.Where(kComponent.name, component);
    for (const char* surface : {"upper", "lower"}) {
      const CsvTable side = part.Where(kSurface.name, surface);
      if (side.rows() == 0) continue;
      spec.series.push_back(MinusCpLine(
          (components.size() > 1 ? component + ", " : std::string()) + surface + " surface (upanel)",
          side.Numbers(kEtaLocal.name), side.Numbers(kCp.name)));
    }
  }
  AddReferences(references, &spec);
  // The leading edges at -1 and 1; headroom over the suction peaks for the legend.
  spec.options.x_range = AxisRange{-1.0, 1.0};
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const ChartSeries& s : spec.series) {
    for (double y : s.y) {
      if (!std::isfinite(y)) continue;
      lo = std::min(lo, y);
      hi = std::max(hi, y);
    }
  }
  if (lo < hi) spec.options.y_range = AxisRange{lo - 0.05 * (hi - lo), hi + 0.4 * (hi - lo)};
  return spec;
}

std::vector<ReferenceCurve> SpanwiseReferences(const CsvTable& table, double x_station_m) {
  using namespace columns;
  std::vector<ReferenceCurve> out;
  for (const char* c : {kXStation.name, kComponent.name, kSurface.name, kEtaLocal.name, kCp.name})
    if (!table.Has(c)) return out;
  std::string label = ReferenceLabel(table);
  bool labelled = false;
  for (const std::string& c : table.comments()) labelled = labelled || c.rfind("label:", 0) == 0;
  if (!labelled && !table.comments().empty()) {
    const std::string& title = table.comments().front();
    const size_t a = title.find("case '");
    const size_t b = a == std::string::npos ? a : title.find('\'', a + 6);
    if (b != std::string::npos) label = title.substr(a + 6, b - a - 6);
  }
  const CsvTable last = LastStep(table);
  const std::vector<double> x = last.Numbers(kXStation.name), eta = last.Numbers(kEtaLocal.name),
                            cp = last.Numbers(kCp.name);
  const int component = last.Find(kComponent.name), surface = last.Find(kSurface.name);
  const std::vector<std::string> components = last.Distinct(kComponent.name);
  for (const std::string& comp : components) {
    for (const char* side : {"upper", "lower"}) {
      ReferenceCurve c;
      c.label = label + (components.size() > 1 ? ", " + comp : std::string()) + ", " + side;
      for (int i = 0; i < last.rows(); ++i) {
        if (std::abs(x[i] - x_station_m) > 1e-6 || last.Text(i, component) != comp ||
            last.Text(i, surface) != side)
          continue;
        c.x.push_back(eta[i]);
        c.y.push_back(-cp[i]);
      }
      if (!c.x.empty()) out.push_back(std::move(c));
    }
  }
  return out;
}

ChartSpec RotorChordwiseCpChart(const CsvTable& rotor_chordwise, double r_over_R,
                                const std::vector<ReferenceCurve>& references) {
  using namespace columns;
  ChartSpec spec;
  spec.options.x_title = ColumnTitle(kXOverC.name);
  spec.options.y_title = "\u2212Cp on the local speed \u03a9r [-]";
  const CsvTable last = LastStep(rotor_chordwise);
  const std::string station = NearestValue(last, kROverR.name, r_over_R);
  const CsvTable at = station.empty() ? last : last.Where(kROverR.name, station);
  spec.options.title = "chordwise pressure at r/R " + (station.empty() ? "?" : station);
  for (const std::string& blade : at.Distinct(kComponent.name)) {
    const CsvTable part = at.Where(kComponent.name, blade);
    for (const char* surface : {"upper", "lower", "sheet"}) {
      const CsvTable side = part.Where(kSurface.name, surface);
      if (side.rows() == 0) continue;
      spec.series.push_back(MinusCpLine(blade + ", " + surface + " (upanel)",
                                        side.Numbers(kXOverC.name), side.Numbers(kCpLocal.name)));
    }
  }
  AddReferences(references, &spec);
  return spec;
}

}  // namespace upanel::render

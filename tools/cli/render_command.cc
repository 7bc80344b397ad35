#include "tools/cli/render_command.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <cstdlib>
#include <map>
#include <fstream>
#include <optional>
#include <set>
#include <stdexcept>
#include <system_error>

#include "render/chart_inset.h"
#include "render/charts.h"
#include "render/field_chart.h"
#include "render/gallery_index.h"
#include "render/image_sequence.h"
#include "render/vtk_export.h"
#include "solver/case_io/case_file.h"
#include "solver/case_io/csv_table.h"
#include "solver/case_io/field_writer.h"
#include "solver/case_io/output_schema.h"
#include "solver/case_io/sweep_table.h"

namespace upanel {

namespace fs = std::filesystem;
namespace schema = columns;

namespace {

constexpr const char* kVtkFolder = "vtk";
constexpr const char* kSeriesName = "run";
constexpr const char* kFramesFolder = "frames";
constexpr const char* kMovieName = "frames.mp4";  // beside the frames folder

bool ParseRange(const std::string& text, double* lo, double* hi) {
  char extra = 0;
  return std::sscanf(text.c_str(), "%lf,%lf%c", lo, hi, &extra) == 2 && *hi > *lo;
}

// A run folder's case.yaml, read by the solver's case loader like any case file: nullopt for a
// folder without one (a bare history, a folder of fit tables); a case it refuses throws
// CaseError with the loader's FILE:LINE:COLUMN message.
std::optional<Case> LoadRunCase(const fs::path& dir) {
  const fs::path file = dir / output_files::kCase;
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return std::nullopt;
  return LoadCase(file.string());
}

// The case's name; the folder's for a folder without a case.
std::string CaseName(const std::optional<Case>& c, const fs::path& dir) {
  return c ? c->name : fs::absolute(dir).lexically_normal().filename().string();
}

// The 3-D view: the command line's --camera or --view, else the case's outputs.camera or view;
// the size: --size, else the case's outputs.image_size. Without a case, the case loader's defaults
// (a default CaseOutputs). `view_name` names the picture: the preset, or "camera".
bool FrameScene(const RenderCommandOptions& o, const CaseOutputs& outputs,
                render::SceneOptions* scene, std::string* view_name, std::string* error) {
  if (!o.camera.empty()) {
    render::CameraPose pose;
    if (!render::ParseCameraPose(o.camera, &pose)) {
      *error = "--camera: cannot read '" + o.camera + "'";
      return false;
    }
    scene->camera = pose;
    *view_name = "camera";
  } else if (!o.view.empty()) {
    render::ParseViewPreset(o.view, &scene->view);
    *view_name = o.view;
  } else {
    render::ParseViewPreset(outputs.view, &scene->view);
    *view_name = outputs.view;
    if (!outputs.camera.empty()) {
      scene->camera = CaseCamera(outputs.camera);
      *view_name = "camera";
    }
  }
  scene->width = outputs.image_width;
  scene->height = outputs.image_height;
  if (!o.size.empty()) ParseImageSize(o.size, &scene->width, &scene->height);
  return true;
}

// A 3-D view's file name as section 4 of RenderCommand writes it: QUANTITY_VIEW.png.
bool IsSceneView(const std::string& file) {
  const std::size_t cut = file.rfind('_');
  if (cut == std::string::npos || fs::path(file).extension() != ".png") return false;
  const std::string view = fs::path(file.substr(cut + 1)).stem().string();
  render::SurfaceQuantity q;
  render::ViewPreset v;
  return render::ParseSurfaceQuantity(file.substr(0, cut), &q) &&
         (view == "camera" || render::ParseViewPreset(view, &v));
}

// A table of the run folder, or false with the reader's FILE:LINE message.
bool ReadTable(const fs::path& path, CsvTable* table, std::string* error) {
  try {
    *table = CsvTable::Read(path.string());
    return true;
  } catch (const CsvError& e) {
    *error = e.what();
    return false;
  }
}

struct Figures {
  std::vector<render::GalleryEntry> entries;
  std::vector<std::string> problems;
  // Written beside each chart's PNG (--format); the entries list the PNGs.
  std::vector<render::VectorFormat> vector_formats;
};

// Reference tables given on the command line, read once.
struct References {
  std::vector<std::pair<std::string, CsvTable>> tables;
  // The tables of --reference; false with ReadTable's message at the first that cannot be read.
  bool Read(const std::vector<std::string>& paths, std::string* error) {
    for (const std::string& r : paths) {
      CsvTable t;
      if (!ReadTable(r, &t, error)) return false;
      tables.emplace_back(r, std::move(t));
    }
    return true;
  }
  // The curves of every table that has both columns.
  std::vector<render::ReferenceCurve> For(const std::string& x, const std::string& y) const {
    std::vector<render::ReferenceCurve> out;
    for (const auto& [path, t] : tables) {
      if (!t.Has(x) || !t.Has(y)) continue;
      render::ReferenceCurve c;
      std::string error;
      if (render::ReadReferenceCurve(path, x, y, &c, &error)) out.push_back(std::move(c));
    }
    return out;
  }
  // The curves of every other run's spanwise.csv (SpanwiseReferences) at body x [m].
  std::vector<render::ReferenceCurve> AtSpanwiseStation(double x_station) const {
    std::vector<render::ReferenceCurve> out;
    for (const auto& [path, t] : tables)
      for (render::ReferenceCurve& c : render::SpanwiseReferences(t, x_station))
        out.push_back(std::move(c));
    return out;
  }
  // The curves of every table with a radial station column (RadialStationReferences) at r/R.
  std::vector<render::ReferenceCurve> AtRadialStation(double r_over_R) const {
    std::vector<render::ReferenceCurve> out;
    for (const auto& [path, t] : tables)
      for (render::ReferenceCurve& c : render::RadialStationReferences(t, r_over_R))
        out.push_back(std::move(c));
    return out;
  }
};

// One chart: out/file (a PNG), and a copy in each of figures->vector_formats beside it, the same
// name with the format's extension. A copy that fails is a problem of its own; the PNG stays
// listed.
void Chart(render::ChartRenderer& charts, render::ChartSpec spec, const fs::path& out,
           const std::string& file, const std::string& caption, const std::string& group,
           Figures* figures) {
  std::string error;
  const fs::path path = out / file;
  if (!charts.RenderPng(spec, path.string(), nullptr, &error)) {
    figures->problems.push_back(file + ": " + error);
    return;
  }
  figures->entries.push_back({file, spec.options.title, caption, group});
  for (const render::VectorFormat format : figures->vector_formats) {
    fs::path copy = path;
    copy.replace_extension(render::VectorFormatExtension(format));
    if (!charts.RenderVector(spec, copy.string(), format, &error))
      figures->problems.push_back(copy.filename().string() + ": " + error);
  }
}

// The end of the "wrote ..." line: which copies each chart also has.
std::string VectorCopiesNote(const std::vector<render::VectorFormat>& vector_formats) {
  if (vector_formats.empty()) return "";
  std::string note = " (each chart also as";
  for (const render::VectorFormat f : vector_formats) {
    note += " .";
    note += render::VectorFormatExtension(f);
  }
  return note + ")";
}

// One chart per fitted column of a fit_KIND.csv (data markers, at most about 60, and the line).
// `prefix` starts the image names (a sweep's fits in its subfolders: "alpha_10_"); `refs`, the
// reference tables drawn on each chart whose columns they have (Wagner's phi on CL_over_CL_inf).
void FitFigures(render::ChartRenderer& charts, const fs::path& csv, const fs::path& out,
                const std::string& name, Figures* figures, const std::string& prefix = "",
                const References* refs = nullptr) {
  std::string error;
  CsvTable fit;
  if (!ReadTable(csv, &fit, &error)) {
    figures->problems.push_back(error);
    return;
  }
  if (fit.columns().size() < 3) {
    figures->problems.push_back(csv.string() + ": not a fit table");
    return;
  }
  const std::string file = csv.filename().string();
  const std::string kind = csv.stem().string().substr(4);
  const std::string x = fit.columns()[1];  // after `run`: time_s, s, alpha_deg or the rate
  for (const std::string& y : fit.columns()) {
    if (!fit.Has(y + "_fit")) continue;
    const std::vector<double> xs = fit.Numbers(x), ys = fit.Numbers(y);
    const size_t stride = std::max<size_t>(1, xs.size() / 60);
    render::ReferenceCurve data{y + " (upanel run, every " + std::to_string(stride) + ")", {}, {}};
    for (size_t i = 0; i < xs.size(); i += stride) {
      data.x.push_back(xs[i]);
      data.y.push_back(ys[i]);
    }
    std::vector<render::ReferenceCurve> overlays = {data};
    if (refs) {
      for (render::ReferenceCurve& c : refs->For(x, y)) overlays.push_back(std::move(c));
    }
    render::ChartSpec spec = render::HistoryChart(fit, x, {y + "_fit"}, overlays);
    spec.options.title = name + ": " + kind + " fit of " + y;
    spec.options.y_title = render::ColumnTitle(y);
    Chart(charts, spec, out, prefix + "fit_" + kind + "_" + y + ".png",
          "The " + kind + " fit of " + y + " (line) over the samples it used (markers); the "
          "values and uncertainties are in " + file.substr(0, file.size() - 4) + ".json.",
          name, figures);
  }
}

CLI::Validator CameraValidator() {
  return CLI::Validator(
      [](const std::string& s) {
        render::CameraPose pose;
        return render::ParseCameraPose(s, &pose)
                   ? std::string()
                   : "expected PX,PY,PZ,FX,FY,FZ[,UX,UY,UZ[,ANGLE_DEG]] with distinct points";
      },
      "CAMERA");
}

CLI::Validator ChartFormatValidator() {
  return CLI::Validator(
      [](const std::string& s) {
        std::vector<render::VectorFormat> formats;
        std::string error;
        return ParseChartFormats(s, &formats, &error) ? std::string() : error;
      },
      "FORMATS");
}

bool HasSpread(const std::vector<double>& v) {
  double lo = INFINITY, hi = -INFINITY;
  for (double x : v)
    if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
  return hi - lo > 1e-9;
}

}  // namespace

bool ParseChartFormats(const std::string& text, std::vector<render::VectorFormat>* vector_formats,
                       std::string* error) {
  vector_formats->clear();
  if (text.empty()) {
    *error = "expected a comma-separated list of png, pdf, svg";
    return false;
  }
  std::size_t begin = 0;
  while (begin <= text.size()) {
    std::size_t end = text.find(',', begin);
    if (end == std::string::npos) end = text.size();
    std::string name = text.substr(begin, end - begin);
    begin = end + 1;
    name.erase(0, name.find_first_not_of(' '));
    name.erase(name.find_last_not_of(' ') + 1);
    if (name == "png") continue;
    render::VectorFormat format;
    if (!render::ParseVectorFormat(name, &format)) {
      *error = "unknown format '" + name + "' (expected png, pdf or svg, comma-separated)";
      return false;
    }
    if (std::find(vector_formats->begin(), vector_formats->end(), format) == vector_formats->end())
      vector_formats->push_back(format);
  }
  return true;
}

render::CameraPose CaseCamera(const std::vector<double>& camera) {
  render::CameraPose pose;
  pose.position = Vec3(camera.at(0), camera.at(1), camera.at(2));
  pose.focal_point = Vec3(camera.at(3), camera.at(4), camera.at(5));
  if (camera.size() >= 9) pose.view_up = Vec3(camera[6], camera[7], camera[8]);
  if (camera.size() == 10) pose.view_angle_deg = camera[9];
  return pose;
}

bool ParseImageSize(const std::string& text, int* width, int* height) {
  int w = 0, h = 0;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%dx%d%c", &w, &h, &extra) != 2) return false;
  if (w < 16 || h < 16 || w > 16384 || h > 16384) return false;
  *width = w;
  *height = h;
  return true;
}

void AddRenderCommand(CLI::App& app, std::function<int()>* run) {
  auto options = std::make_shared<RenderCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Make the figures of a finished run folder: history plots, loops, loads, 3-D views");
  cmd->add_option("DIR", options->run_dir, "Run output folder (history.csv, vtk/ ...)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--out", options->out_dir, "Figure folder (default DIR/figures)");
  cmd->add_flag("--vtk", options->vtk,
                "Require the VTK series DIR/vtk and render its last step (else only if present)");
  cmd->add_flag("--images", options->images,
                "Render every N-th written step of the VTK series (frames/, frames.mp4 with ffmpeg)");
  cmd->add_option("--every", options->every, "With --images: every N-th written step")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--view", options->view, "3-D view (default: the case's outputs.view, else iso)")
      ->check(CLI::IsMember({"iso", "top", "front", "side"}));
  cmd->add_option("--size", options->size,
                  "3-D image size, WxH pixels (default: the case's outputs.image_size, else 1024x768)")
      ->check(CLI::Validator(
          [](const std::string& s) {
            int w, h;
            return ParseImageSize(s, &w, &h) ? std::string() : "expected WxH, e.g. 1024x768";
          },
          "WxH"));
  cmd->add_option("--camera", options->camera,
                  "3-D camera PX,PY,PZ,FX,FY,FZ[,UX,UY,UZ[,ANGLE_DEG]] (inertial axes, m); replaces --view")
      ->check(CameraValidator());
  cmd->add_option("--colour-by,--color-by", options->colour_by,
                  "3-D views: colour the body by cp (default; a sheet's jump), cp_upper or cp_lower "
                  "(each side of a sheet), mu, sigma or vn (transpiration v_N); other than cp, the "
                  "files are named QUANTITY_VIEW.png and frames_QUANTITY/")
      ->check(CLI::IsMember(render::SurfaceQuantityNames()));
  cmd->add_flag("--inset", options->inset,
                "Also draw the lift history with the last step's 3-D view set into its corner "
                "(history_CL_wind_inset.png); needs the VTK series");
  cmd->add_option("--cp-range,--range", options->surface_range,
                  "Fixed colour range MIN,MAX of the 3-D views' surface quantity (default: automatic)");
  cmd->add_option("--reference", options->references,
                  "Reference CSV overlaid as markers on charts whose columns it has; repeatable")
      ->check(CLI::ExistingFile);
  cmd->add_option("--format", options->format,
                  "Chart files, comma-separated: png (always written), pdf, svg (vector copies "
                  "beside each PNG; 3-D views stay PNG)")
      ->check(ChartFormatValidator());
  cmd->callback([options, run] { *run = [options] { return RenderCommand(*options); }; });

  auto index = std::make_shared<IndexCommandOptions>();
  CLI::App* icmd = app.add_subcommand(
      "index", "Gather the figures of rendered run folders into one HTML page (OUT/index.html)");
  icmd->add_option("OUT", index->out_dir, "Folder of the page (created if missing)")->required();
  icmd->add_option("DIRS", index->run_dirs, "Run folders rendered by `upanel render`")->required();
  icmd->add_option("--title", index->title, "Page title");
  icmd->callback([index, run] { *run = [index] { return IndexCommand(*index); }; });
}

int WriteFitFigures(const std::string& fit_csv, const std::string& out_dir,
                    std::vector<std::string>* written, std::string* error,
                    const std::vector<render::VectorFormat>& vector_formats) {
  const fs::path dir = fs::path(fit_csv).parent_path();
  std::optional<Case> run_case;
  try {
    run_case = LoadRunCase(dir);
  } catch (const CaseError& e) {
    *error = e.what();
    return 1;
  }
  auto charts = render::ChartRenderer::Create(error);
  if (!charts) return 1;
  Figures figures;
  figures.vector_formats = vector_formats;
  FitFigures(*charts, fit_csv, out_dir, CaseName(run_case, dir), &figures);
  for (const render::GalleryEntry& e : figures.entries) {
    written->push_back(e.image);
    for (const render::VectorFormat f : vector_formats) {
      fs::path copy = e.image;
      copy.replace_extension(render::VectorFormatExtension(f));
      std::error_code ec;
      if (fs::is_regular_file(fs::path(out_dir) / copy, ec)) written->push_back(copy.string());
    }
  }
  if (!figures.problems.empty()) {
    *error = figures.problems.front();
    return 1;
  }
  return 0;
}

int IndexCommand(const IndexCommandOptions& options) {
  std::vector<render::GalleryEntry> entries;
  for (const std::string& d : options.run_dirs) {
    const fs::path figures = fs::path(d) / "figures";
    std::string missing;
    if (!render::ReadFigureManifest(figures.string(), fs::path(d).filename().string(), &entries,
                                    &missing)) {
      std::fprintf(stderr, "upanel index: %s: no %s (run `upanel render %s` first)\n",
                   figures.c_str(), render::kFigureManifest, d.c_str());
      return 1;
    }
  }
  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  render::GalleryIndexOptions page;
  page.title = options.title;
  std::string error;
  if (!render::WriteGalleryIndex(options.out_dir, entries, &error, page)) {
    std::fprintf(stderr, "upanel index: %s\n", error.c_str());
    return 1;
  }
  std::printf("upanel index: %zu figures from %zu runs in %s/index.html\n", entries.size(),
              options.run_dirs.size(), options.out_dir.c_str());
  return 0;
}

// `upanel render SWEEPDIR`: each coefficient of sweep.csv against each numeric varied key,
// one line per value of the other key when the sweep has two, the references overlaid.
int RenderSweep(const RenderCommandOptions& options,
                const std::vector<render::VectorFormat>& vector_formats) {
  const fs::path dir(options.run_dir);
  const fs::path out = options.out_dir.empty() ? dir / "figures" : fs::path(options.out_dir);
  std::string error;
  CsvTable sweep;
  if (!ReadTable(dir / sweep_files::kTable, &sweep, &error)) {
    std::fprintf(stderr, "upanel render: %s\n", error.c_str());
    return 1;
  }
  const int folder = sweep.Find("folder"), status = sweep.Find("status");
  if (folder < 0 || status < 0 || status <= folder + 1) {
    std::fprintf(stderr, "upanel render: %s: not a sweep table (no varied columns between folder "
                 "and status)\n", sweep.source().c_str());
    return 1;
  }
  const CsvTable done = sweep.Where("status", SweepStatusName(SweepStatus::kCompleted));
  if (done.rows() == 0) {
    std::fprintf(stderr, "upanel render: %s: no completed point to draw\n", sweep.source().c_str());
    return 1;
  }
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) {
    std::fprintf(stderr, "upanel render: cannot create %s: %s\n", out.c_str(), ec.message().c_str());
    return 1;
  }
  References refs;
  if (!refs.Read(options.references, &error)) {
    std::fprintf(stderr, "upanel render: %s\n", error.c_str());
    return 1;
  }
  auto charts = render::ChartRenderer::Create(&error);
  if (!charts) {
    std::fprintf(stderr, "upanel render: %s\n", error.c_str());
    return 1;
  }
  auto numeric = [&](const std::string& column) {
    for (double v : done.Numbers(column)) {
      if (std::isfinite(v)) return true;
    }
    return false;
  };
  std::vector<std::string> varied;
  for (int c = folder + 1; c < status; ++c) varied.push_back(sweep.columns()[c]);
  std::vector<std::string> coefficients;
  for (int c = status + 1; c < static_cast<int>(sweep.columns().size()); ++c) {
    const std::string& y = sweep.columns()[c];
    if (IsSweepCoefficientColumn(y) && numeric(y)) coefficients.push_back(y);
  }
  const std::string name = fs::absolute(dir).lexically_normal().filename().string();
  Figures figures;
  figures.vector_formats = vector_formats;
  for (const std::string& x : varied) {
    if (!numeric(x)) continue;  // a varied word: no axis to draw along
    std::string group;
    if (varied.size() == 2) group = varied[0] == x ? varied[1] : varied[0];
    std::string label = x;
    for (char& ch : label) {
      if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '-') ch = '_';
    }
    for (const std::string& y : coefficients) {
      // A reference may name the varied key by its last part (alpha_deg for motion.alpha_deg).
      std::vector<render::ReferenceCurve> overlays = refs.For(x, y);
      const std::string tail = x.substr(x.rfind('.') + 1);
      if (overlays.empty() && tail != x) overlays = refs.For(tail, y);
      render::ChartSpec spec = render::SweepChart(sweep, x, y, group, overlays);
      spec.options.title = name + ": " + y + " against " + x;
      std::string file = "sweep_" + y + "_vs_" + label + ".png";
      for (char& ch : file) {
        if (ch == '[' || ch == ']') ch = '_';
      }
      Chart(*charts, spec, out, file,
            "The points' " + std::string(y.ends_with("_cycle_mean") ? "cycle mean" : "final value") +
                " of " + y + " against " + x + (group.empty() ? "" : ", a line per " + group) + ".",
            name, &figures);
    }
  }
  // Fits of the sweep made by `upanel fit`: in its folder, or in a subfolder of its own that is
  // not a point's (e.g. one fit per value of another key, --where K=V --out SWEEP/K_V).
  std::set<std::string> point_folders;
  for (int r = 0; r < sweep.rows(); ++r) point_folders.insert(sweep.Text(r, folder));
  std::vector<fs::directory_entry> entries;
  for (const auto& entry : fs::directory_iterator(dir, ec)) entries.push_back(entry);
  std::sort(entries.begin(), entries.end());  // the figures in name order
  for (const auto& entry : entries) {
    const std::string file = entry.path().filename().string();
    if (entry.is_regular_file() && file.starts_with("fit_") && entry.path().extension() == ".csv") {
      FitFigures(*charts, entry.path(), out, name, &figures, "", &refs);
    } else if (entry.is_directory() && !point_folders.count(file) && entry.path() != out) {
      for (const auto& sub : fs::directory_iterator(entry.path(), ec)) {
        const std::string f = sub.path().filename().string();
        if (f.starts_with("fit_") && sub.path().extension() == ".csv") {
          FitFigures(*charts, sub.path(), out, name + " (" + file + ")", &figures, file + "_");
        }
      }
    }
  }
  render::GalleryIndexOptions index;
  index.title = "upanel figures: sweep " + name;
  index.introduction = "Figures made by `upanel render` from the sweep " + fs::absolute(dir).string() + ".";
  if (!render::WriteGalleryIndex(out.string(), figures.entries, &error, index) ||
      !render::WriteFigureManifest(out.string(), figures.entries, &error)) {
    std::fprintf(stderr, "upanel render: %s\n", error.c_str());
    return 1;
  }
  std::printf("upanel render: wrote");
  for (const render::GalleryEntry& e : figures.entries) std::printf(" %s", e.image.c_str());
  std::printf(" index.html in %s%s\n", out.c_str(), VectorCopiesNote(vector_formats).c_str());
  for (const std::string& p : figures.problems) std::fprintf(stderr, "upanel render: %s\n", p.c_str());
  return figures.problems.empty() && !figures.entries.empty() ? 0 : 1;
}

int RenderCommand(const RenderCommandOptions& options) {
  const fs::path dir(options.run_dir);
  std::vector<render::VectorFormat> vector_formats;
  {
    std::string error;
    if (!ParseChartFormats(options.format, &vector_formats, &error)) {
      std::fprintf(stderr, "upanel render: --format: %s\n", error.c_str());
      return 2;
    }
  }
  {
    std::error_code ec;
    if (fs::is_regular_file(dir / sweep_files::kTable, ec) &&
        !fs::is_regular_file(dir / output_files::kHistory, ec)) {
      return RenderSweep(options, vector_formats);
    }
  }
  std::optional<Case> run_case;
  try {
    run_case = LoadRunCase(dir);
  } catch (const CaseError& e) {
    std::fprintf(stderr, "upanel render: %s\n", e.what());
    return 1;
  }
  const fs::path out = options.out_dir.empty() ? dir / "figures" : fs::path(options.out_dir);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) {
    std::fprintf(stderr, "upanel render: cannot create %s: %s\n", out.c_str(), ec.message().c_str());
    return 1;
  }
  const std::string name = CaseName(run_case, dir);
  std::string error;

  CsvTable history;
  if (!ReadTable(dir / output_files::kHistory, &history, &error)) {
    std::fprintf(stderr, "upanel render: %s\n", error.c_str());
    return 1;
  }
  References refs;
  if (!refs.Read(options.references, &error)) {
    std::fprintf(stderr, "upanel render: %s\n", error.c_str());
    return 1;
  }
  auto charts = render::ChartRenderer::Create(&error);
  if (!charts) {
    std::fprintf(stderr, "upanel render: %s\n", error.c_str());
    return 1;
  }

  Figures figures;
  figures.vector_formats = vector_formats;
  // 1. Histories.
  const std::string x =
      history.FirstOf({schema::kRevolutions.name, schema::kVtOverC.name, schema::kTime.name});
  if (x.empty()) {
    std::fprintf(stderr, "upanel render: %s has no %s, %s or %s column\n", history.source().c_str(),
                 schema::kRevolutions.name, schema::kVtOverC.name, schema::kTime.name);
    return 1;
  }
  struct Coefficient {
    std::vector<std::string> names;  // 3-D name first, then 2-D
    const char* what;
  };
  const std::vector<Coefficient> coefficients = {
      {{schema::kCLWind.name, schema::kCL.name}, "lift coefficient"},
      {{schema::kCDWind.name, schema::kCD.name}, "induced drag coefficient"},
      {{schema::kCmPitch.name, schema::kCm.name},
       "pitching-moment coefficient about the reference point"}};
  // The lift history's chart and column, kept for --inset.
  std::optional<std::pair<render::ChartSpec, std::string>> lift_chart;
  for (const Coefficient& c : coefficients) {
    const std::string y = history.FirstOf(c.names);
    if (y.empty()) continue;
    std::vector<std::string> ys = {y};
    if (y == schema::kCLWind.name)  // per-component CL_wind[NAME], when there are several components
      for (const std::string& col : history.columns())
        if (IsComponentCLColumn(col)) ys.push_back(col);
    render::ChartSpec spec = render::HistoryChart(history, x, ys, refs.For(x, y));
    spec.options.title = name + ": " + y + " against " + x;
    // An impulsive start puts its added-mass impulse into the first step; a range that holds it
    // would flatten the rest of the history, so the axis follows steps 2.. and says so.
    const std::vector<double> v = history.Numbers(y);
    if (v.size() > 3) {
      const auto [lo, hi] = std::minmax_element(v.begin() + 1, v.end());
      const double span = std::max(*hi - *lo, 1e-12);
      if (v.front() > *hi + 2.0 * span || v.front() < *lo - 2.0 * span) {
        spec.options.y_range = render::AxisRange{*lo - 0.05 * span, *hi + 0.05 * span};
        spec.options.title += " (first-step impulse off scale)";
      }
    }
    if (&c == &coefficients.front()) lift_chart = {spec, y};
    Chart(*charts, spec, out, "history_" + y + ".png",
          std::string("The ") + c.what + " against " + render::ColumnTitle(x) + ".", name,
          &figures);
  }
  // 1b. Rotors (FM[NAME] marks one): thrust (the rotor's and its blades'), torque and figure of
  // merit against revolutions.
  for (const std::string& col : history.columns()) {
    const std::string rotor = RotorOfColumn(schema::kRotorFM, col);
    if (rotor.empty()) continue;
    struct RotorChart {
      const OutputColumn& column;
      const char* what;
    };
    for (const RotorChart& rc : {RotorChart{schema::kRotorCT, "thrust coefficient"},
                                 RotorChart{schema::kRotorCQ, "torque coefficient"},
                                 RotorChart{schema::kRotorFM, "figure of merit"}}) {
      const std::string y = RotorColumn(rc.column, rotor);
      if (!history.Has(y)) continue;
      std::vector<std::string> ys = {y};
      if (&rc.column == &schema::kRotorCT) {
        const std::string blades = y.substr(0, y.size() - 1) + ".blade";  // "CT[NAME.blade"
        for (const std::string& blade : history.columns())
          if (blade.starts_with(blades)) ys.push_back(blade);
      }
      render::ChartSpec spec = render::HistoryChart(history, x, ys, refs.For(x, y));
      spec.options.title = name + ": " + y + " against " + x;
      const std::string stem(rc.column.name, std::string_view(rc.column.name).find('['));
      Chart(*charts, spec, out, "history_" + stem + "_" + rotor + ".png",
            std::string("The rotor's ") + rc.what + " against " + render::ColumnTitle(x) + ".",
            name, &figures);
    }
  }
  // 2. Loops, when the incidence varies.
  const std::string alpha = history.Has(schema::kAlpha.name) ? schema::kAlpha.name : "";
  if (!alpha.empty() && HasSpread(history.Numbers(alpha))) {
    const std::vector<double> t = history.Numbers(schema::kTime.name);
    const double half = t.empty() ? -INFINITY : 0.5 * t.back();
    for (const Coefficient& c : {coefficients[0], coefficients[2]}) {
      const std::string y = history.FirstOf(c.names);
      if (y.empty()) continue;
      render::ChartSpec spec = render::HysteresisChart(history, y, refs.For(alpha, y), half);
      spec.options.title = name + ": " + y + " against \u03b1";
      Chart(*charts, spec, out, "hysteresis_" + y + ".png",
            std::string("The ") + c.what + " against the incidence over the second half of the run.",
            name, &figures);
    }
  }
  // 3. Section loads.
  // A table that is there but cannot be read is a problem to report, not a figure to skip quietly.
  const auto optional_table = [&](const char* file, CsvTable* table) {
    if (!fs::is_regular_file(dir / file, ec)) return false;
    if (ReadTable(dir / file, table, &error)) return true;
    figures.problems.push_back(error);
    return false;
  };
  CsvTable table;
  if (optional_table(output_files::kSections, &table)) {
    render::ChartSpec spec = render::SpanwiseLoadingChart(
        table, schema::kSectionCl.name, refs.For(schema::kSpanStation.name, schema::kSectionCl.name));
    spec.options.title = name + ": " + spec.options.title;
    Chart(*charts, spec, out, "spanwise_cl.png",
          "Section lift coefficient on the local speed and chord against the span station, last step.",
          name, &figures);
  }
  // A rotor's blades against r/R, where rotor experiments give their loading.
  if (fs::is_regular_file(dir / output_files::kSections, ec) && table.Has(schema::kROverR.name)) {
    render::ChartSpec spec = render::SpanwiseLoadingChart(
        table, schema::kSectionCl.name, refs.For(schema::kROverR.name, schema::kSectionCl.name),
        schema::kROverR.name);
    spec.options.title = name + ": " + spec.options.title + ", rotor blades";
    Chart(*charts, spec, out, "spanwise_cl_r_over_R.png",
          "Rotor blades: section lift coefficient on the local speed \u03a9r against r/R, last step.",
          name, &figures);
  }
  if (optional_table(output_files::kChordwise, &table)) {
    int k = 0;
    for (const std::string& s : table.Distinct(schema::kStation.name)) {
      render::ChartSpec spec = render::ChordwiseCpChart(
          table, std::strtod(s.c_str(), nullptr), refs.For(schema::kXOverC.name, schema::kCp.name));
      spec.options.title = name + ": " + spec.options.title;
      Chart(*charts, spec, out, "chordwise_cp_" + std::to_string(k++) + ".png",
            "-Cp against x/c on the upper and lower surface at span station " + s + " m, last step.",
            name, &figures);
    }
  }
  if (optional_table(output_files::kSpanwise, &table)) {
    int k = 0;
    for (const std::string& s : table.Distinct(schema::kXStation.name)) {
      const double station = std::strtod(s.c_str(), nullptr);
      render::ChartSpec spec =
          render::SpanwiseCpChart(table, station, refs.AtSpanwiseStation(station));
      spec.options.title = name + ": " + spec.options.title;
      Chart(*charts, spec, out, "spanwise_cp_" + std::to_string(k++) + ".png",
            "-Cp on the upper and lower surface against the span station over the local "
            "semispan at body x " + s + " m, last step.",
            name, &figures);
    }
  }
  if (optional_table(output_files::kRotorChordwise, &table)) {
    int k = 0;
    for (const std::string& s : table.Distinct(schema::kROverR.name)) {
      const double station = std::strtod(s.c_str(), nullptr);
      render::ChartSpec spec =
          render::RotorChordwiseCpChart(table, station, refs.AtRadialStation(station));
      spec.options.title = name + ": " + spec.options.title;
      Chart(*charts, spec, out, "rotor_chordwise_cp_" + std::to_string(k++) + ".png",
            "-Cp on the local section speed \u03a9r against x/c on the upper and lower surface "
            "of each blade at r/R " + s + ", last step.",
            name, &figures);
    }
  }
  // 3a. A 2-D run's wake: the vortex chain in shedding order.
  if (optional_table(output_files::kWakeVortices, &table) && table.Has(schema::kWakeX.name) &&
      table.Has(schema::kWakeZ.name)) {
    render::ChartSpec spec = render::HistoryChart(table, schema::kWakeX.name, {schema::kWakeZ.name});
    spec.options.title = name + ": wake vortices at the last step";
    spec.options.x_title = "X (inertial) [m]";
    spec.options.y_title = "Z (inertial) [m]";
    Chart(*charts, spec, out, "wake_vortices.png",
          "The point vortices of the wake at the last step, joined in shedding order (inertial "
          "axes; the airfoil flies toward -X).",
          name, &figures);
  }
  // 3a. Probes (outputs.probes): the fluid's vertical velocity, the velocity relative to the body
  // and Cp at each probe against time, a line per probe.
  if (optional_table(output_files::kProbes, &table) && table.Has(schema::kProbe.name)) {
    struct ProbeChart {
      const OutputColumn& column;
      const char* what;
    };
    for (const ProbeChart& pc :
         {ProbeChart{schema::kProbeW, "the fluid's vertical velocity, inertial Z (a downwash is negative)"},
          ProbeChart{schema::kProbeWRel, "the velocity relative to the body, body z"},
          ProbeChart{schema::kProbeCp, "the pressure coefficient"}}) {
      render::ChartSpec spec;
      bool first = true;
      for (const std::string& id : table.Distinct(schema::kProbe.name)) {
        const CsvTable rows = table.Where(schema::kProbe.name, id);
        render::ChartSpec one = render::HistoryChart(rows, schema::kTime.name, {pc.column.name});
        std::string label = "probe " + id;
        const int k = std::atoi(id.c_str());
        if (run_case && k >= 0 && k < static_cast<int>(run_case->outputs.probes.size())) {
          const Vec3& p = run_case->outputs.probes[k];
          char at[96];
          std::snprintf(at, sizeof(at), " at [%g, %g, %g] m (%s)", p.x(), p.y(), p.z(),
                        run_case->outputs.probes_body_frame ? "body" : "inertial");
          label += at;
        }
        one.series.front().label = label;
        if (first) {
          spec = one;
          first = false;
        } else {
          spec.series.push_back(one.series.front());
        }
      }
      spec.options.title = name + ": " + pc.column.name + " at the probes";
      Chart(*charts, spec, out, std::string("probes_") + pc.column.name + ".png",
            std::string("At each probe of probes.csv (outputs.probes), ") + pc.what + " against time.",
            name, &figures);
    }
  }
  // 3b. Flow-field planes (outputs.fields): the velocity in each plane at its last written step.
  {
    const fs::path pvd = dir / "vtk" / "run_fields.pvd";
    std::map<int, std::pair<double, std::string>> latest;  // part -> (time, file)
    for (const FieldFile& f : ReadFieldCollection(pvd.string())) {
      if (!latest.count(f.part) || f.time >= latest[f.part].first) latest[f.part] = {f.time, f.file};
    }
    for (const auto& [part, entry] : latest) {
      render::ChartSpec spec;
      std::string field_error;
      const std::string stem = fs::path(entry.second).stem().string();  // NAME_NNNNNN
      if (!render::FieldPlaneChart((pvd.parent_path() / entry.second).string(), &spec, &field_error)) {
        continue;  // a box or a line: ParaView's (the .vti and the line's .csv are there)
      }
      const std::string field = stem.substr(0, stem.rfind('_'));
      char when[64];
      std::snprintf(when, sizeof(when), ", t = %.4g s", entry.first);
      spec.options.title = name + ": field " + field + when + ", " + spec.options.title;
      Chart(*charts, spec, out, "field_" + field + ".png",
            "The flow field '" + field + "' (outputs.fields): arrows of the fluid's velocity in "
            "the plane (inertial, projected on its axes u and v), masked inside bodies, at its last "
            "written step (vtk/" + entry.second + ").",
            name, &figures);
    }
  }
  // 3c. Fits made by `upanel fit` in this folder: data as markers, the fitted curve as a line.
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string file = entry.path().filename().string();
    if (file.rfind("fit_", 0) != 0 || entry.path().extension() != ".csv") continue;
    FitFigures(*charts, entry.path(), out, name, &figures, "", &refs);
  }
  charts.reset();

  // 4. 3-D views from the VTK series. The last one's picture, file and view, for --inset.
  std::optional<std::pair<std::string, std::string>> inset_view;
  render::RgbImage inset_picture;
  const fs::path series = dir / kVtkFolder / (std::string(kSeriesName) + "_surface.pvd");
  const fs::path wake_series = dir / kVtkFolder / (std::string(kSeriesName) + "_wake.pvd");
  if (!fs::is_regular_file(series, ec)) {
    if (options.vtk || options.images || options.inset) {
      std::fprintf(stderr, "upanel render: no VTK series %s (run with `upanel run ... --vtk`)%s\n",
                   series.c_str(), options.inset ? "; --inset sets its last 3-D view into the lift history" : "");
      return 1;
    }
  } else {
    std::vector<render::PvdEntry> surfaces, wakes;
    if (!render::ReadPvdCollection(series.string(), &surfaces, &error)) {
      std::fprintf(stderr, "upanel render: %s\n", error.c_str());
      return 1;
    }
    if (fs::is_regular_file(wake_series, ec)) render::ReadPvdCollection(wake_series.string(), &wakes, &error);
    render::SceneOptions scene;
    std::string view;
    if (!FrameScene(options, run_case ? run_case->outputs : CaseOutputs(), &scene, &view, &error)) {
      std::fprintf(stderr, "upanel render: %s\n", error.c_str());
      return 1;
    }
    scene.case_name = name;
    render::ParseSurfaceQuantity(options.colour_by, &scene.surface);
    const bool cp = scene.surface == render::SurfaceQuantity::kCp;
    double lo = 0, hi = 0;
    if (!options.surface_range.empty()) {
      if (!ParseRange(options.surface_range, &lo, &hi)) {
        std::fprintf(stderr, "upanel render: --range expects MIN,MAX with MIN < MAX\n");
        return 1;
      }
      scene.surface_range = render::ScalarRange::Fixed(lo, hi);
    }
    auto renderer = render::SceneRenderer::Create(scene, &error);
    if (!renderer) {
      std::fprintf(stderr, "upanel render: %s\n", error.c_str());
      return 1;
    }
    // The wake file of the same time, matched by position (both series list the same steps).
    // The picture stays in *image too (the last step's, for --inset).
    const auto render_step = [&](std::size_t i, const fs::path& png, render::RgbImage* image) {
      const fs::path base = series.parent_path();
      const std::string wake =
          i < wakes.size() ? (base / wakes[i].file).string() : std::string();
      SimulationSnapshot s;
      return render::ReadVtkStep((base / surfaces[i].file).string(), wake, &s, &error) &&
             renderer->Render(s, image, &error) && render::WritePng(*image, png.string(), &error);
    };
    const std::string quantity = render::SurfaceQuantityName(scene.surface);
    const std::string file = quantity + "_" + view + ".png";
    if (!render_step(surfaces.size() - 1, out / file, &inset_picture)) {
      std::fprintf(stderr, "upanel render: %s\n", error.c_str());
      return 1;
    }
    figures.entries.push_back({file, name + ": " + (cp ? "Cp" : quantity) +
                                         " and wake, last written step (" + view + " view)",
                               std::string("Body surface coloured by ") +
                                   render::SurfaceQuantityDescription(scene.surface) +
                                   ", wake panels coloured by their doublet strength, at t = " +
                                   std::to_string(surfaces.back().time) + " s.",
                               name});
    inset_view = {file, view};
    if (options.images) {
      const fs::path frames_dir =
          out / (cp ? std::string(kFramesFolder) : std::string(kFramesFolder) + "_" + quantity);
      fs::create_directories(frames_dir, ec);
      std::vector<std::string> frames;
      for (std::size_t i = 0; i < surfaces.size(); i += options.every) {
        char frame[64];
        std::snprintf(frame, sizeof frame, "frame_%06zu.png", i);
        render::RgbImage frame_image;
        if (!render_step(i, frames_dir / frame, &frame_image)) {
          std::fprintf(stderr, "upanel render: %s\n", error.c_str());
          return 1;
        }
        frames.push_back((frames_dir / frame).string());
      }
      const render::MovieResult movie =
          render::EncodeMovie(frames, (frames_dir.string() + ".mp4"), 10.0);
      std::printf("upanel render: %zu frames in %s; %s\n", frames.size(), frames_dir.c_str(),
                  movie.message.c_str());
      if (movie.status == render::MovieResult::Status::kFailed)
        figures.problems.push_back(movie.message);
    }
  }

  // 4a. --inset: the lift history with the view in its corner, drawn once the scene's context is
  // gone (one offscreen context at a time).
  if (options.inset && inset_view) {
    const auto& [file, view] = *inset_view;
    if (!lift_chart) {
      std::fprintf(stderr, "upanel render: --inset: %s has no lift column to set the view into\n",
                   history.source().c_str());
      return 1;
    }
    render::RgbImage chart;
    const std::string inset_file = "history_" + lift_chart->second + "_inset.png";
    auto inset_charts = render::ChartRenderer::Create(&error);
    if (!inset_charts ||
        !render::RenderChartWithInset(*inset_charts, lift_chart->first, inset_picture,
                                      render::InsetOptions(), &chart, nullptr, nullptr, &error) ||
        !render::WritePng(chart, (out / inset_file).string(), &error)) {
      std::fprintf(stderr, "upanel render: --inset: %s\n", error.c_str());
      return 1;
    }
    figures.entries.push_back(
        {inset_file, lift_chart->first.options.title + ", with the " + view + " view",
         "The lift history, and in its corner the last written step's " + view + " view (" +
             file + ").",
         name});
  }

  // 5. The index page. The 3-D views of earlier calls into this folder (another --view, camera
  // or --colour-by) whose pictures are still there stay listed after this call's figures, so a
  // folder rendered view by view lists every view; a charts' entry of this call replaces its own.
  {
    std::vector<render::GalleryEntry> earlier;
    std::string ignored;
    if (fs::is_regular_file(out / render::kFigureManifest, ec) &&
        render::ReadFigureManifest(out.string(), name, &earlier, &ignored)) {
      for (render::GalleryEntry& e : earlier) {
        const fs::path image = e.image;
        const std::string file = image.filename().string();
        const bool listed = std::any_of(figures.entries.begin(), figures.entries.end(),
                                        [&](const render::GalleryEntry& f) { return f.image == file; });
        if (!listed && IsSceneView(file) && fs::is_regular_file(out / file, ec)) {
          e.image = file;
          figures.entries.push_back(std::move(e));
        }
      }
    }
  }
  render::GalleryIndexOptions index;
  index.title = "upanel figures: " + name;
  index.introduction = "Figures made by `upanel render` from " + fs::absolute(dir).string() + ".";
  if (!render::WriteGalleryIndex(out.string(), figures.entries, &error, index)) {
    std::fprintf(stderr, "upanel render: %s\n", error.c_str());
    return 1;
  }
  // A manifest (image, title, caption per line) that `upanel index` gathers into one page.
  if (!render::WriteFigureManifest(out.string(), figures.entries, &error)) {
    std::fprintf(stderr, "upanel render: %s\n", error.c_str());
    return 1;
  }
  std::printf("upanel render: wrote");
  for (const render::GalleryEntry& e : figures.entries) std::printf(" %s", e.image.c_str());
  std::printf(" index.html in %s%s\n", out.c_str(), VectorCopiesNote(vector_formats).c_str());
  for (const std::string& p : figures.problems) std::fprintf(stderr, "upanel render: %s\n", p.c_str());
  return figures.problems.empty() ? 0 : 1;
}

void AddRenderRunFlags(CLI::App* cmd, RenderRunOptions* options) {
  cmd->add_flag("--vtk", options->vtk, "Write the VTK series (OUT/vtk/run.pvd, .vtm, .vtp)");
  cmd->add_flag("--images", options->images,
                "Render PNG frames of the surface Cp and wake (OUT/frames, frames.mp4 with ffmpeg)");
  cmd->add_option("--every", options->every, "With --vtk/--images: every N-th step")
      ->check(CLI::PositiveNumber);
  cmd->add_option_function<std::string>(
         "--view",
         [options](const std::string& v) {
           render::ParseViewPreset(v, &options->view);
           options->view_given = true;
         },
         "Frame view: iso, top, front or side")
      ->check(CLI::IsMember({"iso", "top", "front", "side"}));
  cmd->add_option_function<std::string>(
         "--size",
         [options](const std::string& s) {
           ParseImageSize(s, &options->width, &options->height);
           options->size_given = true;
         },
         "Frame size WxH pixels (default 1024x768)")
      ->check(CLI::Validator(
          [](const std::string& s) {
            int w, h;
            return ParseImageSize(s, &w, &h) ? std::string() : "expected WxH, e.g. 1024x768";
          },
          "WxH"));
  cmd->add_option_function<std::string>(
         "--camera",
         [options](const std::string& s) {
           render::CameraPose pose;
           if (render::ParseCameraPose(s, &pose)) options->camera = pose;
           options->view_given = true;
         },
         "Frame camera PX,PY,PZ,FX,FY,FZ[,UX,UY,UZ[,ANGLE_DEG]] (inertial axes, m); replaces --view")
      ->check(CameraValidator());
}

std::vector<SimulationObserver*> RunObservers::List() const {
  std::vector<SimulationObserver*> list;
  if (vtk) list.push_back(vtk.get());
  if (images) list.push_back(images.get());
  return list;
}

RunObservers MakeRunObservers(const RenderRunOptions& options) {
  RunObservers observers;
  if (options.vtk) {
    render::VtkExportOptions v;
    v.directory = (fs::path(options.out_dir) / kVtkFolder).string();
    v.name = kSeriesName;
    v.every = options.every;
    v.component_names = options.component_names;
    // vtk/open_in_paraview.py shows what the images show: the same view, camera and size.
    v.script.case_name = options.case_name;
    v.script.view = options.view;
    v.script.camera = options.camera;
    v.script.width = options.width;
    v.script.height = options.height;
    observers.vtk = std::make_unique<render::VtkSeriesWriter>(v);
  }
  if (options.images) {
    render::ImageSequenceOptions i;
    i.directory = (fs::path(options.out_dir) / kFramesFolder).string();
    i.every = options.every;
    i.scene.width = options.width;
    i.scene.height = options.height;
    i.scene.view = options.view;
    i.scene.camera = options.camera;
    i.scene.case_name = options.case_name;
    i.movie = (fs::path(options.out_dir) / kMovieName).string();
    i.movie_frames_per_second = 10.0;
    std::string error;
    observers.images = render::ImageSequenceWriter::Create(i, &error);
    if (!observers.images) throw std::runtime_error("images: " + error);
  }
  return observers;
}

std::vector<std::string> FinishRunObservers(const RunObservers& observers, bool* ok) {
  std::vector<std::string> lines;
  *ok = true;
  if (const render::VtkSeriesWriter* v = observers.vtk.get()) {
    if (!v->ok()) {
      *ok = false;
      lines.push_back("vtk: " + v->error());
    } else {
      lines.push_back("vtk: " + std::to_string(v->written().size()) + " steps, " +
                      v->CollectionPath());
    }
  }
  if (const render::ImageSequenceWriter* s = observers.images.get()) {
    if (!s->ok()) {
      *ok = false;
      lines.push_back("images: " + s->error());
    } else {
      const render::MovieResult& movie = s->movie();
      if (movie.status == render::MovieResult::Status::kFailed) *ok = false;
      std::string line = "images: " + std::to_string(s->frames().size()) + " frames in " +
                         s->options().directory;
      if (!movie.message.empty()) line += "; " + movie.message;
      lines.push_back(line);
    }
  }
  return lines;
}

}  // namespace upanel

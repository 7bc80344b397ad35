// The render side of the upanel command.
//
// `upanel render DIR [--vtk] [--images] [--every N] [--view iso|top|front|side] [--size WxH]
//                    [--camera PX,PY,PZ,FX,FY,FZ[,UX,UY,UZ[,ANGLE]]]
//                    [--colour-by cp|cp_upper|cp_lower|mu|sigma|vn] [--range MIN,MAX] [--inset]
//                    [--reference FILE]... [--format png,pdf,svg] [--out FIGDIR]`
// makes the figures of a finished run directory into FIGDIR (default DIR/figures):
//   - from DIR/history.csv (required): CL, CD and Cm against revolutions, V t / c or time
//     (whichever the run has, in that order), with the per-component CL; when alpha varies, the
//     CL and Cm hysteresis loops over the second half of the run;
//   - from DIR/sections.csv and DIR/chordwise.csv when present: the spanwise loading and
//     chordwise -Cp at every station;
//   - from the VTK series DIR/vtk/run_surface.pvd (and run_wake.pvd) when present: the last
//     written step in --view (or from --camera, inertial axes [m]) at --size, the body coloured
//     by --colour-by (Cp by default; FIGDIR/cp_VIEW.png, else QUANTITY_VIEW.png) with --range (alias
//     --cp-range) as its colour range; `--vtk` makes the series required (exit 1 without it);
//     `--images` also renders every N-th written step (--every) into FIGDIR/frames and makes
//     FIGDIR/frames.mp4 when ffmpeg is on PATH; `--inset` also draws the lift history with that
//     view set into its top-left corner (FIGDIR/history_CL_wind_inset.png, render/chart_inset.h;
//     exit 1 without the series);
//   - FIGDIR/index.html listing every figure with its caption.
// `upanel render SWEEPDIR` (a folder of `upanel sweep`: sweep.csv, no history.csv) draws each
// coefficient of the completed points (final values and cycle means) against each numeric varied
// key, a line per value of the other key when two are varied, into FIGDIR/sweep_Y_vs_X.png.
// A reference CSV (--reference) is overlaid as markers on each chart whose x and y columns it has
// (e.g. Vt_over_c and CL_wind), labelled by its "# label: ..." comment or its file name.
// `--format` (comma-separated, default png): every chart is also written as PDF and/or SVG beside
// its PNG (history_CL_wind.png -> history_CL_wind.pdf, .svg), text as text and lines as lines
// (render::ChartRenderer::RenderVector says what the files hold). The PNG is always written: the
// index page and figures.tsv list it. 3-D views and frames stay PNG.
// Exit status: 0 done; 1 missing inputs or a rendering failure (message on stderr); 2 a usage
// error (an unknown --format).
//
// `upanel run ... --vtk --images [--every N] [--view V] [--size WxH] [--camera ...]` (flags by
// AddRenderRunFlags) attaches the observers MakeRunObservers returns (the image writer encodes
// out_dir/frames.mp4 itself when the run finishes); after the run, FinishRunObservers reports
// what they wrote.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "render/charts.h"
#include "render/image_sequence.h"
#include "render/scene.h"
#include "render/vtk_export.h"
#include "solver/simulation/snapshot.h"

namespace upanel {

struct RenderRunOptions {
  std::string out_dir;                       // the run's output folder
  bool vtk = false;                          // VTK series into out_dir/vtk (run.pvd, ...)
  bool images = false;                       // PNG frames into out_dir/frames (+ frames.mp4)
  int every = 1;                             // every N-th step
  render::ViewPreset view = render::ViewPreset::kIso;
  std::optional<render::CameraPose> camera;  // replaces `view`
  int width = 1024, height = 768;            // frame size [pixels]
  bool view_given = false, size_given = false;  // set on the command line (wins over the case)
  std::string case_name;                     // for the frames' caption
  std::vector<std::string> component_names;  // VTK block names, by component index
};

struct RenderCommandOptions {
  std::string run_dir;
  std::string out_dir;                       // "" -> run_dir/figures
  bool vtk = false, images = false;
  int every = 1;
  // Empty: the run's case.yaml outputs.view / camera / image_size (the run folder's case.yaml is
  // read by the solver's LoadCase; a folder without one gets the case defaults, iso and 1024x768).
  std::string view;
  std::string size;
  std::string camera;                        // "" -> the view preset
  std::string colour_by = "cp";              // the 3-D views' surface quantity (SurfaceQuantity)
  std::string surface_range;                 // its colour range: "" automatic, else "MIN,MAX"
  bool inset = false;                        // the lift history with the 3-D view inset too
  std::vector<std::string> references;
  std::string format = "png";                // charts: "png" plus any of "pdf", "svg"
};

// `--format` text ("png,pdf,svg", any order, at least one entry) -> the vector copies to write
// beside each chart's PNG (png itself adds none: the PNG is always written). False with a message
// naming the first unknown entry.
bool ParseChartFormats(const std::string& text, std::vector<render::VectorFormat>* vector_formats,
                       std::string* error);

// Registers `render`; after a successful parse of `upanel render ...`, *run is set to a function
// that makes the figures and returns the exit status.
// Also registers `upanel index OUT DIR...`, which gathers the figures that `upanel render` listed
// in each DIR/figures/figures.tsv into one OUT/index.html (the gallery's page).
void AddRenderCommand(CLI::App& app, std::function<int()>* run);

struct IndexCommandOptions {
  std::string out_dir;
  std::vector<std::string> run_dirs;
  std::string title = "upanel gallery: Katz & Maskew (1988) figures";
};
int IndexCommand(const IndexCommandOptions& options);

// PNGs of a fit table written by `upanel fit` (fit_KIND.csv): for each fitted column, the data as
// markers and the fitted curve as a line, into out_dir/fit_KIND_COLUMN.png, and a copy of each in
// `vector_formats` beside it (fit_KIND_COLUMN.pdf, .svg; ParseChartFormats reads a --format).
// *written gets the names of the files written, each PNG followed by its copies. 0 on success.
int WriteFitFigures(const std::string& fit_csv, const std::string& out_dir,
                    std::vector<std::string>* written, std::string* error,
                    const std::vector<render::VectorFormat>& vector_formats = {});
int RenderCommand(const RenderCommandOptions& options);

// Adds --vtk, --images, --every, --view, --size and --camera to `upanel run`, filling *options (which must
// outlive the parse); out_dir, case_name and component_names are the caller's to fill.
void AddRenderRunFlags(CLI::App* run_command, RenderRunOptions* options);
// The observers of `upanel run --vtk --images`, each null when its flag is not set; typed, so that
// the report after the run reads each writer's results directly.
struct RunObservers {
  std::unique_ptr<render::VtkSeriesWriter> vtk;
  std::unique_ptr<render::ImageSequenceWriter> images;  // encodes out_dir/frames.mp4 in OnFinish
  std::vector<SimulationObserver*> List() const;        // the non-null ones, for RunOptions
};
// Throws std::runtime_error when the offscreen renderer cannot be made (the message says why).
RunObservers MakeRunObservers(const RenderRunOptions& options);
// After the run: one line per writer saying what it wrote (the frames and the movie, which needs
// ffmpeg on PATH), or what went wrong; *ok is false when a writer or the movie failed.
std::vector<std::string> FinishRunObservers(const RunObservers& observers, bool* ok);

// A case file's outputs.camera (6, 9 or 10 numbers, as LoadCase checked them): position, focal
// point [, view up [, view angle]].
render::CameraPose CaseCamera(const std::vector<double>& camera);

// "WxH" -> width, height (each 16..16384). False for anything else.
bool ParseImageSize(const std::string& text, int* width, int* height);

}  // namespace upanel

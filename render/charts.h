// 2-D plots as PNG (vtkChartXY, drawn offscreen): curves of a run with reference data overlaid
// as markers, a legend, axis titles with units, and text in DejaVu Sans (text_style.h).
// The same charts as vector files (PDF, SVG) for reports: RenderVector, through VTK's GL2PS
// exporter, from the same offscreen window.
//
// The generic part is ChartSeries + ChartOptions -> RenderChart / WriteChartPng. The figure
// builders below turn upanel's output tables into a ChartSpec:
//   HistoryChart          a history.csv column against another (CL against V t / c, ...)
//   HysteresisChart       CL or Cm against alpha over a pitch/heave cycle
//   SpanwiseLoadingChart  sections.csv: section cl (or cd, cm) against the span station
//   ChordwiseCpChart      chordwise.csv at one station: -Cp against x/c, upper and lower
//   SpanwiseCpChart       spanwise.csv at one body x station: -Cp against y / s(x), upper
//                         and lower of each wing
//   RotorChordwiseCpChart rotor_chordwise.csv at one r/R: -Cp on the local speed against x/c,
//                         upper and lower of each blade
//   SweepChart            sweep.csv: a coefficient of the completed points against a varied
//                         value, one line per value of another varied key
// Each takes reference data (published curves, experiments), drawn as markers.
#pragma once

#include <array>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/image.h"
#include "solver/case_io/csv_table.h"
#include "solver/case_io/output_schema.h"

namespace upanel::render {

struct ChartSeries {
  enum class Style { kLine, kMarkers, kLineAndMarkers };
  std::string label;                  // legend entry
  std::vector<double> x, y;           // same length; pairs with a NaN are left out
  Style style = Style::kLine;
  std::optional<Rgb> colour;          // default: the palette, by series index
  double width = 2.0;                 // line width [pixels]
  double marker_size = 9.0;           // [pixels]
};

struct AxisRange {
  double min = 0.0, max = 1.0;
};

struct ChartOptions {
  int width = 1000, height = 700;     // [pixels]
  std::string title;
  std::string x_title, y_title;       // with units, e.g. "α [deg]"
  std::optional<AxisRange> x_range, y_range;  // absent: the data's range padded by 3 % a side
  bool legend = true;
  bool grid = true;
  std::string font_file;              // empty: DejaVu Sans
  int font_size = 0;                  // labels [points]; 0: 2.4 % of the height

  bool IsValid(std::string* error) const;
};

// Where the plot area was drawn (row 0 at the top, continuous pixel coordinates) and the axis
// ranges it shows: ToPixel maps a data point to the picture.
struct ChartLayout {
  double left = 0.0, right = 0.0, top = 0.0, bottom = 0.0;
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 1.0;
  std::array<double, 2> ToPixel(double x, double y) const {
    return {left + (x - x_min) / (x_max - x_min) * (right - left),
            bottom - (y - y_min) / (y_max - y_min) * (bottom - top)};
  }
};

struct ChartSpec {
  ChartOptions options;
  std::vector<ChartSeries> series;
};

// A chart as a vector file: text stays text, lines stay lines (GL2PS, see RenderVector).
enum class VectorFormat { kPdf, kSvg };
// "pdf" / "svg" (lower case, no dot) and back.
bool ParseVectorFormat(const std::string& name, VectorFormat* format);
const char* VectorFormatExtension(VectorFormat format);

// Keeps one offscreen context for many charts (resized as needed). Not thread-safe.
class ChartRenderer {
 public:
  static std::unique_ptr<ChartRenderer> Create(std::string* error);
  ~ChartRenderer();
  ChartRenderer(const ChartRenderer&) = delete;
  ChartRenderer& operator=(const ChartRenderer&) = delete;

  // `layout` may be null. False with a message for invalid options or no data at all.
  bool Render(const ChartSpec& chart, RgbImage* image, ChartLayout* layout, std::string* error);
  bool RenderPng(const ChartSpec& chart, const std::string& path, ChartLayout* layout,
                 std::string* error);
  // The chart as PDF or SVG at `path` (written under a temporary name, then renamed: see
  // atomic_path.h), drawn by the same window as Render and exported by VTK's
  // vtkOpenGLGL2PSExporter, uncompressed. What the file holds, with Debian 12's VTK 9.1 and its
  // system gl2ps 1.4.2:
  // - lines, markers, axes and grid as vector paths, cut at the axis ranges as the picture is
  //   (the export has no clipping of its own); every label as text (SVG <text>, PDF "(...) Tj"),
  //   placed where VTK measured it in DejaVu Sans but named Helvetica (regular, the title too),
  //   which the viewer supplies;
  // - SVG text is UTF-8 as given. PDF text uses an 8-bit base-14 font, so labels are written
  //   in ASCII: Greek letters spelled out ("α [deg]" -> "alpha [deg]"), "²" as "^2", other
  //   characters beyond ASCII as '?';
  // - the white background: in SVG a rectangle; in PDF the exporter always paints the window
  //   background as an uncompressed RGB image below the vector layer (VTK's OpenGL2 exporter
  //   does so whatever DrawBackground says), width x height x 3 bytes: about 2.1 MB for a
  //   1000 x 700 chart, all white. Debian's gl2ps has no zlib, so CompactPdf (pdf_compact.h)
  //   deflates that image afterwards (about 15 kB a chart); the page content stays plain.
  // False with a message for invalid options, no data, or a failed export (VTK's message).
  bool RenderVector(const ChartSpec& chart, const std::string& path, VectorFormat format,
                    std::string* error);

 private:
  struct Impl;
  explicit ChartRenderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// One chart with a context of its own (about 0.1-0.3 s more than through a kept ChartRenderer).
bool WriteChartPng(const ChartSpec& chart, const std::string& path, ChartLayout* layout,
                   std::string* error);

// Reference data drawn as markers.
struct ReferenceCurve {
  std::string label;                  // e.g. "Katz & Maskew (1988), Fig. 10"
  std::vector<double> x, y;
};
// Reads a reference CSV: columns `x_column` and `y_column`; the label is the first comment line
// "label: ..." when there is one, else the file's stem. False with a message.
bool ReadReferenceCurve(const std::string& path, const std::string& x_column,
                        const std::string& y_column, ReferenceCurve* curve, std::string* error);

// An axis title with units for a column name. Columns of upanel's tables take their unit from the
// output schema (output_schema.h) and a label from render's list or their name: "alpha_deg" ->
// "α [deg]", "Vt_over_c" -> "V t / c [-]", "CL_wind" -> "CL, wind axes [-]", "span_station_m" ->
// "span station [m]"; other names (reference data, fit tables) get their unit suffix turned into
// brackets ("phase_deg" -> "phase [deg]").
std::string ColumnTitle(const std::string& column);

// y_columns against x_column, one line each; `references` as markers.
ChartSpec HistoryChart(const CsvTable& history, const std::string& x_column,
                       const std::vector<std::string>& y_columns,
                       const std::vector<ReferenceCurve>& references = {});
// `coefficient` (e.g. "CL_wind", "CL", "Cm_pitch") against alpha_column over the rows with
// time >= from_time [s] (skip the starting transient).
ChartSpec HysteresisChart(const CsvTable& history, const std::string& coefficient,
                          const std::vector<ReferenceCurve>& references = {},
                          double from_time = -std::numeric_limits<double>::infinity(),
                          const std::string& alpha_column = columns::kAlpha.name);
// `quantity` ("cl", "cd", "cm_c4", "cl_ref") against `x_column` (span_station_m, or r_over_R in
// a case with a rotor), one line per component, of the table's last step; components without a
// finite x (r_over_R off rotor blades) are left out.
ChartSpec SpanwiseLoadingChart(const CsvTable& sections,
                               const std::string& quantity = columns::kSectionCl.name,
                               const std::vector<ReferenceCurve>& references = {},
                               const std::string& x_column = columns::kSpanStation.name);
// -Cp against x/c at the station nearest `station_m` (chordwise.csv's station_m), of the last
// step: the upper and the lower surface as two lines.
ChartSpec ChordwiseCpChart(const CsvTable& chordwise, double station_m,
                           const std::vector<ReferenceCurve>& references = {});
// -cp_local against x/c at the r/R nearest `r_over_R` (rotor_chordwise.csv's r_over_R), of the
// last step: the upper and the lower surface of each blade. `references` are drawn as they
// come, as -Cp (RadialStationReferences gives them so).
ChartSpec RotorChordwiseCpChart(const CsvTable& rotor_chordwise, double r_over_R,
                                const std::vector<ReferenceCurve>& references = {});
// sweep.csv (solver/case_io/sweep_table.h): `y_column` of the completed points against
// `x_column` (a varied key), sorted by x, lines with markers; with `group_column` (another varied
// key) one line per distinct value of it, labelled "KEY = VALUE". Points whose x is not a number
// are left out.
ChartSpec SweepChart(const CsvTable& sweep, const std::string& x_column, const std::string& y_column,
                     const std::string& group_column = "",
                     const std::vector<ReferenceCurve>& references = {});

// Reference -Cp at one radial station, from a table with columns r_over_R, surface, x_over_c and
// minus_Cp (the way rotor experiments tabulate it, e.g. Caradonna & Tung's Table 17): its rows
// whose r_over_R is within 1e-6 of `r_over_R`, one curve per surface, labelled "LABEL, SURFACE"
// (LABEL as ReadReferenceCurve takes it). Empty when a column or the station is missing.
std::vector<ReferenceCurve> RadialStationReferences(const CsvTable& table, double r_over_R);

// -Cp against y / s(x) at the body x station nearest `x_station_m` (spanwise.csv), of the last
// step: the upper and the lower surface of each component, one line each. `references` are drawn
// as they come, as -Cp (SpanwiseReferences gives them so).
ChartSpec SpanwiseCpChart(const CsvTable& spanwise, double x_station_m,
                          const std::vector<ReferenceCurve>& references = {});
// Another run's spanwise.csv (another grid or time step) as reference curves at the x station
// within 1e-6 m of `x_station_m`: one per component and surface, as -Cp against y / s, labelled
// from the table's "label:" comment, else its case name ("case 'NAME'" in upanel's title line),
// else the file's stem. Empty when a column or the station is missing.
std::vector<ReferenceCurve> SpanwiseReferences(const CsvTable& table, double x_station_m);

}  // namespace upanel::render

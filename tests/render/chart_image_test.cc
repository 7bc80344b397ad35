// 2-D charts drawn offscreen: a curve's pixels follow its data (y = x lies on the diagonal of
// the plot area), reference markers land where their data are, and the figure builders turn
// upanel's tables into the right series with unit-carrying titles.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "render/charts.h"
#include "solver/case_io/csv_table.h"
#include "tests/render/render_test_support.h"

namespace upanel::render {
namespace {

namespace fs = std::filesystem;

bool Dark(const Rgb& c) { return c[0] + c[1] + c[2] < 250; }

ChartSpec Diagonal() {
  ChartSpec spec;
  spec.options.width = 800;
  spec.options.height = 600;
  spec.options.title = "y = x";
  spec.options.x_title = "x [m]";
  spec.options.y_title = "y [m]";
  spec.options.x_range = AxisRange{0.0, 1.0};
  spec.options.y_range = AxisRange{0.0, 1.0};
  spec.options.grid = false;
  spec.options.legend = false;
  ChartSeries line;
  line.label = "y = x";
  line.colour = Rgb{0, 0, 0};
  for (int i = 0; i <= 200; ++i) {
    line.x.push_back(i / 200.0);
    line.y.push_back(i / 200.0);
  }
  spec.series.push_back(line);
  return spec;
}

TEST(ChartImage, LineOfYEqualsXLiesOnTheDiagonalOfThePlotArea) {
  ASSERT_EQ(std::getenv("DISPLAY"), nullptr);
  const fs::path dir = testing::FreshDirectory("chart_diagonal");
  std::string error;
  auto charts = ChartRenderer::Create(&error);
  ASSERT_NE(charts, nullptr) << error;
  RgbImage image;
  ChartLayout layout;
  ASSERT_TRUE(charts->Render(Diagonal(), &image, &layout, &error)) << error;
  WritePng(image, (dir / "diagonal.png").string(), &error);
  ASSERT_EQ(image.width, 800);
  ASSERT_EQ(image.height, 600);
  // The plot area is most of the picture and shows the fixed ranges.
  EXPECT_GT(layout.right - layout.left, 500);
  EXPECT_GT(layout.bottom - layout.top, 350);
  EXPECT_DOUBLE_EQ(layout.x_min, 0.0);
  EXPECT_DOUBLE_EQ(layout.x_max, 1.0);

  // Every dark pixel strictly inside the plot area (axes excluded) is within 3 px of the line
  // from (0, 0) to (1, 1) in pixels, and every column has the line within 3 px of its row.
  const auto p0 = layout.ToPixel(0.0, 0.0), p1 = layout.ToPixel(1.0, 1.0);
  const double dx = p1[0] - p0[0], dy = p1[1] - p0[1], length = std::hypot(dx, dy);
  const int x0 = static_cast<int>(layout.left) + 6, x1 = static_cast<int>(layout.right) - 6;
  const int y0 = static_cast<int>(layout.top) + 6, y1 = static_cast<int>(layout.bottom) - 6;
  int dark = 0, off_line = 0, columns = 0, covered = 0;
  double worst = 0.0;
  for (int x = x0; x < x1; ++x) {
    const double expected_row = p0[1] + (x + 0.5 - p0[0]) * dy / dx;
    bool hit = false;
    for (int y = y0; y < y1; ++y) {
      if (!Dark(image.At(x, y))) continue;
      ++dark;
      const double distance = std::abs((x + 0.5 - p0[0]) * dy - (y + 0.5 - p0[1]) * dx) / length;
      worst = std::max(worst, distance);
      off_line += distance > 3.0;
      hit = hit || std::abs(y + 0.5 - expected_row) <= 3.0;
    }
    if (expected_row > y0 && expected_row < y1) {
      ++columns;
      covered += hit;
    }
  }
  std::printf("diagonal: %d dark pixels in the plot area, farthest %.2f px from y = x; line found "
              "in %d of %d columns\n", dark, worst, covered, columns);
  EXPECT_GT(dark, 400);
  EXPECT_EQ(off_line, 0) << "farthest dark pixel " << worst << " px from the line";
  EXPECT_GE(covered, columns - 2);
  // Text (title, axis titles, tick labels) is drawn outside the plot area.
  int text = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < static_cast<int>(layout.left) - 4; ++x) text += Dark(image.At(x, y));
  EXPECT_GT(text, 100) << "no y-axis labels or title";
}

TEST(ChartImage, ReferenceMarkersLandWhereTheirDataAre) {
  const fs::path dir = testing::FreshDirectory("chart_markers");
  ChartSpec spec = Diagonal();
  spec.options.legend = true;
  ChartSeries markers;
  markers.label = "reference";
  markers.style = ChartSeries::Style::kMarkers;
  markers.colour = Rgb{220, 0, 0};
  markers.marker_size = 12.0;
  markers.x = {0.2, 0.5, 0.8};
  markers.y = {0.7, 0.2, 0.4};
  spec.series.push_back(markers);
  std::string error;
  RgbImage image;
  ChartLayout layout;
  auto charts = ChartRenderer::Create(&error);
  ASSERT_TRUE(charts->Render(spec, &image, &layout, &error)) << error;
  WritePng(image, (dir / "markers.png").string(), &error);
  const auto red = [&](int x, int y) {
    const Rgb c = image.At(x, y);
    return c[0] > 150 && c[1] < 90 && c[2] < 90;
  };
  for (std::size_t i = 0; i < markers.x.size(); ++i) {
    const auto p = layout.ToPixel(markers.x[i], markers.y[i]);
    int near = 0;
    for (int y = int(p[1]) - 4; y <= int(p[1]) + 4; ++y)
      for (int x = int(p[0]) - 4; x <= int(p[0]) + 4; ++x) near += red(x, y);
    EXPECT_GT(near, 20) << "marker " << i << " at pixel " << p[0] << ", " << p[1];
  }
  // No red far from the markers inside the plot area except the legend's sample (top right).
  int stray = 0;
  for (int y = int(layout.top) + 100; y < int(layout.bottom) - 4; ++y) {
    for (int x = int(layout.left) + 4; x < int(layout.right) - 4; ++x) {
      bool near_marker = false;
      for (std::size_t i = 0; i < markers.x.size(); ++i) {
        const auto p = layout.ToPixel(markers.x[i], markers.y[i]);
        near_marker = near_marker || (std::abs(x - p[0]) < 10 && std::abs(y - p[1]) < 10);
      }
      stray += !near_marker && red(x, y);
    }
  }
  EXPECT_EQ(stray, 0);
}

TEST(ChartImage, ColumnTitlesCarryUnits) {
  EXPECT_EQ(ColumnTitle("alpha_deg"), "\u03b1 [deg]");
  EXPECT_EQ(ColumnTitle("Vt_over_c"), "V t / c [-]");
  EXPECT_EQ(ColumnTitle("CL_wind"), "CL, wind axes [-]");
  EXPECT_EQ(ColumnTitle("span_station_m"), "span station [m]");
  EXPECT_EQ(ColumnTitle("psi_rate_deg_s"), "psi rate [deg/s]");
  EXPECT_EQ(ColumnTitle("local_speed_m_s"), "local speed [m/s]");
}

TEST(ChartImage, FigureBuildersMakeTheRightSeries) {
  std::istringstream history_text(
      "# a pitching run\n"
      "step,time_s,Vt_over_c,alpha_deg,CL_wind,Cm_pitch\n"
      "1,0.1,1,0,0.0,0.0\n2,0.2,2,5,0.5,-0.01\n3,0.3,3,10,1.0,-0.02\n"
      "4,0.4,4,5,0.6,-0.01\n");
  const CsvTable history = CsvTable::Parse(history_text, "history.csv");
  std::string error;
  ReferenceCurve ref{"Theodorsen", {0, 10}, {0, 1.1}};
  const ChartSpec h = HistoryChart(history, "Vt_over_c", {"CL_wind"}, {ref});
  ASSERT_EQ(h.series.size(), 2u);
  EXPECT_EQ(h.series[0].y, (std::vector<double>{0.0, 0.5, 1.0, 0.6}));
  EXPECT_EQ(h.series[1].style, ChartSeries::Style::kMarkers);
  EXPECT_EQ(h.options.x_title, "V t / c [-]");
  const ChartSpec loop = HysteresisChart(history, "CL_wind", {}, 0.25);
  ASSERT_EQ(loop.series.size(), 1u);
  EXPECT_EQ(loop.series[0].x, (std::vector<double>{10, 5}));  // rows with t >= 0.25 s
  EXPECT_EQ(loop.options.x_title, "\u03b1 [deg]");

  std::istringstream chordwise_text(
      "step,time_s,component,station_m,strip_station_m,surface,x_over_c,cp\n"
      "9,1,0,0.5,0.45,lower,0.5,0.2\n9,1,0,0.5,0.45,upper,0.5,-0.8\n"
      "9,1,0,1.5,1.45,upper,0.5,-0.6\n");
  const CsvTable chordwise = CsvTable::Parse(chordwise_text, "chordwise.csv");
  const ChartSpec cp = ChordwiseCpChart(chordwise, 0.4);
  ASSERT_GE(cp.series.size(), 2u);
  EXPECT_EQ(cp.series[0].y, std::vector<double>{0.8});   // upper, -Cp
  EXPECT_EQ(cp.series[1].y, std::vector<double>{-0.2});  // lower
  const fs::path dir = testing::FreshDirectory("chart_builders");
  auto charts = ChartRenderer::Create(&error);
  ASSERT_NE(charts, nullptr) << error;
  ASSERT_TRUE(charts->RenderPng(h, (dir / "history.png").string(), nullptr, &error)) << error;
  ASSERT_TRUE(charts->RenderPng(loop, (dir / "loop.png").string(), nullptr, &error)) << error;
  EXPECT_TRUE(fs::is_regular_file(dir / "history.png"));
}

TEST(ChartImage, RotorBladesAgainstRadiusWithTheReferenceAtTheirStation) {
  // sections.csv of a case with a rotor and a wing: the wing's r_over_R is nan, so against r/R
  // only the blade is drawn.
  std::istringstream sections_text(
      "step,time_s,component,span_station_m,cl,r_over_R\n"
      "5,1,wing,0.5,0.4,nan\n5,1,main.blade1,0.6,0.3,0.5\n5,1,main.blade1,1.08,0.35,0.9\n");
  const CsvTable sections = CsvTable::Parse(sections_text, "sections.csv");
  const ChartSpec spanwise = SpanwiseLoadingChart(sections, "cl", {}, "r_over_R");
  ASSERT_EQ(spanwise.series.size(), 1u);
  EXPECT_EQ(spanwise.series[0].x, (std::vector<double>{0.5, 0.9}));
  EXPECT_EQ(spanwise.options.x_title, "r / R [-]");

  std::istringstream cut_text(
      "step,time_s,component,r_over_R,surface,x_over_c,cp_local\n"
      "5,1,main.blade1,0.5,lower,0.5,0.1\n5,1,main.blade1,0.5,upper,0.5,-0.7\n"
      "5,1,main.blade2,0.5,upper,0.5,-0.69\n5,1,main.blade1,0.96,upper,0.5,-0.4\n");
  const CsvTable cut = CsvTable::Parse(cut_text, "rotor_chordwise.csv");
  // A table 17 of two stations: only the asked one's points, one curve per surface, as -Cp.
  std::istringstream table_text(
      "# label: Table 17\n"
      "r_over_R,surface,x_over_c,minus_Cp\n"
      "0.50,upper,0.1,0.8\n0.50,lower,0.2,0.1\n0.96,upper,0.1,0.9\n0.50,upper,0.3,0.5\n");
  const CsvTable table17 = CsvTable::Parse(table_text, "table17.csv");
  const std::vector<ReferenceCurve> at_half = RadialStationReferences(table17, 0.5);
  ASSERT_EQ(at_half.size(), 2u);
  EXPECT_EQ(at_half[0].label, "Table 17, upper");
  EXPECT_EQ(at_half[0].x, (std::vector<double>{0.1, 0.3}));
  EXPECT_EQ(at_half[0].y, (std::vector<double>{0.8, 0.5}));
  EXPECT_EQ(at_half[1].y, std::vector<double>{0.1});
  EXPECT_TRUE(RadialStationReferences(table17, 0.68).empty());
  EXPECT_TRUE(RadialStationReferences(sections, 0.5).empty());  // not a table of -Cp

  const ChartSpec cp = RotorChordwiseCpChart(cut, 0.49, at_half);
  ASSERT_EQ(cp.series.size(), 3u + 2u);  // blade 1 upper and lower, blade 2 upper; the references
  EXPECT_EQ(cp.series[0].label, "main.blade1, upper (upanel)");
  EXPECT_EQ(cp.series[0].y, std::vector<double>{0.7});   // -cp_local
  EXPECT_EQ(cp.series[1].y, std::vector<double>{-0.1});
  EXPECT_EQ(cp.series[3].y, (std::vector<double>{0.8, 0.5}));  // references as given, -Cp
  EXPECT_EQ(cp.options.title, "chordwise pressure at r/R 0.5");
}

// spanwise.csv at a body x station: each side of each wing as -Cp against y/s; another run's table
// as references at the same station, labelled by its case name.
TEST(ChartImage, SpanwiseCpWithAnotherGridAsReference) {
  const std::string head =
      "step,time_s,component,x_station_m,span_station_m,y_over_semispan,semispan_m,station_x_over_c,"
      "surface,cp\n";
  std::istringstream fine_text(
      "# upanel 0.1.0 spanwise Cp of case 'fine' at the last step\n" + head +
      "9,1,delta,0.5,-0.1,-0.8,0.125,0.2,upper,-1.2\n9,1,delta,0.5,-0.1,-0.8,0.125,0.2,lower,0.3\n"
      "9,1,delta,0.5,0.1,0.8,0.125,0.2,upper,-1.1\n9,1,delta,0.5,0.1,0.8,0.125,0.2,lower,0.25\n"
      "9,1,delta,0.8,0.1,0.5,0.2,0.4,upper,-0.9\n");
  const CsvTable fine = CsvTable::Parse(fine_text, "fine/spanwise.csv");
  std::istringstream coarse_text("# upanel 0.1.0 spanwise Cp of case 'coarse grid' at the last step\n" +
                                 head + "5,1,delta,0.5,0.08,0.64,0.125,0.3,upper,-1.0\n"
                                 "5,1,delta,0.5,0.08,0.64,0.125,0.3,lower,0.2\n");
  const CsvTable coarse = CsvTable::Parse(coarse_text, "coarse/spanwise.csv");
  const std::vector<ReferenceCurve> refs = SpanwiseReferences(coarse, 0.5);
  ASSERT_EQ(refs.size(), 2u);
  EXPECT_EQ(refs[0].label, "coarse grid, upper");
  EXPECT_EQ(refs[0].x, std::vector<double>{0.64});
  EXPECT_EQ(refs[0].y, std::vector<double>{1.0});  // as -Cp
  EXPECT_EQ(refs[1].y, std::vector<double>{-0.2});
  EXPECT_TRUE(SpanwiseReferences(coarse, 0.8).empty());
  const ChartSpec cp = SpanwiseCpChart(fine, 0.45, refs);
  ASSERT_EQ(cp.series.size(), 4u);
  EXPECT_EQ(cp.series[0].label, "upper surface (upanel)");
  EXPECT_EQ(cp.series[0].x, (std::vector<double>{-0.8, 0.8}));
  EXPECT_EQ(cp.series[0].y, (std::vector<double>{1.2, 1.1}));
  EXPECT_EQ(cp.series[1].y, (std::vector<double>{-0.3, -0.25}));
  EXPECT_EQ(cp.series[2].label, "coarse grid, upper");
  EXPECT_EQ(cp.options.title, "spanwise pressure at body x 0.5 m");
}

TEST(ChartImage, NoDataIsAnErrorNotABlankPicture) {
  ChartSpec spec;
  ChartSeries empty;
  empty.x = {NAN};
  empty.y = {1.0};
  spec.series.push_back(empty);
  std::string error;
  RgbImage image;
  auto charts = ChartRenderer::Create(&error);
  EXPECT_FALSE(charts->Render(spec, &image, nullptr, &error));
  EXPECT_NE(error.find("no finite data"), std::string::npos) << error;
}

}  // namespace
}  // namespace upanel::render

// The chordwise-convergence figure of issue 7 (not a paper figure): the steady lift slope of AR 8
// rectangular wings against the chordwise panel count, thick (NACA 0006, NACA 0012; panels per
// surface) and thin (a flat sheet; panels per strip), with Tuck's flat-plate value for reference.
// Writes OUT/chordwise_convergence.csv and OUT/figures/chordwise_convergence.png with the
// figures.tsv manifest that `upanel index` gathers into the gallery page.
//
//   upanel-gallery-chordwise OUT [--coarse]
//
// --coarse (CTest): 4 and 8 panels on 8 spanwise panels per half instead of 4 to 40 on 16.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "render/atomic_path.h"
#include "render/charts.h"
#include "render/gallery_index.h"
#include "solver/geometry/wing_builder.h"
#include "solver/simulation/simulation.h"

namespace {

using namespace upanel;

constexpr double kTuckAr8 = 4.5861;  // gallery/chordwise_convergence/README.md (Tuck, AR 8)

struct WingKind {
  std::string label;
  bool thin;
  std::string naca;  // empty: flat
};

double LiftSlope(const WingKind& kind, int chordwise, int spanwise_half) {
  WingPlanform p;
  p.span = 8.0;
  p.root_chord = 1.0;
  p.thin = kind.thin;
  p.airfoil = kind.naca.empty() ? Airfoil::FlatPlate() : Airfoil::Naca4(kind.naca, 200);
  WingOptions o = p.ToWingOptions();
  o.chordwise_intervals = chordwise;
  o.spanwise_intervals = {spanwise_half};
  o.spanwise_spacing = Spacing::kCosine;
  MotionOptions mo;
  mo.speed = 1.0;
  mo.alpha = 4.0 * kPi / 180.0;
  SimulationOptions so;
  so.steps = 1;
  Simulation sim(WingBuilder(o).Build(), Motion(mo), so);
  // The normal-force slope: a flat sheet's pressure has no leading-edge suction (README).
  return sim.SolveSteady().total.force_body.z() / std::sin(mo.alpha);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s OUT [--coarse]\n", argv[0]);
    return 2;
  }
  const std::filesystem::path out = argv[1];
  const bool coarse = argc > 2 && std::string(argv[2]) == "--coarse";
  const std::vector<int> counts = coarse ? std::vector<int>{4, 8} : std::vector<int>{4, 6, 8, 12, 20, 40};
  const int spanwise = coarse ? 8 : 16;
  const std::vector<WingKind> kinds = {
      {"thin flat sheet", true, ""}, {"NACA 0006", false, "0006"}, {"NACA 0012", false, "0012"}};
  std::error_code ec;
  std::filesystem::create_directories(out / "figures", ec);
  if (ec) {
    std::fprintf(stderr, "upanel-gallery-chordwise: cannot create %s: %s\n", out.c_str(),
                 ec.message().c_str());
    return 1;
  }

  render::ChartSpec chart;
  chart.options.title = "AR 8 rectangular wings, steady, 4 deg";
  chart.options.x_title = "chordwise panels (per surface; per strip on the sheet)";
  chart.options.y_title = "C_N / sin α [1/rad]";
  std::string table = "# Steady normal-force slope C_N / sin(alpha) [1/rad] of AR 8 rectangular wings, " +
                      std::to_string(spanwise) + " cosine spanwise panels per half span, alpha 4 deg;\n"
                      "# Tuck's flat-plate lifting-surface value for AR 8: 4.5861 (README.md).\n"
                      "chordwise_panels";
  for (const WingKind& k : kinds) table += ",CLa_" + std::string(k.thin ? "thin" : "naca" + k.naca);
  table += "\n";
  std::vector<std::vector<double>> values(kinds.size());
  for (int n : counts) {
    table += std::to_string(n);
    for (size_t i = 0; i < kinds.size(); ++i) {
      try {
        values[i].push_back(LiftSlope(kinds[i], n, spanwise));
      } catch (const std::exception& e) {
        std::fprintf(stderr, "upanel-gallery-chordwise: %s, %d panels: %s\n", kinds[i].label.c_str(), n,
                     e.what());
        return 1;
      }
      char cell[32];
      std::snprintf(cell, sizeof cell, ",%.6f", values[i].back());
      table += cell;
    }
    table += "\n";
  }
  for (size_t i = 0; i < kinds.size(); ++i) {
    render::ChartSeries s;
    s.label = kinds[i].label;
    s.style = render::ChartSeries::Style::kLineAndMarkers;
    s.x.assign(counts.begin(), counts.end());
    s.y = values[i];
    chart.series.push_back(s);
  }
  render::ChartSeries tuck;
  tuck.label = "Tuck, flat plate";
  tuck.x = {static_cast<double>(counts.front()), static_cast<double>(counts.back())};
  tuck.y = {kTuckAr8, kTuckAr8};
  chart.series.push_back(tuck);

  std::string error;
  if (!render::WriteTextFileAtomically((out / "chordwise_convergence.csv").string(), table, &error)) {
    std::fprintf(stderr, "upanel-gallery-chordwise: %s\n", error.c_str());
    return 1;
  }
  if (!render::WriteChartPng(chart, (out / "figures" / "chordwise_convergence.png").string(), nullptr,
                             &error)) {
    std::fprintf(stderr, "upanel-gallery-chordwise: %s\n", error.c_str());
    return 1;
  }
  const render::GalleryEntry figure{
      "chordwise_convergence.png", "CL_alpha against chordwise panels, thick and thin AR 8 wings",
      "Steady normal-force slope of AR 8 rectangular wings (16 cosine spanwise panels per half) "
      "against the chordwise count: NACA 0006 and 0012 thick wings (Dirichlet) and a flat "
      "zero-thickness sheet (thin: true, Neumann); Tuck's flat-plate value for comparison.", ""};
  if (!render::WriteFigureManifest((out / "figures").string(), {figure}, &error)) {
    std::fprintf(stderr, "upanel-gallery-chordwise: %s\n", error.c_str());
    return 1;
  }
  std::printf("upanel-gallery-chordwise: wrote %s/chordwise_convergence.csv and figures/\n", out.c_str());
  return 0;
}

// Shared pieces of the render tests: small wings run for a few steps, a snapshot recorder, a
// fresh output folder per test, and pixel statistics of image regions.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "render/image.h"
#include "render/scene.h"
#include "solver/geometry/wing_builder.h"
#include "solver/simulation/simulation.h"

namespace upanel::render::testing {

constexpr double kDeg = kPi / 180.0;

// Keeps a copy of every snapshot it is given.
struct SnapshotRecorder : SimulationObserver {
  std::vector<SimulationSnapshot> snapshots;
  void OnStep(const SimulationSnapshot& s) override { snapshots.push_back(s); }
};

// A rectangular NACA 0012 wing (mirrored), `chordwise` panels per surface, `spanwise_half` per
// half span.
inline Mesh CoarseWing(int chordwise = 6, int spanwise_half = 3, double span = 4.0,
                       const std::string& name = "wing", Vec3 root_le = Vec3::Zero(),
                       double chord = 1.0) {
  WingPlanform p;
  p.name = name;
  p.span = span;
  p.root_chord = chord;
  p.root_leading_edge_body = root_le;
  p.airfoil = Airfoil::Naca4("0012", 40);
  WingOptions o = p.ToWingOptions();
  o.chordwise_intervals = chordwise;
  o.spanwise_intervals = {spanwise_half};
  return WingBuilder(o).Build();
}

// A wing with a tail behind it: two components, "wing" and "tail".
inline Mesh WingAndTail() {
  Mesh mesh = CoarseWing(6, 3, 4.0, "wing");
  mesh.Append(CoarseWing(4, 2, 1.6, "tail", Vec3(3.0, 0.0, 0.0), 0.5));
  return mesh;
}

// Runs `steps` steps of an impulsive start at `alpha_deg` with the observers attached.
inline SimulationSummary RunWing(Mesh mesh, int steps,
                                 const std::vector<SimulationObserver*>& observers,
                                 double alpha_deg = 5.0) {
  MotionOptions mo;
  mo.speed = 10.0;
  mo.alpha = alpha_deg * kDeg;
  SimulationOptions so;
  so.steps = steps;
  so.time_step = 0.025;
  Simulation sim(std::move(mesh), Motion(mo), so);
  for (SimulationObserver* o : observers) sim.AddObserver(o);
  return sim.Run();
}

// An empty folder for one test's outputs, under the build tree.
inline std::filesystem::path FreshDirectory(const std::string& name) {
#ifdef UPANEL_BINARY_DIR
  const std::filesystem::path root = std::filesystem::path(UPANEL_BINARY_DIR) / "test_output" / "render";
#else
  const std::filesystem::path root = std::filesystem::temp_directory_path() / "upanel_render_tests";
#endif
  const std::filesystem::path dir = root / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

struct RegionStats {
  int pixels = 0;
  std::array<double, 3> mean = {0, 0, 0}, stddev = {0, 0, 0};
  int distinct_colours = 0;          // of a coarse 8-level-per-channel quantisation
  int differing_from_background = 0; // pixels not equal to the background colour
};

inline RegionStats Statistics(const RgbImage& image, const PixelRect& r, Rgb background = {255, 255, 255}) {
  RegionStats s;
  std::array<double, 3> sum = {0, 0, 0}, sum2 = {0, 0, 0};
  std::vector<bool> seen(512, false);
  for (int y = std::max(0, r.y0); y < std::min(image.height, r.y1); ++y) {
    for (int x = std::max(0, r.x0); x < std::min(image.width, r.x1); ++x) {
      const Rgb c = image.At(x, y);
      ++s.pixels;
      for (int k = 0; k < 3; ++k) {
        sum[k] += c[k];
        sum2[k] += static_cast<double>(c[k]) * c[k];
      }
      seen[(c[0] >> 5) * 64 + (c[1] >> 5) * 8 + (c[2] >> 5)] = true;
      if (c != background) ++s.differing_from_background;
    }
  }
  if (s.pixels == 0) return s;
  for (int k = 0; k < 3; ++k) {
    s.mean[k] = sum[k] / s.pixels;
    s.stddev[k] = std::sqrt(std::max(0.0, sum2[k] / s.pixels - s.mean[k] * s.mean[k]));
  }
  for (bool b : seen) s.distinct_colours += b;
  return s;
}

inline PixelRect WholeImage(const RgbImage& image) { return {0, 0, image.width, image.height}; }

}  // namespace upanel::render::testing

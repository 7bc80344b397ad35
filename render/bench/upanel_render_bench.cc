// upanel-render-bench: how many 1024 x 768 pictures per second the offscreen renderer makes of
// a wing and its wake (the work an image sequence does per frame: poly data from the snapshot,
// Cp colours, the scene drawn by Mesa's llvmpipe, the frame read back, optionally PNG-encoded).
//
//   upanel-render-bench [--frames N] [--size WxH] [--png DIR] [--panels C S] [--steps N]
//
// Prints the context's renderer, the mesh and wake sizes, the first frame's time (shader
// compilation), and the sustained rate of the following frames.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "render/scene.h"
#include "solver/geometry/wing_builder.h"
#include "solver/simulation/simulation.h"

namespace {

struct LastSnapshot : upanel::SimulationObserver {
  upanel::SimulationSnapshot snapshot;
  void OnStep(const upanel::SimulationSnapshot& s) override { snapshot = s; }
};

double Seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace

int main(int argc, char** argv) {
  unsetenv("DISPLAY");  // proves the point: no X server is needed
  int frames = 20, width = 1024, height = 768, chordwise = 12, spanwise = 12, steps = 30;
  std::string png_dir;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frames" && i + 1 < argc) frames = std::atoi(argv[++i]);
    else if (a == "--size" && i + 1 < argc) std::sscanf(argv[++i], "%dx%d", &width, &height);
    else if (a == "--png" && i + 1 < argc) png_dir = argv[++i];
    else if (a == "--panels" && i + 2 < argc) {
      chordwise = std::atoi(argv[++i]);
      spanwise = std::atoi(argv[++i]);
    } else if (a == "--steps" && i + 1 < argc) steps = std::atoi(argv[++i]);
    else {
      std::fprintf(stderr,
                   "usage: %s [--frames N] [--size WxH] [--png DIR] [--panels C S] [--steps N]\n",
                   argv[0]);
      return 2;
    }
  }

  upanel::WingPlanform planform;
  planform.span = 6.0;
  planform.root_chord = 1.0;
  planform.airfoil = upanel::Airfoil::Naca4("0012", 60);
  upanel::WingOptions wing = planform.ToWingOptions();
  wing.chordwise_intervals = chordwise;
  wing.spanwise_intervals = {spanwise};
  upanel::MotionOptions motion;
  motion.speed = 10.0;
  motion.alpha = 5.0 * upanel::kPi / 180.0;
  upanel::SimulationOptions so;
  so.steps = steps;
  upanel::Simulation sim(upanel::WingBuilder(wing).Build(), upanel::Motion(motion), so);
  LastSnapshot last;
  sim.AddObserver(&last);
  const upanel::SimulationSummary summary = sim.Run();
  if (summary.termination != upanel::Termination::kCompleted) {
    std::fprintf(stderr, "simulation stopped: %s\n", summary.message.c_str());
    return 1;
  }

  upanel::render::SceneOptions options;
  options.width = width;
  options.height = height;
  options.case_name = "render bench";
  std::string error;
  auto scene = upanel::render::SceneRenderer::Create(options, &error);
  if (!scene) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  if (!png_dir.empty()) std::filesystem::create_directories(png_dir);
  std::printf("context: %s\n", scene->ContextDescription().c_str());
  std::printf("scene: %zu body panels, %zu wake panels, %dx%d pixels%s\n",
              last.snapshot.body_panels.size(), last.snapshot.wake_panels.size(), width, height,
              png_dir.empty() ? "" : ", PNG written per frame");

  upanel::render::RgbImage image;
  double first = 0.0, rest = 0.0;
  for (int f = 0; f <= frames; ++f) {
    const auto t0 = std::chrono::steady_clock::now();
    bool ok = scene->Render(last.snapshot, &image, &error);
    if (ok && !png_dir.empty()) {
      char name[64];
      std::snprintf(name, sizeof name, "/frame_%04d.png", f);
      ok = upanel::render::WritePng(image, png_dir + name, &error);
    }
    if (!ok) {
      std::fprintf(stderr, "frame %d: %s\n", f, error.c_str());
      return 1;
    }
    const double t = Seconds(t0, std::chrono::steady_clock::now());
    if (f == 0) first = t;
    else rest += t;
  }
  std::printf("first frame %.3f s; next %d frames %.3f s each: %.2f images/s\n", first, frames,
              rest / frames, frames / rest);
  return 0;
}

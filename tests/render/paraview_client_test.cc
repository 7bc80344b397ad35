// ParaView as a real client of the VTK series: pvbatch opens the run's .pvd and .vtm
// (tests/render/paraview_check.py) and checks the time steps, an array's range and the blocks.
// ParaView comes from tools/setup_paraview.sh (Debian's paraview, its Python modules unpacked
// into a folder); the test is skipped only when pvbatch itself is missing.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>

#include "render/vtk_export.h"
#include "tests/render/render_test_support.h"

namespace upanel::render {
namespace {

namespace fs = std::filesystem;

std::string FindOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':'))
    if (!dir.empty() && access((fs::path(dir) / program).c_str(), X_OK) == 0)
      return (fs::path(dir) / program).string();
  return "";
}

// Where tools/setup_paraview.sh unpacks python3-paraview (same order as the script), or "" when
// ParaView's modules are installed system-wide.
std::string ParaViewPythonPath(std::string* looked_in) {
  std::vector<fs::path> roots;
  if (const char* d = std::getenv("UPANEL_PARAVIEW_PYTHON_DIR")) roots.emplace_back(d);
  roots.emplace_back("/usr/local/lib/upanel/paraview-python");
  if (const char* x = std::getenv("XDG_CACHE_HOME")) roots.push_back(fs::path(x) / "upanel/paraview-python");
  if (const char* h = std::getenv("HOME")) roots.push_back(fs::path(h) / ".cache/upanel/paraview-python");
  for (const fs::path& r : roots) {
    const fs::path p = r / "usr/lib/python3/dist-packages";
    *looked_in += ' ';
    *looked_in += p.string();
    if (fs::is_directory(p / "paraview")) return p.string();
  }
  if (fs::is_directory("/usr/lib/python3/dist-packages/paraview")) return "";
  return "missing";
}

std::string Quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

TEST(ParaViewClient, PvbatchPlaysTheSeriesAndReadsTheMultiBlock) {
  ASSERT_EQ(std::getenv("DISPLAY"), nullptr);
  const std::string pvbatch = FindOnPath("pvbatch");
  if (pvbatch.empty())
    GTEST_SKIP() << "pvbatch is not on PATH: run `bash tools/setup_paraview.sh` (as root) to "
                    "install Debian's paraview and unpack its Python modules";
  std::string looked_in;
  const std::string pythonpath = ParaViewPythonPath(&looked_in);
  ASSERT_NE(pythonpath, "missing")
      << "pvbatch is installed but ParaView's Python modules are not; run `bash "
         "tools/setup_paraview.sh` (looked in" << looked_in << ")";

  const fs::path dir = testing::FreshDirectory("paraview_client");
  VtkExportOptions o;
  o.directory = dir.string();
  o.component_names = {"wing", "tail"};
  VtkSeriesWriter writer(o);
  testing::SnapshotRecorder recorder;
  const SimulationSummary summary = testing::RunWing(testing::WingAndTail(), 3, {&recorder, &writer});
  ASSERT_EQ(summary.termination, Termination::kCompleted) << summary.message;
  ASSERT_TRUE(writer.ok()) << writer.error();

  const SimulationSnapshot& last = recorder.snapshots.back();
  const auto [lo, hi] = std::minmax_element(last.cp.begin(), last.cp.end());
  char range[96];
  std::snprintf(range, sizeof range, "%.17g %.17g", *lo, *hi);
  std::string command = "PYTHONPATH=" + Quoted(pythonpath) + " " + Quoted(pvbatch) + " " +
                        Quoted(std::string(UPANEL_SOURCE_DIR) + "/tests/render/paraview_check.py") +
                        " " + Quoted(writer.CollectionPath()) + " " +
                        Quoted((dir / writer.written().back().multiblock).string()) + " Cp " + range +
                        " 2 " + std::to_string(last.body_panels.size()) + " " +
                        std::to_string(last.wake_panels.size());
  for (const SimulationSnapshot& s : recorder.snapshots) {
    char t[40];
    std::snprintf(t, sizeof t, " %.17g", s.time);
    command += t;
  }
  command += " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) output += buffer.data();
  const int status = pclose(pipe);
  std::printf("%s", output.c_str());
  EXPECT_EQ(status, 0) << command << "\n" << output;
  EXPECT_NE(output.find("PARAVIEW_CHECK_OK"), std::string::npos) << command << "\n" << output;
  EXPECT_EQ(output.find("PARAVIEW_CHECK_FAIL"), std::string::npos) << output;
}

// The script `--vtk` writes beside the series (render/paraview_script.h), run under pvbatch with
// --screenshot: the picture is not blank, holds upanel's Cp colours, and the wake is drawn.
TEST(ParaViewClient, TheWrittenScriptRendersTheLastStepUnderPvbatch) {
  const std::string pvbatch = FindOnPath("pvbatch");
  if (pvbatch.empty()) GTEST_SKIP() << "pvbatch is not on PATH: run `bash tools/setup_paraview.sh`";
  std::string looked_in;
  const std::string pythonpath = ParaViewPythonPath(&looked_in);
  ASSERT_NE(pythonpath, "missing") << "ParaView's Python modules are missing (looked in" << looked_in << ")";

  const fs::path dir = testing::FreshDirectory("paraview_script");
  VtkExportOptions o;
  o.directory = dir.string();
  o.component_names = {"wing", "tail"};
  o.script.case_name = "wing and tail";
  o.script.view = ViewPreset::kIso;
  VtkSeriesWriter writer(o);
  const SimulationSummary summary = testing::RunWing(testing::WingAndTail(), 4, {&writer});
  ASSERT_EQ(summary.termination, Termination::kCompleted) << summary.message;
  ASSERT_TRUE(writer.ok()) << writer.error();
  const fs::path script = dir / kParaViewScriptName;
  ASSERT_TRUE(fs::is_regular_file(script));
  // Debian's ParaView renders through X: a screenshot needs a display, here a virtual one
  // (xvfb, installed by tools/setup.sh), 24 bits deep (its 8-bit default has no GL visual).
  const std::string xvfb_run = FindOnPath("xvfb-run");
  ASSERT_FALSE(xvfb_run.empty()) << "xvfb-run is not on PATH: run `bash tools/setup.sh` (Debian xvfb)";
  const fs::path shot = dir / "shot.png";
  const std::string command = "cd / && PYTHONPATH=" + Quoted(pythonpath) + " timeout 120 " + Quoted(xvfb_run) +
                              " -a -s '-screen 0 1024x768x24' " + Quoted(pvbatch) + " " +
                              Quoted(script.string()) + " --screenshot " + Quoted(shot.string()) +
                              " --size 400x300 2>&1";
  // A fresh Xvfb now and then refuses pvbatch's first GLX connection ("bad X server connection")
  // though it is up (seen in CI runs with the machine loaded by a build beside them, three tries
  // in a row in the eighteenth session; not in ten runs alone): up to five tries, each on a
  // server of its own and two seconds after the last; any other failure fails at once.
  std::string output;
  int status = -1;
  for (int attempt = 0; attempt < 5; ++attempt) {
    if (attempt > 0) std::this_thread::sleep_for(std::chrono::seconds(2));
    FILE* pipe = popen(command.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    output.clear();
    std::array<char, 4096> buffer;
    while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) output += buffer.data();
    status = pclose(pipe);
    if (status == 0 || output.find("bad X server connection") == std::string::npos) break;
  }
  ASSERT_EQ(status, 0) << command << "\n" << output;
  RgbImage image;
  std::string error;
  ASSERT_TRUE(ReadPng(shot.string(), &image, &error)) << error << "\n" << output;
  EXPECT_EQ(image.width, 400);
  EXPECT_EQ(image.height, 300);
  int painted = 0, bluish = 0, reddish = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const auto p = image.At(x, y);
      if (p[0] < 245 || p[1] < 245 || p[2] < 245) ++painted;  // not the white background
      if (p[2] > p[0] + 40) ++bluish;                         // suction (Cp < 0), shaded
      if (p[0] > p[2] + 40) ++reddish;                        // pressure (Cp > 0)
    }
  }
  std::printf("script screenshot: %d painted, %d blue, %d red of %d pixels\n", painted, bluish, reddish,
              image.width * image.height);
  EXPECT_GT(painted, image.width * image.height / 50);
  EXPECT_GT(bluish, 50);
  EXPECT_GT(reddish, 10);
}

}  // namespace
}  // namespace upanel::render

// Offscreen 3-D pictures, rendered with DISPLAY unset: the size asked for, not blank, the scalar
// bar drawn (its box shows the colour map, and is empty without it), the Cp colours where the
// suction peak is, the views, and image sequences with their movie status.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "render/image_sequence.h"
#include "render/scene.h"
#include "tests/render/render_test_support.h"

namespace upanel::render {
namespace {

namespace fs = std::filesystem;
using testing::RegionStats;
using testing::Statistics;

// A wing at 10 degrees after a few steps: a clear suction peak on the upper surface at the LE.
const SimulationSnapshot& WingAtTenDegrees() {
  static const SimulationSnapshot snapshot = [] {
    testing::SnapshotRecorder recorder;
    testing::RunWing(testing::CoarseWing(10, 4, 4.0), 6, {&recorder}, 10.0);
    return recorder.snapshots.back();
  }();
  return snapshot;
}

std::unique_ptr<SceneRenderer> MakeScene(SceneOptions o) {
  std::string error;
  auto scene = SceneRenderer::Create(std::move(o), &error);
  EXPECT_NE(scene, nullptr) << error;
  return scene;
}

int ChannelDistance(const Rgb& a, const Rgb& b) {
  int d = 0;
  for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int(a[k]) - int(b[k])));
  return d;
}

TEST(SceneImage, HasTheRequestedSizeAndIsNotBlank) {
  ASSERT_EQ(std::getenv("DISPLAY"), nullptr);
  for (const auto& [w, h] : {std::pair{640, 360}, std::pair{333, 217}}) {
    SceneOptions o;
    o.width = w;
    o.height = h;
    o.case_name = "size test";
    auto scene = MakeScene(o);
    ASSERT_NE(scene, nullptr);
    RgbImage image;
    std::string error;
    ASSERT_TRUE(scene->Render(WingAtTenDegrees(), &image, &error)) << error;
    EXPECT_EQ(image.width, w);
    EXPECT_EQ(image.height, h);
    ASSERT_EQ(image.rgb.size(), static_cast<std::size_t>(w) * h * 3);
    const RegionStats all = Statistics(image, testing::WholeImage(image));
    // The wing, its wake, the bars and the caption cover a good part of the picture.
    EXPECT_GT(all.differing_from_background, w * h / 20) << w << "x" << h;
    EXPECT_GT(all.distinct_colours, 20);
  }
  // And through a PNG file, read back.
  const fs::path dir = testing::FreshDirectory("scene_png");
  SceneOptions o;
  o.width = 400;
  o.height = 300;
  auto scene = MakeScene(o);
  std::string error;
  ASSERT_TRUE(scene->RenderPng(WingAtTenDegrees(), (dir / "wing.png").string(), &error)) << error;
  RgbImage back;
  ASSERT_TRUE(ReadPng((dir / "wing.png").string(), &back, &error)) << error;
  EXPECT_EQ(back.width, 400);
  EXPECT_EQ(back.height, 300);
}

TEST(SceneImage, ScalarBarBoxShowsTheColourMapAndIsEmptyWithoutIt) {
  const fs::path dir = testing::FreshDirectory("scene_bar");
  const SimulationSnapshot& s = WingAtTenDegrees();
  SceneOptions o;
  o.width = 800;
  o.height = 600;
  // A fixed camera (8 m above the wing, looking down), so that both pictures frame the wing
  // alike and it stays clear of the bar's box.
  CameraPose pose;
  pose.focal_point = s.state.ToInertial(Vec3(0.5, 0.0, 0.0));
  pose.position = pose.focal_point + Vec3(0.0, 0.0, 8.0);
  pose.view_up = -Vec3::UnitX();
  o.camera = pose;
  o.surface_range = ScalarRange::Fixed(-3.0, 1.0);
  o.wake = WakeStyle::kHidden;
  auto with_bar = MakeScene(o);
  o.scalar_bar = false;
  auto without_bar = MakeScene(o);
  RgbImage a, b;
  std::string error;
  ASSERT_TRUE(with_bar->Render(s, &a, &error)) << error;
  ASSERT_TRUE(without_bar->Render(s, &b, &error)) << error;
  WritePng(a, (dir / "with_bar.png").string(), &error);
  WritePng(b, (dir / "without_bar.png").string(), &error);

  const PixelRect box = with_bar->SurfaceBarRect();
  ASSERT_GT(box.x1 - box.x0, 40);
  ASSERT_GT(box.y1 - box.y0, 300);
  const RegionStats bar = Statistics(a, box);
  // Colour strip, labels and title: the box is far from uniform.
  EXPECT_GT(bar.differing_from_background, bar.pixels / 10);
  EXPECT_GT(bar.distinct_colours, 15);
  EXPECT_GT(bar.stddev[0] + bar.stddev[1] + bar.stddev[2], 60.0);
  // The colour strip (saturated pixels) runs from Cp = 1 (red) at the top to -3 (blue) at the
  // bottom, in the map's colours.
  int first = -1, last = -1, column = -1;
  for (int y = box.y0; y < box.y1; ++y) {
    for (int x = box.x0; x < box.x1; ++x) {
      const Rgb c = a.At(x, y);
      if (*std::max_element(c.begin(), c.end()) - *std::min_element(c.begin(), c.end()) < 60)
        continue;
      if (first < 0) first = y, column = x + 3;
      last = y;
    }
  }
  ASSERT_GT(last - first, 250) << "no colour strip in the bar's box";
  EXPECT_LE(ChannelDistance(a.At(column, first + 1), with_bar->SurfaceColour(1.0)), 25);
  EXPECT_LE(ChannelDistance(a.At(column, last - 1), with_bar->SurfaceColour(-3.0)), 25);
  const Rgb middle = a.At(column, (first + last) / 2);
  EXPECT_LE(ChannelDistance(middle, with_bar->SurfaceColour(-1.0)), 25);
  // Without the bar the same box is background.
  const RegionStats empty = Statistics(b, box);
  EXPECT_EQ(empty.differing_from_background, 0);
  // And the wing itself is drawn alike in both.
  EXPECT_GT(Statistics(b, testing::WholeImage(b)).differing_from_background, 20000);
}

TEST(SceneImage, SuctionPeakIsDrawnInTheColourOfItsCp) {
  const fs::path dir = testing::FreshDirectory("scene_suction");
  const SimulationSnapshot& s = WingAtTenDegrees();
  SceneOptions o;
  o.width = 900;
  o.height = 700;
  o.view = ViewPreset::kTop;
  o.surface_range = ScalarRange::Fixed(-3.0, 1.0);
  o.panel_edges = false;
  o.wake = WakeStyle::kHidden;
  o.caption = false;
  auto scene = MakeScene(o);
  RgbImage image;
  std::string error;
  ASSERT_TRUE(scene->Render(s, &image, &error)) << error;
  WritePng(image, (dir / "top.png").string(), &error);

  // 1. Panel by panel on the upper surface facing the camera: the pixel at the centroid has the
  //    map's colour of the panel's Cp (lighting changes it by a few per cent at most).
  int sampled = 0, matching = 0;
  double peak_cp = 1e9;
  Vec3 peak = Vec3::Zero();
  for (std::size_t i = 0; i < s.body_panels.size(); ++i) {
    if (s.normal_inertial[i].z() < 0.97) continue;
    Vec3 c = Vec3::Zero();
    for (int n : s.body_panels[i]) c += s.body_nodes_inertial[n] / 4.0;
    const auto p = scene->ProjectToPixel(c);
    const int x = static_cast<int>(p[0]), y = static_cast<int>(p[1]);
    ASSERT_TRUE(x >= 0 && x < image.width && y >= 0 && y < image.height) << "panel " << i;
    ++sampled;
    matching += ChannelDistance(image.At(x, y), scene->SurfaceColour(s.cp[i])) <= 20;
    if (s.cp[i] < peak_cp) {
      peak_cp = s.cp[i];
      peak = c;
    }
  }
  ASSERT_GT(sampled, 30);
  EXPECT_GE(matching, 0.9 * sampled) << matching << " of " << sampled << " panels";

  // 2. The suction-peak region (upper surface, first 10 % of the chord, across the middle half
  //    of the span) is blue, far from the neutral colour of the aft upper surface.
  ASSERT_LT(peak_cp, -1.0);
  // Regions are given in body axes; the wing has flown away from the origin since t = 0.
  const auto a = scene->ProjectToPixel(s.state.ToInertial(Vec3(0.015, -1.0, 0.05)));
  const auto b = scene->ProjectToPixel(s.state.ToInertial(Vec3(0.10, 1.0, 0.05)));
  const RegionStats le = Statistics(image, {int(std::min(a[0], b[0])), int(std::min(a[1], b[1])),
                                            int(std::max(a[0], b[0])), int(std::max(a[1], b[1]))});
  const auto c = scene->ProjectToPixel(s.state.ToInertial(Vec3(0.75, -1.0, 0.02)));
  const auto d = scene->ProjectToPixel(s.state.ToInertial(Vec3(0.90, 1.0, 0.02)));
  const RegionStats te = Statistics(image, {int(std::min(c[0], d[0])), int(std::min(c[1], d[1])),
                                            int(std::max(c[0], d[0])), int(std::max(c[1], d[1]))});
  std::printf("suction peak: %d of %d upper panels in their Cp colour; LE region RGB %.0f %.0f "
              "%.0f, TE region RGB %.0f %.0f %.0f, peak Cp %.3f\n",
              matching, sampled, le.mean[0], le.mean[1], le.mean[2], te.mean[0], te.mean[1],
              te.mean[2], peak_cp);
  ASSERT_GT(le.pixels, 200);
  ASSERT_GT(te.pixels, 200);
  EXPECT_GT(le.mean[2] - le.mean[0], 60.0) << "LE region mean RGB " << le.mean[0] << " "
                                           << le.mean[1] << " " << le.mean[2];
  EXPECT_LT(std::abs(te.mean[2] - te.mean[0]), 45.0) << "TE region mean RGB " << te.mean[0]
                                                     << " " << te.mean[1] << " " << te.mean[2];
  const Rgb expected = scene->SurfaceColour(peak_cp);
  const auto q = scene->ProjectToPixel(peak);
  EXPECT_LE(ChannelDistance(image.At(int(q[0]), int(q[1])), expected), 25);
}

TEST(SceneImage, OtherSurfaceQuantitiesAreDrawnInTheirColoursOnAZeroCentredRange) {
  // v_N = 1.5 n_z + 0.5 x (m/s): the upper panels' colours follow it on a range centred on zero.
  SimulationSnapshot s = WingAtTenDegrees();
  for (std::size_t i = 0; i < s.body_panels.size(); ++i) {
    Vec3 c = Vec3::Zero();
    for (int n : s.body_panels[i]) c += s.body_nodes_inertial[n] / 4.0;
    s.transpiration.push_back(1.5 * s.normal_inertial[i].z() + 0.5 * (s.state.body_to_inertial.transpose() * (c - s.state.origin_inertial)).x());
  }
  SceneOptions o;
  o.width = 900;
  o.height = 700;
  o.view = ViewPreset::kTop;
  o.panel_edges = false;
  o.wake = WakeStyle::kHidden;
  o.caption = false;
  o.surface = SurfaceQuantity::kTranspiration;
  auto scene = MakeScene(o);
  RgbImage image;
  std::string error;
  ASSERT_TRUE(scene->Render(s, &image, &error)) << error;
  const double top = *std::max_element(s.transpiration.begin(), s.transpiration.end());
  const double bottom = *std::min_element(s.transpiration.begin(), s.transpiration.end());
  // +- the largest |v_N| (about 2), widened to a round step.
  const std::array<double, 2> range = scene->SurfaceRange();
  EXPECT_DOUBLE_EQ(range[0], -range[1]);
  EXPECT_GE(range[1], std::max(top, -bottom));
  EXPECT_LE(range[1], 1.25 * std::max(top, -bottom));
  int sampled = 0, matching = 0;
  for (std::size_t i = 0; i < s.body_panels.size(); ++i) {
    if (s.normal_inertial[i].z() < 0.97) continue;
    Vec3 c = Vec3::Zero();
    for (int n : s.body_panels[i]) c += s.body_nodes_inertial[n] / 4.0;
    const auto p = scene->ProjectToPixel(c);
    ++sampled;
    matching += ChannelDistance(image.At(int(p[0]), int(p[1])),
                                scene->SurfaceColour(s.transpiration[i])) <= 20;
  }
  ASSERT_GT(sampled, 30);
  EXPECT_GE(matching, 0.9 * sampled) << matching << " of " << sampled << " panels";
  // Zero is the neutral colour, whatever the data's range.
  const Rgb zero = scene->SurfaceColour(0.0);
  EXPECT_LE(std::abs(int(zero[0]) - int(zero[2])), 3);
  EXPECT_GT(int(zero[0]), 200);

  // The names, and a quantity the snapshot lacks.
  SurfaceQuantity q;
  for (const char* name : {"cp", "cp_upper", "cp_lower", "mu", "sigma", "vn"}) {
    ASSERT_TRUE(ParseSurfaceQuantity(name, &q)) << name;
    EXPECT_STREQ(SurfaceQuantityName(q), name);
  }
  EXPECT_FALSE(ParseSurfaceQuantity("v_n", &q));
  o.surface = SurfaceQuantity::kCpUpper;
  auto sides = MakeScene(o);
  EXPECT_FALSE(sides->Render(WingAtTenDegrees(), &image, &error));
  EXPECT_EQ(error,
            "scene: the snapshot has no Cp_upper for every panel, so it cannot be coloured by "
            "cp_upper (each side's Cp is written only for meshes with thin sheets)");
}

TEST(SceneImage, PresetViewsLookAlongTheirAxes) {
  const SimulationSnapshot& s = WingAtTenDegrees();
  const Vec3 starboard_tip(0.5, 2.0, 0.0), port_tip(0.5, -2.0, 0.0), nose(0.0, 0.0, 0.0),
      tail(1.0, 0.0, 0.0);
  std::string error;
  RgbImage image;
  for (ViewPreset v : {ViewPreset::kTop, ViewPreset::kFront, ViewPreset::kSide, ViewPreset::kIso}) {
    SceneOptions o;
    o.width = 320;
    o.height = 240;
    o.view = v;
    auto scene = MakeScene(o);
    ASSERT_TRUE(scene->Render(s, &image, &error)) << error;
    const auto st = scene->ProjectToPixel(s.state.ToInertial(starboard_tip));
    const auto pt = scene->ProjectToPixel(s.state.ToInertial(port_tip));
    const auto n = scene->ProjectToPixel(s.state.ToInertial(nose));
    const auto t = scene->ProjectToPixel(s.state.ToInertial(tail));
    switch (v) {
      case ViewPreset::kTop:  // starboard right, nose up
        EXPECT_GT(st[0], pt[0] + 100);
        EXPECT_LT(n[1], t[1] - 5);
        break;
      case ViewPreset::kFront:  // seen from ahead: starboard on the left
        EXPECT_LT(st[0], pt[0] - 100);
        break;
      case ViewPreset::kSide:  // seen from port: nose on the left
        EXPECT_LT(n[0], t[0] - 20);
        break;
      case ViewPreset::kIso:
        EXPECT_GT(std::abs(st[0] - pt[0]), 50);
        break;
    }
    // Everything of the wing is inside the picture.
    for (const Vec3& x : s.body_nodes_inertial) {
      const auto p = scene->ProjectToPixel(x);
      EXPECT_TRUE(p[0] >= 0 && p[0] < o.width && p[1] >= 0 && p[1] < o.height)
          << ViewPresetName(v);
    }
  }
}

TEST(SceneImage, CaptionAndWakeAreDrawn) {
  const SimulationSnapshot& s = WingAtTenDegrees();
  ASSERT_FALSE(s.wake_panels.empty());
  SceneOptions o;
  o.width = 640;
  o.height = 480;
  o.case_name = "caption test";
  CameraPose pose;  // fixed, so that the three pictures frame the wing alike
  pose.focal_point = s.state.ToInertial(Vec3(1.0, 0.0, 0.0));
  pose.position = pose.focal_point + Vec3(0.0, 0.0, 10.0);
  pose.view_up = -Vec3::UnitX();
  o.camera = pose;
  o.wake_scalar_bar = false;
  std::string error;
  RgbImage with, without, lines;
  auto a = MakeScene(o);
  ASSERT_TRUE(a->Render(s, &with, &error)) << error;
  o.caption = false;
  o.wake = WakeStyle::kHidden;
  auto b = MakeScene(o);
  ASSERT_TRUE(b->Render(s, &without, &error)) << error;
  o.wake = WakeStyle::kVortexLines;
  auto c = MakeScene(o);
  ASSERT_TRUE(c->Render(s, &lines, &error)) << error;
  const PixelRect caption = {0, 0, o.width / 2, o.height / 12};
  EXPECT_GT(Statistics(with, caption).differing_from_background, 100);
  EXPECT_EQ(Statistics(without, caption).differing_from_background, 0);
  // The wake trails behind the wing (x > 1 m): below the wing in the top view.
  const auto te = a->ProjectToPixel(s.state.ToInertial(Vec3(1.3, -1.0, 0.0)));
  const auto far = a->ProjectToPixel(s.state.ToInertial(Vec3(1.6, 1.0, 0.0)));
  const PixelRect behind = {int(std::min(te[0], far[0])), int(std::min(te[1], far[1])),
                            int(std::max(te[0], far[0])), int(std::max(te[1], far[1]))};
  EXPECT_GT(Statistics(with, behind).differing_from_background, 50);
  EXPECT_EQ(Statistics(without, behind).differing_from_background, 0);
  EXPECT_GT(Statistics(lines, behind).differing_from_background, 50);
}

TEST(SceneImage, CameraPosesAreReadFromText) {
  CameraPose p;
  ASSERT_TRUE(ParseCameraPose("-5,-5,5,0.5,0,0", &p));
  EXPECT_EQ(p.position, Vec3(-5, -5, 5));
  EXPECT_EQ(p.focal_point, Vec3(0.5, 0, 0));
  EXPECT_EQ(p.view_up, Vec3::UnitZ());
  ASSERT_TRUE(ParseCameraPose("0,0,9,0,0,0,-1,0,0,20", &p));
  EXPECT_EQ(p.view_up, Vec3(-1, 0, 0));
  EXPECT_EQ(p.view_angle_deg, 20.0);
  EXPECT_FALSE(ParseCameraPose("1,2,3", &p));
  EXPECT_FALSE(ParseCameraPose("1,1,1,1,1,1", &p));        // position = focal point
  EXPECT_FALSE(ParseCameraPose("0,0,9,0,0,0,0,0,0", &p));  // no up vector
  EXPECT_FALSE(ParseCameraPose("0,0,9,0,0,x", &p));
}

TEST(SceneImage, InvalidOptionsAreRefused) {
  SceneOptions o;
  o.width = 0;
  std::string error;
  EXPECT_EQ(SceneRenderer::Create(o, &error), nullptr);
  EXPECT_NE(error.find("size"), std::string::npos) << error;
  o.width = 100;
  o.surface_range = ScalarRange::Fixed(1.0, -1.0);
  EXPECT_EQ(SceneRenderer::Create(o, &error), nullptr);
  EXPECT_NE(error.find("surface colour range"), std::string::npos) << error;
}

TEST(ImageSequence, WritesEveryNthStepAndReportsWhetherAMovieWasMade) {
  const fs::path dir = testing::FreshDirectory("image_sequence");
  ImageSequenceOptions o;
  o.directory = (dir / "frames").string();
  o.every = 2;
  o.scene.width = 320;
  o.scene.height = 240;
  o.scene.case_name = "sequence";
  std::string error;
  auto writer = ImageSequenceWriter::Create(o, &error);
  ASSERT_NE(writer, nullptr) << error;
  testing::RunWing(testing::CoarseWing(4, 2), 5, {writer.get()});
  ASSERT_TRUE(writer->ok()) << writer->error();
  ASSERT_EQ(writer->frames().size(), 2u);  // steps 2 and 4
  EXPECT_TRUE(fs::is_regular_file(dir / "frames" / "frame_000002.png"));
  EXPECT_TRUE(fs::is_regular_file(dir / "frames" / "frame_000004.png"));

  // Without ffmpeg on PATH: skipped, and said so.
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", (dir / "no_programs_here").c_str(), 1);
  const MovieResult skipped = EncodeMovie(writer->frames(), (dir / "run.mp4").string());
  setenv("PATH", path.c_str(), 1);
  EXPECT_EQ(skipped.status, MovieResult::Status::kSkippedNoFfmpeg);
  EXPECT_NE(skipped.message.find("ffmpeg"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "run.mp4"));

  if (FindFfmpeg().empty()) {
    std::printf("ffmpeg not on PATH: MP4/GIF encoding not exercised\n");
    return;
  }
  for (const char* movie : {"run.mp4", "run.gif"}) {
    const MovieResult r = EncodeMovie(writer->frames(), (dir / movie).string(), 5.0);
    EXPECT_EQ(r.status, MovieResult::Status::kWritten) << r.message;
    EXPECT_GT(fs::file_size(dir / movie), 1000u) << movie;
  }
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_NE(e.path().extension(), ".tmp") << e.path();
}

}  // namespace
}  // namespace upanel::render

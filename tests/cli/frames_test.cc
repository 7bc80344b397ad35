// `upanel run --images` takes its frame view and size from the case's outputs (view, camera,
// image_size) unless the command line gives its own.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>

#include "tests/cli/cli_test_util.h"

namespace upanel::cli_test {
namespace {

// Width and height from a PNG's IHDR chunk.
std::pair<uint32_t, uint32_t> PngSize(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  unsigned char h[24] = {};
  in.read(reinterpret_cast<char*>(h), sizeof h);
  auto be = [&](int i) {
    return (uint32_t(h[i]) << 24) | (uint32_t(h[i + 1]) << 16) | (uint32_t(h[i + 2]) << 8) | h[i + 3];
  };
  return {be(16), be(20)};
}

TEST(Frames, FollowTheCaseImageSizeAndCameraUnlessTheCommandLineOverrides) {
  ScratchDir scratch;
  const CommandResult help = RunUpanel({"run", "--help"}, scratch);
  if (help.out.find("--images") == std::string::npos) GTEST_SKIP() << "upanel built without render/";
  const fs::path c = scratch / "framed.yaml";
  WriteFile(c,
            "name: framed\n"
            "geometry:\n"
            "  - wing: {airfoil: naca0012, span: 4, root_chord: 1, chordwise_panels: 4, spanwise_panels: 2}\n"
            "motion: {speed: 10, alpha_deg: 5}\n"
            "simulation: {steps: 2}\n"
            "outputs:\n"
            "  camera: [-3, -6, 4, 0.5, 0, 0]\n"
            "  image_size: [320, 200]\n");
  const fs::path out = scratch / "out";
  ASSERT_EQ(RunUpanel({"run", c.string(), "--out", out.string(), "--images", "--quiet"}, scratch).exit_code, 0);
  EXPECT_EQ(PngSize(out / "frames" / "frame_000002.png"), std::make_pair(320u, 200u));
  EXPECT_NE(ReadFile(out / "case.yaml").find("  camera: [-3, -6, 4, 0.5, 0, 0]\n"), std::string::npos);
  const fs::path out2 = scratch / "out2";
  ASSERT_EQ(RunUpanel({"run", c.string(), "--out", out2.string(), "--images", "--size", "200x100",
                       "--quiet"}, scratch).exit_code, 0);
  EXPECT_EQ(PngSize(out2 / "frames" / "frame_000002.png"), std::make_pair(200u, 100u));
}

TEST(FitFigure, FitCommandDrawsDataAndFitBesideItsReport) {
  ScratchDir scratch;
  const CommandResult help = RunUpanel({"run", "--help"}, scratch);
  if (help.out.find("--images") == std::string::npos) GTEST_SKIP() << "upanel built without render/";
  const fs::path out = scratch / "pitch";
  ASSERT_EQ(RunUpanel({"run", std::string(UPANEL_SOURCE_DIR) + "/gallery/12_pitch_naca0012_2d/case.yaml",
                       "--out", out.string(), "--quiet", "--set", "simulation.steps=361", "--set",
                       "simulation.time_step=0.2644438", "--set", "geometry.panels=60"},
                      scratch).exit_code,
            0);
  const CommandResult fit =
      RunUpanel({"fit", "pitch-damping", out.string(), "--cycles-skip", "1"}, scratch);
  ASSERT_EQ(fit.exit_code, 0) << fit.err;
  EXPECT_NE(fit.out.find("fit_pitch-damping_Cm.png"), std::string::npos) << fit.out;
  EXPECT_EQ(PngSize(out / "fit_pitch-damping_Cm.png"), std::make_pair(1000u, 700u));
  EXPECT_TRUE(fs::is_regular_file(out / "fit_pitch-damping.json"));
}

}  // namespace
}  // namespace upanel::cli_test

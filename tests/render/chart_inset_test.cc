// A chart with a picture set into its plot area (render/chart_inset.h): the picture lands, framed
// and scaled, in the top-left of the plot area; every data point stays below it, so no curve is
// covered; a tall picture is held to the height limit; bad input is refused with its reason.
// Also the area-weighted resampling the inset is scaled with.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "render/chart_inset.h"
#include "tests/render/render_test_support.h"

namespace upanel::render {
namespace {

constexpr Rgb kCurve{200, 0, 0};
constexpr Rgb kMagenta{255, 0, 255};
constexpr Rgb kGreen{0, 160, 0};

// A sine whose peaks reach the plain chart's top: without the raised axis the inset would sit
// on them.
ChartSpec Sine() {
  ChartSpec spec;
  spec.options.width = 900;
  spec.options.height = 600;
  spec.options.title = "sine";
  spec.options.x_title = "t [s]";
  spec.options.y_title = "y [-]";
  spec.options.legend = false;
  ChartSeries s;
  s.label = "sin";
  s.colour = kCurve;
  for (int i = 0; i <= 400; ++i) {
    s.x.push_back(i * 0.05);
    s.y.push_back(std::sin(i * 0.05));
  }
  spec.series.push_back(s);
  return spec;
}

// w x h magenta with a green square of half its size in the middle.
RgbImage Picture(int w, int h) {
  RgbImage p;
  p.width = w;
  p.height = h;
  p.rgb.resize(static_cast<size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const bool middle = std::abs(x - w / 2) < w / 4 && std::abs(y - h / 2) < h / 4;
      const Rgb c = middle ? kGreen : kMagenta;
      for (int k = 0; k < 3; ++k) p.rgb[(static_cast<size_t>(y) * w + x) * 3 + k] = c[k];
    }
  return p;
}

bool Near(const Rgb& a, const Rgb& b, int tolerance) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(int(a[k]) - int(b[k])) > tolerance) return false;
  return true;
}

TEST(ChartInset, ThePictureSitsFramedInTheTopLeftAboveEveryDataPoint) {
  ASSERT_EQ(std::getenv("DISPLAY"), nullptr);
  std::string error;
  auto charts = ChartRenderer::Create(&error);
  ASSERT_NE(charts, nullptr) << error;
  const ChartSpec spec = Sine();
  RgbImage plain;
  ChartLayout plain_layout;
  ASSERT_TRUE(charts->Render(spec, &plain, &plain_layout, &error)) << error;

  RgbImage image;
  ChartLayout layout;
  PixelBox box;
  const InsetOptions options;
  ASSERT_TRUE(RenderChartWithInset(*charts, spec, Picture(400, 300), options, &image, &layout,
                                   &box, &error))
      << error;
  WritePng(image, (testing::FreshDirectory("chart_inset") / "inset.png").string(), &error);
  ASSERT_EQ(image.width, 900);
  ASSERT_EQ(image.height, 600);
  // Inside the plot area, at its top-left corner, the margin off its edges.
  EXPECT_NEAR(box.left, layout.left + options.margin, 1.0);
  EXPECT_NEAR(box.top, layout.top + options.margin, 1.0);
  // Scaled to the width fraction (frame included), the aspect ratio kept.
  const double plot_w = layout.right - layout.left;
  EXPECT_NEAR(box.width - 2, options.width_fraction * plot_w, 0.02 * plot_w);
  EXPECT_NEAR(double(box.height - 2) / (box.width - 2), 0.75, 0.01);
  // The frame, the picture's border colour and its middle, where they belong.
  EXPECT_EQ(image.At(box.left, box.top + box.height / 2), (Rgb{64, 64, 64}));
  EXPECT_EQ(image.At(box.right() - 1, box.top + box.height / 2), (Rgb{64, 64, 64}));
  EXPECT_TRUE(Near(image.At(box.left + 3, box.top + 3), kMagenta, 2));
  EXPECT_TRUE(Near(image.At(box.left + box.width / 2, box.top + box.height / 2), kGreen, 2));
  // The y axis was raised: the data's top (1) now maps below the inset, and the bottom kept.
  EXPECT_NEAR(layout.y_min, plain_layout.y_min, 1e-12);
  EXPECT_GT(layout.y_max, plain_layout.y_max);
  EXPECT_GT(layout.ToPixel(0.0, 1.0)[1], box.bottom());
  // The curve is all there, below the inset: its pixels in the image, none inside the box.
  int curve_outside = 0, curve_inside = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      if (!Near(image.At(x, y), kCurve, 40)) continue;
      const bool inside = x >= box.left && x < box.right() && y >= box.top && y < box.bottom();
      ++(inside ? curve_inside : curve_outside);
    }
  EXPECT_EQ(curve_inside, 0);
  EXPECT_GT(curve_outside, 1000);
  // Without the inset the same peaks reach into the box's rows.
  EXPECT_LT(plain_layout.ToPixel(0.0, 1.0)[1], box.bottom());
}

TEST(ChartInset, ATallPictureIsHeldToTheHeightLimit) {
  std::string error;
  auto charts = ChartRenderer::Create(&error);
  ASSERT_NE(charts, nullptr) << error;
  RgbImage image;
  ChartLayout layout;
  PixelBox box;
  InsetOptions options;
  options.max_height_fraction = 0.3;
  ASSERT_TRUE(RenderChartWithInset(*charts, Sine(), Picture(100, 1000), options, &image, &layout,
                                   &box, &error))
      << error;
  ChartLayout plain;
  RgbImage unused;
  ASSERT_TRUE(charts->Render(Sine(), &unused, &plain, &error));
  EXPECT_LE(box.height - 2, 0.3 * (plain.bottom - plain.top) + 1);
  EXPECT_NEAR(double(box.width - 2) / (box.height - 2), 0.1, 0.02);
  EXPECT_GT(layout.ToPixel(0.0, 1.0)[1], box.bottom());
}

TEST(ChartInset, RefusesAnEmptyPictureAndBadOptions) {
  std::string error;
  auto charts = ChartRenderer::Create(&error);
  ASSERT_NE(charts, nullptr) << error;
  RgbImage image;
  EXPECT_FALSE(
      RenderChartWithInset(*charts, Sine(), RgbImage(), InsetOptions(), &image, nullptr, nullptr, &error));
  EXPECT_EQ(error, "the inset picture is empty");
  InsetOptions wide;
  wide.width_fraction = 1.2;
  EXPECT_FALSE(
      RenderChartWithInset(*charts, Sine(), Picture(40, 30), wide, &image, nullptr, nullptr, &error));
  EXPECT_EQ(error, "inset width fraction must be in (0, 1)");
  InsetOptions tall;
  tall.max_height_fraction = 0.95;
  EXPECT_FALSE(
      RenderChartWithInset(*charts, Sine(), Picture(40, 30), tall, &image, nullptr, nullptr, &error));
  EXPECT_EQ(error, "inset height fraction must be in (0, 0.9)");
}

TEST(Resampled, EachPixelIsTheAreaWeightedMeanOfWhatItCovers) {
  // A 4 x 4 checkerboard of black and white halves to uniform grey.
  RgbImage checker;
  checker.width = checker.height = 4;
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x)
      for (int k = 0; k < 3; ++k) checker.rgb.push_back((x + y) % 2 ? 255 : 0);
  const RgbImage grey = Resampled(checker, 2, 2);
  ASSERT_EQ(grey.width, 2);
  ASSERT_EQ(grey.height, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) EXPECT_EQ(grey.At(x, y), (Rgb{128, 128, 128}));
  // Three pixels 0, 90, 180 into two: (0 + 90 / 2) / 1.5 = 30 and (90 / 2 + 180) / 1.5 = 150.
  RgbImage row;
  row.width = 3;
  row.height = 1;
  for (int v : {0, 90, 180})
    for (int k = 0; k < 3; ++k) row.rgb.push_back(v);
  const RgbImage two = Resampled(row, 2, 1);
  EXPECT_EQ(two.At(0, 0), (Rgb{30, 30, 30}));
  EXPECT_EQ(two.At(1, 0), (Rgb{150, 150, 150}));
  // Enlarging repeats: each new pixel inside one old one takes its value.
  const RgbImage big = Resampled(row, 6, 2);
  EXPECT_EQ(big.At(0, 1), (Rgb{0, 0, 0}));
  EXPECT_EQ(big.At(3, 0), (Rgb{90, 90, 90}));
  EXPECT_EQ(big.At(5, 1), (Rgb{180, 180, 180}));
}

}  // namespace
}  // namespace upanel::render

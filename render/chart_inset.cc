#include "render/chart_inset.h"

#include <algorithm>
#include <cmath>

namespace upanel::render {

bool InsetOptions::IsValid(std::string* error) const {
  if (!(width_fraction > 0.0 && width_fraction < 1.0)) {
    *error = "inset width fraction must be in (0, 1)";
    return false;
  }
  if (!(max_height_fraction > 0.0 && max_height_fraction < 0.9)) {
    *error = "inset height fraction must be in (0, 0.9)";
    return false;
  }
  if (margin < 0) {
    *error = "inset margin must be >= 0";
    return false;
  }
  return true;
}

bool RenderChartWithInset(ChartRenderer& charts, ChartSpec chart, const RgbImage& picture,
                          const InsetOptions& options, RgbImage* image, ChartLayout* layout,
                          PixelBox* box, std::string* error) {
  if (!options.IsValid(error)) return false;
  if (picture.empty()) {
    *error = "the inset picture is empty";
    return false;
  }
  ChartLayout drawn;
  if (!charts.Render(chart, image, &drawn, error)) return false;
  // The data's own top, where the plain chart put it.
  const double data_top = drawn.y_max, data_bottom = drawn.y_min;
  const double plot_w = drawn.right - drawn.left, plot_h = drawn.bottom - drawn.top;
  // The picture's size inside its one-pixel frame.
  int w = static_cast<int>(std::lround(options.width_fraction * plot_w));
  int h = static_cast<int>(std::lround(w * static_cast<double>(picture.height) / picture.width));
  const int h_max = static_cast<int>(options.max_height_fraction * plot_h);
  if (h > h_max) {
    h = h_max;
    w = static_cast<int>(std::lround(h * static_cast<double>(picture.width) / picture.height));
  }
  if (w < 8 || h < 8) {
    *error = "the chart's plot area is too small for an inset";
    return false;
  }
  const RgbImage scaled = Resampled(picture, w, h);
  // Raise the y axis until the data's top lies below the band (the axis's labels can move the
  // plot area by a few pixels between drawings, hence the check after each).
  const double band = h + 2 + 2.0 * options.margin;
  double free_fraction = band / plot_h;
  for (int attempt = 0; attempt < 4; ++attempt) {
    chart.options.y_range =
        AxisRange{data_bottom, data_bottom + (data_top - data_bottom) / (1.0 - free_fraction)};
    if (!charts.Render(chart, image, &drawn, error)) return false;
    const double band_bottom = drawn.top + band;
    if (drawn.ToPixel(drawn.x_min, data_top)[1] >= band_bottom) break;
    free_fraction += (band_bottom - drawn.ToPixel(drawn.x_min, data_top)[1] + 2.0) /
                     (drawn.bottom - drawn.top);
  }
  PixelBox at;
  at.left = static_cast<int>(std::ceil(drawn.left)) + options.margin;
  at.top = static_cast<int>(std::ceil(drawn.top)) + options.margin;
  at.width = w + 2;
  at.height = h + 2;
  if (at.right() > image->width || at.bottom() > image->height) {
    *error = "the inset does not fit in the chart";
    return false;
  }
  const std::uint8_t frame = 64;  // dark grey, as the axes
  for (int y = 0; y < at.height; ++y)
    for (int x = 0; x < at.width; ++x) {
      const std::size_t o = (static_cast<std::size_t>(at.top + y) * image->width + at.left + x) * 3;
      const bool edge = x == 0 || y == 0 || x == at.width - 1 || y == at.height - 1;
      for (int c = 0; c < 3; ++c)
        image->rgb[o + c] =
            edge ? frame : scaled.rgb[(static_cast<std::size_t>(y - 1) * w + (x - 1)) * 3 + c];
    }
  if (layout) *layout = drawn;
  if (box) *box = at;
  return true;
}

}  // namespace upanel::render

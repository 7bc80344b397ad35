// ChartInset: a chart with a picture set into its plot area, as Katz & Maskew's Fig. 11 sets the
// wake lines into the lift history they explain. Called by `upanel render --inset`
// (tools/cli/render_command.cc), which sets the run's last 3-D view into its lift history.
//
// Nothing is covered: the chart is drawn again with its y axis raised, so that the data leave a
// band at the top of the plot area free, and the picture, scaled to a fraction of the plot
// area's width (box-filtered, Resampled) and framed, goes into that band's left corner; the
// legend keeps the right one. Only what the chart itself draws off scale (a line to a point
// beyond a fixed y range, such as an impulsive start's first step) can still cross the band.
#pragma once

#include <string>

#include "render/charts.h"
#include "render/image.h"

namespace upanel::render {

struct InsetOptions {
  double width_fraction = 0.4;       // of the plot area's width
  double max_height_fraction = 0.5;  // of the plot area's height; a taller picture is scaled down
  int margin = 10;                   // between the inset and the plot area's edges [pixels]

  bool IsValid(std::string* error) const;
};

// Where the inset went, in the image's pixels (row 0 at the top; the frame included).
struct PixelBox {
  int left = 0, top = 0, width = 0, height = 0;
  int right() const { return left + width; }     // one past the last column
  int bottom() const { return top + height; }    // one past the last row
};

// `chart` with `picture` inset; `layout` (may be null) the plot area as finally drawn, `box`
// (may be null) the inset's pixels. False with a message for invalid options, an empty picture,
// or a chart that does not render.
bool RenderChartWithInset(ChartRenderer& charts, ChartSpec chart, const RgbImage& picture,
                          const InsetOptions& options, RgbImage* image, ChartLayout* layout,
                          PixelBox* box, std::string* error);

}  // namespace upanel::render

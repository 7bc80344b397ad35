// RgbImage: an 8-bit RGB raster held in memory, row 0 at the top (the way PNG files and image
// viewers number rows). Produced by OffscreenContext::ReadPixels (scenes, charts) and by ReadPng;
// written with WritePng. Tests use it to take pixel statistics of known regions.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace upanel::render {

using Rgb = std::array<std::uint8_t, 3>;

struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3, row-major from the top-left pixel

  bool empty() const { return width <= 0 || height <= 0; }
  Rgb At(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

// Writes `image` as an 8-bit RGB PNG, through `path`.tmp renamed onto `path`. False with a
// message on failure (the temporary file is removed).
bool WritePng(const RgbImage& image, const std::string& path, std::string* error);
// Reads a PNG (RGB or RGBA; alpha dropped, grey expanded). False with a message on failure.
bool ReadPng(const std::string& path, RgbImage* image, std::string* error);

// `image` resampled to width x height (both >= 1): each new pixel the area-weighted mean of the
// pixels it covers, so a smaller copy keeps thin lines as fainter lines instead of dropping them.
RgbImage Resampled(const RgbImage& image, int width, int height);

}  // namespace upanel::render

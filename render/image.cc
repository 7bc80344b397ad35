#include "render/image.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include "render/atomic_path.h"

namespace upanel::render {

bool WritePng(const RgbImage& image, const std::string& path, std::string* error) {
  if (image.empty() || image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3) {
    if (error) *error = "WritePng: empty or inconsistent image for " + path;
    return false;
  }
  vtkNew<vtkImageData> data;
  data->SetDimensions(image.width, image.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* out = static_cast<std::uint8_t*>(data->GetScalarPointer());
  // VTK images start at the bottom row.
  const std::size_t row = static_cast<std::size_t>(image.width) * 3;
  for (int y = 0; y < image.height; ++y)
    std::memcpy(out + row * (image.height - 1 - y), image.rgb.data() + row * y, row);

  AtomicPath target(path);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(data);
  writer->SetFileName(target.temporary().c_str());
  writer->Write();
  if (writer->GetErrorCode() != 0) {
    if (error) *error = "WritePng: cannot write " + target.temporary();
    return false;
  }
  return target.Commit(error);
}

bool ReadPng(const std::string& path, RgbImage* image, std::string* error) {
  std::error_code ec;
  vtkNew<vtkPNGReader> reader;
  if (!std::filesystem::is_regular_file(path, ec) || !reader->CanReadFile(path.c_str())) {
    if (error) *error = "ReadPng: not a readable PNG file: " + path;
    return false;
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* data = reader->GetOutput();
  int dims[3];
  data->GetDimensions(dims);
  const int components = data->GetNumberOfScalarComponents();
  if (dims[0] <= 0 || dims[1] <= 0 || data->GetScalarType() != VTK_UNSIGNED_CHAR) {
    if (error) *error = "ReadPng: unsupported PNG (not 8-bit) " + path;
    return false;
  }
  image->width = dims[0];
  image->height = dims[1];
  image->rgb.assign(static_cast<std::size_t>(dims[0]) * dims[1] * 3, 0);
  const auto* in = static_cast<const std::uint8_t*>(data->GetScalarPointer());
  for (int y = 0; y < dims[1]; ++y) {
    for (int x = 0; x < dims[0]; ++x) {
      const std::uint8_t* p = in + (static_cast<std::size_t>(y) * dims[0] + x) * components;
      std::uint8_t* q = image->rgb.data() +
                        (static_cast<std::size_t>(dims[1] - 1 - y) * dims[0] + x) * 3;
      for (int c = 0; c < 3; ++c) q[c] = components >= 3 ? p[c] : p[0];
    }
  }
  return true;
}

RgbImage Resampled(const RgbImage& image, int width, int height) {
  RgbImage out;
  out.width = width;
  out.height = height;
  out.rgb.assign(static_cast<std::size_t>(width) * height * 3, 0);
  const double sx = static_cast<double>(image.width) / width;
  const double sy = static_cast<double>(image.height) / height;
  for (int y = 0; y < height; ++y) {
    const double y0 = y * sy, y1 = (y + 1) * sy;
    for (int x = 0; x < width; ++x) {
      const double x0 = x * sx, x1 = (x + 1) * sx;
      double sum[3] = {0.0, 0.0, 0.0}, area = 0.0;
      for (int j = static_cast<int>(y0); j < std::min(image.height, static_cast<int>(std::ceil(y1))); ++j) {
        const double wy = std::min(y1, j + 1.0) - std::max(y0, static_cast<double>(j));
        if (wy <= 0.0) continue;
        for (int i = static_cast<int>(x0); i < std::min(image.width, static_cast<int>(std::ceil(x1))); ++i) {
          const double wx = std::min(x1, i + 1.0) - std::max(x0, static_cast<double>(i));
          if (wx <= 0.0) continue;
          const Rgb p = image.At(i, j);
          for (int c = 0; c < 3; ++c) sum[c] += wx * wy * p[c];
          area += wx * wy;
        }
      }
      const std::size_t o = (static_cast<std::size_t>(y) * width + x) * 3;
      for (int c = 0; c < 3; ++c)
        out.rgb[o + c] = static_cast<std::uint8_t>(std::lround(area > 0.0 ? sum[c] / area : 0.0));
    }
  }
  return out;
}

}  // namespace upanel::render

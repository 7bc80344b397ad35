#include "render/text_style.h"

#include <filesystem>
#include <system_error>

#include <vtkTextProperty.h>

#ifndef UPANEL_DEJAVU_SANS
#define UPANEL_DEJAVU_SANS "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
#endif

namespace upanel::render {

const std::string& DefaultFontFile() {
  static const std::string path = UPANEL_DEJAVU_SANS;
  return path;
}

std::string ResolveFontFile(const std::string& requested) {
  std::error_code ec;
  if (!requested.empty() && std::filesystem::is_regular_file(requested, ec)) return requested;
  if (std::filesystem::is_regular_file(DefaultFontFile(), ec)) return DefaultFontFile();
  return "";
}

void StyleText(vtkTextProperty* text, const std::string& font_file, int size,
               const std::array<double, 3>& colour, bool bold) {
  if (!font_file.empty()) {
    text->SetFontFamily(VTK_FONT_FILE);
    text->SetFontFile(font_file.c_str());
  } else {
    text->SetFontFamilyToArial();
  }
  text->SetFontSize(size);
  text->SetColor(colour[0], colour[1], colour[2]);
  text->SetBold(bold);
  text->SetItalic(false);
  text->SetShadow(false);
}

}  // namespace upanel::render

// The typeface of every label upanel draws (chart titles, axes, legends, scalar bars, captions).
// VTK's built-in Arial draws brackets and some symbols badly, so a TrueType file is used instead:
// DejaVu Sans (Debian's fonts-dejavu-core) unless the caller names another; VTK's own font when
// the file is missing (the label is still drawn, less well).
#pragma once

#include <array>
#include <string>

class vtkTextProperty;

namespace upanel::render {

// /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf (set at build time).
const std::string& DefaultFontFile();
// `requested` when it names a readable file, else DefaultFontFile() when that exists, else "".
std::string ResolveFontFile(const std::string& requested);
// Font family (the file, when `font_file` is not empty), size [points], colour, no shadow.
void StyleText(vtkTextProperty* text, const std::string& font_file, int size,
               const std::array<double, 3>& colour = {0.1, 0.1, 0.1}, bool bold = false);

}  // namespace upanel::render

#include "solver/case_io/case_loader.h"

#include <cctype>
#include <stdexcept>

namespace upanel::case_reading {

namespace fs = std::filesystem;

namespace {

bool IsName(const std::string& s) {
  if (s.empty()) return false;
  for (char ch : s) {
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-')) return false;
  }
  return true;
}

}  // namespace

std::string ReadName(const CaseNode& n) {
  const std::string expected = "a name of letters, digits, '_' and '-'";
  const std::string s = n.String(expected);
  if (!IsName(s)) n.Fail(expected);
  return s;
}

Spacing ReadSpacing(const CaseNode& n, Spacing fallback) {
  if (n.missing()) return fallback;
  const std::string s = n.IsScalar() ? n.yaml().Scalar() : "";
  if (s == "cosine") return Spacing::kCosine;
  if (s == "uniform") return Spacing::kUniform;
  n.Fail("cosine or uniform");
}

std::string Loader::ExistingFile(const CaseNode& n, const std::string& what) const {
  const std::string given = n.String("a file name (" + what + ")");
  fs::path p(given);
  if (p.is_relative()) p = folder / p;
  p = fs::absolute(p).lexically_normal();
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) {
    n.Fail("an existing " + what, "'" + given + "' (" + p.string() + " does not exist)");
  }
  return p.string();
}

CaseAirfoil Loader::ReadAirfoil(const CaseNode& n, bool flat_allowed) const {
  const std::string expected = flat_allowed ? kAirfoil3D : kAirfoilClosed;
  CaseAirfoil a;
  if (n.IsMap()) {
    n.CheckKeys({"file", "bevelled_plate"});
    if (n.Has("bevelled_plate")) {
      if (n.Has("file")) n["file"].Fail("one of file or bevelled_plate", "both");
      const CaseNode plate = n["bevelled_plate"];
      plate.RequireMap("{thickness: t/c in (0, 0.2], bevel: chord fraction in (0, 0.5]}");
      plate.CheckKeys({"thickness", "bevel"});
      a.plate_thickness = plate["thickness"].Number("a thickness t/c in (0, 0.2]",
                                                    [](double v) { return v > 0.0 && v <= 0.2; });
      a.plate_bevel = plate["bevel"].Number("a bevel length in (0, 0.5] of the chord",
                                            [](double v) { return v > 0.0 && v <= 0.5; });
      return a;
    }
    const CaseNode file = n["file"];
    if (file.missing()) n.Fail(expected);
    a.file = ExistingFile(file, "Selig airfoil file");
    return a;
  }
  if (!n.IsScalar()) n.Fail(expected);
  const std::string s = n.yaml().Scalar();
  std::string lower = s;
  for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (lower == "flat") {
    if (!flat_allowed) n.Fail(expected + " (a flat plate is a thin 3-D wing)");
    a.flat = true;
    return a;
  }
  std::string prefix = s.substr(0, 4);
  for (char& ch : prefix) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  const std::string digits = s.size() > 4 ? s.substr(4) : "";
  if (prefix != "naca" || digits.size() != 4 ||
      digits.find_first_not_of("0123456789") != std::string::npos) {
    n.Fail(expected);
  }
  try {
    Airfoil::Naca4(digits, 8);
  } catch (const std::invalid_argument& e) {
    n.Fail("a NACA 4-digit section that exists", "'" + s + "' (" + e.what() + ")");
  }
  a.naca = digits;
  return a;
}

CaseAirfoil Loader::ReadLiftingAirfoil(const CaseNode& n, bool thin,
                                       const std::string& surface) const {
  const CaseAirfoil a = ReadAirfoil(n, true);
  if (a.flat && !thin) {
    n.Fail(std::string(kAirfoilClosed) + " on a thick " + surface +
           " (airfoil: flat needs thin: true)");
  }
  return a;
}

Airfoil Loader::MakeAirfoil(const CaseAirfoil& a, int points_per_side, Spacing spacing,
                            const CaseNode& at) const {
  if (a.flat) return Airfoil::FlatPlate(points_per_side);
  if (a.plate_thickness > 0.0) {
    return Airfoil::BevelledPlate(a.plate_thickness, a.plate_bevel, points_per_side, spacing);
  }
  if (!a.naca.empty()) return Airfoil::Naca4(a.naca, points_per_side, spacing);
  try {
    return Airfoil::FromSeligFile(a.file);
  } catch (const std::exception& e) {
    at.Fail("a readable Selig airfoil file", e.what());
  }
}

}  // namespace upanel::case_reading

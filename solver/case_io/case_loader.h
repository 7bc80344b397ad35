// What the readers of one case file share (internal to solver/case_io): the Loader (the source
// for messages and the folder relative paths start in, with the airfoil and file readers), the
// expected-value texts and range checks used by more than one reader, and ReadName/ReadSpacing.
// case_file.cc reads the case as a whole; each geometry kind has its own reader
// (wing_reader.h, body_reader.h, rotor_reader.h), one reader per kind.
#pragma once

#include <cmath>
#include <filesystem>
#include <string>

#include "solver/case_io/case_file.h"
#include "solver/case_io/case_node.h"
#include "solver/geometry/airfoil.h"

namespace upanel::case_reading {

inline constexpr double kDeg = kPi / 180.0;

inline constexpr char kNumber[] = "a number";
inline constexpr char kPositive[] = "a number > 0";
inline constexpr char kNonNegative[] = "a number >= 0";
inline constexpr char kVector3[] = "a list of 3 numbers [x, y, z]";
inline constexpr char kAirfoil3D[] =
    "nacaXXXX (four digits), {file: PATH}, {bevelled_plate: {thickness, bevel}} or flat (thin wings)";
// The same without the flat plate: 2-D airfoils and thick wings.
inline constexpr char kAirfoilClosed[] =
    "nacaXXXX (four digits), {file: PATH} or {bevelled_plate: {thickness, bevel}}";

inline bool Positive(double v) { return v > 0.0; }
inline bool NonNegative(double v) { return v >= 0.0; }
inline bool Angle(double v) { return std::abs(v) < 90.0; }

// A component or case name: letters, digits, '_' and '-'.
std::string ReadName(const CaseNode& n);
// cosine or uniform; `fallback` when the key is missing.
Spacing ReadSpacing(const CaseNode& n, Spacing fallback);

// Everything one load shares: the source for messages and the folder relative paths start in.
struct Loader {
  CaseSource source;
  std::filesystem::path folder;

  // The absolute path of an existing file named by `n` (relative to the case's folder).
  std::string ExistingFile(const CaseNode& n, const std::string& what) const;
  // `flat_allowed`: a 3-D wing, which may be thin (whether it is, the wing checks); 2-D
  // sections are closed bodies.
  CaseAirfoil ReadAirfoil(const CaseNode& n, bool flat_allowed) const;
  // A 3-D lifting surface's airfoil (`surface`: "wing", "blade"): ReadAirfoil, with a flat plate
  // only when `thin`.
  CaseAirfoil ReadLiftingAirfoil(const CaseNode& n, bool thin, const std::string& surface) const;
  // The section contour; a file that cannot be read fails at `at`.
  Airfoil MakeAirfoil(const CaseAirfoil& a, int points_per_side, Spacing spacing,
                      const CaseNode& at) const;
};

}  // namespace upanel::case_reading

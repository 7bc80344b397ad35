// Airfoil: a closed section contour in chord-normalised coordinates (x/c along the chord from the
// leading edge, z/c up), ordered as a Selig file is: upper trailing edge -> leading edge -> lower
// trailing edge. Made by Naca4 or read from a Selig-format file; resampled by the wing builder and
// by the 2-D solver.
#pragma once

#include <string>
#include <vector>

#include "solver/geometry/vec.h"

namespace upanel {

enum class Spacing { kUniform, kCosine };

class Airfoil {
 public:
  std::string name;
  std::vector<Vec2> points;  // (x/c, z/c), upper TE -> LE -> lower TE

  // NACA 4-digit section ("0012", "2412"). `points_per_side` intervals on each surface with the
  // given spacing in x; closed trailing edge (the -0.1036 x^4 coefficient) so the contour is
  // watertight and the first and last points coincide. Throws std::invalid_argument on bad digits.
  static Airfoil Naca4(const std::string& digits, int points_per_side,
                       Spacing spacing = Spacing::kCosine);
  // Reads a Selig-format file (a title line, then "x z" pairs from the upper TE round to the lower
  // TE). Throws std::runtime_error naming file:line for malformed content.
  static Airfoil FromSeligFile(const std::string& path);
  // Resamples the contour to `points_per_side` intervals per surface (cosine or uniform in arc
  // length of x), split at the leading edge (the point of minimum x). Keeps the TE gap as it is.
  Airfoil Resampled(int points_per_side, Spacing spacing) const;
  // Index of the leading-edge point (minimum x).
  int LeadingEdgeIndex() const;
};

// Parameter values in [0, 1] for `intervals` intervals, uniform or cosine-clustered at both ends.
std::vector<double> SpacingParameters(int intervals, Spacing spacing);

}  // namespace upanel

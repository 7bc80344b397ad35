// Airfoil: a closed section contour in chord-normalised coordinates (x/c along the chord from the
// leading edge, z/c up), ordered as a Selig file is: upper trailing edge -> leading edge -> lower
// trailing edge. Made by Naca4, FlatPlate or read from a Selig-format file; resampled by the wing
// builder and by the 2-D solver. MeanLine gives the section's mean (camber) line, the surface a
// thin wing is built on.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "solver/geometry/vec.h"

namespace upanel {

enum class Spacing { kUniform, kCosine };

class Airfoil {
 public:
  std::string name;
  std::vector<Vec2> points;  // (x/c, z/c), upper TE -> LE -> lower TE

  // The NACA 4-digit mean line z_c(x) (maximum camber m at chord fraction p; the flat plate is
  // m = 0), kept by Naca4 and FlatPlate so that MeanLine is the exact curve rather than the mean
  // of two discretised surfaces. Absent for a contour read from a file.
  struct Naca4MeanLine {
    double max_camber = 0.0;        // m, chord fraction
    double camber_position = 0.0;   // p, chord fraction; unused when m = 0
  };
  std::optional<Naca4MeanLine> naca4_mean_line;

  // NACA 4-digit section ("0012", "2412"). `points_per_side` intervals on each surface with the
  // given spacing in x; closed trailing edge (the -0.1036 x^4 coefficient) so the contour is
  // watertight and the first and last points coincide. Throws std::invalid_argument on bad digits.
  static Airfoil Naca4(const std::string& digits, int points_per_side,
                       Spacing spacing = Spacing::kCosine);
  // A flat plate of zero thickness, named "flat": the chord line traversed twice, (1, 0) -> (0, 0)
  // -> (1, 0), `points_per_side` uniform intervals each way. Only a thin wing (its mean line) can
  // use it; a closed-body builder would get a surface enclosing nothing. Throws
  // std::invalid_argument for points_per_side < 2.
  static Airfoil FlatPlate(int points_per_side = 2);
  // A flat plate of `thickness` (chord fraction) whose edges are bevelled symmetrically to a sharp
  // point over `bevel` of the chord at each end: z = +-(thickness / 2) min(1, x / bevel,
  // (1 - x) / bevel), the wind-tunnel delta wings' section (Polhamus' models are such plates).
  // `points_per_side` intervals a surface with the given spacing in x; named
  // "bevelled plate t/c T, bevel B"; its mean line is the chord (a flat Naca4MeanLine). Throws
  // std::invalid_argument unless 0 < thickness <= 0.2, 0 < bevel <= 0.5 and points_per_side >= 2.
  static Airfoil BevelledPlate(double thickness, double bevel, int points_per_side,
                               Spacing spacing = Spacing::kCosine);
  // Reads a Selig-format file (a title line, then "x z" pairs from the upper TE round to the lower
  // TE). Throws std::runtime_error naming file:line for malformed content.
  static Airfoil FromSeligFile(const std::string& path);
  // The same for text already open (the fuzz harness, tests); `source` names it in messages.
  static Airfoil FromSelig(std::istream& in, const std::string& source);
  // Resamples the contour to `points_per_side` intervals per surface (cosine or uniform in arc
  // length of x), split at the leading edge (the point of minimum x). Keeps the TE gap as it is.
  // The name and the analytic mean line are kept.
  Airfoil Resampled(int points_per_side, Spacing spacing) const;
  // The mean line as `intervals` + 1 points (x/c, z/c) from the LE to the TE, at the chord
  // fractions SpacingParameters(intervals, spacing) of the LE -> TE distance. With an analytic
  // mean line (Naca4, FlatPlate), z is z_c(x) and the chord runs from (0, 0) to (1, 0) exactly;
  // otherwise each point is the mean of the upper and the lower surface at that x (both
  // interpolated linearly in x), the LE the minimum-x point and the TE the midpoint of the first
  // and last points. Throws std::invalid_argument for intervals < 1 or fewer than 3 points.
  std::vector<Vec2> MeanLine(int intervals, Spacing spacing) const;
  // Index of the leading-edge point (minimum x).
  int LeadingEdgeIndex() const;
};

// Parameter values in [0, 1] for `intervals` intervals, uniform or cosine-clustered at both ends.
std::vector<double> SpacingParameters(int intervals, Spacing spacing);

// The first pair of non-adjacent segments of the polyline through `points` (segment j joins
// points j and j + 1) that cross or overlap along a stretch, as (j, k) with j < k; (-1, -1) for a
// simple polyline. Segments that only touch at a point do not count (a closed trailing edge's
// first and last segments share their end).
// FromSelig refuses a contour that has one.
std::pair<int, int> FirstSelfIntersection(const std::vector<Vec2>& points);

}  // namespace upanel

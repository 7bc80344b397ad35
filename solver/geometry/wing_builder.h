// WingBuilder: a closed, watertight lifting-surface component (one Component, its Strips and one
// trailing-edge SheddingLine) lofted through spanwise sections. Used for wings, tails, and -- built
// along y and then moved with Mesh::Transform -- fins and rotor blades.
//
// Geometry, in the builder's frame (the body frame of mesh.h):
// - Every section lies in a plane y = const: its chord along +x from the leading edge, its
//   thickness along z. Sweep and dihedral come only from the section leading-edge points, so the
//   sections stay vertical on a dihedral wing (their thickness is measured in z, not normal to the
//   span). Section y must be strictly monotonic (increasing or decreasing) from first to last.
// - Twist rotates a section about the spanwise axis (parallel to y) through its quarter-chord
//   point LE + (c/4, 0, 0) of the untwisted section; positive is nose-up.
// - Between two given sections the stations interpolate linearly the LE point, chord, twist and
//   the airfoil contour (both airfoils resampled to the same points), so a linear twist is exactly
//   linear in span and a straight-tapered wing has straight edges.
// - An airfoil with an open trailing edge is closed by moving each surface point by x/c times
//   half the gap towards the TE midpoint (a linear thinning, no kink); gaps up to 2 % chord.
//
// Mesh produced (stations ordered by increasing y, whatever order the sections are given in):
// - chordwise_intervals panels per surface and strip, nodes shared by neighbours; the TE node is
//   shared by the upper and lower TE panels.
// - Panels stored strip by strip, each strip lower TE -> LE -> upper TE, then the two tip caps
//   (the lower-y tip first). A cap joins upper and lower contour points of the same index: planar
//   quadrilaterals (the section is planar) with triangles at the LE and the TE.
// - One Strip per spanwise interval: span_station = y of the strip centre, chord the mean of its
//   two stations, width the distance between their quarter-chord points in the y-z plane,
//   LE/TE the midpoints of the stations' chord-line ends.
// - One SheddingLine "<name>.te" along the whole TE, nodes in increasing y, so that a wake panel
//   (nodes[k], nodes[k] + d, nodes[k+1] + d, nodes[k+1]) with d along +x has an upward normal;
//   upper_panels[k] / lower_panels[k] are the TE panels above and below edge k.
// - mirror: the sections describe y >= 0 starting at the root on y = 0; the port half is the
//   exact mirror image (nodes (x, -y, z) bit for bit, the root nodes shared), so the mesh is
//   symmetric to round-off and its y forces cancel.
#pragma once

#include <string>
#include <vector>

#include "solver/geometry/airfoil.h"
#include "solver/geometry/mesh.h"

namespace upanel {

struct WingSection {
  Vec3 leading_edge_body = Vec3::Zero();  // LE of the untwisted section [m]
  double chord = 1.0;                     // [m]
  double twist = 0.0;                     // about the quarter chord, nose-up positive [rad]
  Airfoil airfoil;                        // any point count; resampled by the builder
};

struct WingOptions {
  std::string name = "wing";
  std::vector<WingSection> sections;  // at least two, y strictly monotonic
  int chordwise_intervals = 16;       // panels per surface (upper and lower each) in a strip, >= 2
  Spacing chordwise_spacing = Spacing::kCosine;  // of Airfoil::Resampled, clustered at LE and TE
  // Spanwise panels per segment between consecutive sections: one value per segment, or a single
  // value used for every segment. With mirror, per segment of the starboard half.
  std::vector<int> spanwise_intervals = {8};
  // Within each segment; cosine clusters stations at both ends of every segment.
  Spacing spanwise_spacing = Spacing::kUniform;
  // Sections give y >= 0 from the root (y = 0, within 1e-9 chord, snapped to 0); build the full
  // wing.
  bool mirror = false;

  // False with a message naming the field when the options cannot be built.
  bool IsValid(std::string* error) const;
};

// A straight-tapered wing with linear twist, as root and tip sections.
struct WingPlanform {
  std::string name = "wing";
  double span = 1.0;         // b [m]: tip to tip when mirror, root to tip otherwise (along y)
  double root_chord = 1.0;   // [m]
  double taper_ratio = 1.0;  // tip chord / root chord, > 0
  double le_sweep = 0.0;     // leading-edge sweep [rad], positive aft
  double dihedral = 0.0;     // [rad], positive tip up
  double tip_twist = 0.0;    // [rad], nose-up positive; zero at the root, linear in y
  Airfoil airfoil;           // the same section at root and tip
  Vec3 root_leading_edge_body = Vec3::Zero();  // [m]; y must be 0 when mirror
  bool mirror = true;

  bool IsValid(std::string* error) const;
  // Projected (x-y) planform area [m^2]: b * c_root * (1 + taper) / 2.
  double PlanformArea() const { return span * root_chord * (1.0 + taper_ratio) / 2.0; }
  // Root and tip sections, name and mirror filled in; resolution left at WingOptions' defaults.
  WingOptions ToWingOptions() const;
};

class WingBuilder {
 public:
  // Throws std::invalid_argument with IsValid's message for invalid options.
  explicit WingBuilder(WingOptions options);

  // A mesh holding only this wing (component 0, panels from 0); Mesh::Append it to an aircraft.
  Mesh Build() const;

  const WingOptions& options() const { return options_; }

 private:
  WingOptions options_;
};

}  // namespace upanel

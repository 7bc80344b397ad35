// WingBuilder: a closed, watertight lifting-surface component (one Component, its Strips and one
// trailing-edge SheddingLine) lofted through spanwise sections, or with `thin` the open sheet of
// its mean surface (a zero-thickness wing, mesh.h's thin component). Used for wings, tails, and
// -- built along y and then moved with Mesh::Transform -- fins and rotor blades.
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
// - A tip section of chord 0 (a delta's pointed tip; the first or the last section, the last
//   when mirror is set) is a single node: its strip's panels are triangles (the repeated node in
//   slots 2 and 3) and it has no cap.
// - One Strip per spanwise interval: span_station = y of the strip centre, chord the mean of its
//   two stations, width the distance between their quarter-chord points in the y-z plane,
//   LE/TE the midpoints of the stations' chord-line ends.
// - One SheddingLine "<name>.te" along the whole TE, nodes in increasing y, so that a wake panel
//   (nodes[k], nodes[k] + d, nodes[k+1] + d, nodes[k+1]) with d along +x has an upward normal;
//   upper_panels[k] / lower_panels[k] are the TE panels above and below edge k.
// - mirror: the sections describe y >= 0 starting at the root on y = 0; the port half is the
//   exact mirror image (nodes (x, -y, z) bit for bit, the root nodes shared), so the mesh is
//   symmetric to round-off and its y forces cancel.
//
// Thin wing (WingOptions::thin): the same stations (twist, sweep, dihedral, taper, mirror and the
// interpolation between sections all as above), each the section's mean line instead of its
// contour (Airfoil::MeanLine: chordwise_intervals intervals LE -> TE, chordwise_spacing in x).
// - One sheet, Component::thin set: chordwise_intervals panels per strip, stored strip by strip,
//   each LE -> TE, normals up (+z on an untwisted wing: the side called upper). No tip caps.
// - A section chord of 0 makes a pointed tip (a delta wing): allowed for the first or the last
//   section (the last when mirror is set); that station is a single node and the panels of its
//   strip are triangles (a repeated node in slots 2 and 3, i3 == i2).
// - The SheddingLine "<name>.te" runs as on a closed wing (nodes in increasing y); upper_panels[k]
//   is the TE panel, which traverses edge k as nodes[k] -> nodes[k+1], and lower_panels[k] = -1.
#pragma once

#include <string>
#include <vector>

#include "solver/geometry/airfoil.h"
#include "solver/geometry/mesh.h"

namespace upanel {

struct WingSection {
  Vec3 leading_edge_body = Vec3::Zero();  // LE of the untwisted section [m]
  double chord = 1.0;                     // [m], > 0; 0 allowed at a tip (a pointed tip)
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
  // Build the mean surface as an open sheet instead of the closed wing (see above); a section
  // chord may then be 0 at a tip, and zero-thickness sections (Airfoil::FlatPlate) are accepted.
  bool thin = false;
  // A second shedding line "<name>.le" along the leading edge, for leading-edge separation:
  // nodes in decreasing y (the direction the upper LE panel traverses the edge). On a thin wing
  // the sheet's LE panels are upper_panels and lower_panels is -1; on a closed wing the LE
  // contour point, the panels either side of it upper and lower (physical only where the section
  // is sharp there, a bevelled plate). The LE and TE sheets share a pointed tip's node. A
  // mirrored thin wing sheds two LE lines instead, "<name>.le_right" and "<name>.le_left", each
  // from its tip to the first LE node off the symmetry plane (the root LE panels keep a free
  // edge; wing_builder.cc says why). Every LE line has SheddingLine::separation set.
  bool shed_leading_edge = false;
  // The whole wing turned nose-up about the y axis through the first section's quarter chord [rad],
  // after it is lofted (the case file's incidence_deg).
  double incidence = 0.0;

  // False with a message naming the field when the options cannot be built.
  bool IsValid(std::string* error) const;
};

// A straight-tapered wing with linear twist, as root and tip sections.
struct WingPlanform {
  std::string name = "wing";
  double span = 1.0;         // b [m]: tip to tip when mirror, root to tip otherwise (along y)
  double root_chord = 1.0;   // [m]
  double taper_ratio = 1.0;  // tip chord / root chord, >= 0 (0: a pointed tip)
  double le_sweep = 0.0;     // leading-edge sweep [rad], positive aft
  double dihedral = 0.0;     // [rad], positive tip up
  double tip_twist = 0.0;    // [rad], nose-up positive; zero at the root, linear in y
  Airfoil airfoil;           // the same section at root and tip
  Vec3 root_leading_edge_body = Vec3::Zero();  // [m]; y must be 0 when mirror
  bool mirror = true;
  bool thin = false;         // WingOptions::thin

  bool IsValid(std::string* error) const;
  // Projected (x-y) planform area [m^2]: b * c_root * (1 + taper) / 2.
  double PlanformArea() const { return span * root_chord * (1.0 + taper_ratio) / 2.0; }
  // Root and tip sections, name, mirror and thin filled in; resolution left at WingOptions'
  // defaults.
  WingOptions ToWingOptions() const;
};

// The checks WingOptions and WingPlanform apply to a section's airfoil (enough points, the
// leading edge inside the contour; unless thin, a trailing-edge gap the builder can close and a
// nonzero area), with messages that start with `field`; for other builders of lifting surfaces.
bool WingAirfoilIsValid(const Airfoil& airfoil, const std::string& field, bool thin,
                        std::string* error);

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

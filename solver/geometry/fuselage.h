// Fuselage: a closed, non-lifting component lofted through cross-sections along body x
// (superellipses of given width, height and centre-line z), with a pointed, rounded or flat nose
// and base. Used for aircraft fuselages and nacelles; JunctionBuilder (junction_builder.h) builds
// it around the roots of the wings placed on it, so that body and wings share the junction nodes.
//
// Geometry, in the body frame (mesh.h's axes):
// - A section at x is |y / a|^e + |(z - z0) / b|^e = 1: a = width / 2, b = height / 2, z0 the
//   centre line, e the exponent (2 an ellipse, larger towards a rounded rectangle). Its points are
//   parametrised by theta from the bottom (-z) through starboard (+y) to the top:
//   y = a sgn(sin) |sin theta|^(2/e), z = z0 - b sgn(cos) |cos theta|^(2/e).
// - Between the given sections a, b and z0 are monotone cubic (PCHIP) in x, so a body without
//   overshoot between sections keeps none; e is linear.
// - Nose and base (each `pointed`, `rounded` or `flat`): pointed and rounded extend the body by
//   their length ahead of the first (behind the last) section, at that section's centre z and
//   exponent, scaling a and b by f(s) with s the distance from the tip over the length:
//   pointed f = s (2 - s) (tangent to the section, a point of half-angle atan(2 a / length)),
//   rounded f = sqrt(s (2 - s)) (elliptic). Flat closes the end section with a plane disc of
//   `disc_rings` rings, for an inlet or exhaust face (transpiration).
//
// Mesh produced (Build, or JunctionBuilder with cutouts):
// - circumferential_intervals (even) panels around, port nodes the exact mirror images of the
//   starboard ones; axial stations cosine-spaced from nose to base (clustered at both ends).
// - Panels counter-clockwise seen from outside; a pointed or rounded end is a fan of triangles
//   about its tip node; a flat end a disc of rings about its centre node.
// - No strips. One component named `name`; a flat nose's and base's disc panels are its faces
//   "nose" and "base" (Component::faces, and FuselageLayout), for inlet and exhaust transpiration
//   patches.
// - No shedding lines, unless `shed_base`: then a flat base sheds a wake from its rim, the
//   separated shear layer of a blunt base, into a region open through the base (SheddingLine's
//   open_base, mesh.h, says what the solver does with it). The rim is two lines,
//   "<name>.base_starboard" from the top node down the starboard side to the bottom and
//   "<name>.base_port" from the bottom up the port side to the top (each the other's mirror image
//   reversed, as MirrorSymmetry pairs lines), sharing their end nodes; on each edge the side
//   panel, which traverses it in the line's direction, is the upper panel, and there is no lower.
#pragma once

#include <string>
#include <vector>

#include "solver/geometry/airfoil.h"
#include "solver/geometry/mesh.h"

namespace upanel {

struct FuselageSection {
  double x = 0.0;         // body x [m]
  double width = 0.0;     // full width 2a [m], > 0
  double height = 0.0;    // full height 2b [m], > 0
  double z = 0.0;         // centre line z0 [m]
  double exponent = 2.0;  // superellipse exponent e, in [1, 10]
};

enum class FuselageEnd { kPointed, kRounded, kFlat };

struct FuselageOptions {
  std::string name = "fuselage";
  std::vector<FuselageSection> sections;  // at least two, x strictly increasing
  FuselageEnd nose = FuselageEnd::kPointed;
  double nose_length = 0.0;  // [m], > 0 unless the nose is flat
  FuselageEnd base = FuselageEnd::kFlat;
  double base_length = 0.0;            // [m], > 0 unless the base is flat
  int axial_intervals = 24;            // nose tip (or face) to base, >= 4
  int circumferential_intervals = 24;  // around the full section, even, >= 6
  int disc_rings = 3;                  // rings of a flat end's disc, >= 1
  bool shed_base = false;              // a flat base sheds a wake from its rim (see above)

  bool IsValid(std::string* error) const;
};

// The section shape at one x.
struct FuselageShape {
  double a = 0.0, b = 0.0, z0 = 0.0, exponent = 2.0;
};

// Where a wing's root meets the fuselage, on the starboard side, for Fuselage::Build: the 2n points
// of the root contour in the wing builder's order (0 the TE, 1 .. n-1 the upper surface TE -> LE, n
// the LE, n+1 .. 2n-1 the lower surface LE -> TE), each on the fuselage surface. The fuselage takes
// these points as its nodes (bit for bit, and their mirror images on the port side) and leaves out
// the panels inside the contour.
struct FuselageCutout {
  std::vector<Vec3> root_body;
  std::string name;  // what messages call it (the wing's name); "cutout <k>" when empty
};

// Node indices of a built fuselage that other components share.
struct FuselageLayout {
  // Per cutout, the node index of each root contour point, starboard and port.
  std::vector<std::vector<int>> cutout_starboard_nodes, cutout_port_nodes;
  // Per cutout, the fuselage nodes from its root TE point aft along the fuselage line the root's
  // lower surface lies on, to the base (its tip, or the edge of a flat base) or to the station
  // before the leading edge of a root further aft that lies on that line, starboard and port.
  std::vector<std::vector<int>> cutout_starboard_wake_paths, cutout_port_wake_paths;
  std::vector<int> nose_disc_panels,
      base_disc_panels;  // empty for a pointed or rounded end
};

class Fuselage {
 public:
  // Throws std::invalid_argument with IsValid's message for invalid options.
  explicit Fuselage(FuselageOptions options);

  const FuselageOptions& options() const { return options_; }

  double NoseX() const;                   // the tip (or face) of the nose [m]
  double BaseX() const;                   // the tip (or face) of the base [m]
  FuselageShape ShapeAt(double x) const;  // x clamped to [NoseX, BaseX]
  // The surface point at (x, theta), theta in [0, 2 pi) from the bottom through starboard.
  Vec3 PointAt(double x, double theta) const;
  // theta of a point on (or near) the section at its x: the inverse of PointAt's parametrisation.
  double ThetaOf(const Vec3& x_body) const;
  // |y / a|^e + |(z - z0) / b|^e - 1 at the section through the point: negative inside the body,
  // zero on its surface, positive outside (and outside the body's x range).
  double Level(const Vec3& x_body) const;

  // The fuselage alone (component 0); with cutouts, built around them (see FuselageCutout),
  // throwing std::invalid_argument when a cutout does not fit (the message says why).
  Mesh Build(const std::vector<FuselageCutout>& cutouts = {},
             FuselageLayout* layout = nullptr) const;

 private:
  FuselageOptions options_;
  // The sections' x, a, b and z0, for ShapeAt's interpolation (asked at every node and every
  // step of the junction's bisections).
  std::vector<double> section_x_, section_a_, section_b_, section_z_;
};

}  // namespace upanel

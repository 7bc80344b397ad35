// BodyOfRevolution: a closed, non-lifting component (fuselage, nacelle, sphere, ellipsoid) made
// by revolving a radius profile r(x) about an axis parallel to body x.
//
// - The profile is a polyline of (x, r) points, x strictly increasing, with r = 0 at both ends
//   (closed at both poles; an open-ended body with a flat base is not offered) and r > 0 between.
//   Axial stations are placed in x (cosine or uniform between the end points) and r is linearly
//   interpolated, so give a profile fine enough for the stations, or points at the stations
//   themselves as Sphere/Ellipsoid do.
// - Node (x, r, theta) = origin_body + (x, r sin theta, -r cos theta): theta runs from the bottom
//   (-z) through starboard (+y) to the top. The full body is exactly mirror symmetric in y (the
//   port nodes are the starboard ones with y negated, bit for bit).
// - Panels counter-clockwise seen from outside; at the two poles a fan of triangles whose
//   repeated node is the pole (i3 == i2). Panels stored ring by ring from the nose, theta
//   increasing within a ring. No strips and no shedding lines.
// - half: only theta in [0, pi] (y >= 0), open along y = 0, for a solver that images the body in
//   a symmetry plane; CheckMesh accepts it with MeshCheckOptions::symmetry_plane_y0.
#pragma once

#include <string>
#include <vector>

#include "solver/geometry/airfoil.h"
#include "solver/geometry/mesh.h"

namespace upanel {

struct BodyOfRevolutionOptions {
  std::string name = "body";
  std::vector<Vec2> profile;                 // (x [m], r [m]) from the nose to the tail, see above
  int axial_intervals = 24;                  // >= 2
  Spacing axial_spacing = Spacing::kCosine;  // cosine clusters stations at both poles
  int circumferential_intervals = 24;  // around the full circle (>= 3), or the half circle (>= 2)
  Vec3 origin_body = Vec3::Zero();     // body-frame point of profile x = 0 on the axis [m]
  bool half = false;                   // y >= 0 half only; origin_body.y must then be 0

  bool IsValid(std::string* error) const;
};

class BodyOfRevolution {
 public:
  // Throws std::invalid_argument with IsValid's message for invalid options.
  explicit BodyOfRevolution(BodyOfRevolutionOptions options);

  // A mesh holding only this body (component 0, lifting = false).
  Mesh Build() const;

  const BodyOfRevolutionOptions& options() const { return options_; }

  // Spheroid with semi-axis a along x and b across, centred on the origin: the profile holds the
  // n_axial + 1 cosine-spaced stations x = -a cos(phi), r = b sin(phi), phi = pi i / n_axial,
  // so the stations are uniform in the polar angle phi (for a sphere, cosine spacing in x and
  // uniform polar angle are the same thing) and lie exactly on the surface.
  static BodyOfRevolutionOptions EllipsoidOptions(double a, double b, int n_axial, int n_circ);
  static Mesh Ellipsoid(double a, double b, int n_axial, int n_circ,
                        const Vec3& center_body = Vec3::Zero());
  static Mesh Sphere(double radius, int n_axial, int n_circ,
                     const Vec3& center_body = Vec3::Zero());

 private:
  BodyOfRevolutionOptions options_;
};

}  // namespace upanel

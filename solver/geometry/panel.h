// Panel: the geometry of one constant-strength quadrilateral panel, derived from four corner
// points (any frame). The kernels work in the panel's local frame (l, m, n): n the unit normal from
// the diagonals, l along the first-to-third diagonal, m = n x l; the corners are projected onto the
// mean plane through the centroid. Built by BuildPanels for every panel of a Mesh each time the
// geometry moves.
#pragma once

#include <array>
#include <vector>

#include "solver/geometry/mesh.h"

namespace upanel {

struct Panel {
  std::array<Vec3, 4> corners;        // as given (may be non-planar)
  Vec3 centroid = Vec3::Zero();        // area-weighted centroid of the projected quadrilateral
  Vec3 normal = Vec3::Zero();          // unit, into the fluid
  Vec3 l = Vec3::Zero(), m = Vec3::Zero();  // unit in-plane axes
  std::array<Vec2, 4> local;           // projected corners in (l, m) about the centroid
  double area = 0.0;
  double diameter = 0.0;               // largest corner-to-corner distance
  // Largest distance of a corner from the mean plane [m]: 0 for a planar panel. Its two triangles
  // (the solid angle's) and the bilinear surface through the corners differ by about this much.
  double twist = 0.0;

  static Panel FromCorners(const std::array<Vec3, 4>& corners);
  Vec3 ToLocal(const Vec3& x) const {
    const Vec3 d = x - centroid;
    return {d.dot(l), d.dot(m), d.dot(normal)};
  }
};

// Panels of all mesh panels for nodes given in one frame.
std::vector<Panel> BuildPanels(const Mesh& mesh, const std::vector<Vec3>& nodes);

}  // namespace upanel

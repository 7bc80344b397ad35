#include "solver/geometry/panel.h"

#include <algorithm>

namespace upanel {

Panel Panel::FromCorners(const std::array<Vec3, 4>& corners) {
  Panel p;
  p.corners = corners;
  const Vec3 d1 = corners[2] - corners[0];
  const Vec3 d2 = corners[3] - corners[1];
  Vec3 n = d1.cross(d2);
  const double nn = n.norm();
  // |d1 x d2| / 2 is the exact area of a planar quadrilateral (and of its projection otherwise).
  p.area = 0.5 * nn;
  p.normal = nn > 0.0 ? Vec3(n / nn) : Vec3::UnitZ();
  const Vec3 mean = 0.25 * (corners[0] + corners[1] + corners[2] + corners[3]);
  Vec3 l = d1 - d1.dot(p.normal) * p.normal;
  if (l.norm() < 1e-300) l = p.normal.unitOrthogonal();
  p.l = l.normalized();
  p.m = p.normal.cross(p.l);

  // Projected corners about the vertex mean, then the area centroid of that polygon.
  std::array<Vec2, 4> q;
  for (int k = 0; k < 4; ++k) {
    const Vec3 d = corners[k] - mean;
    q[k] = Vec2(d.dot(p.l), d.dot(p.m));
  }
  double a2 = 0.0;
  Vec2 c = Vec2::Zero();
  for (int k = 0; k < 4; ++k) {
    const Vec2& u = q[k];
    const Vec2& v = q[(k + 1) % 4];
    const double cr = u.x() * v.y() - v.x() * u.y();
    a2 += cr;
    c += cr * (u + v);
  }
  if (std::abs(a2) > 1e-300) c /= (3.0 * a2);
  else c.setZero();
  p.centroid = mean + c.x() * p.l + c.y() * p.m;
  for (int k = 0; k < 4; ++k) p.local[k] = q[k] - c;
  p.twist = 0.0;
  for (int k = 0; k < 4; ++k) p.twist = std::max(p.twist, std::abs((corners[k] - mean).dot(p.normal)));
  p.diameter = 0.0;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) p.diameter = std::max(p.diameter, (corners[a] - corners[b]).norm());
  return p;
}

std::vector<Panel> BuildPanels(const Mesh& mesh, const std::vector<Vec3>& nodes) {
  std::vector<Panel> out(mesh.panels.size());
  for (size_t i = 0; i < mesh.panels.size(); ++i) {
    const auto& ids = mesh.panels[i];
    out[i] = Panel::FromCorners({nodes[ids[0]], nodes[ids[1]], nodes[ids[2]], nodes[ids[3]]});
  }
  return out;
}

}  // namespace upanel

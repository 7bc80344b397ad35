#include "solver/kernels/panel_kernels.h"

#include <cmath>

namespace upanel {

namespace {
constexpr double kInv4Pi = 1.0 / (4.0 * kPi);
}

double TriangleSolidAngle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& x) {
  const Vec3 ra = a - x, rb = b - x, rc = c - x;
  const double la = ra.norm(), lb = rb.norm(), lc = rc.norm();
  const double num = ra.dot(rb.cross(rc));
  const double den = la * lb * lc + ra.dot(rb) * lc + ra.dot(rc) * lb + rb.dot(rc) * la;
  // Van Oosterom & Strackee (1983). The triple product is positive when x lies on the side
  // opposite to the triangle normal, so the sign is flipped to make the solid angle positive on
  // the normal side.
  return -2.0 * std::atan2(num, den);
}

namespace {

// Solid angle of the panel's two triangles (0,1,2) and (0,2,3) seen from x, positive on +n:
// TriangleSolidAngle's terms for both, the distances to the shared corners 0 and 2 taken once.
// Where each triangle's half angle lies within +-pi/2 (den > 0: every point not close to the
// panel) the two arctangents are one, atan2(n1, d1) + atan2(n2, d2) = atan2(n1 d2 + n2 d1,
// d1 d2 - n1 n2), the sum then being inside (-pi, pi); the wake's potential at the collocation
// points and the newest row's unit influences spend most of their time here.
double QuadSolidAngle(const Panel& p, const Vec3& x) {
  const auto& c = p.corners;
  if (!((c[3] - c[0]).squaredNorm() > 0.0 && (c[3] - c[2]).squaredNorm() > 0.0)) {
    return TriangleSolidAngle(c[0], c[1], c[2], x);
  }
  const Vec3 r0 = c[0] - x, r1 = c[1] - x, r2 = c[2] - x, r3 = c[3] - x;
  const double l0 = r0.norm(), l1 = r1.norm(), l2 = r2.norm(), l3 = r3.norm();
  const double d02 = r0.dot(r2);
  const double num1 = r0.dot(r1.cross(r2));
  const double den1 = l0 * l1 * l2 + r0.dot(r1) * l2 + d02 * l1 + r1.dot(r2) * l0;
  const double num2 = r0.dot(r2.cross(r3));
  const double den2 = l0 * l2 * l3 + d02 * l3 + r0.dot(r3) * l2 + r2.dot(r3) * l0;
  if (den1 > 0.0 && den2 > 0.0) {
    return -2.0 * std::atan2(num1 * den2 + num2 * den1, den1 * den2 - num1 * num2);
  }
  return -2.0 * std::atan2(num1, den1) + -2.0 * std::atan2(num2, den2);
}

// Sum over edges of the in-plane edge terms of Int 1/r dS and of its in-plane gradient, for the
// local point (x, y, z) and projected corners. `core2` regularises r.
struct EdgeSums {
  double potential = 0.0;  // Sum h_k L_k
  double gx = 0.0, gy = 0.0;  // Int (x - xi)/r^3 dS in-plane parts: Sum e_y L / d, -Sum e_x L / d
};

EdgeSums SourceEdgeSums(const Panel& p, const Vec3& local, double core2) {
  EdgeSums s;
  double r[4];
  for (int k = 0; k < 4; ++k) {
    const double dx = local.x() - p.local[k].x();
    const double dy = local.y() - p.local[k].y();
    r[k] = std::sqrt(dx * dx + dy * dy + local.z() * local.z() + core2);
  }
  for (int k = 0; k < 4; ++k) {
    const int k1 = (k + 1) % 4;
    const double ex = p.local[k1].x() - p.local[k].x();
    const double ey = p.local[k1].y() - p.local[k].y();
    const double d = std::sqrt(ex * ex + ey * ey);
    if (d < 1e-14 * p.diameter) continue;  // degenerate edge of a triangle
    const double sum = r[k] + r[k1];
    const double denom = sum - d;
    if (denom <= 1e-300) continue;  // x on the edge itself: the log is infinite; skipped
    const double L = std::log((sum + d) / denom);
    // Signed distance from the projection of x to the edge line, positive inside (CCW polygon).
    const double h = (ex * (local.y() - p.local[k].y()) - ey * (local.x() - p.local[k].x())) / d;
    s.potential += h * L;
    s.gx += ey / d * L;
    s.gy += -ex / d * L;
  }
  return s;
}

}  // namespace

PanelPotentials PanelPotentialsAt(const Panel& p, const Vec3& x, bool on_panel_inside,
                                  double far_factor) {
  PanelPotentials out;
  const Vec3 local = p.ToLocal(x);
  const double dist = local.norm();
  if (!on_panel_inside && dist > far_factor * p.diameter) {
    out.source = kInv4Pi * p.area / dist;
    out.doublet = kInv4Pi * p.area * local.z() / (dist * dist * dist);
    return out;
  }
  double omega;
  if (on_panel_inside) {
    omega = -2.0 * kPi;
  } else {
    omega = QuadSolidAngle(p, x);
  }
  const EdgeSums e = SourceEdgeSums(p, on_panel_inside ? Vec3::Zero() : local, 0.0);
  // Int 1/r dS = Sum h L - z * Omega (z and Omega have the same sign).
  const double z = on_panel_inside ? 0.0 : local.z();
  out.source = kInv4Pi * (e.potential - z * omega);
  out.doublet = kInv4Pi * omega;
  return out;
}

namespace {

// A point closer to a twisted panel's mean plane than this many twists, and within a diameter of
// its centroid, may lie between its two triangles' fold and the bilinear surface (BilinearSolidAngle).
constexpr double kFoldReach = 4.0;
constexpr int kMaxBilinearDepth = 8;  // 4^8 sub-panels at most, only next to the point

// The solid angle of the bilinear surface through the panel's corners: the two triangles' where
// the point is clear of their fold, else the sum over the surface's four quarters (corners, edge
// midpoints and the corners' mean all lie on it), each a quarter as twisted as its parent (the
// surface's twist goes with the product of its two sides).
double BilinearSolidAngle(const Panel& p, const Vec3& x, int depth) {
  const Vec3 local = p.ToLocal(x);
  if (depth >= kMaxBilinearDepth || !(std::abs(local.z()) < kFoldReach * p.twist) ||
      local.norm() > p.diameter) {
    return QuadSolidAngle(p, x);
  }
  const auto& c = p.corners;
  const Vec3 m01 = 0.5 * (c[0] + c[1]), m12 = 0.5 * (c[1] + c[2]), m23 = 0.5 * (c[2] + c[3]),
             m30 = 0.5 * (c[3] + c[0]), mid = 0.25 * (c[0] + c[1] + c[2] + c[3]);
  return BilinearSolidAngle(Panel::FromCorners({c[0], m01, mid, m30}), x, depth + 1) +
         BilinearSolidAngle(Panel::FromCorners({m01, c[1], m12, mid}), x, depth + 1) +
         BilinearSolidAngle(Panel::FromCorners({mid, m12, c[2], m23}), x, depth + 1) +
         BilinearSolidAngle(Panel::FromCorners({m30, mid, m23, c[3]}), x, depth + 1);
}

}  // namespace

double DoubletPotential(const Panel& p, const Vec3& x, double far_factor) {
  const Vec3 local = p.ToLocal(x);
  const double dist = local.norm();
  if (dist > far_factor * p.diameter) return kInv4Pi * p.area * local.z() / (dist * dist * dist);
  return kInv4Pi * BilinearSolidAngle(p, x, 0);
}

Vec3 SourceVelocity(const Panel& p, const Vec3& x, double core, double far_factor) {
  const Vec3 local = p.ToLocal(x);
  const double dist = local.norm();
  Vec3 v_local;
  if (dist > far_factor * p.diameter) {
    v_local = p.area * local / (dist * dist * dist);
  } else {
    const EdgeSums e = SourceEdgeSums(p, local, core * core);
    v_local = Vec3(e.gx, e.gy, QuadSolidAngle(p, x));
  }
  // Int (x - q)/r^3 dS is the velocity of a unit physical source times 4 pi; the paper's source
  // is of the opposite sign.
  v_local *= -kInv4Pi;
  return v_local.x() * p.l + v_local.y() * p.m + v_local.z() * p.normal;
}

Vec3 VortexSegmentVelocity(const Vec3& a, const Vec3& b, const Vec3& x, double core) {
  const Vec3 r1 = x - a, r2 = x - b, r0 = b - a;
  const double l0sq = r0.squaredNorm();
  if (l0sq < 1e-28) return Vec3::Zero();
  const Vec3 cr = r1.cross(r2);
  const double crsq = cr.squaredNorm();
  const double n1 = r1.norm(), n2 = r2.norm();
  if (n1 < 1e-300 || n2 < 1e-300) return Vec3::Zero();
  const double h2 = crsq / l0sq;  // squared distance from the line
  const double rc4 = core * core * core * core;
  // Biot-Savart: (cr / crsq) * r0.(r1/n1 - r2/n2) / 4pi, with 1/h^2 replaced by h^2/sqrt(h^4+rc^4)
  // / h^2 ... written without dividing by crsq when it vanishes.
  const double k = r0.dot(r1 / n1 - r2 / n2) * kInv4Pi;
  const double denom = l0sq * std::sqrt(h2 * h2 + rc4);
  if (denom < 1e-300) return Vec3::Zero();
  return cr * (k / denom);
}

Vec3 DoubletVelocity(const Panel& p, const Vec3& x, double core) {
  Vec3 v = Vec3::Zero();
  for (int k = 0; k < 4; ++k) {
    v -= VortexSegmentVelocity(p.corners[k], p.corners[(k + 1) % 4], x, core);
  }
  return v;
}

}  // namespace upanel

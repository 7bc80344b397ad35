#include "solver/wake/surface_proximity.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace upanel {

namespace {

// Closest point of triangle (a, b, c) to p (C. Ericson, Real-Time Collision Detection, 5.1.5).
Vec3 ClosestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

Vec3 ClosestOnPanel(const Vec3& p, const Panel& q) {
  const Vec3 t1 = ClosestOnTriangle(p, q.corners[0], q.corners[1], q.corners[2]);
  if ((q.corners[3] - q.corners[2]).squaredNorm() == 0.0 || (q.corners[3] - q.corners[0]).squaredNorm() == 0.0)
    return t1;
  const Vec3 t2 = ClosestOnTriangle(p, q.corners[0], q.corners[2], q.corners[3]);
  return (t1 - p).squaredNorm() <= (t2 - p).squaredNorm() ? t1 : t2;
}

// Where segment p -> q crosses triangle (a, b, c): the fraction t in [0, 1] along it, or -1 when
// it does not (Moller-Trumbore; a segment in the triangle's plane does not cross).
double SegmentCrossesTriangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b,
                              const Vec3& c) {
  const Vec3 d = q - p, e1 = b - a, e2 = c - a;
  const Vec3 h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) <= 1e-14 * e1.norm() * e2.norm() * d.norm()) return -1.0;
  const double inv = 1.0 / det;
  const Vec3 s = p - a;
  const double u = inv * s.dot(h);
  if (u < 0.0 || u > 1.0) return -1.0;
  const Vec3 qv = s.cross(e1);
  const double v = inv * d.dot(qv);
  if (v < 0.0 || u + v > 1.0) return -1.0;
  const double t = inv * e2.dot(qv);
  // t = 0 is a node that starts on the sheet (a shedding edge's own row): not a crossing.
  return t > 1e-12 && t <= 1.0 ? t : -1.0;
}

double SegmentCrossesPanel(const Vec3& p, const Vec3& q, const Panel& w) {
  const double t = SegmentCrossesTriangle(p, q, w.corners[0], w.corners[1], w.corners[2]);
  if (t >= 0.0) return t;
  if ((w.corners[3] - w.corners[2]).squaredNorm() == 0.0 || (w.corners[3] - w.corners[0]).squaredNorm() == 0.0)
    return -1.0;
  return SegmentCrossesTriangle(p, q, w.corners[0], w.corners[2], w.corners[3]);
}

}  // namespace

SurfaceProximity::SurfaceProximity(const std::vector<Panel>& panels, const std::vector<bool>& thick,
                                   double standoff)
    : SurfaceProximity(panels, thick, std::vector<double>(panels.size(), standoff)) {}

SurfaceProximity::SurfaceProximity(const std::vector<Panel>& panels, const std::vector<bool>& thick,
                                   const std::vector<double>& standoff)
    : panels_(panels), thick_(thick) {
  box_min_ = Vec3::Constant(std::numeric_limits<double>::max());
  box_max_ = -box_min_;
  for (size_t i = 0; i < panels_.size(); ++i) {
    const Panel& p = panels_[i];
    standoff_.push_back(standoff.at(i) * std::sqrt(p.area));
    max_standoff_ = std::max(max_standoff_, standoff_.back());
    min_standoff_ = std::min(min_standoff_, standoff_.back());
    for (const Vec3& c : p.corners) {
      box_min_ = box_min_.cwiseMin(c);
      box_max_ = box_max_.cwiseMax(c);
    }
  }
  box_min_ -= Vec3::Constant(max_standoff_);
  box_max_ += Vec3::Constant(max_standoff_);
}

SurfaceProximity::Near SurfaceProximity::Nearest(const Vec3& x) const {
  Near best;
  if (panels_.empty() || (x.array() < box_min_.array()).any() || (x.array() > box_max_.array()).any())
    return best;
  double best_d2 = std::numeric_limits<double>::max();
  std::vector<std::pair<int, double>> candidates;  // panel, squared distance
  for (size_t i = 0; i < panels_.size(); ++i) {
    const Panel& p = panels_[i];
    // Cull by the centroid: no point of the panel is nearer than |x - c| - diameter.
    const double reach = (x - p.centroid).norm() - p.diameter;
    // Keep every panel that may lie within the blending distance of the nearest (see below).
    if (reach > max_standoff_ ||
        (reach > 0.0 && best_d2 < std::numeric_limits<double>::max() &&
         reach > std::sqrt(best_d2) + 0.25 * min_standoff_))
      continue;
    const Vec3 c = ClosestOnPanel(x, p);
    const double d2 = (x - c).squaredNorm();
    candidates.emplace_back(static_cast<int>(i), d2);
    if (d2 < best_d2) {
      best_d2 = d2;
      best.panel = static_cast<int>(i);
      best.closest = c;
    }
  }
  if (best.panel < 0) return best;
  // The side: when the nearest point is on an edge or corner several panels are nearest alike,
  // and one panel's normal alone may call an outside point inside. Their normals are blended,
  // each weighted by how nearly it ties (1 at the nearest distance, falling linearly to 0 a
  // quarter standoff further), so the normal -- and with it where a node is evaluated or put --
  // moves continuously with the node: no decision flips on round-off (blade images stay images).
  // The standoff is blended alike, since neighbouring panels differ in size.
  Vec3 normal = Vec3::Zero();
  double standoff = 0.0, weight = 0.0;
  const double best_d = std::sqrt(best_d2), blend = 0.25 * min_standoff_;
  for (const auto& [i, d2] : candidates) {
    const double w = 1.0 - (std::sqrt(d2) - best_d) / blend;
    if (w <= 0.0) continue;
    normal += w * panels_[i].normal;
    standoff += w * standoff_[i];
    weight += w;
  }
  best.standoff = standoff / weight;
  best.normal = normal.normalized();
  const double along = (x - best.closest).dot(normal);
  best.distance = best_d * (along < 0.0 ? -1.0 : 1.0);
  // Near: within the standoff on either side, or anywhere inside a thick body (that the cull
  // reached, i.e. within the largest standoff of its surface).
  const bool inside = thick_[best.panel] && best.distance < 0.0;
  if (!inside && std::abs(best.distance) >= best.standoff) best.panel = -1;
  return best;
}

Vec3 SurfaceProximity::EvaluationPoint(const Vec3& x) const {
  const Near n = Nearest(x);
  if (n.panel < 0) return x;
  if (thick_[n.panel]) return n.closest + n.standoff * n.normal;
  // A sheet: stay on the node's own side.
  return n.closest + (n.distance < 0.0 ? -1.0 : 1.0) * n.standoff * n.normal;
}

Vec3 SurfaceProximity::PushedOut(const Vec3& x, int* moved) const {
  const Near n = Nearest(x);
  if (n.panel < 0 || !thick_[n.panel]) return x;
  if (moved) ++*moved;
  return n.closest + n.standoff * n.normal;
}

Vec3 SurfaceProximity::KeptOff(const Vec3& x, int* moved) const {
  const Near n = Nearest(x);
  if (n.panel < 0 || thick_[n.panel]) return x;
  if (moved) ++*moved;
  return n.closest + (n.distance < 0.0 ? -1.0 : 1.0) * n.standoff * n.normal;
}

Vec3 SurfaceProximity::KeptOnSide(const Vec3& from, const Vec3& to, int* moved) const {
  if (panels_.empty()) return to;
  const Vec3 lo = from.cwiseMin(to), hi = from.cwiseMax(to);
  if ((hi.array() < box_min_.array()).any() || (lo.array() > box_max_.array()).any()) return to;
  // The first sheet panel the step crosses, if any.
  double first = 2.0;
  int crossed = -1;
  const Vec3 mid = 0.5 * (from + to);
  const double half = 0.5 * (to - from).norm();
  for (size_t i = 0; i < panels_.size(); ++i) {
    if (thick_[i]) continue;
    const Panel& p = panels_[i];
    if ((mid - p.centroid).norm() > half + p.diameter) continue;
    const double t = SegmentCrossesPanel(from, to, p);
    if (t >= 0.0 && t < first) {
      first = t;
      crossed = static_cast<int>(i);
    }
  }
  if (crossed < 0) return to;
  if (moved) ++*moved;
  // Stopped where it would cross, a standoff off the sheet on the side it came from.
  const Panel& p = panels_[crossed];
  const Vec3 hit = from + first * (to - from);
  const double side = (from - hit).dot(p.normal) < 0.0 ? -1.0 : 1.0;
  return hit + side * standoff_[crossed] * p.normal;
}

}  // namespace upanel

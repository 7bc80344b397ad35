#include "solver/two_d/panel_kernels_2d.h"

#include <cmath>

namespace upanel::two_d {

LinePanel LinePanel::FromEnds(const Vec2& a, const Vec2& b) {
  LinePanel p;
  p.a = a;
  p.b = b;
  p.centre = 0.5 * (a + b);
  p.length = (b - a).norm();
  p.tangent = p.length > 0.0 ? Vec2((b - a) / p.length) : Vec2::Zero();
  p.normal = Vec2(p.tangent.y(), -p.tangent.x());
  return p;
}

double DoubletSegmentPotential(const Vec2& a, const Vec2& b, const Vec2& x) {
  // The angle from (x - b) to (x - a), measured counter-clockwise on the page, lies in
  // (-pi, pi] and flips sign across the segment only: the cut of the potential is the segment.
  const Vec2 ra = x - a, rb = x - b;
  return std::atan2(Cross2(rb, ra), rb.dot(ra)) / (2.0 * kPi);
}

LinearDoubletPotential LinearDoubletSegmentPotential(const Vec2& a, const Vec2& b,
                                                     const Vec2& x) {
  // phi = 1/(2 pi) Int_0^l mu(s) eta / ((xi - s)^2 + eta^2) ds in the segment's local frame, with
  // Int s eta / (...) ds = xi A - eta ln(r_a / r_b), A the subtended angle.
  const Vec2 ra = x - a, rb = x - b;
  const double l = (b - a).norm();
  const Vec2 t = (b - a) / l;
  const Vec2 n(t.y(), -t.x());
  const double xi = ra.dot(t), eta = ra.dot(n);
  const double angle = std::atan2(Cross2(rb, ra), rb.dot(ra));
  const double na = ra.norm(), nb = rb.norm();
  const double log_term = na > 0.0 && nb > 0.0 ? eta * std::log(na / nb) : 0.0;
  const double first_moment = (xi * angle - log_term) / l;  // Int (s/l) kernel ds
  LinearDoubletPotential p;
  p.at_a = (angle - first_moment) / (2.0 * kPi);
  p.at_b = first_moment / (2.0 * kPi);
  return p;
}

double SemiInfiniteDoubletPotential(const Vec2& start, const Vec2& direction, const Vec2& x) {
  // The far end a = start + L direction, L -> infinity: x - a points along -direction.
  const Vec2 rb = x - start;
  const Vec2 ra = -direction;
  return std::atan2(Cross2(rb, ra), rb.dot(ra)) / (2.0 * kPi);
}

namespace {

// Int_0^l ln r ds for the panel, r the distance from x to the point s along the panel.
double LogIntegral(const LinePanel& p, const Vec2& x) {
  const Vec2 ra = x - p.a, rb = x - p.b;
  const double xi = ra.dot(p.tangent), eta = ra.dot(p.normal);
  const double r1 = ra.norm(), r2 = rb.norm();
  const double term1 = r1 > 0.0 ? xi * std::log(r1) : 0.0;
  const double term2 = r2 > 0.0 ? (xi - p.length) * std::log(r2) : 0.0;
  const double angle = std::atan2(Cross2(rb, ra), rb.dot(ra));  // theta_b - theta_a, local frame
  return term1 - term2 - p.length + eta * angle;
}

}  // namespace

double SourcePanelPotential(const LinePanel& p, const Vec2& x) {
  return -LogIntegral(p, x) / (2.0 * kPi);
}

Vec2 SourcePanelVelocity(const LinePanel& p, const Vec2& x) {
  const Vec2 ra = x - p.a, rb = x - p.b;
  const double u_t = std::log(ra.norm() / rb.norm());
  const double u_n = std::atan2(Cross2(rb, ra), rb.dot(ra));
  return -(u_t * p.tangent + u_n * p.normal) / (2.0 * kPi);
}

Vec2 VortexVelocity(const Vec2& vortex, double circulation, double core_radius, const Vec2& x) {
  const Vec2 d = x - vortex;
  const double r2 = d.squaredNorm();
  if (r2 == 0.0) return Vec2::Zero();
  const double rc2 = core_radius * core_radius;
  const double denom = std::sqrt(r2 * r2 + rc2 * rc2);
  return circulation / (2.0 * kPi * denom) * Vec2(d.y(), -d.x());
}

}  // namespace upanel::two_d

#include "solver/wake/vortex_cylinder.h"

#include <algorithm>
#include <cmath>

namespace upanel {

Vec3 VortexCylinder::Velocity(const Vec3& x) const {
  if (gamma == 0.0) return Vec3::Zero();
  const double R = radius;
  const Vec3 d = x - start;
  double z = d.dot(axis);
  Vec3 radial = d - z * axis;
  double r = radial.norm();
  const Vec3 e_r = r > 1e-12 * R ? Vec3(radial / r) : Vec3::Zero();
  // Keep off the start edge, where the velocity is log-singular.
  const double edge = std::hypot(r - R, z);
  if (edge < edge_core && edge_core > 0.0) {
    const double s = edge_core / std::max(edge, 1e-12 * R);
    if (edge > 1e-12 * R) {
      r = R + (r - R) * s;
      z *= s;
    } else {
      r = R + edge_core;
    }
  }
  if (r < 1e-9 * R) {  // on the axis: the classic solenoid result, no radial velocity
    return 0.5 * gamma * (1.0 + z / std::hypot(R, z)) * axis;
  }
  // At r = R, k0 = 1 and (R - r) Pi(k0^2, k) is 0 times infinity: within 1e-5 R of the sheet the
  // field is interpolated linearly in r between the two sides of that band, so it stays continuous
  // (u_z jumps by gamma across the sheet itself, smeared here over the band).
  const double band = 1e-5 * R;
  if (std::abs(r - R) < band) {
    const double f = (r - (R - band)) / (2.0 * band);
    return (1.0 - f) * OffSheet(R - band, z, e_r) + f * OffSheet(R + band, z, e_r);
  }
  return OffSheet(r, z, e_r);
}

Vec3 VortexCylinder::OffSheet(double r, double z, const Vec3& e_r) const {
  const double R = radius;
  const double m = 4.0 * r * R / ((R + r) * (R + r) + z * z);  // k^2
  const double k = std::sqrt(m);
  const double k0sq = 4.0 * r * R / ((R + r) * (R + r));
  const double K = std::comp_ellint_1(k), E = std::comp_ellint_2(k);
  const double Pi = std::comp_ellint_3(k, k0sq);
  const double step = r < R ? 1.0 : 0.0;  // (R - r + |R - r|) / (2 |R - r|)
  const double u_z =
      0.5 * gamma * (step + z * k / (2.0 * kPi * std::sqrt(r * R)) * (K + (R - r) / (R + r) * Pi));
  const double u_r = -gamma / (2.0 * kPi) * std::sqrt(R / r) * ((2.0 - m) / k * K - 2.0 / k * E);
  return u_z * axis + u_r * e_r;
}

}  // namespace upanel

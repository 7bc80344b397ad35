// VortexCylinder: the closed form of a semi-infinite vortex cylinder against a direct sum of the
// vortex rings it is made of (400-sided polygons through the Biot-Savart segment kernel, the
// ring positions z0 = R tan(u) at the midpoints of 6000 equal steps in u), at points inside,
// outside, near the start plane and downstream; and its two classical limits.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/kernels/panel_kernels.h"
#include "solver/wake/vortex_cylinder.h"

namespace upanel {
namespace {

Vec3 RingStack(const VortexCylinder& c, const Vec3& x) {
  // Local axes: the cylinder along +z of (e1, e2, axis).
  const Vec3 e1 = c.axis.unitOrthogonal(), e2 = c.axis.cross(e1);
  const int sides = 400, rings = 6000;
  Vec3 v = Vec3::Zero();
  for (int i = 0; i < rings; ++i) {
    const double u = (i + 0.5) * (0.5 * kPi) / rings;
    const double z0 = c.radius * std::tan(u);
    const double dz = c.radius / (std::cos(u) * std::cos(u)) * (0.5 * kPi) / rings;
    for (int j = 0; j < sides; ++j) {
      const double a = 2 * kPi * j / sides, b = 2 * kPi * (j + 1) / sides;
      const Vec3 p = c.start + z0 * c.axis + c.radius * (std::cos(a) * e1 + std::sin(a) * e2);
      const Vec3 q = c.start + z0 * c.axis + c.radius * (std::cos(b) * e1 + std::sin(b) * e2);
      v += c.gamma * dz * VortexSegmentVelocity(p, q, x, 0.0);
    }
  }
  return v;
}

TEST(VortexCylinder, ClosedFormMatchesTheRingsItIsMadeOf) {
  VortexCylinder c;
  c.start = Vec3(0.3, -0.2, 1.0);
  c.axis = Vec3(0.1, 0.2, -1.0).normalized();
  c.radius = 1.2;
  c.gamma = 9.0;
  const Vec3 e1 = c.axis.unitOrthogonal();
  // (r / R, z / R): inside, outside, above and below the start plane, far downstream.
  const double points[][2] = {{0.0, 0.5}, {0.4, 0.0}, {0.5, -0.6}, {0.8, 0.3},
                              {1.3, 0.2}, {2.0, -1.0}, {0.6, 3.0},  {1.1, -0.3}};
  for (const auto& p : points) {
    const Vec3 x = c.start + p[0] * c.radius * e1 + p[1] * c.radius * c.axis;
    const Vec3 exact = RingStack(c, x), closed = c.Velocity(x);
    EXPECT_LT((closed - exact).norm(), 2e-4 * c.gamma) << "r/R " << p[0] << " z/R " << p[1]
                                                        << " closed " << closed.transpose()
                                                        << " rings " << exact.transpose();
  }
}

TEST(VortexCylinder, HalfTheInnerVelocityAtItsStartAndAllOfItFarDownstream) {
  VortexCylinder c;
  c.radius = 2.0;
  c.gamma = 4.0;
  for (double r : {0.0, 0.5, 1.5}) {
    EXPECT_NEAR(c.Velocity(Vec3(r, 0, 0)).z(), 2.0, 1e-9) << r;       // the start plane
    EXPECT_NEAR(c.Velocity(Vec3(r, 0, 1e4)).z(), 4.0, 1e-6) << r;     // far inside
    EXPECT_NEAR(c.Velocity(Vec3(r, 0, -1e4)).norm(), 0.0, 1e-6) << r; // far upstream
  }
  EXPECT_NEAR(c.Velocity(Vec3(3.0, 0, 1e4)).norm(), 0.0, 1e-6);       // outside, far downstream
  // Bounded at the start edge with a core.
  c.edge_core = 0.1;
  EXPECT_LT(c.Velocity(Vec3(2.0, 0, 0)).norm(), 10.0);
}

}  // namespace
}  // namespace upanel

// The panel's solid angle (DoubletPotential's exact branch) against the sum of its two
// triangles' (TriangleSolidAngle): one arctangent where both half angles are within +-pi/2, two
// elsewhere, the same value to round-off at any distance, on either side and close to the panel,
// wherever the point is clear of the warped panel's fold (closer to the mean plane than 4 twists
// and within a diameter, DoubletPotential takes the bilinear surface instead: kernels_test.cc).
#include <gtest/gtest.h>

#include <random>

#include "solver/kernels/panel_kernels.h"

namespace upanel {
namespace {

TEST(QuadSolidAngle, IsTheSumOfItsTwoTrianglesToRoundOff) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  // A skewed, slightly warped quadrilateral, as a rolled-up wake panel is.
  const Panel p = Panel::FromCorners(
      {Vec3(0, 0, 0), Vec3(0.3, 0.05, 0.02), Vec3(0.35, 0.2, -0.03), Vec3(-0.02, 0.25, 0.01)});
  const auto& c = p.corners;
  const double huge = 1e9;  // never the point-doublet branch
  int compared = 0;
  for (double scale : {0.01, 0.1, 1.0, 10.0}) {
    for (int i = 0; i < 2000; ++i) {
      const Vec3 x = p.centroid + scale * Vec3(u(rng), u(rng), u(rng));
      const Vec3 local = p.ToLocal(x);
      if (std::abs(local.z()) < 4.0 * p.twist && local.norm() <= p.diameter) continue;
      ++compared;
      const double triangles =
          TriangleSolidAngle(c[0], c[1], c[2], x) + TriangleSolidAngle(c[0], c[2], c[3], x);
      const double quad = 4.0 * kPi * DoubletPotential(p, x, huge);
      ASSERT_NEAR(quad, triangles, 1e-14 * std::max(1.0, std::abs(triangles)))
          << "scale " << scale << " point " << x.transpose();
    }
  }
  EXPECT_GT(compared, 4000);
  // A triangle (corner 3 on corner 0) has one term.
  const Panel t = Panel::FromCorners({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 0)});
  const Vec3 x(0.2, 0.3, 0.4);
  EXPECT_NEAR(4.0 * kPi * DoubletPotential(t, x, huge),
              TriangleSolidAngle(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), x), 1e-15);
}

}  // namespace
}  // namespace upanel

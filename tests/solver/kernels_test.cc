// The closed-form panel kernels against brute-force quadrature and against each other.
#include <gtest/gtest.h>

#include "solver/kernels/panel_kernels.h"
#include "support/quadrature.h"

namespace upanel {
namespace {

constexpr double kInv4Pi = 1.0 / (4.0 * kPi);

Panel SkewQuad() {
  // Planar, non-rectangular, counter-clockwise seen from +z-ish normal (tilted plane).
  const Mat3 tilt = Eigen::AngleAxisd(0.3, Vec3(1, 2, 0).normalized()).toRotationMatrix();
  std::array<Vec3, 4> c = {Vec3(0, 0, 0), Vec3(1.0, 0.1, 0), Vec3(1.2, 0.8, 0), Vec3(-0.1, 0.6, 0)};
  for (auto& x : c) x = tilt * x + Vec3(0.3, -0.2, 0.5);
  return Panel::FromCorners(c);
}

std::vector<Vec3> Probes(const Panel& p) {
  std::vector<Vec3> out;
  const double d = p.diameter;
  for (double h : {0.4, 1.0, 2.5}) {
    out.push_back(p.centroid + h * d * p.normal);
    out.push_back(p.centroid - h * d * p.normal + 0.3 * d * p.l);
    out.push_back(p.centroid + 0.5 * h * d * p.normal + 0.9 * d * p.m);
  }
  out.push_back(p.centroid + 1.5 * d * p.l);  // in plane, outside the panel
  return out;
}

TEST(PanelKernels, SourceAndDoubletPotentialsMatchQuadrature) {
  const Panel p = SkewQuad();
  for (const Vec3& x : Probes(p)) {
    const PanelPotentials pot = PanelPotentialsAt(p, x, false, 1e9);
    const double src = kInv4Pi * testing::IntegrateQuad<double>(p.corners, 120, [&](const Vec3& q) {
                         return 1.0 / (x - q).norm();
                       });
    const double dbl = kInv4Pi * testing::IntegrateQuad<double>(p.corners, 120, [&](const Vec3& q) {
                         const Vec3 r = x - q;
                         return p.normal.dot(r) / std::pow(r.norm(), 3);
                       });
    EXPECT_NEAR(pot.source, src, 1e-9 + 1e-7 * std::abs(src));
    EXPECT_NEAR(pot.doublet, dbl, 1e-9 + 1e-6 * std::abs(dbl));
  }
}

TEST(PanelKernels, SourceVelocityMatchesQuadrature) {
  const Panel p = SkewQuad();
  for (const Vec3& x : Probes(p)) {
    const Vec3 v = SourceVelocity(p, x, 0.0, 1e9);
    const Vec3 ref = -kInv4Pi * testing::IntegrateQuad<Vec3>(p.corners, 120, [&](const Vec3& q) {
                       const Vec3 r = x - q;
                       return Vec3(r / std::pow(r.norm(), 3));
                     });
    EXPECT_LT((v - ref).norm(), 1e-6 * ref.norm() + 1e-9);
  }
}

TEST(PanelKernels, VelocitiesAreGradientsOfPotentials) {
  const Panel p = SkewQuad();
  const double h = 1e-6;
  for (const Vec3& x : Probes(p)) {
    Vec3 grad_src, grad_dbl;
    for (int k = 0; k < 3; ++k) {
      const Vec3 dx = h * Vec3::Unit(k);
      const PanelPotentials a = PanelPotentialsAt(p, x + dx, false, 1e9);
      const PanelPotentials b = PanelPotentialsAt(p, x - dx, false, 1e9);
      grad_src(k) = (a.source - b.source) / (2 * h);
      grad_dbl(k) = (a.doublet - b.doublet) / (2 * h);
    }
    EXPECT_LT((SourceVelocity(p, x, 0.0, 1e9) - grad_src).norm(), 1e-6 * grad_src.norm() + 1e-8);
    // A doublet panel's velocity equals its vortex ring's.
    EXPECT_LT((DoubletVelocity(p, x, 0.0) - grad_dbl).norm(), 1e-6 * grad_dbl.norm() + 1e-8);
  }
}

TEST(PanelKernels, DoubletJumpsByOneAcrossThePanel) {
  const Panel p = SkewQuad();
  const double eps = 1e-9 * p.diameter;
  EXPECT_NEAR(DoubletPotential(p, p.centroid + eps * p.normal), 0.5, 1e-6);
  EXPECT_NEAR(DoubletPotential(p, p.centroid - eps * p.normal), -0.5, 1e-6);
  EXPECT_NEAR(PanelPotentialsAt(p, p.centroid, true).doublet, -0.5, 1e-15);
  // The source potential is continuous: the centroid limit equals a point just off the panel.
  EXPECT_NEAR(PanelPotentialsAt(p, p.centroid, true).source,
              PanelPotentialsAt(p, p.centroid - eps * p.normal).source, 1e-7);
}

TEST(PanelKernels, FarFieldErrorAtTheSwitchIsSmallAndFallsAsDistanceSquared) {
  // The monopole/dipole far field has no first-moment error (the expansion is about the area
  // centroid), so its error falls as (d/r)^2: stated bounds 2.5e-3 (potential) and 6e-3
  // (velocity) at the 5-diameter switch, a quarter of that at 10 diameters.
  const Panel p = SkewQuad();
  for (const Vec3& dir : {Vec3(1, 0, 0), Vec3(0.3, 0.4, 0.87).normalized(), Vec3(0, -1, 1).normalized()}) {
    for (double r : {5.0, 10.0}) {
      const double scale = (5.0 / r) * (5.0 / r);
      const Vec3 x = p.centroid + (r + 0.01) * p.diameter * dir;
      const PanelPotentials exact = PanelPotentialsAt(p, x, false, 1e9);
      const PanelPotentials far = PanelPotentialsAt(p, x, false, r);
      EXPECT_NEAR(far.source, exact.source, 2.5e-3 * scale * std::abs(exact.source));
      EXPECT_NEAR(far.doublet, exact.doublet, 2.5e-3 * scale * std::abs(exact.source));
      const Vec3 vs = SourceVelocity(p, x, 0.0, 1e9), vf = SourceVelocity(p, x, 0.0, r);
      EXPECT_LT((vs - vf).norm(), 6e-3 * scale * vs.norm());
    }
  }
}

TEST(PanelKernels, VortexSegmentFollowsBiotSavartAndItsCore) {
  // Infinite-line limit: a long segment along z gives 1/(2 pi h) at distance h.
  const Vec3 a(0, 0, -1e4), b(0, 0, 1e4);
  const Vec3 v = VortexSegmentVelocity(a, b, Vec3(0.5, 0, 0), 0.0);
  EXPECT_NEAR(v.y(), 1.0 / (2 * kPi * 0.5), 1e-8);
  EXPECT_NEAR(v.x(), 0.0, 1e-14);
  // Vatistas n=2: at h = rc the speed is 1/sqrt(2) of the singular value; finite on the axis.
  const Vec3 vc = VortexSegmentVelocity(a, b, Vec3(0.1, 0, 0), 0.1);
  EXPECT_NEAR(vc.y(), 1.0 / (2 * kPi * 0.1) / std::sqrt(2.0), 1e-8);
  EXPECT_EQ(VortexSegmentVelocity(a, b, Vec3(0, 0, 0.3), 0.1).norm(), 0.0);
}

}  // namespace
}  // namespace upanel

namespace upanel {
namespace {

// A wake panel twisted as a helical rotor wake's is (corners 0.02 off the mean plane on a
// 0.17 x 0.09 panel, as measured on a three-bladed rotor's third-of-a-turn-old sheet), and points
// a few millimetres above and below its bilinear surface, where a following blade's collocation
// points lie. Reference: the solid angle of that surface by 128 x 128 flat pieces (its twist
// there 1e-6 m, far below the points' distances), each piece's two triangles.
TEST(PanelKernels, ATwistedWakePanelsPotentialIsThatOfItsBilinearSurface) {
  const std::array<Vec3, 4> c = {Vec3(0, 0, 0.02), Vec3(0.17, 0, -0.02), Vec3(0.17, 0.09, 0.02),
                                 Vec3(0, 0.09, -0.02)};
  const Panel p = Panel::FromCorners(c);
  EXPECT_NEAR(p.twist, 0.02, 1e-12);
  auto surface = [&](double u, double v) {
    return (1 - u) * (1 - v) * c[0] + u * (1 - v) * c[1] + u * v * c[2] + (1 - u) * v * c[3];
  };
  auto reference = [&](const Vec3& x) {
    constexpr int n = 128;
    double omega = 0.0;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const Vec3 a = surface(double(i) / n, double(j) / n), b = surface(double(i + 1) / n, double(j) / n),
                   d = surface(double(i + 1) / n, double(j + 1) / n), e = surface(double(i) / n, double(j + 1) / n);
        omega += TriangleSolidAngle(a, b, d, x) + TriangleSolidAngle(a, d, e, x);
      }
    }
    return kInv4Pi * omega;
  };
  int wrong_side_of_the_fold = 0;
  for (double u : {0.15, 0.35, 0.5, 0.8}) {
    for (double v : {0.2, 0.5, 0.7}) {
      for (double h : {-0.006, -0.002, 0.002, 0.006}) {
        // h off the surface along the panel's mean normal.
        const Vec3 x = surface(u, v) + h * p.normal;
        const double ref = reference(x), got = DoubletPotential(p, x);
        EXPECT_NEAR(got, ref, 2e-4) << "u " << u << " v " << v << " h " << h;
        // Above the surface the potential is positive, below negative (near -1/2 .. +1/2).
        EXPECT_GT(got * h, 0.0) << "u " << u << " v " << v << " h " << h;
        // The plain two triangles put some of these points on the wrong side.
        const double triangles =
            TriangleSolidAngle(c[0], c[1], c[2], x) + TriangleSolidAngle(c[0], c[2], c[3], x);
        if (triangles * h < 0.0) ++wrong_side_of_the_fold;
      }
    }
  }
  RecordProperty("two_triangle_wrong_sides", wrong_side_of_the_fold);
  EXPECT_GT(wrong_side_of_the_fold, 0);  // the case the bilinear surface is for
}

}  // namespace
}  // namespace upanel

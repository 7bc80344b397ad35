// The 2-D influence kernels against their defining properties: potential jumps across a panel,
// velocities as gradients of the potentials, the doublet-vortex equivalence, the Vatistas core.
#include <cmath>

#include <gtest/gtest.h>

#include "solver/two_d/panel_kernels_2d.h"

namespace upanel::two_d {
namespace {

// Central-difference gradient of a potential.
template <typename F>
Vec2 Gradient(F phi, const Vec2& x, double h = 1e-6) {
  const Vec2 ex(h, 0.0), ez(0.0, h);
  return {(phi(x + ex) - phi(x - ex)) / (2 * h), (phi(x + ez) - phi(x - ez)) / (2 * h)};
}

const LinePanel kPanel = LinePanel::FromEnds(Vec2(0.3, 0.1), Vec2(-0.2, 0.25));

TEST(TwoDKernels, PanelNormalIsTheTangentTurnedClockwise) {
  const LinePanel p = LinePanel::FromEnds(Vec2(1, 0), Vec2(0, 0));  // upper surface, TE -> LE
  EXPECT_NEAR(p.normal.x(), 0.0, 1e-15);
  EXPECT_NEAR(p.normal.y(), 1.0, 1e-15);
  EXPECT_NEAR(p.length, 1.0, 1e-15);
}

TEST(TwoDKernels, DoubletJumpsByOneTowardsThePositiveNormal) {
  const double eps = 1e-9;
  const Vec2 above = kPanel.centre + eps * kPanel.normal, below = kPanel.centre - eps * kPanel.normal;
  EXPECT_NEAR(DoubletPanelPotential(kPanel, above), 0.5, 1e-8);
  EXPECT_NEAR(DoubletPanelPotential(kPanel, below), -0.5, 1e-8);
  // Off the panel's line beyond its ends there is no jump.
  const Vec2 beyond = kPanel.b + 0.3 * kPanel.tangent;
  EXPECT_NEAR(DoubletPanelPotential(kPanel, beyond + eps * kPanel.normal) -
                  DoubletPanelPotential(kPanel, beyond - eps * kPanel.normal),
              0.0, 1e-8);
  EXPECT_NEAR(DoubletPanelPotential(kPanel, Vec2(1e6, 3e5)), 0.0, 1e-6);
}

TEST(TwoDKernels, DoubletPanelEqualsVortexPairAtItsEnds) {
  // Panel a -> b of unit mu is a vortex +1 (about +y) at b and -1 at a.
  for (const Vec2& x : {Vec2(0.7, -0.4), Vec2(-0.5, 0.6), Vec2(0.05, 0.2)}) {
    const Vec2 grad = Gradient([](const Vec2& y) { return DoubletPanelPotential(kPanel, y); }, x);
    const Vec2 v = VortexVelocity(kPanel.b, 1.0, 0.0, x) + VortexVelocity(kPanel.a, -1.0, 0.0, x);
    EXPECT_NEAR((grad - v).norm(), 0.0, 1e-7 * v.norm());
  }
}

TEST(TwoDKernels, VortexPotentialSenseIsClockwiseOnThePage) {
  // A vortex about +y (into the page, x right, z up) turns clockwise: above it the flow goes +x.
  const Vec2 v = VortexVelocity(Vec2::Zero(), 2.0 * kPi, 0.0, Vec2(0.0, 1.0));
  EXPECT_NEAR(v.x(), 1.0, 1e-15);
  EXPECT_NEAR(v.y(), 0.0, 1e-15);
}

TEST(TwoDKernels, SourceVelocityIsTheGradientOfItsPotential) {
  for (const Vec2& x : {Vec2(0.7, -0.4), Vec2(-0.5, 0.6), Vec2(0.05, 0.3), Vec2(3.0, 2.0)}) {
    const Vec2 grad = Gradient([](const Vec2& y) { return SourcePanelPotential(kPanel, y); }, x);
    const Vec2 v = SourcePanelVelocity(kPanel, x);
    EXPECT_NEAR((grad - v).norm(), 0.0, 1e-7 * (1.0 + v.norm()));
  }
}

TEST(TwoDKernels, PositiveSourceIsASinkWithUnitNormalVelocityJump) {
  // Paper convention: sigma > 0 draws fluid in, so u.n jumps by -sigma towards +n.
  const double eps = 1e-9;
  const double above = SourcePanelVelocity(kPanel, kPanel.centre + eps * kPanel.normal).dot(kPanel.normal);
  const double below = SourcePanelVelocity(kPanel, kPanel.centre - eps * kPanel.normal).dot(kPanel.normal);
  EXPECT_NEAR(above, -0.5, 1e-7);
  EXPECT_NEAR(below, 0.5, 1e-7);
  // The potential is continuous and finite at the panel's own centre and ends.
  const double l = kPanel.length;
  EXPECT_NEAR(SourcePanelPotential(kPanel, kPanel.centre), -(l * std::log(l / 2) - l) / (2 * kPi),
              1e-14);
  EXPECT_TRUE(std::isfinite(SourcePanelPotential(kPanel, kPanel.a)));
  // Far away it is a point sink of strength sigma * length.
  const Vec2 far(40.0, 30.0);
  EXPECT_NEAR(SourcePanelPotential(kPanel, far), -l * std::log((far - kPanel.centre).norm()) / (2 * kPi),
              1e-4);
}

TEST(TwoDKernels, LinearDoubletReducesToConstantAndJumpsByTheLocalStrength) {
  const Vec2 a(1.4, 0.05), b(1.0, 0.0);
  for (const Vec2& x : {Vec2(0.5, 0.1), Vec2(1.2, -0.3), Vec2(2.0, 0.4)}) {
    const LinearDoubletPotential p = LinearDoubletSegmentPotential(a, b, x);
    EXPECT_NEAR(p.at_a + p.at_b, DoubletSegmentPotential(a, b, x), 1e-14);
  }
  // At a quarter of the way from a to b the strength is 0.75 mu_a + 0.25 mu_b.
  const LinePanel seg = LinePanel::FromEnds(a, b);
  const Vec2 q = a + 0.25 * (b - a);
  const double eps = 1e-9;
  const LinearDoubletPotential up = LinearDoubletSegmentPotential(a, b, q + eps * seg.normal);
  const LinearDoubletPotential down = LinearDoubletSegmentPotential(a, b, q - eps * seg.normal);
  EXPECT_NEAR(up.at_a - down.at_a, 0.75, 1e-7);
  EXPECT_NEAR(up.at_b - down.at_b, 0.25, 1e-7);
  // Its velocity: end vortices plus a uniform vortex sheet; check against many small segments.
  const Vec2 x(1.1, 0.2);
  const int pieces = 2000;
  double sum = 0.0;
  for (int k = 0; k < pieces; ++k) {
    const double s0 = static_cast<double>(k) / pieces, s1 = static_cast<double>(k + 1) / pieces;
    const double mu = 1.0 - 0.5 * (s0 + s1);  // mu_a = 1 at a, 0 at b, at the piece's middle
    sum += mu * DoubletSegmentPotential(a + s0 * (b - a), a + s1 * (b - a), x);
  }
  EXPECT_NEAR(LinearDoubletSegmentPotential(a, b, x).at_a, sum, 1e-7);
}

TEST(TwoDKernels, SemiInfiniteDoubletIsTheLimitOfALongSegment) {
  const Vec2 te(1.0, 0.0), d(std::cos(0.1), std::sin(0.1));
  for (const Vec2& x : {Vec2(0.5, 0.02), Vec2(0.0, -0.1), Vec2(1.5, 0.5)}) {
    EXPECT_NEAR(SemiInfiniteDoubletPotential(te, d, x), DoubletSegmentPotential(te + 1e7 * d, te, x),
                1e-6);
  }
}

TEST(TwoDKernels, VatistasCoreFollowsItsFormula) {
  const double g = 3.0, rc = 0.2;
  const Vec2 at_core = VortexVelocity(Vec2::Zero(), g, rc, Vec2(rc, 0.0));
  EXPECT_NEAR(at_core.norm(), g / (2 * kPi * rc * std::sqrt(2.0)), 1e-14);
  const Vec2 far = VortexVelocity(Vec2::Zero(), g, rc, Vec2(0.0, 50.0));
  EXPECT_NEAR(far.norm(), g * 50.0 / (2 * kPi * std::sqrt(std::pow(50.0, 4) + std::pow(rc, 4))),
              1e-15);
  EXPECT_NEAR(far.norm(), g / (2 * kPi * 50.0), 1e-9 * far.norm());
  EXPECT_EQ(VortexVelocity(Vec2(1, 2), g, rc, Vec2(1, 2)).norm(), 0.0);
}

}  // namespace
}  // namespace upanel::two_d

// The wake filaments' core as they age (VortexCore, Wake::Segments): Squire's diffusive growth
// rc^2 = rc0^2 + 4 alpha nu_t t against its closed form, and every segment of a wake given the
// core of its own age: streamwise segments their panel row's, spanwise ones the mean of the
// rows they separate (the edge row and the oldest end take their one row's).
#include <gtest/gtest.h>

#include <cmath>

#include "solver/wake/vortex_core.h"
#include "solver/wake/wake.h"

namespace upanel {
namespace {

TEST(VortexCore, GrowsAsTheLambOseenVortexDiffusesWithTheApparentViscosity) {
  const VortexCore core{0.01, 2e-3};
  EXPECT_EQ(core.At(0.0), 0.01);
  EXPECT_EQ(core.At(-1.0), 0.01);
  // Lamb-Oseen: the radius of peak swirl is sqrt(4 alpha nu t), alpha = 1.25643 (the root of
  // 1 + 2 alpha = exp(alpha)), here on top of the initial core.
  const double alpha = VortexCore::kOseenAlpha;
  EXPECT_NEAR(1.0 + 2.0 * alpha, std::exp(alpha), 1e-5);
  for (double t : {0.01, 0.1, 1.0}) {
    EXPECT_NEAR(core.At(t) * core.At(t) - 0.01 * 0.01, 4.0 * alpha * 2e-3 * t, 1e-15) << t;
  }
  EXPECT_EQ((VortexCore{0.01, 0.0}).At(5.0), 0.01);  // no growth: constant
}

TEST(VortexCore, EachWakeSegmentHasTheCoreOfItsAge) {
  // One sheet of two edges, three rows shed at dt = 0.1: row ages 0.1, 0.2, 0.3 after Age.
  Wake wake(1);
  auto edge = [](double x) {
    return std::vector<Vec3>{Vec3(x, 0, 0), Vec3(x, 1, 0), Vec3(x, 2, 0)};
  };
  wake.Start(0, edge(0.0));
  for (int step = 1; step <= 3; ++step) {
    wake.Shed(0, edge(-0.1 * step));
    wake.SetNewestStrengths(0, {1.0 * step, 0.5 * step});
    wake.Age(0.1);
  }
  const VortexCore core{0.001, 0.01};
  const std::vector<VortexSegment> segments = wake.Segments(0, core);
  // 3 rows x 3 streamwise segments, then 4 node rows x 2 spanwise ones.
  ASSERT_EQ(segments.size(), 9u + 8u);
  const std::vector<double>& age = wake.sheets()[0].age;
  ASSERT_EQ(age.size(), 3u);
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(segments[3 * r + k].core, core.At(age[r]));
  const double spanwise[4] = {age[0], 0.5 * (age[0] + age[1]), 0.5 * (age[1] + age[2]), age[2]};
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 2; ++k) EXPECT_DOUBLE_EQ(segments[9 + 2 * r + k].core, core.At(spanwise[r]));
  // Older is larger: the core grew.
  EXPECT_GT(segments[6].core, segments[0].core);
  // Without a core model the segments carry none (the batch's common core applies).
  for (const VortexSegment& s : wake.Segments()) EXPECT_EQ(s.core, 0.0);
}

}  // namespace
}  // namespace upanel

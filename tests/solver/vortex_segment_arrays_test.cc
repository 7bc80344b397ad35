// The SIMD segment kernel against the scalar one (VortexSegmentVelocity): the same velocity to
// round-off, pair by pair and summed, with and without a core, and the same zeros at its edge
// cases; summed in index order for each lane, whatever the other lanes hold.
#include <gtest/gtest.h>

#include <random>

#include "solver/kernels/panel_kernels.h"
#include "solver/kernels/vortex_segment_arrays.h"

namespace upanel {
namespace {

TargetLanes Broadcast(const Vec3& x) {
  TargetLanes t;
  for (int l = 0; l < kLanes; ++l) {
    t.x[l] = x.x();
    t.y[l] = x.y();
    t.z[l] = x.z();
  }
  return t;
}

Vec3 Lane(const VelocityLanes& u, int l) { return Vec3(u.x[l], u.y[l], u.z[l]); }

// Both forms share the cancellation in r0.(r1/|r1| - r2/|r2|) at targets far along the segment's
// line, where their round-off differs most (up to about 2e-12 of the pair's velocity, each being
// that far from the exact value itself); elsewhere they agree to a few 1e-16, and sums of many
// pairs to 1e-13 of the largest velocity (SumsInIndexOrder..., upanel-bench --kernel).
TEST(VortexSegmentArrays, EachPairIsTheScalarKernelsVelocityToRoundOff) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto point = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  double worst = 0.0;
  for (double core : {0.0, 0.01, 0.3}) {
    for (int trial = 0; trial < 400; ++trial) {
      const Vec3 a = 3.0 * point(), b = a + 0.5 * point();
      const double gamma = u(rng);
      VortexSegmentArrays s;
      s.Add(a, b, gamma, core);
      TargetLanes x;
      std::array<Vec3, kLanes> xs;
      for (int l = 0; l < kLanes; ++l) {
        xs[l] = a + 2.0 * point();  // from touching distance to a few segment lengths
        x.x[l] = xs[l].x();
        x.y[l] = xs[l].y();
        x.z[l] = xs[l].z();
      }
      VelocityLanes v;
      s.AddVelocities(0, 1, x, &v);
      for (int l = 0; l < kLanes; ++l) {
        const Vec3 scalar = gamma * VortexSegmentVelocity(a, b, xs[l], core);
        const double e = (Lane(v, l) - scalar).norm() / scalar.norm();
        worst = std::max(worst, e);
        ASSERT_LT(e, 5e-12) << "core " << core << " trial " << trial << " lane " << l;
      }
    }
  }
  RecordProperty("max_relative_difference", std::to_string(worst));
}

// Each segment with its own core (a wake's grows with age): the scalar loop with each one's.
TEST(VortexSegmentArrays, SumsInIndexOrderAsTheScalarLoopDoes) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  VortexSegmentArrays s;
  std::vector<std::array<Vec3, 2>> ends;
  std::vector<double> gammas, cores;
  for (int j = 0; j < 500; ++j) {
    const Vec3 a(u(rng), u(rng), u(rng));
    const Vec3 b = a + 0.05 * Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
    ends.push_back({a, b});
    gammas.push_back(u(rng) - 0.5);
    cores.push_back(0.002 + 0.02 * u(rng));
    s.Add(a, b, gammas.back(), cores.back());
  }
  TargetLanes x;
  std::array<Vec3, kLanes> xs;
  for (int l = 0; l < kLanes; ++l) {
    xs[l] = Vec3(u(rng), u(rng), u(rng));
    x.x[l] = xs[l].x();
    x.y[l] = xs[l].y();
    x.z[l] = xs[l].z();
  }
  // Two calls over [0, 200) and [200, 500) accumulate as one over [0, 500).
  VelocityLanes whole, parts;
  s.AddVelocities(0, 500, x, &whole);
  s.AddVelocities(0, 200, x, &parts);
  s.AddVelocities(200, 500, x, &parts);
  for (int l = 0; l < kLanes; ++l) {
    Vec3 scalar = Vec3::Zero();
    for (size_t j = 0; j < gammas.size(); ++j)
      scalar += gammas[j] * VortexSegmentVelocity(ends[j][0], ends[j][1], xs[l], cores[j]);
    EXPECT_LT((Lane(whole, l) - scalar).norm(), 1e-13 * scalar.norm()) << l;
    EXPECT_EQ(Lane(whole, l), Lane(parts, l)) << l;
  }
}

TEST(VortexSegmentArrays, HasTheScalarKernelsZerosAndFiniteCoreOnTheLine) {
  const Vec3 a(0.0, 0.0, 0.0), b(1.0, 0.0, 0.0);
  VortexSegmentArrays s, cored;
  s.Add(a, b, 1.0, 0.0);
  s.Add(Vec3(0.5, 0.5, 0.5), Vec3(0.5, 0.5, 0.5), 1.0, 0.0);  // degenerate: nothing
  cored.Add(a, b, 1.0, 0.01);
  cored.Add(Vec3(0.5, 0.5, 0.5), Vec3(0.5, 0.5, 0.5), 1.0, 0.01);
  // On an end point, on the segment and on its line beyond it, without a core: zero.
  for (const Vec3& x : {a, b, Vec3(0.5, 0.0, 0.0), Vec3(3.0, 0.0, 0.0)}) {
    VelocityLanes v;
    s.AddVelocities(0, 2, Broadcast(x), &v);
    EXPECT_EQ(Lane(v, 0), Vec3::Zero()) << x.transpose();
    EXPECT_EQ(VortexSegmentVelocity(a, b, x, 0.0), Vec3::Zero());
  }
  // Just off the segment's middle, with a core: finite, and the scalar kernel's value.
  const Vec3 x(0.5, 1e-9, 0.0);
  VelocityLanes v;
  cored.AddVelocities(0, 2, Broadcast(x), &v);
  const Vec3 scalar = VortexSegmentVelocity(a, b, x, 0.01);
  ASSERT_TRUE(Lane(v, 3).allFinite());
  EXPECT_LT((Lane(v, 3) - scalar).norm(), 1e-13 * scalar.norm());
}

}  // namespace
}  // namespace upanel

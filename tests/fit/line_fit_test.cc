#include "fit/line_fit.h"

#include <cmath>

#include <gtest/gtest.h>

#include "fit_test_support.h"

namespace upanel::fit {
namespace {

using testing::Contains;
using testing::FitErrorOf;

// Rolling moment against coning rate across runs: Cl = Cl0 + slope * rate.
TEST(LineFit, RecoversAMomentAgainstRateSlopeWithinThreeSigma) {
  const std::vector<double> rate = {0, 10, 20, 30, 40, 50};
  std::vector<double> cl;
  for (double r : rate) cl.push_back(0.001 - 0.0004 * r);
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const LineFit f = FitLine(rate, testing::WithNoise(cl, 1e-4, seed));
    EXPECT_LT(std::abs(f.slope.value + 0.0004), 3 * f.slope.sigma) << seed;
    EXPECT_LT(std::abs(f.intercept.value - 0.001), 3 * f.intercept.sigma) << seed;
    EXPECT_GT(f.slope.sigma, 0.0);
  }
}

TEST(LineFit, RefusesTwoRunsAndRunsAtOneRate) {
  EXPECT_TRUE(Contains(FitErrorOf([] { FitLine({0, 10}, {0.0, 0.1}); }), "too little data: 2 points for 2 parameters"));
  EXPECT_TRUE(Contains(FitErrorOf([] { FitLine({10, 10, 10}, {0.0, 0.1, 0.05}); }), "singular covariance"));
}

}  // namespace
}  // namespace upanel::fit

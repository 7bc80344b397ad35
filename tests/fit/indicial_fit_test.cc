#include "fit/indicial_fit.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "fit/history_table.h"
#include "fit_test_support.h"

namespace upanel::fit {
namespace {

using testing::Contains;
using testing::FitErrorOf;

// CL(s) = CL_inf (1 - A1 e^(-b1 s) - A2 e^(-b2 s)) with R. T. Jones' constants, CL_inf = 2 pi 5 deg.
struct JonesTruth {
  double cl_inf = 0.5483, a1 = 0.165, b1 = 0.0455, a2 = 0.335, b2 = 0.3;
  std::vector<double> s, cl;
  JonesTruth() {
    for (int i = 1; i <= 300; ++i) s.push_back(0.25 * i);  // s = 0.25 ... 75 semi-chords
    for (double v : s) cl.push_back(cl_inf * (1 - a1 * std::exp(-b1 * v) - a2 * std::exp(-b2 * v)));
  }
};

TEST(IndicialFit, RecoversJonesConstantsAndTheFinalLiftWithinThreeSigma) {
  const JonesTruth truth;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const IndicialFit f = FitIndicialResponse(truth.s, testing::WithNoise(truth.cl, 0.002, seed));
    EXPECT_LT(std::abs(f.cl_inf.value - truth.cl_inf), 3 * f.cl_inf.sigma) << seed;
    EXPECT_LT(std::abs(f.a1.value - truth.a1), 3 * f.a1.sigma) << seed;
    EXPECT_LT(std::abs(f.b1.value - truth.b1), 3 * f.b1.sigma) << seed;
    EXPECT_LT(std::abs(f.a2.value - truth.a2), 3 * f.a2.sigma) << seed;
    EXPECT_LT(std::abs(f.b2.value - truth.b2), 3 * f.b2.sigma) << seed;
    if (seed == 1) {
      std::printf("[ measured ] seed 1: CL_inf %.5f +- %.5f, A1 %.4f +- %.4f, b1 %.4f +- %.4f, A2 %.4f +- %.4f, "
                  "b2 %.4f +- %.4f\n", f.cl_inf.value, f.cl_inf.sigma, f.a1.value, f.a1.sigma, f.b1.value,
                  f.b1.sigma, f.a2.value, f.a2.sigma, f.b2.value, f.b2.sigma);
    }
  }
}

TEST(IndicialFit, OneSigmaIntervalsCoverTheFinalLiftInAbout68PercentOfSeeds) {
  const JonesTruth truth;
  int inside = 0, inside_b2 = 0;
  constexpr int kSeeds = 200;
  for (unsigned seed = 500; seed < 500 + kSeeds; ++seed) {
    const IndicialFit f = FitIndicialResponse(truth.s, testing::WithNoise(truth.cl, 0.002, seed));
    inside += std::abs(f.cl_inf.value - truth.cl_inf) <= f.cl_inf.sigma;
    inside_b2 += std::abs(f.b2.value - truth.b2) <= f.b2.sigma;
  }
  std::printf("[ measured ] inside 1 sigma: CL_inf %.1f %%, b2 %.1f %% of %d seeds\n", 100.0 * inside / kSeeds,
              100.0 * inside_b2 / kSeeds, kSeeds);
  EXPECT_NEAR(double(inside) / kSeeds, 0.68, 0.06);
  EXPECT_NEAR(double(inside_b2) / kSeeds, 0.68, 0.06);
}

// The exact Wagner function (tests/data/fit/wagner_function.csv) is not exactly of the two-term
// form; fitted, the form follows it within 1 % for s >= 1 and approaches 1.
TEST(IndicialFit, FollowsTheExactWagnerFunction) {
  const HistoryTable t = HistoryTable::Read(testing::FitData("wagner_function.csv"));
  const IndicialFit f = FitIndicialResponse(t.Column("s"), t.Column("phi_exact"));
  double worst = 0;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    const double s = t.Column("s")[i];
    if (s >= 1) worst = std::max(worst, std::abs(f.cl_inf.value * f.Phi(s) / t.Column("phi_exact")[i] - 1));
  }
  std::printf("[ measured ] Wagner exact: CL_inf %.4f +- %.4f, A1 %.3f b1 %.4f A2 %.3f b2 %.3f; worst error s>=1 %.2e\n",
              f.cl_inf.value, f.cl_inf.sigma, f.a1.value, f.b1.value, f.a2.value, f.b2.value, worst);
  EXPECT_LT(worst, 0.01);
  EXPECT_NEAR(f.cl_inf.value, 1.0, 0.03);
  EXPECT_LE(f.b1.value, f.b2.value);
}

TEST(IndicialFit, LeavesOutPointsBeforeSMin) {
  JonesTruth truth;
  truth.cl.front() = 10.0;  // an added-mass spike at the first step
  IndicialOptions o;
  o.s_min = 0.3;
  const IndicialFit f = FitIndicialResponse(truth.s, truth.cl, o);
  EXPECT_EQ(f.least_squares.points, 299);
  EXPECT_NEAR(f.cl_inf.value, truth.cl_inf, 1e-6);
}

TEST(IndicialFit, RefusesConstantDataAndTooFewPoints) {
  const std::vector<double> s = {0, 1, 2, 3, 4, 5, 6, 7};
  const std::vector<double> flat(s.size(), 0.5);
  EXPECT_TRUE(Contains(FitErrorOf([&] { FitIndicialResponse(s, flat); }), "singular covariance: CL does not change with s"));
  EXPECT_TRUE(Contains(FitErrorOf([] { FitIndicialResponse({1, 2, 3, 4}, {0.3, 0.35, 0.38, 0.4}); }),
                       "too little data: 4 points for 5 parameters"));
  EXPECT_TRUE(Contains(FitErrorOf([&] {
                         IndicialOptions o;
                         o.s_min = 100;
                         FitIndicialResponse(s, flat, o);
                       }),
                       "no points with s in the chosen range"));
}

}  // namespace
}  // namespace upanel::fit

#include "fit/lift_curve_fit.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "fit/history_table.h"
#include "fit_test_support.h"

namespace upanel::fit {
namespace {

using testing::Contains;
using testing::FitErrorOf;
using testing::kPi;

// The AR 1 Polhamus theory points (tests/data/fit/polhamus_delta_AR1_CL_theory.csv, computed from
// Kp 1.34 +- 0.01 and Kv 3.10 +- 0.05 and rounded to 4 decimals) give their constants back.
TEST(LiftCurveFit, PolhamusReferencePointsGiveKp134AndKv310) {
  const HistoryTable t = HistoryTable::Read(testing::FitData("polhamus_delta_AR1_CL_theory.csv"));
  const PolhamusLiftCurve c = FitPolhamusLiftCurve(t.Column("alpha_deg"), t.Column("CL_total_polhamus"));
  std::printf("[ measured ] Polhamus AR 1: Kp %.5f +- %.5f, Kv %.5f +- %.5f, residual RMS %.2e, %d points\n",
              c.kp.value, c.kp.sigma, c.kv.value, c.kv.sigma, c.least_squares.residual_rms, c.least_squares.points);
  EXPECT_NEAR(c.kp.value, 1.34, 0.01);
  EXPECT_NEAR(c.kv.value, 3.10, 0.05);
  // Pinned (change detector).
  EXPECT_NEAR(c.kp.value, 1.33973, 5e-5);
  EXPECT_NEAR(c.kv.value, 3.10085, 5e-5);
  // The potential part alone is Kp sin a cos^2 a with Kv = 0.
  const PolhamusLiftCurve p = FitPolhamusLiftCurve(t.Column("alpha_deg"), t.Column("CL_potential_Kp"));
  EXPECT_NEAR(p.kp.value, 1.34, 0.01);
  EXPECT_NEAR(p.kv.value, 0.0, 0.01);
}

// With Kp held at Polhamus' 1.34 the same points give Kv alone back (one parameter, its sigma from
// the 4-decimal rounding); held 10 % off, Kv takes up the difference over the range (a different
// answer, as it must be: Kp is an input then, not a result) and the residual grows.
TEST(LiftCurveFit, PolhamusWithKpHeldGivesKvAlone) {
  const HistoryTable t = HistoryTable::Read(testing::FitData("polhamus_delta_AR1_CL_theory.csv"));
  const PolhamusLiftCurve c =
      FitPolhamusVortexLift(t.Column("alpha_deg"), t.Column("CL_total_polhamus"), 1.34);
  EXPECT_TRUE(c.kp_held);
  EXPECT_EQ(c.kp.value, 1.34);
  EXPECT_EQ(c.kp.sigma, 0.0);
  EXPECT_EQ(c.least_squares.parameters, 1);
  EXPECT_NEAR(c.kv.value, 3.10, 0.005);
  EXPECT_GT(c.kv.sigma, 0.0);
  EXPECT_LT(c.kv.sigma, 0.005);
  const PolhamusLiftCurve off =
      FitPolhamusVortexLift(t.Column("alpha_deg"), t.Column("CL_total_polhamus"), 1.2 * 1.34);
  EXPECT_LT(off.kv.value, 3.0);
  EXPECT_GT(off.least_squares.residual_rms, 10.0 * c.least_squares.residual_rms);
  // Synthetic separated lift with noise: Kv within 3 sigma of the truth.
  std::vector<double> alpha, cl;
  for (int i = 1; i <= 12; ++i) {
    const double a = 2.5 * i * kPi / 180;
    alpha.push_back(2.5 * i);
    cl.push_back(1.25 * std::sin(a) * std::pow(std::cos(a), 2) + 3.3 * std::cos(a) * std::pow(std::sin(a), 2));
  }
  const PolhamusLiftCurve noisy = FitPolhamusVortexLift(alpha, testing::WithNoise(cl, 0.003, 7), 1.25);
  EXPECT_LT(std::abs(noisy.kv.value - 3.3), 3.0 * noisy.kv.sigma);
  EXPECT_TRUE(Contains(FitErrorOf([] { FitPolhamusVortexLift({10}, {0.3}, 1.34); }),
                       "too little data: 1 points for 1 parameters"));
  EXPECT_TRUE(Contains(FitErrorOf([] { FitPolhamusVortexLift({5, 10}, {0.1, 0.3}, std::nan("")); }),
                       "the held Kp must be finite"));
}

TEST(LiftCurveFit, JonesSlenderWingLineGivesPiArOverTwo) {
  const HistoryTable t = HistoryTable::Read(testing::FitData("polhamus_delta_AR1_CL_theory.csv"));
  const LinearLiftCurve c = FitLinearLiftCurve(t.Column("alpha_deg"), t.Column("CL_jones_slender"), {0.0, 10.0});
  EXPECT_EQ(c.least_squares.points, 6);
  EXPECT_NEAR(c.slope_per_rad.value, kPi / 2, 1e-3);
  EXPECT_NEAR(c.SlopePerDeg().value, kPi / 2 * kPi / 180, 2e-5);
  EXPECT_NEAR(c.alpha0_deg.value, 0.0, 0.01);
}

TEST(LiftCurveFit, RecoversSlopeAndZeroLiftAngleWithinThreeSigma) {
  // 25 runs from -4 to 8 deg: enough residual degrees of freedom (23) that sigma's own scatter
  // leaves the +-1 and 3 sigma probabilities close to the Gaussian ones.
  std::vector<double> alpha, cl;
  for (int i = -8; i <= 16; ++i) {
    alpha.push_back(0.5 * i);
    cl.push_back(5.5 * (0.5 * i + 1.5) * kPi / 180);
  }
  int inside = 0;
  constexpr int kSeeds = 200;
  for (unsigned seed = 1; seed <= kSeeds; ++seed) {
    const LinearLiftCurve c = FitLinearLiftCurve(alpha, testing::WithNoise(cl, 0.005, seed));
    if (seed <= 10) {
      EXPECT_LT(std::abs(c.slope_per_rad.value - 5.5), 3 * c.slope_per_rad.sigma);
      EXPECT_LT(std::abs(c.alpha0_deg.value + 1.5), 3 * c.alpha0_deg.sigma);
    }
    inside += std::abs(c.slope_per_rad.value - 5.5) <= c.slope_per_rad.sigma;
  }
  std::printf("[ measured ] CL_alpha inside 1 sigma in %.1f %% of %d seeds\n", 100.0 * inside / kSeeds, kSeeds);
  EXPECT_NEAR(double(inside) / kSeeds, 0.68, 0.06);
}

TEST(LiftCurveFit, UsesOnlyTheChosenAlphaRange) {
  std::vector<double> alpha = {0, 2, 4, 6, 8, 20, 30};
  std::vector<double> cl;
  for (double a : alpha) cl.push_back(a < 10 ? 0.1 * a : 1.0);  // stalled above 10 deg
  const LinearLiftCurve c = FitLinearLiftCurve(alpha, cl, {-1.0, 9.0});
  EXPECT_EQ(c.least_squares.points, 5);
  EXPECT_NEAR(c.SlopePerDeg().value, 0.1, 1e-9);
}

TEST(LiftCurveFit, RefusesOneAlphaOnlyAndConstantLift) {
  EXPECT_TRUE(Contains(FitErrorOf([] { FitLinearLiftCurve({4, 4, 4, 4}, {0.4, 0.41, 0.39, 0.4}); }),
                       "singular covariance"));
  // Lift that does not change with alpha: the slope is zero, so alpha0 is not determined.
  EXPECT_TRUE(Contains(FitErrorOf([] { FitLinearLiftCurve({0, 2, 4, 6}, {0.3, 0.3, 0.3, 0.3}); }),
                       "singular covariance"));
  EXPECT_TRUE(Contains(FitErrorOf([] { FitPolhamusLiftCurve({0, 10}, {0.0, 0.3}); }),
                       "too little data: 2 points for 2 parameters"));
}

}  // namespace
}  // namespace upanel::fit

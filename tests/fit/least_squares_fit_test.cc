#include "fit/least_squares_fit.h"

#include <cmath>

#include <gtest/gtest.h>

#include "fit/models.h"
#include "fit_test_support.h"

namespace upanel::fit {
namespace {

using testing::Contains;
using testing::FitErrorOf;

TEST(LeastSquaresFit, RecoversALineWithTheTextbookStandardErrors) {
  std::vector<double> x, y;
  for (int i = 0; i < 20; ++i) x.push_back(i);
  for (double v : x) y.push_back(2.0 + 0.5 * v);
  y = testing::WithNoise(y, 0.1, 7);
  const LeastSquaresResult r = LeastSquaresFit(LineModel(), x, y, {0.0, 0.0});
  ASSERT_TRUE(r.converged);
  EXPECT_EQ(r.points, 20);
  EXPECT_EQ(r.parameters, 2);
  // Ordinary least squares by hand: slope = Sxy / Sxx, sigma_slope = s / sqrt(Sxx).
  double xm = 0, ym = 0;
  for (int i = 0; i < 20; ++i) xm += x[i] / 20, ym += y[i] / 20;
  double sxx = 0, sxy = 0;
  for (int i = 0; i < 20; ++i) sxx += (x[i] - xm) * (x[i] - xm), sxy += (x[i] - xm) * (y[i] - ym);
  const double slope = sxy / sxx, intercept = ym - slope * xm;
  double rss = 0;
  for (int i = 0; i < 20; ++i) rss += std::pow(y[i] - intercept - slope * x[i], 2);
  const double s = std::sqrt(rss / 18);
  EXPECT_NEAR(r.Get("slope").value, slope, 1e-10);
  EXPECT_NEAR(r.Get("slope").sigma, s / std::sqrt(sxx), 1e-9 * s);
  EXPECT_NEAR(r.Get("intercept").sigma, s * std::sqrt(1.0 / 20 + xm * xm / sxx), 1e-9 * s);
  EXPECT_NEAR(r.residual_sigma, s, 1e-12);
  EXPECT_NEAR(r.residual_rms, std::sqrt(rss / 20), 1e-12);
  EXPECT_TRUE(Contains(r.BriefReport(), "20 points, 2 parameters"));
}

TEST(LeastSquaresFit, RefusesNoMorePointsThanParameters) {
  const std::string message = FitErrorOf([] { LeastSquaresFit(LineModel(), {0.0, 1.0}, {1.0, 2.0}, {0.0, 0.0}); });
  EXPECT_TRUE(Contains(message, "too little data: 2 points for 2 parameters (intercept, slope)"));
}

TEST(LeastSquaresFit, RefusesDataThatCannotSeparateTheParameters) {
  const std::string message =
      FitErrorOf([] { LeastSquaresFit(LineModel(), {3.0, 3.0, 3.0, 3.0}, {1.0, 2.0, 1.5, 1.2}, {0.0, 0.0}); });
  EXPECT_TRUE(Contains(message, "singular covariance: the data cannot separate intercept, slope"));
}

TEST(LeastSquaresFit, RefusesAFitThatDidNotConverge) {
  std::vector<double> s, cl;
  for (int i = 0; i < 40; ++i) s.push_back(0.5 * i);
  for (double v : s) cl.push_back(0.5 * (1 - 0.3 * std::exp(-0.02 * v) - 0.4 * std::exp(-0.9 * v)));
  LeastSquaresOptions options;
  options.max_iterations = 1;
  const std::string message =
      FitErrorOf([&] { LeastSquaresFit(IndicialModel(), s, cl, {1.0, 0.165, 0.0455, 0.335, 0.3}, options); });
  EXPECT_TRUE(Contains(message, "did not converge"));
}

TEST(LeastSquaresFit, RefusesNonFiniteData) {
  const double nan = std::nan("");
  EXPECT_TRUE(Contains(FitErrorOf([&] { LeastSquaresFit(LineModel(), {0, 1, 2}, {1, nan, 2}, {0, 0}); }),
                       "non-finite data at point 1"));
}

}  // namespace
}  // namespace upanel::fit

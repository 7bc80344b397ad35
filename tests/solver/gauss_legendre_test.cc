// GaussLegendre (solver/kernels/gauss_legendre.h): the rule on [0, 1] against exact integrals.
#include "solver/kernels/gauss_legendre.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

namespace upanel {
namespace {

TEST(GaussLegendre, IntegratesPolynomialsUpToDegreeTwoNMinusOneExactly) {
  for (int n = 1; n <= 24; ++n) {
    const GaussLegendre rule = GaussLegendre::OnUnitInterval(n);
    ASSERT_EQ(rule.nodes.size(), static_cast<size_t>(n));
    EXPECT_NEAR(std::accumulate(rule.weights.begin(), rule.weights.end(), 0.0), 1.0, 1e-14);
    for (int j = 0; j < n; ++j) {
      EXPECT_GT(rule.nodes[j], 0.0);
      EXPECT_LT(rule.nodes[j], 1.0);
      EXPECT_GT(rule.weights[j], 0.0);
      if (j > 0) {
        EXPECT_GT(rule.nodes[j], rule.nodes[j - 1]);
      }
    }
    // Int_0^1 x^d dx = 1 / (d + 1), exact up to d = 2n - 1 and not at d = 2n.
    for (int d = 0; d <= 2 * n; ++d) {
      double sum = 0.0;
      for (int j = 0; j < n; ++j) sum += rule.weights[j] * std::pow(rule.nodes[j], d);
      if (d <= 2 * n - 1) {
        EXPECT_NEAR(sum, 1.0 / (d + 1), 2e-15) << "n " << n << " degree " << d;
      } else {
        EXPECT_GT(std::abs(sum - 1.0 / (d + 1)), 1e-12 * std::pow(0.25, n)) << "n " << n;
      }
    }
  }
}

TEST(GaussLegendre, TheOrderFromTheBoundReachesTheToleranceNearASingularity) {
  // f(x) = 1 / (x + a) on [0, 1]: singular at -a, a distance a from the interval of length 1.
  for (double a : {0.05, 0.2, 0.5, 1.0, 3.0, 10.0}) {
    for (double tol : {1e-4, 1e-7, 1e-10}) {
      const int n = GaussLegendreOrder(a, 1.0, tol);
      const GaussLegendre rule = GaussLegendre::OnUnitInterval(n);
      double sum = 0.0;
      for (int j = 0; j < n; ++j) sum += rule.weights[j] / (rule.nodes[j] + a);
      const double exact = std::log((1.0 + a) / a);
      EXPECT_LT(std::abs(sum - exact) / exact, tol) << "a " << a << " tol " << tol << " n " << n;
    }
  }
  // Farther and looser need fewer points; never fewer than two.
  EXPECT_GE(GaussLegendreOrder(0.1, 1.0, 1e-7), GaussLegendreOrder(1.0, 1.0, 1e-7));
  EXPECT_GE(GaussLegendreOrder(1.0, 1.0, 1e-10), GaussLegendreOrder(1.0, 1.0, 1e-4));
  EXPECT_EQ(GaussLegendreOrder(1e6, 1.0, 1e-7), 2);
}

}  // namespace
}  // namespace upanel

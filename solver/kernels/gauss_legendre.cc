#include "solver/kernels/gauss_legendre.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace upanel {

namespace {

// P_n(x) and its derivative, by the three-term recurrence; x inside (-1, 1).
void Legendre(int n, double x, double* p, double* dp) {
  double p0 = 1.0, p1 = x;
  for (int k = 2; k <= n; ++k) {
    const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
    p0 = p1;
    p1 = p2;
  }
  *p = p1;
  *dp = n * (x * p1 - p0) / (x * x - 1.0);
}

}  // namespace

GaussLegendre GaussLegendre::OnUnitInterval(int n) {
  if (n < 1) throw std::invalid_argument("GaussLegendre: n must be >= 1");
  GaussLegendre rule;
  rule.nodes.resize(n);
  rule.weights.resize(n);
  for (int i = 0; i < n; ++i) {
    // Root i of P_n on [-1, 1] from the usual cosine start, then Newton.
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double p = 0.0, dp = 1.0;
    for (int iter = 0; iter < 100; ++iter) {
      Legendre(n, x, &p, &dp);
      const double dx = p / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    Legendre(n, x, &p, &dp);  // the derivative at the converged root, for the weight
    // Mapped onto [0, 1]: node (1 - x) / 2 so that nodes increase with i; weight halved.
    rule.nodes[i] = 0.5 * (1.0 - x);
    rule.weights[i] = 1.0 / ((1.0 - x * x) * dp * dp);
  }
  return rule;
}

int GaussLegendreOrder(double distance, double length, double tolerance) {
  const double delta = 2.0 * distance / length;
  const double rho = delta + std::sqrt(delta * delta + 1.0);
  const int n = static_cast<int>(std::ceil(std::log(1.0 / tolerance) / (2.0 * std::log(rho))));
  return std::max(n, 2);
}

}  // namespace upanel

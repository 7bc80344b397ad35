// Estimate: a fitted or derived number with its 1-sigma uncertainty.
//
// `sigma` is the standard deviation from the least-squares covariance scaled by the residual
// variance, RSS / (n - p) (see LeastSquaresResult). Derived quantities propagate it to first order.
#pragma once

#include <numbers>

namespace upanel::fit {

struct Estimate {
  double value = 0.0;
  double sigma = 0.0;

  // The same quantity for an argument in degrees instead of radians (a "per rad" derivative
  // divided by 180/pi), or scaled by any exact factor.
  Estimate Scaled(double factor) const {
    return {value * factor, sigma * (factor < 0.0 ? -factor : factor)};
  }
  Estimate PerDegree() const { return Scaled(std::numbers::pi / 180.0); }
};

}  // namespace upanel::fit

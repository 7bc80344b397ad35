// GaussLegendre: the n-point Gauss-Legendre rule on [0, 1] (nodes increasing, weights summing
// to 1), for integrals of smooth functions along a wake row (Simulation::NewestRowColumns).
// The rule is exact for polynomials of degree 2n - 1; for a function analytic inside the
// Bernstein ellipse of parameter rho about [0, 1] its error falls as rho^(-2n)
// (GaussLegendreOrder picks n from that bound).
#pragma once

#include <vector>

namespace upanel {

struct GaussLegendre {
  std::vector<double> nodes;    // in (0, 1), increasing
  std::vector<double> weights;  // positive, summing to 1

  // n >= 1; nodes from Newton's iteration on the Legendre polynomial, to round-off.
  static GaussLegendre OnUnitInterval(int n);
};

// The fewest points (at least 2) whose rho^(-2n) bound is below `tolerance` for a function whose
// nearest singularity lies `distance` from an interval of length `length` (both > 0): rho =
// delta + sqrt(delta^2 + 1), delta = 2 distance / length, the singularity's distance on the
// interval mapped onto [-1, 1].
int GaussLegendreOrder(double distance, double length, double tolerance);

}  // namespace upanel

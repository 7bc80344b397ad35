// The two formulas of the unsteady pressure that the 3-D (SurfaceLoads) and 2-D (Simulation2D)
// solvers share: the backward difference for dmu/dt at a panel fixed in the body, and the
// unsteady Bernoulli pressure coefficient in the body frame (Eq. 19),
//   Cp = (|v_onset|^2 - |v|^2) / V_ref^2 - (2 / V_ref^2) dmu/dt,
// v the surface velocity relative to the body and mu the perturbation potential on the surface.
#pragma once

#include <algorithm>

namespace upanel {

// dmu/dt at t_n from samples a step dt apart, newest first: mu[0] = mu(t_n), mu[1] = mu(t_{n-1}),
// ... `earlier` of them before mu[0] are usable (>= 1: a body at rest before t = 0 has mu = 0
// there). The order is min(earlier, max_order), at most 3: first-order, then the second- and
// third-order backward differences.
inline double BackwardDerivative(const double* mu, int earlier, int max_order, double dt) {
  switch (std::clamp(std::min(earlier, max_order), 1, 3)) {
    case 1:
      return (mu[0] - mu[1]) / dt;
    case 2:
      return (3.0 * mu[0] - 4.0 * mu[1] + mu[2]) / (2.0 * dt);
    default:
      return (11.0 * mu[0] - 18.0 * mu[1] + 9.0 * mu[2] - 2.0 * mu[3]) / (6.0 * dt);
  }
}

// Cp from the squared onset and surface speeds [m^2/s^2], dmu/dt [m^2/s^2] and V_ref [m/s].
inline double UnsteadyBernoulliCp(double onset_squared, double speed_squared, double dmu_dt,
                                  double v_ref) {
  const double v2 = v_ref * v_ref;
  return (onset_squared - speed_squared) / v2 - 2.0 * dmu_dt / v2;
}

}  // namespace upanel

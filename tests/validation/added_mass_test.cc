// The unsteady Bernoulli term (dmu/dt in Eq. 19) on an accelerating body: a sphere heaving in
// still air feels only its added-mass force, F_z = -m_a z'', m_a = (1/2) rho (4/3) pi R^3
// (Lamb, Hydrodynamics, art. 92), so with q = rho (A w)^2 / 2 and S = pi R^2:
//   CZ(t) = (4/3) (R / A) sin(w t)  for z(t) = A sin(w t).
#include <gtest/gtest.h>

#include <cmath>

#include "solver/geometry/body_of_revolution.h"
#include "solver/simulation/simulation.h"

namespace upanel {
namespace {

TEST(AddedMass, HeavingSphereForceMatchesPotentialFlowAddedMassWithinOnePercent) {
  const double radius = 1.0, amplitude = 0.1, omega = 2.0 * kPi;
  MotionOptions mo;
  mo.heave_amplitude = amplitude;
  mo.heave_omega = omega;
  SimulationOptions so;
  so.steps = 100;
  so.time_step = 1.0 / 80.0;  // 80 steps per period
  so.reference.speed = amplitude * omega;
  so.reference.area = kPi * radius * radius;
  so.reference.chord = so.reference.span = 2.0 * radius;
  Simulation sim(BodyOfRevolution::Sphere(radius, 24, 24), Motion(mo), so);
  const double peak = 4.0 / 3.0 * radius / amplitude;
  double worst = 0.0;
  for (int i = 0; i < so.steps; ++i) {
    const StepResult r = sim.Step();
    ASSERT_TRUE(r.ok) << r.message;
    if (r.step < 5) continue;  // the impulsive start and the first-order first BDF steps
    const double exact = peak * std::sin(omega * r.time);
    worst = std::max(worst, std::abs(r.total.force_body.z() - exact));
    EXPECT_LT(std::abs(r.total.force_body.x()), 1e-6 * peak);
  }
  std::printf("heaving sphere: max |CZ - CZ_added_mass| = %.4f of a peak %.3f (%.2f %%)\n", worst,
              peak, 100 * worst / peak);
  EXPECT_LT(worst, 0.01 * peak);
}

}  // namespace
}  // namespace upanel

// Steady rotation (rotor in hover): a two-bladed rotor spun impulsively about z. The two blades
// are images under a half turn, so the in-plane force vanishes to round-off at every step, the
// thrust is upward for a positive collective, and the relative wind of every blade section is
// Omega r (checked through the onset velocity the solver uses).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver/geometry/wing_builder.h"
#include "solver/simulation/circulation_check.h"
#include "solver/simulation/simulation.h"

namespace upanel {
namespace {

constexpr double kDeg = kPi / 180.0;

Mesh Blade(double root, double tip, double chord, double collective) {
  // Built along +y from root to tip; the rotor turns about +z with psi' > 0, so a blade on +y
  // moves toward -x: its leading edge must face -x, which is the builder's convention already.
  WingOptions o;
  o.name = "blade";
  for (double y : {root, tip}) {
    WingSection s;
    s.leading_edge_body = Vec3(-0.25 * chord, y, 0.0);
    s.chord = chord;
    s.twist = collective;
    s.airfoil = Airfoil::Naca4("0012", 40);
    o.sections.push_back(s);
  }
  o.chordwise_intervals = 6;
  o.spanwise_intervals = {6};
  return WingBuilder(o).Build();
}

TEST(Rotor, TwoBladesInHoverCancelInPlaneForcesAndLiftUpward) {
  const double radius = 1.0, chord = 0.1667, omega = 10.0;
  Mesh rotor = Blade(0.2, radius, chord, 8.0 * kDeg);
  Mesh other = Blade(0.2, radius, chord, 8.0 * kDeg);
  other.Transform(EulerToMatrix(Vec3(0, 0, kPi)), Vec3::Zero(), Vec3::Zero());
  other.components[0].name = "blade2";
  rotor.Append(other);
  MotionOptions mo;
  mo.rotation_rates = Vec3(0, 0, omega);  // psi' > 0: the blade on +y moves toward -x, LE first
  SimulationOptions so;
  so.steps = 18;  // a quarter turn (paper Fig. 6); by half a turn blade 2 meets blade 1's starting vortex
  so.time_step = (5.0 * kDeg) / omega;  // 5 degrees of azimuth per step
  so.reference.area = kPi * radius * radius;
  so.reference.chord = chord;
  so.reference.span = 2 * radius;
  so.reference.speed = omega * radius;
  Simulation sim(std::move(rotor), Motion(mo), so);
  EXPECT_NEAR(sim.motion().At(0.1).OnsetVelocity(Vec3(0.1, 0.7, 0)).x(), omega * 0.7, 1e-12);
  for (int i = 0; i < so.steps; ++i) {
    const StepResult r = sim.Step();
    ASSERT_TRUE(r.ok) << r.message;
    const Vec3 f_inertial = r.state.body_to_inertial * r.total.force_body;
    EXPECT_LT(std::hypot(f_inertial.x(), f_inertial.y()), 1e-10) << "step " << r.step;
    if (r.step > 2) {
      EXPECT_GT(f_inertial.z(), 0.0) << "step " << r.step;
    }
  }
  // Kelvin and Kutta on the velocity field, at the stations where the helical wake threads the
  // loops as a wing's would (the check skips the others).
  const CirculationCheck c = CheckCirculation(sim);
  std::printf("rotor circulation check: %d of %zu edges, Kutta %.2e Kelvin %.2e closed %.2e\n",
              c.checked, c.edges.size(), c.kutta_error, c.kelvin_error, c.closed_error);
  EXPECT_GE(c.checked, 6);
  EXPECT_TRUE(c.Passed(1e-4));
}

}  // namespace
}  // namespace upanel

// Kelvin and Kutta checked on the computed velocity field (CheckCirculation, CheckCirculation2D):
// they hold on the normal runs, to one part in a million and better where the kernels' near
// field allows it, and they catch a deliberately wrong Kutta sign (and, in 2-D, a wrong shedding
// sign), built by hand from the run's state.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>

#include "solver/simulation/circulation_check.h"
#include "support/rectangular_wing.h"

namespace upanel {
namespace {

constexpr double kDeg = kPi / 180.0;

// An AR 6 wing pitching about its quarter chord with a rolled-up wake, 16 steps.
std::unique_ptr<Simulation> PitchingWing(SimulationOptions so) {
  MotionOptions mo;
  mo.speed = 10.0;
  mo.alpha = 5.0 * kDeg;
  mo.pivot_body = Vec3(0.25, 0.0, 0.0);
  mo.pitch_amplitude = 4.0 * kDeg;
  mo.pitch_omega = 6.0;
  so.wake.rollup = true;
  auto sim = std::make_unique<Simulation>(testing::RectangularWing(6.0, 8, 6), Motion(mo), so);
  for (int i = 0; i < 16; ++i) {
    const StepResult r = sim->Step();
    EXPECT_TRUE(r.ok) << r.message;
  }
  return sim;
}

void Print(const char* what, const CirculationCheck& c) {
  std::printf("%s: %d edges, Kutta %.2e, Kelvin %.2e, closed %.2e (of %.4g m^2/s)\n", what,
              c.checked, c.kutta_error, c.kelvin_error, c.closed_error, c.scale);
}

TEST(CirculationCheck, HoldsToOnePartInAMillionWhenTheKernelsAreExactAtTheLoops) {
  // Point singularities never (far_field_factor 1000) and a core of 1 mm: the loops then keep
  // hundreds of core radii from every filament.
  SimulationOptions so;
  so.far_field_factor = 1000.0;
  so.wake.core_radius = 1e-3;
  const auto sim = PitchingWing(so);
  const CirculationCheck c = CheckCirculation(*sim);
  Print("exact kernels", c);
  EXPECT_EQ(c.checked, 12);
  EXPECT_TRUE(c.Passed(1e-6));  // measured 5e-9 (section loops), 2.5e-8 (closed loops)
  // The section loop's circulation is the bound circulation less what was shed inside it.
  for (const EdgeCirculation& e : c.edges) {
    EXPECT_GT(e.crossing_row, 0);
    EXPECT_GT(e.bound, 1.0);
    EXPECT_LT(e.shed_enclosed, -0.05 * e.bound);  // pitching up: the loop holds real shed vorticity
  }
}

TEST(CirculationCheck, HoldsToAFewPartsInAMillionWithTheDefaultKernels) {
  // The default core (a tenth of a shed row) and point sources beyond 5 panel diameters are not
  // exact there: the core-regularised source logarithms and the far-field switch are not exact
  // gradients, and a filament half a row from the crossing is seen through its core.
  const auto sim = PitchingWing(SimulationOptions{});
  const CirculationCheck c = CheckCirculation(*sim);
  Print("default kernels", c);
  EXPECT_EQ(c.checked, 12);
  EXPECT_LT(std::max(c.kutta_error, c.kelvin_error), 3e-6);  // measured 1.0e-6
  EXPECT_LT(c.closed_error, 2e-5);                           // measured 5.4e-6
}

TEST(CirculationCheck, CatchesAWrongKuttaSign) {
  const auto sim = PitchingWing(SimulationOptions{});
  SimulationState wrong = sim->State();
  for (WakeSheet& sheet : wrong.wake)
    for (double& mu : sheet.mu[0]) mu = -mu;  // newest row = mu_lower - mu_upper
  sim->Restore(wrong);
  const CirculationCheck c = CheckCirculation(*sim);
  Print("wrong Kutta sign", c);
  EXPECT_EQ(c.checked, 12);
  EXPECT_FALSE(c.Passed(1e-3));
  EXPECT_NEAR(c.kutta_error, 2.0, 1e-3);  // the field's bound circulation is -mu_upper + mu_lower
  // Kelvin itself still holds: the wake is closed vortex rings whatever their strengths.
  EXPECT_LT(c.kelvin_error, 3e-6);
}

// A NACA 0012 pitching 5 +- 5 deg about its quarter chord, rolled-up wake, 150 steps.
std::unique_ptr<two_d::Simulation2D> PitchingAirfoil(double core_radius) {
  two_d::Motion2DOptions m;
  m.pitch_mean = 5.0 * kDeg;
  m.pitch_amplitude = 5.0 * kDeg;
  m.pitch_omega = 0.4;
  two_d::Simulation2DOptions o;
  o.steps = 150;
  o.core_radius = core_radius;
  auto sim = std::make_unique<two_d::Simulation2D>(Airfoil::Naca4("0012", 60), m, o);
  sim->Run();
  EXPECT_EQ(sim->Summary().termination, two_d::Simulation2DSummary::Termination::kCompleted);
  return sim;
}

// A loop around the airfoil alone, between the trailing edge and the newest vortex.
CirculationCheckOptions AirfoilOnly() {
  CirculationCheckOptions o;
  o.clearance_chords = 0.0;
  o.points = 4096;  // the loop passes a quarter of V dt from the trailing edge
  return o;
}

void Print(const char* what, const CirculationCheck2D& c) {
  std::printf("2-D %s: %d vortices inside, Kutta %.2e, Kelvin %.2e, closed %.2e (of %.4g m^2/s)\n",
              what, c.crossing, c.kutta_error, c.kelvin_error, c.closed_error, c.bound);
}

TEST(CirculationCheck2D, AroundTheAirfoilOnlyItIsMinusTheWakeToRoundOff) {
  // A small core (1e-5 chords) lets the loop pass between the trailing edge and the newest vortex,
  // a quarter of V dt from each.
  const auto sim = PitchingAirfoil(1e-5);
  const CirculationCheck2D c = CheckCirculation2D(*sim, AirfoilOnly());
  Print("airfoil only, small core", c);
  EXPECT_EQ(c.crossing, 0);
  EXPECT_TRUE(c.Passed(1e-6));  // measured 3e-14 (airfoil only), 4e-16 (closed)
}

TEST(CirculationCheck2D, HoldsToAFewPartsInAMillionWithTheDefaultCore) {
  // The default core is V dt, the vortex spacing: the loop crosses the wake half a chord behind
  // the trailing edge, half a spacing from the nearest vortices, which it sees through their cores.
  const auto sim = PitchingAirfoil(0.0);
  const CirculationCheck2D c = CheckCirculation2D(*sim);
  Print("default core", c);
  EXPECT_GT(c.crossing, 10);
  EXPECT_LT(std::max(c.kutta_error, c.kelvin_error), 1e-5);  // measured 4.9e-6
  EXPECT_LT(c.closed_error, 1e-6);                           // measured 1.9e-7
}

TEST(CirculationCheck2D, CatchesAWrongKuttaSignAndAWrongSheddingSign) {
  const auto sim = PitchingAirfoil(1e-5);
  const CirculationCheckOptions o = AirfoilOnly();
  const two_d::Simulation2DState right = sim->Checkpoint();

  two_d::Simulation2DState wrong_kutta = right;
  wrong_kutta.mu_wake = -right.mu_wake;  // the wake starts at the TE with mu_lower - mu_upper
  sim->Restore(wrong_kutta);
  CirculationCheck2D c = CheckCirculation2D(*sim, o);
  Print("wrong Kutta sign", c);
  EXPECT_NEAR(c.kutta_error, 2.0, 1e-9);
  EXPECT_NEAR(c.closed_error, 2.0, 1e-9);

  two_d::Simulation2DState wrong_shedding = right;
  for (double& g : wrong_shedding.circulations) g = -g;  // shed +d(mu_w) instead of -d(mu_w)
  sim->Restore(wrong_shedding);
  c = CheckCirculation2D(*sim, o);
  Print("wrong shedding sign", c);
  EXPECT_LT(c.kutta_error, 1e-6);  // the bound circulation is right
  EXPECT_NEAR(c.kelvin_error, 2.0, 1e-9);
  EXPECT_NEAR(c.closed_error, 2.0, 1e-9);
}

}  // namespace
}  // namespace upanel

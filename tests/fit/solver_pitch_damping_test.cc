// Physics through the whole chain: the 2-D solver pitches a thin airfoil about c/4, the fitter
// extracts the pitch-damping derivative, and it must match Theodorsen's -pi/2 per rad
// (tests/data/theodorsen_pitch_quarter_chord.csv: dCm/d(alpha_dot c / 2V) = -pi/2, any k) within 5 %.
#include <gtest/gtest.h>

#include <cmath>

#include "fit/oscillation_derivatives.h"
#include "fit/oscillation_fit.h"
#include "solver/two_d/simulation_2d.h"

namespace upanel {
namespace {

TEST(SolverPitchDamping, ThinAirfoilAboutQuarterChordGivesTheodorsenDampingWithinFivePercent) {
  const double k = 0.1, amplitude = 2.0 * kPi / 180.0;
  two_d::Motion2DOptions m;
  m.pitch_amplitude = amplitude;
  m.pitch_omega = 2.0 * k;  // V = c = 1
  m.pivot_x = 0.25;
  const double period = 2.0 * kPi / m.pitch_omega;
  const int per_cycle = 160;  // V dt = c / 5
  two_d::Simulation2DOptions o;
  o.time_step = period / per_cycle;
  o.steps = 3 * per_cycle + 1;  // samples from dt on: one more for two whole cycles after the first
  o.rollup = false;
  two_d::Simulation2D sim(Airfoil::Naca4("0002", 200), m, o);
  std::vector<two_d::Step2DResult> history;
  ASSERT_EQ(sim.Run(&history).termination, two_d::Simulation2DSummary::Termination::kCompleted);
  std::vector<double> t, cm;
  for (const auto& r : history) {
    t.push_back(r.time);
    cm.push_back(r.cm);
  }
  fit::OscillationOptions fo;
  fo.omega = m.pitch_omega;
  fo.cycles_skip = 1;
  const fit::OscillationFit f = fit::FitOscillation(t, cm, fo);
  const fit::RateDerivatives d = fit::ComputeRateDerivatives(f, amplitude, k);
  std::printf("2-D NACA 0002 pitch about c/4, k = 0.1: Cm damping %.4f +- %.4f /rad (harmonic fit), "
              "%.4f (Eq. 22 integral); Theodorsen %.4f\n",
              d.rate_derivative.value, d.rate_derivative.sigma, d.rate_integral.value, -kPi / 2);
  EXPECT_NEAR(d.rate_derivative.value, -kPi / 2, 0.05 * kPi / 2);
  EXPECT_NEAR(d.rate_integral.value, -kPi / 2, 0.05 * kPi / 2);
}

}  // namespace
}  // namespace upanel

// Steady thin rectangular wings: lift-curve slope against Tuck's lifting-surface values
// (tests/data/rect_wing_lift_slope.csv), and the AR 6 impulsive start approaching it.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "solver/geometry/wing_builder.h"
#include "solver/simulation/simulation.h"

namespace upanel {
namespace {

constexpr double kDeg = kPi / 180.0;

std::map<double, double> TuckSlopes() {
  std::ifstream in(std::string(UPANEL_TEST_DATA_DIR) + "/rect_wing_lift_slope.csv");
  std::map<double, double> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'A') continue;
    std::stringstream ss(line);
    std::string ar, tuck;
    std::getline(ss, ar, ',');
    std::getline(ss, tuck, ',');
    if (!tuck.empty()) out[std::stod(ar)] = std::stod(tuck);
  }
  return out;
}

Mesh RectangularWing(double aspect_ratio, const std::string& naca, int chordwise, int spanwise) {
  WingPlanform p;
  p.span = aspect_ratio;
  p.root_chord = 1.0;
  p.airfoil = Airfoil::Naca4(naca, 60);
  p.mirror = true;
  WingOptions o = p.ToWingOptions();
  o.chordwise_intervals = chordwise;
  o.spanwise_intervals = {spanwise};
  o.spanwise_spacing = Spacing::kUniform;
  return WingBuilder(o).Build();
}

double SteadyLiftSlope(double ar, const std::string& naca, int chordwise, int spanwise) {
  MotionOptions mo;
  mo.speed = 1.0;
  mo.alpha = 2.0 * kDeg;
  SimulationOptions so;
  so.steps = 1;
  Simulation sim(RectangularWing(ar, naca, chordwise, spanwise), Motion(mo), so);
  const StepResult r = sim.SolveSteady();
  return r.total.CL / mo.alpha;
}

// Tuck's values are for a flat plate on a converged grid. A constant-strength panel method on a
// closed thin section converges slowly in span (the error falls as 1/N) and its slope grows
// linearly with thickness, so the zero-thickness, converged slope is estimated from three runs:
//   CLa(t, N) = CLa0 + A t + B / N,
// at (t/c, N per half span) = (0.06, N1), (0.06, 2 N1), (0.12, 2 N1), 24 cosine panels per surface.
TEST(RectangularWingValidation, SteadyLiftSlopeWithinTwoPercentOfTuck) {
  const auto tuck = TuckSlopes();
  for (double ar : {4.0, 6.0, 8.0}) {
    const int n1 = static_cast<int>(2 * ar + 4);
    const double a_coarse = SteadyLiftSlope(ar, "0006", 24, n1);
    const double a_fine = SteadyLiftSlope(ar, "0006", 24, 2 * n1);
    const double a_thick = SteadyLiftSlope(ar, "0012", 24, 2 * n1);
    const double thickness_part = (a_thick - a_fine) * 0.06 / (0.12 - 0.06);
    const double grid_part = (a_coarse - a_fine) * (1.0 / (2 * n1)) / (1.0 / n1 - 1.0 / (2 * n1));
    const double a0 = a_fine - thickness_part - grid_part;
    std::printf("AR %.0f: CLa 0006/N%d %.4f, 0006/N%d %.4f, 0012/N%d %.4f -> thin, converged %.4f;"
                " Tuck %.4f (%+.2f %%)\n",
                ar, n1, a_coarse, 2 * n1, a_fine, 2 * n1, a_thick, a0, tuck.at(ar),
                100.0 * (a0 / tuck.at(ar) - 1.0));
    EXPECT_NEAR(a0, tuck.at(ar), 0.02 * tuck.at(ar)) << "AR " << ar;
  }
}

}  // namespace
}  // namespace upanel

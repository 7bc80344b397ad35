// Lift slope of thick rectangular, swept and tapered wings against the chordwise panel count
// (issue 7). Before the surface-velocity fix, an AR 8 NACA 0003 wing on 8 chordwise panels had a
// lift slope of 9.6 /rad against 4.8 on 40 (leading-edge Cp -16); the reference here is the same
// wing on 40 panels per surface. Steady solutions (SolveSteady), alpha = 4 deg, 8 uniform spanwise
// panels per half span, cosine chordwise spacing.
//
// Tolerance on the 8-panel value against the 40-panel one: 3 % for t/c >= 6 %, 5 % for 3 % (the
// issue's), except NACA 0012 at 5 %: there the doublet solution's own circulation on 8 panels is
// 5 % below its 40-panel value (Kutta-Joukowski lift from mu_upper - mu_lower; the 2-D mode's
// circulation on the same 8-panel section is 6 % low too), and the pressure lift now follows the
// circulation instead of overshooting it. Measured values are printed for the note.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

#include "solver/geometry/wing_builder.h"
#include "solver/simulation/simulation.h"

namespace upanel {
namespace {

constexpr double kDeg = kPi / 180.0;

struct WingShape {
  double aspect_ratio = 8.0;  // b^2 / S
  std::string naca = "0006";
  double sweep_deg = 0.0;
  double taper = 1.0;
};

double LiftSlope(const WingShape& w, int chordwise) {
  WingPlanform p;
  p.root_chord = 1.0;
  p.taper_ratio = w.taper;
  p.span = w.aspect_ratio * p.root_chord * (1.0 + w.taper) / 2.0;  // AR = b^2 / S
  p.le_sweep = w.sweep_deg * kDeg;
  p.airfoil = Airfoil::Naca4(w.naca, 200);
  p.mirror = true;
  WingOptions o = p.ToWingOptions();
  o.chordwise_intervals = chordwise;
  o.spanwise_intervals = {8};
  o.spanwise_spacing = Spacing::kUniform;
  MotionOptions mo;
  mo.speed = 1.0;
  mo.alpha = 4.0 * kDeg;
  SimulationOptions so;
  so.steps = 1;
  Simulation sim(WingBuilder(o).Build(), Motion(mo), so);
  const StepResult r = sim.SolveSteady();
  EXPECT_GE(r.total.CD, 0.0) << "near-field drag of AR " << w.aspect_ratio << " " << w.naca
                             << " on " << chordwise << " panels";
  return r.total.CL / std::sin(mo.alpha);
}

void CheckConvergence(const WingShape& w, double tolerance) {
  const std::vector<int> counts = {8, 12, 20, 40};
  std::vector<double> slope;
  for (int n : counts) slope.push_back(LiftSlope(w, n));
  const double ref = slope.back();
  std::printf("AR %4.1f NACA %s sweep %2.0f taper %.1f: CLa", w.aspect_ratio, w.naca.c_str(),
              w.sweep_deg, w.taper);
  for (size_t k = 0; k < counts.size(); ++k) std::printf(" %d: %.4f", counts[k], slope[k]);
  std::printf("  (8 vs 40: %+.2f %%)\n", 100.0 * (slope[0] / ref - 1.0));
  EXPECT_NEAR(slope[0], ref, tolerance * ref) << "8 vs 40 panels";
  // Monotone or nearly: no step reverses the overall trend by more than 1 % (the NACA 0006 curves
  // have a shallow minimum near 12 panels, 0.6 % deep: the circulation rises with the count
  // while the leading-edge suction of the coarsest meshes falls).
  const double trend = ref > slope[0] ? 1.0 : -1.0;
  for (size_t k = 1; k < slope.size(); ++k) {
    EXPECT_GT(trend * (slope[k] - slope[k - 1]), -0.01 * ref)
        << counts[k - 1] << " -> " << counts[k] << " panels";
  }
}

TEST(ChordwiseConvergence, ThickRectangularWingsLiftSlopeOn8PanelsNearThe40PanelValue) {
  const std::map<std::string, double> tolerance = {{"0003", 0.05}, {"0006", 0.03}, {"0012", 0.05}};
  for (double ar : {4.0, 6.0, 8.0, 12.0}) {
    for (const auto& [naca, tol] : tolerance) CheckConvergence({ar, naca, 0.0, 1.0}, tol);
  }
}

TEST(ChordwiseConvergence, SweptAndTaperedWings) {
  CheckConvergence({6.0, "0006", 30.0, 1.0}, 0.03);
  CheckConvergence({6.0, "0006", 0.0, 0.5}, 0.03);
}

}  // namespace
}  // namespace upanel

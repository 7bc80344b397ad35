// Convergence of the unsteady 3-D lift in the time step (issue 7). Midspan section of an AR 20
// NACA 0006 wing (10 cosine chordwise panels per surface, 8 cosine spanwise per half span, frozen
// wake), harmonic fit of the last two of four cycles: lift amplitude and phase against 40, 80 and
// 160 steps per cycle, and the dt -> 0 value by Richardson extrapolation of the 80- and
// 160-step results at the observed order.
//
// Before the linear newest row (the vorticity shed in a step lumped in one vortex halfway), heave
// at k 0.3 gave |cl|/(h0/b) 1.3947, 1.3749, 1.3632 and phase 94.5, 93.0, 92.3 deg (40 steps 2.6 %
// and 2.9 deg from the extrapolation); the bound here is the issue's: 1 % and 1 deg at 40 steps.
// Heave at k 1 also needed the third-order dmu/dt (surface_loads.h): +1.22 % at 40 steps with the
// second-order one.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <Eigen/Dense>

#include "solver/geometry/wing_builder.h"
#include "solver/simulation/simulation.h"

namespace upanel {
namespace {

constexpr double kDeg = kPi / 180.0;

struct Harmonic {
  double amplitude = 0.0;  // of midspan cl, per unit motion amplitude
  double phase_deg = 0.0;  // lead over the motion's sin(omega t)
};

Mesh Ar20Wing() {
  WingPlanform p;
  p.span = 20.0;
  p.root_chord = 1.0;
  p.airfoil = Airfoil::Naca4("0006", 200);
  WingOptions o = p.ToWingOptions();
  o.chordwise_intervals = 10;
  o.spanwise_intervals = {8};
  o.spanwise_spacing = Spacing::kCosine;
  return WingBuilder(o).Build();
}

// `motion` with its omega set; `scale` turns the cl amplitude into the reported ratio.
Harmonic MidspanResponse(MotionOptions motion, double omega, int steps_per_cycle, double scale,
                         double newest_row_fraction = 0.5) {
  SimulationOptions so;
  so.wake.rollup = false;
  so.wake.newest_row_fraction = newest_row_fraction;
  so.time_step = 2.0 * kPi / omega / steps_per_cycle;
  so.steps = 4 * steps_per_cycle;
  Simulation sim(Ar20Wing(), Motion(motion), so);
  const auto& strips = sim.mesh().components[0].strips;
  int mid = 0;
  for (int s = 0; s < static_cast<int>(strips.size()); ++s)
    if (std::abs(strips[s].span_station) < std::abs(strips[mid].span_station)) mid = s;
  Eigen::MatrixXd a(2 * steps_per_cycle, 3);
  Eigen::VectorXd y(2 * steps_per_cycle);
  for (int i = 0; i < so.steps; ++i) {
    const StepResult r = sim.Step();
    EXPECT_TRUE(r.ok) << r.message;
    if (i < 2 * steps_per_cycle) continue;
    const int row = i - 2 * steps_per_cycle;
    a.row(row) << std::sin(omega * r.time), std::cos(omega * r.time), 1.0;
    y(row) = sim.SectionLoads()[mid].cl;
  }
  const Eigen::Vector3d c = a.colPivHouseholderQr().solve(y);
  return {std::hypot(c(0), c(1)) * scale, std::atan2(c(1), c(0)) / kDeg};
}

// Richardson: the value at dt -> 0 from the 80- and 160-step results and the observed order.
double Extrapolate(double v40, double v80, double v160) {
  const double r = (v40 - v80) / (v80 - v160);
  const double p = r > 1.0 ? std::log2(r) : 1.0;
  return v160 + (v160 - v80) / (std::pow(2.0, p) - 1.0);
}

void CheckConvergence(const char* label, const MotionOptions& mo, double omega, double scale,
                      double newest_row_fraction = 0.5, bool expect_within_bounds = true) {
  std::vector<Harmonic> h;
  for (int n : {40, 80, 160}) h.push_back(MidspanResponse(mo, omega, n, scale, newest_row_fraction));
  const double amp0 = Extrapolate(h[0].amplitude, h[1].amplitude, h[2].amplitude);
  const double ph0 = Extrapolate(h[0].phase_deg, h[1].phase_deg, h[2].phase_deg);
  std::printf("%s: amplitude %.4f %.4f %.4f -> %.4f (40 steps %+.2f %%), phase %.2f %.2f %.2f -> "
              "%.2f deg (40 steps %+.2f deg)\n", label, h[0].amplitude, h[1].amplitude,
              h[2].amplitude, amp0, 100.0 * (h[0].amplitude / amp0 - 1.0), h[0].phase_deg,
              h[1].phase_deg, h[2].phase_deg, ph0, h[0].phase_deg - ph0);
  if (expect_within_bounds) {
    EXPECT_NEAR(h[0].amplitude, amp0, 0.01 * amp0) << label;
    EXPECT_NEAR(h[0].phase_deg, ph0, 1.0) << label;
  } else {
    EXPECT_GT(std::abs(h[0].amplitude / amp0 - 1.0), 0.01) << label;
  }
}

MotionOptions Heave(double k) {
  MotionOptions mo;
  mo.speed = 1.0;
  mo.heave_amplitude = 0.05;  // h0 / c
  mo.heave_omega = 2.0 * k;   // k = omega c / (2 V), c = 1
  return mo;
}

TEST(TimeStepConvergence, HeaveAtReducedFrequency03) {
  // |cl| / (h0 / b), b = c / 2: scale 1 / 0.1.
  CheckConvergence("heave k 0.3", Heave(0.3), 0.6, 10.0);
}

TEST(TimeStepConvergence, HeaveAtReducedFrequency1) {
  CheckConvergence("heave k 1.0", Heave(1.0), 2.0, 10.0);
}

TEST(TimeStepConvergence, PitchAboutTheQuarterChord) {
  MotionOptions mo;
  mo.speed = 1.0;
  mo.pitch_amplitude = 2.0 * kDeg;
  mo.pitch_omega = 2.0 * 0.3;
  mo.pivot_body = Vec3(0.25, 0.0, 0.0);
  CheckConvergence("pitch k 0.3", mo, 0.6, 1.0 / mo.pitch_amplitude);  // |cl| per rad
}

TEST(TimeStepConvergence, ShedVorticityAtTheFarEndOfTheStepConvergesWorse) {
  // wake.newest_row_fraction 1.0 lumps each step's shed vorticity at the far end of the stretch
  // it was shed over: first order in dt, outside the bound at 40 steps per cycle.
  CheckConvergence("heave k 0.3, newest_row_fraction 1.0", Heave(0.3), 0.6, 10.0, 1.0, false);
}

}  // namespace
}  // namespace upanel

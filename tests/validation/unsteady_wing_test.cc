// Time-stepping checks on a coarse rectangular wing: the impulsive start's approach to the steady
// solution, Kelvin's theorem, symmetry, and frame invariance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "solver/geometry/wing_builder.h"
#include "solver/simulation/circulation_check.h"
#include "solver/simulation/simulation.h"

namespace upanel {
namespace {

constexpr double kDeg = kPi / 180.0;

Mesh Ar6Wing(int chordwise = 8, int spanwise_half = 8) {
  WingPlanform p;
  p.span = 6.0;
  p.root_chord = 1.0;
  p.airfoil = Airfoil::Naca4("0012", 40);
  WingOptions o = p.ToWingOptions();
  o.chordwise_intervals = chordwise;
  o.spanwise_intervals = {spanwise_half};
  return WingBuilder(o).Build();
}

TEST(ImpulsiveStart, LateTimeLiftEqualsSteadySolutionWithinHalfPercent) {
  MotionOptions mo;
  mo.speed = 10.0;
  mo.alpha = 5.0 * kDeg;
  SimulationOptions so;
  so.time_step = 0.25 / mo.speed;  // a quarter chord per step
  so.steps = 120;                  // V t / c = 30
  so.wake.rollup = false;          // the wake stays on the flight path, as the steady wake does
  Simulation sim(Ar6Wing(), Motion(mo), so);
  const SimulationSummary s = sim.Run();
  ASSERT_EQ(s.termination, Termination::kCompleted) << s.message;
  const double cl_unsteady = s.last.total.CL;
  const double cl_steady = sim.SolveSteady().total.CL;
  std::printf("AR 6 impulsive start: CL(Vt/c=30) %.5f, steady %.5f (%+.3f %%)\n", cl_unsteady,
              cl_steady, 100 * (cl_unsteady / cl_steady - 1));
  EXPECT_NEAR(cl_unsteady, cl_steady, 0.005 * cl_steady);
}

TEST(ImpulsiveStart, KelvinHoldsOnTheComputedFieldWithRollup) {
  // The circulation of the velocity field around each section (and its wake), every 5 steps from
  // step 10, once the starting vortex is well behind the section loop's crossing; the level is
  // what the default kernels allow (circulation_check.h).
  MotionOptions mo;
  mo.speed = 10.0;
  mo.alpha = 8.0 * kDeg;
  SimulationOptions so;
  so.steps = 20;
  Simulation sim(Ar6Wing(6, 6), Motion(mo), so);
  for (int i = 0; i < so.steps; ++i) {
    const StepResult r = sim.Step();
    ASSERT_TRUE(r.ok) << r.message;
    ASSERT_GT(r.max_bound_circulation, 0.0);
    EXPECT_LT(r.linear_residual, 1e-10) << "step " << r.step;
    if (r.step < 10 || r.step % 5 != 0) continue;
    const CirculationCheck c = CheckCirculation(sim);
    EXPECT_EQ(c.checked, 12) << "step " << r.step;
    // Measured: 2e-6 (section loops), 8e-6 (closed loops).
    EXPECT_LT(std::max(c.kutta_error, c.kelvin_error), 5e-6) << "step " << r.step;
    EXPECT_LT(c.closed_error, 2e-5) << "step " << r.step;
  }
}

TEST(ImpulsiveStart, SymmetricWingAtZeroSideslipHasNoSideForceRollOrYaw) {
  MotionOptions mo;
  mo.speed = 10.0;
  mo.alpha = 10.0 * kDeg;
  SimulationOptions so;
  so.steps = 15;
  so.reference.point_body = Vec3(0.25, 0.0, 0.0);
  Simulation sim(Ar6Wing(6, 6), Motion(mo), so);
  for (int i = 0; i < so.steps; ++i) {
    const StepResult r = sim.Step();
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_LT(std::abs(r.total.CY), 1e-10) << "step " << r.step;
    EXPECT_LT(std::abs(r.total.Cl), 1e-10) << "step " << r.step;
    EXPECT_LT(std::abs(r.total.Cn), 1e-10) << "step " << r.step;
    EXPECT_GT(r.total.CL, 0.1);  // and it does lift
  }
}

TEST(FrameInvariance, TranslatingThroughStillAirEqualsFixedInAFreestream) {
  const double speed = 10.0, alpha = 6.0 * kDeg;
  MotionOptions moving;
  moving.speed = speed;
  moving.alpha = alpha;
  MotionOptions fixed;
  fixed.freestream_inertial = speed * Vec3(std::cos(alpha), 0.0, std::sin(alpha));
  SimulationOptions so;
  so.steps = 12;
  so.time_step = 0.02;
  Simulation a(Ar6Wing(6, 6), Motion(moving), so);
  Simulation b(Ar6Wing(6, 6), Motion(fixed), so);
  for (int i = 0; i < so.steps; ++i) {
    const StepResult ra = a.Step(), rb = b.Step();
    ASSERT_TRUE(ra.ok && rb.ok);
    EXPECT_NEAR(ra.total.CL, rb.total.CL, 1e-9 * std::abs(ra.total.CL)) << "step " << ra.step;
    EXPECT_NEAR(ra.total.CD, rb.total.CD, 1e-9) << "step " << ra.step;
    EXPECT_NEAR(ra.total.Cm, rb.total.Cm, 1e-9) << "step " << ra.step;
  }
}

}  // namespace
}  // namespace upanel

namespace upanel {
namespace {

TEST(SectionLoads, SpanwiseIntegralOfSectionLiftEqualsTheWingLift) {
  // Sum of cl_ref c dy over the strips is the lift of the strips; the tip caps carry almost none,
  // so it equals CL S within 0.5 %, and the loading is symmetric and falls toward the tips.
  MotionOptions mo;
  mo.speed = 10.0;
  mo.alpha = 4.0 * kDeg;
  SimulationOptions so;
  Simulation sim(Ar6Wing(10, 10), Motion(mo), so);
  const StepResult r = sim.SolveSteady();
  const auto sections = sim.SectionLoads();
  ASSERT_EQ(sections.size(), 20u);
  double lift = 0.0;
  for (size_t s = 0; s < sections.size(); ++s) {
    lift += sections[s].cl_ref * sections[s].chord * sim.mesh().components[0].strips[s].width;
    EXPECT_NEAR(sections[s].cl, sections[sections.size() - 1 - s].cl, 1e-10);
  }
  EXPECT_NEAR(lift / sim.options().reference.area, r.total.CL, 0.005 * r.total.CL);
  EXPECT_GT(sections[9].cl, sections[0].cl * 1.3);
  // Chordwise cut at the root: suction on the upper surface near the leading edge.
  const auto cuts = sim.Chordwise({0.0});
  ASSERT_EQ(cuts.size(), 1u);
  double min_upper = 1e9;
  for (const ChordwisePoint& p : cuts[0].points)
    if (p.upper) min_upper = std::min(min_upper, p.cp);
  EXPECT_LT(min_upper, -0.5);
}

}  // namespace
}  // namespace upanel

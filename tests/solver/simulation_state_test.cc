// SimulationState: a run continued from a copy of its state is the run that never stopped, to the
// bit, with a rolled-up wake and a pitching and heaving wing (so dmu/dt's history matters).
#include <gtest/gtest.h>

#include <stdexcept>

#include "solver/simulation/simulation.h"
#include "support/rectangular_wing.h"

namespace upanel {
namespace {

constexpr double kDeg = kPi / 180.0;

Mesh CoarseWing() { return testing::RectangularWing(4.0, 4, 3, 30); }

Motion PitchAndHeave() {
  MotionOptions mo;
  mo.speed = 10.0;
  mo.alpha = 4.0 * kDeg;
  mo.pivot_body = Vec3(0.25, 0.0, 0.0);
  mo.pitch_amplitude = 3.0 * kDeg;
  mo.pitch_omega = 8.0;
  mo.heave_amplitude = 0.05;
  mo.heave_omega = 6.0;
  return Motion(mo);
}

SimulationOptions Options() {
  SimulationOptions so;
  so.wake.rollup = true;
  so.wake.max_rows = 8;  // the continued run also truncates
  return so;
}

void ExpectSameStep(const StepResult& a, const StepResult& b) {
  ASSERT_TRUE(a.ok && b.ok) << a.message << b.message;
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.total.force_body, b.total.force_body) << "step " << a.step;
  EXPECT_EQ(a.total.CL, b.total.CL) << "step " << a.step;
  EXPECT_EQ(a.total.CD, b.total.CD) << "step " << a.step;
  EXPECT_EQ(a.total.Cm, b.total.Cm) << "step " << a.step;
  EXPECT_EQ(a.linear_residual, b.linear_residual) << "step " << a.step;
  EXPECT_EQ(a.max_bound_circulation, b.max_bound_circulation) << "step " << a.step;
  EXPECT_EQ(a.wake_panels, b.wake_panels) << "step " << a.step;
}

TEST(SimulationState, ContinuingFromACopiedStateIsBitIdenticalToTheUnbrokenRun) {
  const int n = 6, m = 7;
  Simulation whole(CoarseWing(), PitchAndHeave(), Options());
  std::vector<StepResult> reference;
  for (int i = 0; i < n + m; ++i) reference.push_back(whole.Step());

  SimulationState copy;
  {
    Simulation first(CoarseWing(), PitchAndHeave(), Options());
    for (int i = 0; i < n; ++i) ExpectSameStep(first.Step(), reference[i]);
    copy = first.State();
  }  // the first run is gone: the copy carries everything
  ASSERT_EQ(copy.step, n);
  ASSERT_EQ(copy.mu_history.size(), 3u);  // the third-order dmu/dt reads three steps back
  Simulation second(CoarseWing(), PitchAndHeave(), Options(), copy);
  for (int i = n; i < n + m; ++i) ExpectSameStep(second.Step(), reference[i]);

  EXPECT_EQ(second.mu(), whole.mu());
  EXPECT_EQ(second.cp(), whole.cp());
  EXPECT_EQ(second.wake().Nodes(), whole.wake().Nodes());
  const std::vector<Vec3> probes = {Vec3(0.5, 0.5, 0.3), Vec3(-3.0, -1.0, -0.2)};
  const std::vector<Vec3> x_inertial = {whole.State().motion.ToInertial(probes[0]),
                                        whole.State().motion.ToInertial(probes[1])};
  EXPECT_EQ(second.InducedVelocity(x_inertial), whole.InducedVelocity(x_inertial));
}

TEST(SimulationState, RestoringTheStateBeforeTheFirstStepGivesTheFirstStep) {
  Simulation a(CoarseWing(), PitchAndHeave(), Options());
  Simulation b(CoarseWing(), PitchAndHeave(), Options(), a.State());
  ExpectSameStep(a.Step(), b.Step());
  ExpectSameStep(a.Step(), b.Step());
}

TEST(SimulationState, AStateAfterSolveSteadyKeepsTheSteadyFieldAndTheTimeStepping) {
  Simulation a(CoarseWing(), PitchAndHeave(), Options());
  for (int i = 0; i < 3; ++i) a.Step();
  a.SolveSteady(0.1);
  const SimulationState s = a.State();
  EXPECT_FALSE(s.steady_wake.empty());
  Simulation b(CoarseWing(), PitchAndHeave(), Options(), s);
  const std::vector<Vec3> x = {s.motion.ToInertial(Vec3(1.3, 0.4, 0.1))};
  EXPECT_EQ(a.InducedVelocity(x), b.InducedVelocity(x));
  ExpectSameStep(a.Step(), b.Step());
}

TEST(SimulationState, RestoreRejectsAStateOfAnotherTimeStepOrMesh) {
  Simulation a(CoarseWing(), PitchAndHeave(), Options());
  a.Step();
  SimulationState s = a.State();
  SimulationOptions other = Options();
  other.time_step = 2.0 * a.options().time_step;
  EXPECT_THROW(Simulation(CoarseWing(), PitchAndHeave(), other, s), std::invalid_argument);
  s.wake[0].mu[0].pop_back();
  EXPECT_THROW(a.Restore(s), std::invalid_argument);
  EXPECT_EQ(a.step(), 1);  // a rejected state changes nothing
}

}  // namespace
}  // namespace upanel

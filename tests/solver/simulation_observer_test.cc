// SimulationObserver: Run() hands every step's snapshot to OnStep and the summary to OnFinish
// once, whether the run completes or stops at a non-physical state.
#include <gtest/gtest.h>

#include "solver/simulation/simulation.h"
#include "support/rectangular_wing.h"

namespace upanel {
namespace {

class Recorder : public SimulationObserver {
 public:
  void OnStep(const SimulationSnapshot& s) override { steps.push_back(s.step); }
  void OnFinish(const SimulationSummary& s) override {
    ++finished;
    summary = s;
  }
  std::vector<int> steps;
  int finished = 0;
  SimulationSummary summary;
};

Mesh TinyWing() { return testing::RectangularWing(4.0, 3, 2, 20); }

MotionOptions Flight() {
  MotionOptions mo;
  mo.speed = 10.0;
  mo.alpha = 0.1;
  return mo;
}

TEST(SimulationObserver, RunCallsOnStepEachStepAndOnFinishOnceWithTheSummary) {
  SimulationOptions so;
  so.steps = 3;
  Simulation sim(TinyWing(), Motion(Flight()), so);
  Recorder r;
  sim.AddObserver(&r);
  sim.Run();
  EXPECT_EQ(r.steps, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(r.finished, 1);
  EXPECT_EQ(r.summary.steps, 3);
  EXPECT_EQ(r.summary.termination, Termination::kCompleted);
}

TEST(SimulationObserver, AStoppedRunFinishesItsObserversToo) {
  SimulationOptions so;
  so.steps = 5;
  so.max_node_step_chords = 1e-6;  // every wake node moves further: stops at step 1
  Simulation sim(TinyWing(), Motion(Flight()), so);
  Recorder r;
  sim.AddObserver(&r);
  sim.Run();
  EXPECT_EQ(r.finished, 1);
  EXPECT_EQ(r.summary.termination, Termination::kNonPhysical);
  EXPECT_EQ(r.steps, (std::vector<int>{1}));
}

}  // namespace
}  // namespace upanel

// How a thick body feels the older wake rows (WakeOptions::potential_rows, own_potential_chords):
// by their cored velocity in its onset instead of by their doublet potential.
//
// 1. A rotor whose blades run through their predecessors' sheets: the untuned three-bladed rotor
//    (tests/data/cases/three_blade_hover.yaml) refined to 16 spanwise panels. With every row by
//    potential it stops at step 62 (1.7 revolutions): the next blade passes a sheet 2.5 mm under
//    the disk plane whose rows are two chords long, the potential's jump falls between its
//    collocation points, and the Kutta condition sheds a strip doublet of -14.1 against the
//    blade's 1.6, which flings a node 0.41 m. By velocity it runs (measured: the largest shed
//    doublet after the first revolution 1.82, the third revolution's median 1.65); over ten
//    revolutions (not run here): CT 0.00623, 0.00622, 0.00619 over the last three (10 spanwise
//    panels 0.00607, 20 panels 0.00620), every stop of the refined Caradonna-Tung meshes with
//    the default core gone too (README). Asserted on three revolutions: no stop, the largest shed
//    doublet of every step after the first revolution within 1.5 times the third revolution's
//    median (no spike), and the all-potential run stops before step 108 (the case is a real one).
// 2. A wing alone feels its own wake by potential while that is younger than 10 chords of travel:
//    the AR 6 wing of gallery 03 at 80 steps (20 chords), CL within 1e-4 of the all-potential
//    run at every step (measured 5.2e-5; 7e-5 at 160 steps). Split at its own row 3 instead
//    (0.75 chord behind the trailing edge) CL falls 2.0 %: the row the split is at is a vortex of the whole
//    shed strength, felt half through the sources; asserted above 0.5 % so that the split's
//    cost and the reason for the 10-chord default stay visible.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "solver/case_io/case_file.h"
#include "solver/simulation/simulation.h"

namespace upanel {
namespace {

const std::string kAllPotential[] = {"simulation.wake.potential_rows=0",
                                     "simulation.wake.own_potential_chords=0"};

TEST(WakeCoupling, ARefinedThreeBladedRotorRunsThroughItsPredecessorsSheets) {
  const std::string file = std::string(UPANEL_TEST_DATA_DIR) + "/cases/three_blade_hover.yaml";
  const std::vector<std::string> refined = {"geometry.0.rotor.spanwise_panels=16",
                                            "simulation.steps=108"};
  {
    const Case c = LoadCase(file, refined);
    Simulation sim(c.mesh, Motion(c.motion_options), c.simulation_options);
    std::vector<double> shed;
    for (int i = 0; i < 108; ++i) {
      const StepResult r = sim.Step();
      ASSERT_TRUE(r.ok) << r.message;
      shed.push_back(r.max_bound_circulation);
    }
    std::vector<double> third(shed.begin() + 72, shed.end());
    std::nth_element(third.begin(), third.begin() + 18, third.end());
    const double median = third[18];
    const double worst = *std::max_element(shed.begin() + 36, shed.end());
    std::printf("largest shed doublet after the first revolution %.3f, the third's median %.3f\n",
                worst, median);
    EXPECT_LT(worst, 1.5 * median);
  }
  std::vector<std::string> potential = refined;
  potential.insert(potential.end(), std::begin(kAllPotential), std::end(kAllPotential));
  const Case c = LoadCase(file, potential);
  Simulation sim(c.mesh, Motion(c.motion_options), c.simulation_options);
  int steps = 0;
  while (steps < 108 && sim.Step().ok) ++steps;
  std::printf("every row by potential: %d steps\n", steps);
  EXPECT_LT(steps, 108);
}

std::vector<double> Ar6Cl(std::vector<std::string> sets) {
  sets.push_back("simulation.steps=80");
  const Case c = LoadCase(std::string(UPANEL_SOURCE_DIR) + "/gallery/03_impulsive_start_ar6/case.yaml", sets);
  Simulation sim(c.mesh, Motion(c.motion_options), c.simulation_options);
  std::vector<double> cl;
  for (int i = 0; i < 80; ++i) {
    const StepResult r = sim.Step();
    EXPECT_TRUE(r.ok) << r.message;
    if (!r.ok) break;
    cl.push_back(r.total.CL);
  }
  return cl;
}

TEST(WakeCoupling, AWingFeelsItsOwnYoungWakeByPotential) {
  const std::vector<double> potential =
      Ar6Cl({std::begin(kAllPotential), std::end(kAllPotential)});
  const std::vector<double> split = Ar6Cl({});
  const std::vector<double> close = Ar6Cl({"simulation.wake.own_potential_chords=0.75"});
  ASSERT_EQ(potential.size(), 80u);
  ASSERT_EQ(split.size(), 80u);
  ASSERT_EQ(close.size(), 80u);
  double worst = 0.0;
  for (size_t i = 0; i < potential.size(); ++i) worst = std::max(worst, std::abs(split[i] - potential[i]));
  std::printf("CL at step 80: all by potential %.6f, split at 10 chords %.6f (largest "
              "difference %.1e), at 0.75 chord %.6f (%+.2f %%)\n",
              potential.back(), split.back(), worst, close.back(),
              100.0 * (close.back() / potential.back() - 1.0));
  EXPECT_LT(worst, 1e-4);
  EXPECT_LT(close.back(), 0.995 * potential.back());
}

}  // namespace
}  // namespace upanel

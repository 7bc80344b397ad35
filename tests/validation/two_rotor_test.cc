// Two rotors side by side (the rotor issue's two-rotor body): identical Caradonna-Tung-like
// rotors at y = -1.5 m (ccw) and y = +1.5 m (cw), so the pair is its own mirror image in the
// x-z plane. Each blade's loads must then mirror its partner's at every step (thrust and
// streamwise force equal, side force opposite), to round-off: the two halves of the problem
// are solved as one system, through one wake, and nothing in the method may prefer a side.
// And the rotors must feel each other: the pair's thrust differs from an isolated rotor's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "solver/case_io/case_file.h"
#include "solver/simulation/simulation.h"

namespace upanel {
namespace {

std::string RotorYaml(const std::string& name, double y, const std::string& direction) {
  return "  - rotor:\n      name: " + name +
         "\n      blades: 2\n      radius: 1.143\n      root_cutout: 0.2\n      chord: 0.1905\n"
         "      airfoil: naca0012\n      collective_deg: 8\n      rpm: 1250\n      hub: [0, " +
         std::to_string(y) + ", 0]\n      direction: " + direction +
         "\n      chordwise_panels: 6\n      spanwise_panels: 6\n";
}

// One revolution at 10 deg a step; the tip speed and disk of the first rotor are the references.
std::string CaseYaml(bool both) {
  return "name: side_by_side\ngeometry:\n" + RotorYaml("left", -1.5, "ccw") +
         (both ? RotorYaml("right", 1.5, "cw") : std::string()) +
         "motion:\n  speed: 0\nsimulation:\n  steps: 36\n  time_step: 0.0013333333333333333\n";
}

TEST(TwoRotors, SideBySideCounterRotatingRotorsCarryMirroredLoadsAndFeelEachOther) {
  const Case pair = LoadCaseFromString(CaseYaml(true), "side_by_side.yaml");
  const Case single = LoadCaseFromString(CaseYaml(false), "single.yaml");
  ASSERT_EQ(pair.ComponentNames().size(), 4u);  // left.blade1, left.blade2, right.blade1, ...
  Simulation both(pair.mesh, Motion(pair.motion_options), pair.simulation_options);
  Simulation alone(single.mesh, Motion(single.motion_options), single.simulation_options);
  double worst = 0.0, thrust_pair = 0.0, thrust_alone = 0.0;
  for (int i = 0; i < pair.simulation_options.steps; ++i) {
    const StepResult r = both.Step(), s = alone.Step();
    ASSERT_TRUE(r.ok) << r.message;
    ASSERT_TRUE(s.ok) << s.message;
    double scale = 0.0;
    for (const Coefficients& c : r.components) scale = std::max(scale, c.force_body.norm());
    for (int b = 0; b < 2; ++b) {
      const Vec3& left = r.components[b].force_body;
      const Vec3& right = r.components[2 + b].force_body;
      const Vec3 mirrored(right.x(), -right.y(), right.z());
      worst = std::max(worst, (left - mirrored).norm() / scale);
    }
    thrust_pair = r.components[0].force_body.z() + r.components[1].force_body.z();
    thrust_alone = s.components[0].force_body.z() + s.components[1].force_body.z();
  }
  std::printf("side by side: largest mirror difference of a blade's force %.2e of the largest; "
              "left rotor's thrust after a revolution %+.2f %% of the isolated rotor's\n",
              worst, 100.0 * (thrust_pair / thrust_alone - 1.0));
  EXPECT_LT(worst, 1e-9);  // the issue asks 1e-8 of blade symmetry
  // Measured +2.1 % (mirror difference 1.3e-11): the neighbour 3 m away adds upwash outside its
  // own wake and changes the inflow, far more than round-off.
  EXPECT_GT(std::abs(thrust_pair / thrust_alone - 1.0), 1e-4);
}

}  // namespace
}  // namespace upanel

// The gallery's canard-wing-body aircraft (gallery/04_aircraft_impulsive_start/case.yaml, Figs.
// 4-5) on a coarser mesh: one watertight surface of three components; every step the component
// loads sum to the total (to 1e-12) and the symmetric aircraft at beta = 0 has no side force,
// roll or yaw (below 1e-10); its inlet and exhaust balance to round-off.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "solver/case_io/case_file.h"
#include "solver/geometry/mesh_check.h"
#include "solver/simulation/simulation.h"

namespace upanel {
namespace {

const std::string kAircraft =
    std::string(UPANEL_TEST_DATA_DIR) + "/../../gallery/04_aircraft_impulsive_start/case.yaml";

TEST(Aircraft, ComponentLoadsSumToTheTotalAndTheSymmetricAircraftHasNoLateralLoads) {
  const Case c = LoadCase(kAircraft, {"simulation.steps=12", "geometry.0.fuselage.axial_panels=12",
                                      "geometry.0.fuselage.circumferential_panels=16",
                                      "geometry.1.wing.chordwise_panels=6",
                                      "geometry.2.wing.chordwise_panels=6",
                                      "geometry.2.wing.spanwise_panels=6"});
  ASSERT_EQ(c.mesh.components.size(), 3u);
  ASSERT_EQ(ClosedSurfaces(c.mesh).size(), 1u);
  ASSERT_EQ(c.transpiration_patches.size(), 2u);
  EXPECT_TRUE(c.TranspirationCloses());
  // The nose face and the base are the same 16-gon scaled by sqrt(1 / 0.55): exact to round-off.
  EXPECT_LT(std::abs(c.NetTranspirationFlow()) / -c.transpiration_patches[0].flow, 1e-12);

  Simulation sim(c.mesh, Motion(c.motion_options), c.simulation_options);
  for (int i = 0; i < c.simulation.steps; ++i) {
    const StepResult r = sim.Step();
    ASSERT_TRUE(r.ok) << r.message;
    Coefficients sum;
    for (const Coefficients& k : r.components) {
      sum.CL += k.CL;
      sum.CD += k.CD;
      sum.Cm += k.Cm;
    }
    EXPECT_NEAR(sum.CL, r.total.CL, 1e-12) << "step " << i + 1;
    EXPECT_NEAR(sum.CD, r.total.CD, 1e-12) << "step " << i + 1;
    EXPECT_NEAR(sum.Cm, r.total.Cm, 1e-12) << "step " << i + 1;
    EXPECT_LT(std::abs(r.total.CY), 1e-10) << "step " << i + 1;
    EXPECT_LT(std::abs(r.total.Cl), 1e-10) << "step " << i + 1;
    EXPECT_LT(std::abs(r.total.Cn), 1e-10) << "step " << i + 1;
    // Every component lifts at 10 deg (the fuselage by carry-over).
    for (const Coefficients& k : r.components) EXPECT_GT(k.CL, 0.0) << "step " << i + 1;
  }
}

}  // namespace
}  // namespace upanel

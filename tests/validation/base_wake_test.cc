// A body of revolution whose flat base sheds (fuselage base: {shape: flat, shed: true}): the
// wake tube from the rim bounds the region behind the base, which is open through the base and
// moves with the body across its axis (SheddingLine::open_base, solver/geometry/mesh.h).
//
// Reference: slender-body theory (Munk 1924; R. T. Jones, NACA Report 835, 1946): a body whose
// cross-section grows from a point to the area S_b at its base carries the normal force
// CN = 2 alpha S_b / S_ref in the small-angle limit (sin 2 alpha with the cross flow V sin alpha
// and the axial V cos alpha), all of it where the area grows; a closed body in steady potential
// flow carries none. Here a pointed nose of three diameters on a cylinder of seven, frozen wake
// (the linear problem), S_ref = S_b. Measured (CN = CZ_body after 40 steps, 8 body lengths of
// wake): 0.1642 / 0.1592 / 0.1567 on 20 x 16 / 30 x 24 / 48 x 32 panels (axial x round) at 5 deg,
// -5.4 / -8.3 / -9.7 % on sin 10 deg = 0.1736; with noses of 1.5 and 6 diameters on 40 x 32, CL
// 0.1571 and 0.1587, so the deficit is not the nose's bluntness. Asserted: 12 % at 30 x 24 and 48
// x 32, the closed base's CN far below (0.052 there: the discrete body's sharp rim), the open base
// linear in the incidence (10 deg against 5 deg: 1.9913 for sin 20 / sin 10 = 1.9696, within 3 %),
// and no side force, roll or yaw at zero sideslip (1e-10).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "solver/case_io/case_file.h"
#include "solver/simulation/simulation.h"

namespace upanel {
namespace {

// A pointed nose (3 m) ahead of `sections` (a YAML list), flat base, 5 deg unless told; S_ref
// `area` [m^2].
std::string ShapedCase(const std::string& sections, double area, double alpha_deg, bool shed,
                       int axial, int round) {
  char text[1024];
  std::snprintf(text, sizeof text, R"(
name: pointed_body
geometry:
  - fuselage:
      name: body
      sections: %s
      nose: {shape: pointed, length: 3.0}
      base: {shape: flat, shed: %s}
      axial_panels: %d
      circumferential_panels: %d
motion: {speed: 10, alpha_deg: %.17g}
reference: {area: %.17g, chord: 1.0, span: 1.0, point: [0, 0, 0]}
simulation: {steps: 40, time_step: 0.02, wake: {rollup: false}}
)",
                sections.c_str(), shed ? "true" : "false", axial, round, alpha_deg, area);
  return text;
}

// The cylinder of diameter 1 m from x = 3 to 10 m; S_ref = the base area.
std::string BodyCase(double alpha_deg, bool shed, int axial = 30, int round = 24) {
  return ShapedCase("[{x: 3.0, width: 1.0, height: 1.0}, {x: 10.0, width: 1.0, height: 1.0}]",
                    0.25 * kPi, alpha_deg, shed, axial, round);
}

StepResult RunBody(const std::string& text) {
  const Case c = LoadCaseFromString(text, "pointed_cylinder.yaml");
  Simulation sim(c.mesh, Motion(c.motion_options), c.simulation_options);
  StepResult last;
  for (int s = 0; s < c.simulation_options.steps; ++s) {
    last = sim.Step();
    EXPECT_TRUE(last.ok) << last.message;
    if (!last.ok) break;
  }
  return last;
}

TEST(BaseWake, AShedBaseCarriesTheSlenderBodyNormalForce) {
  const double alpha = 5.0 * kPi / 180.0;
  const StepResult open = RunBody(BodyCase(5.0, true));
  const StepResult closed = RunBody(BodyCase(5.0, false));
  const StepResult ten = RunBody(BodyCase(10.0, true));
  const double cn = open.total.force_body.z(), cn_closed = closed.total.force_body.z();
  const double cn_ten = ten.total.force_body.z();
  const double theory = std::sin(2.0 * alpha);
  std::printf("pointed cylinder, base wake: CN %.4f at 5 deg (%+.1f %% on slender-body theory "
              "%.4f), closed base %.4f; at 10 deg %.4f (ratio %.4f, theory %.4f); CX %.4f\n",
              cn, 100.0 * (cn / theory - 1.0), theory, cn_closed, cn_ten, cn_ten / cn,
              std::sin(4.0 * alpha) / theory, open.total.force_body.x());
  EXPECT_NEAR(cn, theory, 0.12 * theory);
  EXPECT_LT(std::abs(cn_closed), 0.4 * theory);
  EXPECT_NEAR(cn_ten / cn, std::sin(4.0 * alpha) / theory, 0.03 * std::sin(4.0 * alpha) / theory);
  for (const StepResult* r : {&open, &ten}) {
    EXPECT_LT(std::abs(r->total.force_body.y()), 1e-10);
    EXPECT_LT(std::abs(r->total.Cl), 1e-10);
    EXPECT_LT(std::abs(r->total.Cn), 1e-10);
  }
}

TEST(BaseWake, TheNormalForceConvergesWithTheMesh) {
  // Finer meshes move it away from the theory, towards about -10 % (header); each halving of the
  // panel size changes it less.
  const double theory = std::sin(10.0 * kPi / 180.0);
  const double coarse = RunBody(BodyCase(5.0, true, 20, 16)).total.force_body.z();
  const double middle = RunBody(BodyCase(5.0, true, 30, 24)).total.force_body.z();
  const double fine = RunBody(BodyCase(5.0, true, 48, 32)).total.force_body.z();
  std::printf("base wake CN on 20x16 / 30x24 / 48x32: %.4f %.4f %.4f (theory %.4f)\n", coarse,
              middle, fine, theory);
  EXPECT_GT(coarse, middle);
  EXPECT_GT(middle, fine);
  EXPECT_LT(std::abs(fine - middle), std::abs(middle - coarse));
  EXPECT_NEAR(fine, theory, 0.12 * theory);
}

TEST(BaseWake, TheNormalForceFollowsTheBaseAreaAndTheCrossFlowSpan) {
  // Two bodies the model was not tuned on. Slender-body theory's normal force is the base
  // section's cross-flow apparent mass, rho pi a^2 per unit length for a semi-axis a across the
  // cross flow: (1) a boat-tail narrowing the 1 m cylinder to 0.7 m over its last 2 m, on the
  // largest section's area: CN = sin 2 alpha x 0.49; (2) an elliptic section 1.2 m wide and 0.8
  // m high, on its own area: CN = sin 2 alpha x 0.6 / 0.4. Measured -1.4 % and -6.2 % (36 x 24).
  const double sbt = std::sin(10.0 * kPi / 180.0);
  const double boat = RunBody(ShapedCase("[{x: 3.0, width: 1.0, height: 1.0}, {x: 8.0, width: 1.0, "
                                         "height: 1.0}, {x: 10.0, width: 0.7, height: 0.7}]",
                                         0.25 * kPi, 5.0, true, 36, 24))
                          .total.force_body.z();
  const double ellipse = RunBody(ShapedCase("[{x: 3.0, width: 1.2, height: 0.8}, {x: 10.0, width: "
                                            "1.2, height: 0.8}]",
                                            kPi * 0.6 * 0.4, 5.0, true, 36, 24))
                             .total.force_body.z();
  std::printf("base wake CN: boat-tail %.4f (theory %.4f), elliptic section %.4f (theory %.4f)\n",
              boat, 0.49 * sbt, ellipse, 1.5 * sbt);
  EXPECT_NEAR(boat, 0.49 * sbt, 0.12 * 0.49 * sbt);
  EXPECT_NEAR(ellipse, 1.5 * sbt, 0.12 * 1.5 * sbt);
}

}  // namespace
}  // namespace upanel

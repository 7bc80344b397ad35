// Wing-body junction in a run (tests/data/cases/wing_body.yaml against the gross wing alone,
// wing_body_wing_alone.yaml): the joined case runs smoothly (its wake's root edges follow the
// fuselage), the component loads sum to the total and the symmetric aircraft has no side force,
// roll or yaw, the fuselage carries lift, and the wing's, the body's and the total lift against the
// wing alone.
//
// Reference for the last: the classical carry-over of a mid wing on a circular body (Pitts, Nielsen
// and Kaattari, NACA Report 1307, 1957: slender-body K_W(B) and K_B(W) for r/s = 1/6, with K_W(B) +
// K_B(W) = (1 - t^2 + t^4) / (1 - t)^2 from the apparent mass of a circle with wings, pi rho (s^2 -
// r^2 + r^4 / s^2)), applied as DATCOM does to the exposed wing (its lift slope from Helmbold's 2
// pi A / (2 + sqrt(A^2 + 4)), A 5 exposed against 6 gross, and its area 5/6 of the gross): the wing
// in the body's presence 0.887 of the gross wing alone, the body
// 0.210, the total 1.097. Measured (V t / c = 7.5, both runs alike): 0.876 (-1.2 %), 0.189
// (-10 %), 1.064 (-3.0 %). Held to 3 %, 15 % and 5 %.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "solver/case_io/case_file.h"
#include "solver/simulation/simulation.h"

namespace upanel {
namespace {

const std::string kCases = std::string(UPANEL_TEST_DATA_DIR) + "/cases/";

// The classical carry-over of a mid wing of span b and unit chord on a body of diameter d (see
// the top), as fractions of the gross wing's lift: the wing in the body's presence and the body.
struct CarryOver {
  double wing = 0.0, body = 0.0;
};

CarryOver PittsNielsenKaattari(double span, double diameter) {
  const double t = diameter / span;  // r / s
  const double k_wb = (2.0 / kPi) *
                      ((1.0 + std::pow(t, 4)) * (0.5 * std::atan(0.5 * (1.0 / t - t)) + kPi / 4.0) -
                       t * t * ((1.0 / t - t) + 2.0 * std::atan(t))) /
                      ((1.0 - t) * (1.0 - t));
  const double k_sum = (1.0 - t * t + std::pow(t, 4)) / ((1.0 - t) * (1.0 - t));
  auto helmbold = [](double a) { return 2.0 * kPi * a / (2.0 + std::sqrt(a * a + 4.0)); };
  // The exposed wing: aspect ratio and area fraction (b - d) / b of the gross one.
  const double exposed = helmbold(span - diameter) / helmbold(span) * (span - diameter) / span;
  return {k_wb * exposed, (k_sum - k_wb) * exposed};
}

// The largest |CL[k+1] - 2 CL[k] + CL[k-1]| over the last `steps` steps, over the final CL.
double SecondDifference(const std::vector<double>& cl, size_t steps) {
  double worst = 0.0;
  for (size_t k = cl.size() - steps; k + 1 < cl.size(); ++k) {
    worst = std::max(worst, std::abs(cl[k + 1] - 2.0 * cl[k] + cl[k - 1]));
  }
  return worst / cl.back();
}

TEST(WingBody, JoinedWingRunsSymmetricallyAndTheBodyCarriesLift) {
  const Case wb = LoadCase(kCases + "wing_body.yaml");
  ASSERT_EQ(wb.mesh.components.size(), 2u);
  EXPECT_EQ(wb.mesh.components[0].name, "fuselage");
  EXPECT_EQ(wb.mesh.components[1].name, "wing");
  Simulation sim(wb.mesh, Motion(wb.motion_options), wb.simulation_options);
  std::vector<double> cl;
  StepResult last;
  for (int i = 0; i < wb.simulation.steps; ++i) {
    last = sim.Step();
    ASSERT_TRUE(last.ok) << last.message;
    cl.push_back(last.total.CL);
    double sum = 0.0;
    for (const Coefficients& c : last.components) sum += c.CL;
    EXPECT_NEAR(sum, last.total.CL, 1e-12) << "step " << i + 1;
    EXPECT_LT(std::abs(last.total.CY), 1e-10) << "step " << i + 1;
    EXPECT_LT(std::abs(last.total.Cl), 1e-10) << "step " << i + 1;
    EXPECT_LT(std::abs(last.total.Cn), 1e-10) << "step " << i + 1;
  }
  // Smooth: over the last 20 steps (2.5 chords) CL's step-to-step second difference stays below
  // 0.1 % of CL (9.4e-5 measured, as the wake's far end recedes and CL still rises by 0.1 % a
  // step); a free root edge grazing the fuselage made CL jump by 50 % from step to step, and free
  // edges crossing behind the pointed tail see-saw it by 2 % (a second difference of 2e-2).
  const double worst = SecondDifference(cl, 20);
  EXPECT_LT(worst, 1e-3);
  std::printf("largest second difference of CL over the last 20 steps: %.2e of CL\n", worst);
  const double fuselage_cl = last.components[0].CL;
  EXPECT_GT(fuselage_cl, 0.0);

  const Case alone = LoadCase(kCases + "wing_body_wing_alone.yaml");
  Simulation wing(alone.mesh, Motion(alone.motion_options), alone.simulation_options);
  StepResult w;
  for (int i = 0; i < alone.simulation.steps; ++i) {
    w = wing.Step();
    ASSERT_TRUE(w.ok) << w.message;
  }
  const CarryOver ref = PittsNielsenKaattari(6.0, 1.0);
  const double wing_ref = ref.wing, body_ref = ref.body;
  const double wing_ratio = last.components[1].CL / w.total.CL;
  const double body_ratio = fuselage_cl / w.total.CL;
  const double ratio = last.total.CL / w.total.CL;
  std::printf(
      "wing-body CL %.4f (wing %.4f, fuselage %.4f), wing alone %.4f: ratios %.4f (ref %.4f), %.4f "
      "(ref %.4f), total %.4f (ref %.4f)\n",
      last.total.CL, last.components[1].CL, fuselage_cl, w.total.CL, wing_ratio, wing_ref,
      body_ratio, body_ref, ratio, wing_ref + body_ref);
  EXPECT_NEAR(wing_ratio / wing_ref, 1.0, 0.03);
  EXPECT_NEAR(body_ratio / body_ref, 1.0, 0.15);
  EXPECT_NEAR(ratio / (wing_ref + body_ref), 1.0, 0.05);
}

// Not the case the junction was developed on: an AR 8 wing on a body of d/b = 0.15, the wing on
// 12 x 12 panels a half and the body 24 round, 80 steps. Measured: wing 0.905 of the gross wing
// (reference 0.911, -0.6 %), body 0.174 (0.192, -9.2 %), total 1.079 (1.103, -2.1 %); the last 20
// steps' second difference 4.8e-4 of CL (0.19 before the joined root edge was held on its line
// behind the pointed tail, when the fuselage's CL see-sawed from step to step).
TEST(WingBody, AnotherAspectRatioAndAFinerMeshRunSmoothlyToTheCarryOver) {
  const Case wb = LoadCase(kCases + "wing_body.yaml",
                           {"simulation.steps=80", "geometry.1.wing.span=8",
                            "geometry.0.fuselage.sections=[{x: 0, width: 1.2, height: 1.2}, {x: 4, "
                            "width: 1.2, height: 1.2}]",
                            "geometry.1.wing.chordwise_panels=12",
                            "geometry.1.wing.spanwise_panels=12",
                            "geometry.0.fuselage.circumferential_panels=24", "reference.area=8",
                            "reference.span=8"});
  const Case alone = LoadCase(kCases + "wing_body_wing_alone.yaml",
                              {"simulation.steps=80", "geometry.0.wing.span=8",
                               "geometry.0.wing.chordwise_panels=12",
                               "geometry.0.wing.spanwise_panels=12", "reference.area=8",
                               "reference.span=8"});
  Simulation sim(wb.mesh, Motion(wb.motion_options), wb.simulation_options);
  Simulation wing(alone.mesh, Motion(alone.motion_options), alone.simulation_options);
  std::vector<double> cl;
  StepResult last, w;
  for (int i = 0; i < wb.simulation.steps; ++i) {
    last = sim.Step();
    w = wing.Step();
    ASSERT_TRUE(last.ok && w.ok) << last.message << w.message;
    cl.push_back(last.total.CL);
  }
  const double worst = SecondDifference(cl, 20);
  const CarryOver ref = PittsNielsenKaattari(8.0, 1.2);
  const double wing_ratio = last.components[1].CL / w.total.CL;
  const double body_ratio = last.components[0].CL / w.total.CL;
  std::printf("AR 8, d/b 0.15: wing %.4f (ref %.4f), body %.4f (ref %.4f), total %.4f (ref %.4f); "
              "second difference %.2e of CL\n",
              wing_ratio, ref.wing, body_ratio, ref.body, wing_ratio + body_ratio,
              ref.wing + ref.body, worst);
  EXPECT_LT(worst, 1e-3);
  EXPECT_NEAR(wing_ratio / ref.wing, 1.0, 0.03);
  EXPECT_NEAR(body_ratio / ref.body, 1.0, 0.15);
  EXPECT_NEAR((wing_ratio + body_ratio) / (ref.wing + ref.body), 1.0, 0.05);
}

}  // namespace
}  // namespace upanel

// Sphere in uniform flow: the panel method's Cp against the exact potential-flow solution
// Cp = 1 - 9/4 sin^2(theta) (theta from the upstream axis), and its convergence with refinement.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/geometry/body_of_revolution.h"
#include "solver/simulation/simulation.h"

namespace upanel {
namespace {

// Max |Cp - exact| over all panels of a sphere meshed n_axial x n_circ, in steady flow.
double SphereMaxCpError(int n_axial, int n_circ) {
  Mesh mesh = BodyOfRevolution::Sphere(1.0, n_axial, n_circ);
  MotionOptions mo;
  mo.speed = 10.0;  // flies along -x: the onset flow is +x in the body frame
  SimulationOptions so;
  so.time_step = 0.01;
  so.steps = 3;  // constant speed from t = 0+: the BDF2 dmu/dt vanishes from step 3 on
  Simulation sim(std::move(mesh), Motion(mo), so);
  sim.Run();
  double err = 0.0;
  for (int i = 0; i < sim.mesh().PanelCount(); ++i) {
    const Vec3 c = sim.panels_body()[i].centroid.normalized();
    const double sin2 = 1.0 - c.x() * c.x();
    err = std::max(err, std::abs(sim.cp()[i] - (1.0 - 2.25 * sin2)));
  }
  return err;
}

TEST(SphereValidation, CpWithinTwoPercentAtDefaultMeshAndConverges) {
  const BodyOfRevolutionOptions defaults;
  const int n = defaults.axial_intervals, m = defaults.circumferential_intervals;
  const double coarse = SphereMaxCpError(n, m);
  const double fine = SphereMaxCpError(2 * n, 2 * m);
  const double order = std::log2(coarse / fine);
  RecordProperty("max_cp_error_default", std::to_string(coarse));
  RecordProperty("max_cp_error_fine", std::to_string(fine));
  RecordProperty("observed_order", std::to_string(order));
  std::printf("sphere %dx%d: max |dCp| %.4f; %dx%d: %.4f; observed order %.2f\n", n, m, coarse,
              2 * n, 2 * m, fine, order);
  EXPECT_LT(coarse, 0.02);  // the bound: 2 % of the dynamic pressure
  EXPECT_GE(order, 0.8);
}

}  // namespace
}  // namespace upanel

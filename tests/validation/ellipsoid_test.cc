// Prolate spheroid (a:b = 10:1) at 10 deg incidence: the panel method's surface Cp against the
// exact potential flow (Lamb, Hydrodynamics, 6th ed., art. 114-115). For an ellipsoid the surface
// velocity of a uniform stream U is the tangential part of ((1 + k1) U_x, (1 + k2) U_y,
// (1 + k2) U_z), k1 = alpha0 / (2 - alpha0), k2 = beta0 / (2 - beta0) with, for eccentricity e,
//   alpha0 = 2 (1 - e^2) / e^3 (atanh(e) - e),  beta0 = 1 / e^2 - (1 - e^2) / e^3 atanh(e),
// so Cp = 1 - |v|^2 / U^2 at every surface point. This checks the surface-velocity scheme on a
// curved, stretched mesh where the exact answer is known everywhere (issue 7).
#include <gtest/gtest.h>

#include <cmath>

#include "solver/geometry/body_of_revolution.h"
#include "solver/simulation/simulation.h"

namespace upanel {
namespace {

constexpr double kDeg = kPi / 180.0;

// Max |Cp - exact| over the panels with |x| < 0.95 a, for an n x n mesh.
double MaxCpError(int n) {
  const double a = 1.0, b = 0.1, alpha = 10.0 * kDeg;
  MotionOptions mo;
  mo.speed = 1.0;
  mo.alpha = alpha;
  SimulationOptions so;
  so.steps = 1;
  Simulation sim(BodyOfRevolution::Ellipsoid(a, b, n, n), Motion(mo), so);
  const StepResult r = sim.SolveSteady();
  const double e = std::sqrt(1.0 - b * b / (a * a));
  const double alpha0 = 2.0 * (1.0 - e * e) / (e * e * e) * (std::atanh(e) - e);
  const double beta0 = 1.0 / (e * e) - (1.0 - e * e) / (e * e * e) * std::atanh(e);
  const double k1 = alpha0 / (2.0 - alpha0), k2 = beta0 / (2.0 - beta0);
  const Vec3 onset = r.state.OnsetVelocity(Vec3::Zero());  // uniform: a pure translation
  const Vec3 scaled(onset.x() * (1.0 + k1), onset.y() * (1.0 + k2), onset.z() * (1.0 + k2));
  double err = 0.0;
  for (int i = 0; i < sim.mesh().PanelCount(); ++i) {
    const Panel& p = sim.panels_body()[i];
    if (std::abs(p.centroid.x()) >= 0.95 * a) continue;
    // The exact surface normal at the point of the spheroid nearest the centroid's direction.
    const Vec3& x = p.centroid;
    Vec3 n(x.x() / (a * a), x.y() / (b * b), x.z() / (b * b));
    n.normalize();
    const Vec3 v = scaled - scaled.dot(n) * n;
    const double cp_exact = 1.0 - v.squaredNorm() / onset.squaredNorm();
    err = std::max(err, std::abs(sim.cp()[i] - cp_exact));
  }
  return err;
}

TEST(ProlateSpheroidValidation, CpWithinTwoPercentAt24x24AndFallsWithRefinement) {
  const double e24 = MaxCpError(24), e48 = MaxCpError(48);
  std::printf("prolate spheroid 10:1, alpha 10 deg: max |dCp| (|x| < 0.95 a) 24x24 %.4f, "
              "48x48 %.4f\n", e24, e48);
  EXPECT_LT(e24, 0.02);  // 2 % of the dynamic pressure (issue 7)
  EXPECT_LT(e48, 0.7 * e24);
}

}  // namespace
}  // namespace upanel

// A rotor in forward flight (tests/data/cases/rotor_forward_flight.yaml: thin two-bladed rotor,
// the hub flying at advance ratio mu with the disk tilted 4 deg nose down), at mu = 0.1, 0.2 and
// 0.3: three revolutions run without a non-physical stop (the rotor issue's check of the moving-
// rotor path: each blade on its own frame on top of the body's flight), and the thrust settles
// into the two-per-revolution periodicity of two blades: over the third revolution its two
// halves agree. Measured (wake cores growing at 0.003 m^2/s; with constant cores mu 0.1 and 0.2
// stop after about two revolutions, a node of the tangled sheet flung): the mean CT of the third
// revolution 0.00656, 0.00748, 0.00795, its change from the second -5.0 %, -1.0 %, +0.3 %; the
// largest difference between a step of the third revolution and the same azimuth half a turn
// later 10.7 %, 9.3 %, 6.3 % of that mean (the newest row on Gauss-Legendre points; with the
// earlier sub-rows 0.00654, 0.00763, 0.00796, -6.0, +0.0, +0.7 % and 13.8, 8.8, 0.9 %). Asserted: 10 % for the change and, at mu 0.2 and 0.3,
// for the periodicity; at mu 0.1 the wake still passes close under the disk after three
// revolutions and the loading is not periodic yet, so 25 % there.
//
// Thick blades (closed NACA 0012, Dirichlet rows): each blade cuts the sheets left in the disk
// plane, its own included, and while every wake row acted on them by its potential the runs
// stopped at steps 61, 45 and 26 (mu 0.1, 0.2, 0.3: a root strip's shed doublet of -68 against
// the blade's 2). With the older rows felt by velocity (WakeOptions::potential_rows,
// own_potential_chords) they run three revolutions: CT over the third 0.00666, 0.00770,
// 0.00813, against the thin blades' 0.00656, 0.00748, 0.00795 (+1.5, +3.1, +2.3 %). Reference:
// thin-aerofoil theory, in which a symmetric section's thickness leaves its lift unchanged to
// first order; the 12 % section's panel lift-curve slope is a few per cent above the sheet's.
// Asserted: three revolutions without a stop, and CT within 6 % of the thin blades'.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "solver/case_io/case_file.h"
#include "solver/simulation/simulation.h"

namespace upanel {
namespace {

constexpr int kStepsPerRevolution = 36;

// Mean CT over the third revolution of rotor_forward_flight.yaml at advance ratio mu, with
// `sets`; NaN (and a failure) when the run stops.
double ThirdRevolutionCt(double mu, std::vector<std::string> sets) {
  const double tip_speed = 1250.0 * 2.0 * kPi / 60.0 * 1.143;
  sets.push_back("motion.speed=" + std::to_string(mu * tip_speed));
  const Case c = LoadCase(std::string(UPANEL_TEST_DATA_DIR) + "/cases/rotor_forward_flight.yaml", sets);
  Simulation sim(c.mesh, Motion(c.motion_options), c.simulation_options);
  double third = 0.0;
  for (int i = 0; i < 3 * kStepsPerRevolution; ++i) {
    const StepResult r = sim.Step();
    if (!r.ok) {
      ADD_FAILURE() << r.message;
      return std::nan("");
    }
    if (i >= 2 * kStepsPerRevolution) third += 0.5 * r.total.force_body.z() / kStepsPerRevolution;
  }
  return third;
}

TEST(RotorForwardFlight, ThickBladesRunThreeRevolutionsAndCarryTheThinBladesThrust) {
  const std::vector<std::string> thick = {"geometry.0.rotor.airfoil=naca0012",
                                          "geometry.0.rotor.thin=false"};
  for (double mu : {0.1, 0.2, 0.3}) {
    SCOPED_TRACE("advance ratio " + std::to_string(mu));
    const double ct_thick = ThirdRevolutionCt(mu, thick);
    const double ct_thin = ThirdRevolutionCt(mu, {});
    std::printf("mu %.1f: CT over the third revolution, thick blades %.5f, thin %.5f (%+.1f %%)\n",
                mu, ct_thick, ct_thin, 100.0 * (ct_thick / ct_thin - 1.0));
    EXPECT_NEAR(ct_thick, ct_thin, 0.06 * ct_thin);
  }
}

TEST(RotorForwardFlight, ThreeRevolutionsRunAtAdvanceRatiosFromOneToThreeTenths) {
  const double tip_speed = 1250.0 * 2.0 * kPi / 60.0 * 1.143;
  for (double mu : {0.1, 0.2, 0.3}) {
    SCOPED_TRACE("advance ratio " + std::to_string(mu));
    const Case c = LoadCase(std::string(UPANEL_TEST_DATA_DIR) + "/cases/rotor_forward_flight.yaml",
                            {"motion.speed=" + std::to_string(mu * tip_speed)});
    Simulation sim(c.mesh, Motion(c.motion_options), c.simulation_options);
    std::vector<double> ct;
    for (int i = 0; i < sim.options().steps; ++i) {
      const StepResult r = sim.Step();
      ASSERT_TRUE(r.ok) << r.message;
      ct.push_back(0.5 * r.total.force_body.z());  // CZ / 2 on pi R^2 and Omega R
    }
    ASSERT_EQ(ct.size(), 3u * kStepsPerRevolution);
    double third = 0.0, second = 0.0, periodic = 0.0;
    for (int k = 0; k < kStepsPerRevolution; ++k) {
      third += ct[2 * kStepsPerRevolution + k] / kStepsPerRevolution;
      second += ct[kStepsPerRevolution + k] / kStepsPerRevolution;
    }
    for (int k = 0; k < kStepsPerRevolution / 2; ++k) {
      const int i = 2 * kStepsPerRevolution + k;
      periodic = std::max(periodic, std::abs(ct[i + kStepsPerRevolution / 2] - ct[i]));
    }
    std::printf("mu %.1f: CT %.5f over the third revolution (%+.1f %% from the second); "
                "half-turn periodicity within %.1f %% of it\n",
                mu, third, 100.0 * (third / second - 1.0), 100.0 * periodic / third);
    EXPECT_GT(third, 0.0);
    EXPECT_NEAR(third, second, 0.1 * second);
    EXPECT_LT(periodic, (mu < 0.15 ? 0.25 : 0.1) * third);
  }
}

}  // namespace
}  // namespace upanel

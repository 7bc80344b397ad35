// Kinematics: rotation order, angular velocity from Euler rates, pivots, and tabulated motion.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <Eigen/Geometry>

#include "solver/kinematics/motion.h"

namespace upanel {
namespace {

constexpr double kDeg = kPi / 180.0;

TEST(Motion, PositivePitchIsNoseUpAndRaisesIncidence) {
  const Mat3 r = EulerToMatrix(Vec3(0, 10 * kDeg, 0));
  // The aft axis turns down: the nose (at -x) goes up.
  EXPECT_LT((r * Vec3::UnitX()).z(), 0.0);
  MotionOptions o;
  o.speed = 10.0;
  o.pitch_mean = 4.0 * kDeg;
  const MotionState s = Motion(o).At(0.3);
  const Vec3 wind = s.OnsetVelocity(Vec3::Zero());
  EXPECT_NEAR(std::atan2(wind.z(), wind.x()), 4.0 * kDeg, 1e-14);
}

TEST(Motion, BodyRatesMatchTheDerivativeOfTheRotation) {
  // Omega_body^x = R^T dR/dt, checked by central differences on a combined motion.
  MotionOptions o;
  o.rotation_rates = Vec3(0.3, -0.2, 1.1);
  o.initial_euler = Vec3(0.2, 0.4, -0.3);
  o.pitch_amplitude = 0.2;
  o.pitch_omega = 3.0;
  const Motion m(o);
  const double t = 0.7, h = 1e-6;
  const Mat3 dr = (m.At(t + h).body_to_inertial - m.At(t - h).body_to_inertial) / (2 * h);
  const Mat3 w = m.At(t).body_to_inertial.transpose() * dr;
  const Vec3 omega(w(2, 1), w(0, 2), w(1, 0));
  EXPECT_LT((omega - m.At(t).omega_body).norm(), 1e-8);
}

TEST(Motion, ConingAboutTheWindKeepsAlphaAndTurnsTheBodyAboutTheFlightPath) {
  MotionOptions o;
  o.speed = 2.0;
  o.alpha = 0.35;
  o.pivot_body = Vec3(0.6, 0, 0);
  o.coning_rate = 0.8;
  o.coning_axis = MotionOptions::ConingAxis::kWind;
  const Motion m(o);
  const Vec3 d(std::cos(o.alpha), 0.0, std::sin(o.alpha));  // the wind, body and inertial
  for (double t : {0.0, 0.9, 3.7, 8.0}) {  // beyond half a turn too
    const MotionState s = m.At(t);
    // The attitude is the turn about d; the rate, in body axes, is along d.
    const Mat3 expected = Eigen::AngleAxisd(o.coning_rate * t, d).toRotationMatrix();
    EXPECT_LT((s.body_to_inertial - expected).norm(), 1e-12) << t;
    EXPECT_LT((s.omega_body - o.coning_rate * d).norm(), 1e-12) << t;
    // The pivot stays on the flight path; the wind it sees keeps alpha and no sideslip.
    EXPECT_LT((s.ToInertial(o.pivot_body) - (o.pivot_body - o.speed * t * d)).norm(), 1e-12) << t;
    EXPECT_LT((s.OnsetVelocity(o.pivot_body) - o.speed * d).norm(), 1e-12) << t;
  }
  // The Euler rates reported go with the body rate (central differences of the attitude).
  const double t = 2.3, h = 1e-6;
  const Mat3 dr = (m.At(t + h).body_to_inertial - m.At(t - h).body_to_inertial) / (2 * h);
  const Mat3 w = m.At(t).body_to_inertial.transpose() * dr;
  EXPECT_LT((Vec3(w(2, 1), w(0, 2), w(1, 0)) - m.At(t).omega_body).norm(), 1e-8);
}

TEST(Motion, PitchAboutAPivotKeepsThePivotOnTheFlightPath) {
  MotionOptions o;
  o.speed = 5.0;
  o.pivot_body = Vec3(0.25, 0, 0);
  o.pitch_amplitude = 0.3;
  o.pitch_omega = 2.0;
  const Motion m(o);
  for (double t : {0.0, 0.4, 1.3}) {
    const MotionState s = m.At(t);
    EXPECT_LT((s.ToInertial(o.pivot_body) - (o.pivot_body + Vec3(-5.0 * t, 0, 0))).norm(), 1e-13);
    // The pivot's onset velocity is the flight speed only; the body velocity there is -onset.
    EXPECT_LT((s.OnsetVelocity(o.pivot_body) - s.body_to_inertial.transpose() * Vec3(5, 0, 0)).norm(),
              1e-12);
  }
}

TEST(Motion, HeaveVelocityIsTheDerivativeOfThePath) {
  MotionOptions o;
  o.speed = 10.0;
  o.heave_amplitude = 0.1;
  o.heave_omega = 10.0;
  const Motion m(o);
  const double t = 0.37, h = 1e-6;
  const Vec3 v = (m.At(t + h).origin_inertial - m.At(t - h).origin_inertial) / (2 * h);
  EXPECT_LT((v - m.At(t).body_to_inertial * m.At(t).v0_body).norm(), 1e-7);
}

TEST(Motion, TableReproducesASmoothMotionAndItsRates) {
  const std::string path = (std::filesystem::temp_directory_path() / "upanel_motion_table.csv").string();
  {
    std::ofstream f(path);
    f << "# heave and pitch, sampled\ntime_s,x_m,y_m,z_m,phi_deg,theta_deg,psi_deg\n";
    for (int i = 0; i <= 200; ++i) {
      const double t = 0.01 * i;
      f << t << "," << -10 * t << ",0," << 0.1 * std::sin(3 * t) << ",0," << 5 * std::sin(2 * t)
        << ",0\n";
    }
  }
  MotionOptions o;
  o.table = MotionTable::FromCsv(path);
  const Motion m(o);
  const MotionState s = m.At(1.234);
  EXPECT_NEAR(s.origin_inertial.z(), 0.1 * std::sin(3 * 1.234), 1e-6);
  EXPECT_NEAR(s.euler.y(), 5 * kDeg * std::sin(2 * 1.234), 1e-6);
  EXPECT_NEAR(s.euler_rates.y(), 10 * kDeg * std::cos(2 * 1.234), 1e-4);
  EXPECT_NEAR((s.body_to_inertial * s.v0_body).x(), -10.0, 1e-6);
}

TEST(Motion, TableErrorsNameTheFileLineAndWhatWasExpected) {
  const std::string path = (std::filesystem::temp_directory_path() / "upanel_bad_table.csv").string();
  {
    std::ofstream f(path);
    f << "time_s,x_m,y_m,z_m,phi_deg,theta_deg,psi_deg\n0,0,0,0,0,0,0\n0.1,0,0,abc,0,0,0\n";
  }
  try {
    MotionTable::FromCsv(path);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), path + ":3: column 4: expected a number, got 'abc'");
  }
}

}  // namespace
}  // namespace upanel

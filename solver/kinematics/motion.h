// Motion: the prescribed motion of the body frame, G1(t) and G2(t) of Katz & Maskew Eqs. 1-2.
// Owned by Simulation, which asks for a MotionState at each time level; built from MotionOptions
// (case files) or by tests.
//
// Frames and angles:
// - Inertial frame (X, Y, Z) coincides with the body frame (x aft, y starboard, z up) at t = 0 when
//   the attitude is zero then. x_inertial = origin_inertial + R(phi, theta, psi) * x_body.
// - Rotation order (stated once, used everywhere): R = Rz(psi) * Ry(theta) * Rx(phi), i.e. yaw,
//   then pitch, then roll applied to the body (aerospace 3-2-1). With x aft and z up a positive
//   theta turns the aft axis down, i.e. nose up, and raises the incidence.
// - omega_body is the exact body-frame angular velocity from the Euler-angle rates
//   (p = phi' - psi' sin(theta), ...), which reduces to the paper's (phi', theta', psi') for small
//   angles.
// - Rotations act about a pivot fixed in the body (pivot_body); the pivot follows the path
//   pivot(t) = pivot_body + path(t), so origin(t) = pivot_body + path(t) - R(t) pivot_body.
// - Onset velocity of a body point r (Eq. 17): v_onset_body = -(v0_body + omega_body x r)
//   + R^T * freestream_inertial.
//
// Built-in laws, which add (a case may combine heave with pitch):
//   flight:   path' = -speed * (cos a cos b, sin b, sin a cos b)   (impulsive start at t = 0+)
//   heave:    path_Z += amplitude * sin(omega t + phase)          (inertial Z, positive up)
//   pitch:    theta = mean + amplitude * sin(omega t + phase)     about pivot_body
//   rotation: Euler angles advance at constant rates (a rotor spins with psi' = Omega about z)
//   coning:   phi' = rate: the body rolls about its x axis, the flight-path axis when alpha = 0
//   table:    path and attitude from a CSV file (cubic-spline interpolated, rates from the spline)
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include <unsupported/Eigen/Splines>

#include "solver/geometry/vec.h"

namespace upanel {

struct MotionState {
  double time = 0.0;
  Vec3 origin_inertial = Vec3::Zero();    // G1 [m]
  Vec3 euler = Vec3::Zero();              // G2 = (phi, theta, psi) [rad]
  Vec3 euler_rates = Vec3::Zero();        // [rad/s]
  Mat3 body_to_inertial = Mat3::Identity();
  Vec3 v0_body = Vec3::Zero();            // velocity of the body origin, body axes [m/s]
  Vec3 omega_body = Vec3::Zero();         // angular velocity, body axes [rad/s]
  Vec3 freestream_body = Vec3::Zero();    // wind of the inertial frame, in body axes [m/s]

  Vec3 OnsetVelocity(const Vec3& x_body) const {
    return -(v0_body + omega_body.cross(x_body)) + freestream_body;
  }
  Vec3 ToInertial(const Vec3& x_body) const { return origin_inertial + body_to_inertial * x_body; }
};

// A tabulated motion: time [s], path X Y Z [m], attitude phi theta psi [rad]. Rows sorted by time.
struct MotionTable {
  std::vector<double> time;
  std::vector<Vec3> path;
  std::vector<Vec3> euler;
  std::string source;                     // file name, for messages
  // Reads a CSV with header time_s,x_m,y_m,z_m,phi_deg,theta_deg,psi_deg ('#' lines are
  // comments). Throws std::runtime_error naming file:line and the expected content.
  static MotionTable FromCsv(const std::string& path);
  // The same for text already open (the fuzz harness, tests); `source` names it in messages.
  static MotionTable FromCsv(std::istream& in, const std::string& source);
};

struct MotionOptions {
  Vec3 pivot_body = Vec3::Zero();
  Vec3 freestream_inertial = Vec3::Zero();  // a wind through the inertial frame [m/s]
  // flight
  double speed = 0.0, alpha = 0.0, beta = 0.0;
  // heave
  double heave_amplitude = 0.0, heave_omega = 0.0, heave_phase = 0.0;
  // pitch
  double pitch_mean = 0.0, pitch_amplitude = 0.0, pitch_omega = 0.0, pitch_phase = 0.0;
  // rotation: constant Euler-angle rates (phi', theta', psi') [rad/s] and initial angles [rad]
  Vec3 rotation_rates = Vec3::Zero();
  Vec3 initial_euler = Vec3::Zero();
  // coning: a rotation at this rate [rad/s] about the body x axis (kBodyX: a roll, the wind
  // turning round the body unless alpha and beta are 0), or about the wind (kWind: the body
  // keeps its alpha and beta and turns about the flight path through the pivot -- steady
  // coning, the paper's Fig. 17: the rate appears as roll and yaw components in body axes).
  double coning_rate = 0.0;
  enum class ConingAxis { kBodyX, kWind };
  ConingAxis coning_axis = ConingAxis::kBodyX;
  // table (empty: none). When present it replaces path and attitude laws above.
  MotionTable table;

  bool IsValid(std::string* error) const;
};

class Motion {
 public:
  explicit Motion(MotionOptions options);
  MotionState At(double t) const;
  const MotionOptions& options() const { return options_; }
  // A speed scale of the motion (flight speed, else the largest point speed at r = 1 m, else
  // freestream), used for defaults and non-dimensional times.
  double CharacteristicSpeed() const;

 private:
  void PathAndAttitude(double t, Vec3* path, Vec3* path_rate, Vec3* euler, Vec3* euler_rate) const;
  MotionOptions options_;
  // Path and attitude of the table as one 6-D cubic spline in normalised time.
  Eigen::Spline<double, 6, 3> table_spline_;
  double table_t0_ = 0.0, table_span_ = 1.0;
};

// R = Rz(psi) Ry(theta) Rx(phi), body to inertial.
Mat3 EulerToMatrix(const Vec3& euler);
// Body-axis angular velocity from Euler angles and their rates (3-2-1 sequence).
Vec3 EulerRatesToBodyOmega(const Vec3& euler, const Vec3& euler_rates);

}  // namespace upanel

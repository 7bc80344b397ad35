// Motion2D: the prescribed motion of the 2-D airfoil (paper Eqs. 1-2 and 9 in the plane).
//
// Frames. Body axes: x aft from the leading edge along the chord line, z up (metres). Inertial
// axes X, Z: the airfoil flies along -X, Z up; the fluid is at rest at infinity. The body is
// rotated nose-up by the attitude beta(t) = alpha0 + theta(t) from the inertial axes (a rotation
// about +y, y = z x x), so a body vector b is R(beta) b in inertial axes, with
// R(beta) = [[cos beta, sin beta], [-sin beta, cos beta]].
//
// Motion. The pivot, at x = pivot_x * chord on the chord line, is at inertial
//   X_p(t) = pivot_x * chord - V t,   Z_p(t) = h sin(omega_h t + phase_h)   (heave, positive up),
// and the pitch is theta(t) = theta_mean + theta_amp sin(omega_p t + phase_p) (nose-up positive),
// so the geometric incidence is alpha(t) = alpha0 + theta(t) and the steady flight-path incidence
// alpha0 gives the body velocity -V (cos alpha0, sin alpha0) in body axes. Angles in radians,
// frequencies in rad/s. The onset velocity at a body point r (body axes) is
//   v_onset(r) = -(V0 + Omega x r) = -(u_p + beta_dot (z - z_p, -(x - x_p))),
// u_p the pivot velocity in body axes.
#pragma once

#include <string>

#include "solver/geometry/vec.h"

namespace upanel::two_d {

struct Motion2DOptions {
  double speed = 1.0;   // V [m/s], flight speed along -X; > 0 (it is also V_ref)
  double alpha0 = 0.0;  // flight-path incidence [rad]
  double heave_amplitude = 0.0, heave_omega = 0.0, heave_phase = 0.0;  // h [m], [rad/s], [rad]
  double pitch_mean = 0.0, pitch_amplitude = 0.0, pitch_omega = 0.0, pitch_phase = 0.0;  // [rad]
  double pivot_x = 0.25;  // pitch axis on the chord line [chords from the LE]
  // true: the body is at rest before t = 0 and the wake starts empty (impulsive start).
  // false: before t = 0 the body flew steadily at the t = 0 attitude (no heave or pitch rate);
  // the wake starts as the steady solution's starting vortex, far behind (see Simulation2D).
  bool impulsive_start = true;

  bool IsValid(std::string* error) const;
};

// The body's placement and velocity at one instant.
struct BodyState2D {
  double time = 0.0;
  double attitude = 0.0;       // beta = alpha0 + theta [rad], nose-up
  double attitude_rate = 0.0;  // d(beta)/dt [rad/s]
  double heave = 0.0;          // Z_p [m]
  Vec2 pivot_body = Vec2::Zero();      // pivot in body axes [m]
  Vec2 pivot_inertial = Vec2::Zero();  // pivot in inertial axes [m]
  Vec2 pivot_velocity_inertial = Vec2::Zero();

  Vec2 BodyToInertialDirection(const Vec2& v_body) const;
  Vec2 InertialToBodyDirection(const Vec2& v_inertial) const;
  Vec2 BodyToInertial(const Vec2& x_body) const;
  Vec2 InertialToBody(const Vec2& x_inertial) const;
  // Velocity of the body point x_body, body axes.
  Vec2 BodyPointVelocity(const Vec2& x_body) const;
  // -BodyPointVelocity: the onset flow seen by the body at x_body, body axes.
  Vec2 OnsetVelocity(const Vec2& x_body) const { return -BodyPointVelocity(x_body); }
};

class Motion2D {
 public:
  // Throws std::invalid_argument when the options are not valid or chord <= 0.
  Motion2D(const Motion2DOptions& options, double chord);

  BodyState2D At(double time) const;
  const Motion2DOptions& options() const { return options_; }
  // The attitude about which the motion oscillates, alpha0 + pitch_mean.
  double MeanAttitude() const { return options_.alpha0 + options_.pitch_mean; }

 private:
  Motion2DOptions options_;
  double chord_;
};

}  // namespace upanel::two_d

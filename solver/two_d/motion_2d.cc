#include "solver/two_d/motion_2d.h"

#include <cmath>
#include <stdexcept>

namespace upanel::two_d {

bool Motion2DOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& message) {
    if (error) *error = message;
    return false;
  };
  const double values[] = {speed,      alpha0,          heave_amplitude, heave_omega, heave_phase,
                           pitch_mean, pitch_amplitude, pitch_omega,     pitch_phase, pivot_x};
  for (double v : values) {
    if (!std::isfinite(v)) return fail("Motion2DOptions: every value must be finite");
  }
  if (!(speed > 0.0)) {
    return fail("Motion2DOptions: speed must be > 0 (it is the reference speed of Cp and CL), got " +
                std::to_string(speed));
  }
  if (heave_omega < 0.0 || pitch_omega < 0.0) {
    return fail("Motion2DOptions: heave_omega and pitch_omega must be >= 0");
  }
  if (std::abs(alpha0 + pitch_mean) + std::abs(pitch_amplitude) >= 0.5 * kPi) {
    return fail("Motion2DOptions: |alpha0 + pitch_mean| + |pitch_amplitude| must stay below 90 deg");
  }
  return true;
}

Vec2 BodyState2D::BodyToInertialDirection(const Vec2& v) const {
  const double c = std::cos(attitude), s = std::sin(attitude);
  return {c * v.x() + s * v.y(), -s * v.x() + c * v.y()};
}

Vec2 BodyState2D::InertialToBodyDirection(const Vec2& v) const {
  const double c = std::cos(attitude), s = std::sin(attitude);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

Vec2 BodyState2D::BodyToInertial(const Vec2& x_body) const {
  return pivot_inertial + BodyToInertialDirection(x_body - pivot_body);
}

Vec2 BodyState2D::InertialToBody(const Vec2& x_inertial) const {
  return pivot_body + InertialToBodyDirection(x_inertial - pivot_inertial);
}

Vec2 BodyState2D::BodyPointVelocity(const Vec2& x_body) const {
  const Vec2 d = x_body - pivot_body;
  // Omega x d with Omega = beta_dot y: (d_z, -d_x) beta_dot.
  return InertialToBodyDirection(pivot_velocity_inertial) +
         attitude_rate * Vec2(d.y(), -d.x());
}

Motion2D::Motion2D(const Motion2DOptions& options, double chord)
    : options_(options), chord_(chord) {
  std::string error;
  if (!options_.IsValid(&error)) throw std::invalid_argument(error);
  if (!(chord > 0.0)) throw std::invalid_argument("Motion2D: chord must be > 0");
}

BodyState2D Motion2D::At(double t) const {
  const Motion2DOptions& o = options_;
  BodyState2D s;
  s.time = t;
  const double pitch_arg = o.pitch_omega * t + o.pitch_phase;
  s.attitude = o.alpha0 + o.pitch_mean + o.pitch_amplitude * std::sin(pitch_arg);
  s.attitude_rate = o.pitch_amplitude * o.pitch_omega * std::cos(pitch_arg);
  const double heave_arg = o.heave_omega * t + o.heave_phase;
  s.heave = o.heave_amplitude * std::sin(heave_arg);
  s.pivot_body = Vec2(o.pivot_x * chord_, 0.0);
  s.pivot_inertial = Vec2(o.pivot_x * chord_ - o.speed * t, s.heave);
  s.pivot_velocity_inertial =
      Vec2(-o.speed, o.heave_amplitude * o.heave_omega * std::cos(heave_arg));
  return s;
}

}  // namespace upanel::two_d

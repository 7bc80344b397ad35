#include "solver/kinematics/component_frame.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace upanel {

bool ComponentFrame::SameMotion(const ComponentFrame& o) const {
  if (!Moves() && !o.Moves()) return true;
  // The same axis line: the hubs may be any two points on it (to round-off of their positions).
  const double scale = 1.0 + std::max(hub_body.norm(), o.hub_body.norm());
  return omega == o.omega && axis_body == o.axis_body &&
         (hub_body - o.hub_body).cross(axis_body).norm() <= 1e-12 * scale;
}

Mat3 ComponentFrame::Rotation(double t) const {
  if (!Moves()) return Mat3::Identity();
  return Eigen::AngleAxisd(omega * t, axis_body).toRotationMatrix();
}

Vec3 ComponentFrame::ToBody(const Vec3& x, double t) const {
  if (!Moves()) return x;
  return hub_body + Rotation(t) * (x - hub_body);
}

MotionState ComponentFrame::Compose(const MotionState& body) const {
  if (!Moves()) return body;
  const Mat3 r = Rotation(body.time);
  const Vec3 origin_body = hub_body - r * hub_body;  // the component origin in body axes
  const Vec3 omega_rel_body = omega * axis_body;
  MotionState s = body;
  s.body_to_inertial = body.body_to_inertial * r;
  s.origin_inertial = body.ToInertial(origin_body);
  // Velocity of the component origin through the air, body axes: the body point's velocity
  // plus the relative rotation about the hub (d origin/dt = omega_rel x (origin - hub)).
  const Vec3 v_origin_body =
      body.v0_body + body.omega_body.cross(origin_body) + omega_rel_body.cross(origin_body - hub_body);
  s.v0_body = r.transpose() * v_origin_body;
  s.omega_body = r.transpose() * (body.omega_body + omega_rel_body);
  s.freestream_body = r.transpose() * body.freestream_body;
  return s;
}

bool ComponentFrame::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (!hub_body.allFinite()) return fail("hub must be finite");
  if (!std::isfinite(omega)) return fail("omega must be finite");
  if (!axis_body.allFinite() || std::abs(axis_body.norm() - 1.0) > 1e-12)
    return fail("axis must be a unit vector");
  return true;
}

}  // namespace upanel

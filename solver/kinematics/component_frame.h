// ComponentFrame: a component's own motion relative to the body frame, the last level of the
// frame tree inertial -> body (Motion: G1, G2) -> component. Held by each Component (mesh.h);
// Simulation composes it with the body's MotionState to place, drive and load the component.
//
// The motion is a steady rotation at `omega` about the axis through `hub_body` along `axis_body`
// (a rotor's hub rotation); omega = 0 is a component fixed in the body (the default). A
// component's mesh nodes are given in its own frame, which coincides with the body frame at
// t = 0, so a rotor's blades are built at their azimuths at t = 0:
//   x_body = hub + R(axis, omega t) (x_component - hub).
// The onset velocity of a point fixed in the component (Compose, then MotionState::OnsetVelocity)
// is minus the body point's velocity minus omega axis x (x_body - hub), plus the wind.
#pragma once

#include <string>

#include "solver/geometry/vec.h"
#include "solver/kinematics/motion.h"

namespace upanel {

struct ComponentFrame {
  Vec3 hub_body = Vec3::Zero();    // a point on the rotation axis [m, body axes]
  Vec3 axis_body = Vec3::UnitZ();  // the rotation axis, unit length [body axes]
  double omega = 0.0;              // rotation rate, right-handed about axis_body [rad/s]

  // Whether the frame moves relative to the body (omega != 0).
  bool Moves() const { return omega != 0.0; }
  // Two frames that move the same way (their components are rigidly connected).
  bool SameMotion(const ComponentFrame& other) const;
  // Component-to-body rotation at time t [s].
  Mat3 Rotation(double t) const;
  Vec3 ToBody(const Vec3& x_component, double t) const;
  // The component frame's placement and velocities at the body's state (its time): origin and
  // axes in the inertial frame, v0 and omega of the component frame in component axes, and the
  // wind in component axes. euler and euler_rates stay the body's (they name the body attitude).
  MotionState Compose(const MotionState& body) const;
  // False with a message naming the field when the axis is not a unit vector or a value is not
  // finite.
  bool IsValid(std::string* error) const;
};

}  // namespace upanel

// ComponentFrame: the composed state of a component rotating on a moving body must describe the
// motion of its points exactly: the onset velocity of a point fixed in the component is minus
// its inertial velocity (here by central differences of its inertial position, in component
// axes) plus the wind, and the angular velocity is that of the composed rotation matrix.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/kinematics/component_frame.h"

namespace upanel {
namespace {

Motion BusyBody() {
  // Flight at 7 deg, heave, pitch about an offset pivot and a wind: every term of G1 and G2.
  MotionOptions o;
  o.speed = 12.0;
  o.alpha = 7.0 * kPi / 180.0;
  o.heave_amplitude = 0.3;
  o.heave_omega = 2.0;
  o.pitch_amplitude = 0.2;
  o.pitch_omega = 3.0;
  o.pitch_phase = 0.4;
  o.pivot_body = Vec3(0.4, 0.1, -0.2);
  o.freestream_inertial = Vec3(1.0, -0.5, 0.25);
  return Motion(o);
}

ComponentFrame TiltedHub() {
  ComponentFrame f;
  f.hub_body = Vec3(1.5, -0.7, 0.9);
  f.axis_body = Vec3(0.3, 0.2, 1.0).normalized();
  f.omega = 25.0;
  return f;
}

TEST(ComponentFrame, OnsetIsMinusThePointsVelocityThroughTheAir) {
  const Motion body = BusyBody();
  const ComponentFrame frame = TiltedHub();
  const Vec3 x_component(0.2, 1.1, -0.3);
  const double h = 1e-5;
  for (double t : {0.0, 0.37, 1.9}) {
    const MotionState s = frame.Compose(body.At(t));
    auto x_inertial = [&](double tt) { return frame.Compose(body.At(tt)).ToInertial(x_component); };
    const Vec3 v_inertial = (x_inertial(t + h) - x_inertial(t - h)) / (2.0 * h);
    const Vec3 expected =
        s.body_to_inertial.transpose() * (body.options().freestream_inertial - v_inertial);
    const Vec3 onset = s.OnsetVelocity(x_component);
    EXPECT_LT((onset - expected).norm(), 1e-6 * expected.norm()) << "t = " << t;
    // Placement: the same point through the body frame.
    const Vec3 via_body = body.At(t).ToInertial(frame.ToBody(x_component, t));
    EXPECT_LT((s.ToInertial(x_component) - via_body).norm(), 1e-12) << "t = " << t;
  }
}

TEST(ComponentFrame, AngularVelocityIsThatOfTheComposedRotation) {
  const Motion body = BusyBody();
  const ComponentFrame frame = TiltedHub();
  const double t = 0.8, h = 1e-5;
  const MotionState s = frame.Compose(body.At(t));
  const Mat3 dr = (frame.Compose(body.At(t + h)).body_to_inertial -
                   frame.Compose(body.At(t - h)).body_to_inertial) / (2.0 * h);
  const Mat3 w = s.body_to_inertial.transpose() * dr;  // [omega]x in component axes
  const Vec3 omega(w(2, 1), w(0, 2), w(1, 0));
  EXPECT_LT((omega - s.omega_body).norm(), 1e-6 * s.omega_body.norm());
  EXPECT_GT(s.omega_body.norm(), 24.0);
}

TEST(ComponentFrame, AFrameThatDoesNotMoveIsTheBodyToTheBit) {
  const Motion body = BusyBody();
  ComponentFrame still = TiltedHub();
  still.omega = 0.0;
  const MotionState b = body.At(0.6), s = still.Compose(b);
  EXPECT_EQ(s.origin_inertial, b.origin_inertial);
  EXPECT_EQ(s.body_to_inertial, b.body_to_inertial);
  EXPECT_EQ(s.v0_body, b.v0_body);
  EXPECT_EQ(s.omega_body, b.omega_body);
  EXPECT_EQ(still.ToBody(Vec3(1, 2, 3), 0.6), Vec3(1, 2, 3));
}

TEST(ComponentFrame, SameMotionAndValidity) {
  ComponentFrame a = TiltedHub(), b = TiltedHub();
  b.hub_body += 2.0 * b.axis_body;  // another point on the same axis
  EXPECT_TRUE(a.SameMotion(b));
  b.omega = -a.omega;
  EXPECT_FALSE(a.SameMotion(b));
  std::string e;
  EXPECT_TRUE(a.IsValid(&e));
  a.axis_body = Vec3(0, 0, 2);
  EXPECT_FALSE(a.IsValid(&e));
  EXPECT_NE(e.find("axis"), std::string::npos);
}

}  // namespace
}  // namespace upanel

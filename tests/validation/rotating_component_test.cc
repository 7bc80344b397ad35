// Components with their own frames (ComponentFrame) against the same motion given to the whole
// body: a rotor spun by its component frame must give the rotor spun by the body's G2 (rotation
// law psi' = Omega) to round-off, with the rigid factor-once path (rotor alone) and with the
// rebuilt-matrix path of relative motion (rotor above a fixed coaxial body of revolution, whose
// panel grid maps onto itself every step, so both runs solve the same discrete problem).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "solver/geometry/body_of_revolution.h"
#include "solver/geometry/wing_builder.h"
#include "solver/simulation/simulation.h"

namespace upanel {
namespace {

constexpr double kDeg = kPi / 180.0;
constexpr double kOmega = 12.0, kRadius = 1.0, kChord = 0.15;

Mesh Blade(const std::string& name) {
  // Along +y, LE towards -x: a blade on +y turning with psi' > 0 about +z meets the air LE first.
  WingOptions o;
  o.name = name;
  for (double y : {0.25, kRadius}) {
    WingSection s;
    s.leading_edge_body = Vec3(-0.25 * kChord, y, 0.0);
    s.chord = kChord;
    s.twist = 8.0 * kDeg;
    s.airfoil = Airfoil::Naca4("0012", 40);
    o.sections.push_back(s);
  }
  o.chordwise_intervals = 5;
  o.spanwise_intervals = {5};
  return WingBuilder(o).Build();
}

// Two blades; with `frame` each blade turns on its own hub frame, else the body turns them.
Mesh Rotor(bool frame) {
  Mesh rotor = Blade("blade1");
  Mesh other = Blade("blade2");
  other.Transform(EulerToMatrix(Vec3(0, 0, kPi)), Vec3::Zero(), Vec3::Zero());
  rotor.Append(other);
  if (frame) {
    for (Component& c : rotor.components) {
      c.frame.hub_body = Vec3::Zero();
      c.frame.axis_body = Vec3::UnitZ();
      c.frame.omega = kOmega;
    }
  }
  return rotor;
}

// An ellipsoid on the rotor axis below the disk, its grid axis along z: 24 panels round, so a
// turn of 15 degrees maps the grid onto itself.
Mesh Hub() {
  Mesh m = BodyOfRevolution::Ellipsoid(0.4, 0.12, 12, 24);
  m.Transform(EulerToMatrix(Vec3(0, -0.5 * kPi, 0)), Vec3::Zero(), Vec3(0, 0, -0.55));
  m.components[0].name = "hub";
  return m;
}

SimulationOptions Options(int steps, double azimuth_step) {
  SimulationOptions so;
  so.steps = steps;
  so.time_step = azimuth_step / kOmega;
  so.reference.area = kPi * kRadius * kRadius;
  so.reference.chord = kChord;
  so.reference.span = 2 * kRadius;
  so.reference.speed = kOmega * kRadius;
  // The far-wake closure is for rotors on their own frames only (a model, not a frame effect).
  so.wake.far_wake = WakeOptions::FarWake::kOff;
  return so;
}

Motion Spin(bool body_turns) {
  MotionOptions mo;
  if (body_turns) mo.rotation_rates = Vec3(0, 0, kOmega);
  return Motion(mo);
}

double RelativeDifference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(b.cwiseAbs().maxCoeff(), 1e-300);
}

// Thrust and torque about +z of the panels of components [c0, c1), in inertial axes [N/q, Nm/q]
// (the reference point is the hub, on the axis).
Vec3 Thrust(const StepResult& r, const SimulationOptions& so, int c0, int c1) {
  Vec3 f = Vec3::Zero();
  for (int c = c0; c < c1; ++c) f += r.state.body_to_inertial * r.components[c].force_body;
  return f * so.reference.area;
}
double Torque(const StepResult& r, const SimulationOptions& so, int c0, int c1) {
  double q = 0.0;
  for (int c = c0; c < c1; ++c) q += (r.state.body_to_inertial * r.components[c].moment_body).z();
  return q * so.reference.area;
}

TEST(RotatingComponent, RotorOnItsOwnFrameEqualsRotorTurnedByTheBody) {
  const SimulationOptions so = Options(24, 5.0 * kDeg);
  Simulation by_body(Rotor(false), Spin(true), so);
  Simulation by_frame(Rotor(true), Spin(false), so);
  double worst_mu = 0.0, worst_thrust = 0.0, worst_torque = 0.0;
  for (int i = 0; i < so.steps; ++i) {
    const StepResult a = by_body.Step(), b = by_frame.Step();
    ASSERT_TRUE(a.ok && b.ok) << a.message << b.message;
    worst_mu = std::max(worst_mu, RelativeDifference(by_frame.mu(), by_body.mu()));
    const Vec3 ta = Thrust(a, so, 0, 2), tb = Thrust(b, so, 0, 2);
    worst_thrust = std::max(worst_thrust, (tb - ta).norm() / ta.norm());
    worst_torque = std::max(worst_torque, std::abs(Torque(b, so, 0, 2) - Torque(a, so, 0, 2)) /
                                              std::abs(Torque(a, so, 0, 2)));
    // The two blades are images under a half turn: equal thrust to round-off.
    const double t1 = Thrust(b, so, 0, 1).z(), t2 = Thrust(b, so, 1, 2).z();
    EXPECT_NEAR(t1, t2, 1e-9 * std::abs(t1)) << "step " << b.step;
  }
  std::printf("rotor, own frame vs body rotation: mu %.2e thrust %.2e torque %.2e (relative)\n",
              worst_mu, worst_thrust, worst_torque);
  EXPECT_LT(worst_mu, 1e-9);
  EXPECT_LT(worst_thrust, 1e-9);
  EXPECT_LT(worst_torque, 1e-9);
  // Same placement of every node, and the thrust is upward.
  const SimulationSnapshot sa = by_body.Snapshot(), sb = by_frame.Snapshot();
  for (size_t k = 0; k < sa.body_nodes_inertial.size(); ++k)
    EXPECT_LT((sa.body_nodes_inertial[k] - sb.body_nodes_inertial[k]).norm(), 1e-12);
  EXPECT_GT(Thrust(by_frame.Step(), so, 0, 2).z(), 0.0);
  // Section loads see the blade's own rotation: local speed Omega r at the strip's quarter chord.
  for (const SectionLoad& s : by_frame.SectionLoads())
    EXPECT_NEAR(s.local_speed, kOmega * s.span_station, 1e-9 * kOmega * kRadius);
}

TEST(RotatingComponent, RotorBesideAFixedBodyRebuildsTheSystemAndMatchesTheRigidRun) {
  // 15 degrees a step: the hub's 24-panel grid maps onto itself at every time level, so the
  // rigid run (everything turned by the body) and the relative-motion run (the blades turned by
  // their frame, the hub fixed) solve the same discrete problem. The blades' doublets and loads
  // must agree to round-off; the hub's pressures differ (its panels are fixed in different frames,
  // so dmu/dt is taken along different paths) and are not compared.
  const SimulationOptions so = Options(10, 15.0 * kDeg);
  Mesh rigid = Rotor(false), relative = Rotor(true);
  rigid.Append(Hub());
  relative.Append(Hub());
  const int blade_panels = rigid.components[0].panel_count + rigid.components[1].panel_count;
  Simulation by_body(std::move(rigid), Spin(true), so);
  Simulation by_frame(std::move(relative), Spin(false), so);
  double worst_mu = 0.0, worst_thrust = 0.0;
  for (int i = 0; i < so.steps; ++i) {
    const StepResult a = by_body.Step(), b = by_frame.Step();
    ASSERT_TRUE(a.ok && b.ok) << a.message << b.message;
    worst_mu = std::max(worst_mu, RelativeDifference(by_frame.mu().head(blade_panels),
                                                     by_body.mu().head(blade_panels)));
    const Vec3 ta = Thrust(a, so, 0, 2), tb = Thrust(b, so, 0, 2);
    worst_thrust = std::max(worst_thrust, (tb - ta).norm() / ta.norm());
    EXPECT_LT(b.linear_residual, 1e-10) << "step " << b.step;
  }
  std::printf("rotor over a fixed hub body, relative motion vs rigid: mu %.2e thrust %.2e\n",
              worst_mu, worst_thrust);
  EXPECT_LT(worst_mu, 1e-9);
  EXPECT_LT(worst_thrust, 1e-9);
}

TEST(RotatingComponent, AWingOnAFrameThatDoesNotMoveIsTodaysWingToTheBit) {
  auto wing = [](bool frame) {
    WingOptions o;
    for (double y : {0.0, 2.0}) {
      WingSection s;
      s.leading_edge_body = Vec3(0, y, 0);
      s.airfoil = Airfoil::Naca4("0012", 40);
      o.sections.push_back(s);
    }
    o.chordwise_intervals = 6;
    o.spanwise_intervals = {4};
    o.mirror = true;
    Mesh m = WingBuilder(o).Build();
    if (frame) {
      m.components[0].frame.hub_body = Vec3(0.3, 0, 0.1);
      m.components[0].frame.axis_body = Vec3::UnitY();
      m.components[0].frame.omega = 0.0;
    }
    return m;
  };
  MotionOptions mo;
  mo.speed = 10.0;
  mo.alpha = 5.0 * kDeg;
  mo.pitch_amplitude = 2.0 * kDeg;
  mo.pitch_omega = 4.0;
  SimulationOptions so;
  so.steps = 12;
  Simulation plain(wing(false), Motion(mo), so), framed(wing(true), Motion(mo), so);
  for (int i = 0; i < so.steps; ++i) {
    const StepResult a = plain.Step(), b = framed.Step();
    EXPECT_EQ(a.total.CL, b.total.CL);
    EXPECT_EQ(a.total.Cm, b.total.Cm);
    EXPECT_EQ(a.trefftz.CDi, b.trefftz.CDi);
  }
  EXPECT_EQ(plain.mu(), framed.mu());
}

TEST(RotatingComponent, ANodeSharedByComponentsThatMoveDifferentlyIsRefused) {
  // A thin mirrored wing split at its root into two sheets that share the root nodes; one of
  // them turning on its own frame would tear the surface.
  WingOptions o;
  for (double y : {0.0, 1.0}) {
    WingSection s;
    s.leading_edge_body = Vec3(0, y, 0);
    s.airfoil = Airfoil::FlatPlate();
    o.sections.push_back(s);
  }
  o.chordwise_intervals = 4;
  o.spanwise_intervals = {3};
  o.mirror = true;
  o.thin = true;
  Mesh m = WingBuilder(o).Build();
  const int half = m.PanelCount() / 2;
  Component starboard = m.components[0];
  m.components[0].panel_count = half;
  m.components[0].strips.resize(3);
  starboard.name = "starboard";
  starboard.first_panel = half;
  starboard.panel_count = half;
  starboard.strips.erase(starboard.strips.begin(), starboard.strips.begin() + 3);
  starboard.frame.omega = 3.0;
  m.components.push_back(starboard);
  try {
    Simulation sim(std::move(m), Spin(false), Options(1, 5.0 * kDeg));
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("move differently"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace upanel

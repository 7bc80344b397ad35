// Transpiration (Eq. 11b) from the case file's patches:
// - a sphere at rest blowing out uniformly (v_N = q over the whole surface) is a point source of
//   strength Q = 4 pi R^2 q: the field velocity q R^2 / r^2 radially at r = 1.5 to 4 R and the
//   surface potential phi = -q R against that exact flow, to 1 %;
// - a fuselage with a flat inlet face (v_N = -V) and a flat exhaust (+0.55 V, the paper's) whose
//   areas are in the ratio 0.55: the patches' flows balance to 1e-10 and so does the body's net
//   source strength sum (n.V_onset - v_N) A, and an unbalanced pair is reported as not closing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "solver/case_io/case_file.h"
#include "solver/geometry/panel.h"
#include "solver/simulation/simulation.h"

namespace upanel {
namespace {

TEST(Transpiration, UniformBlowingSphereIsAPointSource) {
  const double r = 0.5, q = 2.0;
  const std::string text = R"(
name: source_sphere
geometry:
  - body: {name: sphere, sphere: {radius: 0.5}, axial_panels: 24, circumferential_panels: 48}
transpiration:
  - {name: blowing, component: sphere, box: {min: [-1, -1, -1], max: [1, 1, 1]}, normal_velocity: 2.0}
motion: {speed: 0}
reference: {area: 1, chord: 1, span: 1, speed: 1}
simulation: {steps: 1, time_step: 0.1}
)";
  const Case c = LoadCaseFromString(text, "source_sphere.yaml");
  ASSERT_EQ(c.transpiration_patches.size(), 1u);
  EXPECT_EQ(c.transpiration_patches[0].panels.size(), static_cast<size_t>(c.mesh.PanelCount()));
  Simulation sim(c.mesh, Motion(c.motion_options), c.simulation_options);
  const StepResult s = sim.Step();
  ASSERT_TRUE(s.ok) << s.message;
  // The field: radial, q R^2 / r^2 (the panelled sphere's area is 0.3 % short of 4 pi R^2, and its
  // source strength with it).
  std::vector<Vec3> points;
  for (double d : {1.5, 2.0, 3.0, 4.0}) {
    points.push_back(Vec3(d * r, 0.0, 0.0));
    points.push_back(Vec3(0.3 * d * r, -0.8 * d * r, std::sqrt(1.0 - 0.73) * d * r));
  }
  const std::vector<Vec3> v = sim.InducedVelocity(points);
  double field_error = 0.0;
  for (size_t k = 0; k < points.size(); ++k) {
    const double dist = points[k].norm();
    const Vec3 exact = q * r * r / (dist * dist) * points[k] / dist;
    const double e = (v[k] - exact).norm() / exact.norm();
    EXPECT_LT(e, 0.01) << "at r/R " << dist / r;
    field_error = std::max(field_error, e);
  }
  std::printf("source sphere: field velocity within %.2e of q R^2 / r^2\n", field_error);
  // The surface potential: phi = -q R on the sphere (the Dirichlet doublet is the perturbation
  // potential there, the inside held at zero).
  double mean = 0.0, worst = 0.0;
  for (int i = 0; i < c.mesh.PanelCount(); ++i) mean += sim.mu()[i] / c.mesh.PanelCount();
  for (int i = 0; i < c.mesh.PanelCount(); ++i) {
    worst = std::max(worst, std::abs(sim.mu()[i] - mean) / std::abs(mean));
  }
  EXPECT_NEAR(std::abs(mean), q * r, 0.01 * q * r);
  EXPECT_LT(worst, 0.01);
  std::printf("source sphere: surface potential %.5f (exact magnitude %.5f), spread %.2e\n", mean,
              q * r, worst);
}

std::string FlowThroughFuselage(double exhaust_ratio) {
  // Inlet face 0.4 m across; the exhaust face 0.4 / sqrt(0.55) m, so that 0.55 V through it carries
  // out what V through the inlet brings in.
  char base[32];
  std::snprintf(base, sizeof base, "%.17g", 0.4 / std::sqrt(0.55));
  return R"(
name: flow_through
geometry:
  - fuselage:
      name: fuselage
      sections:
        - {x: 0.0, width: 0.4, height: 0.4}
        - {x: 1.0, width: 0.7, height: 0.7}
        - {x: 4.0, width: 0.7, height: 0.7}
        - {x: 5.0, width: )" +
         std::string(base) + ", height: " + std::string(base) + R"(}
      nose: {shape: flat}
      base: {shape: flat}
      axial_panels: 24
      circumferential_panels: 16
transpiration:
  - {name: inlet, component: fuselage, face: nose, velocity_ratio: -1.0}
  - {name: exhaust, component: fuselage, face: base, velocity_ratio: )" +
         std::to_string(exhaust_ratio) + R"(}
motion: {speed: 20, alpha_deg: 3}
simulation: {steps: 2}
)";
}

TEST(Transpiration, BalancedInletAndExhaustCloseTheMassFlow) {
  const Case c = LoadCaseFromString(FlowThroughFuselage(0.55), "flow_through.yaml");
  ASSERT_EQ(c.transpiration_patches.size(), 2u);
  const TranspirationPatch& in = c.transpiration_patches[0];
  const TranspirationPatch& out = c.transpiration_patches[1];
  EXPECT_DOUBLE_EQ(in.normal_velocity, -20.0);
  EXPECT_DOUBLE_EQ(out.normal_velocity, 0.55 * 20.0);
  EXPECT_LT(in.flow, 0.0);
  EXPECT_GT(out.flow, 0.0);
  EXPECT_LT(std::abs(c.NetTranspirationFlow()) / -in.flow, 1e-10);
  EXPECT_TRUE(c.TranspirationCloses());
  // The body's net source strength: sum over panels of (n . V_onset - v_N) A, with the onset the
  // flight velocity seen from the body.
  const std::vector<Panel> panels = BuildPanels(c.mesh, c.mesh.nodes_body);
  const double a = 3.0 * kPi / 180.0;
  const Vec3 onset(20.0 * std::cos(a), 0.0, 20.0 * std::sin(a));
  double net = 0.0, magnitude = 0.0;
  for (size_t i = 0; i < panels.size(); ++i) {
    const double sigma = panels[i].normal.dot(onset) - c.mesh.transpiration[i];
    net += sigma * panels[i].area;
    magnitude += std::abs(sigma) * panels[i].area;
  }
  EXPECT_LT(std::abs(net) / magnitude, 1e-10);
  Simulation sim(c.mesh, Motion(c.motion_options), c.simulation_options);
  for (int k = 0; k < 2; ++k) {
    const StepResult s = sim.Step();
    ASSERT_TRUE(s.ok) << s.message;
  }

  const Case unbalanced = LoadCaseFromString(FlowThroughFuselage(0.5), "flow_through.yaml");
  EXPECT_FALSE(unbalanced.TranspirationCloses());
  EXPECT_NEAR(unbalanced.NetTranspirationFlow(), -0.05 * 20.0 * out.area, 1e-12);
}


// The force that the inlet and exhaust flows put on the body, against the momentum balance.
// Steady potential flow round a closed body whose patches carry no net flow: the far field is a
// doublet and carries no momentum, so the pressure force on the body equals the momentum the
// patches carry across its surface, F = rho sum over panels of V (V.n) A (V the fluid's velocity
// at the panel, V.n = v_N; zero off the patches), in coefficients 2 sum V (V.n) A / (V_ref^2 S).
// The pressure force converges to it with the mesh, as the closed body's (no transpiration)
// converges to d'Alembert's zero; both oscillate on the way, from the flat faces' sharp rims.
// Measured, axial force coefficient (momentum estimate -0.0337 / -0.0344 / -0.0345):
//   24 x 16 panels: flow-through -0.0368 (+9.2 %), closed body -0.0054;
//   48 x 32:        -0.0330 (-4.1 %), +0.0050;
//   72 x 48:        -0.0343 (-0.8 %), +0.0012.
// Asserted on 72 x 48: within 3 % of the momentum estimate, and the closed body's force below a
// twentieth of it. The normal force (alpha 3 deg) is 0.0011 on the closed body at every mesh
// (the rims again), against 0.0002 of momentum: not asserted.
TEST(Transpiration, TheFlowThroughForceMatchesTheMomentumThePatchesCarry) {
  auto solve = [](const std::string& yaml, Vec3* momentum) {
    Case c = LoadCaseFromString(yaml, "flow_through.yaml");
    SimulationOptions so = c.simulation_options;
    so.steps = 3;  // steady from the third step on: dmu/dt = 0
    Simulation sim(c.mesh, Motion(c.motion_options), so);
    StepResult r;
    for (int k = 0; k < so.steps; ++k) r = sim.Step();
    EXPECT_TRUE(r.ok) << r.message;
    const ReferenceValues& ref = sim.options().reference;
    *momentum = Vec3::Zero();
    for (int i = 0; i < sim.mesh().PanelCount(); ++i) {
      const Panel& p = sim.panels_body()[i];
      const Vec3& v = sim.surface_velocity_body()[i];
      *momentum += v * v.dot(p.normal) * p.area;
    }
    *momentum *= 2.0 / (ref.speed * ref.speed * ref.area);
    return r.total.force_body;
  };
  // The fuselage of FlowThroughFuselage on three times its panels each way.
  auto fine = [](std::string yaml, bool with_patches) {
    yaml.replace(yaml.find("axial_panels: 24"), 16, "axial_panels: 72");
    yaml.replace(yaml.find("circumferential_panels: 16"), 26, "circumferential_panels: 48");
    if (!with_patches) {
      yaml = yaml.substr(0, yaml.find("transpiration:")) + yaml.substr(yaml.find("motion:"));
    }
    return yaml;
  };
  Vec3 m_closed, m_open;
  const Vec3 f_closed = solve(fine(FlowThroughFuselage(0.55), false), &m_closed);
  const Vec3 f_open = solve(fine(FlowThroughFuselage(0.55), true), &m_open);
  std::printf("flow-through fuselage, 72 x 48 panels: axial force coefficient %.5f, momentum "
              "estimate %.5f (%+.1f %%); closed body %.5f\n",
              f_open.x(), m_open.x(), 100.0 * (f_open.x() / m_open.x() - 1.0), f_closed.x());
  EXPECT_LT(m_closed.norm(), 1e-12);  // no patch, no momentum
  EXPECT_LT(m_open.x(), 0.0);         // the inlet takes in more axial momentum than goes out
  EXPECT_NEAR(f_open.x(), m_open.x(), 0.03 * std::abs(m_open.x()));
  EXPECT_LT(std::abs(f_closed.x()), 0.05 * std::abs(m_open.x()));
}

}  // namespace
}  // namespace upanel

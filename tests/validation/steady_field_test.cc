// The field of a steady solution: after SolveSteady(t), InducedVelocity describes the body placed
// at t with its straight trailing wake, so just off the surface it gives the surface velocity the
// loads use, and it moves with the body.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "solver/simulation/simulation.h"
#include "support/rectangular_wing.h"

namespace upanel {
namespace {

constexpr double kDeg = kPi / 180.0;

Mesh Ar6Wing() { return testing::RectangularWing(6.0, 12, 8); }

// Relative velocity [body axes] of the fluid at body point x_body, from the inertial field.
Vec3 RelativeVelocity(const Simulation& sim, const MotionState& s, const Vec3& x_body) {
  const Vec3 v_inertial = sim.InducedVelocity({s.ToInertial(x_body)})[0];
  return s.body_to_inertial.transpose() * v_inertial - (s.v0_body + s.omega_body.cross(x_body));
}

std::unique_ptr<Simulation> SteadyWing(double t) {
  MotionOptions mo;
  mo.speed = 10.0;
  mo.alpha = 5.0 * kDeg;
  auto sim = std::make_unique<Simulation>(Ar6Wing(), Motion(mo), SimulationOptions{});
  sim->SolveSteady(t);
  return sim;
}

TEST(SteadyField, JustOffTheSurfaceTheFieldGivesTheSurfaceVelocity) {
  const double t = 0.3;  // the body has flown 3 m from where it started
  const auto owner = SteadyWing(t);
  const Simulation& sim = *owner;
  const double speed = sim.options().reference.speed;
  const MotionState s = sim.motion().At(t);
  const std::vector<Panel> panels = BuildPanels(sim.mesh(), sim.mesh().nodes_body);
  int checked = 0;
  for (int id : sim.mesh().components[0].strips[5].panels) {
    const Panel& p = panels[id];
    if (p.centroid.x() < 0.25 || p.centroid.x() > 0.75) continue;  // mid-chord, both surfaces
    double x_min = 1e9, x_max = -1e9;
    for (const Vec3& c : p.corners) {
      x_min = std::min(x_min, c.x());
      x_max = std::max(x_max, c.x());
    }
    // Half a chordwise panel length out: far enough that the edge vortices of the constant-
    // strength panels look like a smooth sheet (to about 1 %), near enough that the speed has not
    // changed much (over the upper surface it falls by up to 5 % there, the flow's curvature).
    const Vec3 x = p.centroid + 0.5 * (x_max - x_min) * p.normal;
    const Vec3 v = RelativeVelocity(sim, s, x);
    const Vec3 v_tangential = v - v.dot(p.normal) * p.normal;
    EXPECT_LT((v_tangential - sim.surface_velocity_body()[id]).norm(), 0.06 * speed)
        << "panel " << id;
    EXPECT_LT(std::abs(v.dot(p.normal)), 0.04 * speed) << "panel " << id;
    ++checked;
  }
  EXPECT_EQ(checked, 8);
}

TEST(SteadyField, InsideTheBodyThePerturbationAlmostVanishes) {
  // The internal Dirichlet condition: no perturbation potential inside, so (the body moving
  // through still air) no velocity either, up to the discretisation: about 2 % of V here.
  const double t = 0.0;
  const auto owner = SteadyWing(t);
  const Simulation& sim = *owner;
  const MotionState s = sim.motion().At(t);
  for (double x : {0.1, 0.3, 0.5, 0.7, 0.9}) {
    for (double y : {-2.5, -1.0, 0.3}) {
      const Vec3 v = sim.InducedVelocity({s.ToInertial(Vec3(x, y, 0.0))})[0];
      EXPECT_LT(v.norm(), 0.03 * sim.options().reference.speed) << "x " << x << " y " << y;
    }
  }
}

TEST(SteadyField, TheSteadyFieldMovesWithTheBody) {
  const auto owner = SteadyWing(0.0);
  Simulation& sim = *owner;
  const double speed = sim.options().reference.speed;
  const std::vector<Vec3> x_body = {Vec3(0.5, 1.0, 0.3), Vec3(1.2, -0.5, -0.05),
                                    Vec3(-0.4, 2.9, 0.2)};
  std::vector<Vec3> first;
  for (double t : {0.0, 0.7}) {
    sim.SolveSteady(t);
    const MotionState s = sim.motion().At(t);
    std::vector<Vec3> x;
    for (const Vec3& xb : x_body) x.push_back(s.ToInertial(xb));
    const std::vector<Vec3> v = sim.InducedVelocity(x);
    if (first.empty()) {
      first = v;
      continue;
    }
    for (size_t i = 0; i < v.size(); ++i)
      EXPECT_LT((v[i] - first[i]).norm(), 1e-9 * speed) << "point " << i;
  }
}

}  // namespace
}  // namespace upanel

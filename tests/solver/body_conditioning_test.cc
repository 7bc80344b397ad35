// The body matrix's condition estimate (body_system.h) and Simulation's refusal beyond
// kMaxConditionEstimate (issue 12, item 5): sound meshes sit orders of magnitude below the bound,
// coincident surfaces make D singular, and the refusal names the component or the pair.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "solver/geometry/body_of_revolution.h"
#include "solver/linear_system/body_system.h"
#include "solver/simulation/simulation.h"
#include "support/rectangular_wing.h"

namespace upanel {
namespace {

TEST(ConditionEstimate, IsExactForADiagonalMatrixAndInfiniteForASingularOne) {
  // The L1 condition number of diag(2, 1e-13, 1) is 2e13; Hager-Higham finds it exactly on a
  // diagonal matrix (the estimate is a lower bound that reaches the true value here).
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(3, 3);
  d.diagonal() << 2.0, 1e-13, 1.0;
  EXPECT_NEAR(ConditionEstimate(Eigen::PartialPivLU<Eigen::MatrixXd>(d)), 2e13, 2e13 * 1e-12);
  EXPECT_DOUBLE_EQ(ConditionEstimate(Eigen::PartialPivLU<Eigen::MatrixXd>(
                       Eigen::MatrixXd::Identity(4, 4))),
                   1.0);
  Eigen::MatrixXd s = Eigen::MatrixXd::Ones(3, 3);  // rank one
  EXPECT_GT(ConditionEstimate(Eigen::PartialPivLU<Eigen::MatrixXd>(s)), 1e15);
}

Mesh Sphere(const std::string& name, const Vec3& centre) {
  Mesh m = BodyOfRevolution::Sphere(0.2, 6, 8);
  for (Vec3& x : m.nodes_body) x += centre;
  m.components[0].name = name;
  return m;
}

MotionOptions Flight() {
  MotionOptions mo;
  mo.speed = 10.0;
  mo.alpha = 0.05;
  return mo;
}

std::string Refusal(const Mesh& mesh) {
  try {
    Simulation sim(mesh, Motion(Flight()), SimulationOptions{});
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

const std::string kHead =
    "simulation: the body's influence matrix is too ill-conditioned to solve: condition "
    "estimate above 1e+16 (singular) (L1, from its LU factors), over the bound 1e+12 beyond "
    "which a solve keeps fewer than four digits of the doublets; ";

TEST(BodyConditioning, SoundMeshesSitFarBelowTheBound) {
  // A Dirichlet sphere's D is near -I/2 plus a smooth part: a condition estimate of a few; a
  // thick wing stays within ~1e3 (every 3-D test case: below 1.2e4, session 13).
  const std::vector<Panel> sphere = BuildPanels(Sphere("pod", {0, 0, 0}), Sphere("pod", {0, 0, 0}).nodes_body);
  EXPECT_LT(BodySystem(sphere, 5.0).condition_estimate(), 10.0);
  const Mesh wing = testing::RectangularWing(4.0, 3, 2, 20);
  Simulation sim(wing, Motion(Flight()), SimulationOptions{});
  EXPECT_LT(sim.system().condition_estimate(), 1e4);
  // Two spheres 1 mm apart overlap almost entirely, yet each collocation point sees its own
  // panel's -1/2 and the other's +-1/2: D stays sound, and the run is allowed.
  Mesh pair = Sphere("pod", {0, 0, 0});
  pair.Append(Sphere("twin", {1e-3, 0, 0}));
  EXPECT_EQ(Refusal(pair), "no error");
}

TEST(BodyConditioning, TwoCoincidentBodiesAreRefusedNamingThePair) {
  Mesh pair = Sphere("pod", {0, 0, 0});
  pair.Append(Sphere("twin", {0, 0, 0}));
  const std::string m = Refusal(pair);
  ASSERT_EQ(m.rfind(kHead, 0), 0u) << m;
  EXPECT_NE(m.find("; components 'pod' and 'twin' are sound alone ("), std::string::npos) << m;
  EXPECT_NE(m.find("but not together: they coincide or overlap; move one of them (its position) "
                   "or remove it"),
            std::string::npos)
      << m;
  // Among three components the pair is found by factoring each pair's block.
  Mesh three = testing::RectangularWing(4.0, 3, 2, 20);
  three.Append(Sphere("pod", {0.5, 0, -1.5}));
  three.Append(Sphere("twin", {0.5, 0, -1.5}));
  const std::string m3 = Refusal(three);
  EXPECT_NE(m3.find("components 'pod' and 'twin' are sound alone ("), std::string::npos) << m3;
  EXPECT_NE(m3.find(") and reach above 1e+16 (singular) together: they coincide or overlap; move "
                    "one of them (its position) or remove it"),
            std::string::npos)
      << m3;
}

TEST(BodyConditioning, AComponentThatHoldsItsSurfaceTwiceIsRefusedByName) {
  // One component made of a sphere and its copy (each closed, so the mesh check passes).
  Mesh twice = Sphere("double", {0, 0, 0});
  const Mesh copy = Sphere("double", {0, 0, 0});
  const int nodes = twice.NodeCount();
  for (const Vec3& x : copy.nodes_body) twice.nodes_body.push_back(x);
  for (std::array<int, 4> q : copy.panels) {
    for (int& i : q) i += nodes;
    twice.panels.push_back(q);
  }
  twice.components[0].panel_count *= 2;
  const std::string m = Refusal(twice);
  ASSERT_EQ(m.rfind(kHead, 0), 0u) << m;
  EXPECT_NE(m.find("; component 'double' alone reaches above 1e+16 (singular): "), std::string::npos) << m;
  EXPECT_NE(m.find(": look for panels of it that coincide (a face given twice, a surface folded "
                   "onto itself, a closed surface given as a thin sheet) and mend its mesh"),
            std::string::npos)
      << m;
}

}  // namespace
}  // namespace upanel

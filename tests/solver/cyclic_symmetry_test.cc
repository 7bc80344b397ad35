// CyclicSymmetry (solver/simulation/cyclic_symmetry.h): which meshes and motions it pairs, and
// that its projection is the mean over the blades.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "solver/case_io/case_file.h"
#include "solver/simulation/cyclic_symmetry.h"

namespace upanel {
namespace {

std::string CaseFile(const std::string& name) {
  return std::string(UPANEL_TEST_DATA_DIR) + "/cases/" + name;
}

TEST(CyclicSymmetry, PairsTheBladesOfARotorAlone) {
  const Case two = LoadCase(CaseFile("coarse_rotor_hover.yaml"));
  const std::optional<CyclicSymmetry> s2 = CyclicSymmetry::Find(two.mesh);
  ASSERT_TRUE(s2.has_value());
  EXPECT_EQ(s2->blades(), 2);
  const Case three = LoadCase(CaseFile("three_blade_hover.yaml"));
  const std::optional<CyclicSymmetry> s3 = CyclicSymmetry::Find(three.mesh);
  ASSERT_TRUE(s3.has_value());
  EXPECT_EQ(s3->blades(), 3);

  // The mean over the blades, panel by panel.
  const int n = three.mesh.PanelCount(), per = n / 3;
  Eigen::VectorXd mu = Eigen::VectorXd::LinSpaced(n, 0.0, 1.0);
  const Eigen::VectorXd before = mu;
  s3->ApplyToPanels(&mu);
  for (int p = 0; p < per; ++p) {
    const double mean = (before(p) + before(p + per) + before(p + 2 * per)) / 3.0;
    for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(mu(p + k * per), mean);
  }
}

TEST(CyclicSymmetry, NeedsBladesAloneEquallySpacedAndAStillBody) {
  // A wing and a pod: no rotating frame.
  EXPECT_FALSE(CyclicSymmetry::Find(LoadCase(CaseFile("coarse_wing.yaml")).mesh).has_value());
  // One blade turned off its place: the blades are no longer equally spaced.
  Mesh m = LoadCase(CaseFile("coarse_rotor_hover.yaml")).mesh;
  const Component& blade = m.components[1];
  const Mat3 turn = Eigen::AngleAxisd(0.01, Vec3::UnitZ()).toRotationMatrix();
  std::vector<bool> moved(m.NodeCount(), false);
  for (int p = blade.first_panel; p < blade.first_panel + blade.panel_count; ++p) {
    for (int id : m.panels[p]) {
      if (moved[id]) continue;
      m.nodes_body[id] = turn * m.nodes_body[id];
      moved[id] = true;
    }
  }
  EXPECT_FALSE(CyclicSymmetry::Find(m).has_value());

  MotionOptions hover;
  EXPECT_TRUE(CyclicSymmetry::MotionIsAxial(hover, Vec3::UnitZ()));
  MotionOptions climb;
  climb.freestream_inertial = Vec3(0, 0, -2.0);  // a wind along the axis: axial flight
  EXPECT_TRUE(CyclicSymmetry::MotionIsAxial(climb, Vec3::UnitZ()));
  MotionOptions gust = climb;
  gust.freestream_inertial.x() = 0.1;
  EXPECT_FALSE(CyclicSymmetry::MotionIsAxial(gust, Vec3::UnitZ()));
  MotionOptions forward;
  forward.speed = 10.0;
  EXPECT_FALSE(CyclicSymmetry::MotionIsAxial(forward, Vec3::UnitZ()));
}

}  // namespace
}  // namespace upanel

// MirrorSymmetry: a mirrored wing's wake nodes and shed doublets are paired with their mirror
// images and made exactly symmetric; a mesh or motion that is not symmetric gets no pairing.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/geometry/wing_builder.h"
#include "solver/simulation/mirror_symmetry.h"

namespace upanel {
namespace {

Mesh Delta(bool mirror) {
  WingPlanform p;
  p.name = "delta";
  p.span = mirror ? 0.5 : 0.25;
  p.root_chord = 1.0;
  p.taper_ratio = 0.0;
  p.le_sweep = std::atan(4.0);
  p.airfoil = Airfoil::FlatPlate();
  p.thin = true;
  p.mirror = mirror;
  WingOptions o = p.ToWingOptions();
  o.chordwise_intervals = 4;
  o.spanwise_intervals = {4};
  o.shed_leading_edge = true;
  return WingBuilder(o).Build();
}

TEST(MirrorSymmetry, PairsAMirroredWingsNodesAndMakesThemSymmetric) {
  const Mesh m = Delta(true);
  const std::optional<MirrorSymmetry> s = MirrorSymmetry::Find(m);
  ASSERT_TRUE(s.has_value());
  // A wake of two node rows per line: the edge, and the edge moved by an uneven amount.
  Wake wake(static_cast<int>(m.shedding_lines.size()));
  std::vector<Vec3> nodes;
  for (size_t l = 0; l < m.shedding_lines.size(); ++l) {
    std::vector<Vec3> edge;
    for (int id : m.shedding_lines[l].nodes) edge.push_back(m.nodes_body[id]);
    wake.Start(static_cast<int>(l), edge);
    wake.Shed(static_cast<int>(l), edge);
  }
  nodes = wake.Nodes();
  for (size_t i = 0; i < nodes.size(); ++i) nodes[i] += Vec3(0.1, 1e-3 * std::sin(3.0 * i), 0.05 + 1e-4 * i);
  s->Apply(wake, &nodes);
  // Every node's mirror image is a node too, bit for bit; nodes of the TE's middle are on y = 0.
  int on_plane = 0;
  for (const Vec3& x : nodes) {
    bool found = false;
    for (const Vec3& y : nodes) found = found || (y.x() == x.x() && y.y() == -x.y() && y.z() == x.z());
    EXPECT_TRUE(found);
    on_plane += x.y() == 0.0;
  }
  EXPECT_EQ(on_plane, 2);  // the TE's root node in both rows
  // Shed doublets: mirror edges get the mean of the pair.
  std::vector<std::vector<double>> edges;
  for (const SheddingLine& line : m.shedding_lines) {
    std::vector<double> e;
    for (size_t k = 0; k < line.upper_panels.size(); ++k) e.push_back(1.0 + 0.1 * k + 0.01 * edges.size());
    edges.push_back(e);
  }
  s->ApplyToEdges(&edges);
  ASSERT_EQ(edges.size(), 3u);  // te (its own image), le_right <-> le_left
  for (size_t k = 0; k < edges[0].size(); ++k) EXPECT_EQ(edges[0][k], edges[0][edges[0].size() - 1 - k]);
  ASSERT_EQ(edges[1].size(), edges[2].size());
  for (size_t k = 0; k < edges[1].size(); ++k) EXPECT_EQ(edges[1][k], edges[2][edges[2].size() - 1 - k]);
  EXPECT_DOUBLE_EQ(edges[1][0], 0.5 * (1.01 + 1.02 + 0.1 * (edges[2].size() - 1)));
}

TEST(MirrorSymmetry, NeedsAMirroredMeshAndASymmetricMotion) {
  EXPECT_FALSE(MirrorSymmetry::Find(Delta(false)).has_value());
  MotionOptions m;
  m.speed = 1.0;
  m.alpha = 0.3;
  m.pitch_amplitude = 0.1;
  m.pitch_omega = 2.0;
  m.heave_amplitude = 0.1;
  m.heave_omega = 1.0;
  EXPECT_TRUE(MirrorSymmetry::MotionIsSymmetric(m));
  MotionOptions sideslip = m;
  sideslip.beta = 0.01;
  EXPECT_FALSE(MirrorSymmetry::MotionIsSymmetric(sideslip));
  MotionOptions coning = m;
  coning.coning_rate = 0.2;
  EXPECT_FALSE(MirrorSymmetry::MotionIsSymmetric(coning));
  MotionOptions yawing = m;
  yawing.rotation_rates = Vec3(0.0, 0.0, 0.1);
  EXPECT_FALSE(MirrorSymmetry::MotionIsSymmetric(yawing));
  MotionOptions crosswind = m;
  crosswind.freestream_inertial = Vec3(0.0, 1.0, 0.0);
  EXPECT_FALSE(MirrorSymmetry::MotionIsSymmetric(crosswind));
}

}  // namespace
}  // namespace upanel

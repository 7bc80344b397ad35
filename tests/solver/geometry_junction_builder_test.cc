// JunctionBuilder: wing-body and canard-wing-body meshes are one watertight surface (CheckMesh on
// the assembly, the area vectors summing to zero, every junction edge shared by one fuselage and
// one wing panel), for high, mid and low wings, with anhedral, sweep and incidence; the root points
// lie on the fuselage surface; exact mirror symmetry; and the builder's messages.
#include <gtest/gtest.h>

#include <map>

#include "solver/geometry/junction_builder.h"
#include "solver/geometry/mesh_check.h"
#include "solver/geometry/panel.h"
#include "tests/support/closure_residual.h"

namespace upanel {
namespace {

using testing::ClosureResidual;

FuselageOptions Body() {
  FuselageOptions o;
  o.name = "fuselage";
  o.sections = {{1.2, 0.8, 0.9, 0.0, 2.0}, {3.0, 1.0, 1.0, 0.0, 2.0}, {6.0, 0.9, 0.9, 0.05, 2.0}};
  o.nose = FuselageEnd::kPointed;
  o.nose_length = 1.2;
  o.base = FuselageEnd::kFlat;
  o.axial_intervals = 24;
  o.circumferential_intervals = 20;
  return o;
}

WingOptions Wing(const std::string& name, double x_le, double z, double span, double chord,
                 double dihedral_deg, double sweep_deg, double incidence_deg) {
  WingPlanform p;
  p.name = name;
  p.span = span;
  p.root_chord = chord;
  p.taper_ratio = 0.4;
  p.le_sweep = sweep_deg * kPi / 180.0;
  p.dihedral = dihedral_deg * kPi / 180.0;
  p.airfoil = Airfoil::Naca4("0012", 60);
  p.root_leading_edge_body = Vec3(x_le, 0.0, z);
  p.mirror = true;
  WingOptions o = p.ToWingOptions();
  // Incidence as the whole wing's nose-up twist about each section's quarter chord.
  for (WingSection& s : o.sections) s.twist += incidence_deg * kPi / 180.0;
  o.chordwise_intervals = 8;
  o.spanwise_intervals = {6};
  return o;
}

// Edges used by one panel of component a and one of component b.
int SharedEdges(const Mesh& m, int a, int b) {
  std::map<std::pair<int, int>, std::vector<int>> owners;
  for (int p = 0; p < m.PanelCount(); ++p) {
    const auto& q = m.panels[p];
    for (int k = 0; k < 4; ++k) {
      const int i = q[k], j = q[(k + 1) % 4];
      if (i == j) continue;
      owners[{std::min(i, j), std::max(i, j)}].push_back(m.ComponentOf(p));
    }
  }
  int shared = 0;
  for (const auto& [edge, c] : owners) {
    EXPECT_EQ(c.size(), 2u) << "edge " << edge.first << "-" << edge.second;
    if (c.size() == 2 && ((c[0] == a && c[1] == b) || (c[0] == b && c[1] == a))) ++shared;
  }
  return shared;
}

void ExpectWatertight(const Mesh& m) {
  ASSERT_NO_THROW(CheckMesh(m));
  EXPECT_LT(ClosureResidual(m), 1e-12);
  std::vector<int> all;
  for (int c = 0; c < static_cast<int>(m.components.size()); ++c) all.push_back(c);
  EXPECT_GT(SurfaceVolume(m, all), 0.0);
  ASSERT_EQ(ClosedSurfaces(m).size(), 1u);
}

TEST(JunctionBuilder, MidHighAndLowWingsMakeOneWatertightSurface) {
  for (double z : {-0.3, 0.0, 0.3}) {
    SCOPED_TRACE(::testing::Message() << "wing z " << z);
    JunctionLayout layout;
    const Mesh m =
        JunctionBuilder(Body(), {Wing("wing", 3.0, z, 6.0, 2.0, 0.0, 0.0, 0.0)}).Build(&layout);
    ExpectWatertight(m);
    ASSERT_EQ(m.components.size(), 2u);
    // Both roots: 2n = 16 edges each side, shared between the fuselage and the wing.
    EXPECT_EQ(SharedEdges(m, 0, 1), 2 * 16);
    EXPECT_LT(layout.root_level_error[0], 1e-12);
    ASSERT_EQ(m.shedding_lines.size(), 2u);
    EXPECT_EQ(m.shedding_lines[0].name, "wing.te_left");
    EXPECT_EQ(m.shedding_lines[1].name, "wing.te_right");
    // The trailing edges end on the fuselage and reach the tips.
    const Vec3 root_te = m.nodes_body[m.shedding_lines[1].nodes.front()];
    const Fuselage f(Body());
    EXPECT_NEAR(f.Level(root_te), 0.0, 1e-12);
    EXPECT_NEAR(m.nodes_body[m.shedding_lines[1].nodes.back()].y(), 3.0, 1e-12);
    EXPECT_EQ(m.components[1].strips.size(), 12u);
  }
}

TEST(JunctionBuilder, AnhedralSweepAndIncidenceCanardWingBody) {
  // The paper's aircraft: a canard ahead, a wing with 2 deg 46' anhedral behind.
  const WingOptions canard = Wing("canard", 1.6, 0.25, 3.0, 1.0, 0.0, 45.0, 2.0);
  const WingOptions wing = Wing("wing", 3.3, -0.1, 6.0, 2.2, -(2.0 + 46.0 / 60.0), 50.0, 0.0);
  JunctionLayout layout;
  const Mesh m = JunctionBuilder(Body(), {canard, wing}).Build(&layout);
  ExpectWatertight(m);
  ASSERT_EQ(m.components.size(), 3u);
  EXPECT_EQ(SharedEdges(m, 0, 1), 32);
  EXPECT_EQ(SharedEdges(m, 0, 2), 32);
  EXPECT_EQ(SharedEdges(m, 1, 2), 0);
  EXPECT_EQ(m.shedding_lines.size(), 4u);
  // Exact mirror symmetry: every node off y = 0 has its image bit for bit.
  int unmatched = 0;
  for (const Vec3& p : m.nodes_body) {
    if (p.y() == 0.0) continue;
    bool found = false;
    for (const Vec3& q : m.nodes_body)
      found = found || (q.x() == p.x() && q.y() == -p.y() && q.z() == p.z());
    unmatched += found ? 0 : 1;
  }
  EXPECT_EQ(unmatched, 0);
}

TEST(JunctionBuilder, NamesWhatCannotJoin) {
  auto message = [](std::vector<WingOptions> wings) {
    try {
      JunctionBuilder(Body(), std::move(wings)).Build();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  WingOptions w = Wing("wing", 3.0, 0.0, 6.0, 2.0, 0.0, 0.0, 0.0);
  w.mirror = false;
  EXPECT_EQ(message({w}),
            "wing wing on fuselage fuselage: a wing on a fuselage must be mirrored (both halves)");
  EXPECT_EQ(
      message({Wing("wing", 3.0, 0.8, 6.0, 2.0, 0.0, 0.0, 0.0)}),
      "wing wing: root contour point 0 at (5, 0, 0.8) outside fuselage fuselage (the "
            "wing's root section, on y = 0, must lie inside the body for the wing to meet its "
            "side)");
  EXPECT_EQ(message({Wing("canard", 2.0, 0.0, 3.0, 1.5, 0.0, 0.0, 0.0),
                     Wing("wing", 3.0, 0.0, 6.0, 2.0, 0.0, 0.0, 0.0)}),
            "fuselage fuselage: wing canard and wing wing overlap in x (2 to 3.20038 and 3 to "
            "4.81355) at their roots: the roots on one fuselage must lie one behind the other");
}

}  // namespace
}  // namespace upanel

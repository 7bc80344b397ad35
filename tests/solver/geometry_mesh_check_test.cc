// MeshCheck: a valid cube, wing and sphere pass, and so do open thin sheets; each defect, made on
// purpose, is reported with the component, the panel and nodes, and what was expected.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "solver/geometry/body_of_revolution.h"
#include "solver/geometry/mesh_check.h"
#include "solver/geometry/wing_builder.h"

namespace upanel {
namespace {

// Unit cube, faces counter-clockwise seen from outside:
// 0 bottom, 1 top, 2 front (y = 0), 3 back (y = 1), 4 left (x = 0), 5 right (x = 1).
Mesh Cube() {
  Mesh m;
  m.nodes_body = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                  {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  m.panels = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 4, 7, 3}, {1, 2, 6, 5}};
  Component c;
  c.name = "cube";
  c.panel_count = 6;
  m.components.push_back(c);
  return m;
}

void Reverse(std::array<int, 4>* q) { std::reverse(q->begin(), q->end()); }

// The message CheckMesh throws, or "" when it passes.
std::string CheckMessage(const Mesh& m, const MeshCheckOptions& options = {}) {
  try {
    CheckMesh(m, options);
  } catch (const MeshError& e) {
    return e.what();
  }
  return "";
}

// A small untwisted wing: 4 intervals per surface, 2 strips, 3 TE nodes.
Mesh SmallWing() {
  WingPlanform p;
  p.span = 2.0;
  p.mirror = false;
  p.airfoil = Airfoil::Naca4("0012", 20);
  WingOptions o = p.ToWingOptions();
  o.chordwise_intervals = 4;
  o.spanwise_intervals = {2};
  return WingBuilder(o).Build();
}

TEST(CheckMesh, AcceptsValidClosedMeshes) {
  const Mesh cube = Cube();
  EXPECT_EQ(CheckMessage(cube), "");
  EXPECT_DOUBLE_EQ(ComponentVolume(cube, 0), 1.0);
  EXPECT_DOUBLE_EQ(ComponentArea(cube, 0), 6.0);
  EXPECT_EQ(CheckMessage(SmallWing()), "");
  Mesh aircraft = SmallWing();
  aircraft.Append(BodyOfRevolution::Sphere(0.5, 6, 8, Vec3(0.5, 0.0, -1.0)));
  aircraft.Append(cube);
  EXPECT_EQ(CheckMessage(aircraft), "");
}

TEST(CheckMesh, ReportsAZeroAreaPanel) {
  Mesh m = Cube();
  for (Vec3& x : m.nodes_body) x.z() = 0.0;  // flattened: the side faces collapse
  EXPECT_EQ(CheckMessage(m),
            "component 'cube' (0): panel 2 (nodes 0, 1, 5, 4) has area 0 m^2; expected at least "
            "1e-12 * (component size 1.41421 m)^2 = 2e-12 m^2 (collapsed or degenerate panel)");
}

TEST(CheckMesh, ReportsAnOpenBody) {
  Mesh m = Cube();
  m.panels.pop_back();  // no right face
  m.components[0].panel_count = 5;
  EXPECT_EQ(CheckMessage(m),
            "component 'cube' (0): edge 2 -> 1 of panel 0 (nodes 0, 3, 2, 1) is used by no other "
            "panel; expected a closed surface, every edge shared by exactly two panels (a missing "
            "panel, or nodes not shared)");
}

TEST(CheckMesh, ReportsUnsharedNodesAsAnOpenBody) {
  Mesh m = Cube();
  m.nodes_body.push_back(m.nodes_body[6]);  // a duplicate of node 6 used by the top face only
  m.panels[1][2] = 8;
  const std::string e = CheckMessage(m);
  EXPECT_NE(e.find("is used by no other panel"), std::string::npos) << e;
}

TEST(CheckMesh, ReportsAnEdgeSharedByThreePanels) {
  Mesh m = Cube();
  m.nodes_body.push_back({0.5, -1.0, 0.0});
  m.panels.push_back({0, 1, 8, 8});  // a fin on the bottom-front edge
  m.components[0].panel_count = 7;
  EXPECT_EQ(CheckMessage(m),
            "component 'cube' (0): edge 1 -> 0 is used by 3 panels (0, 2, 6); expected exactly "
            "two");
}

TEST(CheckMesh, ReportsAnInvertedPanel) {
  Mesh m = Cube();
  Reverse(&m.panels[1]);
  EXPECT_EQ(CheckMessage(m),
            "component 'cube' (0): panel 1 (nodes 7, 6, 5, 4) is inverted: it traverses each of "
            "its 4 edges in the same direction as the neighbour across it (panels 3, 5, 2, 4), "
            "so its normal disagrees with all of them; expected its nodes counter-clockwise seen "
            "from the fluid");
}

TEST(CheckMesh, ReportsInconsistentNormals) {
  Mesh m = Cube();
  Reverse(&m.panels[1]);  // top and front flipped together: consistent with each other only
  Reverse(&m.panels[2]);
  EXPECT_EQ(CheckMessage(m),
            "component 'cube' (0): panels 0 and 2 both traverse edge 1 -> 0 in the same "
            "direction, so their normals are inconsistent; expected opposite directions (nodes "
            "counter-clockwise seen from the fluid)");
}

TEST(CheckMesh, ReportsAnInsideOutComponent) {
  Mesh m = Cube();
  for (auto& q : m.panels) Reverse(&q);
  EXPECT_EQ(CheckMessage(m),
            "component 'cube' (0) encloses a negative volume (-1 m^3): its normals point into the "
            "body; expected nodes counter-clockwise seen from the fluid (reverse every panel's "
            "node order)");
  // The same for a generated body, in an aircraft where it is the second component.
  Mesh aircraft = SmallWing();
  Mesh sphere = BodyOfRevolution::Sphere(1.0, 8, 8, Vec3(0.0, 0.0, -3.0));
  for (auto& q : sphere.panels) q = {q[1], q[0], q[3], q[2]};  // reversed, repeated node kept last
  aircraft.Append(sphere);
  const std::string e = CheckMessage(aircraft);
  EXPECT_EQ(e.substr(0, 52), "component 'sphere' (1) encloses a negative volume (-") << e;
}

TEST(CheckMesh, ReportsStructuralErrors) {
  Mesh m = Cube();
  m.panels[3][1] = 12;
  EXPECT_EQ(CheckMessage(m),
            "mesh: panel 3 (nodes 3, 12, 6, 2) refers to node 12, but the mesh has 8 nodes");
  m = Cube();
  m.components[0].panel_count = 5;
  EXPECT_EQ(CheckMessage(m),
            "mesh: panel 5 belongs to no component; expected exactly one component");
  m = Cube();
  m.panels[0] = {0, 0, 2, 1};
  EXPECT_EQ(CheckMessage(m),
            "component 'cube' (0): panel 0 (nodes 0, 0, 2, 1) repeats node 0 in slots 0 and 1; a "
            "triangle must repeat its last node (i3 == i2 or i3 == i0) and no other");
  m = Cube();
  m.transpiration = {0.0, 0.1};
  EXPECT_EQ(CheckMessage(m),
            "mesh: transpiration has 2 values for 6 panels; expected one per panel or none");
}

TEST(CheckMesh, ReportsBrokenSheddingLines) {
  const Mesh good = SmallWing();
  const SheddingLine& te = good.shedding_lines[0];
  ASSERT_EQ(te.nodes.size(), 3u);

  Mesh m = good;
  m.shedding_lines[0].nodes[2] = 1000;
  EXPECT_EQ(CheckMessage(m),
            "shedding line 'wing.te' (0): nodes[2] = 1000 is out of range; the "
            "mesh has " +
                std::to_string(good.NodeCount()) + " nodes");
  m = good;
  m.shedding_lines[0].lower_panels[1] = -2;
  EXPECT_EQ(CheckMessage(m),
            "shedding line 'wing.te' (0): lower_panels[1] = -2 is out of range; "
            "the mesh has " +
                std::to_string(good.PanelCount()) + " panels");
  m = good;
  m.shedding_lines[0].upper_panels[0] = -1;
  EXPECT_EQ(CheckMessage(m),
            "shedding line 'wing.te' (0): upper_panels[0] = -1 is out of range; "
            "the mesh has " +
                std::to_string(good.PanelCount()) + " panels");
  m = good;
  m.shedding_lines[0].upper_panels.pop_back();
  EXPECT_EQ(CheckMessage(m),
            "shedding line 'wing.te' (0): has 3 nodes, 1 upper and 2 lower panels; expected at "
            "least 2 nodes and nodes.size() == upper_panels.size() + 1 == lower_panels.size() + 1");

  // The upper panel of edge 1 replaced by a panel one row forward of the TE.
  m = good;
  const int wrong = te.upper_panels[1] - 1;
  m.shedding_lines[0].upper_panels[1] = wrong;
  const auto& q = good.panels[wrong];
  EXPECT_EQ(CheckMessage(m),
            "shedding line 'wing.te' (0): edge 1 (nodes " + std::to_string(te.nodes[1]) + " -> " +
                std::to_string(te.nodes[2]) + "): upper panel " + std::to_string(wrong) +
                " (nodes " + std::to_string(q[0]) + ", " + std::to_string(q[1]) + ", " +
                std::to_string(q[2]) + ", " + std::to_string(q[3]) + ") does not contain the edge");

  // Upper and lower swapped: the edge is there but on the wrong side.
  m = good;
  std::swap(m.shedding_lines[0].upper_panels, m.shedding_lines[0].lower_panels);
  const std::string e = CheckMessage(m);
  const std::string expected_start =
      "shedding line 'wing.te' (0): edge 0 (nodes " + std::to_string(te.nodes[0]) + " -> " +
      std::to_string(te.nodes[1]) + "): upper panel " + std::to_string(te.lower_panels[0]);
  EXPECT_EQ(e.substr(0, expected_start.size()), expected_start) << e;
  EXPECT_NE(e.find("traverses the edge as " + std::to_string(te.nodes[1]) + " -> " +
                   std::to_string(te.nodes[0]) + "; expected " + std::to_string(te.nodes[0]) +
                   " -> " + std::to_string(te.nodes[1]) +
                   " so that the wake normal points to the upper side (upper and lower panels "
                   "swapped, or the nodes reversed)"),
            std::string::npos)
      << e;

  // Reversed node order is the same mistake seen from the other side.
  m = good;
  std::reverse(m.shedding_lines[0].nodes.begin(), m.shedding_lines[0].nodes.end());
  std::reverse(m.shedding_lines[0].upper_panels.begin(), m.shedding_lines[0].upper_panels.end());
  std::reverse(m.shedding_lines[0].lower_panels.begin(), m.shedding_lines[0].lower_panels.end());
  EXPECT_NE(CheckMessage(m).find("wake normal points to the upper side"), std::string::npos);
}

TEST(CheckMesh, SymmetryPlaneOptionAcceptsOnlyEdgesOnThePlane) {
  BodyOfRevolutionOptions o = BodyOfRevolution::EllipsoidOptions(1.0, 1.0, 6, 6);
  o.half = true;
  Mesh half = BodyOfRevolution(o).Build();
  MeshCheckOptions symmetric;
  symmetric.symmetry_plane_y0 = true;
  EXPECT_EQ(CheckMessage(half, symmetric), "");
  // Open the body elsewhere: that edge is still reported.
  half.panels.erase(half.panels.begin() + 8);
  half.components[0].panel_count -= 1;
  EXPECT_NE(CheckMessage(half, symmetric).find("is used by no other panel"), std::string::npos);
}

// A thin flat sheet: 3 intervals chordwise, 2 strips, 3 TE nodes.
Mesh SmallSheet() {
  WingPlanform p;
  p.name = "sheet";
  p.span = 2.0;
  p.mirror = false;
  p.thin = true;
  p.airfoil = Airfoil::FlatPlate();
  WingOptions o = p.ToWingOptions();
  o.chordwise_intervals = 3;
  o.spanwise_intervals = {2};
  return WingBuilder(o).Build();
}

TEST(CheckMesh, AcceptsAnOpenThinSheetAndItsSheetEdges) {
  const Mesh sheet = SmallSheet();
  ASSERT_TRUE(sheet.components[0].thin);
  EXPECT_EQ(CheckMessage(sheet), "");
  // Beside closed bodies, renumbered by Append (the -1 kept).
  Mesh aircraft = SmallWing();
  aircraft.Append(sheet);
  aircraft.Append(Cube());
  EXPECT_EQ(aircraft.shedding_lines[1].lower_panels, std::vector<int>(2, -1));
  EXPECT_EQ(CheckMessage(aircraft), "");
  // The same sheet as a closed component would be open.
  Mesh closed = sheet;
  closed.components[0].thin = false;
  EXPECT_NE(CheckMessage(closed).find("is used by no other panel"), std::string::npos);
}

TEST(CheckMesh, ThinSheetsStillFailOnZeroAreaNonManifoldAndFlippedPanels) {
  Mesh m = SmallSheet();
  m.panels[4] = {m.panels[4][0], m.panels[4][1], m.panels[4][1], m.panels[4][1]};
  EXPECT_NE(CheckMessage(m).find("repeats node"), std::string::npos);
  m = SmallSheet();
  m.nodes_body[m.panels[4][2]] = m.nodes_body[m.panels[4][1]];  // a collapsed panel edge...
  m.nodes_body[m.panels[4][3]] = m.nodes_body[m.panels[4][0]];  // ...and its opposite
  EXPECT_NE(CheckMessage(m).find("has area 0 m^2"), std::string::npos) << CheckMessage(m);
  m = SmallSheet();
  Reverse(&m.panels[1]);  // the middle panel of the first strip
  EXPECT_EQ(CheckMessage(m),
            "component 'sheet' (0): panel 1 (nodes 5, 6, 2, 1) is inverted: it traverses each of "
            "its 3 edges in the same direction as the neighbour across it (panels 4, 2, 0), so "
            "its normal disagrees with all of them; expected its nodes counter-clockwise seen "
            "from the fluid");
  m = SmallSheet();
  m.nodes_body.push_back({0.5, 0.5, 1.0});
  // A fin on the edge panels 1 and 2 share (panel 1's edge 2 -> 6), not on the open tip edge.
  m.panels.push_back({m.panels[1][1], m.panels[1][2], m.NodeCount() - 1, m.NodeCount() - 1});
  m.components[0].panel_count += 1;
  EXPECT_NE(CheckMessage(m).find("is used by 3 panels"), std::string::npos) << CheckMessage(m);
}

TEST(CheckMesh, ALowerPanelOfMinusOneBelongsOnlyToASheet) {
  const Mesh wing = SmallWing();
  Mesh m = wing;
  m.shedding_lines[0].lower_panels[1] = -1;
  EXPECT_EQ(CheckMessage(m),
            "shedding line 'wing.te' (0): lower_panels[1] = -1 (a sheet edge), but "
            "upper_panels[1] = " +
                std::to_string(wing.shedding_lines[0].upper_panels[1]) +
                " belongs to component 'wing' (0), which is not thin; expected the panel below "
                "the edge");

  // A thick wing's lower TE panel given as the lower side of a sheet edge.
  Mesh aircraft = wing;
  aircraft.Append(SmallSheet());
  const SheddingLine& sheet_te = aircraft.shedding_lines[1];
  aircraft.shedding_lines[1].lower_panels[0] = wing.shedding_lines[0].lower_panels[0];
  EXPECT_EQ(CheckMessage(aircraft),
            "shedding line 'sheet.te' (1): upper_panels[0] = " +
                std::to_string(sheet_te.upper_panels[0]) +
                " belongs to the thin component 'sheet' (1), but lower_panels[0] = " +
                std::to_string(wing.shedding_lines[0].lower_panels[0]) +
                "; expected -1 (a sheet edge has no lower panel)");

  // A sheet panel as the lower side of a thick wing's edge.
  aircraft = wing;
  aircraft.Append(SmallSheet());
  const int sheet_panel = aircraft.shedding_lines[1].upper_panels[0];
  aircraft.shedding_lines[0].lower_panels[0] = sheet_panel;
  EXPECT_EQ(CheckMessage(aircraft),
            "shedding line 'wing.te' (0): lower_panels[0] = " + std::to_string(sheet_panel) +
                " belongs to the thin component 'sheet' (1); a sheet panel can only be an upper "
                "panel (its normal points to the upper side)");
}

TEST(CheckMesh, ASheetEdgeMustRunForwardAlongTheLine) {
  Mesh m = SmallSheet();
  SheddingLine& te = m.shedding_lines[0];
  std::reverse(te.nodes.begin(), te.nodes.end());
  std::reverse(te.upper_panels.begin(), te.upper_panels.end());
  EXPECT_NE(CheckMessage(m).find("so that the wake normal points to the upper side"),
            std::string::npos)
      << CheckMessage(m);
}

TEST(CheckMesh, TrianglesOfAPointedTipPass) {
  WingPlanform p;
  p.name = "delta";
  p.span = 1.0;
  p.root_chord = 2.0;
  p.taper_ratio = 0.0;
  p.le_sweep = std::atan(4.0);
  p.thin = true;
  p.airfoil = Airfoil::FlatPlate();
  WingOptions o = p.ToWingOptions();
  o.chordwise_intervals = 12;  // thin cosine-spaced slivers at the apex side of the tip
  o.spanwise_intervals = {10};
  o.spanwise_spacing = Spacing::kCosine;
  const Mesh m = WingBuilder(o).Build();
  EXPECT_EQ(CheckMessage(m), "");
  EXPECT_NEAR(ComponentArea(m, 0), 1.0, 1e-12);
}

}  // namespace
}  // namespace upanel

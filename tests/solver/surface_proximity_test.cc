// SurfaceProximity: the wake's near-surface treatment. A node inside a closed body is put back
// outside at the standoff, a node near the surface takes its velocity at the standoff above its
// nearest point, nodes further away are left alone, and a sheet keeps a node on its own side.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/geometry/body_of_revolution.h"
#include "solver/wake/surface_proximity.h"

namespace upanel {
namespace {

TEST(SurfaceProximity, PutsNodesInsideABodyBackOutAndLeavesDistantOnesAlone) {
  const Mesh sphere = BodyOfRevolution::Sphere(1.0, 16, 24);
  const std::vector<Panel> panels = BuildPanels(sphere, sphere.nodes_body);
  const SurfaceProximity near(panels, std::vector<bool>(panels.size(), true), 0.5);
  double largest = 0.0;
  for (const Panel& p : panels) largest = std::max(largest, 0.5 * std::sqrt(p.area));
  const Vec3 dir = Vec3(0.3, -0.5, 0.8).normalized();
  int moved = 0;
  const Vec3 out = near.PushedOut(0.99 * dir, &moved);  // just inside
  EXPECT_EQ(moved, 1);
  EXPECT_GT(out.norm(), 1.0 - 0.01);                     // outside the (inscribed) panels
  const SurfaceProximity::Near n = near.Nearest(out);
  EXPECT_GT(n.panel >= 0 ? n.distance : largest, 0.0);
  EXPECT_EQ(near.PushedOut(2.0 * dir), 2.0 * dir);       // far away: untouched
  EXPECT_EQ(near.EvaluationPoint(2.0 * dir), 2.0 * dir);
  // Near the surface outside: the velocity is taken at the standoff above the nearest point.
  const Vec3 x = 1.001 * dir;
  const Vec3 e = near.EvaluationPoint(x);
  const SurfaceProximity::Near ne = near.Nearest(x);
  ASSERT_GE(ne.panel, 0);
  EXPECT_NEAR((e - ne.closest).norm(), 0.5 * std::sqrt(panels[ne.panel].area), 1e-12);
  EXPECT_GT((e - ne.closest).dot(panels[ne.panel].normal), 0.0);
}

TEST(SurfaceProximity, ASheetKeepsANodeOnItsOwnSide) {
  Panel plate = Panel::FromCorners({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)});
  const std::vector<Panel> panels = {plate};
  const SurfaceProximity near(panels, {false}, 0.2);
  const double standoff = 0.2 * std::sqrt(plate.area);
  const Vec3 below(0.5, 0.5, -0.01), above(0.5, 0.5, 0.01);
  EXPECT_NEAR(near.EvaluationPoint(below).z(), -standoff, 1e-12);
  EXPECT_NEAR(near.EvaluationPoint(above).z(), standoff, 1e-12);
  EXPECT_EQ(near.PushedOut(below), below);  // no inside to leave
  EXPECT_EQ(near.EvaluationPoint(Vec3(0.5, 0.5, 0.5)), Vec3(0.5, 0.5, 0.5));
}

TEST(SurfaceProximity, AStepThroughASheetStopsOnTheSideItCameFrom) {
  const Panel plate = Panel::FromCorners({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)});
  const std::vector<Panel> panels = {plate};
  const SurfaceProximity sheet(panels, {false}, 0.2);
  const double standoff = 0.2;
  int moved = 0;
  // Down through the plate at (0.3, 0.6): stopped a standoff above the crossing.
  const Vec3 kept = sheet.KeptOnSide(Vec3(0.2, 0.6, 0.1), Vec3(0.4, 0.6, -0.1), &moved);
  EXPECT_EQ(moved, 1);
  EXPECT_NEAR((kept - Vec3(0.3, 0.6, standoff)).norm(), 0.0, 1e-12);
  // Up through it from below: stopped below.
  EXPECT_NEAR(sheet.KeptOnSide(Vec3(0.5, 0.5, -0.05), Vec3(0.5, 0.5, 0.3)).z(), -standoff, 1e-12);
  // Beside the plate, or not reaching it, or starting on it (a shedding edge's row): untouched.
  EXPECT_EQ(sheet.KeptOnSide(Vec3(1.2, 0.5, 0.1), Vec3(1.3, 0.5, -0.1), &moved), Vec3(1.3, 0.5, -0.1));
  EXPECT_EQ(sheet.KeptOnSide(Vec3(0.5, 0.5, 0.3), Vec3(0.5, 0.5, 0.01)), Vec3(0.5, 0.5, 0.01));
  EXPECT_EQ(sheet.KeptOnSide(Vec3(1.0, 0.5, 0.0), Vec3(1.2, 0.5, -0.1)), Vec3(1.2, 0.5, -0.1));
  EXPECT_EQ(moved, 1);
  // A thick body's panels are PushedOut's business, not this.
  const SurfaceProximity body(panels, {true}, 0.2);
  EXPECT_EQ(body.KeptOnSide(Vec3(0.2, 0.6, 0.1), Vec3(0.4, 0.6, -0.1)), Vec3(0.4, 0.6, -0.1));
  // KeptOff: closer than the standoff to the sheet, a node goes to it on its own side.
  int off = 0;
  EXPECT_NEAR((sheet.KeptOff(Vec3(0.3, 0.4, 0.05), &off) - Vec3(0.3, 0.4, standoff)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((sheet.KeptOff(Vec3(0.3, 0.4, -0.05), &off) - Vec3(0.3, 0.4, -standoff)).norm(), 0.0, 1e-12);
  EXPECT_EQ(sheet.KeptOff(Vec3(0.3, 0.4, 0.25), &off), Vec3(0.3, 0.4, 0.25));
  EXPECT_EQ(off, 2);
}

}  // namespace
}  // namespace upanel

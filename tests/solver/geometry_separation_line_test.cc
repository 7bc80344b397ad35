// TraceSeparationLine (solver/geometry/separation_line.h): user-given separation lines give the
// very shedding lines the wing builder makes for its leading edges (thin and thick), and points
// or paths the method cannot shed from are refused with the point and the reason.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "solver/case_io/case_file.h"
#include "solver/geometry/separation_line.h"

namespace upanel {
namespace {

const std::string kDelta = std::string(UPANEL_TEST_DATA_DIR) + "/cases/delta_ar1_leading_edge.yaml";
const std::string kWing = std::string(UPANEL_TEST_DATA_DIR) + "/cases/coarse_wing.yaml";

void ExpectSameLine(const SheddingLine& traced, const SheddingLine& built) {
  EXPECT_EQ(traced.nodes, built.nodes) << built.name;
  EXPECT_EQ(traced.upper_panels, built.upper_panels) << built.name;
  EXPECT_EQ(traced.lower_panels, built.lower_panels) << built.name;
  EXPECT_TRUE(traced.separation);
}

// The thin AR 1 delta: 8 spanwise panels a side on a 0.5 m span, LE at x = 4 |y|. The builder's
// two lines run from each tip to the first LE node off the plane; given in either direction, the
// traced line runs the way the LE panels traverse their edges.
TEST(SeparationLine, AThinDeltasLeadingEdgesAreTheBuildersLines) {
  const Mesh built = LoadCase(kDelta).mesh;
  const Mesh plain = LoadCase(kDelta, {"geometry.0.wing.shedding=[trailing_edge]"}).mesh;
  ASSERT_EQ(built.shedding_lines.size(), 3u);
  ASSERT_EQ(plain.shedding_lines.size(), 1u);
  const SheddingLine right =
      TraceSeparationLine(plain, 0, {Vec3(1, 0.25, 0), Vec3(0.125, 0.03125, 0)}, "delta.sep0");
  const SheddingLine right_reversed =
      TraceSeparationLine(plain, 0, {Vec3(0.125, 0.03125, 0), Vec3(1, 0.25, 0)}, "delta.sep0");
  const SheddingLine left =
      TraceSeparationLine(plain, 0, {Vec3(0.125, -0.03125, 0), Vec3(1, -0.25, 0)}, "delta.sep1");
  ExpectSameLine(right, built.shedding_lines[1]);
  ExpectSameLine(right_reversed, built.shedding_lines[1]);
  ExpectSameLine(left, built.shedding_lines[2]);
  EXPECT_EQ(right.name, "delta.sep0");
}

// A thick NACA 0012 wing: each half of its leading edge, tip to the first node off the plane,
// traced through three points, is the line the builder sheds with `leading_edge` (upper panels
// the upper surface's, lower the lower's).
TEST(SeparationLine, AThickWingsLeadingEdgesAreTheBuildersLines) {
  const Mesh built = LoadCase(kWing, {"geometry.0.wing.shedding=[trailing_edge, leading_edge]"}).mesh;
  const Mesh plain = LoadCase(kWing).mesh;
  int found = 0;
  for (const SheddingLine& le : built.shedding_lines) {
    if (le.name != "wing.le_right" && le.name != "wing.le_left") continue;
    ++found;
    const Vec3 first = built.nodes_body[le.nodes.front()], last = built.nodes_body[le.nodes.back()];
    ExpectSameLine(TraceSeparationLine(plain, 0, {first, 0.5 * (first + last), last}, "wing.sep0"), le);
  }
  EXPECT_EQ(found, 2);
}

std::string Refusal(const Mesh& mesh, const std::vector<Vec3>& points, int* point) {
  try {
    TraceSeparationLine(mesh, 0, points, "x");
  } catch (const SeparationLineError& e) {
    *point = e.point();
    return e.what();
  }
  return "";
}

TEST(SeparationLine, RefusesWhatCannotShed) {
  const Mesh delta = LoadCase(kDelta, {"geometry.0.wing.shedding=[trailing_edge]"}).mesh;
  int point = -2;
  // Off the mesh: the point, its distance and the tolerance.
  EXPECT_EQ(Refusal(delta, {Vec3(1, 0.25, 0), Vec3(0.125, 0.05, 0)}, &point),
            "expected a point within 0.0115065 m of a node of 'delta' (a tenth of the node's mean "
            "edge length), got [0.125, 0.05, 0], 0.01875 m from the nearest node [0.125, 0.03125, 0]");
  EXPECT_EQ(point, 1);
  // Across the sheet, from the tip to the apex's chord line.
  EXPECT_EQ(Refusal(delta, {Vec3(1, 0.25, 0), Vec3(0.5, 0, 0)}, &point),
            "expected free edges of the sheet (a leading edge, a tip): a thin wing separates only "
            "from those, got edge 0 of the line, [1, 0.25, 0] -> [0.9375, 0.21875, 0], inside the "
            "sheet");
  EXPECT_EQ(point, -1);
  // Along the trailing edge, which sheds already.
  EXPECT_NE(Refusal(delta, {Vec3(1, 0.25, 0), Vec3(1, -0.25, 0)}, &point)
                .find("on another shedding line already"),
            std::string::npos);
  EXPECT_NE(Refusal(delta, {Vec3(1, 0.25, 0)}, &point).find("at least two points"), std::string::npos);
  EXPECT_NE(Refusal(delta, {Vec3(1, 0.25, 0), Vec3(1, 0.25, 1e-4)}, &point).find("the same node"),
            std::string::npos);
  EXPECT_EQ(point, 1);
}

}  // namespace
}  // namespace upanel

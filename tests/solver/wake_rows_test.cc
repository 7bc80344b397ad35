// A wake split by rows (WakeOptions::potential_rows): its young rows as doublet panels
// (Wake::PanelsFrom with per-line end rows) and its older rows as a vortex lattice of their own
// (Wake::SegmentsFrom, closed along their youngest edge) are the same wake. Checked on two
// sheets, twisted and of uneven strengths, off the sheets: the panels' velocity plus the older
// lattice's equals the whole wake's segments to round-off; and a line whose first velocity row
// is past its oldest gives no segments while its panels all come back.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "solver/kernels/panel_kernels.h"
#include "solver/wake/wake.h"

namespace upanel {
namespace {

Wake TwoTwistedSheets() {
  Wake wake(2);
  auto edge = [](double x, double y0, double twist) {
    std::vector<Vec3> nodes;
    for (int k = 0; k <= 3; ++k) {
      const double y = y0 + 0.4 * k;
      nodes.emplace_back(x, y, twist * y * y);
    }
    return nodes;
  };
  wake.Start(0, edge(0.0, 0.1, 0.0));
  wake.Start(1, edge(0.0, -1.4, 0.0));
  for (int step = 1; step <= 6; ++step) {
    // Each older row further back and more twisted (the nodes of every row are moved).
    std::vector<Vec3> nodes = wake.Nodes();
    for (Vec3& x : nodes) x += Vec3(0.3, 0.0, 0.02 * x.y());
    wake.SetNodes(nodes);
    wake.Shed(0, edge(0.0, 0.1, 0.0));
    wake.Shed(1, edge(0.0, -1.4, 0.0));
    wake.SetNewestStrengths(0, {0.5 + 0.1 * step, 1.0 - 0.05 * step * step, 0.3});
    wake.SetNewestStrengths(1, {-0.2 * step, 0.7, 0.1 + 0.2 * step});
  }
  return wake;
}

Vec3 SegmentVelocity(const std::vector<VortexSegment>& segments, const Vec3& x) {
  Vec3 v = Vec3::Zero();
  for (const VortexSegment& s : segments) v += s.gamma * VortexSegmentVelocity(s.a, s.b, x, 0.0);
  return v;
}

TEST(WakeRows, YoungRowsAsPanelsAndOlderRowsAsTheirOwnLatticeAreTheWholeWake) {
  const Wake wake = TwoTwistedSheets();
  ASSERT_EQ(wake.sheets()[0].PanelRows(), 6);
  const std::vector<int> first_velocity_row = {2, 4};
  std::vector<Panel> young;
  std::vector<double> young_mu;
  wake.PanelsFrom(0, &young, &young_mu, first_velocity_row);
  ASSERT_EQ(young.size(), (2u + 4u) * 3u);
  const std::vector<VortexSegment> older = wake.SegmentsFrom(first_velocity_row);
  const std::vector<VortexSegment> whole = wake.Segments(0);
  for (const Vec3& x : {Vec3(0.35, 0.5, 0.3), Vec3(1.0, -0.9, -0.2), Vec3(2.2, 0.0, 0.05),
                        Vec3(-0.5, 1.3, 0.4)}) {
    Vec3 split = SegmentVelocity(older, x);
    for (size_t p = 0; p < young.size(); ++p) split += young_mu[p] * DoubletVelocity(young[p], x);
    const Vec3 reference = SegmentVelocity(whole, x);
    EXPECT_LT((split - reference).norm(), 1e-12 * reference.norm()) << x.transpose();
    // The older lattice alone is not the whole (the split is not trivially all one part).
    EXPECT_GT((SegmentVelocity(older, x) - reference).norm(), 1e-3 * reference.norm());
  }
}

TEST(WakeRows, ALineWhoseVelocityRowsArePastItsOldestKeepsEveryPanel) {
  const Wake wake = TwoTwistedSheets();
  const int past = std::numeric_limits<int>::max();
  std::vector<Panel> panels;
  std::vector<double> mu;
  wake.PanelsFrom(1, &panels, &mu, {past, 3});
  EXPECT_EQ(panels.size(), (5u + 2u) * 3u);
  // Line 0 gives no segments; line 1 its rows 3-5: 3 rows x 4 streamwise, 4 node rows x 3 spanwise.
  EXPECT_EQ(wake.SegmentsFrom({past, 3}).size(), 3u * 4u + 4u * 3u);
  EXPECT_TRUE(wake.SegmentsFrom({past, past}).empty());
  // Empty end rows: every row, as before.
  wake.PanelsFrom(1, &panels, &mu);
  EXPECT_EQ(panels.size(), 2u * 5u * 3u);
}

}  // namespace
}  // namespace upanel

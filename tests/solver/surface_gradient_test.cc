// SurfaceGradient on meshes where the answer is known exactly: a field linear in the distance
// along the surface has a gradient of that slope along the surface, also across a sharp fold
// (the thin-nose case of issue 7, where straight centroid distances are far shorter than the
// surface arc), on a stretched grid, on interior and boundary panels alike.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "solver/geometry/mesh_topology.h"
#include "solver/geometry/panel.h"
#include "solver/loads/surface_gradient.h"

namespace upanel {
namespace {

// A sheet folded along the y axis: arc coordinate s (negative on the lower half), position
// (|s| cos b, y, s sin b), so the two halves meet at an angle 2b (b = 5 deg: a 10-degree wedge).
struct FoldedSheet {
  Mesh mesh;
  std::vector<double> s_centroid;  // arc coordinate of each panel's centroid
  double half_angle = 0.0;
};

FoldedSheet MakeFoldedSheet(double half_angle) {
  // Stretched in s (cosine-like: small panels at the fold), uniform in y.
  const std::vector<double> s = {-1.0, -0.55, -0.22, -0.06, 0.0, 0.05, 0.2, 0.5, 1.0};
  const std::vector<double> y = {0.0, 0.3, 0.6, 0.9, 1.2};
  FoldedSheet f;
  f.half_angle = half_angle;
  for (double si : s)
    for (double yj : y)
      f.mesh.nodes_body.emplace_back(std::abs(si) * std::cos(half_angle), yj,
                                     si * std::sin(half_angle));
  const int ny = static_cast<int>(y.size());
  for (size_t i = 0; i + 1 < s.size(); ++i) {
    for (int j = 0; j + 1 < ny; ++j) {
      const int a = static_cast<int>(i) * ny + j, b = a + ny;
      f.mesh.panels.push_back({a, a + 1, b + 1, b});
      f.s_centroid.push_back(0.5 * (s[i] + s[i + 1]));
    }
  }
  Component c;
  c.name = "sheet";
  c.panel_count = f.mesh.PanelCount();
  f.mesh.components.push_back(c);
  return f;
}

TEST(SurfaceGradient, LinearInArcLengthIsExactAcrossASharpFold) {
  const FoldedSheet f = MakeFoldedSheet(5.0 * kPi / 180.0);
  const MeshTopology topology(f.mesh);
  const std::vector<Panel> panels = BuildPanels(f.mesh, f.mesh.nodes_body);
  const SurfaceGradient gradient(f.mesh, topology, panels);
  Eigen::VectorXd mu(f.mesh.PanelCount());
  for (int i = 0; i < f.mesh.PanelCount(); ++i) mu(i) = 2.0 * f.s_centroid[i] + 0.5;
  for (int i = 0; i < f.mesh.PanelCount(); ++i) {
    const double sign = f.s_centroid[i] > 0.0 ? 1.0 : -1.0;
    const Vec3 along(sign * std::cos(f.half_angle), 0.0, std::sin(f.half_angle));  // d x / d s
    const Vec3 g = gradient.At(i, mu);
    EXPECT_NEAR((g - 2.0 * along).norm(), 0.0, 1e-10) << "panel " << i << " s " << f.s_centroid[i];
  }
}

TEST(SurfaceGradient, LinearAlongTheFoldAndTheTwoFieldsAdd) {
  const FoldedSheet f = MakeFoldedSheet(20.0 * kPi / 180.0);
  const MeshTopology topology(f.mesh);
  const std::vector<Panel> panels = BuildPanels(f.mesh, f.mesh.nodes_body);
  const SurfaceGradient gradient(f.mesh, topology, panels);
  Eigen::VectorXd mu(f.mesh.PanelCount());
  for (int i = 0; i < f.mesh.PanelCount(); ++i)
    mu(i) = -0.7 * panels[i].centroid.y() + 1.5 * f.s_centroid[i];
  for (int i = 0; i < f.mesh.PanelCount(); ++i) {
    const double sign = f.s_centroid[i] > 0.0 ? 1.0 : -1.0;
    const Vec3 along(sign * std::cos(f.half_angle), 0.0, std::sin(f.half_angle));
    const Vec3 expected = -0.7 * Vec3::UnitY() + 1.5 * along;
    EXPECT_NEAR((gradient.At(i, mu) - expected).norm(), 0.0, 1e-10) << "panel " << i;
  }
}

TEST(SurfaceGradient, BoundaryPanelsUseTheQuadraticFitAndInteriorOnesDoNot) {
  const FoldedSheet f = MakeFoldedSheet(5.0 * kPi / 180.0);
  const MeshTopology topology(f.mesh);
  const std::vector<Panel> panels = BuildPanels(f.mesh, f.mesh.nodes_body);
  const SurfaceGradient gradient(f.mesh, topology, panels);
  // 8 x 4 panels: 20 on the sheet's edge have an open edge, the 12 inside do not; of the 20, the
  // 4 corners reach only 5 panels in two rings (fewer than the 6 a 5-term fit needs with one to
  // spare) and take the linear fit.
  int quadratic = 0;
  for (int i = 0; i < f.mesh.PanelCount(); ++i) quadratic += gradient.Quadratic(i);
  EXPECT_EQ(quadratic, 16);
  // The stencil of a panel next to the fold reaches across it at the arc distance.
  const int i = 3 * 4 + 1;  // s in [-0.06, 0], second row in y
  const auto& ids = gradient.StencilIds(i);
  const auto& off = gradient.StencilOffsets(i);
  bool found = false;
  for (size_t k = 0; k < ids.size(); ++k) {
    if (ids[k] == i + 4) {  // across the fold, s in [0, 0.05]
      EXPECT_NEAR(off[k].norm(), 0.03 + 0.025, 1e-12);
      found = true;
    }
  }
  EXPECT_TRUE(found);
}


// A flat square cut into triangles over a jittered grid (no two centroid lines cross an edge at
// its midpoint): an interior triangle with two full rings of neighbours takes the free-constant
// quadratic fit, exact for a quadratic field, where the plane through its three edge neighbours
// (the previous form) is off by the curvature times the stencil's size.
TEST(SurfaceGradient, InteriorTrianglesAreExactForAQuadraticField) {
  const int n = 8;
  Mesh mesh;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const bool edge = i == 0 || j == 0 || i == n || j == n;
      // A fixed jitter of up to 0.2 of a cell, deterministic in (i, j).
      const double dx = edge ? 0.0 : 0.2 * std::sin(12.9898 * i + 78.233 * j);
      const double dy = edge ? 0.0 : 0.2 * std::cos(39.3468 * i + 11.135 * j);
      mesh.nodes_body.emplace_back((i + dx) / n, (j + dy) / n, 0.0);
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const int a = i * (n + 1) + j, b = a + n + 1;  // a, a + 1 along y; b, b + 1 the next x
      mesh.panels.push_back({a, b, b + 1, b + 1});
      mesh.panels.push_back({a, b + 1, a + 1, a + 1});
    }
  }
  Component c;
  c.name = "square";
  c.panel_count = mesh.PanelCount();
  mesh.components.push_back(c);
  const MeshTopology topology(mesh);
  const std::vector<Panel> panels = BuildPanels(mesh, mesh.nodes_body);
  const SurfaceGradient gradient(mesh, topology, panels);
  auto field = [](const Vec3& x) {
    return 0.3 + 1.5 * x.x() - 0.7 * x.y() + 2.0 * x.x() * x.x() - 1.2 * x.x() * x.y() +
           0.8 * x.y() * x.y();
  };
  Eigen::VectorXd mu(mesh.PanelCount());
  for (int i = 0; i < mesh.PanelCount(); ++i) mu(i) = field(panels[i].centroid);
  int fitted = 0;
  double worst = 0.0;
  for (int i = 0; i < mesh.PanelCount(); ++i) {
    const Vec3 x = panels[i].centroid;
    // Two rings of neighbours all round: away from the square's edges by two cells.
    if (x.x() < 2.5 / n || x.x() > 1.0 - 2.5 / n || x.y() < 2.5 / n || x.y() > 1.0 - 2.5 / n)
      continue;
    ASSERT_GE(gradient.StencilIds(i).size(), 9u) << "panel " << i;
    const Vec3 exact(1.5 + 4.0 * x.x() - 1.2 * x.y(), -0.7 - 1.2 * x.x() + 1.6 * x.y(), 0.0);
    worst = std::max(worst, (gradient.At(i, mu) - exact).norm());
    ++fitted;
  }
  EXPECT_EQ(fitted, 18);  // the 3 x 3 cells in the middle
  EXPECT_LT(worst, 1e-10);
}

}  // namespace
}  // namespace upanel

// SheetLattice: the tangency points of a thin sheet's panels (the lumped-vortex lattice that ends
// at the trailing edge) and where each panel's doublet sits; thick panels keep their centroids.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/geometry/sheet_lattice.h"
#include "solver/geometry/wing_builder.h"

namespace upanel {
namespace {

Mesh FlatSheet(int chordwise, Spacing spacing, double sweep = 0.0, double taper = 1.0) {
  WingPlanform p;
  p.span = 4.0;
  p.root_chord = 1.0;
  p.taper_ratio = taper;
  p.le_sweep = sweep;
  p.airfoil = Airfoil::FlatPlate();
  p.thin = true;
  p.mirror = true;
  WingOptions o = p.ToWingOptions();
  o.chordwise_intervals = chordwise;
  o.chordwise_spacing = spacing;
  o.spanwise_intervals = {6};
  return WingBuilder(o).Build();
}

// Uniform panels h: the elements solve h = 3 L_k / 4 + L_{k+1} / 4 from L_{N-1} = 4 h / 3, so the
// trailing-edge panel's tangency point is at 2/3 of it and its doublet at the trailing edge.
TEST(SheetLattice, UniformStripFollowsTheLumpedVortexRecursion) {
  const int n = 5;
  const Mesh mesh = FlatSheet(n, Spacing::kUniform);
  const std::vector<Panel> panels = BuildPanels(mesh, mesh.nodes_body);
  const SheetLattice lattice(mesh, panels);
  const Strip& strip = mesh.components[0].strips[2];
  const double h = 1.0 / n;
  std::vector<double> element(n);
  element[n - 1] = 4.0 * h / 3.0;
  for (int k = n - 2; k >= 0; --k) element[k] = 4.0 / 3.0 * (h - element[k + 1] / 4.0);
  for (int k = 0; k < n; ++k) {
    const int id = strip.panels[k];
    const double x_lead = k * h;
    EXPECT_NEAR(lattice.collocation_body(id).x(), x_lead + 0.5 * element[k], 1e-12) << k;
    EXPECT_NEAR(lattice.collocation_body(id).y(), panels[id].centroid.y(), 1e-12) << k;
    EXPECT_NEAR(lattice.collocation_body(id).z(), 0.0, 1e-12) << k;
    EXPECT_NEAR(panels[id].centroid.x() + lattice.doublet_offset_body(id).x(),
                x_lead + 0.75 * element[k], 1e-12) << k;
  }
  EXPECT_NEAR(lattice.collocation_body(strip.panels[n - 1]).x(), 1.0 - h / 3.0, 1e-12);
  EXPECT_NEAR(panels[strip.panels[n - 1]].centroid.x() +
                  lattice.doublet_offset_body(strip.panels[n - 1]).x(), 1.0, 1e-12);
}

// On a swept, tapered, cosine-spaced sheet every tangency point lies inside its own panel (the
// chordwise midline is measured between the shared edges, not from the area centroid).
TEST(SheetLattice, PointsStayInsideSweptTaperedPanels) {
  const Mesh mesh = FlatSheet(24, Spacing::kCosine, std::atan(2.0), 0.2);
  const std::vector<Panel> panels = BuildPanels(mesh, mesh.nodes_body);
  const SheetLattice lattice(mesh, panels);
  for (int i = 0; i < mesh.PanelCount(); ++i) {
    const Panel& p = panels[i];
    const Vec3 local = p.ToLocal(lattice.collocation_body(i));
    // Inside the projected quadrilateral: on the inner side of each of its edges.
    for (int e = 0; e < 4; ++e) {
      const Vec2 a = p.local[e], b = p.local[(e + 1) % 4];
      const Vec2 d = b - a, r = Vec2(local.x(), local.y()) - a;
      EXPECT_GT(d.x() * r.y() - d.y() * r.x(), 0.0) << "panel " << i << " edge " << e;
    }
  }
}

TEST(SheetLattice, ThickPanelsKeepTheirCentroids) {
  WingPlanform p;
  p.airfoil = Airfoil::Naca4("0012", 20);
  WingOptions o = p.ToWingOptions();
  o.chordwise_intervals = 6;
  o.spanwise_intervals = {4};
  const Mesh mesh = WingBuilder(o).Build();
  const std::vector<Panel> panels = BuildPanels(mesh, mesh.nodes_body);
  const SheetLattice lattice(mesh, panels);
  for (int i = 0; i < mesh.PanelCount(); ++i) {
    EXPECT_EQ(lattice.collocation_body(i), panels[i].centroid);
    EXPECT_EQ(lattice.doublet_offset_body(i), Vec3::Zero());
  }
}

}  // namespace
}  // namespace upanel

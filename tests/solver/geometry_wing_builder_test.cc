// WingBuilder: counts, areas and volumes against analytic values, exact mirror symmetry, closure
// (CheckMesh), the trailing-edge shedding line's orientation and the strips; for thin wings the
// sheet's normals, its mean line, pointed tips and the sheet shedding-line convention.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

#include "solver/geometry/mesh_check.h"
#include "solver/geometry/wing_builder.h"

namespace upanel {
namespace {

// Section area of the closed-TE NACA 00xx thickness polynomial, per t c^2:
// 10 * (0.2969 * 2/3 - 0.1260/2 - 0.3516/3 + 0.2843/4 - 0.1036/5).
constexpr double kNacaClosedAreaPerTc2 = 0.6808833333;
// The same with the open-TE coefficient -0.1015, the usual textbook 0.685 t c^2.
constexpr double kNacaOpenAreaPerTc2 = 0.6850833333;

WingPlanform RectangularPlanform(double span, double chord) {
  WingPlanform p;
  p.name = "wing";
  p.span = span;
  p.root_chord = chord;
  p.airfoil = Airfoil::Naca4("0012", 100);
  p.mirror = true;
  return p;
}

// AR 6 rectangular NACA 0012 wing, 24 intervals per surface, 12 spanwise per half.
Mesh RectangularWing() {
  WingOptions o = RectangularPlanform(6.0, 1.0).ToWingOptions();
  o.chordwise_intervals = 24;
  o.spanwise_intervals = {12};
  return WingBuilder(o).Build();
}

Vec3 VectorArea(const Mesh& m, int p) {
  const auto& q = m.panels[p];
  const auto& x = m.nodes_body;
  return 0.5 * (x[q[2]] - x[q[0]]).cross(x[q[3]] - x[q[1]]);
}

// Area of the mesh projected on the x-y plane, counting upper and lower surfaces once.
double ProjectedPlanformArea(const Mesh& m) {
  double a = 0.0;
  for (int p = 0; p < m.PanelCount(); ++p) a += std::abs(VectorArea(m, p).z());
  return 0.5 * a;
}

// Polygon area and perimeter of a closed contour in (x, z).
double ContourArea(const std::vector<Vec2>& c) {
  double a = 0.0;
  for (size_t i = 0; i + 1 < c.size(); ++i) a += c[i].x() * c[i + 1].y() - c[i + 1].x() * c[i].y();
  return 0.5 * std::abs(a);
}
double ContourLength(const std::vector<Vec2>& c) {
  double l = 0.0;
  for (size_t i = 0; i + 1 < c.size(); ++i) l += (c[i + 1] - c[i]).norm();
  return l;
}

bool Contains(const std::array<int, 4>& q, int a, int b) {
  for (int k = 0; k < 4; ++k) {
    if ((q[k] == a && q[(k + 1) % 4] == b) || (q[k] == b && q[(k + 1) % 4] == a)) return true;
  }
  return false;
}

TEST(WingBuilder, RectangularWingHasOneRingOfPanelsPerStripPlusTwoTipCaps) {
  const Mesh m = RectangularWing();
  // 24 strips of 2 * 24 panels, and two caps of 24 panels each.
  EXPECT_EQ(m.PanelCount(), 24 * 48 + 2 * 24);
  EXPECT_EQ(m.NodeCount(), 25 * 48);  // 25 stations, TE node shared by both surfaces
  ASSERT_EQ(m.components.size(), 1u);
  EXPECT_EQ(m.components[0].name, "wing");
  EXPECT_TRUE(m.components[0].lifting);
  EXPECT_EQ(m.components[0].first_panel, 0);
  EXPECT_EQ(m.components[0].panel_count, m.PanelCount());
  ASSERT_EQ(m.shedding_lines.size(), 1u);
  EXPECT_EQ(m.shedding_lines[0].name, "wing.te");
}

TEST(WingBuilder, ClosedWingsPassMeshCheck) {
  EXPECT_NO_THROW(CheckMesh(RectangularWing()));

  WingPlanform p = RectangularPlanform(8.0, 1.2);
  p.taper_ratio = 0.4;
  p.le_sweep = 0.5;
  p.dihedral = 0.1;
  p.tip_twist = -0.08;
  p.airfoil = Airfoil::Naca4("2412", 80);
  WingOptions o = p.ToWingOptions();
  o.spanwise_spacing = Spacing::kCosine;
  EXPECT_NO_THROW(CheckMesh(WingBuilder(o).Build()));

  o.chordwise_intervals = 2;  // the coarsest allowed: each cap is two triangles
  o.spanwise_intervals = {1};
  EXPECT_NO_THROW(CheckMesh(WingBuilder(o).Build()));
}

TEST(WingBuilder, WettedAreaIsSectionPerimeterTimesSpanPlusTipCaps) {
  const Mesh m = RectangularWing();
  // The discrete contour is the one the builder uses; the analytic one is a 4000-interval NACA
  // contour. Upper/lower panels are planar rectangles, caps planar, so the discrete area is
  // exact: b * P_h + 2 * A_h.
  const std::vector<Vec2> discrete =
      Airfoil::Naca4("0012", 100).Resampled(24, Spacing::kCosine).points;
  const double exact_discrete = 6.0 * ContourLength(discrete) + 2.0 * ContourArea(discrete);
  EXPECT_NEAR(ComponentArea(m, 0), exact_discrete, 1e-10 * exact_discrete);

  const std::vector<Vec2> fine = Airfoil::Naca4("0012", 4000).points;
  const double analytic = 6.0 * ContourLength(fine) + 2.0 * kNacaClosedAreaPerTc2 * 0.12;
  EXPECT_NEAR(ComponentArea(m, 0) / analytic, 1.0, 5e-4);
  // Raymer's rule of thumb for the exposed surface without the tips, S_wet = S (1.977 +
  // 0.52 t/c) with the planform S = b c, within 1 %.
  double surface = 0.0;
  for (const Strip& s : m.components[0].strips) {
    for (int p : s.panels) surface += VectorArea(m, p).norm();
  }
  EXPECT_NEAR(surface / (6.0 * (1.977 + 0.52 * 0.12)), 1.0, 0.01);
  // Pinned (24 cosine intervals per surface).
  EXPECT_NEAR(ComponentArea(m, 0), 12.39562, 1e-5);
}

TEST(WingBuilder, ProjectedPlanformAreaIsTheTrapezoid) {
  EXPECT_NEAR(ProjectedPlanformArea(RectangularWing()), 6.0, 1e-12);

  WingPlanform p = RectangularPlanform(8.0, 1.2);
  p.taper_ratio = 0.4;
  p.le_sweep = 0.5;
  p.dihedral = 0.1;
  WingOptions o = p.ToWingOptions();
  o.spanwise_intervals = {5};
  const Mesh tapered = WingBuilder(o).Build();
  EXPECT_NEAR(ProjectedPlanformArea(tapered), p.PlanformArea(), 1e-12 * p.PlanformArea());

  // Twist shortens the projected chord by cos(twist): for a linear twist to 0.1 rad the area is
  // c_r * b * (about 0.998); 0.5 % tolerance.
  p.tip_twist = 0.1;
  const Mesh twisted = WingBuilder(p.ToWingOptions()).Build();
  EXPECT_NEAR(ProjectedPlanformArea(twisted) / p.PlanformArea(), 1.0, 5e-3);
}

TEST(WingBuilder, MirroredWingIsExactlySymmetric) {
  WingPlanform p = RectangularPlanform(8.0, 1.2);
  p.taper_ratio = 0.4;
  p.le_sweep = 0.5;
  p.dihedral = 0.1;
  p.tip_twist = -0.08;
  p.airfoil = Airfoil::Naca4("2412", 80);
  WingOptions o = p.ToWingOptions();
  o.spanwise_intervals = {7};
  o.spanwise_spacing = Spacing::kCosine;
  const Mesh m = WingBuilder(o).Build();

  std::set<std::array<double, 3>> nodes;
  for (const Vec3& x : m.nodes_body) nodes.insert({x.x(), x.y(), x.z()});
  EXPECT_EQ(nodes.size(), m.nodes_body.size());  // no duplicated nodes
  int on_plane = 0;
  for (const Vec3& x : m.nodes_body) {
    EXPECT_EQ(nodes.count({x.x(), -x.y(), x.z()}), 1u) << "no mirror node for " << x.transpose();
    if (x.y() == 0.0) ++on_plane;
  }
  EXPECT_EQ(on_plane, 2 * o.chordwise_intervals);  // only the shared root section

  // Every panel has a mirror panel, and their vector areas mirror to round-off.
  std::map<std::set<int>, int> by_nodes;
  auto mirror_node = [&](int i) {
    const Vec3& x = m.nodes_body[i];
    for (int j = 0; j < m.NodeCount(); ++j) {
      const Vec3& y = m.nodes_body[j];
      if (y.x() == x.x() && y.y() == -x.y() && y.z() == x.z()) return j;
    }
    return -1;
  };
  std::vector<int> mirror_of(m.NodeCount());
  for (int i = 0; i < m.NodeCount(); ++i) mirror_of[i] = mirror_node(i);
  for (int p = 0; p < m.PanelCount(); ++p) {
    by_nodes[std::set<int>(m.panels[p].begin(), m.panels[p].end())] = p;
  }
  double force_y = 0.0, scale = 0.0;
  for (int p = 0; p < m.PanelCount(); ++p) {
    std::set<int> mirrored;
    for (int i : m.panels[p]) mirrored.insert(mirror_of[i]);
    ASSERT_EQ(by_nodes.count(mirrored), 1u) << "panel " << p << " has no mirror panel";
    const Vec3 a = VectorArea(m, p), b = VectorArea(m, by_nodes[mirrored]);
    EXPECT_NEAR(a.y(), -b.y(), 1e-15);
    EXPECT_NEAR(a.x(), b.x(), 1e-15);
    // A y force of a symmetric pressure (here p = x + z^2) cancels to round-off.
    const Vec3 c = 0.25 * (m.nodes_body[m.panels[p][0]] + m.nodes_body[m.panels[p][1]] +
                           m.nodes_body[m.panels[p][2]] + m.nodes_body[m.panels[p][3]]);
    force_y += (c.x() + c.z() * c.z()) * a.y();
    scale += std::abs((c.x() + c.z() * c.z()) * a.y());
  }
  EXPECT_LT(std::abs(force_y), 1e-14 * scale);
}

TEST(WingBuilder, RectangularNaca0012WingEnclosesSectionAreaTimesSpan) {
  const Mesh m = RectangularWing();
  const double v = ComponentVolume(m, 0);
  // The textbook estimate 0.685 t c^2 b (open-TE polynomial) within 1 %; the closed-TE
  // polynomial (0.6809) within 0.5 % (the inscribed 24-interval polygon loses 0.32 %).
  EXPECT_NEAR(v / (kNacaOpenAreaPerTc2 * 0.12 * 6.0), 1.0, 0.01);
  EXPECT_NEAR(v / (kNacaClosedAreaPerTc2 * 0.12 * 6.0), 1.0, 5e-3);
  // Exactly the discrete section's area times the span (prisms of planar panels).
  const std::vector<Vec2> section =
      Airfoil::Naca4("0012", 100).Resampled(24, Spacing::kCosine).points;
  EXPECT_NEAR(v, ContourArea(section) * 6.0, 1e-12);
  EXPECT_NEAR(v, 0.488661, 1e-6);  // pinned
}

TEST(WingBuilder, TaperedSweptWingVolumeIsSectionAreaTimesIntegralOfChordSquared) {
  // Linear chord and LE between two similar sections: every y-cut is the section scaled by c(y),
  // so V = A_section * integral c^2 dy = A * (b/2) c_r^2 (1 + l + l^2) / 3 per half, exactly.
  WingPlanform p = RectangularPlanform(8.0, 1.2);
  p.taper_ratio = 0.4;
  p.le_sweep = 0.5;
  p.dihedral = 0.1;
  WingOptions o = p.ToWingOptions();
  o.chordwise_intervals = 20;
  o.spanwise_intervals = {3};
  const Mesh m = WingBuilder(o).Build();
  const double a = ContourArea(p.airfoil.Resampled(20, Spacing::kCosine).points);
  const double l = p.taper_ratio;
  const double expected = 2.0 * a * 4.0 * 1.2 * 1.2 * (1.0 + l + l * l) / 3.0;
  EXPECT_NEAR(ComponentVolume(m, 0), expected, 1e-12 * expected);
}

TEST(WingBuilder, TrailingEdgeLineRunsTipToTipWithAnUpwardWakeNormal) {
  const Mesh m = RectangularWing();
  const SheddingLine& te = m.shedding_lines[0];
  ASSERT_EQ(te.nodes.size(), 25u);
  ASSERT_EQ(te.upper_panels.size(), 24u);
  ASSERT_EQ(te.lower_panels.size(), 24u);
  EXPECT_EQ(m.nodes_body[te.nodes.front()], Vec3(1.0, -3.0, 0.0));
  EXPECT_EQ(m.nodes_body[te.nodes.back()], Vec3(1.0, 3.0, 0.0));
  const Vec3 d(0.5, 0.0, 0.0);
  for (size_t k = 0; k + 1 < te.nodes.size(); ++k) {
    const Vec3& a = m.nodes_body[te.nodes[k]];
    const Vec3& b = m.nodes_body[te.nodes[k + 1]];
    EXPECT_EQ(a.x(), 1.0);
    EXPECT_GT(b.y(), a.y());
    // Wake panel (a, a + d, b + d, b): n = (p3 - p1) x (p4 - p2) points up.
    const Vec3 n = ((b + d) - a).cross(b - (a + d));
    EXPECT_GT(n.z(), 0.0) << "edge " << k;
    EXPECT_NEAR(n.normalized().z(), 1.0, 1e-12);
    EXPECT_TRUE(Contains(m.panels[te.upper_panels[k]], te.nodes[k], te.nodes[k + 1]));
    EXPECT_TRUE(Contains(m.panels[te.lower_panels[k]], te.nodes[k], te.nodes[k + 1]));
    EXPECT_GT(VectorArea(m, te.upper_panels[k]).z(), 0.0);  // upper TE panel faces up
    EXPECT_LT(VectorArea(m, te.lower_panels[k]).z(), 0.0);
  }
}

TEST(WingBuilder, StripsCoverEveryPanelButTheTipCaps) {
  const Mesh m = RectangularWing();
  const std::vector<Strip>& strips = m.components[0].strips;
  ASSERT_EQ(strips.size(), 24u);
  std::vector<int> uses(m.PanelCount(), 0);
  double width = 0.0;
  for (size_t k = 0; k < strips.size(); ++k) {
    const Strip& s = strips[k];
    ASSERT_EQ(s.panels.size(), 48u);
    for (int p : s.panels) ++uses[p];
    EXPECT_NEAR(s.span_station, -3.0 + 0.25 * (k + 0.5), 1e-12);
    EXPECT_NEAR(s.width, 0.25, 1e-12);
    EXPECT_EQ(s.chord, 1.0);
    EXPECT_NEAR((s.leading_edge_body - Vec3(0.0, s.span_station, 0.0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((s.trailing_edge_body - Vec3(1.0, s.span_station, 0.0)).norm(), 0.0, 1e-12);
    width += s.width;
    // Chordwise order lower TE -> LE -> upper TE: the lower panels face down, the upper up, and
    // neighbours in the list share an edge.
    for (int i = 0; i < 48; ++i) {
      const double nz = VectorArea(m, s.panels[i]).z();
      const double facing = i < 24 ? -1.0 : 1.0;  // the first 24 are the lower surface
      EXPECT_GT(facing * nz, 0.0) << "strip " << k << " panel " << i;
      if (i > 0) {
        const auto& a = m.panels[s.panels[i - 1]];
        const auto& b = m.panels[s.panels[i]];
        int shared = 0;
        for (int x : a) shared += std::count(b.begin(), b.end(), x);
        EXPECT_EQ(shared, 2);
      }
    }
    const int te = m.shedding_lines[0].nodes[k];
    EXPECT_NE(std::count(m.panels[s.panels.front()].begin(), m.panels[s.panels.front()].end(), te),
              0);
    EXPECT_NE(std::count(m.panels[s.panels.back()].begin(), m.panels[s.panels.back()].end(), te),
              0);
  }
  EXPECT_NEAR(width, 6.0, 1e-12);
  // Every panel in at most one strip; those in none are the tip caps, planar and facing +-y.
  int caps = 0;
  for (int p = 0; p < m.PanelCount(); ++p) {
    EXPECT_LE(uses[p], 1);
    if (uses[p] == 0) {
      ++caps;
      const Vec3 n = VectorArea(m, p).normalized();
      EXPECT_NEAR(std::abs(n.y()), 1.0, 1e-12);
      for (int i : m.panels[p]) EXPECT_EQ(std::abs(m.nodes_body[i].y()), 3.0);
      const double c = 0.25 * (m.nodes_body[m.panels[p][0]].y() + m.nodes_body[m.panels[p][2]].y() +
                               m.nodes_body[m.panels[p][1]].y() + m.nodes_body[m.panels[p][3]].y());
      EXPECT_GT(n.y() * c, 0.0) << "cap panel " << p << " faces inwards";
    }
  }
  EXPECT_EQ(caps, 48);
}

TEST(WingBuilder, TipCapsOfAStronglyCamberedSectionAreConvex) {
  // Caps join upper and lower points of the same index, which sit at different x on a cambered
  // section; they must still be convex polygons (no bow ties), outward and planar.
  WingPlanform p = RectangularPlanform(2.0, 1.0);
  p.airfoil = Airfoil::Naca4("6409", 200);
  WingOptions o = p.ToWingOptions();
  o.chordwise_intervals = 24;
  o.spanwise_intervals = {2};
  const Mesh m = WingBuilder(o).Build();
  ASSERT_NO_THROW(CheckMesh(m));
  for (int k = m.PanelCount() - 48; k < m.PanelCount(); ++k) {
    const auto& q = m.panels[k];
    const int corners = q[2] == q[3] ? 3 : 4;
    const Vec3 n = VectorArea(m, k);
    for (int j = 0; j < corners; ++j) {
      const Vec3& a = m.nodes_body[q[j]];
      const Vec3& b = m.nodes_body[q[(j + 1) % corners]];
      const Vec3& c = m.nodes_body[q[(j + 2) % corners]];
      EXPECT_GT((b - a).cross(c - b).dot(n), 0.0) << "cap panel " << k << " corner " << j;
      EXPECT_EQ(a.y(), m.nodes_body[q[0]].y());
    }
  }
}

TEST(WingBuilder, PlanformPlacesTheTipByTaperSweepDihedralAndTwist) {
  WingPlanform p = RectangularPlanform(10.0, 2.0);
  p.taper_ratio = 0.5;
  p.le_sweep = 0.3;
  p.dihedral = 0.05;
  p.tip_twist = 0.1;
  p.root_leading_edge_body = Vec3(1.0, 0.0, 0.5);
  const WingOptions o = p.ToWingOptions();
  ASSERT_EQ(o.sections.size(), 2u);
  EXPECT_TRUE(o.mirror);
  const WingSection& tip = o.sections[1];
  EXPECT_NEAR(
      (tip.leading_edge_body - Vec3(1.0 + 5.0 * std::tan(0.3), 5.0, 0.5 + 5.0 * std::tan(0.05)))
          .norm(),
      0.0, 1e-12);
  EXPECT_EQ(tip.chord, 1.0);
  EXPECT_EQ(tip.twist, 0.1);
  EXPECT_EQ(o.sections[0].twist, 0.0);

  const Mesh m = WingBuilder(o).Build();
  const Strip& outer = m.components[0].strips.back();
  // Nose-up twist about the quarter chord lifts the LE and lowers the TE.
  EXPECT_GT(outer.leading_edge_body.z(), outer.trailing_edge_body.z());
  EXPECT_GT(outer.span_station, 0.0);
  EXPECT_LT(outer.span_station, 5.0);
  // The outermost strip's chord and twist follow the linear distributions at its centre.
  const double eta = outer.span_station / 5.0;
  EXPECT_NEAR(outer.chord, 2.0 * (1.0 - 0.5 * eta), 1e-12);
  const Vec3 chord_line = outer.trailing_edge_body - outer.leading_edge_body;
  EXPECT_NEAR(std::atan2(-chord_line.z(), chord_line.x()), 0.1 * eta, 2e-3);
}

TEST(WingBuilder, SectionsRunningToNegativeYGiveTheSameOrientation) {
  // A port wing described root to tip towards -y, not mirrored.
  WingOptions o;
  o.name = "port";
  WingSection root, tip;
  root.airfoil = tip.airfoil = Airfoil::Naca4("2412", 60);
  root.leading_edge_body = Vec3(0.0, -0.5, 0.0);
  tip.leading_edge_body = Vec3(0.3, -4.0, 0.2);
  tip.chord = 0.6;
  o.sections = {root, tip};
  o.spanwise_intervals = {6};
  const Mesh m = WingBuilder(o).Build();
  EXPECT_NO_THROW(CheckMesh(m));
  EXPECT_GT(ComponentVolume(m, 0), 0.0);
  const SheddingLine& te = m.shedding_lines[0];
  EXPECT_LT(m.nodes_body[te.nodes.front()].y(), m.nodes_body[te.nodes.back()].y());
  EXPECT_LT(m.components[0].strips.front().span_station,
            m.components[0].strips.back().span_station);
}

TEST(WingBuilder, MultiSectionWingBlendsAirfoilsAndStaysClosed) {
  WingOptions o;
  o.name = "kinked";
  WingSection root, kink, tip;
  root.airfoil = Airfoil::Naca4("0015", 100);
  kink.airfoil = Airfoil::Naca4("2412", 40);
  tip.airfoil = Airfoil::Naca4("0009", 70);
  kink.leading_edge_body = Vec3(0.4, 2.0, 0.0);
  kink.chord = 0.8;
  tip.leading_edge_body = Vec3(1.0, 5.0, 0.4);
  tip.chord = 0.4;
  tip.twist = -0.05;
  o.sections = {root, kink, tip};
  o.spanwise_intervals = {4, 6};
  o.mirror = true;
  const Mesh m = WingBuilder(o).Build();
  EXPECT_NO_THROW(CheckMesh(m));
  EXPECT_EQ(m.components[0].strips.size(), 20u);
  EXPECT_EQ(m.shedding_lines[0].nodes.size(), 21u);
  // The kink section is a station: strips 13 and 14 (5 and 6 to port) meet at y = 2, each with
  // the mean of its stations' chords (kink 0.8; 0.85 inboard, 0.8 - 0.4 / 6 outboard).
  const std::vector<Strip>& strips = m.components[0].strips;
  EXPECT_NEAR(strips[13].span_station, 1.75, 1e-12);
  EXPECT_NEAR(strips[14].span_station, 2.25, 1e-12);
  EXPECT_NEAR(strips[5].span_station, -2.25, 1e-12);
  EXPECT_NEAR(strips[13].chord, 0.825, 1e-12);
  EXPECT_NEAR(strips[14].chord, 0.8 - 0.2 / 6.0, 1e-12);
  // Strip width is measured in the y-z plane: the outboard segment rises 0.4 over 3.
  EXPECT_NEAR(strips[14].width, std::hypot(0.5, 0.4 / 6.0), 1e-12);
}

TEST(WingBuilder, OpenTrailingEdgeAirfoilIsClosedBySharingTheMidpoint) {
  // A NACA 0012 with a 0.5 % chord TE gap (the open-TE polynomial), as a Selig file would give.
  Airfoil a = Airfoil::Naca4("0012", 60);
  const int le = a.LeadingEdgeIndex();
  for (int i = 0; i < static_cast<int>(a.points.size()); ++i) {
    a.points[i].y() += (i < le ? 1.0 : -1.0) * 0.0025 * a.points[i].x();
  }
  WingPlanform p = RectangularPlanform(4.0, 1.0);
  p.airfoil = a;
  WingOptions o = p.ToWingOptions();
  o.spanwise_intervals = {3};
  const Mesh m = WingBuilder(o).Build();
  EXPECT_NO_THROW(CheckMesh(m));
  const Vec3& te = m.nodes_body[m.shedding_lines[0].nodes[2]];
  EXPECT_NEAR(te.z(), 0.0, 1e-15);
  EXPECT_NEAR(te.x(), 1.0, 1e-15);
}

TEST(WingBuilder, BladeBuiltAlongYCanBeRotatedIntoPlace) {
  WingOptions o;
  o.name = "blade";
  WingSection root, tip;
  root.airfoil = tip.airfoil = Airfoil::Naca4("0012", 60);
  root.leading_edge_body = Vec3(-0.025, 0.2, 0.0);
  root.chord = 0.1;
  root.twist = 0.3;
  tip.leading_edge_body = Vec3(-0.025, 1.0, 0.0);
  tip.chord = 0.1;
  tip.twist = 0.1;
  o.sections = {root, tip};
  o.spanwise_intervals = {8};
  Mesh m = WingBuilder(o).Build();
  const double r_mid = m.components[0].strips[3].span_station;
  // Swing the blade about z to point along -x, as a rotor at azimuth 90 degrees would.
  m.Transform(Eigen::AngleAxisd(0.5 * kPi, Vec3::UnitZ()).toRotationMatrix(), Vec3::Zero(),
              Vec3(0.0, 0.0, 1.0));
  EXPECT_NO_THROW(CheckMesh(m));
  EXPECT_EQ(m.components[0].strips[3].span_station, r_mid);  // still the radius
  EXPECT_NEAR(m.components[0].strips[3].leading_edge_body.x(), -r_mid, 0.02);
}

TEST(WingOptions, InvalidOptionsNameTheField) {
  WingOptions good = RectangularPlanform(6.0, 1.0).ToWingOptions();
  std::string error;
  ASSERT_TRUE(good.IsValid(&error)) << error;

  auto message = [](WingOptions o) {
    std::string e;
    EXPECT_FALSE(o.IsValid(&e));
    return e;
  };
  WingOptions o = good;
  o.name = "";
  EXPECT_EQ(message(o), "name must not be empty");
  o = good;
  o.sections.pop_back();
  EXPECT_EQ(message(o), "sections: need at least 2, got 1");
  o = good;
  o.sections[1].chord = -0.5;
  EXPECT_EQ(message(o), "sections[1].chord must be >= 0 and finite, got -0.5");
  o = good;
  o.sections[1].twist = 2.0;
  EXPECT_EQ(message(o), "sections[1].twist must be within (-pi/2, pi/2) rad, got 2");
  o = good;
  o.sections[0].airfoil.points.resize(3);
  EXPECT_EQ(message(o), "sections[0].airfoil ('NACA 0012') needs at least 5 contour points, got 3");
  o = good;
  o.sections[1].airfoil.points.front().y() += 0.05;
  EXPECT_EQ(message(o),
            "sections[1].airfoil ('NACA 0012') has a trailing-edge gap of 0.05 "
            "chord; the builder closes gaps up to 0.02 chord");
  o = good;
  o.chordwise_intervals = 1;
  EXPECT_EQ(message(o), "chordwise_intervals must be at least 2, got 1");
  o = good;
  o.spanwise_intervals = {3, 4};
  EXPECT_EQ(message(o),
            "spanwise_intervals: need one value per segment (1) or a single value, got 2");
  o = good;
  o.spanwise_intervals = {0};
  EXPECT_EQ(message(o), "spanwise_intervals[0] must be at least 1, got 0");
  o = good;
  o.sections[0].leading_edge_body.y() = 0.1;
  EXPECT_EQ(message(o),
            "sections[0].leading_edge_body.y must be 0 when mirror is set (the root "
            "lies on the symmetry plane), got 0.1");
  o = good;
  o.mirror = false;
  o.sections.push_back(o.sections[1]);
  o.sections[2].leading_edge_body.y() = 2.0;
  EXPECT_EQ(message(o),
            "sections[2].leading_edge_body.y (2) must be strictly greater than "
            "sections[1]'s (3): sections lie in planes y = const, so y must be "
            "strictly monotonic");
  EXPECT_THROW(WingBuilder{o}, std::invalid_argument);
}

TEST(WingPlanform, InvalidPlanformsNameTheField) {
  auto message = [](WingPlanform p) {
    std::string e;
    EXPECT_FALSE(p.IsValid(&e));
    return e;
  };
  WingPlanform p = RectangularPlanform(6.0, 1.0);
  std::string error;
  ASSERT_TRUE(p.IsValid(&error)) << error;
  p.taper_ratio = 0.0;  // a pointed tip, thick or thin
  EXPECT_TRUE(p.IsValid(&error)) << error;
  p.thin = true;
  EXPECT_TRUE(p.IsValid(&error)) << error;
  p.taper_ratio = -0.1;
  EXPECT_EQ(message(p), "taper_ratio must be >= 0 and finite (0: a pointed tip), got -0.1");
  p = RectangularPlanform(-1.0, 1.0);
  EXPECT_EQ(message(p), "span must be positive and finite, got -1");
  p = RectangularPlanform(6.0, 1.0);
  p.le_sweep = 1.6;
  EXPECT_EQ(message(p), "le_sweep must be within (-pi/2, pi/2) rad, got 1.6");
  p = RectangularPlanform(6.0, 1.0);
  p.root_leading_edge_body.y() = 0.5;
  EXPECT_EQ(message(p), "root_leading_edge_body.y must be 0 when mirror is set, got 0.5");
}

// --- thin wings ------------------------------------------------------------------------------

WingPlanform ThinPlanform(double span, double chord, const Airfoil& airfoil) {
  WingPlanform p = RectangularPlanform(span, chord);
  p.airfoil = airfoil;
  p.thin = true;
  return p;
}

// The AR 1 delta of the lead's checks: b = c / 2, a pointed tip at the root's TE (LE sweep
// atan(4 / AR)), so the TE is straight and the area b c / 2.
WingPlanform ThinDelta(double chord) {
  WingPlanform p = ThinPlanform(0.5 * chord, chord, Airfoil::FlatPlate());
  p.name = "delta";
  p.taper_ratio = 0.0;
  p.le_sweep = std::atan(4.0);
  return p;
}

TEST(ThinWing, FlatRectangularWingIsOneSheetOfUpwardPanels) {
  WingOptions o = ThinPlanform(6.0, 1.5, Airfoil::FlatPlate()).ToWingOptions();
  o.chordwise_intervals = 10;
  o.spanwise_intervals = {7};
  const Mesh m = WingBuilder(o).Build();
  EXPECT_EQ(m.PanelCount(), 10 * 14);  // chordwise x spanwise, no tip caps
  EXPECT_EQ(m.NodeCount(), 11 * 15);
  ASSERT_EQ(m.components.size(), 1u);
  EXPECT_TRUE(m.components[0].thin);
  EXPECT_TRUE(m.components[0].lifting);
  EXPECT_EQ(m.components[0].panel_count, m.PanelCount());
  for (int p = 0; p < m.PanelCount(); ++p) {
    const Vec3 n = VectorArea(m, p).normalized();
    EXPECT_EQ(n, Vec3(0.0, 0.0, 1.0)) << "panel " << p;
  }
  for (const Vec3& x : m.nodes_body) EXPECT_EQ(x.z(), 0.0);
  EXPECT_NO_THROW(CheckMesh(m));
  const double area = 6.0 * 1.5;
  EXPECT_NEAR(ComponentArea(m, 0), area, 1e-12 * area);
}

TEST(ThinWing, TheSheetAndItsWakeAreOneOrientedSheetAtTheTrailingEdge) {
  WingOptions o = ThinPlanform(4.0, 1.0, Airfoil::Naca4("2412", 60)).ToWingOptions();
  o.chordwise_intervals = 6;
  o.spanwise_intervals = {3};
  const Mesh m = WingBuilder(o).Build();
  ASSERT_EQ(m.shedding_lines.size(), 1u);
  const SheddingLine& te = m.shedding_lines[0];
  EXPECT_EQ(te.name, "wing.te");
  ASSERT_EQ(te.nodes.size(), 7u);
  ASSERT_EQ(te.upper_panels.size(), 6u);
  ASSERT_EQ(te.lower_panels.size(), 6u);
  const Vec3 d(0.5, 0.0, 0.0);
  for (size_t k = 0; k + 1 < te.nodes.size(); ++k) {
    EXPECT_EQ(te.lower_panels[k], -1);
    const Vec3& a = m.nodes_body[te.nodes[k]];
    const Vec3& b = m.nodes_body[te.nodes[k + 1]];
    EXPECT_EQ(a.x(), 1.0);
    EXPECT_EQ(a.z(), 0.0);  // the mean line ends on the chord line
    EXPECT_GT(b.y(), a.y());
    // The TE panel runs nodes[k] -> nodes[k+1], the wake panel back: one oriented sheet.
    const auto& q = m.panels[te.upper_panels[k]];
    bool forward = false;
    for (int j = 0; j < 4; ++j) forward |= q[j] == te.nodes[k] && q[(j + 1) % 4] == te.nodes[k + 1];
    EXPECT_TRUE(forward) << "edge " << k;
    EXPECT_EQ(te.upper_panels[k], m.components[0].strips[k].panels.back());
    const Vec3 n = ((b + d) - a).cross(b - (a + d));
    EXPECT_NEAR(n.normalized().z(), 1.0, 1e-12) << "edge " << k;
    EXPECT_GT(VectorArea(m, te.upper_panels[k]).z(), 0.0);
  }
  EXPECT_NO_THROW(CheckMesh(m));
}

TEST(ThinWing, StripsRunFromTheLeadingEdgeToTheTrailingEdge) {
  WingPlanform p = ThinPlanform(8.0, 1.2, Airfoil::Naca4("4412", 40));
  p.taper_ratio = 0.5;
  p.le_sweep = 0.3;
  p.dihedral = 0.1;
  p.tip_twist = -0.05;
  WingOptions o = p.ToWingOptions();
  o.chordwise_intervals = 8;
  o.spanwise_intervals = {4};
  const Mesh m = WingBuilder(o).Build();
  EXPECT_NO_THROW(CheckMesh(m));
  const std::vector<Strip>& strips = m.components[0].strips;
  ASSERT_EQ(strips.size(), 8u);
  std::vector<int> uses(m.PanelCount(), 0);
  for (const Strip& s : strips) {
    ASSERT_EQ(s.panels.size(), 8u);
    for (int q : s.panels) ++uses[q];
    // The first panel touches the LE, the last the TE: their centres' x order says so.
    auto centre_x = [&](int q) {
      double x = 0.0;
      for (int i : m.panels[q]) x += 0.25 * m.nodes_body[i].x();
      return x;
    };
    for (size_t i = 1; i < s.panels.size(); ++i) {
      EXPECT_GT(centre_x(s.panels[i]), centre_x(s.panels[i - 1]));
    }
    EXPECT_GT(VectorArea(m, s.panels.front()).z(), 0.0);
  }
  for (int u : uses) EXPECT_EQ(u, 1);
  // Strip geometry as on the closed wing of the same planform.
  WingPlanform thick = p;
  thick.thin = false;
  WingOptions to = thick.ToWingOptions();
  to.chordwise_intervals = 8;
  to.spanwise_intervals = {4};
  const Mesh closed = WingBuilder(to).Build();
  for (size_t k = 0; k < strips.size(); ++k) {
    const Strip& a = strips[k];
    const Strip& b = closed.components[0].strips[k];
    EXPECT_EQ(a.span_station, b.span_station);
    EXPECT_EQ(a.chord, b.chord);
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.leading_edge_body, b.leading_edge_body);
    EXPECT_EQ(a.trailing_edge_body, b.trailing_edge_body);
  }
}

TEST(ThinWing, CamberedSheetLiesOnTheAnalyticMeanLine) {
  WingOptions o = ThinPlanform(3.0, 1.0, Airfoil::Naca4("2412", 30)).ToWingOptions();
  o.chordwise_intervals = 20;
  o.spanwise_intervals = {2};
  const Mesh m = WingBuilder(o).Build();
  const double mc = 0.02, pc = 0.4;
  for (const Vec3& x : m.nodes_body) {
    const double s = x.x();
    const double zc = s < pc ? mc / (pc * pc) * (2.0 * pc * s - s * s)
                             : mc / ((1.0 - pc) * (1.0 - pc)) * ((1.0 - 2.0 * pc) + 2.0 * pc * s - s * s);
    EXPECT_NEAR(x.z(), zc, 1e-12) << "node at x = " << s;
  }
  // Cosine chordwise spacing, as the closed wing's surfaces: fine at the LE and the TE.
  const std::vector<double> t = SpacingParameters(20, Spacing::kCosine);
  for (int i = 0; i <= 20; ++i) EXPECT_EQ(m.nodes_body[i].x(), t[i]);
  EXPECT_NO_THROW(CheckMesh(m));
  for (int p = 0; p < m.PanelCount(); ++p) EXPECT_GT(VectorArea(m, p).z(), 0.0);
}

TEST(ThinWing, AspectRatioOneDeltaComesToAPointAtTheTip) {
  const double c = 2.0;
  const WingPlanform p = ThinDelta(c);
  std::string error;
  ASSERT_TRUE(p.IsValid(&error)) << error;
  WingOptions o = p.ToWingOptions();
  o.chordwise_intervals = 8;
  o.spanwise_intervals = {6};
  const Mesh m = WingBuilder(o).Build();
  ASSERT_NO_THROW(CheckMesh(m));
  EXPECT_EQ(m.PanelCount(), 8 * 12);
  EXPECT_EQ(m.NodeCount(), 9 * 11 + 2);  // the two tips are one node each
  const double b = 0.5 * c;
  EXPECT_NEAR(ComponentArea(m, 0), b * c / 2.0, 1e-12 * b * c / 2.0);
  EXPECT_NEAR(p.PlanformArea(), b * c / 2.0, 1e-15);
  // The outermost strips are triangles (i3 == i2), the rest quadrilaterals, all facing up.
  const std::vector<Strip>& strips = m.components[0].strips;
  ASSERT_EQ(strips.size(), 12u);
  for (size_t k = 0; k < strips.size(); ++k) {
    const bool tip = k == 0 || k + 1 == strips.size();
    for (int q : strips[k].panels) {
      const auto& n = m.panels[q];
      EXPECT_EQ(n[2] == n[3], tip) << "strip " << k << " panel " << q;
      EXPECT_NEAR(VectorArea(m, q).normalized().z(), 1.0, 1e-12);
    }
  }
  // The tips are the TE corners: the shedding line ends there.
  const SheddingLine& te = m.shedding_lines[0];
  ASSERT_EQ(te.nodes.size(), 13u);
  EXPECT_NEAR((m.nodes_body[te.nodes.front()] - Vec3(c, -0.5 * b, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((m.nodes_body[te.nodes.back()] - Vec3(c, 0.5 * b, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(strips.back().chord, 0.5 * c / 6.0, 1e-12);
}

TEST(ThinWing, LeadingEdgeLinesShareTheTipsAndLeaveTheRootEdgesFree) {
  const double c = 2.0;
  WingOptions o = ThinDelta(c).ToWingOptions();
  o.chordwise_intervals = 8;
  o.spanwise_intervals = {6};
  o.shed_leading_edge = true;
  const Mesh m = WingBuilder(o).Build();
  ASSERT_NO_THROW(CheckMesh(m));
  ASSERT_EQ(m.shedding_lines.size(), 3u);
  const SheddingLine& te = m.shedding_lines[0];
  const SheddingLine& right = m.shedding_lines[1];
  const SheddingLine& left = m.shedding_lines[2];
  EXPECT_FALSE(te.separation);
  EXPECT_TRUE(right.separation && left.separation);
  EXPECT_EQ(right.name, "delta.le_right");
  EXPECT_EQ(left.name, "delta.le_left");
  // Five of the six LE edges a side: the one at the root stays free.
  ASSERT_EQ(right.upper_panels.size(), 5u);
  ASSERT_EQ(left.upper_panels.size(), 5u);
  EXPECT_EQ(right.nodes.front(), te.nodes.back());  // the starboard tip, shared
  EXPECT_EQ(left.nodes.back(), te.nodes.front());   // the port tip
  EXPECT_GT(m.nodes_body[right.nodes.back()].y(), 0.0);
  EXPECT_LT(m.nodes_body[left.nodes.front()].y(), 0.0);
  const std::vector<Strip>& strips = m.components[0].strips;
  for (const SheddingLine* line : {&right, &left}) {
    for (size_t k = 0; k < line->upper_panels.size(); ++k) {
      EXPECT_EQ(line->lower_panels[k], -1);
      // The LE panel of its strip, traversing edge k as nodes[k] -> nodes[k+1] (as mesh.h asks).
      const int q = line->upper_panels[k];
      bool first_of_strip = false;
      for (const Strip& s : strips) first_of_strip = first_of_strip || s.panels.front() == q;
      EXPECT_TRUE(first_of_strip) << line->name << " edge " << k;
      const auto& n = m.panels[q];
      bool traverses = false;
      for (int e = 0; e < 4; ++e)
        traverses = traverses || (n[e] == line->nodes[k] && n[(e + 1) % 4] == line->nodes[k + 1]);
      EXPECT_TRUE(traverses) << line->name << " edge " << k;
      // Mirror images: node k of one side is node (5 - k) of the other, y reversed.
      const Vec3 a = m.nodes_body[right.nodes[k]], b = m.nodes_body[left.nodes[5 - k]];
      EXPECT_EQ(a.x(), b.x());
      EXPECT_EQ(a.y(), -b.y());
    }
  }
  // Unmirrored: one line along the whole LE.
  WingOptions half = o;
  half.mirror = false;
  const Mesh h = WingBuilder(half).Build();
  ASSERT_EQ(h.shedding_lines.size(), 2u);
  EXPECT_EQ(h.shedding_lines[1].name, "delta.le");
  EXPECT_EQ(h.shedding_lines[1].upper_panels.size(), 6u);
}

TEST(ThinWing, PointedTipOfAnUnmirroredWingMayBeEitherEnd) {
  // Sections described tip (chord 0, y = -2) first, root (y = 0) last: the first station is the
  // point, so its strip's triangles come from TriangleLast's rotation.
  WingOptions o;
  o.name = "port";
  o.thin = true;
  WingSection tip, root;
  tip.airfoil = root.airfoil = Airfoil::Naca4("2412", 40);
  tip.leading_edge_body = Vec3(1.0, -2.0, 0.0);
  tip.chord = 0.0;
  root.chord = 1.0;
  o.sections = {tip, root};
  o.chordwise_intervals = 6;
  o.spanwise_intervals = {4};
  const Mesh m = WingBuilder(o).Build();
  EXPECT_NO_THROW(CheckMesh(m));
  // The projected area is the triangle's, b c / 2 = 1 (each panel's d1 x d2 projects exactly).
  double projected = 0.0;
  for (int p = 0; p < m.PanelCount(); ++p) projected += VectorArea(m, p).z();
  EXPECT_NEAR(projected, 1.0, 1e-12);
  for (int q : m.components[0].strips.front().panels) EXPECT_EQ(m.panels[q][2], m.panels[q][3]);
  for (int p = 0; p < m.PanelCount(); ++p) EXPECT_GT(VectorArea(m, p).z(), 0.0);
}

TEST(ThinWing, MirroredSheetIsExactlySymmetric) {
  WingPlanform p = ThinPlanform(5.0, 1.0, Airfoil::Naca4("4412", 50));
  p.taper_ratio = 0.3;
  p.le_sweep = 0.4;
  p.dihedral = 0.08;
  p.tip_twist = -0.06;
  WingOptions o = p.ToWingOptions();
  o.chordwise_intervals = 7;
  o.spanwise_intervals = {5};
  o.spanwise_spacing = Spacing::kCosine;
  const Mesh m = WingBuilder(o).Build();
  ASSERT_NO_THROW(CheckMesh(m));
  std::map<std::array<double, 3>, int> index;
  for (int i = 0; i < m.NodeCount(); ++i) {
    const Vec3& x = m.nodes_body[i];
    index[{x.x(), x.y(), x.z()}] = i;
  }
  EXPECT_EQ(index.size(), m.nodes_body.size());
  std::map<std::set<int>, int> by_nodes;
  for (int q = 0; q < m.PanelCount(); ++q) {
    by_nodes[std::set<int>(m.panels[q].begin(), m.panels[q].end())] = q;
  }
  for (int q = 0; q < m.PanelCount(); ++q) {
    std::set<int> mirrored;
    for (int i : m.panels[q]) {
      const Vec3& x = m.nodes_body[i];
      ASSERT_EQ(index.count({x.x(), -x.y(), x.z()}), 1u) << "no mirror node for " << x.transpose();
      mirrored.insert(index[{x.x(), -x.y(), x.z()}]);
    }
    ASSERT_EQ(by_nodes.count(mirrored), 1u) << "panel " << q << " has no mirror panel";
    const Vec3 a = VectorArea(m, q), b = VectorArea(m, by_nodes[mirrored]);
    EXPECT_EQ(a.x(), b.x());
    EXPECT_EQ(a.y(), -b.y());
    EXPECT_EQ(a.z(), b.z());
  }
  // A mirrored pointed tip: both tips single nodes, the root shared.
  WingOptions delta = ThinDelta(1.0).ToWingOptions();
  delta.spanwise_intervals = {3};
  const Mesh d = WingBuilder(delta).Build();
  int on_plane = 0;
  for (const Vec3& x : d.nodes_body) on_plane += x.y() == 0.0;
  EXPECT_EQ(on_plane, delta.chordwise_intervals + 1);
}

TEST(ThinWing, AFileSectionSitsOnTheMeanOfItsSurfaces) {
  // A symmetric section's mean line is its chord line, whatever the contour's point count.
  Airfoil a = Airfoil::Naca4("0012", 37);
  a.naca4_mean_line.reset();  // as if read from a file
  WingOptions o = ThinPlanform(2.0, 1.0, a).ToWingOptions();
  o.chordwise_intervals = 9;
  o.spanwise_intervals = {1};
  const Mesh m = WingBuilder(o).Build();
  for (const Vec3& x : m.nodes_body) EXPECT_NEAR(x.z(), 0.0, 1e-15);
  EXPECT_NO_THROW(CheckMesh(m));
}

// A thick delta (a bevelled plate): each pointed tip is one node, its strip's panels triangles
// with no cap, the surface closed; with leading-edge shedding, two lines as on the sheet, from
// each tip to the first LE node off the plane, upper and lower LE panels on either side.
TEST(ThickWing, APointedDeltaIsClosedWithoutCapsAndShedsTwoLeadingEdges) {
  WingPlanform p = ThinDelta(1.0);
  p.thin = false;
  p.airfoil = Airfoil::BevelledPlate(0.02, 0.1, 6);
  WingOptions o = p.ToWingOptions();
  o.chordwise_intervals = 6;
  o.spanwise_intervals = {4};
  o.shed_leading_edge = true;
  const Mesh m = WingBuilder(o).Build();
  EXPECT_NO_THROW(CheckMesh(m));
  // 8 strips of 12 panels, no caps; the 9 stations' rings of 12 less the two pointed tips.
  EXPECT_EQ(m.PanelCount(), 8 * 12);
  EXPECT_EQ(m.NodeCount(), 7 * 12 + 2);
  int triangles = 0;
  for (const auto& q : m.panels) triangles += q[2] == q[3];
  EXPECT_EQ(triangles, 2 * 12);
  ASSERT_EQ(m.shedding_lines.size(), 3u);
  EXPECT_EQ(m.shedding_lines[1].name, "delta.le_right");
  EXPECT_EQ(m.shedding_lines[2].name, "delta.le_left");
  for (int l = 1; l <= 2; ++l) {
    const SheddingLine& le = m.shedding_lines[l];
    EXPECT_EQ(le.nodes.size(), 4u);  // tip to the first node off the plane: 3 edges
    for (size_t k = 0; k < le.upper_panels.size(); ++k) {
      EXPECT_GT(m.panels[le.upper_panels[k]][0], -1);
      EXPECT_NE(le.lower_panels[k], -1);
    }
  }
}

TEST(ThinWing, OptionsRejectChordZeroAwayFromATipAndThickFlatSections) {
  auto message = [](const WingOptions& o) {
    std::string e;
    EXPECT_FALSE(o.IsValid(&e));
    return e;
  };
  WingOptions o = ThinDelta(1.0).ToWingOptions();
  std::string error;
  ASSERT_TRUE(o.IsValid(&error)) << error;
  // A zero-chord root of a mirrored wing would join the halves at one node.
  std::swap(o.sections[0].chord, o.sections[1].chord);
  EXPECT_EQ(message(o),
            "sections[0].chord is 0, but a wing may come to a point only at a tip (the first or "
            "the last section; the last when mirror is set)");
  o = ThinDelta(1.0).ToWingOptions();
  o.sections.push_back(o.sections[1]);
  o.sections[2].leading_edge_body.y() = 1.0;
  EXPECT_EQ(message(o),
            "sections[1].chord is 0, but a wing may come to a point only at a tip (the first or "
            "the last section; the last when mirror is set)");
  o = ThinDelta(1.0).ToWingOptions();
  o.mirror = false;
  o.sections[0].chord = 0.0;
  EXPECT_EQ(message(o), "sections[1].chord and sections[0].chord are both 0: the segment between "
                        "them has no area");
  o = ThinDelta(1.0).ToWingOptions();
  o.sections[1].chord = -1.0;
  EXPECT_EQ(message(o), "sections[1].chord must be >= 0 and finite, got -1");
  // A thick wing may come to a point at a tip too, but keeps refusing a zero-thickness section.
  o = ThinDelta(1.0).ToWingOptions();
  o.thin = false;
  o.sections[0].airfoil = o.sections[1].airfoil = Airfoil::Naca4("0012", 20);
  EXPECT_TRUE(o.IsValid(&error)) << error;
  o = ThinDelta(1.0).ToWingOptions();
  o.thin = false;
  o.sections[1].chord = 0.5;
  EXPECT_EQ(message(o),
            "sections[0].airfoil ('flat') encloses no area (a zero-thickness section); only a "
            "thin wing (thin = true) can be built on it");
  // A thin wing does not close the trailing edge, so any gap is accepted.
  o = ThinPlanform(2.0, 1.0, Airfoil::Naca4("0012", 20)).ToWingOptions();
  o.sections[1].airfoil.points.front().y() += 0.05;
  EXPECT_TRUE(o.IsValid(&error)) << error;
}

}  // namespace
}  // namespace upanel

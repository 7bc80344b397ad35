// Fuselage: the section law (superellipse points on the surface, theta's inverse), closure and
// exact mirror symmetry of the built body with every kind of end, the capsule volume against pi R^2
// L + 4/3 pi R^3 at second order, the flat discs' area, cutouts, and option messages.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/geometry/fuselage.h"
#include "solver/geometry/mesh_check.h"
#include "solver/geometry/panel.h"
#include "tests/support/closure_residual.h"

namespace upanel {
namespace {

using testing::ClosureResidual;

FuselageOptions Capsule(double radius, double length, int axial, int circ) {
  FuselageOptions o;
  o.sections = {{0.0, 2 * radius, 2 * radius, 0.0, 2.0},
                {length, 2 * radius, 2 * radius, 0.0, 2.0}};
  o.nose = FuselageEnd::kRounded;
  o.nose_length = radius;
  o.base = FuselageEnd::kRounded;
  o.base_length = radius;
  o.axial_intervals = axial;
  o.circumferential_intervals = circ;
  return o;
}

FuselageOptions Fighter() {
  FuselageOptions o;
  o.sections = {{1.0, 0.6, 0.7, 0.05, 2.0}, {3.0, 0.9, 0.8, 0.0, 3.0}, {6.0, 0.8, 0.7, 0.0, 2.5}};
  o.nose = FuselageEnd::kPointed;
  o.nose_length = 1.0;
  o.base = FuselageEnd::kFlat;
  o.axial_intervals = 30;
  o.circumferential_intervals = 20;
  return o;
}

TEST(Fuselage, SectionPointsLieOnTheSurfaceAndThetaInvertsThem) {
  const Fuselage f(Fighter());
  for (double x : {0.3, 1.0, 2.2, 4.5, 6.0}) {
    for (double theta : {0.2, 1.0, 1.5707963, 2.5, 3.0, 4.0, 5.9}) {
      const Vec3 p = f.PointAt(x, theta);
      EXPECT_NEAR(f.Level(p), 0.0, 1e-12) << x << " " << theta;
      EXPECT_NEAR(f.ThetaOf(p), theta, 1e-12) << x << " " << theta;
    }
  }
  // Monotone cubic through the sections: the given widths at the sections, the nose a point.
  EXPECT_DOUBLE_EQ(f.ShapeAt(3.0).a, 0.45);
  EXPECT_DOUBLE_EQ(f.ShapeAt(3.0).exponent, 3.0);
  EXPECT_DOUBLE_EQ(f.ShapeAt(0.0).a, 0.0);
  EXPECT_NEAR(f.ShapeAt(0.5).a, 0.3 * 0.75, 1e-15);  // pointed: f = s (2 - s) at s = 0.5
  // Inside negative, outside positive.
  EXPECT_LT(f.Level(Vec3(3.0, 0.1, 0.0)), 0.0);
  EXPECT_GT(f.Level(Vec3(3.0, 0.5, 0.0)), 0.0);
  EXPECT_GT(f.Level(Vec3(-1.0, 0.0, 0.0)), 0.0);
}

TEST(Fuselage, ClosedAndExactlyMirrorSymmetricWithEveryEnd) {
  for (FuselageEnd nose : {FuselageEnd::kPointed, FuselageEnd::kRounded, FuselageEnd::kFlat}) {
    for (FuselageEnd base : {FuselageEnd::kPointed, FuselageEnd::kRounded, FuselageEnd::kFlat}) {
      FuselageOptions o = Fighter();
      o.nose = nose;
      o.nose_length = nose == FuselageEnd::kFlat ? 0.0 : 1.0;
      o.base = base;
      o.base_length = base == FuselageEnd::kFlat ? 0.0 : 0.8;
      FuselageLayout layout;
      const Mesh m = Fuselage(o).Build({}, &layout);
      SCOPED_TRACE(::testing::Message()
                   << "nose " << static_cast<int>(nose) << " base " << static_cast<int>(base));
      ASSERT_NO_THROW(CheckMesh(m));
      EXPECT_GT(ComponentVolume(m, 0), 0.0);
      EXPECT_LT(ClosureResidual(m), 1e-14);
      EXPECT_EQ(layout.nose_disc_panels.empty(), nose != FuselageEnd::kFlat);
      EXPECT_EQ(layout.base_disc_panels.empty(), base != FuselageEnd::kFlat);
      // Every node has its mirror image bit for bit (or lies on y = 0 exactly).
      int on_plane = 0, mirrored = 0;
      for (const Vec3& p : m.nodes_body) {
        if (p.y() == 0.0) {
          ++on_plane;
          continue;
        }
        for (const Vec3& q : m.nodes_body) {
          if (q.x() == p.x() && q.y() == -p.y() && q.z() == p.z()) {
            ++mirrored;
            break;
          }
        }
      }
      EXPECT_EQ(on_plane + mirrored, m.NodeCount());
    }
  }
}

TEST(Fuselage, CapsuleVolumeConvergesAtSecondOrder) {
  const double r = 0.5, l = 2.0;
  const double volume = kPi * r * r * l + 4.0 / 3.0 * kPi * r * r * r;
  std::vector<double> error;
  for (int n : {12, 24, 48}) {
    const Mesh m = Fuselage(Capsule(r, l, 2 * n, n)).Build();
    ASSERT_NO_THROW(CheckMesh(m));
    error.push_back(std::abs(ComponentVolume(m, 0) - volume) / volume);
  }
  for (size_t k = 1; k < error.size(); ++k) {
    EXPECT_NEAR(std::log2(error[k - 1] / error[k]), 2.0, 0.25) << "refinement " << k;
  }
  // 96 x 48 panels: 0.31 % short, most of it the inscribed 48-gon's (2 pi / 48)^2 / 6 = 0.29 %.
  EXPECT_LT(error.back(), 3.5e-3);
}

TEST(Fuselage, FlatBaseDiscClosesTheSection) {
  FuselageOptions o = Fighter();
  o.sections.back().exponent = 2.0;
  o.circumferential_intervals = 64;
  o.disc_rings = 4;
  FuselageLayout layout;
  const Mesh m = Fuselage(o).Build({}, &layout);
  const std::vector<Panel> panels = BuildPanels(m, m.nodes_body);
  double area = 0.0;
  for (int p : layout.base_disc_panels) {
    EXPECT_NEAR(panels[p].normal.x(), 1.0, 1e-12);
    area += panels[p].area;
  }
  // An inscribed 64-gon of the 0.8 x 0.7 ellipse: pi a b (1 - (2 pi / 64)^2 / 6) to 1e-3.
  const double exact = kPi * 0.4 * 0.35;
  EXPECT_NEAR(area / exact, 1.0 - std::pow(2 * kPi / 64, 2) / 6.0, 1e-3);
  EXPECT_EQ(layout.base_disc_panels.size(), 4u * 64u);
}

TEST(Fuselage, AShedBaseHasTwoMirrorRimLinesOpenOntoTheBase) {
  FuselageOptions o = Fighter();
  o.shed_base = true;
  FuselageLayout layout;
  const Mesh m = Fuselage(o).Build({}, &layout);
  CheckMesh(m);  // closed, consistently oriented; the rim lines' -1 lower panels accepted
  ASSERT_EQ(m.shedding_lines.size(), 2u);
  const SheddingLine& star = m.shedding_lines[0];
  const SheddingLine& port = m.shedding_lines[1];
  EXPECT_EQ(star.name, "fuselage.base_starboard");
  EXPECT_EQ(port.name, "fuselage.base_port");
  const int half = o.circumferential_intervals / 2;
  ASSERT_EQ(star.nodes.size(), static_cast<size_t>(half + 1));
  ASSERT_EQ(port.nodes.size(), static_cast<size_t>(half + 1));
  const std::vector<Panel> panels = BuildPanels(m, m.nodes_body);
  const double base_x = o.sections.back().x;
  // Starboard runs from the top down to the bottom, port back up: each is the other's mirror
  // image reversed (MirrorSymmetry's pairing), and they share the top and bottom nodes.
  EXPECT_EQ(star.nodes.front(), port.nodes.back());
  EXPECT_EQ(star.nodes.back(), port.nodes.front());
  EXPECT_GT(m.nodes_body[star.nodes.front()].z(), m.nodes_body[star.nodes.back()].z());
  for (size_t k = 0; k < star.nodes.size(); ++k) {
    const Vec3& a = m.nodes_body[star.nodes[k]];
    const Vec3& b = m.nodes_body[port.nodes[port.nodes.size() - 1 - k]];
    EXPECT_EQ(a.x(), b.x());
    EXPECT_EQ(a.y(), -b.y());
    EXPECT_EQ(a.z(), b.z());
    EXPECT_NEAR(a.x(), base_x, 1e-12);
    if (k > 0 && k + 1 < star.nodes.size()) EXPECT_GT(a.y(), 0.0);
  }
  for (const SheddingLine* line : {&star, &port}) {
    EXPECT_TRUE(line->open_base);
    EXPECT_FALSE(line->separation);
    EXPECT_EQ(line->open_face, layout.base_disc_panels);
    // The open face is the base disc: its axis (what the solver takes from it) is +x through
    // the section's centre.
    Vec3 centre = Vec3::Zero(), normal = Vec3::Zero();
    double area = 0.0;
    for (int p : line->open_face) {
      centre += panels[p].area * panels[p].centroid;
      normal += panels[p].area * panels[p].normal;
      area += panels[p].area;
    }
    EXPECT_NEAR((centre / area - Vec3(base_x, 0.0, 0.0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((normal.normalized() - Vec3::UnitX()).norm(), 0.0, 1e-12);
    for (size_t k = 0; k < line->upper_panels.size(); ++k) {
      EXPECT_EQ(line->lower_panels[k], -1);
      // The upper panel is the side panel at the rim (its normal across the axis), traversing the
      // edge in the line's direction.
      const Panel& p = panels[line->upper_panels[k]];
      EXPECT_LT(std::abs(p.normal.x()), 0.5) << k;
      const std::array<int, 4>& q = m.panels[line->upper_panels[k]];
      bool forward = false;
      for (int c = 0; c < 4; ++c)
        forward |= q[c] == line->nodes[k] && q[(c + 1) % 4] == line->nodes[k + 1];
      EXPECT_TRUE(forward) << k;
    }
  }
  // Without shed_base, no lines; a pointed base cannot shed.
  EXPECT_TRUE(Fuselage(Fighter()).Build().shedding_lines.empty());
  o.base = FuselageEnd::kPointed;
  o.base_length = 0.5;
  std::string error;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_EQ(error, "shed_base needs a flat base (its rim is where the wake leaves), got a pointed base");
}

TEST(Fuselage, RejectsInvalidOptionsWithTheField) {
  auto message = [](FuselageOptions o) {
    std::string error;
    EXPECT_FALSE(o.IsValid(&error));
    return error;
  };
  FuselageOptions o = Fighter();
  o.sections.resize(1);
  EXPECT_EQ(message(o), "sections: need at least 2, got 1");
  o = Fighter();
  o.sections[1].x = 0.5;
  EXPECT_EQ(message(o),
            "sections[1].x (0.5) must be strictly greater than the previous section's (1)");
  o = Fighter();
  o.sections[2].height = 0.0;
  EXPECT_EQ(message(o), "sections[2].height must be positive, got 0");
  o = Fighter();
  o.nose_length = 0.0;
  EXPECT_EQ(message(o), "nose_length must be positive for a pointed nose, got 0");
  o = Fighter();
  o.base_length = 0.3;
  EXPECT_EQ(message(o), "base_length must be 0 for a flat base, got 0.3");
  o = Fighter();
  o.circumferential_intervals = 15;
  EXPECT_EQ(message(o), "circumferential_intervals must be even and at least 6, got 15");
  o = Fighter();
  o.sections[0].exponent = 0.5;
  EXPECT_EQ(message(o), "sections[0].exponent must be in [1, 10], got 0.5");
}

}  // namespace
}  // namespace upanel

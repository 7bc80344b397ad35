// BodyOfRevolution: sphere area and volume converge to 4 pi R^2 and 4/3 pi R^3 at second order,
// ellipsoid volume, closure, exact mirror symmetry, the half body, and option validation.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "solver/geometry/body_of_revolution.h"
#include "solver/geometry/mesh_check.h"

namespace upanel {
namespace {

TEST(BodyOfRevolution, SphereHasPoleTrianglesAndRingQuads) {
  const Mesh m = BodyOfRevolution::Sphere(1.0, 8, 12);
  EXPECT_EQ(m.PanelCount(), 8 * 12);
  EXPECT_EQ(m.NodeCount(), 2 + 7 * 12);
  ASSERT_EQ(m.components.size(), 1u);
  EXPECT_FALSE(m.components[0].lifting);
  EXPECT_TRUE(m.components[0].strips.empty());
  EXPECT_TRUE(m.shedding_lines.empty());
  int triangles = 0;
  for (const auto& q : m.panels) {
    if (q[2] == q[3]) ++triangles;
  }
  EXPECT_EQ(triangles, 2 * 12);
  // Every node on the sphere (the profile holds the stations).
  for (const Vec3& x : m.nodes_body) EXPECT_NEAR(x.norm(), 1.0, 1e-14);
  EXPECT_NO_THROW(CheckMesh(m));
}

TEST(BodyOfRevolution, SphereAreaAndVolumeConvergeAtSecondOrder) {
  const double r = 0.7;
  const double area = 4.0 * kPi * r * r, volume = 4.0 / 3.0 * kPi * r * r * r;
  std::vector<double> area_error, volume_error;
  for (int n : {8, 16, 32, 64}) {
    const Mesh m = BodyOfRevolution::Sphere(r, n, 2 * n, Vec3(1.0, -2.0, 0.5));
    ASSERT_NO_THROW(CheckMesh(m));
    area_error.push_back(std::abs(ComponentArea(m, 0) - area) / area);
    volume_error.push_back(std::abs(ComponentVolume(m, 0) - volume) / volume);
  }
  for (size_t k = 1; k < area_error.size(); ++k) {
    EXPECT_NEAR(std::log2(area_error[k - 1] / area_error[k]), 2.0, 0.1) << "refinement " << k;
    EXPECT_NEAR(std::log2(volume_error[k - 1] / volume_error[k]), 2.0, 0.1) << "refinement " << k;
  }
  // 64 x 128 panels: area within 0.06 %, volume within 0.11 % (inscribed polyhedra fall short);
  // pinned to the current values: 8 -> 64 gives 3.18e-2, 8.01e-3, 2.01e-3, 5.02e-4 for the area
  // and 6.26e-2, 1.60e-2, 4.01e-3, 1.00e-3 for the volume.
  EXPECT_LT(area_error.back(), 6e-4);
  EXPECT_LT(volume_error.back(), 1.1e-3);
  EXPECT_NEAR(area_error.back(), 5.0191e-4, 1e-8);
  EXPECT_NEAR(volume_error.back(), 1.00358e-3, 1e-8);
}

TEST(BodyOfRevolution, EllipsoidEnclosesFourThirdsPiAbSquared) {
  const double a = 2.0, b = 0.5;
  const Mesh m = BodyOfRevolution::Ellipsoid(a, b, 64, 64);
  EXPECT_NO_THROW(CheckMesh(m));
  const double volume = 4.0 / 3.0 * kPi * a * b * b;
  // 64 x 64 panels: within 0.3 % (0.2207 % short, pinned).
  EXPECT_NEAR(ComponentVolume(m, 0) / volume, 1.0, 3e-3);
  EXPECT_NEAR(ComponentVolume(m, 0) / volume, 0.997793, 1e-6);
  // Nodes on the surface (x/a)^2 + (r/b)^2 = 1.
  for (const Vec3& x : m.nodes_body) {
    EXPECT_NEAR(std::pow(x.x() / a, 2) + (x.y() * x.y() + x.z() * x.z()) / (b * b), 1.0, 1e-12);
  }
}

TEST(BodyOfRevolution, FullBodyIsExactlyMirrorSymmetric) {
  for (int n_circ : {12, 13}) {
    const Mesh m = BodyOfRevolution::Sphere(1.0, 9, n_circ, Vec3(0.3, 0.0, -0.2));
    std::set<std::array<double, 3>> nodes;
    for (const Vec3& x : m.nodes_body) nodes.insert({x.x(), x.y(), x.z()});
    EXPECT_EQ(nodes.size(), m.nodes_body.size());
    for (const Vec3& x : m.nodes_body) {
      EXPECT_EQ(nodes.count({x.x(), -x.y(), x.z()}), 1u) << "n_circ " << n_circ;
    }
  }
}

TEST(BodyOfRevolution, ProfileWithOriginGivesAFuselage) {
  BodyOfRevolutionOptions o;
  o.name = "fuselage";
  // An ogive nose, a cylinder and a tapering tail cone, r = 0 at both ends.
  for (int i = 0; i <= 20; ++i) {
    const double x = 2.0 * i / 20.0;
    o.profile.emplace_back(x, 0.5 * std::sqrt(x / 2.0 * (2.0 - x / 2.0)));
  }
  o.profile.emplace_back(6.0, 0.5);
  o.profile.emplace_back(10.0, 0.0);
  o.axial_intervals = 40;
  o.circumferential_intervals = 16;
  o.origin_body = Vec3(-1.0, 0.0, 0.3);
  const Mesh m = BodyOfRevolution(o).Build();
  EXPECT_NO_THROW(CheckMesh(m));
  EXPECT_EQ(m.components[0].name, "fuselage");
  EXPECT_EQ(m.nodes_body.front(), Vec3(-1.0, 0.0, 0.3));
  EXPECT_EQ(m.nodes_body.back(), Vec3(9.0, 0.0, 0.3));
  double x_min = 1e9, x_max = -1e9, r_max = 0.0;
  for (const Vec3& x : m.nodes_body) {
    x_min = std::min(x_min, x.x());
    x_max = std::max(x_max, x.x());
    r_max = std::max(r_max, std::hypot(x.y(), x.z() - 0.3));
  }
  EXPECT_EQ(x_min, -1.0);
  EXPECT_EQ(x_max, 9.0);
  EXPECT_NEAR(r_max, 0.5, 1e-12);
}

TEST(BodyOfRevolution, HalfBodyIsOpenOnTheSymmetryPlaneOnly) {
  BodyOfRevolutionOptions o = BodyOfRevolution::EllipsoidOptions(1.0, 1.0, 16, 16);
  o.half = true;
  const Mesh half = BodyOfRevolution(o).Build();
  EXPECT_EQ(half.PanelCount(), 16 * 16);
  for (const Vec3& x : half.nodes_body) EXPECT_GE(x.y(), 0.0);
  // Plain CheckMesh sees an open body; with the symmetry plane it passes, and the volume against
  // the plane is half the full body's.
  EXPECT_THROW(CheckMesh(half), MeshError);
  MeshCheckOptions symmetric;
  symmetric.symmetry_plane_y0 = true;
  EXPECT_NO_THROW(CheckMesh(half, symmetric));
  o.half = false;
  o.circumferential_intervals = 32;
  const Mesh full = BodyOfRevolution(o).Build();
  EXPECT_NEAR(ComponentVolume(half, 0, true), 0.5 * ComponentVolume(full, 0), 1e-12);
  EXPECT_NEAR(ComponentArea(half, 0), 0.5 * ComponentArea(full, 0), 1e-12);
}

TEST(BodyOfRevolutionOptions, InvalidOptionsNameTheField) {
  const BodyOfRevolutionOptions good = BodyOfRevolution::EllipsoidOptions(1.0, 0.5, 8, 8);
  std::string error;
  ASSERT_TRUE(good.IsValid(&error)) << error;
  auto message = [](const BodyOfRevolutionOptions& o) {
    std::string e;
    EXPECT_FALSE(o.IsValid(&e));
    return e;
  };
  BodyOfRevolutionOptions o = good;
  o.profile.back().y() = 0.1;
  EXPECT_EQ(message(o), "profile[8].r must be 0 (the body is closed at both ends), got 0.1");
  o = good;
  o.profile[3].x() = o.profile[2].x();
  EXPECT_EQ(message(o).substr(0, 41), "profile[3].x (-0.707107) must be strictly");
  o = good;
  o.profile[4].y() = 0.0;
  EXPECT_EQ(message(o), "profile[4].r must be positive between the ends, got 0");
  o = good;
  o.profile.resize(2);
  EXPECT_EQ(message(o), "profile: need at least 3 points (x, r), got 2");
  o = good;
  o.axial_intervals = 1;
  EXPECT_EQ(message(o), "axial_intervals must be at least 2, got 1");
  o = good;
  o.circumferential_intervals = 2;
  EXPECT_EQ(message(o), "circumferential_intervals must be at least 3, got 2");
  o = good;
  o.half = true;
  o.origin_body = Vec3(0.0, 1.0, 0.0);
  EXPECT_EQ(message(o), "origin_body.y must be 0 for a half body (it is open on y = 0), got 1");
  EXPECT_THROW(BodyOfRevolution{o}, std::invalid_argument);
}

}  // namespace
}  // namespace upanel

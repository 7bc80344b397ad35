// A mesh a user made with Gmsh, not with upanel: a sphere meshed by the Gmsh library in the test
// (OpenCASCADE sphere, unstructured triangles), written as MSH 4.1 with a physical group naming
// the component, read back through `mesh: {file}` and solved in uniform flow: its surface doublet
// (the perturbation potential) against the exact phi = U x / 2 on the surface, and its Cp against
// the exact 1 - 9/4 sin^2(theta), at three element sizes.
// These triangles' centroid-to-centroid lines miss the shared edges' midpoints by 1-20 %, where
// the surface gradient takes a least-squares quadratic over two rings instead of Green-Gauss
// (loads/surface_gradient.h). At 0.15 R: with Green-Gauss everywhere Cp was off by up to 0.40
// (rms 0.055), with a plane through the three edge neighbours 0.074 (0.011), now 0.033 (0.0077).
// The builder's structured sphere reaches 0.02 (sphere_test.cc); these meshes do not, at any of
// the three sizes, and the test asserts what it measures.
// At 0.10 R Gmsh leaves an obtuse sliver at a pole of its parametrisation whose plane is tilted
// 14.8 degrees from the sphere's: a flat panel can only carry the part of the exact velocity that
// lies in its plane, so there Cp is also compared with that part, 1 - 9/4 (1 - (x.n)^2) with n
// the facet normal, which separates the geometry's error from the method's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "solver/case_io/case_file.h"
#include "solver/case_io/msh_reader.h"
#include "solver/geometry/wing_builder.h"
#include "solver/simulation/simulation.h"

#ifdef UPANEL_HAVE_GMSH
#include <gmsh.h>
#endif

namespace upanel {
namespace {

namespace fs = std::filesystem;

#ifdef UPANEL_HAVE_GMSH
// Meshes the unit sphere with triangles of size h into `path`, nodes counter-clockwise seen from
// outside (the fluid), as ReadMsh requires: the signed volume of the triangles' cones says which
// way Gmsh oriented them, and a reversed surface is meshed again.
void WriteGmshSphere(const std::string& path, double h) {
  gmsh::initialize();
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::model::add("sphere");
  gmsh::model::occ::addSphere(0, 0, 0, 1.0);
  gmsh::model::occ::synchronize();
  gmsh::vectorpair surfaces;
  gmsh::model::getEntities(surfaces, 2);
  gmsh::option::setNumber("Mesh.MeshSizeMin", h);
  gmsh::option::setNumber("Mesh.MeshSizeMax", h);
  auto signed_volume = [] {
    std::vector<std::size_t> node_tags;
    std::vector<double> xyz, parametric;
    gmsh::model::mesh::getNodes(node_tags, xyz, parametric);
    std::vector<std::size_t> index(node_tags.empty() ? 0 : *std::max_element(node_tags.begin(), node_tags.end()) + 1);
    for (std::size_t i = 0; i < node_tags.size(); ++i) index[node_tags[i]] = i;
    std::vector<std::size_t> element_tags, element_nodes;
    gmsh::model::mesh::getElementsByType(2, element_tags, element_nodes);  // 3-node triangles
    double v = 0.0;
    for (std::size_t e = 0; e + 2 < element_nodes.size(); e += 3) {
      const double* a = &xyz[3 * index[element_nodes[e]]];
      const double* b = &xyz[3 * index[element_nodes[e + 1]]];
      const double* c = &xyz[3 * index[element_nodes[e + 2]]];
      v += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
            a[2] * (b[0] * c[1] - b[1] * c[0])) / 6.0;
    }
    return v;
  };
  gmsh::model::mesh::generate(2);
  if (signed_volume() < 0.0) {
    for (const auto& [dim, tag] : surfaces) gmsh::model::mesh::setReverse(dim, tag, true);
    gmsh::model::mesh::clear();
    gmsh::model::mesh::generate(2);
  }
  std::vector<int> tags;
  for (const auto& [dim, tag] : surfaces) tags.push_back(tag);
  gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, tags), "ball");
  gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
  gmsh::write(path);
  gmsh::finalize();
}

// A rectangular NACA 00tt wing of chord 1 and span b along y (tips at +-b/2), as a user would
// mesh one in Gmsh: the section as two OpenCASCADE splines (upper TE -> LE, lower LE -> TE)
// through 61 cosine-spaced points each, extruded along the span, with flat tip caps. The upper
// and lower surfaces are transfinite quadrilaterals, `chordwise` per surface ("Bump": refined
// at the LE and the TE) by `spanwise` along the span (refined at the tips), the caps Gmsh's own
// triangles (with `structured` false, the upper and lower surfaces too: Gmsh's unstructured
// triangles from the same curve spacing); the trailing-edge curve is the shedding line `wing.te`.
// Each surface is oriented outward by the sign of its elements' normals against the direction
// from the chord plane.
void WriteGmshWing(const std::string& path, double thickness, double span, int chordwise,
                   int spanwise, bool structured = true) {
  gmsh::initialize();
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::model::add("wing");
  const double y0 = -0.5 * span;
  auto z_t = [&](double x) {  // closed trailing edge, as Airfoil::Naca4
    return 5.0 * thickness *
           (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x -
            0.1036 * x * x * x * x);
  };
  const int n = 60;
  const int te = gmsh::model::occ::addPoint(1.0, y0, 0.0);
  const int le = gmsh::model::occ::addPoint(0.0, y0, 0.0);
  std::vector<int> upper = {te}, lower = {le};
  for (int k = n - 1; k >= 1; --k) {
    const double x = 0.5 * (1.0 - std::cos(M_PI * k / n));
    upper.push_back(gmsh::model::occ::addPoint(x, y0, z_t(x)));
  }
  upper.push_back(le);
  for (int k = 1; k <= n - 1; ++k) {
    const double x = 0.5 * (1.0 - std::cos(M_PI * k / n));
    lower.push_back(gmsh::model::occ::addPoint(x, y0, -z_t(x)));
  }
  lower.push_back(te);
  const int c_upper = gmsh::model::occ::addSpline(upper);
  const int c_lower = gmsh::model::occ::addSpline(lower);
  gmsh::vectorpair extruded;
  gmsh::model::occ::extrude({{1, c_upper}, {1, c_lower}}, 0.0, span, 0.0, extruded);
  gmsh::model::occ::synchronize();
  const double eps = 1e-6;
  gmsh::vectorpair te_curve, le_curve, tip_curves;
  gmsh::model::getEntitiesInBoundingBox(1 - eps, y0 - eps, -eps, 1 + eps, -y0 + eps, eps, te_curve,
                                        1);
  gmsh::model::getEntitiesInBoundingBox(-eps, y0 - eps, -eps, eps, -y0 + eps, eps, le_curve, 1);
  gmsh::model::getEntitiesInBoundingBox(-0.1, -y0 - 0.01, -1, 1.1, -y0 + 0.01, 1, tip_curves, 1);
  EXPECT_EQ(te_curve.size(), 1u);
  EXPECT_EQ(le_curve.size(), 1u);
  EXPECT_EQ(tip_curves.size(), 2u);
  gmsh::vectorpair wetted;
  gmsh::model::getEntities(wetted, 2);  // upper and lower
  const std::vector<std::pair<int, int>> lofted = wetted;
  wetted.push_back({2, gmsh::model::occ::addPlaneSurface(
                           {gmsh::model::occ::addCurveLoop({c_upper, c_lower})})});
  wetted.push_back({2, gmsh::model::occ::addPlaneSurface({gmsh::model::occ::addCurveLoop(
                           {tip_curves[0].second, tip_curves[1].second})})});
  gmsh::model::occ::synchronize();
  for (int c : {c_upper, c_lower, tip_curves[0].second, tip_curves[1].second}) {
    gmsh::model::mesh::setTransfiniteCurve(c, chordwise + 1, "Bump", 0.2);
  }
  for (int c : {te_curve[0].second, le_curve[0].second}) {
    gmsh::model::mesh::setTransfiniteCurve(c, spanwise + 1, "Bump", 0.5);
  }
  for (const auto& [dim, tag] : lofted) {
    if (!structured) continue;
    gmsh::model::mesh::setTransfiniteSurface(tag);
    gmsh::model::mesh::setRecombine(2, tag);
  }
  // Outward: each surface's elements against the direction from the nearest point of the chord
  // plane well inside the wing (the tips' caps look along y).
  auto outward = [&](int tag) {
    std::vector<int> types;
    std::vector<std::vector<std::size_t>> element_tags, element_nodes;
    gmsh::model::mesh::getElements(types, element_tags, element_nodes, 2, tag);
    double sum = 0.0;
    for (std::size_t t = 0; t < types.size(); ++t) {
      const std::size_t per = types[t] == 3 ? 4 : 3;
      for (std::size_t e = 0; e + per <= element_nodes[t].size(); e += per) {
        std::vector<Vec3> x;
        for (std::size_t k = 0; k < per; ++k) {
          std::vector<double> coord, parametric;
          gmsh::model::mesh::getNode(element_nodes[t][e + k], coord, parametric);
          x.emplace_back(coord[0], coord[1], coord[2]);
        }
        Vec3 c = Vec3::Zero();
        for (const Vec3& p : x) c += p / static_cast<double>(per);
        const Vec3 area = per == 4 ? Vec3(0.5 * (x[2] - x[0]).cross(x[3] - x[1]))
                                   : Vec3(0.5 * (x[1] - x[0]).cross(x[2] - x[0]));
        const Vec3 ref(0.4, std::clamp(c.y(), y0 + 0.5, -y0 - 0.5), 0.0);
        sum += (c - ref).dot(area);
      }
    }
    return sum > 0.0;
  };
  gmsh::model::mesh::generate(2);
  bool reversed = false;
  for (const auto& [dim, tag] : wetted) {
    if (!outward(tag)) {
      gmsh::model::mesh::setReverse(dim, tag, true);
      reversed = true;
    }
  }
  if (reversed) {
    gmsh::model::mesh::clear();
    gmsh::model::mesh::generate(2);
  }
  for (const auto& [dim, tag] : wetted) EXPECT_TRUE(outward(tag)) << "surface " << tag;
  std::vector<int> tags;
  for (const auto& [dim, tag] : wetted) tags.push_back(tag);
  gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, tags), "wing");
  gmsh::model::setPhysicalName(1, gmsh::model::addPhysicalGroup(1, {te_curve[0].second}),
                               "wing.te");
  gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
  gmsh::write(path);
  gmsh::finalize();
}
#endif

#ifdef UPANEL_HAVE_GMSH
// Writes dir/case.yaml, a case of the one mesh file and the given motion, reference and
// simulation lines, and loads it as `upanel run` would.
Case LoadMeshCase(const fs::path& dir, const std::string& msh, const std::string& rest) {
  const fs::path yaml = dir / "case.yaml";
  std::ofstream(yaml) << "name: gmsh_made\ngeometry:\n  - mesh: {file: " << msh << "}\n" << rest;
  return LoadCase(yaml.string());
}

struct SphereErrors {
  int panels = 0;
  double mu = 0.0;           // max |mu - U x / 2| / (U R / 2)
  double cp = 0.0, cp_rms = 0.0;  // against the exact sphere Cp at the centroid's direction
  double cp_facet = 0.0;     // against the exact velocity's part in the facet's plane
  double tilt = 0.0;         // the largest angle between a facet's normal and the sphere's [rad]
};

SphereErrors SolveGmshSphere(double h) {
  const fs::path dir = fs::temp_directory_path() / "upanel_gmsh_sphere";
  fs::create_directories(dir);
  const std::string msh = (dir / "sphere.msh").string();
  WriteGmshSphere(msh, h);
  Case c = LoadMeshCase(dir, msh,
                        "motion: {speed: 10.0}\n"
                        "reference: {area: 3.14159, chord: 1, span: 1, speed: 10}\n"
                        "simulation: {steps: 3, time_step: 0.01, wake: {solver: direct}}\n");
  SphereErrors e;
  e.panels = c.mesh.PanelCount();
  // Constant speed from t = 0+: dmu/dt vanishes from the third step on, as in sphere_test.cc.
  Simulation sim(std::move(c.mesh), Motion(c.motion_options), c.simulation_options);
  sim.Run();
  for (int i = 0; i < e.panels; ++i) {
    const Panel& p = sim.panels_body()[i];
    const Vec3 n = p.centroid.normalized();
    // The sphere flies along -x: the onset is +U x in the body frame, and on the surface the
    // perturbation potential is U R^3 x / (2 r^3) = U x / 2.
    e.mu = std::max(e.mu, std::abs(sim.mu()[i] - 0.5 * 10.0 * n.x()) / 5.0);
    const double cp_error = sim.cp()[i] - (1.0 - 2.25 * (1.0 - n.x() * n.x()));
    e.cp = std::max(e.cp, std::abs(cp_error));
    e.cp_rms += cp_error * cp_error;
    const double nx = p.normal.x();
    e.cp_facet = std::max(e.cp_facet, std::abs(sim.cp()[i] - (1.0 - 2.25 * (1.0 - nx * nx))));
    e.tilt = std::max(e.tilt, std::acos(std::min(1.0, p.normal.dot(n))));
  }
  e.cp_rms = std::sqrt(e.cp_rms / e.panels);
  std::printf("Gmsh sphere, %d triangles (size %.2f R): max |mu - exact| / (U R / 2) %.4f; "
              "max |dCp| %.3f, rms %.4f; against the in-plane exact velocity max %.3f; "
              "largest facet tilt %.1f deg\n",
              e.panels, h, e.mu, e.cp, e.cp_rms, e.cp_facet, e.tilt * 180.0 / M_PI);
  return e;
}
#endif

TEST(GmshMadeMesh, ASphereMeshedByGmshHasTheExactPotentialAndCloseCp) {
#ifndef UPANEL_HAVE_GMSH
  GTEST_SKIP() << "built without the Gmsh library";
#else
  const SphereErrors e = SolveGmshSphere(0.15);
  EXPECT_GT(e.panels, 500);
  EXPECT_LT(e.mu, 0.01);       // measured 0.0042
  EXPECT_LT(e.cp, 0.05);       // measured 0.033 (0.40 with Green-Gauss, 0.074 with the plane)
  EXPECT_LT(e.cp_rms, 0.010);  // measured 0.0077 (0.055, 0.011)
#endif
}

// The sizes the test above was not tuned on: coarser (708 triangles) and finer (3166, with the
// tilted pole sliver described at the top).
TEST(GmshMadeMesh, OtherElementSizesHoldTheSameAccuracy) {
#ifndef UPANEL_HAVE_GMSH
  GTEST_SKIP() << "built without the Gmsh library";
#else
  const SphereErrors coarse = SolveGmshSphere(0.22);
  EXPECT_LT(coarse.mu, 0.01);       // measured 0.0072
  EXPECT_LT(coarse.cp, 0.05);       // measured 0.036 (0.084 with the plane)
  EXPECT_LT(coarse.cp_rms, 0.013);  // measured 0.0107 (0.016)
  const SphereErrors fine = SolveGmshSphere(0.10);
  EXPECT_LT(fine.mu, 0.012);        // measured 0.0097, at the sliver
  EXPECT_LT(fine.cp_rms, 0.008);    // measured 0.0065 (0.012 with the plane)
  // The sliver: 0.139 against the sphere's Cp (0.376 with the plane), 0.088 against what a
  // panel in its plane can carry.
  EXPECT_GT(fine.tilt, 0.2);        // the sliver is still there: 14.8 degrees
  EXPECT_LT(fine.cp, 0.16);
  EXPECT_LT(fine.cp_facet, 0.10);
#endif
}


// A Gmsh wing's steady loads at 5 degrees, and those of the builder's wing of the same section,
// planform and counts (chordwise per surface, spanwise tip to tip; cosine spacing, refined at
// both tips as Gmsh's "Bump", quadrilateral tip caps).
struct WingPair {
  int panels = 0;
  StepResult gmsh, built;
};

WingPair SolveGmshAndBuiltWing(int chordwise, int spanwise, bool structured) {
  const fs::path dir = fs::temp_directory_path() / "upanel_gmsh_wing";
  fs::create_directories(dir);
  const std::string msh = (dir / "wing.msh").string();
  const double span = 6.0;
  WriteGmshWing(msh, 0.12, span, chordwise, spanwise, structured);
  Case c = LoadMeshCase(dir, msh,
                        "motion: {speed: 10.0, alpha_deg: 5}\n"
                        "reference: {area: 6.0, chord: 1, span: 6, speed: 10}\n"
                        "simulation: {steps: 1, wake: {solver: direct}}\n");
  WingPair r;
  r.panels = c.mesh.PanelCount();
  Simulation imported(std::move(c.mesh), Motion(c.motion_options), c.simulation_options);
  r.gmsh = imported.SolveSteady();

  WingPlanform p;
  p.root_chord = 1.0;
  p.span = span;
  p.airfoil = Airfoil::Naca4("0012", 200);
  p.mirror = false;  // one set of strips from tip to tip, capped at both ends, as the Gmsh wing
  WingOptions o = p.ToWingOptions();
  o.chordwise_intervals = chordwise;
  o.spanwise_intervals = {spanwise};
  o.spanwise_spacing = Spacing::kCosine;
  MotionOptions mo;
  mo.speed = 10.0;
  mo.alpha = 5.0 * kPi / 180.0;
  SimulationOptions so;
  so.steps = 1;
  so.reference = imported.options().reference;
  Simulation built(WingBuilder(o).Build(), Motion(mo), so);
  r.built = built.SolveSteady();
  std::printf("Gmsh wing, %s, %d x %d (%d panels): CL %.5f CDi %.6f; builder (%d panels): CL %.5f "
              "CDi %.6f (%+.2f %%, %+.2f %%)\n",
              structured ? "transfinite quadrilaterals" : "unstructured triangles", chordwise,
              spanwise, r.panels, r.gmsh.total.CL, r.gmsh.trefftz.CDi, built.mesh().PanelCount(),
              r.built.total.CL, r.built.trefftz.CDi,
              100.0 * (r.gmsh.total.CL / r.built.total.CL - 1.0),
              100.0 * (r.gmsh.trefftz.CDi / r.built.trefftz.CDi - 1.0));
  return r;
}

// A wing meshed by Gmsh as a user would mesh one (WriteGmshWing: transfinite quadrilaterals with
// Gmsh's own "Bump" spacing, Gmsh's triangles on the flat tip caps) lifts as the builder's wing:
// CL within 1 % (the tolerance) and the Trefftz-plane induced drag within 2 %. The two
// meshes place their nodes differently, so the difference is the discretisation's, not a round
// trip's. Measured: 20 x 24 +0.14 % / -0.11 %; untuned, 20 x 48 +0.21 / -0.31, 30 x 36 -0.06 /
// -0.46, 40 x 48 -0.15 / -0.68.
TEST(GmshMadeMesh, AWingMeshedByGmshLiftsAsTheBuildersWing) {
#ifndef UPANEL_HAVE_GMSH
  GTEST_SKIP() << "built without the Gmsh library";
#else
  const WingPair w = SolveGmshAndBuiltWing(20, 24, true);
  EXPECT_EQ(w.panels, 2 * 20 * 24 + 168);  // the caps' triangles: Gmsh's, 84 a tip
  EXPECT_NEAR(w.gmsh.total.CL, w.built.total.CL, 0.01 * w.built.total.CL);
  EXPECT_NEAR(w.gmsh.trefftz.CDi, w.built.trefftz.CDi, 0.02 * w.built.trefftz.CDi);
#endif
}

// The same wing meshed into unstructured triangles (Gmsh's default surface mesher from the same
// curve spacing): lift holds to about 1.5 %, the induced drag does not. The shed doublet is
// mu_upper - mu_lower of the two panels on each trailing-edge segment, taken at their centroids,
// which on these triangles sit 0.046 chords off the edge on average (the builder's: 0.0014): the
// Kutta condition acts upstream of the edge and the shed circulation comes out 5.0 % low (Trefftz
// CL 0.3745 against 0.3940 at 30 x 36; extrapolating the solved mu to the edge adds only 1.0 %).
// Measured, CL / CDi against the builder: 20 x 24 -1.52 / -11.8 %, 20 x 48 -0.05
// / -7.1 %, 30 x 36 -0.64 / -9.1 %, 40 x 48 -0.01 / -7.2 %. Asserted as measured at 30 x 36 so
// that a change either way shows; the README says to mesh trailing edges with quadrilaterals.
TEST(GmshMadeMesh, AWingOfUnstructuredTrianglesLiftsWithinTwoPercent) {
#ifndef UPANEL_HAVE_GMSH
  GTEST_SKIP() << "built without the Gmsh library";
#else
  const WingPair w = SolveGmshAndBuiltWing(30, 36, false);
  EXPECT_NEAR(w.gmsh.total.CL, w.built.total.CL, 0.02 * w.built.total.CL);
  EXPECT_NEAR(w.gmsh.trefftz.CDi / w.built.trefftz.CDi, 0.91, 0.04);
#endif
}

}  // namespace
}  // namespace upanel

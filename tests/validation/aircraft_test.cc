// The gallery's canard-wing-body aircraft (gallery/04_aircraft_impulsive_start/case.yaml, Figs.
// 4-5) on a coarser mesh: one watertight surface of three components; every step the component
// loads sum to the total (to 1e-12) and the symmetric aircraft at beta = 0 has no side force,
// roll or yaw (below 1e-10); its inlet and exhaust balance to round-off. No fuselage panel is a
// sliver, and the fuselage's lift (also stretched behind the wing, and at 15 deg) agrees on
// several meshes around.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "solver/case_io/case_file.h"
#include "solver/geometry/mesh_check.h"
#include "solver/geometry/panel.h"
#include "solver/simulation/simulation.h"

namespace upanel {
namespace {

const std::string kAircraft =
    std::string(UPANEL_TEST_DATA_DIR) + "/../../gallery/04_aircraft_impulsive_start/case.yaml";

TEST(Aircraft, ComponentLoadsSumToTheTotalAndTheSymmetricAircraftHasNoLateralLoads) {
  const Case c = LoadCase(kAircraft, {"simulation.steps=12", "geometry.0.fuselage.axial_panels=12",
                                      "geometry.0.fuselage.circumferential_panels=16",
                                      "geometry.1.wing.chordwise_panels=6",
                                      "geometry.2.wing.chordwise_panels=6",
                                      "geometry.2.wing.spanwise_panels=6"});
  ASSERT_EQ(c.mesh.components.size(), 3u);
  ASSERT_EQ(ClosedSurfaces(c.mesh).size(), 1u);
  ASSERT_EQ(c.transpiration_patches.size(), 2u);
  EXPECT_TRUE(c.TranspirationCloses());
  // The nose face and the base are the same 16-gon scaled by sqrt(1 / 0.55): exact to round-off.
  EXPECT_LT(std::abs(c.NetTranspirationFlow()) / -c.transpiration_patches[0].flow, 1e-12);

  Simulation sim(c.mesh, Motion(c.motion_options), c.simulation_options);
  for (int i = 0; i < c.simulation.steps; ++i) {
    const StepResult r = sim.Step();
    ASSERT_TRUE(r.ok) << r.message;
    Coefficients sum;
    for (const Coefficients& k : r.components) {
      sum.CL += k.CL;
      sum.CD += k.CD;
      sum.Cm += k.Cm;
    }
    EXPECT_NEAR(sum.CL, r.total.CL, 1e-12) << "step " << i + 1;
    EXPECT_NEAR(sum.CD, r.total.CD, 1e-12) << "step " << i + 1;
    EXPECT_NEAR(sum.Cm, r.total.Cm, 1e-12) << "step " << i + 1;
    EXPECT_LT(std::abs(r.total.CY), 1e-10) << "step " << i + 1;
    EXPECT_LT(std::abs(r.total.Cl), 1e-10) << "step " << i + 1;
    EXPECT_LT(std::abs(r.total.Cn), 1e-10) << "step " << i + 1;
    // Every component lifts at 10 deg (the fuselage by carry-over).
    for (const Coefficients& k : r.components) EXPECT_GT(k.CL, 0.0) << "step " << i + 1;
  }
}

// The fuselage with the base 1.27 m behind the wing's root trailing edge instead of 0.27 m.
const std::string kStretched =
    "geometry.0.fuselage.sections=[{x: 0.0, width: 0.5, height: 0.5}, {x: 1.5, width: 0.8, "
    "height: 0.85, z: 0.02}, {x: 5.0, width: 0.8, height: 0.8}, {x: 7.0, width: 0.674, height: "
    "0.674}]";

// These were found on the closed base the gallery aircraft had before (its afterbody's closure
// carries a down-load of its own, below), and are checked there.
const std::string kClosedBase = "geometry.0.fuselage.base={shape: flat}";

// area / (longest edge)^2 of the worst fuselage panel: 0.43 for an equilateral triangle, 1 for a
// square; a sliver tends to 0.
double WorstFuselagePanelShape(const Mesh& m) {
  const Component& f = m.components.front();
  double worst = 1.0;
  for (int p = f.first_panel; p < f.first_panel + f.panel_count; ++p) {
    std::array<Vec3, 4> corners;
    for (int k = 0; k < 4; ++k) corners[k] = m.nodes_body[m.panels[p][k]];
    const Panel panel = Panel::FromCorners(corners);
    double longest = 0.0;
    for (int k = 0; k < 4; ++k) longest = std::max(longest, (corners[(k + 1) % 4] - corners[k]).norm());
    worst = std::min(worst, panel.area / (longest * longest));
  }
  return worst;
}

// Where a root's two fuselage lines part behind its trailing edge (and meet ahead of its leading
// edge), they part over two line spacings. Over a root chord, as before, they left slivers: area /
// edge^2 0.049 (0.00044 m^2) ahead of the wing on the gallery's mesh, and on the stretched body a
// panel of 0.00035 m^2 beside the wing's wake path whose mu was 0.28 off its neighbours'. Measured
// now: 0.117 and 0.127.
TEST(Aircraft, TheFuselageHasNoSliversWhereTheRootsLinesPart) {
  for (const std::vector<std::string>& sets :
       {std::vector<std::string>{}, std::vector<std::string>{kStretched}}) {
    const Case c = LoadCase(kAircraft, sets);
    const double worst = WorstFuselagePanelShape(c.mesh);
    RecordProperty(sets.empty() ? "gallery_worst_shape" : "stretched_worst_shape",
                   std::to_string(worst));
    EXPECT_GT(worst, 0.1) << (sets.empty() ? "gallery mesh" : "stretched body");
  }
}

struct AircraftRun {
  double cl = 0.0;             // total, wind axes
  double fuselage_cl = 0.0;
  double fuselage_lowest_cp = 0.0;
};

AircraftRun RunAircraft(std::vector<std::string> sets, int around) {
  sets.push_back("simulation.steps=40");
  sets.push_back("geometry.0.fuselage.circumferential_panels=" + std::to_string(around));
  const Case c = LoadCase(kAircraft, sets);
  Simulation sim(c.mesh, Motion(c.motion_options), c.simulation_options);
  StepResult r;
  for (int i = 0; i < c.simulation.steps; ++i) {
    r = sim.Step();
    EXPECT_TRUE(r.ok) << r.message;
    if (!r.ok) return {};
  }
  AircraftRun out;
  out.cl = r.total.CL;
  out.fuselage_cl = r.components.front().CL;
  const Component& f = c.mesh.components.front();
  for (int p = f.first_panel; p < f.first_panel + f.panel_count; ++p)
    out.fuselage_lowest_cp = std::min(out.fuselage_lowest_cp, sim.cp()[p]);
  return out;
}

// The stretched body (closed base) on 16 to 32 panels around: the fuselage's carry-over lift and the total
// agree and no fuselage panel's Cp runs away. Measured at step 40 on 16 / 20 / 24 / 28 / 32:
// CL_fuselage 0.0530 / 0.0540 / 0.0564 / 0.0547 / 0.0555, CL 0.4880 / 0.4908 / 0.4965 / 0.4946 /
// 0.4960, the fuselage's lowest Cp -4.5 to -5.9 (at the base's rim). Before the mends it was -0.53
// on 20 panels, with Cp -2812 on a sliver beside the wing's wake path, then -910 on a panel whose
// quadratic gradient stencil had four of its seven points on one line through its centroid
// (surface_gradient.cc, kFitConditioning), and on 24 panels -96 on the triangle between the root's
// two lines at its trailing-edge point while the wake's path took the line bending away from the
// TE bisector (fuselage.cc, wake paths); and on 32 panels Cp -60 on that triangle while the
// newest wake row's root node was left free (below).
TEST(Aircraft, AFuselageStretchedBehindTheWingKeepsItsLiftOnFiveMeshes) {
  const std::array<int, 5> around = {16, 20, 24, 28, 32};
  std::array<AircraftRun, 5> runs;
  for (int k = 0; k < 5; ++k) {
    runs[k] = RunAircraft({kStretched, kClosedBase}, around[k]);
    RecordProperty("cl_" + std::to_string(around[k]), std::to_string(runs[k].cl));
    RecordProperty("fuselage_cl_" + std::to_string(around[k]), std::to_string(runs[k].fuselage_cl));
    RecordProperty("lowest_cp_" + std::to_string(around[k]),
                   std::to_string(runs[k].fuselage_lowest_cp));
    EXPECT_GT(runs[k].fuselage_lowest_cp, -10.0) << around[k] << " panels around";
  }
  EXPECT_GT(runs[1].fuselage_cl, 0.0);
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(runs[k].fuselage_cl / runs[1].fuselage_cl, 1.0, 0.1) << around[k] << " around";
    EXPECT_NEAR(runs[k].cl / runs[1].cl, 1.0, 0.02) << around[k] << " panels around";
  }
}

// The newest wake row's root node is kept on the wake's path as it leaves the trailing edge, as
// the older rows' are. Left free, it went with the flow across the triangle between the root's
// two fuselage lines at the TE point, so that part of the triangle lay above the sheet and part
// below and its centroid read the sheet from the wrong side wherever the path's line bent away
// from the flow: at 10 deg on 28 panels around Cp -142 there and CL 0.423 with a three-step
// swing (0.4604 now, 24 around 0.4596, after 80 steps), and at 15 deg on the gallery's 20 Cp -54
// at the canard's TE point and CL_fuselage 0.092 against 0.059 on 24. Measured now at step 40, 20
// / 24 / 28 around: at 10 deg CL_fuselage 0.0434 / 0.0462 / 0.0459 and the fuselage's lowest Cp
// -2.6 / -2.4 / -2.8; at 15 deg 0.0548 / 0.0594 / 0.0583 and -4.1 / -4.3 / -4.8.
TEST(Aircraft, TheTrailingEdgeTriangleReadsTheSheetFromItsOwnSideAtTwoIncidences) {
  for (const char* alpha : {"motion.alpha_deg=10", "motion.alpha_deg=15"}) {
    const AircraftRun fine = RunAircraft({alpha, kClosedBase}, 24);
    const std::string tag = std::string(alpha).substr(std::string("motion.alpha_deg=").size());
    RecordProperty("cl_" + tag + "_24", std::to_string(fine.cl));
    RecordProperty("fuselage_cl_" + tag + "_24", std::to_string(fine.fuselage_cl));
    for (int around : {20, 28}) {
      const AircraftRun run = RunAircraft({alpha, kClosedBase}, around);
      const std::string key = tag + "_" + std::to_string(around);
      RecordProperty("cl_" + key, std::to_string(run.cl));
      RecordProperty("fuselage_cl_" + key, std::to_string(run.fuselage_cl));
      RecordProperty("lowest_cp_" + key, std::to_string(run.fuselage_lowest_cp));
      EXPECT_GT(run.fuselage_lowest_cp, -10.0) << alpha << ", " << around << " panels around";
      EXPECT_NEAR(run.fuselage_cl / fine.fuselage_cl, 1.0, 0.1) << alpha << ", " << around;
      EXPECT_NEAR(run.cl / fine.cl, 1.0, 0.03) << alpha << ", " << around << " panels around";
    }
  }
}

// The gallery aircraft's base sheds (and its exhaust blows into the region behind it). The two
// wakes' root edges reach the base's rim along the fuselage and go on behind it along body x; the
// base's wake tube leaves the same rim nodes, and its doublet jumps there by about the root's (the
// side panels above and below each path differ by it). The tube's column from each such node now
// goes on with the root edge, so that the two edges' vortices cancel; left free, the column and
// the root edge ran apart behind the base, a vortex pair of the root's strength beside the body:
// on 20 axial panels CL 0.6146 and Cm -0.0547 against 0.5524 and -0.0167 on 40, and the wing's CL
// see-sawed (largest second difference 0.116 over V t / c 0.4-1.5). Measured now after 80 steps,
// 20 / 40 axial: CL 0.5526 / 0.5519, Cm -0.0200 / -0.0193, second difference 0.039 on 20. The
// rest of that see-saw (three steps: the starting vortices' feet passing the fuselage's 0.3 m
// axial panels at 0.1 m a step) went when the fuselage felt the frozen wake's potential as the
// mean over 3 x 3 points of each panel near the wake (WakeOptions::junction_potential_points,
// nineteenth session): CL 0.5539 / 0.5537, the largest second difference of the wing's CL
// 0.0044, the fuselage's 0.0033 and the total's 0.0053 (at its centroid 0.039, 0.050 and
// 0.090). (With
// the closed base Cm did not converge: 0.0277 / 0.0243 / 0.0222 on 20 / 30 / 40, the closure's
// own down-load on the last half metre resolving slowly.)
TEST(Aircraft, AShedBaseTakesTheRootEdgesOnAndConvergesInTheAxialCount) {
  std::array<double, 2> cl{}, cm{};
  double largest_second_difference = 0.0, fuselage_second_difference = 0.0,
         total_second_difference = 0.0;
  const std::array<int, 2> axial = {20, 40};
  for (int k = 0; k < 2; ++k) {
    const Case c =
        LoadCase(kAircraft, {"geometry.0.fuselage.axial_panels=" + std::to_string(axial[k])});
    ASSERT_TRUE(c.mesh.shedding_lines.front().open_base);
    int wing = -1;
    for (size_t i = 0; i < c.mesh.components.size(); ++i)
      if (c.mesh.components[i].name == "wing") wing = static_cast<int>(i);
    ASSERT_GE(wing, 0);
    ASSERT_EQ(c.mesh.components[0].name, "fuselage");
    Simulation sim(c.mesh, Motion(c.motion_options), c.simulation_options);
    std::vector<double> wing_cl, fuselage_cl, total_cl, travel;
    StepResult r;
    for (int i = 0; i < c.simulation.steps; ++i) {
      r = sim.Step();
      ASSERT_TRUE(r.ok) << r.message;
      wing_cl.push_back(r.components[wing].CL);
      fuselage_cl.push_back(r.components[0].CL);
      total_cl.push_back(r.total.CL);
      travel.push_back(r.time * c.motion_options.speed / c.simulation_options.reference.chord);
    }
    cl[k] = r.total.CL;
    cm[k] = r.total.Cm;
    RecordProperty("cl_" + std::to_string(axial[k]), std::to_string(cl[k]));
    RecordProperty("cm_" + std::to_string(axial[k]), std::to_string(cm[k]));
    if (k == 0) {
      auto second_difference = [&](const std::vector<double>& v) {
        double largest = 0.0;
        for (size_t i = 1; i + 1 < v.size(); ++i)
          if (travel[i] >= 0.4 && travel[i] <= 1.5)
            largest = std::max(largest, std::abs(v[i + 1] - 2.0 * v[i] + v[i - 1]));
        return largest;
      };
      largest_second_difference = second_difference(wing_cl);
      fuselage_second_difference = second_difference(fuselage_cl);
      total_second_difference = second_difference(total_cl);
      std::printf("20 axial: largest second difference of CL over V t / c 0.4-1.5: wing %.4f, "
                  "fuselage %.4f, total %.4f\n", largest_second_difference,
                  fuselage_second_difference, total_second_difference);
    }
    std::printf("%d axial: CL %.4f, Cm %.4f\n", axial[k], cl[k], cm[k]);
  }
  EXPECT_NEAR(cl[0] / cl[1], 1.0, 0.01);
  EXPECT_NEAR(cm[0] / cm[1], 1.0, 0.1);
  EXPECT_LT(largest_second_difference, 0.012);
  EXPECT_LT(fuselage_second_difference, 0.012);
  EXPECT_LT(total_second_difference, 0.02);
}

}  // namespace
}  // namespace upanel

// Slender delta wings with leading-edge separation (the delta-wing issue; Katz & Maskew 1988,
// Figs. 14-16): sheets shed from both leading edges of a thin AR 1 delta and rolled up give the
// vortex lift that attached potential flow lacks.
// References:
// - Polhamus' experiment for sharp-edged AR 1 deltas (NASA TN D-3767, Fig. 12; digitised points in
//   tests/data/polhamus_delta_AR1_CL_experiment.csv): CL at 20 deg by linear interpolation of the
//   Ref. 13 series, 0.711.
// - Polhamus' potential constant Kp = 1.34 /rad (tests/data/polhamus_delta_AR1_CL_theory.csv).
// The case is tests/data/cases/delta_ar1_leading_edge.yaml (the paper's finer grid: 16 spanwise
// panels, V dt / c = 0.05).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "solver/case_io/case_file.h"
#include "solver/case_io/csv_table.h"
#include "solver/simulation/simulation.h"

namespace upanel {
namespace {

constexpr double kDeg = kPi / 180.0;
const std::string kCase = std::string(UPANEL_TEST_DATA_DIR) + "/cases/delta_ar1_leading_edge.yaml";

// The measured CL at `alpha_deg` (the Ref. 13 series, linearly interpolated).
double ExperimentCL(double alpha_deg) {
  const CsvTable t = CsvTable::Read(std::string(UPANEL_TEST_DATA_DIR) + "/polhamus_delta_AR1_CL_experiment.csv")
                         .Where("source_ref", "Ref.13");
  const std::vector<double> a = t.NumericColumn("alpha_deg"), cl = t.NumericColumn("CL");
  std::vector<std::pair<double, double>> points;
  for (size_t i = 0; i < a.size(); ++i) points.emplace_back(a[i], cl[i]);
  std::sort(points.begin(), points.end());
  for (size_t i = 1; i < points.size(); ++i) {
    if (points[i].first >= alpha_deg) {
      const double w = (alpha_deg - points[i - 1].first) / (points[i].first - points[i - 1].first);
      return (1.0 - w) * points[i - 1].second + w * points[i].second;
    }
  }
  ADD_FAILURE() << "alpha " << alpha_deg << " beyond the Ref. 13 series";
  return std::nan("");
}

// Where segment p -> q passes through triangle (a, b, c), if it does (an independent check of
// the solver's own guard).
bool Crosses(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a);
  const double dp = n.dot(p - a), dq = n.dot(q - a);
  if (dp * dq >= 0.0) return false;  // both on one side (or touching)
  const Vec3 x = p + (dp / (dp - dq)) * (q - p);
  const double s1 = n.dot((b - a).cross(x - a)), s2 = n.dot((c - b).cross(x - b)),
               s3 = n.dot((a - c).cross(x - c));
  return (s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0);
}

// Each wake node's place relative to the wing (body frame) after step n, for the body where the
// next step finds it.
std::vector<std::vector<Vec3>> NodesRelativeToBody(const Simulation& sim) {
  const MotionState next = sim.motion().At((sim.step() + 1) * sim.options().time_step);
  std::vector<std::vector<Vec3>> out;
  for (const WakeSheet& sheet : sim.wake().sheets()) {
    std::vector<Vec3> nodes;
    for (const auto& row : sheet.node_rows)
      for (const Vec3& x : row) nodes.push_back(next.body_to_inertial.transpose() * (x - next.origin_inertial));
    out.push_back(std::move(nodes));
  }
  return out;
}

TEST(DeltaWing, LeadingEdgeSheetsGiveTheVortexLiftAtTwentyDegrees) {
  const Case c = LoadCase(kCase);
  Simulation sim(c.mesh, Motion(c.motion_options), c.simulation_options);
  ASSERT_EQ(sim.mesh().shedding_lines.size(), 3u);  // te, le_right, le_left
  std::vector<double> cl;
  std::vector<std::vector<Vec3>> before = NodesRelativeToBody(sim);
  int crossings = 0;
  for (int n = 0; n < c.simulation_options.steps; ++n) {
    const StepResult r = sim.Step();
    ASSERT_TRUE(r.ok) << r.message;
    cl.push_back(r.total.CL);
    // Row r of a sheet before the step is row r + 1 after it (the new row 0 is the edge).
    const std::vector<std::vector<Vec3>> after = NodesRelativeToBody(sim);
    for (size_t l = 0; l < after.size(); ++l) {
      const int width = sim.wake().sheets()[l].Edges() + 1;
      for (size_t i = 0; i < before[l].size(); ++i) {
        const size_t j = i + width;
        if (j >= after[l].size()) break;
        for (const Panel& p : sim.panels_body()) {
          if (Crosses(before[l][i], after[l][j], p.corners[0], p.corners[1], p.corners[2]) ||
              Crosses(before[l][i], after[l][j], p.corners[0], p.corners[2], p.corners[3]))
            ++crossings;
        }
      }
    }
    before = after;
  }
  EXPECT_EQ(crossings, 0) << "wake node steps through the wing";
  const double measured = ExperimentCL(20.0);
  const double last = cl.back();
  std::printf("AR 1 delta, alpha 20 deg, LE separation: CL %.4f, experiment %.4f (%+.1f %%); "
              "potential line Kp sin cos^2 = %.4f\n",
              last, measured, 100.0 * (last / measured - 1.0),
              1.34 * std::sin(20 * kDeg) * std::pow(std::cos(20 * kDeg), 2));
  EXPECT_NEAR(last, measured, 0.10 * measured);
  // Settled: the last 20 steps (one root chord of travel) within 0.5 %.
  const auto [lo, hi] = std::minmax_element(cl.end() - 20, cl.end());
  EXPECT_LT(*hi - *lo, 0.005 * last);
  // The sheet's doublet level stays put (the drift that sheets joined at the apex had).
  const Eigen::VectorXd& mu = sim.mu();
  EXPECT_LT(mu.minCoeff(), 0.2 * mu.maxCoeff());
}

TEST(DeltaWing, AttachedFlowStaysOnThePotentialLine) {
  const Case c = LoadCase(kCase, {"geometry.0.wing.shedding=[trailing_edge]", "motion.alpha_deg=5",
                                  "simulation.steps=60"});
  Simulation sim(c.mesh, Motion(c.motion_options), c.simulation_options);
  ASSERT_EQ(sim.mesh().shedding_lines.size(), 1u);
  const SimulationSummary s = sim.Run();
  ASSERT_EQ(s.termination, Termination::kCompleted) << s.message;
  const double a = 5 * kDeg;
  const double kp = s.last.total.CL / (std::sin(a) * std::cos(a) * std::cos(a));
  std::printf("AR 1 delta, alpha 5 deg, attached: Kp %.4f against Polhamus' 1.34 (%+.1f %%)\n", kp,
              100.0 * (kp / 1.34 - 1.0));
  EXPECT_NEAR(kp, 1.34, 0.05 * 1.34);
}

}  // namespace
}  // namespace upanel

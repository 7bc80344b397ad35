// The newest wake row's linear doublet (Simulation, Step 3): Gauss-Legendre along the row, plain
// away from it and graded towards the points near it, against the midpoint rule on constant
// sub-rows. With exact kernels (far_field_factor 1e6, no point doublets) every rule integrates the
// same linear distribution, so the midpoint rule on many sub-rows is the converged reference and
// the lift histories differ by the rules' errors only.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "solver/case_io/case_file.h"
#include "solver/simulation/simulation.h"

namespace upanel {
namespace {

struct Rule {
  bool gauss = true;       // WakeOptions::newest_row_gauss
  double sub_rows = 1.0;   // WakeOptions::newest_row_sub_rows
  bool graded = false;     // WakeOptions::newest_row_graded
};

std::vector<double> LiftHistory(const std::string& text, const Rule& rule) {
  const Case c = LoadCaseFromString(text, "quadrature.yaml");
  SimulationOptions so = c.simulation_options;
  so.far_field_factor = 1e6;
  so.wake.newest_row_gauss = rule.gauss;
  so.wake.newest_row_sub_rows = rule.sub_rows;
  so.wake.newest_row_graded = rule.graded;
  Simulation sim(c.mesh, Motion(c.motion_options), so);
  std::vector<double> cl;
  for (int i = 0; i < so.steps; ++i) {
    const StepResult r = sim.Step();
    EXPECT_TRUE(r.ok) << r.message;
    if (!r.ok) break;
    cl.push_back(r.total.CL);
  }
  return cl;
}

double MaxDifference(const std::vector<double>& a, const std::vector<double>& b) {
  EXPECT_EQ(a.size(), b.size());
  double d = 0.0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

std::string Wing(const std::string& section) {
  // A row 0.4 chord long beside trailing-edge panels of about 0.015 chord (10 cosine panels):
  // the trailing-edge panels' points are a few hundredths of the row's length from it.
  return "name: quadrature\n"
         "geometry:\n"
         "  - wing: {name: wing, " + section + ", span: 4.0, root_chord: 1.0, mirror: true,\n"
         "           chordwise_panels: 10, chordwise_spacing: cosine, spanwise_panels: 3}\n"
         "motion: {speed: 10.0, alpha_deg: 6}\n"
         "simulation: {steps: 12, time_step: 0.04, wake: {rollup: true}}\n";
}

TEST(NewestRowQuadrature, GaussLegendreMatchesTheMidpointRuleToItsErrorAndGradedConverges) {
  // Thick wing (Dirichlet rows: doublet potentials) and thin sheet (Neumann rows: the normal
  // velocity of the parts' rings) through the impulsive start, with rollup.
  for (const std::string section : {"airfoil: naca0012", "airfoil: flat, thin: true"}) {
    const bool thick = section == "airfoil: naca0012";
    const std::string text = Wing(section);
    const std::vector<double> standard = LiftHistory(text, {});
    const std::vector<double> old_rule = LiftHistory(text, {.gauss = false});  // 32 sub-rows
    const std::vector<double> graded = LiftHistory(text, {.graded = true});
    const std::vector<double> reference = LiftHistory(text, {.gauss = false, .sub_rows = 32.0});
    ASSERT_EQ(standard.size(), 12u);
    const double far = MaxDifference(standard, old_rule);
    const double converged = MaxDifference(graded, reference);
    const double old_error = MaxDifference(old_rule, reference);
    char text_out[96];
    std::snprintf(text_out, sizeof text_out, "far %.3g, graded %.3g, old rule %.3g", far,
                  converged, old_error);
    RecordProperty(thick ? "thick_max_dCL" : "thin_max_dCL", text_out);
    // The default (Gauss-Legendre away from the row, the old sub-rows near it) against the old
    // rule everywhere: the far pairs' share of the midpoint rule's error, measured 5.6e-6
    // (thick) and 5.1e-6 (thin); and not zero, or the quadrature never ran.
    EXPECT_LT(far, 2e-5) << section << ": CL " << standard.back();
    EXPECT_GT(far, 1e-12) << section;
    // The graded rule near the row against 1024 sub-rows: measured 4.9e-7 and 1.2e-6, about
    // the reference's own error (256 sub-rows were 7.3e-6 and 1.7e-5 from it); the old rule's
    // 32 sub-rows 3.4e-4 and 6.4e-4.
    EXPECT_LT(converged, 3e-6) << section;
    EXPECT_GT(old_error, 30.0 * converged) << section;
  }
}

}  // namespace
}  // namespace upanel

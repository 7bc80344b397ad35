// The newest wake row's linear doublet (Simulation, Step 3): Gauss-Legendre along the row at
// points away from it against the midpoint rule on 4-32 constant sub-rows everywhere, which was
// the only rule before. With exact kernels (far_field_factor 1e6, no point doublets) the two
// integrate the same linear distribution, so the lift histories differ by the midpoint rule's
// own error only.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <string>
#include <vector>

#include "solver/case_io/case_file.h"
#include "solver/simulation/simulation.h"

namespace upanel {
namespace {

std::vector<double> LiftHistory(const std::string& text, bool gauss) {
  const Case c = LoadCaseFromString(text, "quadrature.yaml");
  SimulationOptions so = c.simulation_options;
  so.far_field_factor = 1e6;
  so.wake.newest_row_gauss = gauss;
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
  // A row 0.4 chord long beside trailing-edge panels of 0.015 chord (10 cosine panels): the near
  // points take 32 sub-rows, the rest of the wing Gauss-Legendre.
  return "name: quadrature\n"
         "geometry:\n"
         "  - wing: {name: wing, " + section + ", span: 4.0, root_chord: 1.0, mirror: true,\n"
         "           chordwise_panels: 10, chordwise_spacing: cosine, spanwise_panels: 3}\n"
         "motion: {speed: 10.0, alpha_deg: 6}\n"
         "simulation: {steps: 12, time_step: 0.04, wake: {rollup: true}}\n";
}

TEST(NewestRowQuadrature, GaussLegendreAwayFromTheRowIsTheMidpointRuleToItsOwnError) {
  // Thick wing (Dirichlet rows: doublet potentials) and thin sheet (Neumann rows: the normal
  // velocity of the sub-rows' rings) through the impulsive start, with rollup.
  for (const std::string section : {"airfoil: naca0012", "airfoil: flat, thin: true"}) {
    const std::vector<double> gauss = LiftHistory(Wing(section), true);
    const std::vector<double> midpoint = LiftHistory(Wing(section), false);
    ASSERT_EQ(gauss.size(), 12u);
    const double d = MaxDifference(gauss, midpoint);
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", d);
    RecordProperty(section == "airfoil: naca0012" ? "thick_max_dCL" : "thin_max_dCL", text);
    // Measured 5.6e-6 (thick) and 5.1e-6 (thin): the far pairs' share of the midpoint rule's
    // error. Against the midpoint rule on 256 sub-rows the Gauss run is the closer of the two,
    // by about that much (the near pairs' 32 sub-rows, common to both, are 3.4e-4 and 6.4e-4
    // off there).
    EXPECT_LT(d, 2e-5) << section << ": CL " << gauss.back();
    // Not the same sums: the quadrature did run (a zero would mean it never engaged).
    EXPECT_GT(d, 1e-12) << section;
  }
}

}  // namespace
}  // namespace upanel

// Trefftz-plane induced drag (issue 7) from steady solutions: an elliptic planform, whose ideal
// loading gives CDi = CL^2 / (pi AR) (e = 1, Prandtl), and rectangular wings, whose span
// efficiency from lifting-surface theory is a little below 1 (about 0.97-0.99 for AR 4-8, e.g.
// Katz & Plotkin, Low-Speed Aerodynamics, Fig. 12.13), converging with the spanwise count.
// The induced drag converges fast in the spanwise count (0.004217, 0.004225 at 12 and 24 panels
// per half on AR 8); the lift of constant-strength strips falls slowly, about as 1/N (0.3288,
// 0.3250), so on coarse spanwise meshes e comes out above 1: the bound applies from 24 panels.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "solver/geometry/wing_builder.h"
#include "solver/loads/trefftz_drag.h"
#include "solver/simulation/simulation.h"

namespace upanel {
namespace {

constexpr double kDeg = kPi / 180.0;

struct TrefftzResult {
  double cl_pressure = 0.0;  // near field, integrated pressure
  double cl = 0.0, cdi = 0.0, aspect_ratio = 0.0;  // far field
  double Efficiency() const { return cl * cl / (kPi * aspect_ratio * cdi); }
};

TrefftzResult SolveAndTrefftz(const Mesh& mesh, double alpha) {
  MotionOptions mo;
  mo.speed = 1.0;
  mo.alpha = alpha;
  SimulationOptions so;
  so.steps = 1;
  Simulation sim(mesh, Motion(mo), so);
  const StepResult r = sim.SolveSteady();
  std::vector<std::vector<double>> edge_mu;
  for (const SheddingLine& line : sim.mesh().shedding_lines) {
    std::vector<double> m;
    for (size_t k = 0; k < line.upper_panels.size(); ++k)
      m.push_back(sim.mu()(line.upper_panels[k]) - sim.mu()(line.lower_panels[k]));
    edge_mu.push_back(m);
  }
  const ReferenceValues& ref = sim.options().reference;
  TrefftzResult t;
  t.cl_pressure = r.total.CL;
  const TrefftzLoads far = TrefftzPlaneLoads(sim.mesh(), sim.panels_body(), edge_mu,
                                             r.state.OnsetVelocity(ref.point_body), ref);
  t.cl = far.CL;
  t.cdi = far.CDi;
  t.aspect_ratio = ref.span * ref.span / ref.area;
  return t;
}

// Elliptic chord c(y) = c0 sqrt(1 - (2y/b)^2) with a straight quarter-chord line, sections at
// cosine-spaced stations y = (b/2) cos(theta); the tip section sits at theta = pi / (8 n) (a
// chord of 0.05 c0 for n = 8) since a zero chord makes no panels.
Mesh EllipticWing(double span, double c0, int stations) {
  WingOptions o;
  o.name = "elliptic";
  o.mirror = true;
  o.chordwise_intervals = 12;
  o.spanwise_intervals = {1};
  const Airfoil section = Airfoil::Naca4("0006", 100);
  for (int k = 0; k <= stations; ++k) {
    const double theta = kPi / 2.0 - (kPi / 2.0 - kPi / (8.0 * stations)) * k / stations;
    WingSection s;
    s.chord = c0 * std::sin(theta);
    s.leading_edge_body = Vec3(0.25 * (c0 - s.chord), 0.5 * span * std::cos(theta), 0.0);
    s.airfoil = section;
    o.sections.push_back(s);
  }
  return WingBuilder(o).Build();
}

TEST(TrefftzDrag, EllipticPlanformHasCdiOfCl2OverPiAR) {
  const TrefftzResult t = SolveAndTrefftz(EllipticWing(8.0, 1.0, 24), 4.0 * kDeg);
  std::printf("elliptic planform AR %.3f: CL %.5f (pressure %.5f) CDi %.6f CL^2/(pi AR) %.6f "
              "e %.4f\n", t.aspect_ratio, t.cl, t.cl_pressure, t.cdi,
              t.cl * t.cl / (kPi * t.aspect_ratio), t.Efficiency());
  EXPECT_NEAR(t.Efficiency(), 1.0, 0.03);
}

TEST(TrefftzDrag, RectangularAR8SpanEfficiencyBelowOneAndConverging) {
  std::vector<double> e;
  for (int n : {12, 24, 48}) {
    WingPlanform p;
    p.span = 8.0;
    p.root_chord = 1.0;
    p.airfoil = Airfoil::Naca4("0006", 100);
    WingOptions o = p.ToWingOptions();
    o.chordwise_intervals = 12;
    o.spanwise_intervals = {n};
    o.spanwise_spacing = Spacing::kCosine;
    const TrefftzResult t = SolveAndTrefftz(WingBuilder(o).Build(), 4.0 * kDeg);
    std::printf("rectangular AR 8, %d spanwise per half: CL %.5f (pressure %.5f) CDi %.6f "
                "e %.4f\n", n, t.cl, t.cl_pressure, t.cdi, t.Efficiency());
    e.push_back(t.Efficiency());
    if (n >= 24) {
      EXPECT_GT(t.Efficiency(), 0.93);
      EXPECT_LT(t.Efficiency(), 1.0);
    }
  }
  // Converging: each doubling changes e by less than the one before.
  EXPECT_LT(std::abs(e[2] - e[1]), std::abs(e[1] - e[0]) + 1e-4);
}

TEST(TrefftzDrag, NoLiftNoDragAndDragGrowsAsLiftSquared) {
  WingPlanform p;
  p.span = 6.0;
  p.root_chord = 1.0;
  p.airfoil = Airfoil::Naca4("0012", 100);
  WingOptions o = p.ToWingOptions();
  o.chordwise_intervals = 10;
  o.spanwise_intervals = {8};
  const Mesh mesh = WingBuilder(o).Build();
  const TrefftzResult zero = SolveAndTrefftz(mesh, 0.0);
  const TrefftzResult a2 = SolveAndTrefftz(mesh, 2.0 * kDeg), a4 = SolveAndTrefftz(mesh, 4.0 * kDeg);
  std::printf("AR 6: CDi at 0, 2, 4 deg: %.3g %.6f %.6f\n", zero.cdi, a2.cdi, a4.cdi);
  EXPECT_LT(std::abs(zero.cdi), 1e-12);
  EXPECT_NEAR(a4.cdi / a2.cdi, std::pow(a4.cl / a2.cl, 2), 1e-3 * a4.cdi / a2.cdi);
}

}  // namespace
}  // namespace upanel

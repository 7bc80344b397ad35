// Zero-thickness lifting surfaces (issue 7, part 3): a wing built with `thin` is one doublet sheet
// with a Neumann condition, solved in the same system as thick (Dirichlet) bodies.
// References:
// - Tuck's lifting-surface lift slopes of flat rectangular plates (tests/data/rect_wing_lift_slope.csv).
// - Polhamus' potential-flow constant of an AR 1 delta, Kp = 1.34 /rad (NASA TN D-3767, backed out
//   of its Fig. 12; tests/data/polhamus_delta_AR1_CL_theory.csv).
// - Thin-airfoil theory: the zero-lift angle of a NACA 4-digit mean line (Abbott & von Doenhoff,
//   Eq. 4.xx: alpha_L0 = -(1/pi) Int z_c'(x) (1 - cos theta) d theta), computed here by quadrature.
// - The same configuration with a 1 %-thick wing (NACA 0001) in place of the sheet.
// - Theodorsen's heave response (tests/data/theodorsen_function_and_heave_lift.csv).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include <Eigen/Dense>

#include "solver/case_io/csv_table.h"
#include "solver/geometry/body_of_revolution.h"
#include "solver/geometry/wing_builder.h"
#include "solver/simulation/simulation.h"

namespace upanel {
namespace {

constexpr double kDeg = kPi / 180.0;

double TableValue(const std::string& file, const std::string& key_column, double key,
                  const std::string& column) {
  const CsvTable t = CsvTable::Read(std::string(UPANEL_TEST_DATA_DIR) + "/" + file);
  const std::vector<double> keys = t.Numbers(key_column), values = t.Numbers(column);
  for (size_t i = 0; i < keys.size(); ++i)
    if (std::abs(keys[i] - key) < 1e-9) return values[i];
  ADD_FAILURE() << "no row " << key_column << " = " << key << " in " << file;
  return std::nan("");
}

WingOptions ThinRectangle(double aspect_ratio, const Airfoil& airfoil, int chordwise, int spanwise) {
  WingPlanform p;
  p.span = aspect_ratio;
  p.root_chord = 1.0;
  p.airfoil = airfoil;
  p.thin = true;
  p.mirror = true;
  WingOptions o = p.ToWingOptions();
  o.chordwise_intervals = chordwise;
  o.spanwise_intervals = {spanwise};
  o.spanwise_spacing = Spacing::kCosine;
  return o;
}

// The steady solution at alpha (V = 1 m/s), the simulation kept for its per-panel results.
std::unique_ptr<Simulation> SolvedSteady(const Mesh& mesh, double alpha, StepResult* result) {
  MotionOptions mo;
  mo.speed = 1.0;
  mo.alpha = alpha;
  SimulationOptions so;
  so.steps = 1;
  auto sim = std::make_unique<Simulation>(mesh, Motion(mo), so);
  *result = sim->SolveSteady();
  return sim;
}

StepResult Steady(const Mesh& mesh, double alpha) {
  StepResult r;
  SolvedSteady(mesh, alpha, &r);
  return r;
}

// The normal-force slope: CN / sin(alpha). A flat sheet's pressure carries no leading-edge
// suction, so its near-field CL is CN cos(alpha); CN is linear in sin(alpha) in potential flow.
double NormalForceSlope(const Mesh& mesh, double alpha) {
  return Steady(mesh, alpha).total.force_body.z() / std::sin(alpha);
}

// Flat rectangular plates: 12 cosine chordwise panels, 40 cosine spanwise per half. The spanwise
// convergence is about 1/N (AR 6: 4.331, 4.272, 4.242 at 10, 20, 40 per half), from above.
TEST(ThinSheet, FlatRectangularPlatesMatchTuckWithinOnePointFivePercent) {
  for (double ar : {4.0, 6.0, 8.0}) {
    const double tuck = TableValue("rect_wing_lift_slope.csv", "AR", ar, "CLa_Tuck_rect");
    const double cla =
        NormalForceSlope(WingBuilder(ThinRectangle(ar, Airfoil::FlatPlate(), 12, 40)).Build(), 2 * kDeg);
    std::printf("AR %g: CL_alpha %.4f, Tuck %.4f (%+.2f %%)\n", ar, cla, tuck, 100 * (cla / tuck - 1));
    EXPECT_NEAR(cla / tuck, 1.0, 0.015) << "AR " << ar;
  }
}

// On a sheet the steady lift hardly depends on the chordwise count: the gradient's chordwise sum
// is the trailing-edge doublet, and the lattice's tangency points (SheetLattice) move the 2-D lift
// of a cosine-spaced plate by +0.5 % at 8 panels. 8 and 12 panels are within 0.5 % of 24.
TEST(ThinSheet, LiftSlopeIsConvergedInChordwiseCountFromEightPanels) {
  const double fine =
      NormalForceSlope(WingBuilder(ThinRectangle(6.0, Airfoil::FlatPlate(), 24, 16)).Build(), 2 * kDeg);
  for (int nc : {8, 12}) {
    const double cla =
        NormalForceSlope(WingBuilder(ThinRectangle(6.0, Airfoil::FlatPlate(), nc, 16)).Build(), 2 * kDeg);
    std::printf("AR 6, %d chordwise: %.4f (24: %.4f)\n", nc, cla, fine);
    EXPECT_NEAR(cla / fine, 1.0, 0.005) << nc << " chordwise panels";
  }
}

// An AR 1 flat delta in attached flow: its lift slope is Polhamus' potential constant Kp.
TEST(ThinSheet, FlatDeltaOfAspectRatioOneMatchesPolhamusKpWithinFivePercent) {
  const double kp = 1.34;  // tests/data/polhamus_delta_AR1_CL_theory.csv header: Kp = 1.34 +- 0.01
  WingPlanform p;
  p.name = "delta";
  p.span = 1.0;
  p.root_chord = 2.0;  // S = b c_root / 2, so AR = 2 b / c_root = 1
  p.taper_ratio = 0.0;
  p.le_sweep = std::atan(4.0 / 1.0);  // tan(LE sweep) = 4 / AR
  p.airfoil = Airfoil::FlatPlate();
  p.thin = true;
  p.mirror = true;
  ASSERT_NEAR(p.span * p.span / p.PlanformArea(), 1.0, 1e-12);
  WingOptions o = p.ToWingOptions();
  o.chordwise_intervals = 12;
  o.spanwise_intervals = {16};
  o.spanwise_spacing = Spacing::kCosine;
  const double cla = NormalForceSlope(WingBuilder(o).Build(), 4 * kDeg);
  std::printf("AR 1 delta: CL_alpha %.4f, Kp %.2f (%+.2f %%)\n", cla, kp, 100 * (cla / kp - 1));
  EXPECT_NEAR(cla / kp, 1.0, 0.05);
}

// Thin-airfoil theory's zero-lift angle of a NACA 4-digit mean line, by quadrature in theta.
double ThinAirfoilZeroLiftAngle(double m, double p) {
  const int n = 20000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double theta = kPi * (i + 0.5) / n;
    const double x = 0.5 * (1.0 - std::cos(theta));
    const double slope = x < p ? 2.0 * m / (p * p) * (p - x) : 2.0 * m / ((1 - p) * (1 - p)) * (p - x);
    sum -= slope * (std::cos(theta) - 1.0) * kPi / n;
  }
  return sum / kPi;
}

// A cambered sheet (the NACA 2412 mean line) on an untwisted wing has the 2-D zero-lift angle
// (lifting-line theory). It converges about as 1/N in the chordwise count, from below: -1.951,
// -2.039, -2.083 deg on 12, 24, 48 panels (AR 8, 16 per half), against -2.077.
TEST(ThinSheet, CamberedSheetHasTheThinAirfoilZeroLiftAngle) {
  const double expected = ThinAirfoilZeroLiftAngle(0.02, 0.4);  // -2.08 deg
  const Mesh mesh = WingBuilder(ThinRectangle(8.0, Airfoil::Naca4("2412", 60), 24, 16)).Build();
  const double cn0 = Steady(mesh, 0.0).total.force_body.z();
  const double cn4 = Steady(mesh, 4 * kDeg).total.force_body.z();
  // CN is linear in sin(alpha) and cos(alpha): CN = a sin(alpha) + b cos(alpha).
  const double a = (cn4 - cn0 * std::cos(4 * kDeg)) / std::sin(4 * kDeg);
  const double alpha0 = -std::atan2(cn0, a);
  std::printf("NACA 2412 sheet: alpha_L0 %.3f deg, thin-airfoil theory %.3f deg\n", alpha0 / kDeg,
              expected / kDeg);
  EXPECT_NEAR(alpha0 / expected, 1.0, 0.03);
}

// The mixed system: a wing above a thick body of revolution (not touching). The thin wing and a
// 1 %-thick wing (NACA 0001, Dirichlet) give the same total CL within 2 %.
TEST(ThinSheet, ThinWingBesideAThickBodyMatchesAOnePercentThickWing) {
  auto configuration = [](bool thin) {
    WingOptions o = ThinRectangle(6.0, thin ? Airfoil::FlatPlate() : Airfoil::Naca4("0001", 120), 12, 12);
    o.thin = thin;
    Mesh mesh = WingBuilder(o).Build();
    BodyOfRevolutionOptions b = BodyOfRevolution::EllipsoidOptions(1.5, 0.2, 24, 16);
    b.origin_body = Vec3(0.5, 0.0, -0.35);  // centre below mid-chord, 0.15 c below the wing
    mesh.Append(BodyOfRevolution(b).Build());
    return mesh;
  };
  const StepResult thin = Steady(configuration(true), 4 * kDeg);
  const StepResult thick = Steady(configuration(false), 4 * kDeg);
  std::printf("wing + body: CL thin %.4f, NACA 0001 %.4f (%+.2f %%); body CL thin %.4f thick %.4f\n",
              thin.total.CL, thick.total.CL, 100 * (thin.total.CL / thick.total.CL - 1),
              thin.components[1].CL, thick.components[1].CL);
  EXPECT_NEAR(thin.total.CL / thick.total.CL, 1.0, 0.02);
  // The body feels the wing: its own lift is not zero and agrees in sign.
  EXPECT_GT(thin.components[1].CL * thick.components[1].CL, 0.0);
}

// Heave of a thin AR 40 plate at k = 0.5, h0/c = 0.05, frozen wake, 40 steps per cycle; midspan
// section lift against Theodorsen, on 20 chordwise panels (12 cosine spanwise per half), and
// closer than on 10. With tangency at the panel midpoints the added mass was that of a longer
// plate (|cl| / (h0/b) 2.134, 2.044, 1.991 on 10, 20, 40 panels); with SheetLattice's points
// 1.985, 1.940, 1.930 (Theodorsen 1.904; at k 2 on 20 panels 13.60 against 13.54).
struct MidspanHarmonic {
  double amplitude = 0.0, phase_deg = 0.0;  // of the section cl (per unit of the motion), [deg]
};

// Midspan section cl of an AR 40 flat sheet over the last two of four cycles of `mo` (frozen wake,
// 40 steps per cycle at mo's frequency): amplitude and phase against sin(omega t).
MidspanHarmonic MidspanResponse(const MotionOptions& mo, double omega, int chordwise) {
  const int per_cycle = 40;
  SimulationOptions so;
  so.wake.rollup = false;
  so.time_step = 2.0 * kPi / omega / per_cycle;
  so.steps = 4 * per_cycle;
  Simulation sim(WingBuilder(ThinRectangle(40.0, Airfoil::FlatPlate(), chordwise, 12)).Build(),
                 Motion(mo), so);
  const std::vector<Strip>& strips = sim.mesh().components[0].strips;
  int mid = 0;
  for (int s = 0; s < static_cast<int>(strips.size()); ++s)
    if (std::abs(strips[s].span_station) < std::abs(strips[mid].span_station)) mid = s;
  // Least-squares fit of the last two cycles: cl = a sin(wt) + b cos(wt) + c.
  Eigen::MatrixXd design(2 * per_cycle, 3);
  Eigen::VectorXd cl(2 * per_cycle);
  for (int i = 0; i < so.steps; ++i) {
    const StepResult r = sim.Step();
    EXPECT_TRUE(r.ok) << r.message;
    if (i < 2 * per_cycle) continue;
    const double wt = omega * r.time;
    design.row(i - 2 * per_cycle) << std::sin(wt), std::cos(wt), 1.0;
    cl(i - 2 * per_cycle) = sim.SectionLoads()[mid].cl;
  }
  const Eigen::Vector3d c = design.colPivHouseholderQr().solve(cl);
  MidspanHarmonic out;
  out.amplitude = std::hypot(c(0), c(1));
  out.phase_deg = std::atan2(c(1), c(0)) / kDeg;
  return out;
}

MidspanHarmonic MidspanHeave(int chordwise) {
  const double k = 0.5, h0 = 0.05;
  MotionOptions mo;
  mo.speed = 1.0;
  mo.heave_amplitude = h0;
  mo.heave_omega = 2.0 * k;
  MidspanHarmonic out = MidspanResponse(mo, mo.heave_omega, chordwise);
  out.amplitude /= h0 / 0.5;
  // The body's heave displacement is +h0 sin(wt) upward (MotionOptions); Theodorsen's h is down.
  out.phase_deg += 180.0;
  while (out.phase_deg > 180.0) out.phase_deg -= 360.0;
  return out;
}

TEST(ThinSheet, HeavingAspectRatioFortyPlateApproachesTheodorsen) {
  const double amplitude =
      TableValue("theodorsen_function_and_heave_lift.csv", "k", 0.5, "CLamp_per_h0_over_b");
  const double phase = TableValue("theodorsen_function_and_heave_lift.csv", "k", 0.5, "CL_phase_vs_h_deg");
  const MidspanHarmonic coarse = MidspanHeave(10), fine = MidspanHeave(20);
  std::printf("heave k 0.5: 10 panels %.4f %.2f deg, 20 panels %.4f %.2f deg; Theodorsen %.4f %.2f deg\n",
              coarse.amplitude, coarse.phase_deg, fine.amplitude, fine.phase_deg, amplitude, phase);
  EXPECT_NEAR(fine.amplitude / amplitude, 1.0, 0.03);
  EXPECT_NEAR(fine.phase_deg, phase, 3.0);
  EXPECT_LT(std::abs(fine.amplitude - amplitude), std::abs(coarse.amplitude - amplitude));
}

// Each side of a sheet (SurfaceLoads::SheetSides) against the exact 2-D flat plate with the Kutta
// condition (Joukowski's mapping): on the plate the speed is U (cos a +- sin a sqrt((c - x) / x)),
// upper +, so Cp = 1 - (cos a +- sin a sqrt((c - x) / x))^2 (e.g. Katz & Plotkin, Low-Speed
// Aerodynamics, Sec. 6.6). At midspan of an AR 40 plate the circulation part has the section's
// effective incidence a_e, from its lift cl = 2 pi sin a_e; the tangential onset keeps cos a.
// The two sides' mean (the part the jump does not carry) is second order in a: it checks the
// sheet's mean velocity and the nonlinear Bernoulli on each side, which the jump alone cannot.
TEST(ThinSheet, FlatPlateSidesMatchTheExactTwoDimensionalPlateAtMidspan) {
  const double alpha = 8 * kDeg;
  const Mesh mesh = WingBuilder(ThinRectangle(40.0, Airfoil::FlatPlate(), 20, 20)).Build();
  StepResult steady;
  const std::unique_ptr<Simulation> solved = SolvedSteady(mesh, alpha, &steady);
  const Simulation& sim = *solved;
  ASSERT_EQ(sim.cp_upper().size(), static_cast<size_t>(mesh.PanelCount()));
  int mid = 0;
  const std::vector<Strip>& strips = mesh.components[0].strips;
  for (int s = 0; s < static_cast<int>(strips.size()); ++s)
    if (std::abs(strips[s].span_station) < std::abs(strips[mid].span_station)) mid = s;
  double cl = 0.0;
  for (const SectionLoad& l : sim.SectionLoads())
    if (l.strip == mid && l.component == 0) cl = l.cl;
  const double alpha_e = std::asin(cl / (2 * kPi));
  const Strip& st = strips[mid];
  // The sides against the exact plate, relative; their mean against the exact mean, and against
  // the mean the exact relation gives from this sheet's own jump, 1 - cos^2 a - (dCp / 4 cos a)^2
  // (which isolates the mean velocity from the jump's discretisation error).
  double worst_side = 0.0, worst_mean = 0.0, worst_own = 0.0, worst_jump = 0.0;
  for (int id : st.panels) {
    const Panel& p = sim.panels_body()[id];
    const Vec3 chord = st.trailing_edge_body - st.leading_edge_body;
    const double x = (p.centroid - st.leading_edge_body).dot(chord) / chord.squaredNorm();
    const double up = sim.cp_upper()[id], low = sim.cp_lower()[id], mean = 0.5 * (up + low);
    worst_jump = std::max(worst_jump, std::abs((low - up) - sim.cp()[id]));
    if (x < 0.1 || x > 0.9) continue;  // the root singularity and the Kutta edge
    const double root = std::sin(alpha_e) * std::sqrt((1 - x) / x);
    const double exact_up = 1 - std::pow(std::cos(alpha) + root, 2);
    const double exact_low = 1 - std::pow(std::cos(alpha) - root, 2);
    const double own = 1 - std::pow(std::cos(alpha), 2) - std::pow((low - up) / (4 * std::cos(alpha)), 2);
    std::printf("x/c %.3f: Cp upper %.4f (exact %.4f), lower %.4f (exact %.4f), mean %.4f (exact "
                "%.4f, from its jump %.4f)\n",
                x, up, exact_up, low, exact_low, mean, 0.5 * (exact_up + exact_low), own);
    worst_side = std::max({worst_side, std::abs(up / exact_up - 1), std::abs(low / exact_low - 1)});
    worst_mean = std::max(worst_mean, std::abs(mean - 0.5 * (exact_up + exact_low)));
    worst_own = std::max(worst_own, std::abs(mean - own));
    EXPECT_LT(up, 0.0);
    EXPECT_GT(low, 0.0);
  }
  std::printf("AR 40 flat plate at 8 deg, midspan (a_e %.3f deg): sides within %.1f %% of exact; "
              "mean within %.4f of exact, %.4f of its jump's; jump identity %.1e\n",
              alpha_e / kDeg, 100 * worst_side, worst_mean, worst_own, worst_jump);
  EXPECT_LT(worst_jump, 1e-12);
  // Measured 5.3 % (the jump's own error at x/c 0.12 on 20 cosine panels), 0.0123 and 0.0011.
  EXPECT_LT(worst_side, 0.06);
  EXPECT_LT(worst_mean, 0.015);
  EXPECT_LT(worst_own, 0.002);
}

// A motion the lattice was not tuned on: pitch about the quarter chord, k 0.3, 2 deg, 20 panels,
// against Theodorsen's CL per radian and phase lead (tests/data/theodorsen_pitch_quarter_chord.csv).
TEST(ThinSheet, PitchingAspectRatioFortyPlateMatchesTheodorsen) {
  const double amplitude =
      TableValue("theodorsen_pitch_quarter_chord.csv", "k", 0.3, "CL_amp_per_rad");
  const double phase = TableValue("theodorsen_pitch_quarter_chord.csv", "k", 0.3, "CL_phase_deg");
  MotionOptions mo;
  mo.speed = 1.0;
  mo.pivot_body = Vec3(0.25, 0.0, 0.0);
  mo.pitch_amplitude = 2.0 * kDeg;
  mo.pitch_omega = 2.0 * 0.3;
  MidspanHarmonic r = MidspanResponse(mo, mo.pitch_omega, 20);
  r.amplitude /= mo.pitch_amplitude;
  std::printf("pitch k 0.3: |cl|/alpha %.4f at %.2f deg; Theodorsen %.4f at %.2f deg\n", r.amplitude,
              r.phase_deg, amplitude, phase);
  EXPECT_NEAR(r.amplitude / amplitude, 1.0, 0.03);
  EXPECT_NEAR(r.phase_deg, phase, 3.0);
}

}  // namespace
}  // namespace upanel

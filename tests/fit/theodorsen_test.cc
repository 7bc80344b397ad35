// Physics checks of the oscillation fits against Theodorsen's 2-D flat-plate theory, using the
// shared reference tables (tests/data/fit, copied from ../shared/reference with their headers)
// and small run fixtures made from the same formulas (tests/data/fit/make_theodorsen_fixtures.py).
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "fit/history_table.h"
#include "fit/oscillation_derivatives.h"
#include "fit/oscillation_fit.h"
#include "theodorsen_checks.h"

namespace upanel::fit {
namespace {

using testing::kPi;
using testing::kRad;

// A 2-D pitch history about c/4 at reduced frequency k (V = c = 1) built from the reference
// table's Cm (or CL) amplitude and phase: c(t) = alpha1 |c/alpha| sin(omega t + phase).
OscillationFit FitReferencePitch(const HistoryTable& table, double k, const std::string& amplitude,
                                 const std::string& phase, double alpha1) {
  const std::size_t row = testing::RowWhere(table, "k", k);
  const double amp = table.Column(amplitude)[row], phi = table.Column(phase)[row] * kRad;
  const double omega = 2 * k;
  const auto t = testing::SampleTimes(omega, 4, 64);
  const auto c = testing::Sinusoid(t, omega, 0.0, alpha1 * amp * std::cos(phi), alpha1 * amp * std::sin(phi));
  OscillationOptions o;
  o.omega = omega;
  o.cycles_skip = 0;
  return FitOscillation(t, c, o);
}

TEST(Theodorsen, PitchAboutQuarterChordFromTheReferenceTableGivesDampingMinusPiOverTwo) {
  const HistoryTable table = HistoryTable::Read(testing::FitData("theodorsen_pitch_quarter_chord.csv"));
  const double alpha1 = 2.0 * kRad;
  const RateDerivatives d = ComputeRateDerivatives(
      FitReferencePitch(table, 0.1, "Cm_amp_per_rad", "Cm_phase_deg", alpha1), alpha1, 0.1);
  std::printf("[ measured ] k = 0.1: Cm_q + Cm_alpha_dot = %.5f 1/rad (fit), %.5f (Eq. 22 integral); "
              "-pi/2 = %.5f; %.5f 1/deg\n",
              d.rate_derivative.value, d.rate_integral.value, -kPi / 2, d.rate_derivative.PerDegree().value);
  EXPECT_NEAR(d.rate_derivative.value, -kPi / 2, 0.01 * kPi / 2);
  EXPECT_NEAR(d.rate_integral.value, -kPi / 2, 0.01 * kPi / 2);
  EXPECT_NEAR(d.rate_derivative.PerDegree().value, -0.02742, 0.0001);
  // Cm_alpha about c/4 is the apparent-mass term (3 pi / 16) k^2.
  EXPECT_NEAR(d.static_derivative.value, 3 * kPi / 16 * 0.01, 2e-5);

  // "-pi/2 per rad, any k": every tabulated k gives it (to the table's rounding).
  double worst = 0;
  for (double k : table.Column("k")) {
    const RateDerivatives dk = ComputeRateDerivatives(
        FitReferencePitch(table, k, "Cm_amp_per_rad", "Cm_phase_deg", alpha1), alpha1, k);
    worst = std::max(worst, std::abs(dk.rate_derivative.value / (-kPi / 2) - 1));
  }
  std::printf("[ measured ] largest damping error over the table's 17 k: %.2e\n", worst);
  EXPECT_LT(worst, 0.01);
}

TEST(Theodorsen, PitchLiftFromTheReferenceTableMatchesTheFormula) {
  const HistoryTable table = HistoryTable::Read(testing::FitData("theodorsen_pitch_quarter_chord.csv"));
  const HistoryTable ck = HistoryTable::Read(testing::FitData("theodorsen_function_and_heave_lift.csv"));
  const std::size_t row = testing::RowWhere(ck, "k", 0.1);
  const auto [in_phase, quadrature] = testing::TheodorsenPitchLift(0.1, ck.Column("F")[row], ck.Column("G")[row]);
  const double alpha1 = 2.0 * kRad;
  const RateDerivatives d =
      ComputeRateDerivatives(FitReferencePitch(table, 0.1, "CL_amp_per_rad", "CL_phase_deg", alpha1), alpha1, 0.1);
  EXPECT_NEAR(d.static_derivative.value, in_phase, 1e-3 * std::abs(in_phase));
  EXPECT_NEAR(d.rate_derivative.value, quadrature / 0.1, 2e-3 * std::abs(quadrature / 0.1));
}

// The heave sign convention: histories carry the UPWARD displacement; the table's phase is
// relative to the DOWNWARD one. A history made from the table must give the table back.
TEST(Theodorsen, HeaveFromTheReferenceTableGivesItsAmplitudeAndPhaseBack) {
  const HistoryTable table = HistoryTable::Read(testing::FitData("theodorsen_function_and_heave_lift.csv"));
  for (double k : {0.1, 0.5, 2.0}) {
    const std::size_t row = testing::RowWhere(table, "k", k);
    const double amp = table.Column("CLamp_per_h0_over_b")[row];
    const double phase_down = table.Column("CL_phase_vs_h_deg")[row] * kRad;
    const double h0 = 0.05, b = 0.5, omega = 2 * k;
    const auto t = testing::SampleTimes(omega, 3, 48);
    // Z (up) = h0 sin(theta); h (down) = h0 sin(theta + pi); CL = (h0/b) amp sin(theta + pi + phase_down).
    const double psi_up = kPi + phase_down;
    const auto cl = testing::Sinusoid(t, omega, 0.0, h0 / b * amp * std::cos(psi_up), h0 / b * amp * std::sin(psi_up));
    OscillationOptions o;
    o.omega = omega;
    o.cycles_skip = 0;
    const HeaveResponse r = ComputeHeaveResponse(FitOscillation(t, cl, o), h0, 2 * b);
    EXPECT_NEAR(r.magnitude_per_h0_over_b.value, amp, 1e-6 * amp) << k;
    EXPECT_NEAR(r.phase_vs_down_deg.value, table.Column("CL_phase_vs_h_deg")[row], 1e-6) << k;
    EXPECT_NEAR(r.phase_vs_up_deg.value, WrapDegrees(table.Column("CL_phase_vs_h_deg")[row] + 180), 1e-6) << k;
    EXPECT_NEAR(r.phase_vs_down_integral_deg, table.Column("CL_phase_vs_h_deg")[row], 1e-3) << k;
  }
}

// The run fixture made from Theodorsen's formula (history.csv + case.yaml, 2-D layout): the same
// check a solver run will face (with the 5 % tolerance there; 1 % here).
TEST(Theodorsen, PitchRunFixtureGivesDampingMinusPiOverTwo) {
  const testing::PitchRunCheck check = testing::CheckPitchRun(testing::FitData("theodorsen_pitch_k0.1"));
  std::printf("[ measured ] fixture k = %.3f: damping %.5f 1/rad (integral %.5f), Cm_alpha %.6f, CL_alpha %.4f, "
              "CL rate %.4f; %d cycles after skipping %d\n",
              check.reduced_frequency, check.cm.rate_derivative.value, check.cm.rate_integral.value,
              check.cm.static_derivative.value, check.cl.static_derivative.value, check.cl.rate_derivative.value,
              check.cycles_used, check.cycles_skipped);
  EXPECT_NEAR(check.reduced_frequency, 0.1, 1e-12);
  EXPECT_NEAR(check.cm.rate_derivative.value, -kPi / 2, 0.01 * kPi / 2);
  EXPECT_NEAR(check.cm.rate_integral.value, -kPi / 2, 0.01 * kPi / 2);
  EXPECT_NEAR(check.cm.static_derivative.value, 3 * kPi / 16 * 0.01, 1e-5);
  const auto [in_phase, quadrature] = testing::TheodorsenPitchLift(0.1, 0.831924, -0.172302);
  EXPECT_NEAR(check.cl.static_derivative.value, in_phase, 1e-4 * in_phase);
  EXPECT_NEAR(check.cl.rate_derivative.value, quadrature / 0.1, 1e-4 * std::abs(quadrature / 0.1));
  EXPECT_NEAR(check.cl.mean.value, 2 * kPi * 5 * kRad, 1e-6);
  // The pinned value (change detector; formula value -pi/2 = -1.570796).
  EXPECT_NEAR(check.cm.rate_derivative.value, -1.570796, 2e-6);
}

}  // namespace
}  // namespace upanel::fit

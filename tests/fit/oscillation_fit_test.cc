#include "fit/oscillation_fit.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "fit/oscillation_derivatives.h"
#include "fit_test_support.h"

namespace upanel::fit {
namespace {

using testing::Contains;
using testing::FitErrorOf;
using testing::kPi;
using testing::kRad;

// A pitch oscillation with known derivatives: alpha = 2 + 5 sin(omega t) deg, k = 0.1 (V = 1,
// c = 1), Cm = Cm0 + Cm_alpha alpha1 sin + D alpha1 k cos, with D = Cm_q + Cm_alpha_dot.
struct PitchTruth {
  double omega = 0.2, k = 0.1, alpha1 = 5.0 * kRad;
  double cm0 = 0.01, cm_alpha = -0.8, damping = -12.0;
  double noise = 0.002;
  std::vector<double> Cm(const std::vector<double>& t) const {
    return testing::Sinusoid(t, omega, cm0, cm_alpha * alpha1, damping * alpha1 * k);
  }
};

OscillationOptions Options(const PitchTruth& truth, int skip = 0) {
  OscillationOptions o;
  o.omega = truth.omega;
  o.cycles_skip = skip;
  return o;
}

TEST(OscillationFit, RecoversKnownPitchDerivativesWithinThreeSigma) {
  const PitchTruth truth;
  const auto t = testing::SampleTimes(truth.omega, 4, 50);
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const auto cm = testing::WithNoise(truth.Cm(t), truth.noise, seed);
    const OscillationFit f = FitOscillation(t, cm, Options(truth));
    const RateDerivatives d = ComputeRateDerivatives(f, truth.alpha1, truth.k);
    EXPECT_LT(std::abs(d.static_derivative.value - truth.cm_alpha), 3 * d.static_derivative.sigma) << seed;
    EXPECT_LT(std::abs(d.rate_derivative.value - truth.damping), 3 * d.rate_derivative.sigma) << seed;
    EXPECT_LT(std::abs(d.mean.value - truth.cm0), 3 * d.mean.sigma) << seed;
    EXPECT_EQ(f.least_squares.points, 201);
    if (seed == 1) {
      std::printf("[ measured ] seed 1: Cm_alpha %.5f +- %.5f (true %.3f), damping %.4f +- %.4f (true %.1f) 1/rad\n",
                  d.static_derivative.value, d.static_derivative.sigma, truth.cm_alpha,
                  d.rate_derivative.value, d.rate_derivative.sigma, truth.damping);
    }
  }
}

// The uncertainty means what it says: over 200 noise seeds the true value lies inside the
// reported +-1 sigma in 68 % +- 6 % of the fits (and almost never outside 3 sigma).
TEST(OscillationFit, OneSigmaIntervalsCoverTheTrueValueInAbout68PercentOfSeeds) {
  const PitchTruth truth;
  const auto t = testing::SampleTimes(truth.omega, 4, 50);
  const auto clean = truth.Cm(t);
  int inside_static = 0, inside_rate = 0, inside_3_rate = 0;
  constexpr int kSeeds = 200;
  for (unsigned seed = 1000; seed < 1000 + kSeeds; ++seed) {
    const OscillationFit f = FitOscillation(t, testing::WithNoise(clean, truth.noise, seed), Options(truth));
    const RateDerivatives d = ComputeRateDerivatives(f, truth.alpha1, truth.k);
    inside_static += std::abs(d.static_derivative.value - truth.cm_alpha) <= d.static_derivative.sigma;
    inside_rate += std::abs(d.rate_derivative.value - truth.damping) <= d.rate_derivative.sigma;
    inside_3_rate += std::abs(d.rate_derivative.value - truth.damping) <= 3 * d.rate_derivative.sigma;
  }
  const double static_fraction = double(inside_static) / kSeeds, rate_fraction = double(inside_rate) / kSeeds;
  std::printf("[ measured ] inside 1 sigma: Cm_alpha %.1f %%, damping %.1f %%; damping inside 3 sigma %.1f %%\n",
              100 * static_fraction, 100 * rate_fraction, 100.0 * inside_3_rate / kSeeds);
  EXPECT_NEAR(static_fraction, 0.68, 0.06);
  EXPECT_NEAR(rate_fraction, 0.68, 0.06);
  EXPECT_GE(inside_3_rate, kSeeds - 3);
}

// Eq. 22 evaluated by integration and the Ceres harmonic fit see the same whole cycles; on a
// clean sinusoid they agree to well within 0.5 %, also when the samples do not fall on the cycle
// boundaries and a second harmonic is present.
TEST(OscillationFit, Eq22IntegrationAndHarmonicFitAgreeOnACleanSinusoid) {
  const PitchTruth truth;
  std::vector<double> t;
  const double dt = 2 * kPi / truth.omega / 37.0;
  for (int i = 0; i < 37 * 5; ++i) t.push_back((i + 0.3) * dt);
  auto cm = truth.Cm(t);
  for (std::size_t i = 0; i < t.size(); ++i) cm[i] += 0.02 * std::sin(2 * truth.omega * t[i] + 0.4);
  OscillationOptions o = Options(truth);
  o.harmonics = 2;
  const OscillationFit f = FitOscillation(t, cm, o);
  const RateDerivatives d = ComputeRateDerivatives(f, truth.alpha1, truth.k);
  const double difference = std::abs(d.rate_integral.value / d.rate_derivative.value - 1);
  std::printf("[ measured ] damping: fit %.6f, Eq. 22 integral %.6f, relative difference %.2e (%d cycles)\n",
              d.rate_derivative.value, d.rate_integral.value, difference, f.window.cycles_used);
  EXPECT_LT(difference, 0.005);
  EXPECT_NEAR(d.rate_derivative.value, truth.damping, 1e-9);
  EXPECT_NEAR(d.static_integral.value, truth.cm_alpha, 0.005 * std::abs(truth.cm_alpha));
  EXPECT_NEAR(f.in_phase[1].value, 0.02 * std::cos(0.4), 1e-9);
  EXPECT_EQ(f.window.cycles_used, 4);  // 5 cycles less the 0.3-sample offset: 4 whole ones
}

TEST(OscillationFit, DetectsAndDropsTheStartUpTransient) {
  const PitchTruth truth;
  const auto t = testing::SampleTimes(truth.omega, 10, 40);
  auto cm = truth.Cm(t);
  const double tau = 0.6 * 2 * kPi / truth.omega;  // the transient decays over 0.6 cycle
  for (std::size_t i = 0; i < t.size(); ++i) cm[i] += 0.08 * std::exp(-t[i] / tau) * (1 + std::cos(3 * truth.omega * t[i]));
  OscillationOptions o = Options(truth, -1);
  const OscillationFit f = FitOscillation(t, cm, o);
  const RateDerivatives d = ComputeRateDerivatives(f, truth.alpha1, truth.k);
  std::printf("[ measured ] transient: skipped %d of %d cycles, damping %.5f (true %.1f)\n",
              f.window.cycles_skipped, 10, d.rate_derivative.value, truth.damping);
  EXPECT_TRUE(f.window.detected);
  EXPECT_GE(f.window.cycles_skipped, 2);
  EXPECT_LE(f.window.cycles_skipped, 6);
  EXPECT_NEAR(d.rate_derivative.value, truth.damping, 0.01 * std::abs(truth.damping));
  // Without the skip the transient biases the damping.
  const RateDerivatives all = ComputeRateDerivatives(FitOscillation(t, cm, Options(truth, 0)), truth.alpha1, truth.k);
  EXPECT_GT(std::abs(all.rate_derivative.value - truth.damping), 0.01 * std::abs(truth.damping));
}

TEST(OscillationFit, RefusesAHistoryThatNeverSettles) {
  const PitchTruth truth;
  const auto t = testing::SampleTimes(truth.omega, 6, 40);
  auto cm = truth.Cm(t);
  for (std::size_t i = 0; i < t.size(); ++i) cm[i] *= 1 + 0.05 * t[i];  // growing amplitude
  const std::string message = FitErrorOf([&] { FitOscillation(t, cm, Options(truth, -1)); });
  EXPECT_TRUE(Contains(message, "the start-up transient has not settled")) << message;
}

TEST(OscillationFit, RefusesUnderTwoCycles) {
  const PitchTruth truth;
  const auto t = testing::SampleTimes(truth.omega, 1.5, 40);
  const std::string message = FitErrorOf([&] { FitOscillation(t, truth.Cm(t), Options(truth, -1)); });
  EXPECT_TRUE(Contains(message, "too little data: 1.50 cycles after skipping 0 start-up cycle(s); "
                                "an oscillation fit needs at least 2 whole cycles"));
  const auto t3 = testing::SampleTimes(truth.omega, 3, 40);
  EXPECT_TRUE(Contains(FitErrorOf([&] { FitOscillation(t3, truth.Cm(t3), Options(truth, 2)); }),
                       "1.00 cycles after skipping 2"));
}

TEST(OscillationFit, RefusesFewerSamplesThanHarmonicParameters) {
  const PitchTruth truth;
  const auto t = testing::SampleTimes(truth.omega, 2, 2);  // 5 samples
  OscillationOptions o = Options(truth);
  o.harmonics = 2;  // 5 parameters
  EXPECT_TRUE(Contains(FitErrorOf([&] { FitOscillation(t, truth.Cm(t), o); }), "too little data: 5 points for 5 parameters"));
}

TEST(OscillationFit, FitsTheFrequencyWhenAsked) {
  PitchTruth truth;
  truth.omega = 0.21;
  const auto t = testing::SampleTimes(truth.omega, 6, 40);
  const auto cm = testing::WithNoise(truth.Cm(t), truth.noise, 3);
  OscillationOptions o = Options(truth);
  o.omega = 0.2;  // a little off
  o.fit_omega = true;
  o.cycles_skip = 0;
  const OscillationFit f = FitOscillation(t, cm, o);
  const Estimate omega = f.least_squares.Get("omega");
  EXPECT_LT(std::abs(omega.value - 0.21), 3 * omega.sigma);
  EXPECT_LT(omega.sigma, 1e-4);
}

TEST(OscillationFit, ReadsAMotionsAmplitudeAndPhaseFromItsColumn) {
  const auto t = testing::SampleTimes(0.5, 3, 30);
  const auto alpha = testing::Sinusoid(t, 0.5, 0.1, 0.05 * std::cos(0.7), 0.05 * std::sin(0.7));
  const HarmonicMotion m = FitHarmonicMotion(t, alpha, 0.5, "alpha");
  EXPECT_NEAR(m.amplitude, 0.05, 1e-12);
  EXPECT_NEAR(m.phase, 0.7, 1e-10);
  EXPECT_NEAR(m.mean, 0.1, 1e-12);
  const std::vector<double> fixed(t.size(), 0.1);
  EXPECT_TRUE(Contains(FitErrorOf([&] { FitHarmonicMotion(t, fixed, 0.5, "column 'alpha_deg'"); }),
                       "column 'alpha_deg' does not oscillate"));
}

TEST(OscillationFit, AMotionColumnWithASteadyDriftKeepsItsAmplitudeAndPhase) {
  // z0 of a 3-D body heaving while it flies at an angle: h sin(wt + phase) on V t sin(alpha).
  const auto t = testing::SampleTimes(0.49, 5, 28);
  std::vector<double> z0 = testing::Sinusoid(t, 0.49, 0.0, 0.2039 * std::cos(0.3), 0.2039 * std::sin(0.3));
  for (size_t i = 0; i < t.size(); ++i) z0[i] += std::sin(10.0 * kRad) * t[i];
  const HarmonicMotion m = FitHarmonicMotion(t, z0, 0.49, "z0_m");
  EXPECT_NEAR(m.amplitude, 0.2039, 1e-10);
  EXPECT_NEAR(m.phase, 0.3, 1e-10);
}

}  // namespace
}  // namespace upanel::fit

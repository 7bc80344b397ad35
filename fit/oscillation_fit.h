// Oscillation fits: a coefficient's history c(t) under a periodic motion of known frequency,
// reduced to its mean and harmonics over whole cycles once the start-up transient has gone.
//
// Steps (FitOscillation):
// 1. Cycles are counted from the first sample, T = 2 pi / omega.
// 2. The first `cycles_skip` whole cycles are dropped; with cycles_skip < 0 the count is detected:
//    the first cycle i from which every pair of successive cycles (j, j+1), j >= i, differs by
//    less than settle_tolerance (1 %) in first-harmonic amplitude and in mean (the mean relative
//    to max(|mean|, amplitude)). Never settling is a FitError.
// 3. The remaining whole cycles (at least two, else FitError) form the window. Trailing partial
//    cycles are left out, so the fit and the integral below see the same data.
// 4. Ceres fits c(t) = mean + sum_h (a_h sin h theta + b_h cos h theta), theta = omega t + phase
//    (HarmonicModel), omega fitted too on request. With `phase` the motion's phase
//    (motion = mean + A sin theta), a_1 is the in-phase and b_1 the out-of-phase part.
// 5. The same first harmonic is also integrated directly over the window (the paper's Eq. 22):
//    a_1 = (1 / (M pi)) int c sin theta dtheta, b_1 = (1 / (M pi)) int c cos theta dtheta,
//    trapezoid rule on the samples, window ends interpolated linearly; per-cycle values give a
//    scatter (their standard deviation / sqrt(M)).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "fit/estimate.h"
#include "fit/least_squares_fit.h"

namespace upanel::fit {

struct OscillationOptions {
  double omega = 0.0;       // motion frequency [rad/s]
  double phase = 0.0;       // [rad]: the reference angle is theta = omega t + phase
  int harmonics = 1;        // H >= 1
  int cycles_skip = -1;     // whole start-up cycles to drop; < 0: detect
  double settle_tolerance = 0.01;
  bool fit_omega = false;   // omega becomes a parameter, starting from `omega`
  LeastSquaresOptions least_squares;

  bool IsValid(std::string* error) const;
};

struct CycleWindow {
  double cycles_available = 0.0;  // (t_last - t_first) / T
  int cycles_skipped = 0;
  bool detected = false;          // cycles_skipped came from the settling test
  int cycles_used = 0;
  double t_begin = 0.0, t_end = 0.0;
  std::size_t first = 0, count = 0;  // samples inside [t_begin, t_end]
  // Per whole cycle from the start: mean and first-harmonic amplitude (the settling test's data).
  std::vector<double> cycle_mean, cycle_amplitude;
};

// The first harmonic by integration over [t0, t1] (whole cycles): mean, a_1 (sin), b_1 (cos).
struct HarmonicIntegral {
  double mean = 0.0, in_phase = 0.0, out_of_phase = 0.0;
};

struct OscillationFit {
  CycleWindow window;
  LeastSquaresResult least_squares;  // parameters mean, a1, b1, ..., (omega)
  double omega = 0.0;                // the frequency of the fitted curve [rad/s]
  Estimate mean;
  std::vector<Estimate> in_phase, out_of_phase;  // a_h, b_h; index h - 1
  double covariance_a1_b1 = 0.0;
  HarmonicIntegral integral;                     // Eq. 22 over the window
  std::vector<HarmonicIntegral> integral_per_cycle;
  double in_phase_scatter = 0.0, out_of_phase_scatter = 0.0;  // std of per-cycle values / sqrt(M)
  std::vector<double> time, data, fitted;        // the window's samples and the fitted curve
};

// Steps 1-3 only (used by the command to give several columns one window).
CycleWindow FindCycleWindow(const std::vector<double>& t, const std::vector<double>& y,
                            const OscillationOptions& options);
// Steps 1-5. Throws FitError (too little data, never settling, no convergence, singular).
OscillationFit FitOscillation(const std::vector<double>& t, const std::vector<double>& y,
                              const OscillationOptions& options);
// Trapezoid integral of the first harmonic over [t0, t1] (t sorted, t0 >= t.front(),
// t1 <= t.back()), normalised as above for (t1 - t0) omega / (2 pi) cycles.
HarmonicIntegral IntegrateFirstHarmonic(const std::vector<double>& t, const std::vector<double>& y,
                                        double omega, double phase, double t0, double t1);

}  // namespace upanel::fit

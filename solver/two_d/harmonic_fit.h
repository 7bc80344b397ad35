// Least-squares fit of one harmonic to a sampled history, for periodic-motion post-processing
// (lift and moment amplitude and phase, the pitch-damping integral of the paper's Eq. 22).
//
// Model: y(t) = mean + trend (t - t_mid) + amplitude sin(omega t + phase), t_mid the middle of the
// samples. The linear trend absorbs the slowly decaying start-up transient over the fitted
// window; fit whole cycles. Phases are in radians, in (-pi, pi], relative to sin(omega t), so the
// phase of y relative to a motion sin(omega t + p) is phase - p.
#pragma once

#include <vector>

namespace upanel::two_d {

struct HarmonicFit {
  double mean = 0.0, trend = 0.0, amplitude = 0.0, phase = 0.0;
  double rms_residual = 0.0;  // of the fit, same units as y
};

// Throws std::invalid_argument for fewer than 5 samples, sizes that differ or omega <= 0.
HarmonicFit FitHarmonic(const std::vector<double>& t, const std::vector<double>& y, double omega);

}  // namespace upanel::two_d

#include "fit/oscillation_derivatives.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Dense>

#include "fit/fit_error.h"

namespace upanel::fit {
namespace {
constexpr double kDeg = 180.0 / std::numbers::pi;
}

double WrapDegrees(double degrees) {
  double w = std::fmod(degrees, 360.0);
  if (w <= -180.0) w += 360.0;
  if (w > 180.0) w -= 360.0;
  return w;
}

HarmonicMotion FitHarmonicMotion(const std::vector<double>& t, const std::vector<double>& x,
                                 double omega, const std::string& what) {
  // Linear least squares on 1, t, sin(wt), cos(wt): the prescribed motion plus a steady drift,
  // which a 3-D history's z0 carries when the body flies at an angle (z0 = V t sin(alpha) +
  // h sin(wt + phase)); without the drift term its slope leaks into the harmonic (an aircraft in
  // heave at 10 deg: amplitude 0.905 m for 0.204 m, phase 10 deg off).
  const size_t n = std::min(t.size(), x.size());
  if (n < 4) throw FitError(what + ": too few samples (" + std::to_string(n) + ") for a harmonic");
  const double t0 = t.front(), span = std::max(t[n - 1] - t0, 1e-300);
  Eigen::MatrixXd a(n, 4);
  Eigen::VectorXd b(n);
  for (size_t i = 0; i < n; ++i) {
    a(i, 0) = 1.0;
    a(i, 1) = (t[i] - t0) / span;  // scaled, for the conditioning
    a(i, 2) = std::sin(omega * t[i]);
    a(i, 3) = std::cos(omega * t[i]);
    b(i) = x[i];
  }
  const Eigen::Vector4d c = a.colPivHouseholderQr().solve(b);
  HarmonicMotion m;
  m.omega = omega;
  m.mean = c(0) + 0.5 * c(1);  // over the window
  const double in_phase = c(2), out_of_phase = c(3);
  m.amplitude = std::hypot(in_phase, out_of_phase);
  if (!(m.amplitude > 1e-9 * std::abs(m.mean)) || m.amplitude == 0.0) {
    throw FitError(what + " does not oscillate at omega = " + std::to_string(omega) +
                   " rad/s (fitted amplitude " + std::to_string(m.amplitude) + ")");
  }
  // a sin(wt) + b cos(wt) = A sin(wt + phase), phase = atan2(b, a).
  m.phase = std::atan2(out_of_phase, in_phase);
  return m;
}

RateDerivatives ComputeRateDerivatives(const OscillationFit& fit, double amplitude,
                                       double reduced_frequency) {
  if (!(amplitude > 0.0)) throw FitError("the motion amplitude must be positive");
  if (!(reduced_frequency > 0.0)) throw FitError("the reduced frequency must be positive");
  RateDerivatives d;
  d.amplitude = amplitude;
  d.reduced_frequency = reduced_frequency;
  d.mean = fit.mean;
  d.static_derivative = fit.in_phase[0].Scaled(1.0 / amplitude);
  d.rate_derivative = fit.out_of_phase[0].Scaled(1.0 / (amplitude * reduced_frequency));
  d.static_integral = Estimate{fit.integral.in_phase, fit.in_phase_scatter}.Scaled(1.0 / amplitude);
  d.rate_integral = Estimate{fit.integral.out_of_phase, fit.out_of_phase_scatter}.Scaled(
      1.0 / (amplitude * reduced_frequency));
  return d;
}

HeaveResponse ComputeHeaveResponse(const OscillationFit& fit, double amplitude_m, double chord_m) {
  if (!(amplitude_m > 0.0)) throw FitError("the heave amplitude must be positive");
  if (!(chord_m > 0.0)) throw FitError("the chord must be positive");
  HeaveResponse r;
  r.amplitude_m = amplitude_m;
  r.semichord_m = 0.5 * chord_m;
  r.in_phase = fit.in_phase[0];
  r.out_of_phase = fit.out_of_phase[0];
  const double a = r.in_phase.value, b = r.out_of_phase.value;
  const double va = r.in_phase.sigma * r.in_phase.sigma, vb = r.out_of_phase.sigma * r.out_of_phase.sigma;
  const double cab = fit.covariance_a1_b1;
  const double m2 = a * a + b * b;
  if (!(m2 > 0.0)) throw FitError("the lift does not respond to the heave (zero first harmonic)");
  const double m = std::sqrt(m2);
  // First-order propagation through |C1| = hypot(a, b) and psi = atan2(b, a).
  const double var_m = (a * a * va + b * b * vb + 2.0 * a * b * cab) / m2;
  const double var_psi = (b * b * va + a * a * vb - 2.0 * a * b * cab) / (m2 * m2);
  r.magnitude = {m, std::sqrt(std::max(var_m, 0.0))};
  r.magnitude_per_h0_over_b = r.magnitude.Scaled(r.semichord_m / amplitude_m);
  const double psi_up = std::atan2(b, a) * kDeg;
  const double sigma_psi = std::sqrt(std::max(var_psi, 0.0)) * kDeg;
  r.phase_vs_up_deg = {WrapDegrees(psi_up), sigma_psi};
  r.phase_vs_down_deg = {WrapDegrees(psi_up - 180.0), sigma_psi};
  r.magnitude_integral = std::hypot(fit.integral.in_phase, fit.integral.out_of_phase);
  r.phase_vs_down_integral_deg =
      WrapDegrees(std::atan2(fit.integral.out_of_phase, fit.integral.in_phase) * kDeg - 180.0);
  return r;
}

}  // namespace upanel::fit

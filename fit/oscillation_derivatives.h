// Derivatives from an OscillationFit: what the in-phase and out-of-phase parts of a coefficient's
// response to a harmonic motion mean for a flight-dynamics model.
//
// Rotary oscillation (pitch about a point; roll the same with the span as length): the motion is
// x(t) = x0 + x1 sin theta (x1 in radians, nose-up / right-wing-down positive) and the coefficient
// c = c0 + a1 sin theta + b1 cos theta + ...; with x_dot L / (2V) = x1 k cos theta, k = omega L / (2V),
//   static derivative   dc/dx                  = a1 / x1             (e.g. Cm_alpha)   [1/rad]
//   rate derivative     dc/d(x_dot L / (2V))   = b1 / (x1 k)         (e.g. Cm_q + Cm_alpha_dot) [1/rad]
// The rate derivative is the paper's Eq. 22,
//   (2V / (omega c)) (1 / (pi alpha1)) int_0^2pi Cm cos(omega t) d(omega t),
// evaluated both from the Ceres harmonic fit (with its 1 sigma) and by direct integration over the
// window's whole cycles (with the cycle-to-cycle scatter as its uncertainty). Per-degree values are
// the per-radian ones times pi/180.
//
// Heave: the motion is the upward displacement Z = h0 sin theta (upanel's heave_m / z0_m are
// positive up); the lift's first harmonic is |C1| sin(theta + psi_up). The reference tables
// (Theodorsen, theodorsen_function_and_heave_lift.csv) use the DOWNWARD displacement h = -Z, so
// psi_down = psi_up - 180 deg (wrapped to (-180, 180]); both are reported, with |C1| / (h0 / b),
// b = c / 2, the tables' normalisation.
#pragma once

#include <string>
#include <vector>

#include "fit/estimate.h"
#include "fit/oscillation_fit.h"

namespace upanel::fit {

// A prescribed harmonic motion x(t) = mean + amplitude sin(omega t + phase).
struct HarmonicMotion {
  double mean = 0.0, amplitude = 0.0, phase = 0.0, omega = 0.0;
};

// Reads the motion's amplitude and phase from its own history column (the motion is prescribed:
// no transient, one harmonic, plus any steady drift, as z0 has at an angle of attack; the mean
// is over the window). Throws FitError when it does not oscillate (amplitude below 1e-9 of its
// mean or zero) or for fewer than 4 samples.
HarmonicMotion FitHarmonicMotion(const std::vector<double>& t, const std::vector<double>& x,
                                 double omega, const std::string& what);

struct RateDerivatives {
  double amplitude = 0.0;          // x1 [rad]
  double reduced_frequency = 0.0;  // k = omega L / (2V)
  Estimate mean;                   // c0
  Estimate static_derivative;      // a1 / x1 [1/rad], harmonic fit
  Estimate rate_derivative;        // b1 / (x1 k) [1/rad], harmonic fit
  Estimate static_integral;        // the same by Eq. 22-style integration, sigma = cycle scatter
  Estimate rate_integral;
};

// `amplitude` in radians (> 0), `reduced_frequency` > 0. The amplitude is taken as exact.
RateDerivatives ComputeRateDerivatives(const OscillationFit& fit, double amplitude,
                                       double reduced_frequency);

struct HeaveResponse {
  double amplitude_m = 0.0;         // h0
  double semichord_m = 0.0;         // b
  Estimate in_phase, out_of_phase;  // a1, b1 against the upward displacement
  Estimate magnitude;               // |C1|
  Estimate magnitude_per_h0_over_b; // |C1| / (h0 / b)
  Estimate phase_vs_up_deg;         // psi_up
  Estimate phase_vs_down_deg;       // psi_down, the reference tables' convention
  double magnitude_integral = 0.0, phase_vs_down_integral_deg = 0.0;  // by integration
};

HeaveResponse ComputeHeaveResponse(const OscillationFit& fit, double amplitude_m, double chord_m);

// Wraps an angle in degrees to (-180, 180].
double WrapDegrees(double degrees);

}  // namespace upanel::fit

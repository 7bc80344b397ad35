// Lift-curve fits from alpha sweeps: the final values of several runs, or a slow ramp history.
//
// Linear: CL = CL_alpha (alpha - alpha0) over a chosen alpha range (CL_alpha [1/rad] and [1/deg],
// alpha0 [deg]). Polhamus suction analogy (sharp-edged delta wings, NASA TN D-3767 eq. 15):
// CL = Kp sin a cos^2 a + Kv cos a sin^2 a. Angles come in degrees (the history's alpha_deg) and
// are fitted in radians. Over 5-30 deg the two Polhamus terms are nearly proportional, so a free
// fit trades Kp against Kv: fitted to Polhamus' own AR 1 points (experiment to 25 deg, theory at
// 30) it gives Kp 1.09 and Kv 3.45, not his 1.34 and 3.10. FitPolhamusVortexLift holds Kp (from
// potential theory or the attached-flow slope, as Polhamus took it) and fits Kv alone.
#pragma once

#include <limits>
#include <vector>

#include "fit/estimate.h"
#include "fit/least_squares_fit.h"

namespace upanel::fit {

struct AlphaRange {
  double min_deg = -std::numeric_limits<double>::infinity();
  double max_deg = std::numeric_limits<double>::infinity();
};

struct LinearLiftCurve {
  Estimate cl0;            // CL at alpha = 0
  Estimate slope_per_rad;  // CL_alpha
  Estimate alpha0_deg;     // zero-lift angle, -CL0 / CL_alpha (sigma to first order)
  LeastSquaresResult least_squares;
  std::vector<double> alpha_deg, cl, fitted;  // the points inside the range
  Estimate SlopePerDeg() const { return slope_per_rad.PerDegree(); }
};

struct PolhamusLiftCurve {
  Estimate kp, kv;       // with Kp held: kp is the held value, sigma 0
  bool kp_held = false;
  LeastSquaresResult least_squares;
  std::vector<double> alpha_deg, cl, fitted;
};

// Both throw FitError (fewer than 3 points in the range; one alpha only, or for the linear form a
// lift that does not change with alpha -> singular; ...).
LinearLiftCurve FitLinearLiftCurve(const std::vector<double>& alpha_deg, const std::vector<double>& cl,
                                   const AlphaRange& range = {}, const LeastSquaresOptions& options = {});
PolhamusLiftCurve FitPolhamusLiftCurve(const std::vector<double>& alpha_deg,
                                       const std::vector<double>& cl, const AlphaRange& range = {},
                                       const LeastSquaresOptions& options = {});
// Kv alone with Kp held at `kp` (finite, else FitError); fewer than 2 points in the range refused.
PolhamusLiftCurve FitPolhamusVortexLift(const std::vector<double>& alpha_deg,
                                        const std::vector<double>& cl, double kp,
                                        const AlphaRange& range = {},
                                        const LeastSquaresOptions& options = {});

}  // namespace upanel::fit

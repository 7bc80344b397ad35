#include "fit/lift_curve_fit.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "fit/fit_error.h"
#include "fit/models.h"

namespace upanel::fit {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;

void SelectRange(const std::vector<double>& alpha_deg, const std::vector<double>& cl,
                 const AlphaRange& range, std::vector<double>* a_out, std::vector<double>* cl_out) {
  if (alpha_deg.size() != cl.size()) throw FitError("alpha and CL have different lengths");
  for (std::size_t i = 0; i < alpha_deg.size(); ++i) {
    if (alpha_deg[i] >= range.min_deg && alpha_deg[i] <= range.max_deg) {
      a_out->push_back(alpha_deg[i]);
      cl_out->push_back(cl[i]);
    }
  }
}

std::vector<double> ToRadians(const std::vector<double>& deg) {
  std::vector<double> rad(deg.size());
  for (std::size_t i = 0; i < deg.size(); ++i) rad[i] = deg[i] * kRad;
  return rad;
}

}  // namespace

LinearLiftCurve FitLinearLiftCurve(const std::vector<double>& alpha_deg, const std::vector<double>& cl,
                                   const AlphaRange& range, const LeastSquaresOptions& options) {
  LinearLiftCurve c;
  SelectRange(alpha_deg, cl, range, &c.alpha_deg, &c.cl);
  const std::vector<double> alpha = ToRadians(c.alpha_deg);
  const LinearLiftModel model;
  c.least_squares = LeastSquaresFit(model, alpha, c.cl, {0.0, 2.0 * std::numbers::pi}, options);
  const LeastSquaresResult& r = c.least_squares;
  c.cl0 = r.Get("CL0");
  c.slope_per_rad = r.Get("CL_alpha");
  // alpha0 = -CL0 / CL_alpha, sigma to first order (delta method) with the CL0-CL_alpha covariance.
  const double b = c.slope_per_rad.value;
  const auto [a_min, a_max] = std::minmax_element(alpha.begin(), alpha.end());
  double lift_scale = 0.0;
  for (double v : c.cl) lift_scale = std::max(lift_scale, std::abs(v));
  if (std::abs(b) * (*a_max - *a_min) <= 1e-9 * lift_scale) {
    throw FitError("singular covariance: CL does not change with alpha (CL_alpha = " + std::to_string(b) +
                   "), so the zero-lift angle alpha0 is not determined");
  }
  const double alpha0 = -c.cl0.value / b;
  const double var = (r.Covariance("CL0", "CL0") + 2.0 * alpha0 * r.Covariance("CL0", "CL_alpha") +
                      alpha0 * alpha0 * r.Covariance("CL_alpha", "CL_alpha")) / (b * b);
  c.alpha0_deg = Estimate{alpha0, std::sqrt(std::max(var, 0.0))}.Scaled(1.0 / kRad);
  c.fitted = EvaluateModel(model, alpha, c.least_squares.values);
  return c;
}

PolhamusLiftCurve FitPolhamusLiftCurve(const std::vector<double>& alpha_deg,
                                       const std::vector<double>& cl, const AlphaRange& range,
                                       const LeastSquaresOptions& options) {
  PolhamusLiftCurve c;
  SelectRange(alpha_deg, cl, range, &c.alpha_deg, &c.cl);
  const std::vector<double> alpha = ToRadians(c.alpha_deg);
  const PolhamusModel model;
  c.least_squares = LeastSquaresFit(model, alpha, c.cl, {std::numbers::pi, std::numbers::pi}, options);
  c.kp = c.least_squares.Get("Kp");
  c.kv = c.least_squares.Get("Kv");
  c.fitted = EvaluateModel(model, alpha, c.least_squares.values);
  return c;
}

PolhamusLiftCurve FitPolhamusVortexLift(const std::vector<double>& alpha_deg,
                                        const std::vector<double>& cl, double kp,
                                        const AlphaRange& range, const LeastSquaresOptions& options) {
  if (!std::isfinite(kp)) throw FitError("the held Kp must be finite, got " + std::to_string(kp));
  PolhamusLiftCurve c;
  SelectRange(alpha_deg, cl, range, &c.alpha_deg, &c.cl);
  const std::vector<double> alpha = ToRadians(c.alpha_deg);
  const PolhamusVortexModel model(kp);
  c.least_squares = LeastSquaresFit(model, alpha, c.cl, {std::numbers::pi}, options);
  c.kp = Estimate{kp, 0.0};
  c.kp_held = true;
  c.kv = c.least_squares.Get("Kv");
  c.fitted = EvaluateModel(model, alpha, c.least_squares.values);
  return c;
}

}  // namespace upanel::fit

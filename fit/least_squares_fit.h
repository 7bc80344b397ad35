// LeastSquaresFit: fits a Model to data (x_i, y_i) by Ceres nonlinear least squares and returns
// every parameter with its 1-sigma uncertainty — or throws FitError.
//
// What it guarantees about a returned result:
// - Ceres reported CONVERGENCE (function, gradient or parameter tolerance reached); anything else
//   (iteration limit, failure) is a FitError with Ceres' message;
// - there were more points than parameters (n > p; n == p leaves no residual to estimate the
//   noise from) and every x, y and model value was finite;
// - the Jacobian at the solution has full rank: with its columns scaled to unit length, the
//   smallest singular value is above `min_singular_value_ratio` times the largest. A column of
//   zeros or two (nearly) proportional columns — constant data for an exponential, one alpha for a
//   slope — is refused naming the parameter(s) the data do not determine;
// - the covariance comes from ceres::Covariance (DENSE_SVD, unit residual weights) and is scaled
//   by the residual variance s^2 = RSS / (n - p), so sigma is what the scatter of the data
//   supports (Gauss-Markov for a linear model, first order for a nonlinear one).
//
// Residuals are f(x_i) - y_i, unweighted; nothing is printed (Ceres logging is silenced).
#pragma once

#include <string>
#include <vector>

#include "fit/estimate.h"
#include "fit/model.h"

namespace upanel::fit {

struct LeastSquaresOptions {
  int max_iterations = 200;
  double function_tolerance = 1e-12;
  double gradient_tolerance = 1e-14;
  double parameter_tolerance = 1e-12;
  // Rank test on the column-normalised Jacobian (see above).
  double min_singular_value_ratio = 1e-7;

  bool IsValid(std::string* error) const;
};

struct LeastSquaresResult {
  std::vector<std::string> names;
  std::vector<double> values;
  std::vector<double> sigmas;
  std::vector<double> covariance;  // p x p, row major, already scaled by s^2
  double rss = 0.0;                // sum of squared residuals
  double residual_rms = 0.0;       // sqrt(RSS / n)
  double residual_sigma = 0.0;     // s = sqrt(RSS / (n - p))
  int points = 0;
  int parameters = 0;
  int iterations = 0;
  bool converged = false;          // always true in a returned result; kept for reports
  std::string termination;         // Ceres' termination message
  double singular_value_ratio = 0.0;  // of the column-normalised Jacobian

  int Index(const std::string& name) const;  // throws FitError for an unknown name
  Estimate Get(const std::string& name) const;
  double Covariance(const std::string& a, const std::string& b) const;
  // One line: points, parameters, iterations, residual RMS, termination.
  std::string BriefReport() const;
};

// `initial` must have model.NumParameters() entries. Throws FitError as described above.
LeastSquaresResult LeastSquaresFit(const Model& model, const std::vector<double>& x,
                                   const std::vector<double>& y, const std::vector<double>& initial,
                                   const LeastSquaresOptions& options = {});

// The model evaluated at each x for the given parameters (the fitted curve for a report).
std::vector<double> EvaluateModel(const Model& model, const std::vector<double>& x,
                                  const std::vector<double>& params);

}  // namespace upanel::fit

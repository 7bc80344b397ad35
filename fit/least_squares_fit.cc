// The only translation unit of upanel::fit that includes Ceres.
#include "fit/least_squares_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <sstream>
#include <utility>

#include <Eigen/Dense>
#include <ceres/ceres.h>
#include <ceres/covariance.h>

#include "fit/fit_error.h"

namespace upanel::fit {
namespace {

// All n residuals f(x_i; p) - y_i in one block over one parameter block of size p: the problems
// here are small and dense, so Ceres' per-block bookkeeping would only cost time.
class ModelResiduals final : public ceres::CostFunction {
 public:
  ModelResiduals(const Model& model, const std::vector<double>& x, const std::vector<double>& y)
      : model_(model), x_(x), y_(y), gradient_(static_cast<std::size_t>(model.NumParameters())) {
    set_num_residuals(static_cast<int>(x.size()));
    mutable_parameter_block_sizes()->push_back(model.NumParameters());
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const int p = model_.NumParameters();
    double* jacobian = jacobians ? jacobians[0] : nullptr;
    for (std::size_t i = 0; i < x_.size(); ++i) {
      const double f = model_.Evaluate(x_[i], parameters[0], jacobian ? gradient_.data() : nullptr);
      residuals[i] = f - y_[i];
      if (!std::isfinite(residuals[i])) return false;  // Ceres backs off the step
      if (jacobian) {
        for (int j = 0; j < p; ++j) jacobian[i * p + j] = gradient_[static_cast<std::size_t>(j)];
      }
    }
    return true;
  }

 private:
  const Model& model_;
  const std::vector<double>& x_;
  const std::vector<double>& y_;
  mutable std::vector<double> gradient_;  // scratch; Ceres evaluates single-threaded here
};

std::string Format(const char* fmt, double a, double b = 0.0) {
  char buffer[160];
  std::snprintf(buffer, sizeof(buffer), fmt, a, b);
  return buffer;
}

// The parameters that carry the direction of the smallest singular value: those the data do not
// determine (or determine only in combination).
std::string WeakParameters(const Eigen::MatrixXd& v_min, const std::vector<std::string>& names) {
  std::string list;
  const double largest = v_min.cwiseAbs().maxCoeff();
  for (int j = 0; j < v_min.size(); ++j) {
    if (std::abs(v_min(j)) >= 0.3 * largest) list += (list.empty() ? "" : ", ") + names[static_cast<std::size_t>(j)];
  }
  return list;
}

// Refuses a rank-deficient Jacobian before Ceres' covariance does (so the message can say which
// parameters), first scale-free (columns normalised) then as Ceres tests it (raw columns).
double CheckRank(const Model& model, const std::vector<double>& x, const std::vector<double>& params,
                 const std::vector<std::string>& names, double min_ratio) {
  const int n = static_cast<int>(x.size());
  const int p = model.NumParameters();
  Eigen::MatrixXd jacobian(n, p);
  std::vector<double> gradient(static_cast<std::size_t>(p));
  for (int i = 0; i < n; ++i) {
    model.Evaluate(x[static_cast<std::size_t>(i)], params.data(), gradient.data());
    for (int j = 0; j < p; ++j) jacobian(i, j) = gradient[static_cast<std::size_t>(j)];
  }
  for (int j = 0; j < p; ++j) {
    if (jacobian.col(j).norm() == 0.0) {
      throw FitError("singular covariance: the data do not depend on parameter '" +
                     names[static_cast<std::size_t>(j)] + "' at the solution (its Jacobian column is zero)");
    }
  }
  Eigen::MatrixXd normalised = jacobian;
  for (int j = 0; j < p; ++j) normalised.col(j) /= jacobian.col(j).norm();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(normalised, Eigen::ComputeThinV);
  const auto& s = svd.singularValues();
  const double ratio = s(p - 1) / s(0);
  if (!(ratio >= min_ratio)) {
    throw FitError("singular covariance: the data cannot separate " +
                   WeakParameters(svd.matrixV().col(p - 1), names) +
                   Format(" (rank-deficient Jacobian, singular-value ratio %.3g)", ratio));
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> raw(jacobian, Eigen::ComputeThinV);
  const auto& r = raw.singularValues();
  if (!(r(p - 1) / r(0) >= min_ratio)) {
    throw FitError("singular covariance: " + WeakParameters(raw.matrixV().col(p - 1), names) +
                   Format(" barely affect the data (singular-value ratio %.3g of the Jacobian)", r(p - 1) / r(0)));
  }
  return ratio;
}

}  // namespace

bool LeastSquaresOptions::IsValid(std::string* error) const {
  if (max_iterations < 1) {
    *error = "max_iterations must be at least 1";
    return false;
  }
  if (!(function_tolerance >= 0.0 && gradient_tolerance >= 0.0 && parameter_tolerance >= 0.0)) {
    *error = "tolerances must be non-negative";
    return false;
  }
  if (!(min_singular_value_ratio > 0.0 && min_singular_value_ratio < 1.0)) {
    *error = "min_singular_value_ratio must be in (0, 1)";
    return false;
  }
  return true;
}

int LeastSquaresResult::Index(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw FitError("no fitted parameter '" + name + "'");
  return static_cast<int>(it - names.begin());
}

Estimate LeastSquaresResult::Get(const std::string& name) const {
  const auto i = static_cast<std::size_t>(Index(name));
  return {values[i], sigmas[i]};
}

double LeastSquaresResult::Covariance(const std::string& a, const std::string& b) const {
  return covariance[static_cast<std::size_t>(Index(a) * parameters + Index(b))];
}

std::string LeastSquaresResult::BriefReport() const {
  std::ostringstream out;
  out << points << " points, " << parameters << " parameters, " << iterations
      << " iterations, residual RMS " << residual_rms << ", "
      << (converged ? "converged" : "not converged") << " (" << termination << ")";
  return out.str();
}

LeastSquaresResult LeastSquaresFit(const Model& model, const std::vector<double>& x,
                                   const std::vector<double>& y, const std::vector<double>& initial,
                                   const LeastSquaresOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw FitError("invalid fit options: " + error);
  const int p = model.NumParameters();
  const std::vector<std::string> names = model.ParameterNames();
  if (static_cast<int>(initial.size()) != p || static_cast<int>(names.size()) != p) {
    throw FitError("model and initial guess disagree on the number of parameters");
  }
  if (x.size() != y.size()) throw FitError("x and y have different lengths");
  const int n = static_cast<int>(x.size());
  if (n <= p) {
    std::string list;
    for (const auto& name : names) list += (list.empty() ? "" : ", ") + name;
    throw FitError("too little data: " + std::to_string(n) + " points for " + std::to_string(p) +
                   " parameters (" + list + "); at least " + std::to_string(p + 1) +
                   " are needed to estimate an uncertainty");
  }
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(x[static_cast<std::size_t>(i)]) || !std::isfinite(y[static_cast<std::size_t>(i)])) {
      throw FitError("non-finite data at point " + std::to_string(i));
    }
  }

  std::vector<double> params = initial;
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  problem.AddResidualBlock(new ModelResiduals(model, x, y), nullptr, params.data());
  std::vector<double> lower, upper;
  model.Bounds(&lower, &upper);
  for (int j = 0; j < p; ++j) {
    const auto k = static_cast<std::size_t>(j);
    if (std::isfinite(lower[k])) problem.SetParameterLowerBound(params.data(), j, lower[k]);
    if (std::isfinite(upper[k])) problem.SetParameterUpperBound(params.data(), j, upper[k]);
  }

  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::DENSE_QR;
  solver_options.max_num_iterations = options.max_iterations;
  solver_options.function_tolerance = options.function_tolerance;
  solver_options.gradient_tolerance = options.gradient_tolerance;
  solver_options.parameter_tolerance = options.parameter_tolerance;
  solver_options.logging_type = ceres::SILENT;
  solver_options.minimizer_progress_to_stdout = false;
  solver_options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &problem, &summary);

  LeastSquaresResult result;
  result.names = names;
  result.points = n;
  result.parameters = p;
  result.iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
  result.termination = summary.message;
  result.converged = summary.termination_type == ceres::CONVERGENCE;
  if (!result.converged) {
    throw FitError("the fit did not converge after " + std::to_string(result.iterations) +
                   " iterations (" + std::string(ceres::TerminationTypeToString(summary.termination_type)) +
                   ": " + summary.message + ")");
  }

  result.singular_value_ratio = CheckRank(model, x, params, names, options.min_singular_value_ratio);

  ceres::Covariance::Options covariance_options;
  covariance_options.algorithm_type = ceres::DENSE_SVD;
  covariance_options.apply_loss_function = false;
  ceres::Covariance covariance(covariance_options);
  const std::vector<std::pair<const double*, const double*>> blocks = {{params.data(), params.data()}};
  if (!covariance.Compute(blocks, &problem)) {
    throw FitError("singular covariance: ceres::Covariance could not invert J'J at the solution");
  }
  result.covariance.assign(static_cast<std::size_t>(p * p), 0.0);
  covariance.GetCovarianceBlock(params.data(), params.data(), result.covariance.data());

  result.rss = 2.0 * summary.final_cost;  // Ceres' cost is half the sum of squares
  result.residual_rms = std::sqrt(result.rss / n);
  const double variance = result.rss / (n - p);
  result.residual_sigma = std::sqrt(variance);
  for (double& c : result.covariance) c *= variance;
  result.values = params;
  result.sigmas.resize(static_cast<std::size_t>(p));
  for (int j = 0; j < p; ++j) {
    const double v = result.covariance[static_cast<std::size_t>(j * p + j)];
    if (!(v >= 0.0) || !std::isfinite(v)) {
      throw FitError("singular covariance: the variance of '" + names[static_cast<std::size_t>(j)] +
                     "' is not a finite non-negative number");
    }
    result.sigmas[static_cast<std::size_t>(j)] = std::sqrt(v);
  }
  return result;
}

std::vector<double> EvaluateModel(const Model& model, const std::vector<double>& x,
                                  const std::vector<double>& params) {
  std::vector<double> y(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) y[i] = model.Evaluate(x[i], params.data(), nullptr);
  return y;
}

}  // namespace upanel::fit

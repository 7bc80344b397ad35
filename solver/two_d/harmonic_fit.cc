#include "solver/two_d/harmonic_fit.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>

namespace upanel::two_d {

HarmonicFit FitHarmonic(const std::vector<double>& t, const std::vector<double>& y, double omega) {
  if (t.size() != y.size() || t.size() < 5) {
    throw std::invalid_argument("FitHarmonic: needs at least 5 samples and as many times as values");
  }
  if (!(omega > 0.0)) throw std::invalid_argument("FitHarmonic: omega must be > 0");
  const int n = static_cast<int>(t.size());
  const double t_mid = 0.5 * (t.front() + t.back());
  Eigen::MatrixXd m(n, 4);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) {
    m(i, 0) = 1.0;
    m(i, 1) = t[i] - t_mid;
    m(i, 2) = std::sin(omega * t[i]);
    m(i, 3) = std::cos(omega * t[i]);
    b[i] = y[i];
  }
  const Eigen::VectorXd x = m.colPivHouseholderQr().solve(b);
  HarmonicFit fit;
  fit.mean = x[0];
  fit.trend = x[1];
  // A sin + B cos = amplitude sin(omega t + phase).
  fit.amplitude = std::hypot(x[2], x[3]);
  fit.phase = std::atan2(x[3], x[2]);
  fit.rms_residual = std::sqrt((m * x - b).squaredNorm() / n);
  return fit;
}

}  // namespace upanel::two_d

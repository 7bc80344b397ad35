#include "fit/models.h"

#include <cmath>

namespace upanel::fit {

std::string HarmonicName(char part, int harmonic) {
  // Built by appending: g++ 12 warns (-Wrestrict, a known false positive) on "a" + to_string(h).
  std::string name(1, part);
  name += std::to_string(harmonic);
  return name;
}

HarmonicModel::HarmonicModel(int harmonics, double omega, double phase, bool fit_omega)
    : harmonics_(harmonics), omega_(omega), phase_(phase), fit_omega_(fit_omega) {}

std::vector<std::string> HarmonicModel::ParameterNames() const {
  std::vector<std::string> names = {"mean"};
  for (int h = 1; h <= harmonics_; ++h) {
    names.push_back(HarmonicName('a', h));
    names.push_back(HarmonicName('b', h));
  }
  if (fit_omega_) names.push_back("omega");
  return names;
}

double HarmonicModel::Evaluate(double t, const double* p, double* gradient) const {
  const double omega = fit_omega_ ? p[1 + 2 * harmonics_] : omega_;
  const double theta = omega * t + phase_;
  double value = p[0];
  double d_omega = 0.0;
  if (gradient) gradient[0] = 1.0;
  for (int h = 1; h <= harmonics_; ++h) {
    const double s = std::sin(h * theta), c = std::cos(h * theta);
    const double a = p[2 * h - 1], b = p[2 * h];
    value += a * s + b * c;
    d_omega += h * t * (a * c - b * s);
    if (gradient) {
      gradient[2 * h - 1] = s;
      gradient[2 * h] = c;
    }
  }
  if (gradient && fit_omega_) gradient[1 + 2 * harmonics_] = d_omega;
  return value;
}

void HarmonicModel::Bounds(std::vector<double>* lower, std::vector<double>* upper) const {
  Model::Bounds(lower, upper);
  if (fit_omega_) lower->back() = 0.0;
}

double LinearLiftModel::Evaluate(double alpha, const double* p, double* gradient) const {
  if (gradient) {
    gradient[0] = 1.0;
    gradient[1] = alpha;
  }
  return p[0] + p[1] * alpha;
}

namespace {

// Polhamus' two terms at alpha [rad]: the potential sin a cos^2 a and the vortex cos a sin^2 a.
struct PolhamusTerms {
  double potential, vortex;
  explicit PolhamusTerms(double alpha)
      : potential(std::sin(alpha) * std::cos(alpha) * std::cos(alpha)),
        vortex(std::cos(alpha) * std::sin(alpha) * std::sin(alpha)) {}
};

}  // namespace

double PolhamusModel::Evaluate(double alpha, const double* p, double* gradient) const {
  const PolhamusTerms t(alpha);
  if (gradient) {
    gradient[0] = t.potential;
    gradient[1] = t.vortex;
  }
  return p[0] * t.potential + p[1] * t.vortex;
}

double PolhamusVortexModel::Evaluate(double alpha, const double* p, double* gradient) const {
  const PolhamusTerms t(alpha);
  if (gradient) gradient[0] = t.vortex;
  return kp_ * t.potential + p[0] * t.vortex;
}

double IndicialModel::Evaluate(double s, const double* p, double* gradient) const {
  const double e1 = std::exp(-p[2] * s), e2 = std::exp(-p[4] * s);
  const double shape = 1.0 - p[1] * e1 - p[3] * e2;
  if (gradient) {
    gradient[0] = shape;
    gradient[1] = -p[0] * e1;
    gradient[2] = p[0] * p[1] * s * e1;
    gradient[3] = -p[0] * e2;
    gradient[4] = p[0] * p[3] * s * e2;
  }
  return p[0] * shape;
}

void IndicialModel::Bounds(std::vector<double>* lower, std::vector<double>* upper) const {
  Model::Bounds(lower, upper);
  (*lower)[2] = 0.0;
  (*lower)[4] = 0.0;
}

double LineModel::Evaluate(double x, const double* p, double* gradient) const {
  if (gradient) {
    gradient[0] = 1.0;
    gradient[1] = x;
  }
  return p[0] + p[1] * x;
}

}  // namespace upanel::fit

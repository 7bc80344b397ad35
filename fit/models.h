// The fit models, each a small Model (model.h) with an analytic gradient. They share this file
// rather than one file each (the project's usual rule) because each is a few lines and they are
// only ever read together, as the list of forms the fits can take.
#pragma once

#include <string>
#include <vector>

#include "fit/model.h"

namespace upanel::fit {

// y(t) = mean + sum_{h=1..H} (a_h sin(h theta) + b_h cos(h theta)),  theta = omega t + phase.
// Parameters: mean, a1, b1, a2, b2, ..., and omega last when it is fitted (else fixed).
// With theta the motion's own phase (motion = A sin theta), a_h is the in-phase and b_h the
// out-of-phase (quadrature, leading by 90 deg) part of harmonic h.
// "a1", "b2", ...: the harmonic parameters' names.
std::string HarmonicName(char part, int harmonic);

class HarmonicModel final : public Model {
 public:
  HarmonicModel(int harmonics, double omega, double phase, bool fit_omega);
  int NumParameters() const override { return 1 + 2 * harmonics_ + (fit_omega_ ? 1 : 0); }
  std::vector<std::string> ParameterNames() const override;
  double Evaluate(double t, const double* p, double* gradient) const override;
  void Bounds(std::vector<double>* lower, std::vector<double>* upper) const override;

 private:
  int harmonics_;
  double omega_, phase_;
  bool fit_omega_;
};

// CL = CL0 + CL_alpha alpha, alpha in radians. Linear in its parameters (one Gauss-Newton step,
// no flat directions when the lift is constant); the zero-lift angle alpha0 = -CL0 / CL_alpha is
// derived from it (LinearLiftCurve).
class LinearLiftModel final : public Model {
 public:
  int NumParameters() const override { return 2; }
  std::vector<std::string> ParameterNames() const override { return {"CL0", "CL_alpha"}; }
  double Evaluate(double alpha, const double* p, double* gradient) const override;
};

// Polhamus suction analogy: CL = Kp sin a cos^2 a + Kv cos a sin^2 a, a in radians.
class PolhamusModel final : public Model {
 public:
  int NumParameters() const override { return 2; }
  std::vector<std::string> ParameterNames() const override { return {"Kp", "Kv"}; }
  double Evaluate(double alpha, const double* p, double* gradient) const override;
};

// The same with Kp held at a given value (Polhamus' own split: Kp from potential theory or the
// attached-flow slope, Kv from the separated lift): CL = kp sin a cos^2 a + Kv cos a sin^2 a.
class PolhamusVortexModel final : public Model {
 public:
  explicit PolhamusVortexModel(double kp) : kp_(kp) {}
  int NumParameters() const override { return 1; }
  std::vector<std::string> ParameterNames() const override { return {"Kv"}; }
  double Evaluate(double alpha, const double* p, double* gradient) const override;

 private:
  double kp_;
};

// Wagner-Jones indicial form: CL(s) = CL_inf (1 - A1 exp(-b1 s) - A2 exp(-b2 s)), s in
// semi-chords travelled. Parameters CL_inf, A1, b1, A2, b2; b1, b2 kept >= 0.
class IndicialModel final : public Model {
 public:
  int NumParameters() const override { return 5; }
  std::vector<std::string> ParameterNames() const override { return {"CL_inf", "A1", "b1", "A2", "b2"}; }
  double Evaluate(double s, const double* p, double* gradient) const override;
  void Bounds(std::vector<double>* lower, std::vector<double>* upper) const override;
};

// y = intercept + slope x.
class LineModel final : public Model {
 public:
  int NumParameters() const override { return 2; }
  std::vector<std::string> ParameterNames() const override { return {"intercept", "slope"}; }
  double Evaluate(double x, const double* p, double* gradient) const override;
};

}  // namespace upanel::fit

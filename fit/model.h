// Model: a scalar function y = f(x; p) of one abscissa and a parameter vector, with its gradient
// in p, as the least-squares fitter (LeastSquaresFit) consumes it.
//
// Models are plain C++ (no Ceres types), so each fit's model stays outside the one translation
// unit that includes Ceres. The concrete models are in models.h.
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace upanel::fit {

class Model {
 public:
  virtual ~Model() = default;

  virtual int NumParameters() const = 0;
  // One name per parameter, used in results and in refusals ("b2 is not determined by the data").
  virtual std::vector<std::string> ParameterNames() const = 0;
  // f(x; params); when `gradient` is not null also df/dparams (NumParameters values).
  virtual double Evaluate(double x, const double* params, double* gradient) const = 0;
  // Box bounds on the parameters (default: none); used to keep decay rates positive.
  virtual void Bounds(std::vector<double>* lower, std::vector<double>* upper) const {
    lower->assign(NumParameters(), -std::numeric_limits<double>::infinity());
    upper->assign(NumParameters(), std::numeric_limits<double>::infinity());
  }
};

}  // namespace upanel::fit

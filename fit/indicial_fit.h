// Indicial-response fit: the lift after an impulsive start, in the Wagner-Jones form
//   CL(s) = CL_inf (1 - A1 exp(-b1 s) - A2 exp(-b2 s)),   s = 2 V t / c (semi-chords travelled),
// so CL(s) / CL_inf is the indicial function (Wagner's phi(s) for a 2-D flat plate, R. T. Jones'
// constants A1 = 0.165, b1 = 0.0455, A2 = 0.335, b2 = 0.3 as the starting guess). CL_inf is fitted
// with the rest. The two terms are returned ordered b1 <= b2 (the slow term first, as Jones writes
// them). Points with s outside [s_min, s_max] are left out — use s_min to drop the added-mass spike
// at the start, which this form does not model.
#pragma once

#include <limits>
#include <vector>

#include "fit/estimate.h"
#include "fit/least_squares_fit.h"

namespace upanel::fit {

struct IndicialOptions {
  double s_min = 0.0;
  double s_max = std::numeric_limits<double>::infinity();
  // Starting guess (Jones 1940); CL_inf starts at the last sample.
  double a1 = 0.165, b1 = 0.0455, a2 = 0.335, b2 = 0.3;
  LeastSquaresOptions least_squares;
};

struct IndicialFit {
  Estimate cl_inf, a1, b1, a2, b2;
  LeastSquaresResult least_squares;  // parameter order CL_inf, A1, b1, A2, b2 as fitted
  std::vector<double> s, cl, fitted;
  // CL(s) / CL_inf of the fitted form.
  double Phi(double s) const;
};

// Throws FitError: too few points (a five-parameter fit needs at least six), a response that does
// not change with s (constant data: the exponentials are not determined), no convergence, or a
// singular covariance.
IndicialFit FitIndicialResponse(const std::vector<double>& s, const std::vector<double>& cl,
                                const IndicialOptions& options = {});

}  // namespace upanel::fit

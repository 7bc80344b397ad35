// Straight-line fit y = intercept + slope x, e.g. a moment against a rate across runs (rolling
// moment against coning rate: the slope is the rate derivative in the units of x).
#pragma once

#include <vector>

#include "fit/estimate.h"
#include "fit/least_squares_fit.h"

namespace upanel::fit {

struct LineFit {
  Estimate intercept, slope;
  LeastSquaresResult least_squares;
  std::vector<double> x, y, fitted;
};

// Throws FitError: fewer than three points (two fix the line exactly and leave no residual to
// estimate sigma from), all x equal (singular), no convergence.
LineFit FitLine(const std::vector<double>& x, const std::vector<double>& y,
                const LeastSquaresOptions& options = {});

}  // namespace upanel::fit

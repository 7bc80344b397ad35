#include "fit/indicial_fit.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "fit/fit_error.h"
#include "fit/models.h"

namespace upanel::fit {

double IndicialFit::Phi(double at) const {
  return 1.0 - a1.value * std::exp(-b1.value * at) - a2.value * std::exp(-b2.value * at);
}

IndicialFit FitIndicialResponse(const std::vector<double>& s, const std::vector<double>& cl,
                                const IndicialOptions& options) {
  if (s.size() != cl.size()) throw FitError("s and CL have different lengths");
  IndicialFit f;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] >= options.s_min && s[i] <= options.s_max) {
      f.s.push_back(s[i]);
      f.cl.push_back(cl[i]);
    }
  }
  if (f.s.empty()) throw FitError("too little data: no points with s in the chosen range");
  // Exactly constant data make every exponential parameter arbitrary; the rank test alone would
  // see that only as far as Ceres happened to shrink A1 and A2, so say it plainly.
  const auto [lo, hi] = std::minmax_element(f.cl.begin(), f.cl.end());
  if (*hi - *lo <= 1e-12 * std::max(std::abs(*hi), std::abs(*lo))) {
    throw FitError("singular covariance: CL does not change with s, so A1, b1, A2, b2 are not determined");
  }

  const IndicialModel model;
  const std::vector<double> initial = {f.cl.back(), options.a1, options.b1, options.a2, options.b2};
  f.least_squares = LeastSquaresFit(model, f.s, f.cl, initial, options.least_squares);
  LeastSquaresResult& r = f.least_squares;
  f.cl_inf = r.Get("CL_inf");
  f.a1 = r.Get("A1");
  f.b1 = r.Get("b1");
  f.a2 = r.Get("A2");
  f.b2 = r.Get("b2");
  if (f.b1.value > f.b2.value) {
    std::swap(f.a1, f.a2);
    std::swap(f.b1, f.b2);
  }
  f.fitted = EvaluateModel(model, f.s, r.values);
  return f;
}

}  // namespace upanel::fit

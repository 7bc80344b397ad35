#include "fit/line_fit.h"

#include "fit/models.h"

namespace upanel::fit {

LineFit FitLine(const std::vector<double>& x, const std::vector<double>& y,
                const LeastSquaresOptions& options) {
  LineFit f;
  f.x = x;
  f.y = y;
  const LineModel model;
  f.least_squares = LeastSquaresFit(model, x, y, {0.0, 0.0}, options);
  f.intercept = f.least_squares.Get("intercept");
  f.slope = f.least_squares.Get("slope");
  f.fitted = EvaluateModel(model, x, f.least_squares.values);
  return f;
}

}  // namespace upanel::fit

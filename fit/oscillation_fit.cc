#include "fit/oscillation_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "fit/fit_error.h"
#include "fit/models.h"

namespace upanel::fit {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

double Interpolate(const std::vector<double>& t, const std::vector<double>& y, double at) {
  auto it = std::lower_bound(t.begin(), t.end(), at);
  if (it == t.begin()) return y.front();
  if (it == t.end()) return y.back();
  const auto i = static_cast<std::size_t>(it - t.begin());
  const double w = (at - t[i - 1]) / (t[i] - t[i - 1]);
  return y[i - 1] + w * (y[i] - y[i - 1]);
}

void CheckSamples(const std::vector<double>& t, const std::vector<double>& y) {
  if (t.size() != y.size()) throw FitError("time and data columns have different lengths");
  if (t.size() < 2) throw FitError("too little data: " + std::to_string(t.size()) + " samples");
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]) || !std::isfinite(y[i])) {
      throw FitError("non-finite value at sample " + std::to_string(i));
    }
    if (i > 0 && !(t[i] > t[i - 1])) {
      throw FitError("time does not increase at sample " + std::to_string(i));
    }
  }
}

std::string Fixed(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.2f", v);
  return buffer;
}

}  // namespace

bool OscillationOptions::IsValid(std::string* error) const {
  if (!(omega > 0.0) || !std::isfinite(omega)) {
    *error = "the motion frequency omega must be positive";
    return false;
  }
  if (harmonics < 1) {
    *error = "at least one harmonic is needed";
    return false;
  }
  if (!(settle_tolerance > 0.0)) {
    *error = "settle_tolerance must be positive";
    return false;
  }
  return least_squares.IsValid(error);
}

HarmonicIntegral IntegrateFirstHarmonic(const std::vector<double>& t, const std::vector<double>& y,
                                        double omega, double phase, double t0, double t1) {
  // Nodes: t0, the samples strictly inside, t1; the integrand is y times 1, sin, cos.
  double i0 = 0.0, is = 0.0, ic = 0.0;
  double prev_t = t0, prev_y = Interpolate(t, y, t0);
  auto accumulate = [&](double tn, double yn) {
    const double h = tn - prev_t;
    const double a = omega * prev_t + phase, b = omega * tn + phase;
    i0 += 0.5 * h * (prev_y + yn);
    is += 0.5 * h * (prev_y * std::sin(a) + yn * std::sin(b));
    ic += 0.5 * h * (prev_y * std::cos(a) + yn * std::cos(b));
    prev_t = tn;
    prev_y = yn;
  };
  auto it = std::upper_bound(t.begin(), t.end(), t0);
  for (; it != t.end() && *it < t1; ++it) {
    accumulate(*it, y[static_cast<std::size_t>(it - t.begin())]);
  }
  accumulate(t1, Interpolate(t, y, t1));
  const double span = t1 - t0;
  // (1 / (M pi)) int c sin theta dtheta with M pi = omega span / 2, dtheta = omega dt.
  return {i0 / span, 2.0 * is / span, 2.0 * ic / span};
}

CycleWindow FindCycleWindow(const std::vector<double>& t, const std::vector<double>& y,
                            const OscillationOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw FitError("invalid oscillation options: " + error);
  CheckSamples(t, y);
  const double period = kTwoPi / options.omega;
  const double start = t.front();
  CycleWindow w;
  w.cycles_available = (t.back() - start) / period;
  // A history written with a few significant digits may end a hair short of its last whole cycle.
  constexpr double kCycleTolerance = 1e-6;
  const int whole = static_cast<int>(std::floor(w.cycles_available + kCycleTolerance));
  for (int j = 0; j < whole; ++j) {
    const HarmonicIntegral c = IntegrateFirstHarmonic(t, y, options.omega, options.phase,
                                                      start + j * period, start + (j + 1) * period);
    w.cycle_mean.push_back(c.mean);
    w.cycle_amplitude.push_back(std::hypot(c.in_phase, c.out_of_phase));
  }

  if (options.cycles_skip >= 0) {
    w.cycles_skipped = options.cycles_skip;
  } else if (whole >= 2) {
    w.detected = true;
    auto settled = [&](int j) {
      const double tol = options.settle_tolerance;
      const double amp = w.cycle_amplitude[static_cast<std::size_t>(j + 1)];
      const double mean = w.cycle_mean[static_cast<std::size_t>(j + 1)];
      const double scale = std::max(std::abs(mean), amp);
      return std::abs(amp - w.cycle_amplitude[static_cast<std::size_t>(j)]) <= tol * amp &&
             std::abs(mean - w.cycle_mean[static_cast<std::size_t>(j)]) <= tol * scale;
    };
    int first_settled = -1;
    for (int i = whole - 2; i >= 0 && settled(i); --i) first_settled = i;
    if (first_settled < 0) {
      const auto last = static_cast<std::size_t>(whole - 1);
      const double amp_change = std::abs(w.cycle_amplitude[last] - w.cycle_amplitude[last - 1]) /
                                std::max(w.cycle_amplitude[last], 1e-300);
      throw FitError("the start-up transient has not settled: the last two of " + std::to_string(whole) +
                     " whole cycles still differ by " + Fixed(100.0 * amp_change) +
                     " % in amplitude (or more than " + Fixed(100.0 * options.settle_tolerance) +
                     " % in mean); run longer or give the cycles to skip");
    }
    w.cycles_skipped = first_settled;
  }

  w.cycles_used = whole - w.cycles_skipped;
  if (w.cycles_used < 2) {
    throw FitError("too little data: " + Fixed(std::max(0.0, w.cycles_available - w.cycles_skipped)) +
                   " cycles after skipping " + std::to_string(w.cycles_skipped) +
                   " start-up cycle(s); an oscillation fit needs at least 2 whole cycles");
  }
  w.t_begin = start + w.cycles_skipped * period;
  w.t_end = start + whole * period;
  const double eps = kCycleTolerance * period;
  const auto first = std::lower_bound(t.begin(), t.end(), w.t_begin - eps);
  const auto last = std::upper_bound(t.begin(), t.end(), w.t_end + eps);
  w.first = static_cast<std::size_t>(first - t.begin());
  w.count = static_cast<std::size_t>(last - first);
  return w;
}

OscillationFit FitOscillation(const std::vector<double>& t, const std::vector<double>& y,
                              const OscillationOptions& options) {
  OscillationFit f;
  f.window = FindCycleWindow(t, y, options);
  const CycleWindow& w = f.window;
  f.time.assign(t.begin() + static_cast<std::ptrdiff_t>(w.first),
                t.begin() + static_cast<std::ptrdiff_t>(w.first + w.count));
  f.data.assign(y.begin() + static_cast<std::ptrdiff_t>(w.first),
                y.begin() + static_cast<std::ptrdiff_t>(w.first + w.count));

  f.integral = IntegrateFirstHarmonic(t, y, options.omega, options.phase, w.t_begin, w.t_end);
  const double period = kTwoPi / options.omega;
  for (int j = 0; j < w.cycles_used; ++j) {
    f.integral_per_cycle.push_back(IntegrateFirstHarmonic(
        t, y, options.omega, options.phase, w.t_begin + j * period, w.t_begin + (j + 1) * period));
  }
  auto scatter = [&](double HarmonicIntegral::*member) {
    const double m = static_cast<double>(f.integral_per_cycle.size());
    double sum = 0.0, sum2 = 0.0;
    for (const auto& c : f.integral_per_cycle) sum += c.*member;
    const double mean = sum / m;
    for (const auto& c : f.integral_per_cycle) sum2 += (c.*member - mean) * (c.*member - mean);
    return std::sqrt(sum2 / (m - 1.0)) / std::sqrt(m);
  };
  f.in_phase_scatter = scatter(&HarmonicIntegral::in_phase);
  f.out_of_phase_scatter = scatter(&HarmonicIntegral::out_of_phase);

  const HarmonicModel model(options.harmonics, options.omega, options.phase, options.fit_omega);
  std::vector<double> initial(static_cast<std::size_t>(model.NumParameters()), 0.0);
  initial[0] = f.integral.mean;
  initial[1] = f.integral.in_phase;
  initial[2] = f.integral.out_of_phase;
  if (options.fit_omega) initial.back() = options.omega;
  f.least_squares = LeastSquaresFit(model, f.time, f.data, initial, options.least_squares);

  const LeastSquaresResult& r = f.least_squares;
  f.omega = options.fit_omega ? r.values.back() : options.omega;
  f.mean = r.Get("mean");
  for (int h = 1; h <= options.harmonics; ++h) {
    f.in_phase.push_back(r.Get(HarmonicName('a', h)));
    f.out_of_phase.push_back(r.Get(HarmonicName('b', h)));
  }
  f.covariance_a1_b1 = r.Covariance("a1", "b1");
  f.fitted = EvaluateModel(model, f.time, r.values);
  return f;
}

}  // namespace upanel::fit

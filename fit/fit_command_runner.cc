#include "fit/fit_command_runner.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <system_error>

#include "fit/derivative_export.h"
#include "fit/fit_error.h"
#include "fit/history_table.h"
#include "fit/indicial_fit.h"
#include "fit/lift_curve_fit.h"
#include "fit/line_fit.h"
#include "fit/oscillation_derivatives.h"
#include "fit/oscillation_fit.h"
#include "fit/run_case_values.h"
#include "solver/case_io/json_text.h"
#include "solver/case_io/csv_error.h"
#include "solver/case_io/csv_table.h"
#include "solver/case_io/output_schema.h"
#include "solver/case_io/sweep_table.h"

namespace upanel::fit {
namespace {

namespace fs = std::filesystem;
namespace schema = upanel::columns;
constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr double kRad = std::numbers::pi / 180.0;
constexpr int kReportVersion = 1;

// One INPUT: its history and, for a run directory, its case values. For a sweep directory the
// table has a row per completed point (its numeric columns: the varied values and the finals).
struct RunInput {
  std::string label;
  HistoryTable table;
  std::optional<RunCaseValues> run_case;
  std::vector<std::string> varied;     // a sweep's varied keys (columns of `table`), else empty
  std::vector<std::string> points;     // a sweep's completed points' folders
  bool sweep() const { return !points.empty(); }
};

bool IsSweepDirectory(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p / sweep_files::kTable, ec) &&
         !fs::is_regular_file(p / output_files::kHistory, ec);
}

RunInput ReadSweepInput(const fs::path& dir, const std::vector<std::string>& where) {
  RunInput in;
  in.label = dir.string();
  CsvTable all;
  try {
    all = CsvTable::Read((dir / sweep_files::kTable).string());
  } catch (const CsvError& e) {
    throw FitError(e.what());
  }
  const int folder = all.Find("folder"), status = all.Find("status");
  if (folder < 0 || status < 0) throw FitError(all.source() + ": not a sweep table (no folder or status column)");
  CsvTable done = all.Where("status", SweepStatusName(SweepStatus::kCompleted));
  std::string filter;
  for (const std::string& w : where) {
    const size_t eq = w.find('=');
    if (eq == std::string::npos || eq == 0) throw FitError("--where " + w + ": expected KEY=VALUE");
    const std::string key = w.substr(0, eq);
    if (!all.Has(key)) throw FitError(all.source() + ": --where " + w + ": the sweep has no column " + key);
    done = done.Where(key, w.substr(eq + 1));
    filter += " with " + w;
  }
  if (done.rows() == 0) {
    throw FitError(all.source() + ": no completed point" + filter + " (of " + std::to_string(all.rows()) +
                   ") to fit");
  }
  for (int c = folder + 1; c < status; ++c) {  // the keys --where leaves free
    const std::string& key = all.columns()[c];
    bool fixed = false;
    for (const std::string& w : where) fixed = fixed || w.substr(0, w.find('=')) == key;
    if (!fixed) in.varied.push_back(key);
  }
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  for (int c = 0; c < static_cast<int>(done.columns().size()); ++c) {
    const std::string& name = done.columns()[c];
    if (c == folder || c == status || name == "point" || name == "message") continue;
    std::vector<double> v(done.rows());
    bool numeric = true;
    for (int r = 0; r < done.rows() && numeric; ++r) numeric = ParseCsvNumber(done.Text(r, c), &v[r]);
    if (!numeric) continue;  // a varied word (a solver's name) or a column a point lacks
    names.push_back(name);
    columns.push_back(std::move(v));
  }
  in.table = HistoryTable(all.source(), names, columns);
  for (int r = 0; r < done.rows(); ++r) in.points.push_back((dir / done.Text(r, folder)).string());
  const fs::path case_file = fs::path(in.points.front()) / output_files::kCase;
  std::error_code ec;
  if (fs::is_regular_file(case_file, ec)) in.run_case = RunCaseValues::Read(case_file.string());
  return in;
}

// The column a sweep input's values are fitted against: the one named, else its one varied key.
std::string SweepAbscissa(const RunInput& in, const std::string& named, const std::string& flag) {
  if (!named.empty()) {
    if (!in.table.Has(named)) {
      throw FitError(in.label + ": " + flag + " " + named + " is not a numeric column of the sweep (" +
                     in.table.NameList() + ")");
    }
    return named;
  }
  if (in.varied.size() == 1 && in.table.Has(in.varied.front())) return in.varied.front();
  std::string keys;
  for (const std::string& k : in.varied) keys += (keys.empty() ? "" : ", ") + k;
  throw FitError(in.label + ": the sweep varies " + keys + ": name the abscissa with " + flag);
}

RunInput ReadInput(const std::string& path, const std::vector<std::string>& where = {}) {
  RunInput in;
  in.label = path;
  std::error_code ec;
  const fs::path p(path);
  if (IsSweepDirectory(p)) return ReadSweepInput(p, where);
  if (fs::is_directory(p, ec)) {
    const fs::path history = p / output_files::kHistory;
    if (!fs::is_regular_file(history, ec)) {
      throw FitError(path + ": a run directory needs a history.csv, and there is none");
    }
    in.table = HistoryTable::Read(history.string());
    const fs::path case_file = p / output_files::kCase;
    if (fs::is_regular_file(case_file, ec)) in.run_case = RunCaseValues::Read(case_file.string());
  } else if (fs::is_regular_file(p, ec)) {
    in.table = HistoryTable::Read(path);
  } else {
    throw FitError(path + ": no such run directory or history file");
  }
  return in;
}

// A value from the command line, else the case file, else a FitError saying how to give it.
double Need(const std::optional<double>& option, const std::optional<double>& from_case,
            const RunInput& in, const std::string& what, const std::string& flag) {
  if (option) return *option;
  if (from_case) return *from_case;
  throw FitError(in.label + ": the " + what + " is needed: give " + flag +
                 (in.run_case ? " (the case file " + in.run_case->path + " does not say)"
                              : " or a run directory with a case.yaml"));
}

std::optional<double> CaseValue(const RunInput& in, std::optional<double> RunCaseValues::*member) {
  if (!in.run_case) return std::nullopt;
  return (*in.run_case).*member;
}

std::optional<double> CaseOscillation(const RunInput& in, RunCaseValues::Oscillation RunCaseValues::*which,
                                      std::optional<double> RunCaseValues::Oscillation::*member) {
  if (!in.run_case) return std::nullopt;
  return ((*in.run_case).*which).*member;
}

bool IsTwoD(const HistoryTable& t) { return t.Has(schema::kCL.name) && !t.Has(schema::kCLWind.name); }

std::string LiftColumn(const HistoryTable& t) {
  return t.FirstPresent({schema::kCL.name, schema::kCLWind.name}, "lift");
}

// A run's final value: the mean of its last `rows` rows.
double TailMean(const HistoryTable& t, const std::string& column, int rows) {
  const std::vector<double>& c = t.Column(column);
  if (c.empty()) throw FitError(t.source() + ": the history has no rows");
  const std::size_t n = std::min<std::size_t>(c.size(), static_cast<std::size_t>(std::max(rows, 1)));
  double sum = 0.0;
  for (std::size_t i = c.size() - n; i < c.size(); ++i) sum += c[i];
  return sum / static_cast<double>(n);
}

std::string Plus(const Estimate& e, const char* unit = "") {
  char buffer[96];
  std::snprintf(buffer, sizeof(buffer), "%.6g +- %.2g%s", e.value, e.sigma, unit);
  return buffer;
}

// --- report pieces -------------------------------------------------------------------------

Json EstimateJson(const Estimate& e, const std::string& units) {
  return {{"value", e.value}, {"sigma", e.sigma}, {"units", units}};
}

// A derivative with respect to an angle or an angular rate, per rad and per deg.
Json AngleDerivativeJson(const std::string& name, const std::string& definition,
                         const std::string& axes, const std::string& sign, const Estimate& fit,
                         const Estimate* integral) {
  Json d;
  d["name"] = name;
  d["definition"] = definition;
  d["axes"] = axes;
  d["sign_convention"] = sign;
  d["value"] = fit.value;
  d["sigma"] = fit.sigma;
  d["units"] = "1/rad";
  d["per_rad"] = EstimateJson(fit, "1/rad");
  d["per_deg"] = EstimateJson(fit.PerDegree(), "1/deg");
  d["method"] = "Ceres harmonic fit; sigma from ceres::Covariance scaled by RSS/(n-p)";
  if (integral) {
    Json& e = d["eq22_integration"];
    e["method"] = "trapezoid integral over the window's whole cycles (paper Eq. 22); "
                  "sigma = cycle-to-cycle scatter / sqrt(cycles)";
    e["per_rad"] = EstimateJson(*integral, "1/rad");
    e["per_deg"] = EstimateJson(integral->PerDegree(), "1/deg");
  }
  return d;
}

Json FitQualityJson(const LeastSquaresResult& r) {
  Json f;
  f["points"] = r.points;
  f["parameters"] = r.parameters;
  f["iterations"] = r.iterations;
  f["converged"] = r.converged;
  f["termination"] = r.termination;
  f["residual_rms"] = r.residual_rms;
  f["residual_sigma"] = r.residual_sigma;
  Json& fitted = f["parameters_fitted"] = Json::object();
  for (std::size_t i = 0; i < r.names.size(); ++i) {
    fitted[r.names[i]] = {{"value", r.values[i]}, {"sigma", r.sigmas[i]}};
  }
  return f;
}

Json WindowJson(const CycleWindow& w) {
  Json j;
  j["cycles_available"] = w.cycles_available;
  j["cycles_skipped"] = w.cycles_skipped;
  j["skip_detected"] = w.detected;
  j["cycles_used"] = w.cycles_used;
  j["t_begin_s"] = w.t_begin;
  j["t_end_s"] = w.t_end;
  j["samples"] = static_cast<int>(w.count);
  return j;
}

// --- the oscillation kinds --------------------------------------------------------------------

struct OscillationSetup {
  double omega = 0.0, speed = 0.0, chord = 0.0, k = 0.0;
  std::string motion_column;     // empty when the history has none
  HarmonicMotion motion;         // amplitude (rad for pitch, m for heave), phase [rad]
  std::string amplitude_source, phase_source;
  std::optional<HarmonicMotion> from_history;
};

OscillationSetup SetUpOscillation(const FitCommandOptions& o, const RunInput& in, bool pitch) {
  OscillationSetup s;
  const auto which = pitch ? &RunCaseValues::pitch : &RunCaseValues::heave;
  const HistoryTable& t = in.table;
  s.speed = Need(o.speed, CaseValue(in, &RunCaseValues::speed), in, "flight speed", "--speed");
  s.chord = Need(o.chord, CaseValue(in, &RunCaseValues::chord), in, "reference chord", "--chord");
  if (o.omega) {
    s.omega = *o.omega;
  } else if (o.reduced_frequency) {
    s.omega = 2.0 * *o.reduced_frequency * s.speed / s.chord;
  } else {
    s.omega = Need(std::nullopt, CaseOscillation(in, which, &RunCaseValues::Oscillation::omega), in,
                   std::string(pitch ? "pitch" : "heave") + " frequency", "--omega or --reduced-frequency");
  }
  if (!(s.omega > 0.0)) throw FitError(in.label + ": the motion frequency must be positive");
  s.k = s.omega * s.chord / (2.0 * s.speed);

  if (!o.motion_column.empty()) {
    t.Column(o.motion_column);  // a named column must exist
    s.motion_column = o.motion_column;
  } else if (pitch) {
    s.motion_column = t.Has(schema::kTheta.name) ? schema::kTheta.name
                                                 : (t.Has(schema::kAlpha.name) ? schema::kAlpha.name : "");
  } else {
    s.motion_column = t.Has(schema::kHeave.name) ? schema::kHeave.name
                                                 : (t.Has(schema::kZ0.name) ? schema::kZ0.name : "");
  }
  const double unit = pitch ? kRad : 1.0;  // the motion in radians (pitch) or metres (heave)
  if (!s.motion_column.empty()) {
    std::vector<double> x = t.Column(s.motion_column);
    for (double& v : x) v *= unit;
    s.from_history = FitHarmonicMotion(t.Column(schema::kTime.name), x, s.omega,
                                       t.source() + ": motion column '" + s.motion_column + "'");
  }
  const std::optional<double> option_amplitude =
      pitch ? (o.amplitude_deg ? std::optional<double>(*o.amplitude_deg * kRad) : std::nullopt) : o.amplitude_m;
  std::optional<double> case_amplitude = CaseOscillation(in, which, &RunCaseValues::Oscillation::amplitude);
  if (case_amplitude) *case_amplitude *= unit;
  if (option_amplitude) {
    s.motion.amplitude = *option_amplitude;
    s.amplitude_source = "command line";
  } else if (s.from_history) {
    s.motion.amplitude = s.from_history->amplitude;
    s.amplitude_source = "history column " + s.motion_column;
  } else {
    s.motion.amplitude = Need(std::nullopt, case_amplitude, in, "motion amplitude",
                              pitch ? "--amplitude-deg" : "--amplitude-m");
    s.amplitude_source = "case file";
  }
  const auto case_phase = CaseOscillation(in, which, &RunCaseValues::Oscillation::phase_deg);
  if (o.phase_deg) {
    s.motion.phase = *o.phase_deg * kRad;
    s.phase_source = "command line";
  } else if (s.from_history) {
    s.motion.phase = s.from_history->phase;
    s.phase_source = "history column " + s.motion_column;
  } else {
    s.motion.phase = case_phase.value_or(0.0) * kRad;
    s.phase_source = case_phase ? "case file" : "default 0";
  }
  if (!(s.motion.amplitude > 0.0)) throw FitError(in.label + ": the motion amplitude must be positive");
  s.motion.omega = s.omega;
  return s;
}

// Fits every column over one common window (the largest detected skip), so that the report's
// columns and the CSV rows line up.
std::vector<OscillationFit> FitColumns(const FitCommandOptions& o, const RunInput& in,
                                       const OscillationSetup& s, const std::vector<std::string>& columns) {
  OscillationOptions options;
  options.omega = s.omega;
  options.phase = s.motion.phase;
  options.harmonics = o.harmonics;
  options.fit_omega = o.fit_omega;
  options.cycles_skip = o.cycles_skip;
  const std::vector<double>& t = in.table.Column(schema::kTime.name);
  if (options.cycles_skip < 0) {
    int skip = 0;
    for (const auto& c : columns) {
      try {
        skip = std::max(skip, FindCycleWindow(t, in.table.Column(c), options).cycles_skipped);
      } catch (const FitError& e) {
        throw FitError(in.label + ": column '" + c + "': " + e.what());
      }
    }
    options.cycles_skip = skip;
  }
  std::vector<OscillationFit> fits;
  for (const auto& c : columns) {
    try {
      fits.push_back(FitOscillation(t, in.table.Column(c), options));
    } catch (const FitError& e) {
      throw FitError(in.label + ": column '" + c + "': " + e.what());
    }
    fits.back().window.detected = o.cycles_skip < 0;
  }
  return fits;
}

Json MotionJson(const OscillationSetup& s, bool pitch) {
  Json j;
  j["form"] = pitch ? "alpha(t) = alpha0 + alpha1 sin(omega t + phase), nose-up positive"
                    : "Z(t) = Z0 + h0 sin(omega t + phase), displacement positive UP";
  j["column"] = s.motion_column.empty() ? std::string("(none)") : s.motion_column;
  if (pitch) {
    j["amplitude_deg"] = s.motion.amplitude * kDeg;
  } else {
    j["amplitude_m"] = s.motion.amplitude;
  }
  j["amplitude_source"] = s.amplitude_source;
  j["phase_deg"] = s.motion.phase * kDeg;
  j["phase_source"] = s.phase_source;
  if (s.from_history) {
    if (pitch) {
      j["history_mean_deg"] = s.from_history->mean * kDeg;
      j["history_amplitude_deg"] = s.from_history->amplitude * kDeg;
    } else {
      j["history_mean_m"] = s.from_history->mean;
      j["history_amplitude_m"] = s.from_history->amplitude;
    }
    j["history_phase_deg"] = s.from_history->phase * kDeg;
  }
  j["omega_rad_s"] = s.omega;
  j["speed_m_s"] = s.speed;
  j["chord_m"] = s.chord;
  j["reduced_frequency"] = s.k;
  j["reduced_frequency_definition"] = "k = omega c / (2 V)";
  return j;
}

// CSV rows for one run of an oscillation kind: time, motion, and each column with its fit.
void WriteOscillationCsv(std::ostream& csv, bool first_run, int run, const RunInput& in,
                         const OscillationSetup& s, const std::vector<std::string>& columns,
                         const std::vector<OscillationFit>& fits) {
  if (first_run) {
    csv << "run," << schema::kTime.name;
    if (!s.motion_column.empty()) csv << ',' << s.motion_column;
    for (const auto& c : columns) csv << ',' << c << ',' << c << "_fit";
    csv << '\n';
  }
  const CycleWindow& w = fits.front().window;
  const std::vector<double>& t = in.table.Column(schema::kTime.name);
  for (std::size_t i = 0; i < w.count; ++i) {
    char buffer[64];
    std::snprintf(buffer, sizeof(buffer), "%d,%.10g", run, t[w.first + i]);
    csv << buffer;
    if (!s.motion_column.empty()) {
      std::snprintf(buffer, sizeof(buffer), ",%.10g", in.table.Column(s.motion_column)[w.first + i]);
      csv << buffer;
    }
    for (const auto& f : fits) {
      std::snprintf(buffer, sizeof(buffer), ",%.10g,%.10g", f.data[i], f.fitted[i]);
      csv << buffer;
    }
    csv << '\n';
  }
}

std::string CoefficientAxes(const std::string& column, bool two_d) {
  if (column.rfind("Cm", 0) == 0) {
    return two_d ? "pitching moment " + column + " about the case's reference point (reference.point_x), "
                   "per unit span, on c; body y axis"
                 : "pitching moment " + column + " about the case's reference point, body y axis";
  }
  if (column.rfind("CL", 0) == 0) return "lift " + column + ", wind axes (perpendicular to the flight path)";
  return "history column " + column;
}

std::string CoefficientSign(const std::string& column) {
  if (column.rfind("Cm", 0) == 0) return "nose-up positive (alpha and Cm)";
  if (column.rfind("CL", 0) == 0) return "nose-up alpha positive; lift up positive";
  return "nose-up alpha positive; as the history column";
}

// The fields every oscillation run reports before its coefficients.
Json OscillationRunJson(const RunInput& in, const OscillationSetup& s, bool pitch,
                        const CycleWindow& window) {
  Json run;
  run["input"] = in.label;
  run["history"] = in.table.source();
  if (in.run_case) run["case"] = in.run_case->path;
  run["motion"] = MotionJson(s, pitch);
  run["window"] = WindowJson(window);
  return run;
}

void RunPitchDamping(const FitCommandOptions& o, const std::vector<RunInput>& inputs, Json& j,
                     std::ostream& csv, std::ostream& out) {
  j["sign_convention"] = "nose-up positive: alpha, pitching moment and pitch rate";
  j["rate_normalisation"] = "alpha_dot c / (2 V)";
  Json& runs = j["runs"] = Json::array();
  for (std::size_t r = 0; r < inputs.size(); ++r) {
    const RunInput& in = inputs[r];
    const OscillationSetup s = SetUpOscillation(o, in, true);
    std::vector<std::string> columns = o.columns;
    if (columns.empty()) {
      for (const char* c : {schema::kCm.name, schema::kCmPitch.name, schema::kCL.name, schema::kCLWind.name}) {
        if (in.table.Has(c)) columns.push_back(c);
      }
      if (columns.empty()) {
        in.table.FirstPresent(
            {schema::kCm.name, schema::kCmPitch.name, schema::kCL.name, schema::kCLWind.name}, "coefficient");
      }
    }
    const std::vector<OscillationFit> fits = FitColumns(o, in, s, columns);
    const bool two_d = IsTwoD(in.table);

    Json run = OscillationRunJson(in, s, true, fits.front().window);
    Json& coefficients = run["coefficients"] = Json::array();
    out << in.label << " (k = " << s.k << ", " << fits.front().window.cycles_used << " cycles after skipping "
        << fits.front().window.cycles_skipped << "):\n";
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const RateDerivatives d = ComputeRateDerivatives(fits[c], s.motion.amplitude, s.k);
      const std::string& col = columns[c];
      const std::string axes = CoefficientAxes(col, two_d);
      const std::string sign = CoefficientSign(col);
      Json coefficient;
      coefficient["column"] = col;
      coefficient["mean"] = EstimateJson(d.mean, "1");
      coefficient["derivatives"] = Json::array(
          {AngleDerivativeJson(col + "_alpha", "d" + col + "/d alpha = in-phase first harmonic / alpha1",
                               axes, sign, d.static_derivative, &d.static_integral),
           AngleDerivativeJson(col + "_q+" + col + "_alphadot",
                               "d" + col + "/d(alpha_dot c/(2V)) = out-of-phase first harmonic / (alpha1 k) (Eq. 22)",
                               axes, sign, d.rate_derivative, &d.rate_integral)});
      coefficient["fit"] = FitQualityJson(fits[c].least_squares);
      coefficients.push_back(std::move(coefficient));
      out << "  " << col << "_alpha = " << Plus(d.static_derivative, " 1/rad") << "; " << col << "_q+"
          << col << "_alphadot = " << Plus(d.rate_derivative, " 1/rad") << " = "
          << Plus(d.rate_derivative.PerDegree(), " 1/deg") << " (Eq. 22 integration "
          << d.rate_integral.value << " 1/rad)\n";
    }
    runs.push_back(std::move(run));
    WriteOscillationCsv(csv, r == 0, static_cast<int>(r), in, s, columns, fits);
  }
}

void RunHeave(const FitCommandOptions& o, const std::vector<RunInput>& inputs, Json& j,
              std::ostream& csv, std::ostream& out) {
  j["sign_convention"] =
          "displacement positive UP in the history (heave_m, z0_m); lift positive up. phase_vs_up_deg is "
          "the lift's phase relative to the upward displacement; phase_vs_down_deg relative to the "
          "DOWNWARD displacement h = -Z, the convention of Theodorsen and of the reference table "
          "theodorsen_function_and_heave_lift.csv (= phase_vs_up_deg - 180, wrapped); positive = lift leads";
  Json& runs = j["runs"] = Json::array();
  for (std::size_t r = 0; r < inputs.size(); ++r) {
    const RunInput& in = inputs[r];
    const OscillationSetup s = SetUpOscillation(o, in, false);
    std::vector<std::string> columns = o.columns;
    if (columns.empty()) columns.push_back(LiftColumn(in.table));
    const std::vector<OscillationFit> fits = FitColumns(o, in, s, columns);
    Json run = OscillationRunJson(in, s, false, fits.front().window);
    Json& coefficients = run["coefficients"] = Json::array();
    out << in.label << " (k = " << s.k << ", h0 = " << s.motion.amplitude << " m):\n";
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const HeaveResponse h = ComputeHeaveResponse(fits[c], s.motion.amplitude, s.chord);
      Json coefficient;
      coefficient["column"] = columns[c];
      coefficient["mean"] = EstimateJson(fits[c].mean, "1");
      coefficient["amplitude"] = EstimateJson(h.magnitude, "1");
      coefficient["amplitude_per_h0_over_b"] = EstimateJson(h.magnitude_per_h0_over_b, "1 (b = c/2)");
      coefficient["phase_vs_up_deg"] = EstimateJson(h.phase_vs_up_deg, "deg");
      coefficient["phase_vs_down_deg"] = EstimateJson(h.phase_vs_down_deg, "deg");
      coefficient["in_phase_vs_up"] = EstimateJson(h.in_phase, "1");
      coefficient["out_of_phase_vs_up"] = EstimateJson(h.out_of_phase, "1");
      coefficient["integration"] = {{"amplitude", h.magnitude_integral},
                                    {"phase_vs_down_deg", h.phase_vs_down_integral_deg}};
      coefficient["fit"] = FitQualityJson(fits[c].least_squares);
      coefficients.push_back(std::move(coefficient));
      out << "  " << columns[c] << ": |C1|/(h0/b) = " << Plus(h.magnitude_per_h0_over_b)
          << ", phase vs downward displacement = " << Plus(h.phase_vs_down_deg, " deg") << '\n';
    }
    runs.push_back(std::move(run));
    WriteOscillationCsv(csv, r == 0, static_cast<int>(r), in, s, columns, fits);
  }
}

// --- lift curve, indicial, rate slope ------------------------------------------------------------

void WritePointsCsv(std::ostream& csv, const std::string& x_name, const std::string& y_name,
                    const std::vector<double>& x, const std::vector<double>& y,
                    const std::vector<double>& fitted) {
  csv << x_name << ',' << y_name << ',' << y_name << "_fit\n";
  for (std::size_t i = 0; i < x.size(); ++i) {
    char buffer[96];
    std::snprintf(buffer, sizeof(buffer), "%.10g,%.10g,%.10g\n", x[i], y[i], fitted[i]);
    csv << buffer;
  }
}

// One input's (alpha, CL) final values, appended: a sweep's completed points, or a run's mean of
// its last --tail-rows rows. Returns the alpha column used.
std::string AppendFinalLift(const FitCommandOptions& o, const RunInput& in, const std::string& cl_column,
                            std::vector<double>* alpha, std::vector<double>* cl) {
  if (in.sweep()) {
    const std::string a = SweepAbscissa(in, o.alpha_column, "--alpha-column");
    const std::vector<double>& x = in.table.Column(a);
    const std::vector<double>& y = in.table.Column(cl_column);
    alpha->insert(alpha->end(), x.begin(), x.end());
    cl->insert(cl->end(), y.begin(), y.end());
    return a;
  }
  const std::string a = o.alpha_column.empty() ? schema::kAlpha.name : o.alpha_column;
  alpha->push_back(TailMean(in.table, a, o.tail_rows));
  cl->push_back(TailMean(in.table, cl_column, o.tail_rows));
  return a;
}

// Polhamus' potential constant from an attached-flow run or sweep (--kp-from): CL / (sin a cos^2 a)
// at its smallest nonzero incidence, where the attached lift is closest to his potential line.
struct AttachedKp {
  double kp = 0.0, alpha_deg = 0.0, cl = 0.0;
};

AttachedKp KpFromAttached(const FitCommandOptions& o) {
  const RunInput in = ReadInput(o.kp_from);
  std::vector<double> alpha, cl;
  AppendFinalLift(o, in, o.columns.empty() ? LiftColumn(in.table) : o.columns.front(), &alpha, &cl);
  AttachedKp k;
  bool found = false;
  for (std::size_t i = 0; i < alpha.size(); ++i) {
    if (alpha[i] == 0.0 || (found && std::abs(alpha[i]) >= std::abs(k.alpha_deg))) continue;
    k.alpha_deg = alpha[i];
    k.cl = cl[i];
    found = true;
  }
  if (!found) throw FitError("--kp-from " + o.kp_from + ": no run at a nonzero incidence to take Kp from");
  const double a = k.alpha_deg * std::numbers::pi / 180.0;
  k.kp = k.cl / (std::sin(a) * std::cos(a) * std::cos(a));
  return k;
}

void RunLiftCurve(const FitCommandOptions& o, const std::vector<RunInput>& inputs, Json& j,
                  std::ostream& csv, std::ostream& out) {
  std::vector<double> alpha, cl;
  std::string cl_column, alpha_column;
  const bool ramp = inputs.size() == 1 && !inputs.front().sweep();
  for (const RunInput& in : inputs) {
    const std::string col = o.columns.empty() ? LiftColumn(in.table) : o.columns.front();
    if (cl_column.empty()) cl_column = col;
    if (ramp) {  // every row of one history
      const std::string a = o.alpha_column.empty() ? schema::kAlpha.name : o.alpha_column;
      alpha_column = a;
      alpha = in.table.Column(a);
      cl = in.table.Column(col);
      continue;
    }
    const std::string a = AppendFinalLift(o, in, col, &alpha, &cl);
    if (alpha_column.empty()) alpha_column = a;
  }
  AlphaRange range;
  if (o.alpha_min_deg) range.min_deg = *o.alpha_min_deg;
  if (o.alpha_max_deg) range.max_deg = *o.alpha_max_deg;
  j["source"] = ramp ? "every row of one history (a slow ramp)"
                     : "each run's final value (mean of the last tail_rows rows; a sweep's "
                       "completed points' last rows)";
  j["tail_rows"] = o.tail_rows;
  j["alpha_column"] = alpha_column;
  j["column"] = cl_column;
  j["sign_convention"] = "alpha nose-up positive; lift up positive";
  Json& labels = j["inputs"] = Json::array();
  for (const RunInput& in : inputs) {
    if (in.sweep()) {
      for (const std::string& p : in.points) labels.push_back(p);
    } else {
      labels.push_back(in.label);
    }
  }
  j["range_deg"] = Json::array({range.min_deg, range.max_deg});
  j["model"] = o.model;
  if (o.model == "linear") {
    const LinearLiftCurve c = FitLinearLiftCurve(alpha, cl, range);
    j["form"] = "CL = CL_alpha (alpha - alpha0)";
    j["derivatives"] = Json::array(
        {AngleDerivativeJson(cl_column + "_alpha", "d" + cl_column + "/d alpha, lift-curve slope",
                             "lift " + cl_column + ", wind axes",
                             "nose-up alpha positive; lift up positive", c.slope_per_rad, nullptr)});
    j["alpha0"] = EstimateJson(c.alpha0_deg, "deg");
    j["fit"] = FitQualityJson(c.least_squares);
    WritePointsCsv(csv, schema::kAlpha.name, cl_column, c.alpha_deg, c.cl, c.fitted);
    out << cl_column << "_alpha = " << Plus(c.slope_per_rad, " 1/rad") << " = "
        << Plus(c.SlopePerDeg(), " 1/deg") << ", alpha0 = " << Plus(c.alpha0_deg, " deg") << '\n';
  } else {
    std::optional<double> held = o.kp;
    if (!o.kp_from.empty()) {
      const AttachedKp k = KpFromAttached(o);
      held = k.kp;
      j["Kp_from"] = {{"input", o.kp_from}, {"alpha_deg", k.alpha_deg}, {"CL", k.cl},
                      {"rule", "CL / (sin alpha cos^2 alpha) at the smallest nonzero alpha"}};
    }
    const PolhamusLiftCurve c =
        held ? FitPolhamusVortexLift(alpha, cl, *held, range) : FitPolhamusLiftCurve(alpha, cl, range);
    j["form"] = "CL = Kp sin(alpha) cos^2(alpha) + Kv cos(alpha) sin^2(alpha) (Polhamus suction analogy)";
    j["Kp"] = EstimateJson(c.kp, "1");
    j["Kp_held"] = c.kp_held;  // true: Kp given (--kp), sigma 0; Kv fitted alone
    j["Kv"] = EstimateJson(c.kv, "1");
    j["fit"] = FitQualityJson(c.least_squares);
    WritePointsCsv(csv, schema::kAlpha.name, cl_column, c.alpha_deg, c.cl, c.fitted);
    out << "Kp = ";
    if (c.kp_held) {
      out << c.kp.value << " (held)";
    } else {
      out << Plus(c.kp);
    }
    out << ", Kv = " << Plus(c.kv) << '\n';
  }
}

void RunIndicial(const FitCommandOptions& o, const std::vector<RunInput>& inputs, Json& j,
                 std::ostream& csv, std::ostream& out) {
  IndicialOptions options;
  if (o.s_min) options.s_min = *o.s_min;
  if (o.s_max) options.s_max = *o.s_max;
  j["form"] = "CL(s) = CL_inf (1 - A1 exp(-b1 s) - A2 exp(-b2 s)), s = 2 V t / c (semi-chords), b1 <= b2";
  Json& runs = j["runs"] = Json::array();
  for (std::size_t r = 0; r < inputs.size(); ++r) {
    const RunInput& in = inputs[r];
    const HistoryTable& t = in.table;
    std::vector<double> s;
    std::string s_source;
    if (!o.s_column.empty()) {
      s = t.Column(o.s_column);
      s_source = "column " + o.s_column;
    } else if (t.Has(schema::kVtOverC.name)) {
      s = t.Column(schema::kVtOverC.name);
      for (double& v : s) v *= 2.0;
      s_source = "2 * Vt_over_c";
    } else {
      const double v = Need(o.speed, CaseValue(in, &RunCaseValues::speed), in, "flight speed", "--speed");
      const double c = Need(o.chord, CaseValue(in, &RunCaseValues::chord), in, "reference chord", "--chord");
      s = t.Column(schema::kTime.name);
      for (double& x : s) x *= 2.0 * v / c;
      s_source = "2 V time_s / c";
    }
    const std::string col = o.columns.empty() ? LiftColumn(t) : o.columns.front();
    IndicialFit f;
    try {
      f = FitIndicialResponse(s, t.Column(col), options);
    } catch (const FitError& e) {
      throw FitError(in.label + ": column '" + col + "': " + e.what());
    }
    Json run;
    run["input"] = in.label;
    run["column"] = col;
    run["s_source"] = s_source;
    run["s_min"] = options.s_min;
    run["s_max"] = options.s_max;
    run["CL_inf"] = EstimateJson(f.cl_inf, "1");
    run["A1"] = EstimateJson(f.a1, "1");
    run["b1"] = EstimateJson(f.b1, "1/semichord");
    run["A2"] = EstimateJson(f.a2, "1");
    run["b2"] = EstimateJson(f.b2, "1/semichord");
    run["phi_at_s0"] = f.Phi(0.0);
    run["fit"] = FitQualityJson(f.least_squares);
    runs.push_back(std::move(run));
    // One header for all runs: the lift column is named in the JSON (CL or CL_wind).
    if (r == 0) csv << "run,s,CL,CL_fit,CL_over_CL_inf,CL_over_CL_inf_fit\n";
    for (std::size_t i = 0; i < f.s.size(); ++i) {
      char buffer[160];
      std::snprintf(buffer, sizeof(buffer), "%d,%.10g,%.10g,%.10g,%.10g,%.10g\n", static_cast<int>(r), f.s[i],
                    f.cl[i], f.fitted[i], f.cl[i] / f.cl_inf.value, f.fitted[i] / f.cl_inf.value);
      csv << buffer;
    }
    out << in.label << ": CL_inf = " << Plus(f.cl_inf) << ", A1 = " << Plus(f.a1) << ", b1 = " << Plus(f.b1)
        << ", A2 = " << Plus(f.a2) << ", b2 = " << Plus(f.b2) << '\n';
  }
}

// The axes and sign of rate-slope's moment column (output_schema.h's definitions).
std::string RateSlopeAxes(const std::string& column) {
  if (column == schema::kClRoll.name) return "rolling moment Cl_roll = -M_x / (q S b) about the reference point, body x axis";
  if (column == schema::kCnYaw.name) return "yawing moment Cn_yaw = -M_z / (q S b) about the reference point, body z axis";
  return "history column " + column;
}

std::string RateSlopeSign(const std::string& column) {
  if (column == schema::kClRoll.name) return "Cl_roll right wing down positive";
  if (column == schema::kCnYaw.name) return "Cn_yaw nose right positive";
  return "as the history column " + column;
}

void RunRateSlope(const FitCommandOptions& o, const std::vector<RunInput>& inputs, Json& j,
                  std::ostream& csv, std::ostream& out) {
  const std::string col = o.columns.empty() ? schema::kClRoll.name : o.columns.front();
  std::vector<double> rate, moment;
  std::vector<std::string> rate_source, labels;
  std::size_t run_inputs = 0;
  for (const RunInput& in : inputs) {
    if (!in.sweep()) {
      ++run_inputs;
      continue;
    }
    if (!o.rates_deg_s.empty()) {
      throw FitError(in.label + ": a sweep gives its own rates (its varied column); --rates is for run "
                     "directories");
    }
    const std::string x = SweepAbscissa(in, o.rate_column, "--rate-column");
    for (std::size_t r = 0; r < in.points.size(); ++r) {
      labels.push_back(in.points[r]);
      rate.push_back(in.table.Column(x)[r]);
      moment.push_back(in.table.Column(col)[r]);
      rate_source.push_back("sweep column " + x);
    }
  }
  if (!o.rates_deg_s.empty() && o.rates_deg_s.size() != run_inputs) {
    throw FitError("--rates gives " + std::to_string(o.rates_deg_s.size()) + " rates for " +
                   std::to_string(run_inputs) + " inputs");
  }
  const std::string rate_column = o.rate_column.empty() ? schema::kPhiRate.name : o.rate_column;
  std::size_t k = 0;  // index among the run directories, for --rates
  for (const RunInput& in : inputs) {
    if (in.sweep()) continue;
    labels.push_back(in.label);
    moment.push_back(TailMean(in.table, col, o.tail_rows));
    const auto coning = CaseValue(in, &RunCaseValues::coning_deg_s);
    if (!o.rates_deg_s.empty()) {
      rate.push_back(o.rates_deg_s[k]);
      rate_source.push_back("--rates");
    } else if (coning) {
      rate.push_back(*coning);
      rate_source.push_back("case coning rate");
    } else {
      rate.push_back(TailMean(in.table, rate_column, o.tail_rows));
      rate_source.push_back("history column " + rate_column);
    }
    ++k;
  }
  const LineFit f = FitLine(rate, moment);
  j["form"] = col + " = intercept + slope * rate";
  j["column"] = col;
  j["sign_convention"] = "as the history: roll right-wing-down positive, rates in deg/s";
  Json& runs = j["runs"] = Json::array();
  for (std::size_t i = 0; i < labels.size(); ++i) {
    Json run;
    run["input"] = labels[i];
    run["rate_deg_s"] = rate[i];
    run["rate_source"] = rate_source[i];
    run[col] = moment[i];
    runs.push_back(std::move(run));
  }
  j["intercept"] = EstimateJson(f.intercept, "1");
  j["slope_per_deg_s"] = EstimateJson(f.slope, "1/(deg/s)");
  j["slope_per_rad_s"] = EstimateJson(f.slope.Scaled(kDeg), "1/(rad/s)");
  // Non-dimensional rate Omega b / (2V) (rad), from the first input's speed and span.
  const auto speed = o.speed ? o.speed : CaseValue(inputs.front(), &RunCaseValues::speed);
  const auto span = o.span ? o.span : CaseValue(inputs.front(), &RunCaseValues::span);
  // The rate's axis, from the first input's case: a coning about the wind turns about the flight
  // path; otherwise (a coning about body x, the history's dphi/dt, --rates) about the body x axis.
  // Both point aft, so a positive rate lifts the right wing.
  const bool about_wind = inputs.front().run_case && inputs.front().run_case->coning_about_wind;
  j["rate_axis"] = about_wind ? "wind" : "body_x";
  j["rate_axis_definition"] =
      about_wind ? "Omega about the flight path (coning.about: wind): the wind vector points aft, so a positive "
                   "rate lifts the right wing"
                 : "Omega about the body x axis, which points aft (coning.about: body_x, or dphi/dt): a positive "
                   "rate lifts the right wing";
  if (speed && span) {
    const Estimate per_rate = f.slope.Scaled(kDeg * 2.0 * *speed / *span);
    j["slope_per_nondimensional_rate"] = EstimateJson(per_rate, "1/rad, rate normalised as Omega b / (2V)");
    j["speed_m_s"] = *speed;
    j["span_m"] = *span;
    Json d = AngleDerivativeJson(
        col + kRateSlopeDerivativeSuffix,
        "d" + col + "/d(Omega b/(2V)), Omega about " + std::string(about_wind ? "the flight path" : "the body x axis"),
        RateSlopeAxes(col),
        RateSlopeSign(col) + "; Omega right wing up positive (about the aft " +
            (about_wind ? "wind" : "body x") + " axis)",
        per_rate, nullptr);
    d["method"] = "straight line through each input's (rate, " + col + ") (FitLine), the slope per deg/s times "
                  "(180/pi) 2V/b; sigma from the residual scatter";
    j["derivatives"] = Json::array({std::move(d)});
  }
  j["fit"] = FitQualityJson(f.least_squares);
  WritePointsCsv(csv, "rate_deg_s", col, f.x, f.y, f.fitted);
  out << col << " slope = " << Plus(f.slope, " per deg/s") << " = " << Plus(f.slope.Scaled(kDeg), " per rad/s")
      << '\n';
}

void WriteFileAtomically(const fs::path& path, const std::string& text) {
  const fs::path temporary = path.string() + ".tmp";
  {
    std::ofstream file(temporary);
    file << text;
    file.close();
    if (!file) throw FitError(temporary.string() + ": cannot write");
  }
  std::error_code ec;
  fs::rename(temporary, path, ec);
  if (ec) throw FitError(path.string() + ": cannot rename the report into place: " + ec.message());
}

// The exports' reference values: the command line's, else the first input's case file.
ExportReference ExportReferenceOf(const FitCommandOptions& o, const RunInput& first) {
  ExportReference r;
  r.speed = o.speed ? o.speed : CaseValue(first, &RunCaseValues::speed);
  r.chord = o.chord ? o.chord : CaseValue(first, &RunCaseValues::chord);
  r.span = o.span ? o.span : CaseValue(first, &RunCaseValues::span);
  r.area = o.area ? o.area : CaseValue(first, &RunCaseValues::area);
  if (first.run_case) r.point = first.run_case->point;
  r.two_d = first.run_case ? first.run_case->two_d : IsTwoD(first.table);
  return r;
}

}  // namespace

const std::vector<std::string>& FitCommandOptions::Kinds() {
  static const std::vector<std::string> kinds = {"pitch-damping", "heave", "lift-curve", "indicial",
                                                 "rate-slope"};
  return kinds;
}

int RunFitCommand(const FitCommandOptions& o, std::ostream& out, std::ostream& err) {
  try {
    const auto& kinds = FitCommandOptions::Kinds();
    if (std::find(kinds.begin(), kinds.end(), o.kind) == kinds.end()) {
      throw FitError("unknown fit kind '" + o.kind + "' (pitch-damping, heave, lift-curve, indicial, rate-slope)");
    }
    if (o.inputs.empty()) throw FitError("no inputs: give run directories or history.csv files");
    if (o.harmonics < 1) throw FitError("--harmonics must be at least 1");
    if (o.tail_rows < 1) throw FitError("--tail-rows must be at least 1");
    if (o.model != "linear" && o.model != "polhamus") {
      throw FitError("--model must be linear or polhamus, not '" + o.model + "'");
    }
    if ((o.kp || !o.kp_from.empty()) && (o.kind != "lift-curve" || o.model != "polhamus")) {
      throw FitError(std::string(o.kp ? "--kp" : "--kp-from") +
                     " holds Polhamus' Kp: it needs lift-curve --model polhamus");
    }
    if (o.kp && !o.kp_from.empty()) throw FitError("--kp and --kp-from: give one");
    for (const auto* v : {&o.speed, &o.chord, &o.span, &o.omega, &o.reduced_frequency, &o.amplitude_m}) {
      if (*v && !(**v > 0.0)) throw FitError("speed, chord, span, omega, reduced frequency and amplitude must be positive");
    }
    if (o.area && !(*o.area > 0.0)) throw FitError("--area must be positive");
    std::vector<ExportFormat> exports;
    for (const std::string& name : o.exports) {
      const ExportFormat format = ParseExportFormat(name);
      if (std::find(exports.begin(), exports.end(), format) == exports.end()) exports.push_back(format);
    }
    if (!exports.empty() && !KindHasDerivatives(o.kind, o.model)) {
      throw FitError("--export " + std::string(ExportFormatName(exports.front())) + ": " +
                     (o.kind == "indicial" ? "an " : "a ") + o.kind +
                     (o.kind == "lift-curve" ? " --model " + o.model : std::string()) +
                     " fit has no derivatives to export (pitch-damping, rate-slope and lift-curve --model linear "
                     "have)");
    }
    if (o.amplitude_deg && !(*o.amplitude_deg > 0.0)) throw FitError("--amplitude-deg must be positive");

    std::vector<RunInput> inputs;
    for (const auto& path : o.inputs) {
      RunInput in = ReadInput(path, o.where);
      if (in.sweep() && o.kind != "lift-curve" && o.kind != "rate-slope") {
        for (const std::string& point : in.points) inputs.push_back(ReadInput(point));  // per run
      } else {
        inputs.push_back(std::move(in));
      }
    }

    std::ostringstream csv;
    Json j;
    j["kind"] = o.kind;
    j["report_version"] = kReportVersion;
    if (o.kind == "pitch-damping") RunPitchDamping(o, inputs, j, csv, out);
    if (o.kind == "heave") RunHeave(o, inputs, j, csv, out);
    if (o.kind == "lift-curve") RunLiftCurve(o, inputs, j, csv, out);
    if (o.kind == "indicial") RunIndicial(o, inputs, j, csv, out);
    if (o.kind == "rate-slope") RunRateSlope(o, inputs, j, csv, out);

    fs::path dir = o.out_dir;
    if (dir.empty()) {
      const fs::path first(o.inputs.front());
      dir = fs::is_directory(first) ? first : first.parent_path();
      if (dir.empty()) dir = ".";
    }
    // Every export is made before anything is written, so that a refusal leaves nothing behind.
    std::vector<std::pair<fs::path, std::string>> exported;
    if (!exports.empty()) {
      const ExportReference reference = ExportReferenceOf(o, inputs.front());
      for (const ExportFormat format : exports) {
        exported.emplace_back(dir / ExportFileName(o.kind, format), ExportText(format, j, reference));
      }
    }
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw FitError(dir.string() + ": cannot create the output directory: " + ec.message());
    const fs::path json_path = dir / ("fit_" + o.kind + ".json");
    const fs::path csv_path = dir / ("fit_" + o.kind + ".csv");
    WriteFileAtomically(json_path, JsonText(j));
    WriteFileAtomically(csv_path, csv.str());
    for (const auto& [path, text] : exported) WriteFileAtomically(path, text);
    out << "wrote " << json_path.string() << " and " << csv_path.string();
    for (const auto& e : exported) out << ", " << e.first.string();
    out << '\n';
    return 0;
  } catch (const FitError& e) {
    err << "upanel fit " << o.kind << ": " << e.what() << '\n';
    return 1;
  } catch (const std::exception& e) {  // file system or allocation failures: still no number
    err << "upanel fit " << o.kind << ": " << e.what() << '\n';
    return 1;
  }
}

}  // namespace upanel::fit

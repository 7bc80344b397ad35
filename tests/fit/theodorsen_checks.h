// Physics checks against Theodorsen's 2-D flat-plate theory that take a run on disk, so the same
// check serves the fixture made from the formula (tests/data/fit/theodorsen_*) and, once the 2-D
// solver lands, a real solver run (its output directory or its history.csv).
#pragma once

#include <filesystem>
#include <string>

#include "fit/history_table.h"
#include "fit/oscillation_derivatives.h"
#include "fit/oscillation_fit.h"
#include "fit/run_case_values.h"
#include "fit_test_support.h"

namespace upanel::fit::testing {

struct PitchRunCheck {
  double reduced_frequency = 0.0;
  int cycles_skipped = 0, cycles_used = 0;
  RateDerivatives cm, cl;  // per rad
};

// `run` is a run directory (history.csv + case.yaml) or a history.csv with a case.yaml beside it.
// Omega, V and c come from the case; alpha1 and the phase from the history's alpha_deg column.
// cycles_skip < 0 detects the start-up transient.
inline PitchRunCheck CheckPitchRun(const std::string& run, int cycles_skip = -1, int harmonics = 1) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::is_directory(run) ? fs::path(run) : fs::path(run).parent_path();
  const HistoryTable t = HistoryTable::Read(fs::is_directory(run) ? (dir / "history.csv").string() : run);
  const RunCaseValues c = RunCaseValues::Read((dir / "case.yaml").string());
  const double omega = c.pitch.omega.value();
  PitchRunCheck check;
  check.reduced_frequency = omega * c.chord.value() / (2.0 * c.speed.value());
  std::vector<double> alpha = t.Column("alpha_deg");
  for (double& a : alpha) a *= kRad;
  const HarmonicMotion motion = FitHarmonicMotion(t.Column("time_s"), alpha, omega, "alpha_deg");
  OscillationOptions o;
  o.omega = omega;
  o.phase = motion.phase;
  o.harmonics = harmonics;
  o.cycles_skip = cycles_skip;
  const std::string cm_column = t.Has("Cm") ? "Cm" : "Cm_pitch";
  const std::string cl_column = t.Has("CL") ? "CL" : "CL_wind";
  if (o.cycles_skip < 0) {
    o.cycles_skip = std::max(FindCycleWindow(t.Column("time_s"), t.Column(cm_column), o).cycles_skipped,
                             FindCycleWindow(t.Column("time_s"), t.Column(cl_column), o).cycles_skipped);
  }
  const OscillationFit cm = FitOscillation(t.Column("time_s"), t.Column(cm_column), o);
  const OscillationFit cl = FitOscillation(t.Column("time_s"), t.Column(cl_column), o);
  check.cycles_skipped = cm.window.cycles_skipped;
  check.cycles_used = cm.window.cycles_used;
  check.cm = ComputeRateDerivatives(cm, motion.amplitude, check.reduced_frequency);
  check.cl = ComputeRateDerivatives(cl, motion.amplitude, check.reduced_frequency);
  return check;
}

// Theodorsen, pitch about c/4 (a = -1/2), per unit pitch amplitude, CL = L / (0.5 rho U^2 c):
// CL / alpha_hat = 2 pi C(k) (1 + i k) + i pi k - pi k^2 / 2, with C(k) = F + i G.
// Returns {in-phase, quadrature} parts.
inline std::pair<double, double> TheodorsenPitchLift(double k, double F, double G) {
  return {2 * kPi * (F - G * k) - kPi * k * k / 2, 2 * kPi * (G + F * k) + kPi * k};
}

}  // namespace upanel::fit::testing

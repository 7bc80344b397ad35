// RunFitCommand: the work behind `upanel fit KIND INPUTS... [options]`, kept in the library (no
// CLI11) so it can be tested and reused; tools/cli/fit_command.cc only maps flags onto
// FitCommandOptions.
//
// KIND and what it fits (per input unless said otherwise):
//   pitch-damping  Cm and CL (or --column ...) against the pitch motion: Cm_alpha and the damping
//                  Cm_q + Cm_alpha_dot = dCm/d(alpha_dot c / (2V)) (paper Eq. 22), per rad and per
//                  deg, from the Ceres harmonic fit and by direct integration (OscillationFit,
//                  RateDerivatives). Needs omega (or k), V, c and the pitch amplitude and phase.
//   heave          lift amplitude and phase against the heave displacement (HeaveResponse).
//   lift-curve     CL against alpha: one input = every row of a slow ramp; several inputs = each
//                  run's final value (mean of the last --tail-rows rows). --model linear (CL_alpha,
//                  alpha0) or polhamus (Kp, Kv; --kp holds Kp and fits Kv alone), over [--alpha-min, --alpha-max].
//   indicial       CL(s) = CL_inf (1 - A1 e^(-b1 s) - A2 e^(-b2 s)), s = 2 V t / c.
//   rate-slope     across inputs: a moment (default Cl_roll) against a rate (--rates, else the
//                  case's coning rate, else the mean of --rate-column), slope per deg/s, per rad/s
//                  and, with V and the span, per (Omega b / (2V)).
// An INPUT is a run directory (history.csv + case.yaml), a bare CSV file, or a sweep directory
// (`upanel sweep`'s sweep.csv; solver/case_io/sweep_table.h). lift-curve and rate-slope read a
// sweep's table directly: each completed point's final value against the varied column (the
// sweep's one varied key, else the column --alpha-column / --rate-column names), the case values
// from the first completed point's case.yaml; the other kinds fit each completed point's run
// folder. `--where KEY=VALUE` keeps a sweep's points whose KEY column reads VALUE (one fit per
// value of another varied key). Command-line values override the case file's, and for a motion's amplitude and phase
// the history's own motion column comes between the two.
//
// Output: OUT/fit_KIND.json (every number with its sigma, units, axes and sign convention, the fit
// quality, the window) and OUT/fit_KIND.csv (the data used and the fitted curve), written under a
// temporary name and renamed, and only when every input was fitted; a short summary on `out`.
// `--export jsbsim|avl|csv` (exports) adds the report's derivatives for flight-dynamics tools,
// OUT/fit_KIND.jsbsim.xml, OUT/fit_KIND.st and OUT/fit_KIND.derivatives.csv (formats and
// conventions in fit/derivative_export.h), made before anything is written and written the same
// way; the reference values are the command line's, else the first input's case file (a 2-D
// run's area and span default to a strip of unit span). A kind without derivatives (heave,
// indicial, lift-curve --model polhamus) refuses any export before fitting.
// Any FitError: the message on `err` and return 1; nothing is written.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "solver/case_io/output_schema.h"

namespace upanel::fit {

struct FitCommandOptions {
  std::string kind;                  // pitch-damping | heave | lift-curve | indicial | rate-slope
  std::vector<std::string> inputs;   // run directories or CSV files
  std::vector<std::string> columns;  // coefficient columns; empty: the kind's default
  std::string motion_column;         // pitch / heave motion; empty: alpha_deg or theta_deg, heave_m or z0_m
  // Empty: alpha_deg / phi_rate_deg_s of a history; a sweep's varied column.
  std::string alpha_column;
  std::string rate_column;
  std::string s_column;              // indicial; empty: 2 * Vt_over_c, else 2 V time_s / c
  int cycles_skip = -1;              // < 0: detect the start-up transient
  int harmonics = 1;
  bool fit_omega = false;
  std::optional<double> speed, chord, span;        // [m/s], [m], [m]
  std::optional<double> area;                      // [m^2], reference area of the exports
  std::optional<double> omega, reduced_frequency;  // [rad/s], k = omega c / (2V)
  std::optional<double> amplitude_deg;             // pitch amplitude
  std::optional<double> amplitude_m;               // heave amplitude
  std::optional<double> phase_deg;                 // motion phase: motion = A sin(omega t + phase)
  std::vector<double> rates_deg_s;                 // rate-slope: one per input
  std::string model = "linear";                    // lift-curve: linear | polhamus
  std::optional<double> kp;                        // lift-curve polhamus: Kp held, Kv fitted alone
  // lift-curve polhamus: Kp held at CL / (sin a cos^2 a) of this attached-flow run or sweep, at its
  // smallest nonzero incidence (the potential constant, as Polhamus took it).
  std::string kp_from;
  std::optional<double> alpha_min_deg, alpha_max_deg;
  std::optional<double> s_min, s_max;
  int tail_rows = 1;
  std::string out_dir;               // empty: the first input's directory
  // Sweep inputs: only the points whose KEY cell reads VALUE ("KEY=VALUE", each must hold).
  std::vector<std::string> where;
  // Derivative exports: jsbsim | avl | csv, each at most once (a repeat is ignored).
  std::vector<std::string> exports;

  static const std::vector<std::string>& Kinds();
};

// Returns 0 on success, 1 after printing a FitError (or a file-system error) to `err`.
int RunFitCommand(const FitCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace upanel::fit

// RunCaseValues: the few numbers of a run's case.yaml that the fits need to normalise derivatives
// (flight speed, reference chord and span, the oscillation's frequency, amplitude and phase).
//
// It reads the case file upanel writes beside history.csv (the resolved case, the same schema as
// the gallery's case files): mode, motion.speed, motion.pitch / motion.heave {amplitude_deg or
// amplitude, mean_deg, phase_deg, reduced_frequency or omega}, motion.coning_rate_deg_s,
// reference.{speed, chord, span, point_x}, and the chord from geometry.chord (2-D) or the first
// wing's root_chord / first section chord (3-D) when reference.chord is absent or zero. It is
// deliberately lenient: keys it does not need are ignored (the solver's case reader is the
// validator), and every value is optional — the command reports which one is missing and which
// option gives it. A reduced frequency is turned into omega = 2 k V / c with the reference chord,
// as the solver does.
#pragma once

#include <optional>
#include <string>

namespace upanel::fit {

struct RunCaseValues {
  struct Oscillation {
    bool present = false;
    std::optional<double> amplitude;          // pitch [deg], heave [m]
    std::optional<double> mean_deg;           // pitch only
    std::optional<double> phase_deg;
    std::optional<double> omega;              // [rad/s], given or from the reduced frequency
    std::optional<double> reduced_frequency;  // k = omega c / (2 V), given or from omega
  };

  std::string path;
  bool two_d = false;
  std::optional<double> speed;    // reference speed, else motion.speed [m/s]
  std::optional<double> chord;    // reference chord [m]
  std::optional<double> span;     // reference span [m]
  std::optional<double> point_x;  // 2-D moment reference [chords from the LE]
  Oscillation pitch, heave;
  std::optional<double> coning_rate_deg_s;

  // Throws FitError when the file cannot be read or is not YAML (file:line:column in the message).
  static RunCaseValues Read(const std::string& path);
  static RunCaseValues Parse(const std::string& text, const std::string& path);
};

}  // namespace upanel::fit

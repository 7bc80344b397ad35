// Unsteady 2-D validation: the paper's "classical two-dimensional case" (impulsive start, Fig. 3)
// against Wagner's function, its late-time limit against the steady solution, and harmonic heave
// and pitch about c/4 against Theodorsen.
//
// All runs use a thin section, NACA 0002 (cosine spacing), and the frozen wake (vortices stay
// where they are shed), which is the wake of the linear theories compared with; rollup is not the
// point here and has its own solver tests.
//
// Thickness. The panel airfoil is not a flat plate: the steady lift slope of NACA 0002 is 1.6 %
// above 2 pi here, and the normalised indicial lift CL(s)/CL(inf) of thicker sections lags
// Wagner's: measured with this code (400-960 panels, V dt = c/40), at s = 1 it is 0.5 % low for
// NACA 0002, 3.2 % low for NACA 0006 and 7.6 % low for NACA 0012, falling roughly linearly with
// thickness and converging to Wagner's function for thin sections (NACA 0001: +0.5 % at 960
// panels). The Theodorsen amplitudes below carry the lift-slope excess (measured +1.3-1.5 %).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "solver/two_d/harmonic_fit.h"
#include "solver/two_d/simulation_2d.h"

namespace upanel::two_d {
namespace {

constexpr double kDeg = kPi / 180.0;

// A reference CSV from tests/data: '#' lines are its source header, then a row of column names.
std::map<std::string, std::vector<double>> ReadTable(const std::string& name) {
  const std::string path = std::string(UPANEL_TEST_DATA_DIR) + "/" + name;
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::vector<std::string> columns;
  std::map<std::string, std::vector<double>> table;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string cell;
    if (columns.empty()) {
      while (std::getline(ss, cell, ',')) columns.push_back(cell);
      continue;
    }
    for (size_t c = 0; c < columns.size() && std::getline(ss, cell, ','); ++c) {
      table[columns[c]].push_back(std::stod(cell));
    }
  }
  return table;
}

// The row of `table` whose `key` column equals `value`.
std::map<std::string, double> Row(const std::map<std::string, std::vector<double>>& table,
                                  const std::string& key, double value) {
  const std::vector<double>& keys = table.at(key);
  for (size_t i = 0; i < keys.size(); ++i) {
    if (std::abs(keys[i] - value) < 1e-12) {
      std::map<std::string, double> row;
      for (const auto& [name, column] : table) row[name] = column[i];
      return row;
    }
  }
  throw std::runtime_error("no row with " + key + " = " + std::to_string(value));
}

double WrapDegrees(double d) {
  while (d > 180.0) d -= 360.0;
  while (d <= -180.0) d += 360.0;
  return d;
}

const Airfoil& ThinSection(int per_side) {
  static const Airfoil a200 = Airfoil::Naca4("0002", 200);
  static const Airfoil a100 = Airfoil::Naca4("0002", 100);
  return per_side == 200 ? a200 : a100;
}

TEST(TwoDWagner, ImpulsiveStartFollowsWagnersFunction) {
  // NACA 0002, 400 panels, V dt = c/40 (s = 2Vt/c advances 0.05 per step), alpha = 2 deg.
  const Airfoil& section = ThinSection(200);
  const double alpha = 2 * kDeg;
  Simulation2DOptions o;
  o.time_step = 0.025;
  o.rollup = false;
  const double cl_inf = Simulation2D::SolveSteady(section, alpha, o).cl;
  Motion2DOptions m;
  m.alpha0 = alpha;
  Simulation2D sim(section, m, o);
  const auto wagner = ReadTable("wagner_function.csv");
  const std::vector<double>& s_ref = wagner.at("s");
  const std::vector<double>& phi = wagner.at("phi_exact");
  double worst = 0.0, worst_s = 0.0;
  size_t next = 0;
  while (next < s_ref.size() && s_ref[next] < 1.0) ++next;
  for (int n = 1; n <= 400; ++n) {
    const Step2DResult r = sim.Step();
    const double s = 2.0 * r.time;  // V = c = 1
    if (next < s_ref.size() && std::abs(s - s_ref[next]) < 1e-9) {
      const double deviation = r.cl / cl_inf / phi[next] - 1.0;
      EXPECT_LT(std::abs(deviation), 0.02) << "s = " << s << ": CL/CL_inf " << r.cl / cl_inf
                                           << " vs phi " << phi[next];
      if (std::abs(deviation) > std::abs(worst)) {
        worst = deviation;
        worst_s = s;
      }
      ++next;
    }
  }
  EXPECT_GE(s_ref[next - 1], 20.0);  // compared over 1 <= s <= 20
  // Pinned: the largest deviation of this discretisation (measured +0.47 % at s = 1).
  EXPECT_NEAR(worst, 0.0047, 0.001);
  std::printf("Wagner (NACA 0002, 400 panels, V dt = c/40): max |CL/CL_inf/phi - 1| over "
              "1 <= s <= 20 = %.3f %% at s = %.0f\n", 100 * worst, worst_s);
}

TEST(TwoDWagner, LateTimeLiftOfTheImpulsiveStartIsTheSteadyLift) {
  // NACA 0002, 200 panels, V dt = c/5, to s = 400 (200 chords travelled).
  const Airfoil& section = ThinSection(100);
  const double alpha = 2 * kDeg;
  Simulation2DOptions o;
  o.time_step = 0.2;
  o.rollup = false;
  o.steps = 1000;
  const double cl_steady = Simulation2D::SolveSteady(section, alpha, o).cl;
  Motion2DOptions m;
  m.alpha0 = alpha;
  Simulation2D sim(section, m, o);
  std::vector<Step2DResult> history;
  ASSERT_EQ(sim.Run(&history).termination, Simulation2DSummary::Termination::kCompleted);
  const double ratio_100 = history[249].cl / cl_steady;  // s = 100
  const double ratio_end = history.back().cl / cl_steady;  // s = 400
  EXPECT_NEAR(2.0 * history.back().time, 400.0, 1e-9);
  EXPECT_NEAR(ratio_end, 1.0, 0.005);
  // Wagner's tail, 1 - phi(s) ~ 1.1/s, is still 0.27 % at s = 400; at s = 100 the ratio is
  // phi(100) = 0.98906 (measured 0.98900, 0.9974 at s = 400).
  EXPECT_NEAR(ratio_100, 0.989059, 0.002);
  EXPECT_NEAR(ratio_end, 0.9974, 0.0005);
  std::printf("Late time: CL/CL_steady = %.5f at s = 100 (phi = 0.98906), %.5f at s = 400\n",
              ratio_100, ratio_end);
}

struct Harmonic {
  double cl_amplitude = 0.0, cl_phase_deg = 0.0;  // phase relative to the motion's sine
  double cm_amplitude = 0.0, cm_phase_deg = 0.0;
};

// Runs `cycles` cycles of heave (amplitude h/c) or pitch about c/4 (amplitude in rad) at reduced
// frequency k = omega c / (2 V) and fits the last `fit_cycles` cycles (V = c = 1).
Harmonic RunHarmonic(bool heave, double amplitude, double k, double steps_per_chord, int cycles,
                     int fit_cycles) {
  const double omega = 2.0 * k;
  const double period = 2.0 * kPi / omega;
  const int steps_per_cycle = static_cast<int>(std::lround(period * steps_per_chord));
  Motion2DOptions m;
  double motion_phase = 0.0;
  if (heave) {
    // z = h sin(omega t + pi/2): starts at rest at the top, no impulsive heave velocity.
    motion_phase = 0.5 * kPi;
    m.heave_amplitude = amplitude;
    m.heave_omega = omega;
    m.heave_phase = motion_phase;
  } else {
    m.pitch_amplitude = amplitude;
    m.pitch_omega = omega;
    m.pivot_x = 0.25;
  }
  Simulation2DOptions o;
  o.time_step = period / steps_per_cycle;
  o.rollup = false;
  o.steps = steps_per_cycle * cycles;
  Simulation2D sim(ThinSection(200), m, o);
  std::vector<Step2DResult> history;
  EXPECT_EQ(sim.Run(&history).termination, Simulation2DSummary::Termination::kCompleted);
  std::vector<double> t, cl, cm;
  for (size_t i = history.size() - static_cast<size_t>(steps_per_cycle * fit_cycles);
       i < history.size(); ++i) {
    t.push_back(history[i].time);
    cl.push_back(history[i].cl);
    cm.push_back(history[i].cm);
  }
  const HarmonicFit fl = FitHarmonic(t, cl, omega), fm = FitHarmonic(t, cm, omega);
  Harmonic h;
  h.cl_amplitude = fl.amplitude / amplitude;
  h.cl_phase_deg = WrapDegrees((fl.phase - motion_phase) / kDeg);
  h.cm_amplitude = fm.amplitude / amplitude;
  h.cm_phase_deg = WrapDegrees((fm.phase - motion_phase) / kDeg);
  return h;
}

// Cycles and steps: k = 0.5 (6.3 chords per cycle): V dt = c/20, 6 cycles, fit the last 2;
// k = 0.1 (31 chords per cycle): V dt = c/5, 3 cycles, fit the last one. The fit carries a
// linear trend that takes up what is left of the start-up transient.
void ExpectTheodorsenHeave(double k, double steps_per_chord, int cycles, int fit_cycles) {
  const auto table = ReadTable("theodorsen_function_and_heave_lift.csv");
  const auto ref = Row(table, "k", k);
  const double h = 0.02;  // h/c; h/b = 0.04
  const Harmonic r = RunHarmonic(true, h, k, steps_per_chord, cycles, fit_cycles);
  const double amplitude = r.cl_amplitude * 0.5;  // |CL| / (h/b)
  // The table's h is positive down and phases are relative to it; ours is up: 180 deg apart.
  const double ref_phase = WrapDegrees(ref.at("CL_phase_vs_h_deg") - 180.0);
  EXPECT_NEAR(amplitude / ref.at("CLamp_per_h0_over_b"), 1.0, 0.03);
  EXPECT_NEAR(WrapDegrees(r.cl_phase_deg - ref_phase), 0.0, 3.0);
  std::printf("Heave k = %.1f: |CL|/(h/b) = %.4f (Theodorsen %.4f, %+.2f %%), phase vs z_up %.2f "
              "deg (Theodorsen %.2f)\n",
              k, amplitude, ref.at("CLamp_per_h0_over_b"),
              100 * (amplitude / ref.at("CLamp_per_h0_over_b") - 1), r.cl_phase_deg, ref_phase);
}

void ExpectTheodorsenPitch(double k, double steps_per_chord, int cycles, int fit_cycles) {
  const auto table = ReadTable("theodorsen_pitch_quarter_chord.csv");
  const auto ref = Row(table, "k", k);
  const Harmonic r = RunHarmonic(false, 1.0 * kDeg, k, steps_per_chord, cycles, fit_cycles);
  EXPECT_NEAR(r.cl_amplitude / ref.at("CL_amp_per_rad"), 1.0, 0.03);
  EXPECT_NEAR(WrapDegrees(r.cl_phase_deg - ref.at("CL_phase_deg")), 0.0, 3.0);
  // Cm about c/4 is small (its circulatory part vanishes there for a flat plate) and shifted by
  // the thickness's aerodynamic-centre offset; checked to our own, looser, 5 % and 3 deg.
  EXPECT_NEAR(r.cm_amplitude / ref.at("Cm_amp_per_rad"), 1.0, 0.05);
  EXPECT_NEAR(WrapDegrees(r.cm_phase_deg - ref.at("Cm_phase_deg")), 0.0, 3.0);
  std::printf("Pitch k = %.1f: |CL|/a = %.4f (Theodorsen %.4f, %+.2f %%), phase %.2f deg (%.2f); "
              "|Cm|/a = %.4f (%.4f), phase %.2f deg (%.2f)\n",
              k, r.cl_amplitude, ref.at("CL_amp_per_rad"),
              100 * (r.cl_amplitude / ref.at("CL_amp_per_rad") - 1), r.cl_phase_deg,
              ref.at("CL_phase_deg"), r.cm_amplitude, ref.at("Cm_amp_per_rad"), r.cm_phase_deg,
              ref.at("Cm_phase_deg"));
}

TEST(TwoDTheodorsen, HeaveAtReducedFrequencyOneTenth) { ExpectTheodorsenHeave(0.1, 5.0, 3, 1); }
TEST(TwoDTheodorsen, HeaveAtReducedFrequencyOneHalf) { ExpectTheodorsenHeave(0.5, 20.0, 6, 2); }
TEST(TwoDTheodorsen, PitchAboutQuarterChordAtReducedFrequencyOneTenth) {
  ExpectTheodorsenPitch(0.1, 5.0, 3, 1);
}
TEST(TwoDTheodorsen, PitchAboutQuarterChordAtReducedFrequencyOneHalf) {
  ExpectTheodorsenPitch(0.5, 20.0, 6, 2);
}

}  // namespace
}  // namespace upanel::two_d

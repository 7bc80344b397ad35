// Test utilities for the fit suite: reference files, synthetic histories with seeded noise, and a
// scratch directory. Header-only; every test file of tests/fit includes it instead of repeating
// its own generators.
#pragma once

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fit/fit_error.h"
#include "fit/history_table.h"

namespace upanel::fit::testing {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kRad = kPi / 180.0;

// EXPECT_TRUE(Contains(message, "part")): prints the whole message when the part is missing.
inline ::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << part << "' is not in: " << text;
}

// The FitError message `f` throws, or "(no error)".
template <typename F>
std::string FitErrorOf(F&& f) {
  try {
    f();
  } catch (const FitError& e) {
    return e.what();
  }
  return "(no error)";
}

// tests/data/fit/NAME
inline std::string FitData(const std::string& name) {
  return std::string(UPANEL_TEST_DATA_DIR) + "/fit/" + name;
}

// The row of a reference table whose `key` column equals `value` (to 1e-9).
inline std::size_t RowWhere(const HistoryTable& table, const std::string& key, double value) {
  const auto& column = table.Column(key);
  for (std::size_t i = 0; i < column.size(); ++i) {
    if (std::abs(column[i] - value) < 1e-9) return i;
  }
  ADD_FAILURE() << table.source() << ": no row with " << key << " = " << value;
  return 0;
}

// Equally spaced sample times 0, dt, ..., covering `cycles` periods of omega with
// `per_cycle` samples each (plus the closing sample).
inline std::vector<double> SampleTimes(double omega, double cycles, int per_cycle) {
  const double dt = 2.0 * kPi / omega / per_cycle;
  const int n = static_cast<int>(std::floor(cycles * per_cycle + 1e-9)) + 1;
  std::vector<double> t(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) t[static_cast<std::size_t>(i)] = i * dt;
  return t;
}

// mean + a sin(omega t + phase) + b cos(omega t + phase) at each t.
inline std::vector<double> Sinusoid(const std::vector<double>& t, double omega, double mean, double a,
                                    double b, double phase = 0.0) {
  std::vector<double> y(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double theta = omega * t[i] + phase;
    y[i] = mean + a * std::sin(theta) + b * std::cos(theta);
  }
  return y;
}

// y plus white Gaussian noise of standard deviation sigma, reproducible per seed.
inline std::vector<double> WithNoise(std::vector<double> y, double sigma, unsigned seed) {
  std::mt19937 generator(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  for (double& v : y) v += noise(generator);
  return y;
}

// A 2-D-layout history (the columns upanel's 2-D runs write) from time, alpha [deg], heave [m],
// CL and Cm; the other columns are zero.
inline HistoryTable TwoDHistory(const std::vector<double>& t, const std::vector<double>& alpha_deg,
                                const std::vector<double>& heave_m, const std::vector<double>& cl,
                                const std::vector<double>& cm, double speed = 1.0, double chord = 1.0) {
  std::vector<double> step(t.size()), vt(t.size()), zero(t.size(), 0.0);
  for (std::size_t i = 0; i < t.size(); ++i) {
    step[i] = static_cast<double>(i);
    vt[i] = speed * t[i] / chord;
  }
  return HistoryTable("synthetic history",
                      {"step", "time_s", "Vt_over_c", "alpha_deg", "heave_m", "CL", "CD", "Cm",
                       "bound_circulation", "wake_circulation"},
                      {step, t, vt, alpha_deg, heave_m, cl, zero, cm, zero, zero});
}

// A scratch directory under the system temp folder, removed with everything in it at the end.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("upanel_fit_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
             std::to_string(std::random_device{}()));
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  // Writes `table` as DIR/SUB/history.csv (and `case_yaml` as case.yaml when not empty); returns DIR/SUB.
  std::string WriteRun(const std::string& sub, const HistoryTable& table, const std::string& case_yaml = "") const {
    const auto dir = path_ / sub;
    std::filesystem::create_directories(dir);
    std::ofstream history(dir / "history.csv");
    table.Write(history);
    if (!case_yaml.empty()) std::ofstream(dir / "case.yaml") << case_yaml;
    return dir.string();
  }

 private:
  std::filesystem::path path_;
};

}  // namespace upanel::fit::testing

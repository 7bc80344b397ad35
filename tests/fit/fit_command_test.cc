// `upanel fit` through its command-line binding (tools/cli/fit_command.cc): what it writes, and
// that every refusal prints its message and returns non-zero with nothing written.
#include "tools/cli/fit_command.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>

#include "fit_test_support.h"

namespace upanel {
namespace {

namespace fs = std::filesystem;
using fit::testing::Contains;
using fit::testing::kPi;
using fit::testing::kRad;

struct CliResult {
  int status = 0;
  std::string out, err;
};

// Parses `upanel fit ARGS...` as main() would and runs it, capturing stdout and stderr.
CliResult RunFit(std::vector<std::string> args) {
  args.insert(args.begin(), {"upanel", "fit"});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  CLI::App app("upanel");
  std::function<int()> run;
  AddFitCommand(app, &run);
  CliResult r;
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    r.status = e.get_exit_code();
    r.err = e.what();
    return r;
  }
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  r.status = run ? run() : -1;
  r.out = ::testing::internal::GetCapturedStdout();
  r.err = ::testing::internal::GetCapturedStderr();
  return r;
}

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A 2-D pitch history: alpha = 5 + 5 sin(0.2 t) deg, Cm = damping -pi/2 per rad at k = 0.1.
fit::HistoryTable PitchHistory(double cycles) {
  const auto t = fit::testing::SampleTimes(0.2, cycles, 40);
  const double a1 = 5 * kRad;
  return fit::testing::TwoDHistory(t, fit::testing::Sinusoid(t, 0.2, 5, 5, 0), std::vector<double>(t.size(), 0.0),
                                   fit::testing::Sinusoid(t, 0.2, 0.55, 5.3 * a1, -2.4 * a1 * 0.1),
                                   fit::testing::Sinusoid(t, 0.2, 0.0, 0.006 * a1, -kPi / 2 * a1 * 0.1));
}

TEST(FitCommand, PitchDampingOfTheTheodorsenFixtureWritesJsonAndCsv) {
  fit::testing::ScratchDir dir;
  const CliResult r = RunFit({"pitch-damping", fit::testing::FitData("theodorsen_pitch_k0.1"), "--out", dir.path().string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "Cm_q+Cm_alphadot = -1.5708"));
  const std::string json = ReadFile(dir.path() / "fit_pitch-damping.json");
  for (const char* part : {"\"kind\": \"pitch-damping\"", "\"name\": \"Cm_q+Cm_alphadot\"", "\"units\": \"1/rad\"",
                           "\"units\": \"1/deg\"", "nose-up positive", "\"eq22_integration\"", "\"axes\":",
                           "\"sigma\":", "\"residual_rms\":", "\"converged\": true", "\"cycles_used\": 4"}) {
    EXPECT_TRUE(Contains(json, part));
  }
  const std::string csv = ReadFile(dir.path() / "fit_pitch-damping.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "run,time_s,alpha_deg,Cm,Cm_fit,CL,CL_fit");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 161);
}

TEST(FitCommand, AColumnFlagTakesOneValueSoInputsMayFollowIt) {
  fit::testing::ScratchDir dir;
  const std::string fixture = fit::testing::FitData("theodorsen_pitch_k0.1");
  const CliResult r = RunFit({"pitch-damping", "--column", "Cm", fixture, fixture, "--out", dir.path().string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(Contains(r.out, "CL_alpha"));
  const std::string json = ReadFile(dir.path() / "fit_pitch-damping.json");
  EXPECT_EQ(std::count(json.begin(), json.end(), '{') - std::count(json.begin(), json.end(), '}'), 0);
  std::size_t runs = 0;
  for (std::size_t at = json.find("\"input\""); at != std::string::npos; at = json.find("\"input\"", at + 1)) ++runs;
  EXPECT_EQ(runs, 2u);
}

TEST(FitCommand, ABareHistoryTakesItsValuesFromOptions) {
  fit::testing::ScratchDir dir;
  const fs::path history = fs::path(dir.WriteRun("bare", PitchHistory(3))) / "history.csv";
  const CliResult ok = RunFit({"pitch-damping", history.string(), "--column", "Cm", "--speed", "1", "--chord", "1",
                               "--omega", "0.2", "--out", dir.path().string()});
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_TRUE(Contains(ok.out, "Cm_q+Cm_alphadot = -1.5708"));
  const CliResult by_k = RunFit({"pitch-damping", history.string(), "--speed", "1", "--chord", "1",
                                 "--reduced-frequency", "0.1", "--out", dir.path().string()});
  EXPECT_EQ(by_k.status, 0) << by_k.err;
  const CliResult missing = RunFit({"pitch-damping", history.string(), "--speed", "1", "--chord", "1"});
  EXPECT_EQ(missing.status, 1);
  EXPECT_TRUE(Contains(missing.err, "the pitch frequency is needed: give --omega or --reduced-frequency or a run directory with a case.yaml"));
}

TEST(FitCommand, HeaveOfTheTheodorsenFixtureReportsThePhaseAgainstTheDownwardDisplacement) {
  fit::testing::ScratchDir dir;
  const CliResult r = RunFit({"heave", fit::testing::FitData("theodorsen_heave_k0.5"), "--out", dir.path().string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "|C1|/(h0/b) = 1.90419"));
  EXPECT_TRUE(Contains(r.out, "phase vs downward displacement = 99.428"));
  EXPECT_TRUE(Contains(ReadFile(dir.path() / "fit_heave.json"), "\"phase_vs_down_deg\""));
}

TEST(FitCommand, LiftCurveIndicialAndRateSlopeWriteTheirReports) {
  fit::testing::ScratchDir dir;
  const CliResult polhamus = RunFit({"lift-curve", fit::testing::FitData("polhamus_delta_AR1_CL_theory.csv"),
                                     "--column", "CL_total_polhamus", "--model", "polhamus", "--out", dir.path().string()});
  ASSERT_EQ(polhamus.status, 0) << polhamus.err;
  EXPECT_TRUE(Contains(polhamus.out, "Kp = 1.3397"));
  const CliResult held = RunFit({"lift-curve", fit::testing::FitData("polhamus_delta_AR1_CL_theory.csv"),
                                 "--column", "CL_total_polhamus", "--model", "polhamus", "--kp", "1.34",
                                 "--out", dir.path().string()});
  ASSERT_EQ(held.status, 0) << held.err;
  EXPECT_TRUE(Contains(held.out, "Kp = 1.34 (held), Kv = 3.10"));
  EXPECT_TRUE(Contains(ReadFile(dir.path() / "fit_lift-curve.json"), "\"Kp_held\": true"));
  const CliResult linear_kp = RunFit({"lift-curve", fit::testing::FitData("polhamus_delta_AR1_CL_theory.csv"),
                                      "--column", "CL_total_polhamus", "--kp", "1.34", "--out", dir.path().string()});
  EXPECT_EQ(linear_kp.status, 1);
  EXPECT_TRUE(Contains(linear_kp.err, "--kp holds Polhamus' Kp: it needs lift-curve --model polhamus"));
  const CliResult wagner = RunFit({"indicial", fit::testing::FitData("wagner_function.csv"), "--s-column", "s",
                                   "--column", "phi_exact", "--out", dir.path().string()});
  ASSERT_EQ(wagner.status, 0) << wagner.err;
  EXPECT_TRUE(fs::exists(dir.path() / "fit_indicial.csv"));
  // Three coning runs: Cl_roll = -0.0004 per deg/s.
  std::vector<std::string> args = {"rate-slope"};
  for (int i = 0; i < 3; ++i) {
    const double rate = 10.0 * i;
    args.push_back(dir.WriteRun("cone" + std::to_string(i),
                                fit::HistoryTable("h", {"step", "time_s", "Cl_roll"}, {{0, 1}, {0, 0.1}, {0.0, -0.0004 * rate + 1e-6 * i * i}})));
  }
  args.insert(args.end(), {"--rates", "0,10,20", "--out", dir.path().string()});
  const CliResult slope = RunFit(args);
  ASSERT_EQ(slope.status, 0) << slope.err;
  EXPECT_TRUE(Contains(slope.out, "Cl_roll slope = -0.00039"));
  args[args.size() - 3] = "0,10";
  const CliResult mismatch = RunFit(args);
  EXPECT_EQ(mismatch.status, 1);
  EXPECT_TRUE(Contains(mismatch.err, "--rates gives 2 rates for 3 inputs"));
}

// Each refusal: its message on stderr, status 1, and no report left behind.
// --kp-from: Kp from an attached-flow run at its incidence (CL / (sin a cos^2 a)), then Kv alone
// over the separated runs; synthetic Polhamus lift with Kp 1.3 and Kv 3.2 gives both back.
TEST(FitCommand, LiftCurveTakesKpFromAnAttachedRun) {
  fit::testing::ScratchDir dir;
  const double kp = 1.3, kv = 3.2;
  auto polhamus = [](double a_deg, double p, double v) {
    const double a = a_deg * std::numbers::pi / 180.0;
    return p * std::sin(a) * std::cos(a) * std::cos(a) + v * std::cos(a) * std::sin(a) * std::sin(a);
  };
  const std::string attached = dir.WriteRun(
      "attached", fit::HistoryTable("h", {"time_s", "alpha_deg", "CL"}, {{0.0}, {5.0}, {polhamus(5.0, kp, 0.0)}}));
  std::vector<std::string> args = {"lift-curve"};
  for (int i = 1; i <= 6; ++i) {
    const double a = 5.0 * i;
    args.push_back(dir.WriteRun("sep" + std::to_string(i),
                                fit::HistoryTable("h", {"time_s", "alpha_deg", "CL"},
                                                  {{0.0}, {a}, {polhamus(a, kp, kv)}})));
  }
  std::vector<std::string> held = args;
  held.insert(held.end(), {"--model", "polhamus", "--kp-from", attached, "--out", dir.path().string()});
  const CliResult r = RunFit(held);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "Kp = 1.3 (held), Kv = 3.2"));
  const std::string json = ReadFile(dir.path() / "fit_lift-curve.json");
  EXPECT_TRUE(Contains(json, "\"Kp_from\""));
  EXPECT_TRUE(Contains(json, attached));
  std::vector<std::string> both = held;
  both.insert(both.end(), {"--kp", "1.3"});
  const CliResult refused = RunFit(both);
  EXPECT_EQ(refused.status, 1);
  EXPECT_TRUE(Contains(refused.err, "--kp and --kp-from: give one"));
  const std::string at_zero = dir.WriteRun(
      "zero", fit::HistoryTable("h", {"time_s", "alpha_deg", "CL"}, {{0.0}, {0.0}, {0.0}}));
  std::vector<std::string> zero = args;
  zero.insert(zero.end(), {"--model", "polhamus", "--kp-from", at_zero, "--out", dir.path().string()});
  const CliResult none = RunFit(zero);
  EXPECT_EQ(none.status, 1);
  EXPECT_TRUE(Contains(none.err, "no run at a nonzero incidence to take Kp from"));
}

TEST(FitCommand, RefusesOneAndAHalfCycles) {
  fit::testing::ScratchDir dir;
  const std::string run = dir.WriteRun("short", PitchHistory(1.5));
  const CliResult r = RunFit({"pitch-damping", run, "--speed", "1", "--chord", "1", "--omega", "0.2"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(Contains(r.err, "upanel fit pitch-damping: "));
  EXPECT_TRUE(Contains(r.err, "1.50 cycles after skipping 0 start-up cycle(s); an oscillation fit needs at least 2 whole cycles"));
  EXPECT_FALSE(fs::exists(fs::path(run) / "fit_pitch-damping.json"));
}

TEST(FitCommand, RefusesFewerPointsThanParameters) {
  fit::testing::ScratchDir dir;
  std::vector<std::string> args = {"lift-curve"};
  for (int i = 0; i < 2; ++i) {
    args.push_back(dir.WriteRun("a" + std::to_string(i),
                                fit::HistoryTable("h", {"time_s", "alpha_deg", "CL"}, {{0.0}, {2.0 * i}, {0.2 * i}})));
  }
  const CliResult r = RunFit(args);
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(Contains(r.err, "too little data: 2 points for 2 parameters (CL0, CL_alpha)"));
}

TEST(FitCommand, RefusesConstantDataAsASingularCovariance) {
  fit::testing::ScratchDir dir;
  const auto t = fit::testing::SampleTimes(1.0, 3, 20);
  const std::vector<double> zero(t.size(), 0.0), lift(t.size(), 0.5);
  const std::string run = dir.WriteRun("flat", fit::testing::TwoDHistory(t, zero, zero, lift, zero));
  const CliResult r = RunFit({"indicial", run});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(Contains(r.err, "singular covariance: CL does not change with s"));
  EXPECT_FALSE(fs::exists(fs::path(run) / "fit_indicial.json"));
  // A lift curve through runs that all give the same CL: alpha0 is not determined.
  std::vector<std::string> args = {"lift-curve"};
  for (int i = 0; i < 4; ++i) {
    args.push_back(dir.WriteRun("c" + std::to_string(i),
                                fit::HistoryTable("h", {"time_s", "alpha_deg", "CL"}, {{0.0}, {2.0 * i}, {0.3}})));
  }
  const CliResult flat = RunFit(args);
  EXPECT_EQ(flat.status, 1);
  EXPECT_TRUE(Contains(flat.err, "singular covariance"));
}

TEST(FitCommand, RefusesAMissingColumnListingTheAvailableOnes) {
  const CliResult r = RunFit({"pitch-damping", fit::testing::FitData("theodorsen_pitch_k0.1"), "--column", "Cz"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(Contains(r.err, "theodorsen_pitch_k0.1/history.csv: no column 'Cz'; the columns are: step, time_s, "
                              "Vt_over_c, alpha_deg, heave_m, CL, CD, Cm, bound_circulation, wake_circulation"));
  const CliResult no_dir = RunFit({"heave", "/nonexistent/run"});
  EXPECT_EQ(no_dir.status, 1);
  EXPECT_TRUE(Contains(no_dir.err, "/nonexistent/run: no such run directory or history file"));
}

TEST(FitCommand, RejectsAnUnknownKindAtParseTime) {
  const CliResult r = RunFit({"roll-damping", "x"});
  EXPECT_NE(r.status, 0);
  EXPECT_TRUE(Contains(r.err, "roll-damping"));
}

}  // namespace
}  // namespace upanel

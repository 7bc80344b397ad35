// `upanel run` end to end: the files a 3-D and a 2-D run write and their columns, the resolved
// case.yaml repeating a run exactly, a run stopped on a non-physical state, the exit statuses,
// and RunCase's progress and observer hooks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "solver/case_io/case_file.h"
#include "solver/case_io/run_driver.h"
#include "tests/cli/cli_test_util.h"

namespace upanel {
namespace {

using namespace cli_test;

const char kHistoryColumns3D[] =
    "step,time_s,Vt_over_c,x0_m,y0_m,z0_m,phi_deg,theta_deg,psi_deg,phi_rate_deg_s,"
    "theta_rate_deg_s,psi_rate_deg_s,alpha_deg,beta_deg,CL_wind,CD_wind,CDi_trefftz,CL_trefftz,"
    "CY_wind,CX_body,CY_body,CZ_body,Cl_roll,Cm_pitch,Cn_yaw,wake_panels,linear_residual";

int Column(const std::string& header, const std::string& name) {
  const std::vector<std::string> cols = Split(header);
  for (size_t i = 0; i < cols.size(); ++i) {
    if (cols[i] == name) return static_cast<int>(i);
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

double Cell(const std::string& row, int column) {
  return std::strtod(Split(row).at(column).c_str(), nullptr);
}

TEST(Command, PrintsItsVersion) {
  ScratchDir scratch;
  const CommandResult r = RunUpanel({"--version"}, scratch);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, std::string("upanel ") + UPANEL_VERSION + "\n");
}

TEST(Command, RunHelpListsTheOptions) {
  ScratchDir scratch;
  const CommandResult r = RunUpanel({"run", "--help"}, scratch);
  EXPECT_EQ(r.exit_code, 0);
  for (const char* option : {"CASE", "--out", "--set", "--threads", "--quiet"}) {
    EXPECT_NE(r.out.find(option), std::string::npos) << option;
  }
}

TEST(Command, UsageErrorsExitWithTwo) {
  ScratchDir scratch;
  EXPECT_EQ(RunUpanel({}, scratch).exit_code, 2);
  EXPECT_EQ(RunUpanel({"run", CaseData("coarse_wing.yaml")}, scratch).exit_code, 2);  // no --out
  EXPECT_EQ(RunUpanel({"run", CaseData("coarse_wing.yaml"), "--out", (scratch / "o").string(),
                       "--threads", "0"},
                      scratch)
                .exit_code,
            2);
  EXPECT_FALSE(fs::exists(scratch / "o"));
}

TEST(Run3D, WritesHistorySummaryResolvedCaseAndSections) {
  ScratchDir scratch;
  const fs::path out = scratch / "nested" / "out";  // created with its parent
  const CommandResult r = RunUpanel(
      {"run", CaseData("coarse_wing.yaml"), "--out", out.string(), "--threads", "1", "--quiet"},
      scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");  // --quiet, and a short run draws no progress line anyway

  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(out)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"case.yaml", "chordwise.csv", "history.csv",
                                              "sections.csv", "sections_history.csv",
                                              "summary.json"}));  // no .tmp left behind

  const std::vector<std::string> history = CsvLines(out / "history.csv");
  ASSERT_EQ(history.size(), 1u + 10u);  // the column header and one row per step
  EXPECT_EQ(history[0], std::string(kHistoryColumns3D) + ",CL_wind[wing],CL_wind[pod]");
  const std::string comments = ReadFile(out / "history.csv");
  EXPECT_EQ(comments.rfind("# upanel ", 0), 0u);
  EXPECT_NE(comments.find("Cm (pitch) = +M_y / (q S c): nose up positive"), std::string::npos);
  EXPECT_NE(comments.find("speed V_ref = 10 m/s"), std::string::npos);
  const int cl = Column(history[0], "CL_wind");
  const int alpha = Column(history[0], "alpha_deg");
  for (size_t i = 1; i < history.size(); ++i) {
    EXPECT_EQ(Split(history[i]).size(), Split(history[0]).size()) << history[i];
    EXPECT_EQ(Split(history[i])[0], std::to_string(i));
    EXPECT_GT(Cell(history[i], cl), 0.0) << "step " << i;  // alpha = 5 deg
    EXPECT_NEAR(Cell(history[i], alpha), 5.0, 1e-9);
  }

  const std::string summary = ReadFile(out / "summary.json");
  for (const char* key : {"upanel_version", "case", "mode", "termination", "message", "panels",
                          "wake_panels", "steps", "time_step_s", "wall_time_s", "reference",
                          "final_coefficients", "max_linear_residual", "circulation_check",
                          "files"}) {
    std::string quoted(1, '"');
    quoted += key;
    quoted += "\":";
    EXPECT_NE(summary.find(quoted), std::string::npos) << key;
  }
  EXPECT_EQ(JsonValue(summary, "termination"), "\"completed\"");
  EXPECT_EQ(JsonValue(summary, "case"), "\"coarse_wing\"");
  EXPECT_EQ(JsonValue(summary, "steps"), "10");

  const std::vector<std::string> sections = CsvLines(out / "sections.csv");
  ASSERT_GE(sections.size(), 2u);
  EXPECT_EQ(sections[0],
            "step,time_s,component,span_station_m,chord_m,local_speed_m_s,cl,cd,cm_c4,cl_ref");
  EXPECT_EQ(Split(sections[1])[0], "10");
  // Every 5 steps: steps 5 and 10, one row per strip each.
  EXPECT_EQ(CsvLines(out / "sections_history.csv").size(), 1 + 2 * (sections.size() - 1));
  const std::vector<std::string> chordwise = CsvLines(out / "chordwise.csv");
  EXPECT_EQ(chordwise[0], "step,time_s,component,station_m,strip_station_m,surface,x_over_c,cp");
  EXPECT_EQ(chordwise.size(), 1u + 2u * 8u);  // two stations, 2 x 4 panels round each strip

  const std::string resolved = ReadFile(out / "case.yaml");
  for (const char* key : {"time_step: ", "core_radius: ", "area: ", "chord: ", "span: ",
                          "taper: 1\n", "mirror: true\n", "far_field_factor: 5\n",
                          "core_growth_viscosity: 0\n"}) {
    EXPECT_NE(resolved.find(key), std::string::npos) << key;
  }
}

TEST(Run3D, SummaryCarriesTheCirculationCheckOfTheLastStep) {
  ScratchDir scratch;
  const fs::path out = scratch / "out";
  const CommandResult r =
      RunUpanel({"run", CaseData("coarse_wing.yaml"), "--out", out.string(), "--quiet"}, scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string summary = ReadFile(out / "summary.json");
  EXPECT_NE(summary.find("\"circulation_check\": {"), std::string::npos) << summary;
  // Three strips per half span: six shedding edges, all with a wake long enough for the loops.
  // Measured 6.2e-5 (Kutta, Kelvin) and 1.1e-5 (closed), the sphere below the wing included.
  EXPECT_EQ(JsonValue(summary, "edges"), "6");
  EXPECT_EQ(JsonValue(summary, "edges_checked"), "6");
  EXPECT_GT(std::strtod(JsonValue(summary, "scale_m2_s").c_str(), nullptr), 0.0);
  for (const char* error : {"kutta_error", "kelvin_error", "closed_error"}) {
    const std::string value = JsonValue(summary, error);
    ASSERT_FALSE(value.empty() || value == "null") << error;
    EXPECT_LT(std::strtod(value.c_str(), nullptr), 1e-4) << error;
  }
}

TEST(Run3D, NonPhysicalRunHasNoCirculationCheck) {
  ScratchDir scratch;
  const fs::path out = scratch / "out";
  RunUpanel({"run", CaseData("heave_nonphysical.yaml"), "--out", out.string(), "--quiet"}, scratch);
  EXPECT_EQ(JsonValue(ReadFile(out / "summary.json"), "circulation_check"), "null");
}

TEST(Run3D, TrefftzInducedDragOfARectangularWingIsNearTheEllipticValue) {
  ScratchDir scratch;
  // AR 6, frozen wake: after 40 steps (6.7 chords) the circulation is nearly steady.
  WriteFile(scratch / "case.yaml",
            "name: rectangular_ar6\n"
            "geometry:\n"
            "  - wing: {name: wing, airfoil: naca0012, span: 6.0, root_chord: 1.0,\n"
            "           chordwise_panels: 6, spanwise_panels: 8}\n"
            "motion: {speed: 10.0, alpha_deg: 5}\n"
            "simulation: {steps: 40, wake: {rollup: false}}\n");
  const fs::path out = scratch / "out";
  const CommandResult r = RunUpanel(
      {"run", (scratch / "case.yaml").string(), "--out", out.string(), "--quiet"}, scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const std::vector<std::string> history = CsvLines(out / "history.csv");
  const int cdi = Column(history[0], "CDi_trefftz"), clt = Column(history[0], "CL_trefftz");
  EXPECT_EQ(cdi, Column(history[0], "CD_wind") + 1);  // beside the pressure drag
  const std::string summary = ReadFile(out / "summary.json");
  const double CDi = std::strtod(JsonValue(summary, "CDi_trefftz").c_str(), nullptr);
  const double CLt = std::strtod(JsonValue(summary, "CL_trefftz").c_str(), nullptr);
  const double CL = std::strtod(JsonValue(summary, "CL_wind").c_str(), nullptr);
  EXPECT_NEAR(Cell(history.back(), cdi), CDi, 1e-9 * CDi);  // the table has ten digits
  EXPECT_NEAR(Cell(history.back(), clt), CLt, 1e-9 * CLt);
  // A rectangular AR 6 wing is nearly elliptically loaded: CDi = CL^2 / (pi AR e), e about 1
  // (measured e = 1.046 from CL_trefftz on 8 uniform panels per half span; 1.013 on 16).
  ASSERT_GT(CDi, 0.0);
  const double elliptic = CLt * CLt / (kPi * 6.0);
  EXPECT_NEAR(CDi / elliptic, 1.0, 0.1) << "CDi " << CDi << ", CL_trefftz " << CLt;
  // The far-field lift agrees with the pressure lift (measured 2.8 % apart).
  EXPECT_NEAR(CLt / CL, 1.0, 0.05);
}

TEST(Run3D, ResolvedCaseRepeatsTheRunExactly) {
  ScratchDir scratch;
  const fs::path first = scratch / "first", second = scratch / "second";
  ASSERT_EQ(RunUpanel({"run", CaseData("coarse_wing.yaml"), "--out", first.string(), "--quiet"},
                      scratch)
                .exit_code,
            0);
  const CommandResult again = RunUpanel(
      {"run", (first / "case.yaml").string(), "--out", second.string(), "--quiet"}, scratch);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(ReadFile(second / "history.csv"), ReadFile(first / "history.csv"));
  EXPECT_EQ(ReadFile(second / "sections.csv"), ReadFile(first / "sections.csv"));
  EXPECT_EQ(ReadFile(second / "case.yaml"), ReadFile(first / "case.yaml"));
}

TEST(Run3D, NonPhysicalStateExitsThreeAndKeepsAValidHistory) {
  ScratchDir scratch;
  const fs::path out = scratch / "out";
  const CommandResult r = RunUpanel(
      {"run", CaseData("heave_nonphysical.yaml"), "--out", out.string(), "--quiet"}, scratch);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("non-physical state at step"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("a wake node would move"), std::string::npos) << r.err;

  const std::string summary = ReadFile(out / "summary.json");
  EXPECT_EQ(JsonValue(summary, "termination"), "\"non-physical\"");
  EXPECT_NE(JsonValue(summary, "message").find("non-physical state at step"), std::string::npos);
  const int steps = std::atoi(JsonValue(summary, "steps").c_str());
  EXPECT_LT(steps, 12);

  const std::vector<std::string> history = CsvLines(out / "history.csv");
  ASSERT_EQ(history.size(), 1u + static_cast<size_t>(steps));
  for (size_t i = 1; i < history.size(); ++i) {
    EXPECT_EQ(Split(history[i]).size(), Split(history[0]).size());
  }
  EXPECT_FALSE(fs::exists(out / ".history.csv.tmp"));
}

TEST(Run2D, WritesTheTwoDimensionalHistory) {
  ScratchDir scratch;
  const fs::path out = scratch / "out";
  const CommandResult r =
      RunUpanel({"run", CaseData("coarse_2d.yaml"), "--out", out.string(), "--quiet"}, scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> history = CsvLines(out / "history.csv");
  ASSERT_EQ(history.size(), 1u + 20u);
  EXPECT_EQ(history[0],
            "step,time_s,Vt_over_c,alpha_deg,heave_m,CL,CD,Cm,bound_circulation,wake_circulation");
  const std::string& last = history.back();
  EXPECT_EQ(Split(last)[0], "20");
  EXPECT_NEAR(Cell(last, 1), 20 * 0.05, 1e-12);  // time_s
  EXPECT_GT(Cell(last, 5), 0.0);                  // CL at about 5 deg

  const std::string summary = ReadFile(out / "summary.json");
  EXPECT_EQ(JsonValue(summary, "mode"), "\"2d\"");
  EXPECT_EQ(JsonValue(summary, "termination"), "\"completed\"");
  EXPECT_EQ(JsonValue(summary, "panels"), "40");
  // Kelvin and Kutta on the velocity field: the wake (1 chord long) reaches the section loop.
  // Measured 1.8e-4 (Kutta, Kelvin) and 2.7e-7 (closed) on these 40 panels.
  EXPECT_EQ(JsonValue(summary, "edges_checked"), "1");
  for (const char* error : {"kutta_error", "kelvin_error", "closed_error"}) {
    EXPECT_LT(std::strtod(JsonValue(summary, error).c_str(), nullptr), 1e-3) << error;
  }

  // The resolved case repeats the run exactly (the pitch law written as omega).
  const fs::path again = scratch / "again";
  ASSERT_EQ(
      RunUpanel({"run", (out / "case.yaml").string(), "--out", again.string(), "--quiet"}, scratch)
          .exit_code,
      0);
  EXPECT_EQ(ReadFile(again / "history.csv"), ReadFile(out / "history.csv"));
}

TEST(Run2D, RefusesTheThreeDimensionalOutputsBeforeWritingAnything) {
  ScratchDir scratch;
  if (RunUpanel({"run", "--help"}, scratch).out.find("--images") == std::string::npos) {
    GTEST_SKIP() << "upanel built without render/";
  }
  const fs::path out = scratch / "out";
  for (const char* flag : {"--vtk", "--images"}) {
    const CommandResult r =
        RunUpanel({"run", CaseData("coarse_2d.yaml"), "--out", out.string(), flag}, scratch);
    EXPECT_EQ(r.exit_code, 2) << flag;
    EXPECT_NE(r.err.find("--vtk/--images are 3-D outputs; a 2-D run writes chordwise.csv and "
                         "wake_vortices.csv, which `upanel render` plots"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(r.out, "") << flag;
    EXPECT_FALSE(fs::exists(out)) << flag;
  }
}

TEST(RunCase, ReportsProgressAfterEveryStep) {
  ScratchDir scratch;
  const Case c = LoadCase(CaseData("coarse_2d.yaml"));
  RunOptions options;
  options.out_dir = (scratch / "out").string();
  std::vector<RunProgress> seen;
  options.on_progress = [&](const RunProgress& p) { seen.push_back(p); };
  const RunSummary s = RunCase(c, options);
  EXPECT_EQ(s.termination, RunTermination::kCompleted);
  ASSERT_EQ(seen.size(), 20u);
  EXPECT_EQ(seen.back().step, 20);
  EXPECT_EQ(seen.back().steps, 20);
  EXPECT_GT(seen.back().wake_elements, 0);
  EXPECT_EQ(s.files, (std::vector<std::string>{"case.yaml", "history.csv", "chordwise.csv",
                                               "wake_vortices.csv", "summary.json"}));
  // The 2-D surface Cp: one row per panel, upper surface first, x/c within the chord.
  const std::vector<std::string> cp = CsvLines(scratch / "out" / "chordwise.csv");
  ASSERT_EQ(cp.size(), static_cast<size_t>(s.panels) + 1);
  EXPECT_EQ(cp[0], "step,time_s,component,station_m,strip_station_m,surface,x_over_c,cp");
  EXPECT_EQ(Split(cp[1])[5], "upper");
  EXPECT_EQ(Split(cp.back())[5], "lower");
  // One wake vortex per step, shed in order.
  const std::vector<std::string> wake = CsvLines(scratch / "out" / "wake_vortices.csv");
  EXPECT_EQ(wake.size(), static_cast<size_t>(seen.back().wake_elements) + 1);
}

class CountingObserver : public SimulationObserver {
 public:
  void OnStep(const SimulationSnapshot& snapshot) override {
    ++calls;
    last_step = snapshot.step;
  }
  int calls = 0, last_step = 0;
};

TEST(RunCase, ObserversSeeEveryStep) {
  ScratchDir scratch;
  const Case c = LoadCase(CaseData("coarse_wing.yaml"), {"simulation.steps=4"});
  CountingObserver observer;
  RunOptions options;
  options.out_dir = (scratch / "out").string();
  options.observers = {&observer};
  const RunSummary s = RunCase(c, options);
  EXPECT_EQ(s.steps, 4);
  EXPECT_EQ(observer.calls, 4);
  EXPECT_EQ(observer.last_step, 4);
}

TEST(CaseFile, AirfoilFromASeligFileGivesTheSameWing) {
  ScratchDir scratch;
  // A Selig file of the NACA 0012 contour the builder would make itself.
  const Airfoil naca = Airfoil::Naca4("0012", 4, Spacing::kCosine);
  std::string selig = "NACA 0012\n";
  for (const Vec2& p : naca.points) selig += std::to_string(p.x()) + " " + std::to_string(p.y()) + "\n";
  WriteFile(scratch / "n0012.dat", selig);
  std::string text = ReadFile(CaseData("coarse_wing.yaml"));
  text.replace(text.find("naca0012"), 8, "{file: n0012.dat}");
  WriteFile(scratch / "case.yaml", text);
  const Case from_file = LoadCase((scratch / "case.yaml").string());
  const Case from_naca = LoadCase(CaseData("coarse_wing.yaml"));
  EXPECT_EQ(from_file.mesh.PanelCount(), from_naca.mesh.PanelCount());
  EXPECT_EQ(std::get<CaseWing>(from_file.components[0]).airfoil.file,
            (scratch / "n0012.dat").string());
}

// A thin wing runs through the command as a sheet: its chordwise rows are `sheet` rows of the
// pressure jump, largest at the leading edge, and its pressure has no leading-edge suction, so the
// near-field drag is the normal force tilted by alpha, CD = CL tan(alpha) (README), while the
// Trefftz-plane induced drag is positive and much smaller.
TEST(Run3D, AThinWingWritesSheetRowsAndItsDragIsTheTiltedNormalForce) {
  ScratchDir scratch;
  const fs::path out = scratch / "out";
  const CommandResult r = RunUpanel(
      {"run", CaseData("coarse_thin_wing.yaml"), "--out", out.string(), "--quiet"}, scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> chordwise = CsvLines(out / "chordwise.csv");
  ASSERT_GT(chordwise.size(), 4u);
  const int surface = Column(chordwise[0], "surface"), cp = Column(chordwise[0], "cp");
  for (size_t i = 1; i < chordwise.size(); ++i) EXPECT_EQ(Split(chordwise[i]).at(surface), "sheet");
  EXPECT_GT(Cell(chordwise[1], cp), Cell(chordwise[2], cp));  // LE panel first
  EXPECT_GT(Cell(chordwise[2], cp), 0.0);
  const std::vector<std::string> history = CsvLines(out / "history.csv");
  const std::string& last = history.back();
  const double cl = Cell(last, Column(history[0], "CL_wind"));
  const double cd = Cell(last, Column(history[0], "CD_wind"));
  const double cdi = Cell(last, Column(history[0], "CDi_trefftz"));
  EXPECT_GT(cl, 0.2);
  EXPECT_NEAR(cd / (cl * std::tan(5.0 * 3.14159265358979323846 / 180.0)), 1.0, 0.02);
  EXPECT_GT(cdi, 0.0);
  EXPECT_LT(cdi, 0.5 * cd);
}

TEST(Run3D, ARotorInHoverWritesItsThrustTorqueAndFigureOfMerit) {
  // tests/data/cases/coarse_rotor_hover.yaml: the Caradonna-Tung rotor, coarse, one revolution.
  // Checks of the columns against each other and against momentum theory's ideal power:
  // CT is the blades' sum, the blades are images (equal), CP = CQ, and FM = CT^1.5/(sqrt 2 CP).
  ScratchDir scratch;
  const fs::path out = scratch / "out";
  const CommandResult r = RunUpanel(
      {"run", CaseData("coarse_rotor_hover.yaml"), "--out", out.string(), "--quiet"}, scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> history = CsvLines(out / "history.csv");
  ASSERT_EQ(history.size(), 37u);
  const std::string& head = history[0];
  for (size_t i = 1; i < history.size(); ++i) {
    const std::string& row = history[i];
    const double ct = Cell(row, Column(head, "CT[rotor]"));
    const double b1 = Cell(row, Column(head, "CT[rotor.blade1]"));
    const double b2 = Cell(row, Column(head, "CT[rotor.blade2]"));
    const double cq = Cell(row, Column(head, "CQ[rotor]")), cp = Cell(row, Column(head, "CP[rotor]"));
    EXPECT_NEAR(ct, b1 + b2, 1e-9 * ct);
    EXPECT_NEAR(b1, b2, 1e-8 * ct);
    EXPECT_EQ(cq, cp);
    EXPECT_GT(ct, 0.0);
    EXPECT_GT(cq, 0.0);
    EXPECT_NEAR(Cell(row, Column(head, "FM[rotor]")), std::pow(ct, 1.5) / (std::sqrt(2.0) * cp),
                1e-6);
  }
  EXPECT_NEAR(Cell(history.back(), Column(head, "revolutions")), 1.0, 1e-9);
  // One revolution from an impulsive start: the thrust has come down from its start-up peak
  // towards hover but is not developed (CT 0.0064 against the measured 0.00459).
  const double first_quarter = Cell(history[9], Column(head, "CT[rotor]"));
  const double last = Cell(history.back(), Column(head, "CT[rotor]"));
  EXPECT_LT(last, first_quarter);
  EXPECT_GT(last, 0.00459);
}

}  // namespace
}  // namespace upanel

// The resolved case.yaml (WriteResolvedCase, written with yaml-cpp's emitter) loads back to the
// same case: strings YAML would misread unquoted (':', '#', quotes, a leading space, non-ASCII
// letters) survive, writing the reloaded case gives the same text, and settings with defaults,
// simulation.wake.newest_row_fraction among them, are written out.
#include <gtest/gtest.h>

#include <sstream>

#include "solver/case_io/case_file.h"
#include "tests/cli/cli_test_util.h"

namespace upanel {
namespace {

using namespace cli_test;

// Every character a plain YAML scalar would mangle.
const char kAwkward[] = " lead: a #b 'c' \"d\" \xc3\xa9\xce\xb1";

std::string Resolved(const Case& c) {
  std::ostringstream out;
  WriteResolvedCase(c, out);
  return out.str();
}

// A NACA 0012 contour as a Selig file (the wing's section read from a file).
void WriteSelig(const fs::path& p) {
  std::string selig = "NACA 0012\n";
  for (const Vec2& q : Airfoil::Naca4("0012", 4, Spacing::kCosine).points) {
    selig += std::to_string(q.x()) + " " + std::to_string(q.y()) + "\n";
  }
  WriteFile(p, selig);
}

TEST(ResolvedCase, AFileNameWithColonHashQuotesLeadingSpaceAndUnicodeLoadsBackUnchanged) {
  ScratchDir scratch;
  const fs::path folder = scratch / kAwkward;
  fs::create_directories(folder);
  WriteSelig(folder / "n0012.dat");
  // The case file names it single-quoted (YAML doubles a quote inside single quotes).
  std::string quoted = "'";
  for (const char ch : std::string(kAwkward)) quoted += ch == '\'' ? std::string("''") : std::string(1, ch);
  std::string text = ReadFile(CaseData("coarse_wing.yaml"));
  text.replace(text.find("naca0012"), 8, "{file: " + quoted + "/n0012.dat'}");
  WriteFile(scratch / "case.yaml", text);

  const Case first = LoadCase((scratch / "case.yaml").string());
  const std::string file = std::get<CaseWing>(first.components[0]).airfoil.file;
  EXPECT_EQ(file, (folder / "n0012.dat").string());

  const std::string written = Resolved(first);
  const Case again = LoadCaseFromString(written, (scratch / "resolved.yaml").string());
  EXPECT_EQ(std::get<CaseWing>(again.components[0]).airfoil.file, file);
  EXPECT_EQ(again.mesh.PanelCount(), first.mesh.PanelCount());
  EXPECT_EQ(again.mesh.nodes_body, first.mesh.nodes_body);
  EXPECT_EQ(Resolved(again), written);
}

TEST(ResolvedCase, TheLoaderReadsBackExactlyTheNameThatWasWritten) {
  Case c = LoadCase(CaseData("coarse_2d.yaml"));
  c.name = kAwkward;
  // A case name is letters, digits, '_' and '-', so the loader refuses this one; its message shows
  // the scalar as read, which is the name byte for byte.
  try {
    LoadCaseFromString(Resolved(c), "resolved.yaml");
    ADD_FAILURE() << "the loader accepted the name";
  } catch (const CaseError& e) {
    EXPECT_EQ(std::string(e.what()), std::string("resolved.yaml:2:7: name: expected a name of letters, "
                                                 "digits, '_' and '-', got '") +
                                         kAwkward + "'");
  }
}

TEST(ResolvedCase, EveryValueOfATwoDAndAThreeDCaseLoadsBackBitForBit) {
  for (const char* name : {"coarse_wing.yaml", "coarse_2d.yaml"}) {
    const Case c = LoadCase(CaseData(name), {"motion.alpha_deg=0.1", "simulation.time_step=0.0123"});
    const Case back = LoadCaseFromString(Resolved(c), CaseData(name));
    EXPECT_EQ(back.motion.alpha_deg, c.motion.alpha_deg) << name;
    EXPECT_EQ(back.simulation.time_step, c.simulation.time_step) << name;
    EXPECT_EQ(back.motion.pitch.omega, c.motion.pitch.omega) << name;
    EXPECT_EQ(back.outputs.chordwise_stations, c.outputs.chordwise_stations) << name;
    // Written again, the text is the same (but for the first writing's note of where an omega
    // came from: a reduced frequency is written as its omega).
    EXPECT_EQ(Resolved(LoadCaseFromString(Resolved(back), CaseData(name))), Resolved(back)) << name;
  }
}

TEST(ResolvedCase, CarriesTheNewestRowFractionAndRunsWithIt) {
  ScratchDir scratch;
  const fs::path out = scratch / "out";
  const CommandResult r =
      RunUpanel({"run", CaseData("coarse_wing.yaml"), "--out", out.string(), "--quiet", "--set",
                 "simulation.steps=2", "--set", "simulation.wake.newest_row_fraction=0.75"},
                scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string resolved = ReadFile(out / "case.yaml");
  EXPECT_NE(resolved.find("  wake:\n    rollup: true\n    max_rows: 0\n"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("    newest_row_fraction: 0.75\n"), std::string::npos) << resolved;
  const Case back = LoadCase((out / "case.yaml").string());
  EXPECT_EQ(back.simulation_options.wake.newest_row_fraction, 0.75);
  // Without the key, the solver's default is written out.
  EXPECT_NE(Resolved(LoadCase(CaseData("coarse_wing.yaml"))).find("newest_row_fraction: 0.5\n"),
            std::string::npos);
  EXPECT_EQ(LoadCase(CaseData("coarse_wing.yaml")).simulation_options.wake.newest_row_fraction,
            WakeOptions().newest_row_fraction);
}

}  // namespace
}  // namespace upanel

namespace upanel {
namespace {

using namespace cli_test;

// simulation.wake.solver: tree reaches the solver (the resolved case says so) and, at the default
// accuracy, gives the direct run's lift to 1e-5 (the tree's own tests bound it per evaluation).
TEST(ResolvedCase, WakeSolverTreeRunsAndMatchesTheDirectSums) {
  ScratchDir scratch;
  auto run = [&](const std::string& solver) {
    const fs::path out = scratch / solver;
    const CommandResult r =
        RunUpanel({"run", CaseData("coarse_wing.yaml"), "--out", out.string(), "--quiet", "--set",
                   "simulation.steps=12", "--set", "simulation.wake.solver=" + solver},
                  scratch);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(ReadFile(out / "case.yaml").find("    solver: " + solver + "\n    accuracy: 0.2\n"),
              std::string::npos);
    return std::stod(JsonValue(ReadFile(out / "summary.json"), "CL_wind"));
  };
  const double direct = run("direct"), tree = run("tree");
  EXPECT_NEAR(tree, direct, 1e-5 * std::abs(direct));
  EXPECT_EQ(LoadCase(CaseData("coarse_wing.yaml")).simulation_options.influence.method,
            InfluenceOptions::Method::kDirect);
}

}  // namespace
}  // namespace upanel

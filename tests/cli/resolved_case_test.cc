// The resolved case.yaml (WriteResolvedCase, written with yaml-cpp's emitter) loads back to the
// same case: strings YAML would misread unquoted (':', '#', quotes, a leading space, non-ASCII
// letters) survive, writing the reloaded case gives the same text, and settings with defaults,
// simulation.wake.newest_row_fraction among them, are written out. Thin wings (thin, airfoil: flat,
// a pointed tip) load to their sheet and round-trip.
#include <gtest/gtest.h>

#include <sstream>

#include "solver/case_io/case_file.h"
#include "solver/geometry/mesh_check.h"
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

TEST(ResolvedCase, AWingBodyWithTranspirationLoadsBackToTheSameMesh) {
  // A rounded base and a flat nose face (an inlet) on the wing-body case.
  const Case c = LoadCase(CaseData("wing_body.yaml"),
                          {"geometry.0.fuselage.nose={shape: flat}",
                           "transpiration=[{name: inlet, component: fuselage, face: nose, "
                           "velocity_ratio: -1}, {name: bleed, component: wing, box: {min: [1.4, "
                           "1, -1], max: [2, 2, 1]}, normal_velocity: 0.5}]"});
  ASSERT_EQ(c.transpiration_patches.size(), 2u);
  const Case back = LoadCaseFromString(Resolved(c), CaseData("wing_body.yaml"));
  ASSERT_EQ(back.mesh.NodeCount(), c.mesh.NodeCount());
  ASSERT_EQ(back.mesh.PanelCount(), c.mesh.PanelCount());
  for (int i = 0; i < c.mesh.NodeCount(); ++i) {
    EXPECT_EQ(back.mesh.nodes_body[i], c.mesh.nodes_body[i]) << "node " << i;
  }
  EXPECT_EQ(back.mesh.panels, c.mesh.panels);
  EXPECT_EQ(back.mesh.transpiration, c.mesh.transpiration);
  EXPECT_EQ(Resolved(back), Resolved(c));
}

// A thin flat AR 1 delta (taper 0, LE sweep atan(4)) beside a thin cambered wing given by
// sections, one of them a flat plate.
const char kThinWings[] =
    "name: thin_wings\n"
    "geometry:\n"
    "  - wing:\n"
    "      name: delta\n"
    "      thin: true\n"
    "      airfoil: flat\n"
    "      span: 1\n"
    "      root_chord: 2\n"
    "      taper: 0\n"
    "      sweep_deg: 75.96375653207353\n"
    "      chordwise_panels: 4\n"
    "      spanwise_panels: 3\n"
    "  - wing:\n"
    "      name: tail\n"
    "      thin: true\n"
    "      airfoil: naca2412\n"
    "      sections: [{le: [5, 0, 0], chord: 1}, {le: [5.2, 1, 0], chord: 0.5, airfoil: flat}]\n"
    "      chordwise_panels: 5\n"
    "      spanwise_panels: 2\n"
    "motion:\n"
    "  speed: 10\n"
    "simulation:\n"
    "  steps: 3\n";

TEST(ResolvedCase, ThinWingsLoadAsSheetsAndLoadBackBitForBit) {
  const Case c = LoadCaseFromString(kThinWings, "thin.yaml");
  ASSERT_EQ(c.mesh.components.size(), 2u);
  for (const Component& comp : c.mesh.components) EXPECT_TRUE(comp.thin) << comp.name;
  const CaseWing& delta = std::get<CaseWing>(c.components[0]);
  EXPECT_TRUE(delta.thin);
  EXPECT_TRUE(delta.airfoil.flat);
  EXPECT_EQ(delta.taper, 0.0);
  // The delta: 4 x 6 panels, its two tips single nodes, area b c / 2.
  EXPECT_EQ(c.mesh.components[0].panel_count, 24);
  EXPECT_NEAR(ComponentArea(c.mesh, 0), 1.0, 1e-12);
  // The tail: the NACA 2412 mean line at the root, flat at the tip.
  const CaseWing& tail = std::get<CaseWing>(c.components[1]);
  EXPECT_EQ(tail.sections[0].airfoil.naca, "2412");
  EXPECT_TRUE(tail.sections[1].airfoil.flat);
  EXPECT_EQ(c.mesh.components[1].panel_count, 5 * 4);
  for (const SheddingLine& line : c.mesh.shedding_lines) {
    for (int p : line.lower_panels) EXPECT_EQ(p, -1) << line.name;
  }

  const std::string written = Resolved(c);
  EXPECT_NE(written.find("    thin: true\n"), std::string::npos) << written;
  EXPECT_NE(written.find("    airfoil: flat\n"), std::string::npos) << written;
  EXPECT_NE(written.find("airfoil: flat}"), std::string::npos) << written;
  const Case back = LoadCaseFromString(written, "resolved.yaml");
  EXPECT_EQ(back.mesh.nodes_body, c.mesh.nodes_body);
  EXPECT_EQ(back.mesh.panels, c.mesh.panels);
  EXPECT_TRUE(std::get<CaseWing>(back.components[0]).thin);
  EXPECT_EQ(Resolved(back), written);
  // A thick wing writes thin: false, and it reads back so.
  const std::string thick = Resolved(LoadCase(CaseData("coarse_wing.yaml")));
  EXPECT_NE(thick.find("    thin: false\n"), std::string::npos) << thick;
}

TEST(ResolvedCase, AThinWingOnAFileSectionSitsOnItsMeanLine) {
  ScratchDir scratch;
  WriteSelig(scratch / "n0012.dat");  // symmetric: the mean line is the chord line
  std::string text = ReadFile(CaseData("coarse_wing.yaml"));
  text.replace(text.find("airfoil: naca0012"), 17, "airfoil: {file: n0012.dat}\n      thin: true");
  WriteFile(scratch / "case.yaml", text);
  const Case c = LoadCase((scratch / "case.yaml").string());
  ASSERT_TRUE(c.mesh.components[0].thin);
  EXPECT_FALSE(c.mesh.components[1].thin);  // the pod
  const Component& wing = c.mesh.components[0];
  EXPECT_EQ(wing.panel_count, 4 * 6);
  for (int p = wing.first_panel; p < wing.first_panel + wing.panel_count; ++p) {
    for (int i : c.mesh.panels[p]) EXPECT_NEAR(c.mesh.nodes_body[i].z(), 0.0, 1e-6);
  }
  EXPECT_EQ(Resolved(LoadCaseFromString(Resolved(c), (scratch / "again.yaml").string())),
            Resolved(c));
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
  // The tree is the case files' default (validated on the gallery, README "Performance").
  EXPECT_EQ(LoadCase(CaseData("coarse_wing.yaml")).simulation_options.influence.method,
            InfluenceOptions::Method::kTree);
}

TEST(ResolvedCase, ADeltaPlanformResolvesToItsSpanAndSweepAndLoadsBackWithItsLeadingEdgeSheets) {
  const Case first = LoadCase(CaseData("delta_ar1_leading_edge.yaml"));
  const CaseWing& w = std::get<CaseWing>(first.components[0]);
  // AR 1, root chord 1: b = AR c / 2, tan(sweep) = 4 / AR.
  EXPECT_DOUBLE_EQ(w.span, 0.5);
  EXPECT_DOUBLE_EQ(w.taper, 0.0);
  EXPECT_NEAR(w.sweep_deg, 75.963756532073521, 1e-12);
  EXPECT_TRUE(w.shed_leading_edge);
  ASSERT_EQ(first.mesh.shedding_lines.size(), 3u);
  const std::string written = Resolved(first);
  EXPECT_NE(written.find("shedding: [trailing_edge, leading_edge]"), std::string::npos) << written;
  const Case again = LoadCaseFromString(written, "resolved.yaml");
  EXPECT_EQ(again.mesh.nodes_body, first.mesh.nodes_body);
  EXPECT_EQ(again.mesh.shedding_lines.size(), 3u);
  EXPECT_EQ(Resolved(again), written);
}

// simulation.wake.separation_standoff: written out, read back, and felt only where a thin wing
// sheds from a separation line. The delta's lift moves with it (at 5 deg, 40 steps); a wing
// without one runs bit for bit as before.
TEST(ResolvedCase, TheSeparationStandoffActsOnAThinWingWithASeparationLineOnly) {
  ScratchDir scratch;
  auto run = [&](const std::string& file, const std::string& name,
                 std::vector<std::string> sets) {
    const fs::path out = scratch / name;
    std::vector<std::string> args = {"run", CaseData(file), "--out", out.string(), "--quiet"};
    for (const std::string& s : sets) args.insert(args.end(), {"--set", s});
    const CommandResult r = RunUpanel(args, scratch);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return out;
  };
  const std::vector<std::string> delta = {"simulation.steps=40", "motion.alpha_deg=5"};
  const fs::path standard = run("delta_ar1_leading_edge.yaml", "default", delta);
  std::vector<std::string> wide = delta;
  wide.push_back("simulation.wake.separation_standoff=0.25");
  const fs::path widened = run("delta_ar1_leading_edge.yaml", "near", wide);
  EXPECT_NE(ReadFile(standard / "case.yaml").find("    separation_standoff: 0.5\n"),
            std::string::npos);
  EXPECT_NE(ReadFile(widened / "case.yaml").find("    separation_standoff: 0.25\n"),
            std::string::npos);
  EXPECT_EQ(LoadCase((widened / "case.yaml").string()).simulation_options.wake.separation_standoff,
            0.25);
  const double cl_default = std::stod(JsonValue(ReadFile(standard / "summary.json"), "CL_wind"));
  const double cl_wide = std::stod(JsonValue(ReadFile(widened / "summary.json"), "CL_wind"));
  EXPECT_GT(std::abs(cl_wide - cl_default), 1e-3 * cl_default);
  // A wing with no separation line (whose run a surface_standoff of 2 does change).
  const fs::path wing = run("coarse_wing.yaml", "wing", {"simulation.steps=6"});
  const fs::path wing_set = run("coarse_wing.yaml", "wing_set",
                                {"simulation.steps=6", "simulation.wake.separation_standoff=2"});
  EXPECT_EQ(ReadFile(wing_set / "history.csv"), ReadFile(wing / "history.csv"));
}

}  // namespace
}  // namespace upanel

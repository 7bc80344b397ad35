// `upanel mesh`: the wing-body case's mesh written without a run, as MSH 4.1 whose sections hold
// every node, every panel (quadrilaterals and triangles) and every shedding-line and wake-path
// edge with the components, lines and paths as named physical groups; the report names the closed surface the
// fuselage and the wing form together; a malformed case writes nothing.
#include <gtest/gtest.h>

#include <sstream>

#include "solver/case_io/case_file.h"
#include "tests/cli/cli_test_util.h"

namespace upanel {
namespace {

using namespace cli_test;

// The line after `header` in `text`, split on blanks.
std::vector<std::string> LineAfter(const std::string& text, const std::string& header) {
  const std::vector<std::string> lines = Lines(text);
  for (size_t k = 0; k + 1 < lines.size(); ++k) {
    if (lines[k] == header) return Split(lines[k + 1], ' ');
  }
  return {};
}

TEST(MeshCommand, WritesTheWingBodyMeshWithoutRunningIt) {
  ScratchDir scratch;
  const fs::path out = scratch / "mesh";
  const CommandResult r = RunUpanel({"mesh", CaseData("wing_body.yaml"), "--out", out.string()}, scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("closed surface fuselage + wing"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("shedding line wing.te_right: 8 edges, its wake edge on the body"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(out / "history.csv"));  // not run

  const Case c = LoadCase(CaseData("wing_body.yaml"));
  const std::string msh = ReadFile(out / "mesh.msh");
  EXPECT_EQ(LineAfter(msh, "$MeshFormat"), (std::vector<std::string>{"4.1", "0", "8"}));
  // Nodes: one block holding all of them.
  const std::vector<std::string> nodes = LineAfter(msh, "$Nodes");
  ASSERT_EQ(nodes.size(), 4u);
  EXPECT_EQ(std::stoi(nodes[1]), c.mesh.NodeCount());
  // Elements: every panel and every shedding edge.
  int edges = 0;
  for (const SheddingLine& l : c.mesh.shedding_lines) {
    edges += static_cast<int>(l.upper_panels.size());
    for (const std::vector<int>* path : {&l.start_path, &l.end_path}) {
      if (path->size() >= 2) edges += static_cast<int>(path->size()) - 1;
    }
  }
  const std::vector<std::string> elements = LineAfter(msh, "$Elements");
  ASSERT_EQ(elements.size(), 4u);
  EXPECT_EQ(std::stoi(elements[1]), c.mesh.PanelCount() + edges);
  for (const char* group : {"2 1 \"fuselage\"", "2 2 \"wing\"", "1 3 \"wing.te_left\"",
                            "1 4 \"wing.te_left.end_path\"", "1 5 \"wing.te_right\"",
                            "1 6 \"wing.te_right.start_path\""}) {
    EXPECT_NE(msh.find(group), std::string::npos) << group;
  }
  EXPECT_TRUE(fs::exists(out / "case.yaml"));
#ifdef UPANEL_HAVE_RENDER
  EXPECT_TRUE(fs::exists(out / "mesh.vtp"));
  EXPECT_TRUE(fs::exists(out / "mesh_lines.vtp"));
#endif
}

TEST(MeshCommand, ReportsTheTranspirationBalanceAndWarnsWhenItDoesNotClose) {
  ScratchDir scratch;
  // An exhaust on the flat base (3 rings of 16 panels) alone: nothing comes in.
  const std::string exhaust =
      "transpiration=[{name: exhaust, component: fuselage, face: base, velocity_ratio: 0.5}]";
  const CommandResult open = RunUpanel({"mesh", CaseData("wing_body.yaml"), "--out",
                                        (scratch / "open").string(), "--set",
                                        "geometry.0.fuselage.base={shape: flat}", "--set", exhaust},
                                       scratch);
  ASSERT_EQ(open.exit_code, 0) << open.err;
  EXPECT_NE(open.out.find("upanel: transpiration exhaust: 48 panels"), std::string::npos) << open.out;
  EXPECT_NE(open.err.find("upanel: warning: the transpiration does not close"), std::string::npos)
      << open.err;
  // A flat nose taking in at the speed the base blows out: nose and base are the same section
  // (3 rings of 16), so the pair balances.
  const CommandResult closed = RunUpanel(
      {"mesh", CaseData("wing_body.yaml"), "--out", (scratch / "closed").string(), "--set",
       "geometry.0.fuselage.base={shape: flat}", "--set", "geometry.0.fuselage.nose={shape: flat}",
       "--set",
       "transpiration=[{name: inlet, component: fuselage, face: nose, velocity_ratio: -0.5}, "
       "{name: exhaust, component: fuselage, face: base, velocity_ratio: 0.5}]"},
      scratch);
  ASSERT_EQ(closed.exit_code, 0) << closed.err;
  EXPECT_NE(closed.out.find("(closes)"), std::string::npos) << closed.out;
  EXPECT_EQ(closed.err.find("warning"), std::string::npos) << closed.err;
}

TEST(MeshCommand, AMalformedCaseWritesNothing) {
  ScratchDir scratch;
  const fs::path bad = scratch / "bad.yaml";
  WriteFile(bad, "name: bad\ngeometry:\n  - fuselage: {sections: [{x: 0, width: 1, height: 1}]}\n"
                 "simulation: {steps: 1}\n");
  const fs::path out = scratch / "mesh";
  const CommandResult r = RunUpanel({"mesh", bad.string(), "--out", out.string()}, scratch);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("geometry.0.fuselage.sections: expected a list of at least 2 sections"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace upanel

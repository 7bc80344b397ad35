// --set key.path=value: overrides applied to the YAML tree before validation, list entries by
// index; a path outside the schema, a missing list entry or a bad value is an error that names
// the override instead of a file position.
#include <gtest/gtest.h>

#include "solver/case_io/case_file.h"
#include "tests/cli/cli_test_util.h"

namespace upanel {
namespace {

using namespace cli_test;

const CaseWing& FirstWing(const Case& c) { return std::get<CaseWing>(c.components.at(0)); }

std::string LoadError(const std::vector<std::string>& overrides) {
  try {
    LoadCase(CaseData("coarse_wing.yaml"), overrides);
  } catch (const CaseError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(Overrides, ReplaceScalarsBeforeValidation) {
  const Case plain = LoadCase(CaseData("coarse_wing.yaml"));
  const Case c = LoadCase(CaseData("coarse_wing.yaml"),
                          {"simulation.steps=3", "geometry.0.wing.spanwise_panels=2",
                           "motion.alpha_deg=3", "reference.point.0=0.5"});
  EXPECT_EQ(c.simulation.steps, 3);
  EXPECT_EQ(c.simulation_options.steps, 3);
  EXPECT_EQ(FirstWing(c).spanwise_panels, 2);
  EXPECT_LT(c.mesh.PanelCount(), plain.mesh.PanelCount());
  EXPECT_DOUBLE_EQ(c.motion.alpha_deg, 3.0);
  EXPECT_DOUBLE_EQ(c.motion_options.alpha, 3.0 * kPi / 180.0);
  EXPECT_DOUBLE_EQ(c.reference.point.x(), 0.5);
}

TEST(Overrides, CreateMapsTheFileDoesNotHave) {
  const Case c = LoadCase(CaseData("coarse_wing.yaml"),
                          {"motion.heave.amplitude=0.05", "motion.heave.reduced_frequency=0.5"});
  ASSERT_TRUE(c.motion.heave.present);
  EXPECT_DOUBLE_EQ(c.motion_options.heave_amplitude, 0.05);
  // omega = 2 k V / c with the root chord, as reference.chord is not given.
  EXPECT_DOUBLE_EQ(c.motion_options.heave_omega, 2.0 * 0.5 * 10.0 / 1.0);
}

TEST(Overrides, ValuesAreCheckedLikeTheFile) {
  EXPECT_EQ(LoadError({"simulation.steps=abc"}),
            "--set simulation.steps=abc: simulation.steps: expected an integer >= 1, got 'abc'");
  EXPECT_EQ(LoadError({"motion.heave.amplitude=0.1"}),
            "--set motion.heave.amplitude=0.1: motion.heave: expected reduced_frequency or omega "
            "with a nonzero amplitude, got neither");
}

TEST(Overrides, PathOutsideTheSchemaIsRejected) {
  EXPECT_EQ(LoadError({"simulation.stepz=3"}),
            "--set simulation.stepz=3: simulation.stepz: expected one of steps, time_step, wake, "
            "far_field_factor, max_node_step_chords, compressibility, speed_of_sound, "
            "checkpoint_every, got unknown key 'stepz' "
            "(did you mean 'steps'?)");
  EXPECT_EQ(LoadError({"geometry.3.wing.span=2"}),
            "--set geometry.3.wing.span=2: geometry.3: expected a list index from 0 to 1 (the "
            "list has 2 entries), got '3'");
  EXPECT_EQ(LoadError({"geometry.0.wing.span.tip=1"}),
            "--set geometry.0.wing.span.tip=1: geometry.0.wing.span: expected a map or a list to "
            "set 'tip' in, got 6.0");
  EXPECT_EQ(LoadError({"simulation.steps"}),
            "--set simulation.steps: expected key.path=value, got 'simulation.steps'");
}

TEST(Overrides, CommandLineRunUsesThem) {
  ScratchDir scratch;
  const fs::path out = scratch / "out";
  const CommandResult r =
      RunUpanel({"run", CaseData("coarse_wing.yaml"), "--out", out.string(), "--set",
                 "simulation.steps=3", "--set", "geometry.0.wing.spanwise_panels=2", "--quiet"},
                scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(CsvLines(out / "history.csv").size(), 1u + 3u);
  const std::string resolved = ReadFile(out / "case.yaml");
  EXPECT_NE(resolved.find("  steps: 3\n"), std::string::npos);
  EXPECT_NE(resolved.find("      spanwise_panels: 2\n"), std::string::npos);
}

TEST(Overrides, CommandLineRejectsABadPathAndWritesNothing) {
  ScratchDir scratch;
  const fs::path out = scratch / "out";
  const CommandResult r = RunUpanel(
      {"run", CaseData("coarse_wing.yaml"), "--out", out.string(), "--set", "simulation.stepz=3"},
      scratch);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err,
            "--set simulation.stepz=3: simulation.stepz: expected one of steps, time_step, wake, "
            "far_field_factor, max_node_step_chords, compressibility, speed_of_sound, "
            "checkpoint_every, got unknown key 'stepz' "
            "(did you mean 'steps'?)\n");
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace upanel

// The guards of issue 12: cases the method cannot mean anything for (shed rows of no length,
// needle panels, reference lengths off by orders) are refused by the loader at their field, and
// cases that cannot fit in memory or would run for days are refused by RunCase and `upanel run`
// before anything is allocated or written (solver/case_io/case_limits.h, resource_estimate.h).
// Each with its exact message; no output folder appears.
#include <gtest/gtest.h>

#include "solver/case_io/case_error.h"
#include "solver/case_io/case_file.h"
#include "solver/case_io/resource_estimate.h"
#include "solver/case_io/run_driver.h"
#include "tests/cli/cli_test_util.h"

namespace upanel {
namespace {

using namespace cli_test;

// coarse_wing.yaml: a 6 m AR 6 wing (4 x 3 panels, 104 with its sphere) at 10 m/s.
const std::string kWing = CaseData("coarse_wing.yaml");

// `upanel run CASE --out DIR --set ...` must fail with exactly `message` on stderr, status 1,
// and leave no output folder.
void ExpectRefusedByTheCommand(const std::string& case_path, const std::vector<std::string>& sets,
                               const std::string& message, bool force = false) {
  ScratchDir scratch;
  std::vector<std::string> args = {"run", case_path, "--out", (scratch / "out").string(), "--quiet"};
  for (const std::string& s : sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  if (force) args.push_back("--force");
  const CommandResult r = RunUpanel(args, scratch);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, message + "\n");
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(scratch / "out"));
}

std::string LoadError(const std::string& path, const std::vector<std::string>& sets) {
  try {
    LoadCase(path, sets);
  } catch (const CaseError& e) {
    return e.what();
  }
  return "no error";
}

TEST(CaseLimits, ATimeStepWhoseShedRowHasNoLengthIsRefusedAtItsField) {
  const std::string m =
      "--set simulation.time_step=1e-308: simulation.time_step: expected a time step whose shed "
      "wake row is at least 1e-06 of the chord (1 m at 10 m/s: >= 1e-07 s; 0 derives a row as "
      "long as a chordwise panel), got 1e-308 (a row of 1e-307 chords)";
  EXPECT_EQ(LoadError(kWing, {"simulation.time_step=1e-308"}), m);
  ExpectRefusedByTheCommand(kWing, {"simulation.time_step=1e-308"}, m);
  // A row of a millionth of the chord is the limit, and runs.
  EXPECT_EQ(LoadError(kWing, {"simulation.time_step=1e-7"}), "no error");
}

TEST(CaseLimits, ATwoDimensionalTimeStepIsHeldToTheSameLimit) {
  EXPECT_EQ(LoadError(CaseData("coarse_2d.yaml"), {"simulation.time_step=1e-9"}),
            "--set simulation.time_step=1e-9: simulation.time_step: expected a time step whose "
            "shed wake row is at least 1e-06 of the chord (1 m at 1 m/s: >= 1e-06 s; 0 derives a "
            "row as long as a chordwise panel), got 1e-09 (a row of 1e-09 chords)");
}

TEST(CaseLimits, NeedlePanelsOfAHugeChordOnASmallSpanAreRefusedAtTheWing) {
  const std::string m = kWing +
                        ":5:5: geometry.0.wing: expected panels of aspect ratio at most 1e+04 "
                        "(diameter^2 / area; change its chord, span or radius, or its panel "
                        "counts), got 3.58e+08 at panel 1 of 'wing' (3.58e+08 m by 1 m)";
  EXPECT_EQ(LoadError(kWing, {"geometry.0.wing.root_chord=1e9"}), m);
  ExpectRefusedByTheCommand(kWing, {"geometry.0.wing.root_chord=1e9"}, m);
}

TEST(CaseLimits, ABodyGivenTwiceMakesASingularMatrixAndIsRefusedNamingThePair) {
  // The condition estimate of the body matrix (body_system.h: kMaxConditionEstimate) is checked
  // when the simulation is built, before any output exists; coarse_wing.yaml, this case without
  // the copy, has 42.9.
  const std::string path = CaseData("coincident_pods.yaml");
  ExpectRefusedByTheCommand(
      path, {},
      path + ": simulation: the body's influence matrix is too ill-conditioned to solve: "
             "condition estimate above 1e+16 (singular) (L1, from its LU factors), over the bound "
             "1e+12 beyond which a solve keeps fewer than four digits of the doublets; components "
             "'pod' and 'pod_copy' are sound alone (3.01 and 3.01) and reach above 1e+16 "
             "(singular) together: they coincide or overlap; move one of them (its position) or "
             "remove it");
  // Moved 1 cm aside, the copy overlaps the pod but no longer coincides with it: it runs.
  ScratchDir scratch;
  const CommandResult r = RunUpanel({"run", path, "--out", (scratch / "out").string(), "--quiet",
                                     "--set", "geometry.2.body.position=[0.51, 0, -1.5]",
                                     "--set", "simulation.steps=2"},
                                    scratch);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(CaseLimits, AReferenceLengthOrdersAwayFromTheGeometryIsRefused) {
  EXPECT_EQ(LoadError(kWing, {"reference.chord=1e-9"}),
            "--set reference.chord=1e-9: reference.chord: expected a length within a factor "
            "1e+04 of the geometry's size (6.33 m corner to corner), or 0 to derive it, got 1e-09");
  EXPECT_EQ(LoadError(kWing, {"reference.span=1e6"}),
            "--set reference.span=1e6: reference.span: expected a length within a factor 1e+04 "
            "of the geometry's size (6.33 m corner to corner), or 0 to derive it, got 1e+06");
}

// 100,000 spanwise panels (issue 12) ask for a 37 TiB matrix: refused before the mesh is built,
// with this machine's memory in the message, and --force does not override it.
TEST(ResourceGuard, AMeshWhoseMatrixCannotFitIsRefusedBeforeItIsBuilt) {
  const std::string m = kWing +
                        ":5:5: geometry.0.wing: expected a mesh whose body matrix and LU factors "
                        "(16 N^2 bytes for N panels) fit in this machine's " +
                        ByteText(PhysicalMemoryBytes()) +
                        " of memory; reduce chordwise_panels or spanwise_panels, got 1600048 "
                        "panels, 1600000 of them here: 37.3 TiB";
  EXPECT_EQ(LoadError(kWing, {"geometry.0.wing.spanwise_panels=100000"}), m);
  ExpectRefusedByTheCommand(kWing, {"geometry.0.wing.spanwise_panels=100000"}, m, /*force=*/true);
}

TEST(ResourceGuard, AWakeThatCannotFitIsRefusedByRunCaseWithEveryPart) {
  const Case c = LoadCase(kWing, {"simulation.steps=1000000"});
  ScratchDir scratch;
  RunOptions options;
  options.out_dir = (scratch / "out").string();
  options.limits.memory_bytes = 1024.0 * 1024.0 * 1024.0;
  options.limits.max_run_time_s = 0.0;  // as --force: the memory check stays
  try {
    RunCase(c, options);
    FAIL() << "no error";
  } catch (const CaseError& e) {
    EXPECT_EQ(std::string(e.what()),
              kWing +
                  ": the run needs an estimated 7.15 GiB (body matrix 84.5 KiB, LU factors 84.5 "
                  "KiB, newest-row influences 19.5 KiB, wake 1.43 GiB for 6e+06 wake panels at "
                  "the last step, tree 5.72 GiB) and this machine has 1 GiB of memory; reduce "
                  "simulation.steps, keep fewer wake rows (simulation.wake.max_rows) or use fewer "
                  "panels");
  }
  EXPECT_FALSE(fs::exists(scratch / "out"));
  // Keeping 100 rows bounds the wake, and the estimate with it.
  const ResourceEstimate kept = EstimateResources(LoadCase(kWing, {"simulation.steps=1000000",
                                                                   "simulation.wake.max_rows=100"}));
  EXPECT_DOUBLE_EQ(kept.wake_panels, 600.0);
}

TEST(ResourceGuard, ARunOfMoreThanADayIsRefusedUnlessForced) {
  const std::string m =
      kWing +
      ": the run is estimated to take 5.4e+05 h on one thread (104 panels, 1.94e+04 s for the "
      "last of 300000 steps), over the bound of 24 h; reduce simulation.steps, keep fewer wake "
      "rows (simulation.wake.max_rows) or use fewer panels, or run it anyway with --force";
  ExpectRefusedByTheCommand(kWing, {"simulation.steps=300000"}, m);
  // The bound is RunOptions::limits.max_run_time_s; 0 (what --force sets) lifts it.
  const Case c = LoadCase(kWing, {"simulation.steps=2"});
  ScratchDir scratch;
  RunOptions options;
  options.out_dir = (scratch / "out").string();
  options.limits.max_run_time_s = 1e-9;
  EXPECT_THROW(RunCase(c, options), CaseError);
  EXPECT_FALSE(fs::exists(scratch / "out"));
  options.limits.max_run_time_s = 0.0;
  EXPECT_EQ(RunCase(c, options).steps, 2);
}

// The estimate's model against issue 8's reference case (672 panels, 200 steps, 4,000 wake
// panels), whose direct-sum run took 9.9 s on one thread (README, Performance).
TEST(ResourceGuard, TheTimeModelMatchesTheMeasuredReferenceCase) {
  const ResourceEstimate e =
      EstimateResources(LoadCase(std::string(UPANEL_SOURCE_DIR) + "/tools/bench/vortexje_reference.yaml"));
  EXPECT_EQ(e.panels, 672.0);
  EXPECT_EQ(e.wake_panels, 4000.0);
  EXPECT_NEAR(e.run_s, 9.9, 0.25 * 9.9);
}

}  // namespace
}  // namespace upanel

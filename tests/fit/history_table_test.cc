#include "fit/history_table.h"

#include <sstream>

#include <gtest/gtest.h>

#include "fit/fit_error.h"
#include "fit/run_case_values.h"
#include "fit_test_support.h"

namespace upanel::fit {
namespace {

using testing::Contains;
using testing::FitErrorOf;

TEST(HistoryTable, ReadsCommentsHeaderAndNumericColumns) {
  std::istringstream in("# upanel 0.1 history\n# second comment\nstep,time_s, CL \n\n0,0,0.1\r\n1,0.5,2e-1\n");
  const HistoryTable t = HistoryTable::Parse(in, "mem.csv");
  EXPECT_EQ(t.comments().size(), 2u);
  EXPECT_EQ(t.names(), (std::vector<std::string>{"step", "time_s", "CL"}));
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_DOUBLE_EQ(t.Column("CL")[1], 0.2);
  EXPECT_DOUBLE_EQ(t.Column("time_s")[1], 0.5);
}

TEST(HistoryTable, MissingColumnNamesTheFileTheColumnAndTheAvailableOnes) {
  std::istringstream in("step,time_s,CL\n0,0,0\n");
  const HistoryTable t = HistoryTable::Parse(in, "runs/a/history.csv");
  const std::string message = FitErrorOf([&] { t.Column("Cm_pitch"); });
  EXPECT_TRUE(Contains(message, "runs/a/history.csv"));
  EXPECT_TRUE(Contains(message, "no column 'Cm_pitch'"));
  EXPECT_TRUE(Contains(message, "the columns are: step, time_s, CL"));
}

TEST(HistoryTable, BadRowsAreReportedWithFileAndLine) {
  std::istringstream short_row("a,b\n1,2\n3\n");
  EXPECT_TRUE(Contains(FitErrorOf([&] { HistoryTable::Parse(short_row, "h.csv"); }), "h.csv:3: expected 2 cells, got 1"));
  std::istringstream text("# c\na,b\n1,x\n");
  EXPECT_TRUE(Contains(FitErrorOf([&] { HistoryTable::Parse(text, "h.csv"); }),
                       "h.csv:3: column 'b': expected a number, got 'x'"));
  std::istringstream empty("# only a comment\n");
  EXPECT_TRUE(Contains(FitErrorOf([&] { HistoryTable::Parse(empty, "h.csv"); }), "no header row"));
  EXPECT_TRUE(Contains(FitErrorOf([] { HistoryTable::Read("/nonexistent/history.csv"); }), "cannot open"));
}

TEST(HistoryTable, WritesWhatItReads) {
  const HistoryTable t("x", {"a", "b"}, {{1.0, 0.1}, {1e-300, -2.5}});
  std::ostringstream out;
  t.Write(out);
  std::istringstream in(out.str());
  const HistoryTable back = HistoryTable::Parse(in, "y");
  EXPECT_EQ(back.Column("a"), t.Column("a"));
  EXPECT_EQ(back.Column("b"), t.Column("b"));
}

TEST(HistoryTable, ReadsTheReferenceTablesWithTheirSourceHeader) {
  const HistoryTable t = HistoryTable::Read(testing::FitData("theodorsen_pitch_quarter_chord.csv"));
  EXPECT_GE(t.comments().size(), 3u);
  EXPECT_TRUE(t.Has("Cm_phase_deg"));
  EXPECT_EQ(t.rows(), 17u);
}

// RunCaseValues reads a case through the solver's LoadCase, so the cases below are complete.
TEST(RunCaseValues, ReadsSpeedChordAndPitchFrequencyOfATwoDCase) {
  const RunCaseValues v = RunCaseValues::Parse(R"(
name: p
mode: 2d
geometry: {airfoil: naca0012, chord: 0.5}
motion:
  speed: 2.0
  pitch: {mean_deg: 5, amplitude_deg: 4, reduced_frequency: 0.1, phase_deg: 30}
reference: {point_x: 0.25}
simulation: {steps: 10}
)", "case.yaml");
  EXPECT_TRUE(v.two_d);
  EXPECT_DOUBLE_EQ(*v.speed, 2.0);
  EXPECT_DOUBLE_EQ(*v.chord, 0.5);
  EXPECT_DOUBLE_EQ(*v.pitch.amplitude, 4.0);
  EXPECT_DOUBLE_EQ(*v.pitch.phase_deg, 30.0);
  EXPECT_DOUBLE_EQ(*v.pitch.omega, 2.0 * 0.1 * 2.0 / 0.5);
  EXPECT_FALSE(v.heave.present);
}

TEST(RunCaseValues, TakesTheThreeDChordFromTheReferenceOrTheFirstWing) {
  const RunCaseValues wing = RunCaseValues::Parse(R"(
name: w
geometry:
  - wing: {airfoil: naca0012, span: 4.0, root_chord: 0.8, chordwise_panels: 4, spanwise_panels: 2}
motion: {speed: 10, heave: {amplitude: 0.1, omega: 5}}
simulation: {steps: 1}
)", "c.yaml");
  EXPECT_FALSE(wing.two_d);
  EXPECT_DOUBLE_EQ(*wing.chord, 0.8);
  EXPECT_DOUBLE_EQ(*wing.heave.reduced_frequency, 5.0 * 0.8 / 20.0);
  const RunCaseValues reference = RunCaseValues::Parse(
      "name: r\ngeometry: [{wing: {airfoil: naca0012, span: 4, root_chord: 0.8, chordwise_panels: 4, "
      "spanwise_panels: 2}}]\nreference: {chord: 1.2, span: 6, speed: 12}\nmotion: {speed: 10}\n"
      "simulation: {steps: 1}\n",
      "c.yaml");
  EXPECT_DOUBLE_EQ(*reference.chord, 1.2);
  EXPECT_DOUBLE_EQ(*reference.speed, 12.0);
  EXPECT_DOUBLE_EQ(*reference.span, 6.0);
  EXPECT_TRUE(Contains(FitErrorOf([] { RunCaseValues::Parse("a: [1, 2\n", "bad.yaml"); }), "bad.yaml:"));
}

TEST(RunCaseValues, RefusesWhatTheSolversLoaderRefusesWithItsPosition) {
  // The key the fits once read on their own, motion.coning_rate_deg_s, is not in the schema.
  const std::string message = FitErrorOf([] {
    RunCaseValues::Parse("name: c\ngeometry: [{wing: {airfoil: naca0012, span: 4, root_chord: 1}}]\n"
                         "motion: {speed: 10, coning_rate_deg_s: 5}\nsimulation: {steps: 1}\n",
                         "c.yaml");
  });
  EXPECT_TRUE(Contains(message, "c.yaml:3:"));
  EXPECT_TRUE(Contains(message, "motion.coning_rate_deg_s: expected one of"));
}

TEST(RunCaseValues, TakesTheConingRateFromMotionConing) {
  const RunCaseValues v = RunCaseValues::Parse(
      "name: c\ngeometry: [{wing: {airfoil: naca0012, span: 4, root_chord: 1, chordwise_panels: 4, "
      "spanwise_panels: 2}}]\nmotion: {speed: 10, coning: {rate_deg_s: 20}}\nsimulation: {steps: 1}\n",
      "c.yaml");
  ASSERT_TRUE(v.coning_deg_s.has_value());
  EXPECT_DOUBLE_EQ(*v.coning_deg_s, 20.0);
}

}  // namespace
}  // namespace upanel::fit
